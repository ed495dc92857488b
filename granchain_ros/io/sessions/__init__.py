"""Sessions as rosbag2-compatible MCAP files: writing, inspecting and salvaging them (no ROS needed).

Layout, as rosbag2's MCAP storage writes it: profile `ros2`; one schema per message type,
encoding `ros2msg`, named `pkg/msg/Type`, whose text is the type's .msg definition followed
by each dependency's as `====...` (80) / `MSG: pkg/Type` / definition; channels with message
encoding `cdr` and metadata `offered_qos_profiles` (YAML); messages with log time = receive
time and publish time = the header stamp; a `rosbag2` metadata record (`serialized_metadata`).
granchain adds a `granchain` metadata record: the scene YAML, the software version and the
namespace the rig ran in (written first), and a `granchain_recording` record: the sequence gaps
per topic (written when the file is finished), so a session describes itself.

A session is one file (`NAME.mcap`) or a bag folder as `ros2 bag record` writes it
(`NAME/metadata.yaml` + `NAME/NAME_0.mcap`): `bags.recording_target` gives the rule,
`bags.session_files` reads either (and bags of other rosbag2 writers, split into several files too).

Chunks are small and each is written straight to the OS as it closes (append-only): a
recording killed with SIGKILL loses at most the chunk it was filling, and `recover` salvages the
rest. A recording never replaces an existing file or bag unless asked to (`overwrite`), and holds
the output's OS lock (`outputs.hold_output`) while it is written, so a second writer refuses.

Reading is strict: `inspect_session` and `iter_session_messages` read finished, intact
sessions only (every chunk read is CRC-checked; a file cut short, garbage, or a channel
without its schema is a `SessionError` naming the file). `recover` reads anything: it checks
each chunk's CRC, skips and counts damaged chunks and goes on at the next intact one, and
copies what precedes a cut, reporting what it skipped (`Recovery`, `ScanReport`).

The modules, bottom first:

- common.py: `SessionError`, the MCAP magic, the chunk size, one-line messages.
- schemas.py: ros2msg schema text, QoS profiles as rosbag2 writes them, type hashes.
- bags.py: one file or a bag folder: `recording_target`, `reserved_recording`, `session_files`, rosbag2 metadata.
- writer.py: `SessionWriter`.
- chunks.py: MCAP records and chunks parsed strictly from their bytes (CRC, size, compression checked).
- reader.py: the strict checks of a whole file, `iter_session_messages` and `Skipped`.
- inspection.py: `inspect_session` and `SessionSummary`.
- scan.py: `iter_records` and `ScanReport`: a damaged file read record by record.
- recovery.py: `recover` and `Recovery`.
"""

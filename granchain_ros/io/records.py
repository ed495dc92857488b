"""Records of the rig: a vibrometer export or a recorded session, read into channels (m/s) and what describes them.

`read_record(path)` reads anything `ingest` reads (CSV, UFF 58, WAV with a sensitivity, NPZ,
MAT: `vibrometer_files.read_export`) or a session (.mcap file or bag folder: its
vibrometer/input/velocity and vibrometer/output/velocity blocks, in the namespace the session
was recorded in, joined into uniform channels). A session's blocks must join without a gap
(sequence numbers in order, each block starting where the one before ended); a record with a
hole is refused, never spliced. `with_measured_drive(scene)` reads a scene's
`horn.drive.measured` and gives the scene its samples (`physics.measured`); every refusal is
one line naming the file and the problem.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..base.errors import FileError
from ..physics.measured import SampledDrive
from ..physics.scene import Scene
from .sessions.bags import session_files
from .sessions.inspection import inspect_session
from .sessions.reader import iter_session_messages
from .vibrometer_files import read_export

CHANNELS = ("input", "output")
#: The metadata record a session recorded with --instruments holds: the lab file and the generator settings sent
#: (lab_path, lab_yaml, bursts: a YAML list of {trigger_time [s], frequency [Hz], cycles, amplitude [m], vpp [V]}).
INSTRUMENTS_METADATA = "granchain_instruments"


@dataclass
class Record:
    """Uniformly sampled velocity channels of the rig [m/s] from `start` [s] at `sample_rate` [Hz]."""

    path: Path
    start: float  # s, time of the first sample (the record's own clock)
    sample_rate: float  # Hz
    channels: dict[str, np.ndarray]  # "input" (horn tip) and/or "output" (last sphere) -> m/s
    session: bool = False  # a recorded session (else an export)
    scene_yaml: str = ""  # the scene a session stores ("" for exports)
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)  # a session's metadata records, by name

    @property
    def samples(self) -> int:
        return min(len(x) for x in self.channels.values())

    @property
    def times(self) -> np.ndarray:
        """t_k [s] of the samples, the record's own clock."""
        return self.start + np.arange(self.samples) / self.sample_rate


def is_session(path: str | Path) -> bool:
    """Whether `path` names a session (an .mcap file or a bag folder) rather than an export."""
    path = Path(path)
    return path.suffix.lower() == ".mcap" or path.is_dir()


def read_record(path: str | Path, sensitivity: float | None = None) -> Record:
    """The channels of an export or a session (see the module text); FileError naming the file otherwise."""
    path = Path(path)
    if not is_session(path):
        export = read_export(path, sensitivity)
        return Record(path, export.start, export.sample_rate, dict(export.channels))
    return _read_session(path, sensitivity)


def _read_session(path: Path, sensitivity: float | None) -> Record:
    from granchain_msgs.msg import WaveformBlock
    from rclpy.serialization import deserialize_message

    summary = inspect_session(path)
    prefix = summary.namespace.rstrip("/") + "/"
    wanted = {f"{prefix}vibrometer/{c}/velocity": c for c in CHANNELS}
    blocks: dict[str, list[tuple[float, int, float, np.ndarray]]] = {c: [] for c in CHANNELS}
    for topic, type_name, _log, _publish, data in iter_session_messages(path, list(wanted)):
        if type_name != "granchain_msgs/msg/WaveformBlock":
            raise FileError(f"{path}: {topic} holds {type_name}, not granchain_msgs/msg/WaveformBlock")
        try:
            msg = deserialize_message(data, WaveformBlock)
        except Exception as exc:  # noqa: BLE001 - rclpy raises its own errors for bad CDR
            raise FileError(
                f"{path}: a message of {topic} does not decode ({' '.join(str(exc).split())[:120]})"
            ) from None
        stamp = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
        samples = np.frombuffer(msg.samples, dtype=np.float64).copy() if len(msg.samples) else np.zeros(0)
        blocks[wanted[topic]].append((stamp, msg.sequence, msg.sample_rate, samples))
    channels, start, rate = {}, None, None
    for channel, found in blocks.items():
        if not found:
            continue
        found.sort(key=lambda b: b[1])
        c_start, c_rate = found[0][0], found[0][2]
        if not c_rate > 0:
            raise FileError(f"{path}: vibrometer/{channel}/velocity has a sample rate of {float(c_rate)!r} Hz")
        count = 0
        for i, (stamp, sequence, block_rate, samples) in enumerate(found):
            if sequence != found[0][1] + i:
                raise FileError(f"{path}: vibrometer/{channel}/velocity misses block {found[0][1] + i} (sequence "
                                f"{sequence} follows {found[i - 1][1]}); a record with a gap is not read")  # fmt: skip
            if abs(block_rate - c_rate) > 1e-9 * c_rate or abs(stamp - (c_start + count / c_rate)) > 0.5 / c_rate:
                raise FileError(f"{path}: vibrometer/{channel}/velocity block {sequence} does not continue the "
                                f"record (stamp {stamp:.9g} s, rate {block_rate:g} Hz); a record with a gap is "
                                "not read")  # fmt: skip
            count += len(samples)
        if rate is not None and (abs(c_rate - rate) > 1e-9 * rate or abs(c_start - start) > 0.5 / rate):
            raise FileError(f"{path}: its input and output channels are not sampled alike (start or rate differ)")
        start, rate = c_start, c_rate
        channels[channel] = np.concatenate([b[3] for b in found])
    if not channels:
        raise FileError(f"{path}: holds no vibrometer channel (vibrometer/input/velocity, vibrometer/output/velocity)"
                        f" in its namespace {summary.namespace}")  # fmt: skip
    if sensitivity is not None:
        channels = {k: v * sensitivity for k, v in channels.items()}
    n = min(len(v) for v in channels.values())
    return Record(path, float(start), float(rate), {k: v[:n] for k, v in channels.items()}, session=True,
                  scene_yaml=summary.scene, metadata=summary.metadata)  # fmt: skip


def record_digest(path: str | Path) -> str:
    """SHA-256 (hex) of a record: the file, or a bag's MCAP files in order."""
    path = Path(path)
    files = session_files(path) if path.is_dir() else [path]
    digest = hashlib.sha256()
    for file in files:
        with open(file, "rb") as f:
            for chunk in iter(lambda: f.read(1 << 20), b""):
                digest.update(chunk)
    return digest.hexdigest()


def drive_of(record: Record) -> SampledDrive:
    """The record's input channel (the horn tip's velocity) as a measured drive; FileError when it has none."""
    if "input" not in record.channels:
        raise FileError(f"{record.path}: has no input channel (the horn tip's velocity), only "
                        f"{', '.join(record.channels)}; a measured drive needs it (an export with time, input and "
                        "output columns, or a session with vibrometer/input/velocity)")  # fmt: skip
    return SampledDrive(record.channels["input"], record.sample_rate, record.start, str(record.path))


def with_measured_drive(scene: Scene) -> Scene:
    """`scene` with the samples of its measured drive read and checked (unchanged for the model drive)."""
    if scene.measured is None or scene.measured.samples is not None:
        return scene
    return scene.with_samples(drive_of(read_record(scene.measured.path, scene.measured.sensitivity)))

"""What a finished session holds: topics, types, counts, time span, gaps, the stored scene (`inspect_session`)."""

from __future__ import annotations

import struct
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from mcap.exceptions import McapError
from mcap.opcode import Opcode
from mcap.reader import make_reader
from mcap.stream_reader import CRCValidationError

from .bags import session_files
from .chunks import Damaged, chunk_data, parse_record
from .common import SessionError, one_line
from .reader import check_schemas, check_whole
from .schemas import parse_qos_profiles


@dataclass
class SessionSummary:
    path: Path
    topics: dict[str, tuple[str, int]]  # topic -> (type, message count)
    start: float  # s, first log time (receive time)
    end: float
    gaps: dict[str, int]  # per topic, where the recording says (granchain sessions)
    scene: str
    version: str  # granchain's version that recorded it ("" for another writer)
    complete: bool = True  # a finished MCAP (footer and summary); always so for a summary that reads
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)
    namespace: str = "/"  # the namespace the rig ran in ("/" for sessions of other writers or older ones)
    files: list[Path] = field(default_factory=list)  # the MCAP files (one; a bag's may be several)
    library: str = ""  # the MCAP header's library: who wrote the file
    qos: dict[str, list[dict[str, Any]]] = field(default_factory=dict)  # topic -> its offered QoS profiles
    sizes: dict[str, int] | None = None  # topic -> bytes of its serialized messages (`inspect_session(sizes=True)`)
    file_bytes: int = 0  # bytes of the MCAP files on disk
    compression: tuple[str, ...] = ()  # the chunk compressions the files use ("none" for uncompressed chunks)
    #: s, the first and last message stamp (simulated time; granchain sessions since the assimilating twin)
    simulated: tuple[float, float] | None = None

    @property
    def duration(self) -> float:
        return self.end - self.start

    @property
    def recovered_from(self) -> str:
        """The file this session was salvaged from by `granchain recover` ("" : not a salvage)."""
        return self.metadata.get("granchain_recovery", {}).get("recovered_from", "")

    def lines(self) -> list[str]:
        state = f"salvaged by granchain recover from {self.recovered_from}" if self.recovered_from else "complete"
        writer = f"recorded with granchain {self.version}" if self.version else f"written by {self.library or '?'}"
        kind = f"bag ({len(self.files)} file{'s' * (len(self.files) != 1)})" if self.path.is_dir() else "session"
        span = ""
        if self.simulated is not None:
            span = f"; simulated time {self.simulated[0] * 1e6:.1f} .. {self.simulated[1] * 1e6:.1f} us"
        out = [f"{kind} {self.path}: {state}, {writer}, {self.duration:.3f} s of messages (wall clock){span}"]
        if self.namespace != "/":
            out.append(f"  namespace {self.namespace}")
        if self.sizes is not None:
            total = sum(self.sizes.values())
            chunks = ", ".join(self.compression) or "none"
            out.append(f"  {self.file_bytes} bytes on disk; {total} bytes of messages; chunk compression {chunks}")
        width = max((len(t) for t in self.topics), default=5)
        for topic, (type_name, count) in sorted(self.topics.items()):
            gaps = f", gaps {self.gaps[topic]}" if topic in self.gaps else ""
            size = f" {self.sizes.get(topic, 0):11d} bytes" if self.sizes is not None else ""
            out.append(f"  {topic:{width}s} {type_name:34s} {count:7d} messages{size}{gaps}")
        twin = self.metadata.get("granchain_twin", {})
        if twin:
            out.append(f"twin: {twin.get('summary', '')}")
        if self.scene:
            out.append("stored scene:")
            out.extend("  " + line for line in self.scene.splitlines())
        if twin.get("scene"):
            out.append("the twin's scene (as it ran, with its calibration's provenance):")
            out.extend("  " + line for line in twin["scene"].splitlines())
        return out


def _read_summary(path: Path, strict: bool) -> tuple[Any, dict[str, dict[str, str]], str]:
    try:
        with open(path, "rb") as f:
            check_whole(path, f)
            reader = make_reader(f)
            header = reader.get_header()
            summary = reader.get_summary()
            if summary is None:
                raise SessionError(f"{path}: has no summary (an unfinished recording? try `granchain recover`)")
            if strict:
                check_schemas(path, summary)
            metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
    except SessionError:
        raise
    except Exception as exc:  # any failure to parse a hostile file: McapError, struct.error, EOF, bad UTF-8 ...
        raise SessionError(f"{path}: is not a readable MCAP file ({one_line(exc)}); try `granchain recover`") from None
    return summary, metadata, header.library


def inspect_session(path: str | Path, strict: bool = True, sizes: bool = False) -> SessionSummary:
    """Topics, types, counts, time span, gaps and the stored scene of a complete session file or bag folder.

    A file that is not a finished, readable session (cut short, garbage, damaged metadata; a
    channel without its schema unless not `strict`) is a `SessionError` naming the file.
    Without `strict`, channels that have no schema are listed with the type "(no schema)".
    With `sizes`, also the bytes of each topic's serialized messages (every chunk is read and
    CRC-checked for that: a damaged one is a `SessionError`) and the chunk compressions.
    """
    files = session_files(path)
    topics: dict[str, tuple[str, int]] = {}
    qos: dict[str, list[dict[str, Any]]] = {}
    starts, ends, metadata, library = [], [], {}, ""
    topic_sizes: dict[str, int] | None = {} if sizes else None
    compressions: set[str] = set()
    for number, file in enumerate(files):
        summary, file_metadata, file_library = _read_summary(file, strict)
        if topic_sizes is not None:
            for topic, n in _message_bytes(file, summary, compressions).items():
                topic_sizes[topic] = topic_sizes.get(topic, 0) + n
        if number == 0:
            metadata, library = file_metadata, file_library
        counts = summary.statistics.channel_message_counts if summary.statistics else {}
        for ch in summary.channels.values():
            schema = summary.schemas.get(ch.schema_id)
            type_name = schema.name if schema is not None else "(no schema)"
            count = topics.get(ch.topic, (type_name, 0))[1] + int(counts.get(ch.id, 0))
            topics[ch.topic] = (type_name, count)
            qos.setdefault(ch.topic, parse_qos_profiles(dict(ch.metadata).get("offered_qos_profiles")))
        stats = summary.statistics
        if stats is not None and stats.message_count:
            starts.append(stats.message_start_time)
            ends.append(stats.message_end_time)
    own = metadata.get("granchain", {})
    recording = metadata.get("granchain_recording", {})
    try:
        gaps = {str(k): int(v) for k, v in (yaml.safe_load(recording.get("gaps", "")) or {}).items()}
    except (yaml.YAMLError, AttributeError, TypeError, ValueError):
        raise SessionError(f"{files[0]}: its granchain_recording metadata (the gaps per topic) is damaged") from None
    namespace = own.get("namespace", "/") or "/"
    simulated = None
    try:
        if "simulated_start" in recording:
            simulated = (float(recording["simulated_start"]), float(recording["simulated_end"]))
    except (KeyError, ValueError):
        raise SessionError(f"{files[0]}: its granchain_recording metadata (the simulated span) is damaged") from None
    return SessionSummary(
        path=Path(path),
        topics=topics,
        start=min(starts) * 1e-9 if starts else 0.0,
        end=max(ends) * 1e-9 if ends else 0.0,
        gaps=gaps,
        complete=True,
        scene=own.get("scene", ""),
        version=own.get("version", ""),
        metadata=metadata,
        namespace=namespace if namespace.startswith("/") else "/",
        files=files,
        library=library,
        qos=qos,
        sizes=topic_sizes,
        file_bytes=sum(f.stat().st_size for f in files),
        compression=tuple(sorted(compressions)),
        simulated=simulated,
    )


def _message_bytes(path: Path, summary: Any, compressions: set[str]) -> dict[str, int]:
    """Bytes of serialized message data per topic in one finished MCAP file; adds its chunk compressions.

    Read chunk by chunk from the chunk index (each decompressed and CRC-checked, its records
    walked by their lengths, no message decoded); a file that is not wholly chunked and indexed
    is read message by message instead.
    """
    channels = {cid: c.topic for cid, c in summary.channels.items()}
    sizes: dict[str, int] = {}
    counted = 0
    try:
        with open(path, "rb") as f:
            for index in summary.chunk_indexes:
                compressions.add(index.compression or "none")
                f.seek(index.chunk_start_offset)
                record = f.read(9 + index.chunk_length)
                data = chunk_data(parse_record(Opcode.CHUNK, record[9:]))
                position = 0
                while position + 9 <= len(data):
                    opcode, length = struct.unpack_from("<BQ", data, position)
                    if opcode == Opcode.MESSAGE:
                        (channel,) = struct.unpack_from("<H", data, position + 9)
                        topic = channels.get(channel, f"(channel {channel})")
                        sizes[topic] = sizes.get(topic, 0) + length - 22  # channel, sequence, log and publish time
                        counted += 1
                    position += 9 + length
            expected = summary.statistics.message_count if summary.statistics is not None else None
            if expected is None or counted != expected:
                sizes = {}
                f.seek(0)
                for _, channel, message in make_reader(f, validate_crcs=True).iter_messages():
                    sizes[channel.topic] = sizes.get(channel.topic, 0) + len(message.data)
    except Damaged as exc:
        raise SessionError(f"{path}: {exc} (the file is damaged); `granchain recover` copies the intact "
                           "chunks") from None  # fmt: skip
    except CRCValidationError:
        raise SessionError(f"{path}: a chunk fails its CRC check (the file is damaged); `granchain recover` "
                           "copies the intact chunks") from None  # fmt: skip
    except (OSError, McapError, struct.error, ValueError) as exc:
        raise SessionError(f"{path}: is not a readable MCAP file ({one_line(exc)}); try `granchain recover`") from None
    return sizes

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
(`NAME/metadata.yaml` + `NAME/NAME_0.mcap`): `recording_target` gives the rule, `session_files`
reads either (and bags of other rosbag2 writers, split into several files too).

Chunks are small and each is written straight to the OS as it closes (append-only): a
recording killed with SIGKILL loses at most the chunk it was filling, and `recover` salvages the
rest. A recording never replaces an existing file or bag unless asked to (`overwrite`), and holds
the output's OS lock (`outputs.hold_output`) while it is written, so a second writer refuses.

Reading is strict: `inspect_session` and `iter_session_messages` read finished, intact
sessions only (every chunk read is CRC-checked; a file cut short, garbage, or a channel
without its schema is a `SessionError` naming the file). `recover` reads anything: it checks
each chunk's CRC, skips and counts damaged chunks and goes on at the next intact one, and
copies what precedes a cut, reporting what it skipped (`Recovery`, `ScanReport`).
"""

from __future__ import annotations

import io
import os
import re
import shutil
import struct
import sys
import time
import zlib
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, BinaryIO

import yaml
from mcap.data_stream import ReadDataStream
from mcap.exceptions import EndOfFile, McapError
from mcap.opcode import Opcode
from mcap.reader import make_reader
from mcap.records import (
    Attachment,
    AttachmentIndex,
    Channel,
    Chunk,
    ChunkIndex,
    DataEnd,
    Footer,
    Header,
    Message,
    MessageIndex,
    Metadata,
    MetadataIndex,
    Schema,
    Statistics,
    SummaryOffset,
)
from mcap.stream_reader import CRCValidationError
from mcap.writer import CompressionType, Writer

from .. import __version__
from ..base.errors import FileError
from ..base.outputs import atomic_output, check_output, hold_output, write_atomic, write_errors
from . import COMPRESSIONS

#: Chunk size [bytes] (before compression): small, so a killed recording loses little.
CHUNK_SIZE = 256 * 1024
_COMPRESSION_TYPES = {"none": CompressionType.NONE, "zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4}
MAGIC = b"\x89MCAP0\r\n"
# Magic, header, data end, footer, magic: the least a finished MCAP file holds [bytes].
_SMALLEST_FINISHED = 8 + 9 + 8 + 9 + 4 + 9 + 20 + 8
SEPARATOR = "=" * 80
_PRIMITIVES = {
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32", "uint32",
    "int64", "uint64", "string", "wstring",
}  # fmt: skip


class SessionError(FileError):
    """A session file that cannot be read as asked; the message names the file and what is wrong."""


def _share_dirs() -> list[Path]:
    prefixes = [p for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p] + [sys.prefix]
    return [Path(p) / "share" for p in prefixes]


def _msg_text(package: str, name: str) -> str:
    for share in _share_dirs():
        path = share / package / "msg" / f"{name}.msg"
        if path.is_file():
            return path.read_text()
    raise FileNotFoundError(f"no definition of {package}/msg/{name} under {', '.join(map(str, _share_dirs()))}")


def _field_types(text: str, package: str) -> list[tuple[str, str]]:
    """(package, name) of the non-primitive field types of a .msg definition, in order."""
    found = []
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if not line or "=" in line.split()[0]:
            continue
        words = line.split()
        if len(words) < 2 or "=" in words[1]:
            continue  # a constant
        base = re.sub(r"(\[.*\]|<=\d+)$", "", words[0])
        base = re.sub(r"<=\d+$", "", base)
        if base in _PRIMITIVES:
            continue
        if base == "Header":
            found.append(("std_msgs", "Header"))
        elif "/" in base:
            pkg, _, name = base.partition("/")
            found.append((pkg, name.split("/")[-1]))
        else:
            found.append((package, base))
    return found


def schema_text(type_name: str) -> str:
    """The ros2msg schema of `pkg/msg/Type`: its definition, then every dependency's, once each."""
    package, _, name = type_name.partition("/msg/")
    main = _msg_text(package, name)
    parts, seen = [main.rstrip("\n")], set()
    stack = list(reversed(_field_types(main, package)))
    order = []
    while stack:
        dep = stack.pop()
        if dep in seen:
            continue
        seen.add(dep)
        order.append(dep)
        text = _msg_text(*dep)
        stack.extend(reversed(_field_types(text, dep[0])))
    for pkg, dep_name in order:
        parts.append(f"{SEPARATOR}\nMSG: {pkg}/{dep_name}\n{_msg_text(pkg, dep_name).rstrip(chr(10))}")
    return "\n".join(parts) + "\n"


def qos_yaml(profiles: list[dict[str, Any]]) -> str:
    """`offered_qos_profiles` of an MCAP channel, as rosbag2 writes it (a YAML list of QoS mappings, as text)."""
    return yaml.safe_dump(profiles, sort_keys=False)


def qos_dict(qos: Any) -> dict[str, Any]:
    """A QoS profile (rclpy QoSProfile) as a rosbag2 YAML mapping."""

    def duration(d: Any) -> dict[str, int]:
        ns = int(getattr(d, "nanoseconds", 0))
        return {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000}

    return {
        "history": qos.history.name.lower(),
        "depth": int(qos.depth),
        "reliability": qos.reliability.name.lower(),
        "durability": qos.durability.name.lower(),
        "deadline": duration(qos.deadline),
        "lifespan": duration(qos.lifespan),
        "liveliness": qos.liveliness.name.lower(),
        "liveliness_lease_duration": duration(qos.liveliness_lease_duration),
        "avoid_ros_namespace_conventions": bool(qos.avoid_ros_namespace_conventions),
    }


def parse_qos_profiles(text: str | list | None) -> list[dict[str, Any]]:
    """The QoS mappings of a channel's `offered_qos_profiles` (YAML text or a list); [] when absent or unreadable."""
    if not text:
        return []
    try:
        profiles = yaml.safe_load(text) if isinstance(text, str) else text
    except yaml.YAMLError:
        return []
    return [p for p in profiles if isinstance(p, dict)] if isinstance(profiles, list) else []


def type_hash(type_name: str) -> str:
    """The RIHS01 type description hash of `pkg/msg/Type` ("" when its type description is not installed).

    rosidl writes it into `share/PKG/msg/TYPE.json` (`type_hashes`); it is what
    `get_publishers_info_by_topic` reports as `topic_type_hash` and rosbag2 records as
    `type_description_hash`.
    """
    import json

    package, _, name = type_name.partition("/msg/")
    for share in _share_dirs():
        path = share / package / "msg" / f"{name}.json"
        if path.is_file():
            try:
                entries = json.loads(path.read_text()).get("type_hashes", [])
            except (OSError, ValueError, AttributeError):
                return ""
            for entry in entries:
                if isinstance(entry, dict) and entry.get("type_name") == type_name:
                    return str(entry.get("hash_string", ""))
    return ""


# --------------------------------------------------------------------------- where a recording goes

BAG_METADATA = "metadata.yaml"


@dataclass(frozen=True)
class RecordingTarget:
    """Where `--record NAME` writes: `NAME.mcap` one file; any other name a bag folder `NAME/NAME_0.mcap`."""

    name: Path  # what was asked for: the file, or the bag folder
    mcap: Path  # the MCAP file written
    bag: Path | None  # the bag folder (None: one file)

    @property
    def metadata(self) -> Path | None:
        """The bag's metadata.yaml (written when the recording is finished)."""
        return self.bag / BAG_METADATA if self.bag is not None else None


def is_bag(path: str | Path) -> bool:
    """Whether `path` is a rosbag2 bag folder (metadata.yaml, or the first file of an unfinished one)."""
    path = Path(path)
    try:
        return path.is_dir() and (
            (path / BAG_METADATA).is_file() or any(p.name.endswith(("_0.mcap", "_0.db3")) for p in path.iterdir())
        )
    except OSError:
        return False


def recording_target(name: str | Path, overwrite: bool = False, error: type[FileError] = FileError) -> RecordingTarget:
    """The rule for a recording's name, checked before anything is written.

    `NAME.mcap` writes one file. Any other name that does not exist yet writes a bag folder:
    `NAME/metadata.yaml` + `NAME/NAME_0.mcap`, as rosbag2 writes. An existing file or bag is
    refused unless `overwrite`; an existing folder that is not a bag, or a file without the
    `.mcap` ending, is always refused (each one line naming the path).
    """
    text = str(name)
    path = Path(text)
    hint = "give --overwrite to replace it"
    if text.endswith(".mcap"):
        if is_bag(path):
            raise error(f"{text}: is a ROS bag folder; refusing to replace it with one file (give a new name)")
        return RecordingTarget(path, check_output(path, overwrite=overwrite, error=error, hint=hint), None)
    if not text or text.endswith(("/", os.sep)):
        return RecordingTarget(path, check_output(path, error=error), None)  # refused with check_output's words
    if path.is_dir():
        if not is_bag(path):
            raise error(f"{text}: is a folder that is not a ROS bag; give a new name (a bag folder is created) "
                        "or NAME.mcap for one file")  # fmt: skip
        if not overwrite:
            raise error(f"{text}: is a ROS bag that already exists; refusing to replace it ({hint})")
        if not os.access(path, os.W_OK):
            raise error(f"{text}: is a read-only bag folder; refusing to replace it")
        return RecordingTarget(path, path / f"{path.name}_0.mcap", path)
    if path.exists() or path.is_symlink():
        raise error(f"{text}: exists and is not a bag folder; a name without .mcap records a bag folder: give a new "
                    "name, or NAME.mcap for one file")  # fmt: skip
    check_output(path, error=error)  # the folder it goes in exists and can be written
    return RecordingTarget(path, path / f"{path.name}_0.mcap", path)


@contextmanager
def reserved_recording(name: str | Path, overwrite: bool = False) -> Iterator[RecordingTarget]:
    """Hold the lock of recording `name` and check it (`recording_target`) before any work; for the block.

    A command holds it from its start to its end: a second command recording the same name
    refuses at once, and the recorder node inside this process takes the same lock again.
    """
    recording_target(name, overwrite, SessionError)  # a name that cannot be recorded is refused before locking
    with hold_output(name, SessionError):
        yield recording_target(name, overwrite, SessionError)  # again, now that no other writer can come between


def _clear_bag(folder: Path) -> None:
    """Remove what a bag folder holds of a bag (its metadata and storage files), before it is recorded again."""
    for entry in folder.iterdir():
        if entry.name == BAG_METADATA or entry.suffix in (".mcap", ".db3", ".zstd"):
            entry.unlink()


class _Unbuffered:
    """A file the MCAP writer writes straight through to the OS (chunks survive a SIGKILL).

    A new file is created (`O_EXCL`: an existing one is never replaced unless `overwrite`).
    Every OSError is one `FileError` line naming the file (a full disk, a quota); after one
    the file is `broken`: what was written before stays there, for `recover`.
    """

    def __init__(self, path: Path, overwrite: bool = False) -> None:
        self.path = path
        flags = os.O_WRONLY | os.O_CREAT | os.O_CLOEXEC | (os.O_TRUNC if overwrite else os.O_EXCL)
        with write_errors(path, SessionError):
            try:
                self._fd = os.open(path, flags, 0o644)
            except FileExistsError:
                raise SessionError(f"{path}: already exists; refusing to replace it") from None
        self._position = 0
        self.broken = False

    def write(self, data: bytes) -> int:
        if self.broken:
            raise SessionError(f"{self.path}: cannot be written after an earlier write failed")
        view = memoryview(data)
        try:
            with write_errors(self.path, SessionError):
                while view:
                    written = os.write(self._fd, view)
                    view = view[written:]
        except SessionError:
            self.broken = True
            raise
        self._position += len(data)
        return len(data)

    def tell(self) -> int:
        return self._position

    def flush(self) -> None:
        pass

    def close(self) -> None:
        os.close(self._fd)


@dataclass
class TopicStats:
    type_name: str
    count: int = 0
    gaps: int = 0  # sequence numbers skipped
    next_sequence: int | None = None
    qos_profiles: list[dict[str, Any]] = field(default_factory=list)
    first: int | None = None  # ns, log time of the first message
    last: int = 0


def rosbag2_metadata(topics: dict[str, TopicStats], files: list[str], custom: dict[str, str] | None = None) -> dict:
    """The rosbag2 bag information (version 9) for `topics` written into `files` (names relative to the bag)."""
    firsts = [s.first for s in topics.values() if s.first is not None]
    start = min(firsts) if firsts else 0
    end = max((s.last for s in topics.values()), default=0)
    count = sum(s.count for s in topics.values())
    duration = max(0, end - start)
    return {
        "version": 9,
        "storage_identifier": "mcap",
        "duration": {"nanoseconds": duration},
        "starting_time": {"nanoseconds_since_epoch": start},
        "message_count": count,
        "topics_with_message_count": [
            {
                "topic_metadata": {
                    "name": topic,
                    "type": s.type_name,
                    "serialization_format": "cdr",
                    "offered_qos_profiles": s.qos_profiles,
                    "type_description_hash": type_hash(s.type_name),
                },
                "message_count": s.count,
            }
            for topic, s in topics.items()
        ],  # fmt: skip
        "compression_format": "",
        "compression_mode": "",
        "relative_file_paths": list(files),
        "files": [
            {
                "path": name,
                "starting_time": {"nanoseconds_since_epoch": start},
                "duration": {"nanoseconds": duration},
                "message_count": count,
            }
            for name in files
        ],  # fmt: skip
        "custom_data": dict(custom or {}),
        "ros_distro": "kilted",
    }


def rosbag2_yaml(information: dict) -> str:
    """A bag's information as rosbag2 writes it: `rosbag2_bagfile_information:` and the mapping."""
    return yaml.safe_dump({"rosbag2_bagfile_information": information}, sort_keys=False)


class SessionWriter:
    """Writes a session: `add_topic`, then `write` serialized messages, then `close`.

    `path` follows `recording_target`'s rule (NAME.mcap one file, another new name a bag
    folder); `overwrite` replaces an existing file or bag. The output's OS lock is held from
    the check to `close`, so a second writer (another process) refuses before writing.
    `compression` (one of COMPRESSIONS) compresses each chunk as it closes; chunks still go to
    the OS one by one, each with the CRC of its uncompressed records, so `recover` salvages a
    killed compressed recording chunk by chunk as well.
    """

    def __init__(
        self,
        path: str | Path,
        scene_yaml: str = "",
        chunk_size: int = CHUNK_SIZE,
        namespace: str = "/",
        overwrite: bool = False,
        compression: str = "none",
    ) -> None:
        from contextlib import ExitStack

        if compression not in _COMPRESSION_TYPES:
            raise ValueError(f"compression {compression!r}: one of {', '.join(COMPRESSIONS)}")

        recording_target(path, overwrite, SessionError)  # a name that cannot be recorded is refused before locking
        self._hold = ExitStack()
        self._hold.enter_context(hold_output(path, SessionError))
        try:
            self.target = recording_target(path, overwrite, SessionError)
            if self.target.bag is not None:
                with write_errors(self.target.bag, SessionError):
                    if self.target.bag.is_dir():
                        _clear_bag(self.target.bag)
                    else:
                        self.target.bag.mkdir()
            self._file = _Unbuffered(self.target.mcap, overwrite)
        except BaseException:
            self._hold.close()
            raise
        self.path = self.target.name
        self._writer = Writer(self._file, chunk_size=chunk_size, compression=_COMPRESSION_TYPES[compression])
        self._writer.start(profile="ros2", library=f"granchain {__version__}")
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self.topics: dict[str, TopicStats] = {}
        self.scene_yaml = scene_yaml
        self.namespace = namespace
        self.closed = False
        # Written at once (outside chunks): even a killed recording says what it is.
        self._writer.add_metadata("granchain", {"scene": scene_yaml, "version": __version__, "namespace": namespace})

    @property
    def broken(self) -> bool:
        """Whether a write failed (a full disk): what was written before stays in the file, for `recover`."""
        return self._file.broken

    def add_metadata(self, name: str, data: dict[str, str]) -> None:
        """A metadata record `name` (text keys and values), e.g. the instruments' settings of the run."""
        if not self.closed:
            self._writer.add_metadata(name, {str(k): str(v) for k, v in data.items()})

    def add_topic(self, topic: str, type_name: str, qos_profiles: list[dict[str, Any]]) -> None:
        if topic in self._channels:
            return
        if type_name not in self._schemas:
            self._schemas[type_name] = self._writer.register_schema(
                name=type_name, encoding="ros2msg", data=schema_text(type_name).encode()
            )
        metadata = {"offered_qos_profiles": qos_yaml(qos_profiles)}
        digest = type_hash(type_name)
        if digest:
            metadata["topic_type_hash"] = digest
        self._channels[topic] = self._writer.register_channel(
            topic=topic, message_encoding="cdr", schema_id=self._schemas[type_name], metadata=metadata
        )
        self.topics[topic] = TopicStats(type_name, qos_profiles=list(qos_profiles))

    def write(self, topic: str, data: bytes, log_time: int, publish_time: int, sequence: int | None = None) -> None:
        """One serialized (CDR) message; `sequence` (the message's own block number) is checked for gaps."""
        stats = self.topics[topic]
        if sequence is not None:
            if stats.next_sequence is not None and sequence != stats.next_sequence:
                stats.gaps += max(0, sequence - stats.next_sequence)
            stats.next_sequence = sequence + 1
        stats.count += 1
        stats.first = log_time if stats.first is None else min(stats.first, log_time)
        stats.last = max(stats.last, log_time)
        self._writer.add_message(self._channels[topic], log_time=log_time, data=data, publish_time=publish_time,
                                 sequence=stats.count - 1)  # fmt: skip

    def gaps(self) -> dict[str, int]:
        return {topic: s.gaps for topic, s in self.topics.items()}

    def close(self) -> None:
        """Write the metadata records and the summary (and a bag's metadata.yaml); the session is complete after this.

        After a failed write (a full disk) nothing more is written: the file is left as it is,
        unfinished, and `granchain recover` salvages its complete chunks.
        """
        if self.closed:
            return
        self.closed = True
        try:
            if self._file.broken:
                return
            self._writer.add_metadata("granchain_recording", {"gaps": yaml.safe_dump(self.gaps(), sort_keys=True)})
            information = rosbag2_metadata(self.topics, [self.target.mcap.name], {"granchain_version": __version__})
            self._writer.add_metadata("rosbag2", {"serialized_metadata": rosbag2_yaml(information)})
            self._writer.finish()
            if self.target.metadata is not None:
                write_atomic(self.target.metadata, rosbag2_yaml(information), error=SessionError)
        finally:
            self._file.close()
            self._hold.close()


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
        out = [f"{kind} {self.path}: {state}, {writer}, {self.duration:.3f} s of messages"]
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
        if self.scene:
            out.append("stored scene:")
            out.extend("  " + line for line in self.scene.splitlines())
        return out


def _open(path: str | Path) -> Path:
    path = Path(path)
    if not path.is_file():
        raise SessionError(f"{path}: no such file")
    return path


def session_files(path: str | Path) -> list[Path]:
    """The MCAP files of a session: the file itself, or a bag folder's files in the order its metadata.yaml lists.

    A folder without metadata.yaml (a bag whose recording was killed, or not a bag), a bag
    stored otherwise than in MCAP, or a listed file that is missing is a `SessionError`.
    """
    path = Path(path)
    if not path.is_dir():
        if not path.exists():
            raise SessionError(f"{path}: no such file or bag folder")
        return [_open(path)]
    metadata = path / BAG_METADATA
    if not metadata.is_file():
        first = sorted(path.glob("*.mcap"))
        hint = f"; `granchain recover {first[0]} salvaged.mcap` salvages it" if first else ""
        raise SessionError(f"{path}: is a folder without {BAG_METADATA} (an unfinished bag, or not a bag){hint}")
    try:
        info = yaml.safe_load(metadata.read_text())["rosbag2_bagfile_information"]
        storage = str(info.get("storage_identifier", "mcap"))
        names = [str(n) for n in info["relative_file_paths"]]
    except (OSError, yaml.YAMLError, TypeError, KeyError, AttributeError, UnicodeDecodeError):
        raise SessionError(f"{metadata}: is not a rosbag2 metadata file (rosbag2_bagfile_information with "
                           "relative_file_paths)") from None  # fmt: skip
    if storage != "mcap":
        raise SessionError(f"{path}: is a bag stored as {storage!r}; granchain reads MCAP bags (storage mcap) only")
    if not names:
        raise SessionError(f"{metadata}: lists no files")
    files = []
    for name in names:
        file = path / name
        if not file.is_file():
            alternative = path / Path(name).name  # rosbag2 of some releases lists paths with the bag's name
            if not alternative.is_file():
                raise SessionError(f"{path}: its {BAG_METADATA} lists {name}, which is not in the folder")
            file = alternative
        files.append(file)
    return files


def _bytes(n: int) -> str:
    return f"{n} byte" if n == 1 else f"{n} bytes"


def _one_line(exc: BaseException) -> str:
    return " ".join(f"{exc.__class__.__name__}: {exc}".split())


def _check_whole(path: Path, f: BinaryIO) -> None:
    """Refuse, naming `path`, a file that is not a finished MCAP: no magic, cut short, no footer."""
    size = os.fstat(f.fileno()).st_size
    if size == 0:
        raise SessionError(f"{path}: is empty")
    f.seek(0)
    head = f.read(len(MAGIC))
    if head != MAGIC:
        if MAGIC.startswith(head):
            raise SessionError(f"{path}: is cut short ({_bytes(size)}): an MCAP file starts with {len(MAGIC)} bytes "
                               "of magic")  # fmt: skip
        raise SessionError(f"{path}: is not an MCAP file (it does not start with the MCAP magic)")
    if size < _SMALLEST_FINISHED:
        raise SessionError(f"{path}: is cut short ({size} bytes, a finished MCAP file has at least "
                           f"{_SMALLEST_FINISHED}); try `granchain recover`")  # fmt: skip
    f.seek(size - len(MAGIC))
    if f.read(len(MAGIC)) != MAGIC:
        raise SessionError(f"{path}: has no MCAP footer: an unfinished (killed) recording or a file cut short; "
                           "try `granchain recover`")  # fmt: skip
    f.seek(0)


def _schema_problem(channel: Any, schemas: dict[int, Any]) -> str:
    """Why a channel's messages cannot be decoded as ROS 2 messages ("" : they can)."""
    if channel.schema_id == 0:
        return "has no schema (schema id 0); every granchain topic names its message type"
    if channel.schema_id not in schemas:
        return f"refers to schema {channel.schema_id}, which the file does not hold; try `granchain recover`"
    schema = schemas[channel.schema_id]
    if channel.message_encoding != "cdr":
        return f"is encoded as {channel.message_encoding!r}, not CDR"
    if schema.encoding not in ("ros2msg", "ros2idl") or schema.name.count("/") != 2:
        return f"has a schema {schema.name!r} of encoding {schema.encoding!r}, not a ROS 2 message type"
    return ""


def _check_schemas(path: Path, summary: Any) -> None:
    for channel in summary.channels.values():
        if channel.schema_id == 0 or channel.schema_id not in summary.schemas:
            problem = _schema_problem(channel, summary.schemas)
            raise SessionError(f"{path}: channel {channel.id} ({channel.topic}) {problem}")


def _read_summary(path: Path, strict: bool) -> tuple[Any, dict[str, dict[str, str]], str]:
    try:
        with open(path, "rb") as f:
            _check_whole(path, f)
            reader = make_reader(f)
            header = reader.get_header()
            summary = reader.get_summary()
            if summary is None:
                raise SessionError(f"{path}: has no summary (an unfinished recording? try `granchain recover`)")
            if strict:
                _check_schemas(path, summary)
            metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
    except SessionError:
        raise
    except Exception as exc:  # any failure to parse a hostile file: McapError, struct.error, EOF, bad UTF-8 ...
        raise SessionError(f"{path}: is not a readable MCAP file ({_one_line(exc)}); try `granchain recover`") from None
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
                data = _chunk_data(_parse(Opcode.CHUNK, record[9:]))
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
    except _Damaged as exc:
        raise SessionError(f"{path}: {exc} (the file is damaged); `granchain recover` copies the intact "
                           "chunks") from None  # fmt: skip
    except CRCValidationError:
        raise SessionError(f"{path}: a chunk fails its CRC check (the file is damaged); `granchain recover` "
                           "copies the intact chunks") from None  # fmt: skip
    except (OSError, McapError, struct.error, ValueError) as exc:
        raise SessionError(f"{path}: is not a readable MCAP file ({_one_line(exc)}); try `granchain recover`") from None
    return sizes


class _StrictStream(ReadDataStream):
    """A ReadDataStream over one record's bytes that refuses to read past them (a damaged length)."""

    def read(self, length: int) -> bytes:
        if length < 0:
            raise EndOfFile()
        data = super().read(length)
        if len(data) != length:
            raise EndOfFile()
        return data


def _strict(data: bytes) -> _StrictStream:
    return _StrictStream(io.BytesIO(data))


_READERS: dict[int, Callable[[ReadDataStream, int], Any]] = {
    Opcode.HEADER: lambda s, n: Header.read(s),
    Opcode.FOOTER: lambda s, n: Footer.read(s),
    Opcode.SCHEMA: lambda s, n: Schema.read(s),
    Opcode.CHANNEL: lambda s, n: Channel.read(s),
    Opcode.MESSAGE: lambda s, n: Message.read(s, n),
    Opcode.CHUNK: lambda s, n: Chunk.read(s),
    Opcode.MESSAGE_INDEX: lambda s, n: MessageIndex.read(s),
    Opcode.CHUNK_INDEX: lambda s, n: ChunkIndex.read(s),
    Opcode.ATTACHMENT: lambda s, n: Attachment.read(s),
    Opcode.ATTACHMENT_INDEX: lambda s, n: AttachmentIndex.read(s),
    Opcode.STATISTICS: lambda s, n: Statistics.read(s),
    Opcode.METADATA: lambda s, n: Metadata.read(s),
    Opcode.METADATA_INDEX: lambda s, n: MetadataIndex.read(s),
    Opcode.SUMMARY_OFFSET: lambda s, n: SummaryOffset.read(s),
    Opcode.DATA_END: lambda s, n: DataEnd.read(s),
}
_CHUNK_RECORDS = (Opcode.SCHEMA, Opcode.CHANNEL, Opcode.MESSAGE)
#: Largest chunk (uncompressed) or record read [bytes]; a larger length is taken for damage.
_RECORD_LIMIT = 1 << 32
# Records reading may go on at after damage: a chunk (checked by its CRC), metadata, the data end and the
# footer (checked by parsing, and by what follows them). Never a schema, channel or message record: an
# uncompressed chunk holds those as they are, and a damaged chunk's must not be read as standalone records.
_RESYNC_OPCODES = re.compile(
    b"[" + re.escape(bytes([Opcode.CHUNK, Opcode.METADATA, Opcode.DATA_END, Opcode.FOOTER])) + b"]"
)
_SUMMARY_OPCODES = (Opcode.SCHEMA, Opcode.CHANNEL, Opcode.STATISTICS, Opcode.CHUNK_INDEX, Opcode.ATTACHMENT_INDEX,
                    Opcode.METADATA_INDEX, Opcode.SUMMARY_OFFSET, Opcode.FOOTER)  # fmt: skip
_DATA_OPCODES = (Opcode.CHUNK, Opcode.METADATA, Opcode.ATTACHMENT, Opcode.DATA_END, Opcode.FOOTER)


class _Damaged(Exception):
    """A record or chunk that cannot be trusted (why in the message)."""


def _parse(opcode: int, content: bytes, exact: bool = False) -> Any:
    """The record `content` holds; `_Damaged` when it does not parse within its length (or, `exact`, fill it)."""
    stream = _strict(content)
    try:
        record = _READERS[opcode](stream, len(content))
    except (McapError, struct.error, UnicodeDecodeError, ValueError, KeyError, OverflowError) as exc:
        raise _Damaged(f"unreadable {Opcode(opcode).name.lower()} record ({_one_line(exc)})") from None
    if exact and stream.count != len(content):
        raise _Damaged(f"{Opcode(opcode).name.lower()} record does not fill its length")
    return record


def _chunk_contents(chunk: Chunk) -> list[Any]:
    """The schema, channel and message records of an intact chunk; `_Damaged` for a bad CRC or contents."""
    data = _chunk_data(chunk)
    records, position = [], 0
    while position < len(data):
        if position + 9 > len(data):
            raise _Damaged("chunk ends inside a record header")
        opcode, length = struct.unpack_from("<BQ", data, position)
        end = position + 9 + length
        if end > len(data):
            raise _Damaged("a record runs past the end of its chunk")
        if opcode in _CHUNK_RECORDS:
            records.append(_parse(opcode, data[position + 9 : end]))
        position = end
    return records


def _chunk_data(chunk: Chunk) -> bytes:
    """The records of an intact chunk, decompressed and CRC-checked; `_Damaged` when they are not intact."""
    if chunk.uncompressed_size > _RECORD_LIMIT:
        raise _Damaged(f"chunk announces {chunk.uncompressed_size} bytes")
    try:
        if chunk.compression == "":
            data = chunk.data
        elif chunk.compression == "zstd":
            import zstandard

            data = zstandard.ZstdDecompressor().decompress(chunk.data, max_output_size=chunk.uncompressed_size)
        elif chunk.compression == "lz4":
            import lz4.frame

            data = lz4.frame.decompress(chunk.data)
        else:
            raise _Damaged(f"chunk compression {chunk.compression!r} is unknown")
    except _Damaged:
        raise
    except Exception as exc:  # a damaged compressed stream: each library raises its own error
        raise _Damaged(f"chunk does not decompress ({_one_line(exc)})") from None
    if len(data) != chunk.uncompressed_size:
        raise _Damaged(f"chunk holds {len(data)} bytes, its header says {chunk.uncompressed_size}")
    if chunk.uncompressed_crc != 0 and zlib.crc32(data) != chunk.uncompressed_crc:
        raise _Damaged("chunk fails its CRC check")
    return data


@dataclass
class ScanReport:
    """What reading a (possibly damaged) MCAP file record by record found."""

    path: Path
    size: int = 0  # bytes
    chunks: int = 0  # chunks read intact (their CRC checked where the file has one)
    unverified_chunks: int = 0  # of those, chunks written without a CRC (nothing to check them against)
    damaged_chunks: int = 0  # chunks skipped: CRC mismatch, bad compression or contents, unreadable header
    damaged_records: int = 0  # records outside chunks skipped as unreadable
    skipped_bytes: int = 0  # bytes passed over after damage, looking for the next intact record
    tail_bytes: int = 0  # bytes at the end that hold no complete record (the file was cut there)
    complete: bool = False  # the footer and the closing magic were read
    position: int = 0  # offset of the record (or chunk) last read
    in_chunk: bool = False  # whether the records last read came from inside a chunk (checked by its CRC)
    problems: list[str] = field(default_factory=list)  # "offset N: what" for each damaged place (the first 20)

    def note(self, offset: int, problem: str) -> None:
        if len(self.problems) < 20:
            self.problems.append(f"byte {offset}: {problem}")


class _Scanner:
    """Reads an MCAP file's records in order, skipping (and counting) damaged chunks and records."""

    def __init__(self, f: BinaryIO, report: ScanReport) -> None:
        self.f, self.report = f, report
        self.size = report.size

    def header(self, position: int) -> tuple[int, int] | None:
        """(opcode, length) of a plausible record header at `position`: a known opcode, within the file."""
        if position + 9 > self.size:
            return None
        self.f.seek(position)
        opcode, length = struct.unpack("<BQ", self.f.read(9))
        known = opcode in _READERS or opcode >= 0x80  # 0x80-0xff: private records, skipped by length
        if not known or length > _RECORD_LIMIT or position + 9 + length > self.size:
            return None
        return opcode, length

    def genuine(self, position: int) -> bool:
        """Whether a record that can be trusted starts at `position` (used to find one after damage)."""
        found = self.header(position)
        if found is None:
            return False
        opcode, length = found
        end = position + 9 + length
        try:
            if opcode == Opcode.CHUNK:
                chunk = _parse(opcode, self.f.read(length), exact=True)
                if chunk.uncompressed_crc == 0:
                    return False  # nothing to check it against
                _chunk_contents(chunk)
                return True
            if opcode == Opcode.FOOTER:
                return length == 20 and end + len(MAGIC) == self.size
            if opcode == Opcode.DATA_END:
                following = self.header(end)
                return length == 4 and following is not None and following[0] in _SUMMARY_OPCODES
            if opcode == Opcode.METADATA:
                record = _parse(opcode, self.f.read(length), exact=True)
                following = self.header(end)
                return record.name.isprintable() and following is not None and following[0] in _DATA_OPCODES
        except _Damaged:
            return False
        return False

    def resync(self, start: int) -> int | None:
        """The offset of the next trustworthy record at or after `start`, or None."""
        block = 1 << 20
        position = start
        while position < self.size:
            self.f.seek(position)
            data = self.f.read(block)
            for candidate in _RESYNC_OPCODES.finditer(data):
                if self.genuine(position + candidate.start()):
                    return position + candidate.start()
            position += block
        return None

    def damaged(self, position: int, opcode: int, problem: str, end: int) -> int | None:
        """Count damage at the record at `position` (ending at `end` by its header); where to read on (None: nowhere).

        Reading goes on after the damaged record when a trustworthy record follows it (only its contents were
        damaged), else at the next trustworthy record found after its start (its length was damaged too).
        """
        if opcode == Opcode.CHUNK:
            self.report.damaged_chunks += 1
        else:
            self.report.damaged_records += 1
        self.report.note(position, problem)
        following = end if end < self.size and self.genuine(end) else self.resync(position + 1)
        if following is None:
            self.report.tail_bytes += self.size - position
        else:
            self.report.skipped_bytes += following - position
        return following

    def records(self) -> Iterator[Any]:
        report, f = self.report, self.f
        f.seek(0)
        head = f.read(len(MAGIC))
        if not head:
            raise SessionError(f"{report.path}: is empty; nothing to recover")
        if head != MAGIC:
            if MAGIC.startswith(head):
                raise SessionError(f"{report.path}: is cut short ({_bytes(report.size)}): an MCAP file starts with "
                                   f"{len(MAGIC)} bytes of magic; nothing to recover")  # fmt: skip
            raise SessionError(f"{report.path}: is not an MCAP file (it does not start with the MCAP magic)")
        position = len(MAGIC)
        while position < self.size:
            found = self.header(position)
            if found is None:
                following = self.resync(position + 1) if position + 9 <= self.size else None
                if following is None:
                    report.tail_bytes += self.size - position  # cut short inside this record
                    report.note(position, "the file ends inside this record (cut short)")
                    return
                f.seek(position)
                if f.read(1)[0] == Opcode.CHUNK:
                    report.damaged_chunks += 1
                else:
                    report.damaged_records += 1
                report.note(position, "a damaged record header (its length runs past the file, or no record starts)")
                report.skipped_bytes += following - position
                position = following
                continue
            opcode, length = found
            f.seek(position + 9)
            content = f.read(length)
            end = position + 9 + length
            if opcode not in _READERS:
                position = end  # a private record: skipped, as the MCAP specification says
                continue
            try:
                record = _parse(opcode, content)
                inner = _chunk_contents(record) if opcode == Opcode.CHUNK else None
            except _Damaged as exc:
                following = self.damaged(position, opcode, str(exc), end)
                if following is None:
                    return
                position = following
                continue
            report.position, report.in_chunk = position, inner is not None
            if inner is not None:
                report.chunks += 1
                report.unverified_chunks += record.uncompressed_crc == 0
                yield from inner
            else:
                yield record
            position = end
            if opcode == Opcode.FOOTER:
                f.seek(end)
                report.complete = f.read(len(MAGIC)) == MAGIC
                return


def iter_records(path: str | Path, report: ScanReport | None = None) -> Iterator[Any]:
    """Records of a (possibly damaged or truncated) MCAP file, in file order, for salvaging it.

    Each chunk's CRC is checked (where the file has one) and a damaged chunk is skipped whole;
    after damage, reading goes on at the next record that can be trusted (a chunk whose CRC
    holds, or a record that parses and is followed by another). Records inside intact chunks are
    yielded in place of their chunk. `report` (a `ScanReport`) counts what was read and skipped.
    A file that does not start with the MCAP magic is a `SessionError` naming it.
    """
    path = _open(path)
    with open(path, "rb") as f:
        report = report if report is not None else ScanReport(path)
        report.path, report.size = path, os.fstat(f.fileno()).st_size
        yield from _Scanner(f, report).records()


@dataclass
class Recovery:
    """What `recover` salvaged. Unpacks as ``messages, channels = recover(...)``."""

    source: Path
    target: Path
    messages: int  # messages copied
    channels: int  # channels (topics) copied
    scan: ScanReport
    lost_messages: int = 0  # messages of intact chunks whose channel or schema was lost with damaged data
    dropped_channels: int = 0  # channels without a readable schema (schema id 0, or the schema was lost)

    def __iter__(self) -> Iterator[int]:
        return iter((self.messages, self.channels))

    def lines(self) -> list[str]:
        """What was recovered and what was skipped, for the user."""
        scan = self.scan
        out = [f"recovered {self.messages} messages on {self.channels} topics from {self.source} into {self.target}"]
        skipped = []
        if scan.damaged_chunks:
            skipped.append(f"{scan.damaged_chunks} damaged chunk{'s' * (scan.damaged_chunks != 1)}")
        if scan.damaged_records:
            skipped.append(f"{scan.damaged_records} damaged record{'s' * (scan.damaged_records != 1)}")
        if scan.tail_bytes:
            skipped.append(f"{scan.tail_bytes} bytes of an incomplete end (the file was cut short)")
        if self.lost_messages:
            skipped.append(f"{self.lost_messages} messages whose channel or schema was lost")
        if self.dropped_channels:
            skipped.append(f"{self.dropped_channels} channels without a schema")
        out.append(f"  {scan.chunks} intact chunks copied" + (f"; skipped {', '.join(skipped)}" if skipped else ""))
        out.extend(f"  {p}" for p in scan.problems)
        return out


def _damaged_summary_start(path: Path) -> int | None:
    """Where the summary section starts when the footer has a summary CRC that fails (None: no such damage).

    Records in a damaged summary (schemas, channels) must not be taken for the ones the chunks lost.
    """
    try:
        with open(path, "rb") as f:
            size = os.fstat(f.fileno()).st_size
            footer = size - len(MAGIC) - 29
            if footer < len(MAGIC):
                return None
            f.seek(footer)
            opcode, length, start, offsets, crc = struct.unpack("<BQQQI", f.read(29))
            if opcode != Opcode.FOOTER or length != 20 or start == 0 or crc == 0 or not len(MAGIC) <= start < footer:
                return None
            f.seek(start)
            data = f.read(footer + 25 - start)  # the summary, then the footer up to its CRC
    except OSError:
        return None
    return start if zlib.crc32(data) != crc else None


def _recovery_source(source: str | Path) -> Path:
    """The MCAP file to salvage: `source` itself, or the one MCAP file of a bag folder (finished or not)."""
    path = Path(source)
    if not path.is_dir():
        return _open(path)
    files = sorted(path.glob("*.mcap"))
    if len(files) != 1:
        found = ", ".join(f.name for f in files) or "none"
        raise SessionError(f"{path}: recover salvages one MCAP file at a time; this folder holds {found}: give one")
    return files[0]


def recover(source: str | Path, target: str | Path) -> Recovery:
    """Copy the messages of every intact chunk (and the schemas, channels, metadata) into a new session.

    `source` is an MCAP file, or a bag folder holding one (a killed bag has no metadata.yaml).
    Damaged chunks (CRC mismatch, bad contents) are skipped and counted, reading goes on after
    them, and a file cut anywhere gives what precedes the cut. Schemas and channels come from
    anywhere in the file (data chunks or the summary), so messages are kept even when the
    chunk that first defined their channel was damaged. `target` follows `recording_target`'s
    rule (`NAME.mcap` one file, written atomically, so nothing is left under its name when
    recovery fails; another name a new bag folder). The salvage gets a rosbag2 record (and a
    bag its metadata.yaml) of what it holds. `target` must not be `source`. Returns a
    `Recovery`, which unpacks as (messages recovered, channels).
    """
    source = _recovery_source(source)
    target = Path(target)
    if target.exists() and not target.is_dir() and os.path.samefile(source, target):
        raise SessionError(f"{target}: is the file being recovered; give the recovered file another name")
    bag = None
    if not str(target).endswith(".mcap"):
        bag = recording_target(target, error=SessionError)
        if source.resolve().parent == bag.bag.resolve():
            raise SessionError(f"{target}: is the bag being recovered; give the recovered bag another name")
    schemas: dict[int, Schema] = {}
    channels: dict[int, Channel] = {}
    metadata: list[Metadata] = []
    scan = ScanReport(source)
    untrusted = _damaged_summary_start(source)
    if untrusted is not None:
        scan.note(untrusted, "the summary fails its CRC check: its schemas and channels are not used")
    for record in iter_records(source, scan):  # first pass: everything but the messages
        if untrusted is not None and not scan.in_chunk and scan.position >= untrusted:
            continue
        if isinstance(record, Schema):
            schemas.setdefault(record.id, record)
        elif isinstance(record, Channel):
            channels.setdefault(record.id, record)
        elif isinstance(record, Metadata):
            metadata.append(record)
    if not schemas and not channels and not metadata and scan.chunks == 0:
        raise SessionError(f"{source}: no intact MCAP record to recover")
    if bag is not None:
        with write_errors(bag.bag, SessionError):
            bag.bag.mkdir()
    file_target = bag.mcap if bag is not None else target
    try:
        with atomic_output(file_target, error=SessionError) as out:
            kept, lost, stats = _copy_salvage(source, out, schemas, channels, metadata, scan)
        if bag is not None:
            information = rosbag2_metadata(stats, [bag.mcap.name], {"granchain_version": __version__})
            write_atomic(bag.metadata, rosbag2_yaml(information), error=SessionError)
    except BaseException:
        if bag is not None:
            shutil.rmtree(bag.bag, ignore_errors=True)
        raise
    copied = sum(1 for c in channels.values() if c.schema_id in schemas)
    return Recovery(source, target, kept, copied, scan, lost_messages=lost,
                    dropped_channels=len(channels) - copied)  # fmt: skip


def _copy_salvage(
    source: Path, out: BinaryIO, schemas: dict, channels: dict, metadata: list, scan: ScanReport
) -> tuple[int, int, dict[str, TopicStats]]:
    """Write the salvage of `source` into `out`: (messages kept, messages lost, what each topic holds)."""
    writer = Writer(out, chunk_size=CHUNK_SIZE, compression=CompressionType.NONE)
    writer.start(profile="ros2", library=f"granchain {__version__} (recovered)")
    schema_ids = {sid: writer.register_schema(s.name, s.encoding, s.data) for sid, s in schemas.items()}
    channel_ids = {
        cid: writer.register_channel(c.topic, c.message_encoding, schema_ids[c.schema_id], dict(c.metadata))
        for cid, c in channels.items()
        if c.schema_id in schema_ids
    }
    stats: dict[str, TopicStats] = {}
    for cid, c in channels.items():
        if cid in channel_ids and c.topic not in stats:
            profiles = parse_qos_profiles(dict(c.metadata).get("offered_qos_profiles"))
            stats[c.topic] = TopicStats(schemas[c.schema_id].name, qos_profiles=profiles)
    kept = lost = 0
    for record in iter_records(source):  # second pass: the messages, in file order
        if isinstance(record, Message):
            if record.channel_id in channel_ids:
                writer.add_message(channel_ids[record.channel_id], record.log_time, record.data,
                                   record.publish_time, record.sequence)  # fmt: skip
                topic = stats[channels[record.channel_id].topic]
                topic.count += 1
                topic.first = record.log_time if topic.first is None else min(topic.first, record.log_time)
                topic.last = max(topic.last, record.log_time)
                kept += 1
            else:
                lost += 1
    for record in metadata:
        if record.name != "rosbag2":  # the source's own is of what it held: a new one below, of what was salvaged
            writer.add_metadata(record.name, dict(record.metadata))
    writer.add_metadata("granchain_recovery", {
        "recovered_from": str(source), "messages": str(kept), "intact_chunks": str(scan.chunks),
        "damaged_chunks": str(scan.damaged_chunks), "lost_messages": str(lost),
        "recovered_at": time.strftime("%Y-%m-%dT%H:%M:%S"),
    })  # fmt: skip
    information = rosbag2_metadata(stats, [Path(getattr(out, "name", "recovered.mcap")).name],
                                   {"granchain_version": __version__})  # fmt: skip
    writer.add_metadata("rosbag2", {"serialized_metadata": rosbag2_yaml(information)})
    writer.finish()
    return kept, lost, stats


@dataclass
class Skipped:
    """Messages of a session that were not passed on, per topic, and why (the first reason for each topic)."""

    counts: dict[str, int] = field(default_factory=dict)
    reasons: dict[str, str] = field(default_factory=dict)

    def add(self, topic: str, reason: str, count: int = 1) -> None:
        self.counts[topic] = self.counts.get(topic, 0) + count
        self.reasons.setdefault(topic, reason)

    def lines(self) -> list[str]:
        """One line per skipped topic: how many messages and why."""
        return [f"skipped {n} message{'s' * (n != 1)} of {topic}: {self.reasons[topic]}"
                for topic, n in sorted(self.counts.items())]  # fmt: skip

    def __bool__(self) -> bool:
        return bool(self.counts)


def iter_session_messages(
    path: str | Path, topics: list[str] | None = None, skipped: Skipped | None = None
) -> Iterator[tuple[str, str, int, int, bytes]]:
    """(topic, schema name, log time [ns], publish time [ns], serialized data), in log-time order per file.

    `path` is a session file or a bag folder (its files in order). Only finished, intact
    sessions are read: a file cut short, garbage or a chunk that fails its CRC check is a
    `SessionError` naming the file (`recover` salvages the intact part), never a message passed
    on as valid. A channel that cannot be decoded as ROS 2 CDR (no schema, a schema the file
    lacks, another encoding such as JSON) is a `SessionError` too, unless `skipped` is given:
    then its messages are counted there per topic and left out.
    """
    for file in session_files(path):
        try:
            with open(file, "rb") as f:
                _check_whole(file, f)
                reader = make_reader(f, validate_crcs=True)
                summary = reader.get_summary()
                if summary is not None and skipped is None:
                    _check_schemas(file, summary)
                schemas = summary.schemas if summary is not None else {}
                for schema, channel, message in reader.iter_messages(topics=topics, log_time_order=True):
                    if schema is not None:
                        schemas.setdefault(schema.id, schema)
                    problem = _schema_problem(channel, schemas)
                    if problem:
                        if skipped is None:
                            raise SessionError(f"{file}: channel {channel.id} ({channel.topic}) {problem}")
                        skipped.add(channel.topic, f"the channel {problem.split(';')[0]}")
                        continue
                    yield channel.topic, schema.name, message.log_time, message.publish_time, message.data
        except SessionError:
            raise
        except CRCValidationError:
            raise SessionError(f"{file}: a chunk fails its CRC check (the file is damaged); `granchain recover` "
                               "copies the intact chunks") from None  # fmt: skip
        except Exception as exc:  # any failure to parse a hostile file: McapError, struct.error, EOF, KeyError ...
            problem = _one_line(exc)
            raise SessionError(f"{file}: is not a readable MCAP file ({problem}); try `granchain recover`") from None

"""Writing a session: `SessionWriter`, chunk by chunk straight to the OS, so a killed recording keeps its chunks."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import yaml
from mcap.writer import CompressionType, Writer

from ... import __version__
from ...base.outputs import hold_output, write_atomic, write_errors
from .. import COMPRESSIONS
from .bags import TopicStats, clear_bag, recording_target, rosbag2_metadata, rosbag2_yaml
from .common import CHUNK_SIZE, SessionError
from .schemas import qos_yaml, schema_text, type_hash

_COMPRESSION_TYPES = {"none": CompressionType.NONE, "zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4}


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
                        clear_bag(self.target.bag)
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
        self.stamps: list[int] = []  # ns, the smallest and largest publish time (header stamp: simulated time)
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

    def write(self, topic: str, data: bytes, log_time: int, publish_time: int, sequence: int | None = None,
              span: tuple[int, int] | None = (-1, -1)) -> None:  # fmt: skip
        """One serialized (CDR) message; `sequence` (the message's own block number) is checked for gaps; `span`
        [ns] the simulated time the message covers (default: its publish time; None: it is stamped by a wall clock,
        /diagnostics, and left out of the record's simulated span)."""
        stats = self.topics[topic]
        if sequence is not None:
            if stats.next_sequence is not None and sequence != stats.next_sequence:
                stats.gaps += max(0, sequence - stats.next_sequence)
            stats.next_sequence = sequence + 1
        stats.count += 1
        stats.first = log_time if stats.first is None else min(stats.first, log_time)
        stats.last = max(stats.last, log_time)
        if span is not None:
            lo, hi = (publish_time, publish_time) if span == (-1, -1) else span
            self.stamps = [min(self.stamps[0], lo), max(self.stamps[1], hi)] if self.stamps else [lo, hi]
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
            recording = {"gaps": yaml.safe_dump(self.gaps(), sort_keys=True)}
            if self.stamps:  # the record's span in simulated time (the messages' stamps), apart from the wall clock's
                recording["simulated_start"], recording["simulated_end"] = (f"{t * 1e-9:.12g}" for t in self.stamps)
            self._writer.add_metadata("granchain_recording", recording)
            information = rosbag2_metadata(self.topics, [self.target.mcap.name], {"granchain_version": __version__})
            self._writer.add_metadata("rosbag2", {"serialized_metadata": rosbag2_yaml(information)})
            self._writer.finish()
            if self.target.metadata is not None:
                write_atomic(self.target.metadata, rosbag2_yaml(information), error=SessionError)
        finally:
            self._file.close()
            self._hold.close()

"""Reading finished, intact sessions strictly: the checks of a whole file and its schemas, and the messages."""

from __future__ import annotations

import os
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, BinaryIO

from mcap.reader import make_reader
from mcap.stream_reader import CRCValidationError

from .bags import session_files
from .common import MAGIC, SessionError, in_bytes, one_line

# Magic, header, data end, footer, magic: the least a finished MCAP file holds [bytes].
_SMALLEST_FINISHED = 8 + 9 + 8 + 9 + 4 + 9 + 20 + 8


def check_whole(path: Path, f: BinaryIO) -> None:
    """Refuse, naming `path`, a file that is not a finished MCAP: no magic, cut short, no footer."""
    size = os.fstat(f.fileno()).st_size
    if size == 0:
        raise SessionError(f"{path}: is empty")
    f.seek(0)
    head = f.read(len(MAGIC))
    if head != MAGIC:
        if MAGIC.startswith(head):
            raise SessionError(f"{path}: is cut short ({in_bytes(size)}): an MCAP file starts with {len(MAGIC)} bytes "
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


def schema_problem(channel: Any, schemas: dict[int, Any]) -> str:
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


def check_schemas(path: Path, summary: Any) -> None:
    for channel in summary.channels.values():
        if channel.schema_id == 0 or channel.schema_id not in summary.schemas:
            problem = schema_problem(channel, summary.schemas)
            raise SessionError(f"{path}: channel {channel.id} ({channel.topic}) {problem}")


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
                check_whole(file, f)
                reader = make_reader(f, validate_crcs=True)
                summary = reader.get_summary()
                if summary is not None and skipped is None:
                    check_schemas(file, summary)
                schemas = summary.schemas if summary is not None else {}
                for schema, channel, message in reader.iter_messages(topics=topics, log_time_order=True):
                    if schema is not None:
                        schemas.setdefault(schema.id, schema)
                    problem = schema_problem(channel, schemas)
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
            problem = one_line(exc)
            raise SessionError(f"{file}: is not a readable MCAP file ({problem}); try `granchain recover`") from None

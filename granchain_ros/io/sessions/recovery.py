"""Salvaging a damaged or unfinished session: `recover` copies every intact chunk's messages into a new session."""

from __future__ import annotations

import os
import shutil
import struct
import time
import zlib
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import BinaryIO

from mcap.opcode import Opcode
from mcap.records import Channel, Message, Metadata, Schema
from mcap.writer import CompressionType, Writer

from ... import __version__
from ...base.outputs import atomic_output, write_atomic, write_errors
from .bags import TopicStats, recording_target, rosbag2_metadata, rosbag2_yaml
from .common import CHUNK_SIZE, MAGIC, SessionError, open_file
from .scan import ScanReport, iter_records
from .schemas import parse_qos_profiles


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
        return open_file(path)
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
            data = dict(record.metadata)
            if record.name == "granchain_recording":  # its simulated span is the source's, not the salvage's
                data.pop("simulated_start", None)
                data.pop("simulated_end", None)
            writer.add_metadata(record.name, data)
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

"""Reading a possibly damaged MCAP file record by record, for salvaging it: damaged chunks and records are skipped
and counted, and reading goes on at the next record that can be trusted (`iter_records`, `ScanReport`)."""

from __future__ import annotations

import os
import re
import struct
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, BinaryIO

from mcap.opcode import Opcode

from .chunks import READERS, RECORD_LIMIT, Damaged, chunk_contents, parse_record
from .common import MAGIC, SessionError, in_bytes, open_file

# Records reading may go on at after damage: a chunk (checked by its CRC), metadata, the data end and the
# footer (checked by parsing, and by what follows them). Never a schema, channel or message record: an
# uncompressed chunk holds those as they are, and a damaged chunk's must not be read as standalone records.
_RESYNC_OPCODES = re.compile(
    b"[" + re.escape(bytes([Opcode.CHUNK, Opcode.METADATA, Opcode.DATA_END, Opcode.FOOTER])) + b"]"
)


_SUMMARY_OPCODES = (Opcode.SCHEMA, Opcode.CHANNEL, Opcode.STATISTICS, Opcode.CHUNK_INDEX, Opcode.ATTACHMENT_INDEX,
                    Opcode.METADATA_INDEX, Opcode.SUMMARY_OFFSET, Opcode.FOOTER)  # fmt: skip


_DATA_OPCODES = (Opcode.CHUNK, Opcode.METADATA, Opcode.ATTACHMENT, Opcode.DATA_END, Opcode.FOOTER)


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
        known = opcode in READERS or opcode >= 0x80  # 0x80-0xff: private records, skipped by length
        if not known or length > RECORD_LIMIT or position + 9 + length > self.size:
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
                chunk = parse_record(opcode, self.f.read(length), exact=True)
                if chunk.uncompressed_crc == 0:
                    return False  # nothing to check it against
                chunk_contents(chunk)
                return True
            if opcode == Opcode.FOOTER:
                return length == 20 and end + len(MAGIC) == self.size
            if opcode == Opcode.DATA_END:
                following = self.header(end)
                return length == 4 and following is not None and following[0] in _SUMMARY_OPCODES
            if opcode == Opcode.METADATA:
                record = parse_record(opcode, self.f.read(length), exact=True)
                following = self.header(end)
                return record.name.isprintable() and following is not None and following[0] in _DATA_OPCODES
        except Damaged:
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
                raise SessionError(f"{report.path}: is cut short ({in_bytes(report.size)}): an MCAP file starts with "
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
            if opcode not in READERS:
                position = end  # a private record: skipped, as the MCAP specification says
                continue
            try:
                record = parse_record(opcode, content)
                inner = chunk_contents(record) if opcode == Opcode.CHUNK else None
            except Damaged as exc:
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
    path = open_file(path)
    with open(path, "rb") as f:
        report = report if report is not None else ScanReport(path)
        report.path, report.size = path, os.fstat(f.fileno()).st_size
        yield from _Scanner(f, report).records()

"""MCAP records and chunks read from their bytes, strictly: a record that does not parse within its length, or a
chunk whose CRC, size or compression does not hold, is `Damaged`."""

from __future__ import annotations

import io
import struct
import zlib
from collections.abc import Callable
from typing import Any

from mcap.data_stream import ReadDataStream
from mcap.exceptions import EndOfFile, McapError
from mcap.opcode import Opcode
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

from .common import one_line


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


READERS: dict[int, Callable[[ReadDataStream, int], Any]] = {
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
RECORD_LIMIT = 1 << 32


class Damaged(Exception):
    """A record or chunk that cannot be trusted (why in the message)."""


def parse_record(opcode: int, content: bytes, exact: bool = False) -> Any:
    """The record `content` holds; `Damaged` when it does not parse within its length (or, `exact`, fill it)."""
    stream = _strict(content)
    try:
        record = READERS[opcode](stream, len(content))
    except (McapError, struct.error, UnicodeDecodeError, ValueError, KeyError, OverflowError) as exc:
        raise Damaged(f"unreadable {Opcode(opcode).name.lower()} record ({one_line(exc)})") from None
    if exact and stream.count != len(content):
        raise Damaged(f"{Opcode(opcode).name.lower()} record does not fill its length")
    return record


def chunk_contents(chunk: Chunk) -> list[Any]:
    """The schema, channel and message records of an intact chunk; `Damaged` for a bad CRC or contents."""
    data = chunk_data(chunk)
    records, position = [], 0
    while position < len(data):
        if position + 9 > len(data):
            raise Damaged("chunk ends inside a record header")
        opcode, length = struct.unpack_from("<BQ", data, position)
        end = position + 9 + length
        if end > len(data):
            raise Damaged("a record runs past the end of its chunk")
        if opcode in _CHUNK_RECORDS:
            records.append(parse_record(opcode, data[position + 9 : end]))
        position = end
    return records


def chunk_data(chunk: Chunk) -> bytes:
    """The records of an intact chunk, decompressed and CRC-checked; `Damaged` when they are not intact."""
    if chunk.uncompressed_size > RECORD_LIMIT:
        raise Damaged(f"chunk announces {chunk.uncompressed_size} bytes")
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
            raise Damaged(f"chunk compression {chunk.compression!r} is unknown")
    except Damaged:
        raise
    except Exception as exc:  # a damaged compressed stream: each library raises its own error
        raise Damaged(f"chunk does not decompress ({one_line(exc)})") from None
    if len(data) != chunk.uncompressed_size:
        raise Damaged(f"chunk holds {len(data)} bytes, its header says {chunk.uncompressed_size}")
    if chunk.uncompressed_crc != 0 and zlib.crc32(data) != chunk.uncompressed_crc:
        raise Damaged("chunk fails its CRC check")
    return data

"""Text input files read strictly: UTF-8 (a byte-order mark is skipped), binary and undecodable bytes refused.

Base layer: imports only `granchain_ros.base.errors`. Every refusal is one line naming the file, the
byte offset (and line) of the first bad byte and what is allowed; the error kind is the caller's
(a scene file raises `SceneError`, a vibrometer export `FileError`, ...).
"""

from __future__ import annotations

import codecs
import os
import stat
from pathlib import Path

from .errors import FileError, InputError

#: Largest text input read [bytes] unless the caller says otherwise (hand-written files are far smaller).
MAX_TEXT_BYTES = 64 * 1024 * 1024


def _line_of(data: bytes, offset: int) -> int:
    return data.count(b"\n", 0, offset) + 1


def decode_text(data: bytes, where: str, error: type[InputError] = FileError, utf16: bool = False) -> str:
    """`data` as text: UTF-8, with a leading byte-order mark skipped.

    Refused (as `error`, naming `where`): a NUL byte (a binary file), bytes that are not UTF-8
    (naming the byte offset and line of the first), and UTF-16/32 text unless `utf16` (then a
    UTF-16 file with its byte-order mark is decoded too).
    """
    if data.startswith(codecs.BOM_UTF8):
        data = data[len(codecs.BOM_UTF8) :]
    elif data.startswith((codecs.BOM_UTF32_LE, codecs.BOM_UTF32_BE)):
        raise error(f"{where}: is UTF-32 text; save it as UTF-8")
    elif data.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        if not utf16:
            raise error(f"{where}: is UTF-16 text; save it as UTF-8")
        try:
            text = data.decode("utf-16")
        except UnicodeDecodeError as exc:
            raise error(f"{where}: is not valid UTF-16 text: cannot decode byte offset {exc.start}") from None
        if "\0" in text:
            raise error(f"{where}: is a binary file, not text (a NUL character at character {text.index(chr(0))})")
        return text
    nul = data.find(b"\0")  # text never holds one; binary files nearly always do
    if nul >= 0:
        raise error(f"{where}: is a binary file, not text (a NUL byte at byte offset {nul})")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        bad = data[exc.start]
        raise error(
            f"{where}: is not UTF-8 text: byte 0x{bad:02x} at byte offset {exc.start} (line "
            f"{_line_of(data, exc.start)}) cannot be decoded; save the file as UTF-8"
        ) from None
    return text


def read_bytes(path: str | Path, error: type[InputError] = FileError, max_bytes: int = MAX_TEXT_BYTES) -> bytes:
    """The bytes of a regular file of at most `max_bytes`; a missing, unreadable or oversized file is an `error`."""
    path = Path(path)
    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise error(f"{path}: no such file") from None
    except OSError as exc:
        raise error(f"{path}: cannot be read ({exc.strerror})") from None
    if stat.S_ISDIR(info.st_mode):
        raise error(f"{path}: is a folder, not a file")
    if not stat.S_ISREG(info.st_mode):
        raise error(f"{path}: is not a regular file (a device, pipe or socket); give a file")
    try:
        with open(path, "rb") as f:
            data = f.read(max_bytes + 1)
    except OSError as exc:
        raise error(f"{path}: cannot be read ({exc.strerror})") from None
    if len(data) > max_bytes:
        raise error(f"{path}: is larger than {max_bytes} bytes, the most this kind of file may hold")
    return data


def read_text(
    path: str | Path, error: type[InputError] = FileError, max_bytes: int = MAX_TEXT_BYTES, utf16: bool = False
) -> str:
    """A text file read strictly (`read_bytes`, then `decode_text`)."""
    return decode_text(read_bytes(path, error, max_bytes), str(path), error, utf16=utf16)

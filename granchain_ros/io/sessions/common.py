"""What every part of a session file's handling shares: the error, the MCAP magic, the chunk size, one-line messages."""

from __future__ import annotations

from pathlib import Path

from ...base.errors import FileError

#: Chunk size [bytes] (before compression): small, so a killed recording loses little.
CHUNK_SIZE = 256 * 1024
MAGIC = b"\x89MCAP0\r\n"


class SessionError(FileError):
    """A session file that cannot be read as asked; the message names the file and what is wrong."""


def open_file(path: str | Path) -> Path:
    path = Path(path)
    if not path.is_file():
        raise SessionError(f"{path}: no such file")
    return path


def in_bytes(n: int) -> str:
    return f"{n} byte" if n == 1 else f"{n} bytes"


def one_line(exc: BaseException) -> str:
    return " ".join(f"{exc.__class__.__name__}: {exc}".split())

"""Paths read from inside a file: resolved relative to that file, checked for their kind before they are read.

A path written in a sweep, a launch file, lab.yaml or a bag's metadata means the same wherever the
command is started: a relative one starts at the folder of the file that names it. Before anything
reads it, it must be what the file says it is (a regular file, with the ending of its kind), and
where a file's paths must stay inside a folder (a bag's files inside the bag), one that leaves it
(`..`, an absolute path, a link out) is refused. A refusal names the key, the path and the kind
wanted; it never quotes what the wrong file holds.
"""

from __future__ import annotations

import os
import stat
from collections.abc import Sequence
from pathlib import Path

from .errors import InputError


def resolve_in_file(
    path: str | os.PathLike,
    folder: str | os.PathLike,
    key: str,
    kind: str,
    error: type[InputError],
    suffixes: Sequence[str] = (),
) -> Path:
    """`path` (as written in a file whose folder is `folder`) resolved and checked to be a regular file of `kind`.

    `suffixes`: the endings a file of this kind has (case-insensitive); none: any ending.
    """
    text = os.fspath(path)
    if not text:
        raise error(key, text, f"must name {kind}")
    if "\x00" in text:
        raise error(key, text, f"must be the path of {kind}")
    resolved = Path(text) if os.path.isabs(text) else Path(folder) / text
    if suffixes and not any(resolved.name.lower().endswith(s) for s in suffixes):
        raise error(key, text, f"must be {kind} (ending {', '.join(suffixes)})")
    try:
        info = resolved.stat()
    except FileNotFoundError:
        raise error(key, text, f"no such file ({resolved}); a relative path starts at the folder of the file "
                    "that names it") from None  # fmt: skip
    except OSError as exc:
        raise error(key, text, f"cannot be read ({exc.strerror or exc})") from None
    if stat.S_ISDIR(info.st_mode):
        raise error(key, text, f"is a folder, not {kind}")
    if not stat.S_ISREG(info.st_mode):
        raise error(key, text, f"is not a regular file (a device, pipe or socket), not {kind}")
    return resolved.resolve()


def inside(path: str | os.PathLike, folder: str | os.PathLike) -> bool:
    """Whether `path`, links followed, lies inside `folder` (links followed too)."""
    real, root = os.path.realpath(path), os.path.realpath(folder)
    return os.path.commonpath([real, root]) == root and real != root

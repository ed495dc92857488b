"""Measured tables kept in the docs: a command rewrites its own block of a Markdown file, stamped.

A block reads

    <!-- begin: granchain bench throughput -->
    _Measured by `granchain bench throughput --markdown docs/benchmarks.md` on ..., 2026-12-13._
    ...
    <!-- end: granchain bench throughput -->

Everything outside the markers is left as it is; a file without the block gets it appended.
"""

from __future__ import annotations

import os
import platform
import re
import shlex
import sys
import time
from pathlib import Path

from .. import __version__
from ..base.outputs import write_atomic


def machine() -> str:
    """The CPU model and core count of this machine, e.g. "Intel(R) Xeon(R) ... (2 cores)"."""
    model = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{model} ({os.cpu_count()} cores)"


def stamp(command: list[str]) -> str:
    """The line that says which command measured a block, where and when."""
    shown = shlex.join(["granchain", *command])
    return (f"_Measured by `{shown}` on {machine()}, {time.strftime('%Y-%m-%d')}, "
            f"granchain {__version__}._")  # fmt: skip


def write_block(path: str | Path, name: str, body: str, command: list[str] | None = None) -> Path:
    """Put `body` (stamped with `command`, default this process's arguments) between the markers of block `name`."""
    path = Path(path)
    begin, end = f"<!-- begin: {name} -->", f"<!-- end: {name} -->"
    block = f"{begin}\n{stamp(command if command is not None else sys.argv[1:])}\n\n{body.rstrip()}\n{end}"
    text = path.read_text() if path.exists() else ""
    pattern = re.compile(re.escape(begin) + r".*?" + re.escape(end), re.S)
    if pattern.search(text):
        text = pattern.sub(lambda _: block, text, count=1)
    else:
        text = (text.rstrip() + "\n\n" if text.strip() else "") + block + "\n"
    return write_atomic(path, text)

"""`granchain run` in a subprocess, for the tests (of every floor) that watch or stop a running graph."""

import subprocess
import sys

import pytest


def start_run(*args: str) -> subprocess.Popen:
    """Start `granchain run ...` in a subprocess and return once its graph is running (first progress line)."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "granchain_ros.cli", "run", *args],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    first = proc.stderr.readline()
    if not first.startswith("running "):
        proc.kill()
        pytest.fail(first + proc.stderr.read())
    return proc

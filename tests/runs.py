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


def wait_for_progress(proc: subprocess.Popen, at_least: float) -> float:
    """Read the run's progress lines (one per quarter when stderr is not a terminal, after the first) until one
    shows at least `at_least` percent, and return it: a state of the run, not a time. Fails if the run ends
    first, or reaches 100% (the caller wants it stopped while running)."""
    import re

    while True:
        line = proc.stderr.readline()
        if not line:
            pytest.fail(f"the run ended before its progress reached {at_least}%")
        shown = re.search(r"\] +([0-9.]+)%", line)
        if shown and float(shown.group(1)) >= at_least:
            if float(shown.group(1)) >= 100.0:
                pytest.fail(f"the run reached 100% before it could be stopped above {at_least}%")
            return float(shown.group(1))

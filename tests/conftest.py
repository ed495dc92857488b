import os

# DDS stays on the loopback interface in tests too.
os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
os.environ.setdefault("MPLBACKEND", "Agg")

import subprocess  # noqa: E402
import sys  # noqa: E402

import pytest  # noqa: E402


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


@pytest.fixture
def context():
    """A private rclpy context for nodes built inside a test."""
    import rclpy
    from rclpy.context import Context

    ctx = Context()
    rclpy.init(context=ctx)
    yield ctx
    rclpy.try_shutdown(context=ctx)

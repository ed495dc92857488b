import os

# DDS stays on the loopback interface in tests too.
os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
os.environ.setdefault("MPLBACKEND", "Agg")

import sys  # noqa: E402
from pathlib import Path  # noqa: E402

import pytest  # noqa: E402

# The helpers the floors' tests share, imported by their bare names from every folder: runs.py,
# independent_rig.py (tests/), make_rig and simulated_rig (tests/visa/).
TESTS = Path(__file__).resolve().parent
for folder in (TESTS / "visa", TESTS):
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))


@pytest.fixture
def context():
    """A private rclpy context for nodes built inside a test."""
    import rclpy
    from rclpy.context import Context

    ctx = Context()
    rclpy.init(context=ctx)
    yield ctx
    rclpy.try_shutdown(context=ctx)

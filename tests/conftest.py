import os

# DDS stays on the loopback interface in tests too.
os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
os.environ.setdefault("MPLBACKEND", "Agg")

# Under pytest-xdist (`make test` runs two workers) each worker's graphs get a DDS domain of their own, so the
# nodes two tests start at the same moment never discover each other. The modules with a domain fixture of their
# own (151-210 and 1-101, from the pid) keep theirs; the workers' defaults lie above those, at 211 and up.
if os.environ.get("PYTEST_XDIST_WORKER", "").startswith("gw"):
    os.environ["ROS_DOMAIN_ID"] = str(211 + int(os.environ["PYTEST_XDIST_WORKER"][2:]) % 4)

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

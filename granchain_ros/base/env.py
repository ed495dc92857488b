"""The process environment granchain runs in, set in one place by the entry points (never at import)."""

from __future__ import annotations

import os

#: Variables granchain sets when the user has not: DDS traffic stays on this machine, figures need no screen.
DEFAULTS: dict[str, str] = {
    "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
    "MPLBACKEND": "Agg",
}


def set_environment_defaults() -> None:
    """Set each of `DEFAULTS` that the environment does not already set.

    Called by every entry point (the `granchain` command, each node's executable) and before
    rclpy is initialised in-process, so DDS discovery stays on loopback unless the user says
    otherwise. numba's own cache default (beside the sources, or the user cache when they are
    not writable) is kept; `make` points NUMBA_CACHE_DIR into build/.
    """
    for name, value in DEFAULTS.items():
        os.environ.setdefault(name, value)

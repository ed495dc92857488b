"""Fast conversions between numpy arrays and ROS float64[] fields (no per-element Python work)."""

from __future__ import annotations

import array

import numpy as np
from builtin_interfaces.msg import Time


def to_field(x: np.ndarray) -> array.array:
    """A float64[] field value from an array (a memcpy, not a Python loop)."""
    out = array.array("d")
    out.frombytes(np.ascontiguousarray(x, dtype=np.float64).tobytes())
    return out


def from_field(field: array.array | list) -> np.ndarray:
    """A float64 array view of a received float64[] field."""
    if isinstance(field, array.array):
        return np.frombuffer(field, dtype=np.float64) if len(field) else np.zeros(0)
    return np.asarray(field, dtype=np.float64)


def stamp(seconds: float) -> Time:
    """builtin_interfaces/Time for a simulated time in seconds (rounded to the nanosecond)."""
    total = int(round(seconds * 1e9))
    return Time(sec=total // 1_000_000_000, nanosec=total % 1_000_000_000)


def seconds(t: Time) -> float:
    """Seconds of a builtin_interfaces/Time."""
    return t.sec + t.nanosec * 1e-9

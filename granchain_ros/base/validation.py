"""Checks shared by scenes, lab files, sweeps and node parameters; each failure names key, value and range.

Each check raises the `InputError` kind its caller names (`error`, a `SceneError` by default).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from .errors import InputError, SceneError
from .yaml_input import read_yaml


def number(
    value: Any,
    key: str,
    unit: str,
    low: float,
    high: float = math.inf,
    low_open: bool = True,
    error: type[InputError] = SceneError,
    high_open: bool = False,
) -> float:
    """`value` as a finite float in (low, high] (or [low, ... when not `low_open`, ... high) when `high_open`).

    Numeric strings count.
    """
    if isinstance(value, str):
        try:
            value = float(value)
        except ValueError:
            pass
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise error(key, value, f"must be a number in {unit}")
    x = float(value)
    bracket = "(" if low_open else "["
    upper = "inf)" if math.isinf(high) else f"{high:g}" + (")" if high_open else "]")
    allowed = f"must be a finite number in {bracket}{low:g}, {upper} {unit}".rstrip()
    too_high = x >= high if high_open else x > high
    if not math.isfinite(x) or too_high or (x <= low if low_open else x < low):
        raise error(key, value, allowed)
    return x


def whole_number(value: Any, key: str, low: int, high: int, error: type[InputError] = SceneError) -> int:
    """`value` as an int in [low, high] (a float such as 3.0 counts)."""
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    if isinstance(value, bool) or not isinstance(value, int):
        raise error(key, value, f"must be a whole number from {low} to {high}")
    if not low <= value <= high:
        raise error(key, value, f"must be a whole number from {low} to {high}")
    return value


def read_yaml_file(path: str | Path, key: str, error: type[InputError] = SceneError) -> Any:
    """Parse a YAML file strictly (`granchain_ros.base.yaml_input`): one `error` line naming the file and the problem.

    A missing file names `key` too (the option or key that gave the path).
    """
    if not Path(path).exists():
        raise error(key, str(path), "cannot read: No such file or directory")
    return read_yaml(path, error)

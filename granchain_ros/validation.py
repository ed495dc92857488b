"""Checks shared by scenes and node parameters; each failure is a `SceneError` naming key, value and range."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from .errors import SceneError


def number(
    value: Any,
    key: str,
    unit: str,
    low: float,
    high: float = math.inf,
    low_open: bool = True,
) -> float:
    """`value` as a finite float in (low, high] (or [low, high] when not `low_open`); numeric strings count."""
    if isinstance(value, str):
        try:
            value = float(value)
        except ValueError:
            pass
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise SceneError(key, value, f"must be a number in {unit}")
    x = float(value)
    bracket = "(" if low_open else "["
    upper = "inf)" if math.isinf(high) else f"{high:g}]"
    allowed = f"must be a finite number in {bracket}{low:g}, {upper} {unit}".rstrip()
    if not math.isfinite(x) or x > high or (x <= low if low_open else x < low):
        raise SceneError(key, value, allowed)
    return x


def whole_number(value: Any, key: str, low: int, high: int) -> int:
    """`value` as an int in [low, high] (a float such as 3.0 counts)."""
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    if isinstance(value, bool) or not isinstance(value, int):
        raise SceneError(key, value, f"must be a whole number from {low} to {high}")
    if not low <= value <= high:
        raise SceneError(key, value, f"must be a whole number from {low} to {high}")
    return value


def read_yaml_file(path: str | Path, key: str) -> Any:
    """Parse a YAML file (safe loader); an unreadable or malformed file is a `SceneError` naming `key` and the path."""
    import yaml

    try:
        text = Path(path).read_text()
    except OSError as exc:
        raise SceneError(key, str(path), f"cannot read: {exc.strerror}") from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise SceneError(key, str(path), f"not valid YAML: {exc}") from None

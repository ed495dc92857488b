"""TARGET.yaml: what a design must emit, what it may not do, and where to look (read strictly, key by key).

    scene: paper-6                 # base scene: built-in name or a scene YAML (relative to this file); --scene wins
    duration: 600.0e-6             # optional: the base scene's
    target:
      order: 5                     # the lowest line at f/k and impulses every k periods; or
      # period: {value: 68.5e-6, tolerance: 0.05}   # the impulse period [s], within a fraction
      peak: {min: 0.3}             # the last sphere's peak velocity [m/s]: min, max or both
      band:                        # optional: the largest impulse's spectrum [Hz] (analysis/band.py): centre
        centre: {min: 40.0e3, max: 46.0e3}   # and/or width, each min, max or both; centre: where it peaks
        width: {max: 49.0e3}                 # its -6 dB width (from the lowest to the highest half-amplitude point)
      sustained: false             # true: the train must repeat over the drive's last 12 periods (a long drive)
    constraints:
      elastic: true                # every contact (horn and wall included) below the onset of yield
      max_tip_amplitude: 3.0e-6    # m, the most the horn can do
    search:                        # a number: fixed; [lo, hi]: a range; {set: [a, b, ...]}: a set
      spheres: [6, 12]
      radius: 0.5e-3
      material: chrome_steel       # a name of the materials table, or a list of names
      wall: acrylic
      precompression: [0.006, 0.03]
      damping: 0.32
      tip_amplitude: [0.2e-6, 3.0e-6]
      cycles: 20
      frequency: 73.0e3
    robustness: {amplitude: 0.1, precompression: 0.2}   # fractions the drive and the precompression may move by

Every refusal is one `TargetError` line naming the key, the value and what is allowed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ...base.errors import InputError, shown
from ...base.validation import read_yaml_file
from ...physics.materials import MATERIALS


class TargetError(InputError):
    """A target file holds a value that cannot be used."""

    label = "target error"


_TOP = ("scene", "duration", "target", "constraints", "search", "robustness", "round")
_TARGET = ("order", "period", "peak", "band", "sustained")
_BAND = ("centre", "width")
_CONSTRAINTS = ("elastic", "max_tip_amplitude")
#: search key: (scene key, unit, lowest, highest, whole numbers)
SEARCH_KEYS: dict[str, tuple[str, str, float, float, bool]] = {
    "spheres": ("chain.spheres", "", 1, 1000, True),
    "radius": ("chain.radius", "m", 1e-6, 0.1, False),
    "precompression": ("precompression", "N", 0.0, 1000.0, False),
    "damping": ("damping", "N s/m", 0.0, 1000.0, False),
    "tip_amplitude": ("horn.drive.amplitude", "m", 1e-9, 1e-3, False),
    "cycles": ("horn.drive.cycles", "", 1, 10000, True),
    "frequency": ("horn.drive.frequency", "Hz", 1.0, 1e8, False),
}
MATERIAL_KEYS = {"material": "chain.material", "wall": "wall.material"}


@dataclass(frozen=True)
class Axis:
    """One searched (or fixed) scene key: `values` for a set, `low`..`high` for a range."""

    name: str
    key: str  # the dotted scene key
    values: tuple = ()
    low: float | None = None
    high: float | None = None
    whole: bool = False

    @property
    def fixed(self) -> Any:
        """The value when the axis holds one, else None."""
        if self.low is None and len(self.values) == 1:
            return self.values[0]
        if self.low is not None and self.low == self.high:
            return int(self.low) if self.whole else self.low
        return None


@dataclass
class Target:
    """A checked target file."""

    scene: str
    order: int | None
    period: float | None
    period_tolerance: float
    peak_min: float | None
    peak_max: float | None
    sustained: bool
    elastic: bool
    max_tip_amplitude: float | None
    axes: list[Axis]
    robust_amplitude: float
    robust_precompression: float
    duration: float | None = None
    round: int | None = None
    path: str = ""
    raw: dict = field(default_factory=dict)
    band: dict[str, tuple[float | None, float | None]] = field(default_factory=dict)  # centre/width: (min, max) Hz

    def describe(self) -> str:
        parts = [
            f"f/{self.order}" if self.order else f"period {self.period * 1e6:.4g} us +-{self.period_tolerance:.0%}"
        ]
        if self.peak_min is not None:
            parts.append(f"peak >= {self.peak_min:g} m/s")
        if self.peak_max is not None:
            parts.append(f"peak <= {self.peak_max:g} m/s")
        for part, (low, high) in self.band.items():
            parts.append(f"band {part} {band_range(low, high)}")
        if self.sustained:
            parts.append("sustained")
        if self.elastic:
            parts.append("elastic")
        return ", ".join(parts)


def band_range(low: float | None, high: float | None) -> str:
    """A band target's range in kHz: `40-50 kHz`, `>= 40 kHz`, `<= 50 kHz`."""
    if low is not None and high is not None:
        return f"{low / 1e3:.4g}-{high / 1e3:.4g} kHz"
    return f">= {low / 1e3:.4g} kHz" if low is not None else f"<= {high / 1e3:.4g} kHz"


def _band(t: dict) -> dict[str, tuple[float | None, float | None]]:
    """target.band: {centre: {min, max}, width: {min, max}} [Hz], at least one part, each with min, max or both."""
    if "band" not in t:
        return {}
    value = t["band"]
    band = _mapping(value, "target.band", _BAND)
    if not band:
        raise TargetError("target.band", value, "needs centre and/or width, each {min, max} [Hz]")
    out = {}
    for part in _BAND:
        if part not in band:
            continue
        key = f"target.band.{part}"
        r = _mapping(band[part], key, ("min", "max"))
        if not r:
            raise TargetError(key, band[part], "needs min, max or both [Hz]")
        low = _number(r["min"], f"{key}.min", "Hz", 0.0, 1e9) if "min" in r else None
        high = _number(r["max"], f"{key}.max", "Hz", 0.0, 1e9) if "max" in r else None
        if low is not None and high is not None and low > high:
            raise TargetError(key, band[part], "needs min <= max")
        out[part] = (low, high)
    return out


def _mapping(value: Any, key: str, allowed: tuple[str, ...]) -> dict:
    if value is None:
        return {}
    if not isinstance(value, dict):
        raise TargetError(key, value, f"must be a mapping of {', '.join(allowed)}")
    for k in value:
        if k not in allowed:
            raise TargetError(f"{key}.{k}" if key else str(k), value[k], f"is not a key here; allowed: "
                              f"{', '.join(allowed)}")  # fmt: skip
    return value


def _number(value: Any, key: str, unit: str, low: float, high: float, whole: bool = False) -> float:
    kind = "a whole number" if whole else "a number"
    allowed = f"must be {kind} from {low:g} to {high:g}{f' {unit}' if unit else ''}"
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise TargetError(key, value, allowed)
    if whole and not isinstance(value, int):
        raise TargetError(key, value, allowed)
    if not low <= value <= high:
        raise TargetError(key, value, allowed)
    return int(value) if whole else float(value)


def _axis(name: str, value: Any) -> Axis:
    key = f"search.{name}"
    scene_key, unit, low, high, whole = SEARCH_KEYS[name]
    if isinstance(value, dict):
        if set(value) != {"set"} or not isinstance(value["set"], list) or not value["set"]:
            raise TargetError(key, value, "must be a number, [lo, hi] (a range) or {set: [a, b, ...]}")
        values = tuple(_number(v, key, unit, low, high, whole) for v in value["set"])
        return Axis(name, scene_key, values=tuple(dict.fromkeys(values)), whole=whole)
    if isinstance(value, list):
        if len(value) != 2:
            raise TargetError(key, value, "a range is [lo, hi]; a set is {set: [a, b, ...]}")
        lo, hi = (_number(v, key, unit, low, high, whole) for v in value)
        if lo > hi:
            raise TargetError(key, value, "a range [lo, hi] needs lo <= hi")
        if whole:  # sphere counts and cycles: categorical choices (each count its own chain)
            return Axis(name, scene_key, values=tuple(range(int(lo), int(hi) + 1)), whole=True)
        return Axis(name, scene_key, low=lo, high=hi)
    return Axis(name, scene_key, values=(_number(value, key, unit, low, high, whole),), whole=whole)


def _materials(name: str, value: Any) -> Axis:
    key = f"search.{name}"
    names = value if isinstance(value, list) else [value]
    allowed = f"must be a material name or a list of them: {', '.join(MATERIALS)}"
    if not names:
        raise TargetError(key, value, allowed)
    for n in names:
        if not isinstance(n, str) or n not in MATERIALS:
            raise TargetError(key, n if not isinstance(value, list) else value, allowed)
    return Axis(name, MATERIAL_KEYS[name], values=tuple(dict.fromkeys(names)))


def parse_target(data: Any, path: str = "", scene: str | None = None) -> Target:
    """A checked `Target` from a target file's data; `scene` (--scene) replaces the file's base scene."""
    if not isinstance(data, dict):
        raise TargetError(path or "target", data if data is None else shown(data), "a target file is a mapping "
                          f"of {', '.join(_TOP)}")  # fmt: skip
    _mapping(data, "", _TOP)
    base = scene or data.get("scene", "paper-6")
    if not isinstance(base, str) or not base:
        raise TargetError("scene", base, "must be a built-in scene name or a scene YAML file")
    if scene is None and path and not base.replace("-", "").isalnum():
        candidate = Path(path).parent / base
        base = str(candidate) if candidate.exists() else base
    t = _mapping(data.get("target"), "target", _TARGET)
    if ("order" in t) == ("period" in t):
        raise TargetError("target", t or None, "needs exactly one of order (k of f/k) or period {value, tolerance}")
    order = period = None
    tolerance = 0.0
    if "order" in t:
        order = _number(t["order"], "target.order", "", 1, 12, whole=True)
    else:
        p = _mapping(t["period"], "target.period", ("value", "tolerance"))
        if "value" not in p:
            raise TargetError("target.period", t["period"], "needs value [s] (and tolerance, a fraction)")
        period = _number(p["value"], "target.period.value", "s", 1e-9, 1.0)
        tolerance = _number(p.get("tolerance", 0.05), "target.period.tolerance", "", 0.0, 1.0)
    peak = _mapping(t.get("peak"), "target.peak", ("min", "max"))
    peak_min = _number(peak["min"], "target.peak.min", "m/s", 0.0, 1000.0) if "min" in peak else None
    peak_max = _number(peak["max"], "target.peak.max", "m/s", 0.0, 1000.0) if "max" in peak else None
    if peak_min is not None and peak_max is not None and peak_min > peak_max:
        raise TargetError("target.peak", peak, "needs min <= max")
    band = _band(t)
    sustained = t.get("sustained", False)
    if not isinstance(sustained, bool):
        raise TargetError("target.sustained", sustained, "must be true or false")
    c = _mapping(data.get("constraints"), "constraints", _CONSTRAINTS)
    elastic = c.get("elastic", True)
    if not isinstance(elastic, bool):
        raise TargetError("constraints.elastic", elastic, "must be true or false")
    max_tip = None
    if "max_tip_amplitude" in c:
        max_tip = _number(c["max_tip_amplitude"], "constraints.max_tip_amplitude", "m", 1e-9, 1e-3)
    s = _mapping(data.get("search"), "search", tuple(SEARCH_KEYS) + tuple(MATERIAL_KEYS))
    axes = []
    for name in SEARCH_KEYS:
        if name in s:
            axes.append(_axis(name, s[name]))
    for name in MATERIAL_KEYS:
        if name in s:
            axes.append(_materials(name, s[name]))
    if "tip_amplitude" not in s:
        raise TargetError("search.tip_amplitude", None, "is needed: a range [lo, hi] of tip amplitudes [m]")
    amplitude = next(a for a in axes if a.name == "tip_amplitude")
    top = amplitude.high if amplitude.low is not None else max(amplitude.values)
    if max_tip is not None and top > max_tip:
        raise TargetError("search.tip_amplitude", s["tip_amplitude"], f"goes past constraints.max_tip_amplitude "
                          f"= {max_tip:g} m")  # fmt: skip
    r = _mapping(data.get("robustness"), "robustness", ("amplitude", "precompression"))
    ra = _number(r.get("amplitude", 0.0), "robustness.amplitude", "(a fraction)", 0.0, 0.9)
    rp = _number(r.get("precompression", 0.0), "robustness.precompression", "(a fraction)", 0.0, 0.9)
    duration = None
    if "duration" in data:
        duration = _number(data["duration"], "duration", "s", 1e-7, 1.0)
    rounds = None
    if "round" in data:
        rounds = _number(data["round"], "round", "(candidates per round)", 1, 100000, whole=True)
    return Target(base, order, period, tolerance, peak_min, peak_max, sustained, elastic, max_tip, axes, ra, rp,
                  duration, rounds, path, dict(data), band)  # fmt: skip


def load_target(path: str | Path, scene: str | None = None) -> Target:
    """A target file read by the project's strict YAML reader and checked (`parse_target`)."""
    return parse_target(read_yaml_file(path, "TARGET.yaml", error=TargetError), str(path), scene)

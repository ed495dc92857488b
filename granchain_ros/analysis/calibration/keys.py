"""The fitted keys: which scene keys can be fitted, their search bounds (`BOUNDS`), and `FitKey`, a key's
search coordinate (ln(value) for scale keys, the bound range mapped to 0..1 for the others)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from ...base.errors import OptionError
from ...physics.scene import Scene

#: Search bounds per key: (low, high, log-spaced) in the key's SI unit. "frequency-relative" keys are
#: fractions of horn.drive.frequency. Any other numeric key: 1/2 to 2 x its base value (log).
BOUNDS: dict[str, tuple[float, float, bool]] = {
    "damping": (0.01, 3.0, True),  # N s/m; the paper fits 0.2-0.4
    "precompression": (1.0e-4, 0.2, True),  # N; the paper's 0.012
    "wall.youngs_modulus": (0.1e9, 400.0e9, True),  # Pa: soft polymer to tungsten carbide
    "wall.poisson_ratio": (0.0, 0.49, False),
    "chain.radius": (0.1e-3, 5.0e-3, True),  # m
    "chain.youngs_modulus": (50.0e9, 450.0e9, True),  # Pa
    "chain.poisson_ratio": (0.0, 0.49, False),
    "chain.density": (1000.0, 20000.0, True),  # kg/m^3
    "horn.youngs_modulus": (50.0e9, 450.0e9, True),  # Pa
    "horn.poisson_ratio": (0.0, 0.49, False),
    "horn.drive.amplitude": (0.01e-6, 10.0e-6, True),  # m
    "horn.q_factor": (2.0, 1000.0, True),
    "horn.drive.start": (0.0, 50.0e-6, False),  # s after the record's first sample
}


FREQUENCY_RELATIVE: dict[str, tuple[float, float]] = {
    "horn.resonance_frequency": (0.9, 1.1),
    "horn.drive.frequency": (0.95, 1.05),
}


#: Keys that belong to the model drive (`--drive model`) and its horn.
MODEL_DRIVE_KEYS = ("horn.drive.amplitude", "horn.q_factor", "horn.resonance_frequency", "horn.drive.start",
                    "horn.drive.frequency")  # fmt: skip


#: Scene keys that are not numbers one can fit.
NOT_FITTABLE = ("chain.spheres", "output.every", "solver.dt", "duration", "horn.drive.cycles", "vibrometer.seed",
                "vibrometer.bits")  # fmt: skip


@dataclass(frozen=True)
class FitKey:
    """A fitted key and its search bounds [its SI unit]; log keys are searched in ln(value)."""

    name: str
    low: float
    high: float
    log: bool

    def to_x(self, value: float) -> float:
        return math.log(value) if self.log else (value - self.low) / (self.high - self.low)

    def value(self, x: float) -> float:
        return float(math.exp(x) if self.log else self.low + x * (self.high - self.low))

    def slope(self, x: float) -> float:
        """d value / d x at x."""
        return float(math.exp(x) if self.log else self.high - self.low)

    @property
    def x_bounds(self) -> tuple[float, float]:
        return self.to_x(self.low), self.to_x(self.high)


def parse_bounds(texts: Sequence[str]) -> dict[str, tuple[float, float]]:
    """--bounds KEY=LOW:HIGH ... as {key: (low, high)}."""
    out = {}
    for text in texts:
        key, _, rest = text.partition("=")
        low, _, high = rest.partition(":")
        try:
            lo, hi = float(low), float(high)
        except ValueError:
            raise OptionError("--bounds", text, "must look like KEY=LOW:HIGH, e.g. damping=0.01:2") from None
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
            raise OptionError("--bounds", text, "needs finite LOW < HIGH")
        out[key.strip()] = (lo, hi)
    return out


def scene_value(scene: Scene, key: str) -> Any:
    """The value of dotted `key` in the scene as validated (defaults filled in), None when absent."""
    node: Any = scene.raw
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            return _material_value(scene, key)
        node = node[part]
    return node


def _material_value(scene: Scene, key: str) -> float | None:
    parts = key.split(".")
    materials = {"chain": scene.sphere_material, "horn": scene.horn_material, "wall": scene.wall_material}
    if len(parts) == 2 and parts[0] in materials and parts[1] in ("youngs_modulus", "poisson_ratio", "density"):
        return getattr(materials[parts[0]], parts[1])
    if key == "horn.resonance_frequency" and scene.has("horn_resonance"):
        return scene.resonance_frequency
    if key == "horn.drive.start":
        return scene.drive_start
    return None


def fit_keys(
    scene: Scene, names: Sequence[str], overrides: dict[str, tuple[float, float]] | None = None
) -> list[FitKey]:
    """The keys to fit with their search bounds (`BOUNDS`, overridden by `overrides`), checked against the scene."""
    overrides = dict(overrides or {})
    for key in overrides:
        if key not in names:
            raise OptionError("--bounds", key, f"is not among the fitted keys ({', '.join(names)})")
    keys = []
    for name in names:
        if name in NOT_FITTABLE:
            raise OptionError("--fit", name, "is not a number one can fit (a whole number or the grid itself)")
        if scene.measured is not None and name in MODEL_DRIVE_KEYS:
            raise OptionError("--fit", name, "belongs to the model drive; give --drive model to fit it")
        value = scene_value(scene, name)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise OptionError("--fit", name, f"is not a numeric key of the scene {scene.name} (its value: {value!r}; "
                              "an effect's key needs the effect listed)")  # fmt: skip
        if name in overrides:
            low, high = overrides[name]
            log = BOUNDS.get(name, (0, 0, low > 0))[2] and low > 0
        elif name in BOUNDS:
            low, high, log = BOUNDS[name]
        elif name in FREQUENCY_RELATIVE:
            a, b = FREQUENCY_RELATIVE[name]
            low, high, log = a * scene.drive.frequency, b * scene.drive.frequency, False
        elif value > 0:
            low, high, log = value / 2.0, value * 2.0, True
        else:
            raise OptionError("--fit", name, "has no default search bounds; give them with --bounds KEY=LOW:HIGH")
        keys.append(FitKey(name, float(low), float(high), bool(log)))
    if len(set(names)) != len(names):
        raise OptionError("--fit", list(names), "names a key twice")
    return keys

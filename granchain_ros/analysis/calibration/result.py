"""What a calibration found: each key's fitted value and sigma (`FittedKey`), the misfit landscape, `Calibration`."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ...base.numbers import plus_minus
from ...physics.scene import Scene
from .levels import Level
from .misfit import MisfitTest


@dataclass
class FittedKey:
    name: str
    start: float
    value: float
    sigma: float  # 1-sigma [the key's unit]
    low: float
    high: float
    undetermined: bool = False
    reason: str = ""
    at_bound: bool = False
    sigma_jacobian: float = float("nan")  # the part from J at the optimum and the residual variance
    sigma_input: float = 0.0  # the part the input channel's noise causes (refits)

    def line(self) -> str:
        if self.undetermined:
            fitted = f"undetermined ({self.reason})"
        else:
            fitted = (f"{plus_minus(self.value, self.sigma)} (1 sigma, {100 * self.sigma / abs(self.value):.2g}%: "
                      f"Jacobian {self.sigma_jacobian:.2g}, input noise {self.sigma_input:.2g})")  # fmt: skip
        bound = " at its search bound" if self.at_bound else ""
        return f"{self.name:24s} start {self.start:<11.6g} fitted {fitted}{bound}; bounds [{self.low:g}, {self.high:g}]"


@dataclass
class Landscape:
    """The misfit over the two most correlated keys (the others at their fitted values), on the final window."""

    keys: tuple[str, str]
    a: np.ndarray  # values of keys[0]
    b: np.ndarray  # values of keys[1]
    cost: np.ndarray  # (len(b), len(a)) residual rms / noise floor


@dataclass
class Calibration:
    keys: list[FittedKey]
    correlation: np.ndarray
    scene: Scene  # the base scene with the fitted values, over the final window
    window: float  # s, the final window
    windows: list[float]  # s, the continuation stages
    residual_before: float  # m/s rms of the output residual at the start values, final window
    residual_after: float  # m/s rms at the fitted values
    noise_floor: float  # m/s rms of the output channel's noise
    evaluations: int
    wall_time: float  # s
    model_output: np.ndarray  # m/s, the fitted model's output at the data's sample times (final window)
    data_output: np.ndarray  # m/s, the record's output over the final window
    rate: float  # Hz
    starts_tried: int = 0
    warnings: list[str] = field(default_factory=list)
    landscape: Landscape | None = None
    noise_method: str = ""  # how the output's noise floor was estimated
    levels: list[Level] = field(default_factory=list)  # each channel's offset and drift, removed or fitted
    misfit: MisfitTest | None = None

    @property
    def undetermined(self) -> list[str]:
        return [k.name for k in self.keys if k.undetermined]

    @property
    def residual(self) -> np.ndarray:
        """measured - twin [m/s] at the data's sample times."""
        return self.data_output - self.model_output

    def lines(self) -> list[str]:
        out = [f"fitted {len(self.keys)} key{'s' * (len(self.keys) != 1)} on {self.window * 1e6:.1f} us "
               f"({len(self.data_output)} samples at {self.rate / 1e6:g} MHz), windows "
               f"{', '.join(f'{w * 1e6:.1f}' for w in self.windows)} us"]  # fmt: skip
        out += ["  " + k.line() for k in self.keys]
        if len(self.keys) > 1:
            out.append("  correlation matrix:")
            width = max(len(k.name) for k in self.keys)
            for k, row in zip(self.keys, self.correlation, strict=True):
                out.append(f"    {k.name:{width}s} " + " ".join(f"{c:+6.3f}" for c in row))
        ratio = self.residual_after / self.noise_floor
        out += ["  " + level.line() for level in self.levels]
        out.append(f"  residual rms {self.residual_before:.4g} m/s before, {self.residual_after:.4g} m/s after "
                   f"({ratio:.2f} x the noise floor {self.noise_floor:.3g} m/s: {self.noise_method})")  # fmt: skip
        if self.misfit is not None:
            out.append("  " + self.misfit.line())
        out.append(f"  {self.evaluations} model evaluations ({self.starts_tried} local starts) in "
                   f"{self.wall_time:.1f} s")  # fmt: skip
        return out

"""How robust each order, period and line of the report is: each run again under the checks of `CHECKS`.

A chain's output past a few hundred microseconds is chaotic: a locking order read from a 600 us record can
hang on the last digits of the integration. Every result the report states is recomputed with half the time
step, the drive at -5%, -1%, +1% and +5%, dop853 at a tight tolerance and the half-step damping velocity of
the paper's scheme (`solver.damping_velocity`); a result is robust when every check gives the same order (the
locking order and the spectral order alike), else fragile, with the checks that flip it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from ...physics import Scene
from ...physics.solver import Solver

#: The checks: (name, tip amplitude factor, solver change). A solver change is "dt/2", "dop853" or "half_step".
CHECKS: tuple[tuple[str, float, str], ...] = (
    ("dt/2", 1.0, "dt/2"),
    ("drive x0.95", 0.95, ""),
    ("drive x0.99", 0.99, ""),
    ("drive x1.01", 1.01, ""),
    ("drive x1.05", 1.05, ""),
    ("dop853", 1.0, "dop853"),
    ("half-step damping velocity", 1.0, "half_step"),
)
#: The checks of the integration (the others move the drive): an order one of them flips is one the model
#: itself does not decide at this drive.
NUMERICAL_CHECKS = ("dt/2", "dop853", "half-step damping velocity")
#: The checks of `--quick` (tests): all but dop853, the costly one.
FAST_CHECKS = tuple(c for c in CHECKS if c[2] != "dop853")
#: dop853's relative tolerance in the checks (its error then is far below Verlet's at 1 ns).
DOP853_RTOL = 1.0e-10
#: A period is robust when every check stays within this share of it ...
PERIOD_TOLERANCE = 0.02
#: ... a line when within this many bins of the output's spectrum (a refined line's error is ~0.2 bins).
LINE_TOLERANCE_BINS = 0.5


@dataclass(frozen=True)
class Reading:
    """What the report reads from one run: orders (None: not locked / no line at f/k), period [s], lowest line [Hz]."""

    locking_order: int | None
    spectral_order: int | None
    period: float
    line: float

    @classmethod
    def of(cls, metrics: dict) -> Reading:
        return cls(metrics["locking_order"], metrics["spectral_order"], float(metrics["impulse_period"]),
                   float(metrics["lowest_line"]))  # fmt: skip

    def order(self) -> str:
        """'f/k' (locked), or 'unlocked, spectrum f/k' / 'unlocked, no line at f/k'."""
        if self.locking_order:
            return f"f/{self.locking_order}"
        return f"unlocked, spectrum f/{self.spectral_order}" if self.spectral_order else "unlocked, no line at f/k"


@dataclass
class Sensitivity:
    """One run of the report and its checks."""

    label: str
    base: Reading
    checks: dict[str, Reading] = field(default_factory=dict)
    resolution: float = 1.0 / 600e-6  # Hz, one bin of the output's spectrum

    def flipped_by(self) -> list[str]:
        """The checks whose orders differ from the base's."""
        b = self.base
        return [name for name, r in self.checks.items()
                if (r.locking_order, r.spectral_order) != (b.locking_order, b.spectral_order)]  # fmt: skip

    def flips(self) -> list[str]:
        """'check: order' for each check whose orders differ from the base's."""
        return [f"{name}: {self.checks[name].order()}" for name in self.flipped_by()]

    @property
    def robust(self) -> bool:
        return not self.flipped_by()

    @property
    def numerically_robust(self) -> bool:
        """No check of the integration (`NUMERICAL_CHECKS`) flips it: only the drive's do, if any."""
        return not set(self.flipped_by()) & set(NUMERICAL_CHECKS)

    def grade(self) -> str:
        """'robust', 'fragile: drive' (only a drive check flips it) or 'fragile: integration'."""
        return "robust" if self.robust else "fragile: drive" if self.numerically_robust else "fragile: integration"

    def period_spread(self) -> float:
        """Largest |period / base period - 1| over the checks (inf when a check has none)."""
        return _spread([r.period for r in self.checks.values()], self.base.period)

    def line_spread(self) -> float:
        """Largest |line - base line| over the checks, in bins."""
        return _spread([r.line for r in self.checks.values()], self.base.line) * self.base.line / self.resolution

    def verdict(self) -> str:
        """'robust' or 'fragile (check: order; ...)'."""
        return "robust" if self.robust else f"fragile ({'; '.join(self.flips())})"

    def period_verdict(self) -> str:
        x = self.period_spread()
        return f"{'robust' if x <= PERIOD_TOLERANCE else 'fragile'} (+-{100 * x:.1f}%)"

    def line_verdict(self) -> str:
        x = self.line_spread()
        return f"{'robust' if x <= LINE_TOLERANCE_BINS else 'fragile'} (+-{x:.2f} bins)"


def _spread(values: Sequence[float], base: float) -> float:
    if not np.isfinite(base) or base <= 0:
        return float("inf")
    return max((abs(v / base - 1.0) if np.isfinite(v) else float("inf") for v in values), default=0.0)


def check_runs(scene: Scene, checks: Sequence[tuple[str, float, str]] = CHECKS) -> list[tuple[str, Scene, Solver]]:
    """(name, scene, solver) of each of `checks` for `scene` run by its file's (verlet) solver."""
    solver = scene.default_solver
    runs = []
    for name, factor, change in checks:
        s = scene if factor == 1.0 else scene.replaced({"horn.drive.amplitude": factor * scene.drive.amplitude})
        if change == "dt/2":
            v = Solver("verlet", dt=solver.dt / 2, damping_velocity=solver.damping_velocity)
        elif change == "dop853":
            v = Solver.at("dop853", DOP853_RTOL, scene.output_interval)
        elif change == "half_step":
            v = Solver("verlet", dt=solver.dt, damping_velocity="half_step")
        else:
            v = solver
        runs.append((name, s, v))
    return runs


def sensitivities(cases: Sequence[tuple[str, Scene]], checks: Sequence[tuple[str, float, str]] = CHECKS
                  ) -> list[Sensitivity]:  # fmt: skip
    """The sensitivity of each (label, scene) case: its run and each of `checks` (Verlet runs in batch-kernel
    calls, dop853 through `simulate`)."""
    from ...analysis.metrics import run_metrics
    from ...physics.batch import simulate_batch
    from ...physics.simulate import simulate

    jobs = [("base", label, scene, scene.default_solver) for label, scene in cases]
    for label, scene in cases:
        jobs += [(name, label, s, v) for name, s, v in check_runs(scene, checks)]
    verlet = [j for j in jobs if j[3].method == "verlet"]
    readings: dict[tuple[str, str], Reading] = {}
    for (name, label, s, _), r in zip(verlet, simulate_batch([j[2] for j in verlet], [j[3] for j in verlet]),
                                      strict=True):  # fmt: skip
        readings[name, label] = Reading.of(run_metrics(s, s.output_rate, r.horn_v, r.first_v, r.output))
    for name, label, s, v in (j for j in jobs if j[3].method != "verlet"):
        r = simulate(s, v)
        readings[name, label] = Reading.of(run_metrics(s, s.output_rate, r.horn_v, r.v[:, 0], r.output))
    out = []
    for label, scene in cases:
        found = {name: readings[name, label] for name, _, _ in checks}
        out.append(Sensitivity(label, readings["base", label], found, 1.0 / scene.duration))
    return out

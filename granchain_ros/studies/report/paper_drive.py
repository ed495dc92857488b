"""The paper-drive study: paper-3/6/10 of each effect set where sphere 1 peaks at the paper's implied v_m."""

from __future__ import annotations

import math
import re
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from ...analysis.nesterenko import transit
from ...analysis.periodicity import SUSTAINED_CYCLES
from ...base.errors import SceneError
from ...physics import Scene, load_scene
from ...physics.stability import ContactYield, yield_report
from .drive_search import DriveSearch, drive_for_peak
from .effect_sets import EFFECT_SETS, EffectSet
from .paper import PAPER, paper_peak_velocity, wave_speed
from .robustness import CHECKS, Sensitivity, sensitivities

#: A yield flag of `physics.stability.hertz_flags` (the one place contact pressures are computed).
_YIELD_FLAG = re.compile(r"peak contact pressure (\S+) Pa at the (\w+) contact exceeds the onset of yield of "
                         r"(\w+) \(1\.6 x (\S+) Pa\)")  # fmt: skip
CONTACTS = ("horn", "sphere", "wall")


def yield_excess(warnings: Sequence[str]) -> dict[str, tuple[float, float, str]]:
    """{contact type: (peak pressure [Pa], onset of yield 1.6 Y [Pa], material)} of each contact type that
    `hertz_flags` found past the onset of yield of one of its materials (the larger excess when both)."""
    found: dict[str, tuple[float, float, str]] = {}
    for line in warnings:
        m = _YIELD_FLAG.search(line)
        if not m:
            continue
        pressure, label, material, strength = float(m[1]), m[2], m[3], float(m[4])
        onset = 1.6 * strength
        if label not in found or pressure / onset > found[label][0] / found[label][1]:
            found[label] = (pressure, onset, material)
    return found


@dataclass
class PaperDrive:
    """One chain of one effect set at the tip amplitude where sphere 1 peaks at the paper's implied v_m."""

    effect_set: EffectSet
    spheres: int
    search: DriveSearch
    metrics: dict  # `analysis.metrics.run_metrics` of the 20-cycle run at the amplitude found
    sustained: tuple[int | None, float]  # (k, residual) of a 60-cycle drive at that amplitude
    yields: dict[str, tuple[float, float, str]]  # `yield_excess` of the 20-cycle run
    speed: float  # m/s, `transit` of the 20-cycle run (nan when the impulse was lost)
    speed_note: str
    t: np.ndarray  # s
    output: np.ndarray  # m/s, the last sphere
    scene: Scene  # the chain at the amplitude found
    plastic_yield: list[ContactYield]  # `physics.stability.yield_report` of the 20-cycle run (empty: no plasticity)
    sensitivity: Sensitivity | None = None  # the checks of `robustness.CHECKS` (None: not run)

    @property
    def k(self) -> int:
        return PAPER[self.spheres]["k"]

    @property
    def reproduces(self) -> bool:
        """At the paper's drive (the root finder converged), the output locks at the paper's order: lowest line
        at f/k and impulses every k periods."""
        return self.search.converged and self.metrics["locking_order"] == self.k

    @property
    def robust(self) -> bool:
        """Every check of `robustness.CHECKS` gives the same orders (False when they were not run)."""
        return self.sensitivity is not None and self.sensitivity.robust

    @property
    def reproduces_robustly(self) -> bool:
        return self.reproduces and self.robust

    @property
    def readings(self) -> int:
        """How many of the two readings (spectrum, impulses) give the paper's k."""
        return int(self.metrics["spectral_order"] == self.k) + int(self.metrics["impulse_order"] == self.k)

    @property
    def miss(self) -> float:
        """|ln(lowest line / (f/k))| + |ln(impulse period / the paper's)|: 0 on the paper's numbers, inf if absent."""
        f = self.metrics["drive_frequency"]
        line, period = self.metrics["lowest_line"], self.metrics["impulse_period"]
        total = 0.0
        for value, reference in ((line, f / self.k), (period, PAPER[self.spheres]["period"])):
            total += abs(math.log(value / reference)) if value and np.isfinite(value) and value > 0 else math.inf
        return total

    def closeness(self) -> tuple[int, int, int, float]:
        """Sort key, closest first: reproduces, then at the paper's drive, then readings giving k, then `miss`."""
        return (-int(self.reproduces), -int(self.search.converged), -self.readings, self.miss)


@dataclass
class PaperDriveStudy:
    results: list[PaperDrive]
    skipped: list[str]  # one line per effect set not run, and why
    seconds: float

    def of(self, effect_set: EffectSet) -> list[PaperDrive]:
        return [r for r in self.results if r.effect_set == effect_set]

    def sets(self) -> list[EffectSet]:
        return list(dict.fromkeys(r.effect_set for r in self.results))

    def reproducing(self, spheres: int, robust: bool | None = None) -> list[PaperDrive]:
        """The runs of this chain that lock at the paper's order (`robust`: only those robust, or only fragile)."""
        return [r for r in self.results if r.spheres == spheres and r.reproduces
                and (robust is None or r.robust == robust)]  # fmt: skip

    def closest(self, spheres: int) -> PaperDrive:
        return min((r for r in self.results if r.spheres == spheres), key=PaperDrive.closeness)

    def best_set(self) -> EffectSet:
        """The effect set that reproduces the most chains robustly, then the most at all, then with the smallest
        summed miss."""

        def key(s: EffectSet) -> tuple[int, int, float]:
            runs = self.of(s)
            return (-sum(r.reproduces_robustly for r in runs), -sum(r.reproduces for r in runs),
                    sum(r.miss for r in runs))  # fmt: skip

        return min(self.sets(), key=key)


def paper_drive(
    effect_sets: Sequence[EffectSet] = EFFECT_SETS,
    progress: Callable[[int, int], None] | None = None,
    checks: Sequence[tuple[str, float, str]] = CHECKS,
) -> PaperDriveStudy:
    """Run paper-3/6/10 of each effect set at the tip amplitude where sphere 1 peaks at the paper's implied v_m;
    each run again under `checks` (`robustness.CHECKS`; none: not checked), its `sensitivity`."""
    from ...analysis.metrics import run_metrics
    from ...analysis.periodicity import sustained_order
    from ...base.errors import SimulationError
    from ...physics.batch import simulate_batch
    from ...physics.simulate import simulate

    started = time.perf_counter()
    results, skipped = [], []
    runnable = [s for s in effect_sets if not s.awaits()]
    total = len(runnable) * len(PAPER)
    for effect_set in effect_sets:
        missing = effect_set.awaits()
        if missing:
            skipped.append(f"{effect_set.name}: awaits the effect{'s' if len(missing) > 1 else ''} "
                           f"{', '.join(missing)} (not in physics.scene.EFFECTS yet)")  # fmt: skip
            continue
        try:
            scenes = {n: load_scene(f"paper-{n}", dict(effect_set.overrides)) for n in PAPER}
        except SceneError as exc:
            skipped.append(f"{effect_set.name}: refused by the scene checks: {exc}")
            continue
        for n, scene in scenes.items():
            try:
                search = drive_for_peak(scene, paper_peak_velocity(n, wave_speed(scene)))
                at = scene.replaced({"horn.drive.amplitude": search.amplitude})
                r = simulate(at)
            except (SceneError, SimulationError) as exc:
                skipped.append(f"{effect_set.name}, {n} spheres: {exc}")
                continue
            metrics = run_metrics(at, at.output_rate, r.horn_v, r.v[:, 0], r.output)
            long = at.replaced({"horn.drive.cycles": SUSTAINED_CYCLES,
                                "duration": SUSTAINED_CYCLES / at.drive.frequency})  # fmt: skip
            (lr,) = simulate_batch([long]) if long.default_solver.method == "verlet" else (simulate(long),)
            sustained = sustained_order(lr.output, long.output_rate, long.drive.frequency, long.drive.duration)
            crossing = transit(r.t, r.v, 2 * at.radius)
            results.append(PaperDrive(effect_set, n, search, metrics, sustained, yield_excess(r.warnings),
                                      crossing.speed, crossing.note, r.t, r.output, at,
                                      yield_report(at, r.u, r.horn_u)))  # fmt: skip
            if progress:
                progress(len(results), total)
    if checks and results:
        for r, sensitivity in zip(results, sensitivities([(f"{r.effect_set.name}, {r.spheres}", r.scene)
                                                          for r in results], checks), strict=True):  # fmt: skip
            r.sensitivity = sensitivity
    return PaperDriveStudy(results, skipped, time.perf_counter() - started)

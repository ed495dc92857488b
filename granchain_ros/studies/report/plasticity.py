"""Plasticity's part, measured: each of the paper's chains with and without `plasticity`, side by side, at the same
tip amplitude and at the same sphere-1 peak velocity (the paper's drive: the peak its Eq. 8 speed implies).

At the same sphere-1 peak the two models need different tip amplitudes (a yielding contact passes less of the
tip's motion on); at the same tip amplitude the difference is plasticity's alone. What plasticity changes is
read from the runs: the order, the amplitude needed, the waveform after the first impulses (a residual between
the two outputs, before and after the second impulse period), the dents it leaves.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...physics import Scene
from ...physics.stability import ContactYield, yield_report
from .effect_sets import EFFECT_SETS, EffectSet
from .paper_drive import PaperDriveStudy
from .robustness import Reading

#: The effect set of the comparison (the paper's model plus plasticity; EFFECT_SETS[0] is the paper's model).
PLASTIC_SET_NAME = "+ plasticity"


@dataclass
class Run:
    """One run of the comparison: the scene (at its tip amplitude) and what the report reads from it."""

    scene: Scene
    reading: Reading
    peak_first: float  # m/s
    peak_output: float  # m/s
    t: np.ndarray  # s
    output: np.ndarray  # m/s
    yields: list[ContactYield]  # empty without plasticity


@dataclass
class Comparison:
    """One chain: the elastic and the plastic model, each at its own paper's drive and both at the other's."""

    spheres: int
    elastic: Run  # the paper's model at its paper's drive
    plastic: Run  # + plasticity at its paper's drive
    elastic_at_plastic: Run  # the paper's model at the plastic model's tip amplitude
    plastic_at_elastic: Run  # + plasticity at the elastic model's tip amplitude
    k: int  # the paper's order

    def waveform_residuals(self) -> tuple[float, float]:
        """rho = rms(v_p - v_e) / sqrt(rms(v_p)^2 + rms(v_e)^2) of the outputs at the same tip amplitude (the plastic
        one's), before and after the end of the second impulse period k/f after the output's first arrival."""
        a, b = self.plastic.output, self.elastic_at_plastic.output
        t = self.plastic.t
        arrival = t[int(np.argmax(np.abs(a) > 0.1 * np.max(np.abs(a))))]
        cut = arrival + 2 * self.k / self.plastic.scene.drive.frequency
        early, late = t <= cut, t > cut
        return _residual(a[early], b[early]), _residual(a[late], b[late])


def _residual(a: np.ndarray, b: np.ndarray) -> float:
    rms = lambda x: float(np.sqrt(np.mean(x**2))) if len(x) else 0.0  # noqa: E731
    scale = np.hypot(rms(a), rms(b))
    return rms(a - b) / scale if scale > 0 else float("nan")


def run_at(scene: Scene) -> Run:
    """`scene` run through `simulate`, read as the comparison reads it."""
    from ...analysis.metrics import run_metrics
    from ...physics.simulate import simulate

    r = simulate(scene)
    m = run_metrics(scene, scene.output_rate, r.horn_v, r.v[:, 0], r.output)
    return Run(scene, Reading.of(m), m["peak_first_velocity"], m["peak_output_velocity"], r.t, r.output,
               yield_report(scene, r.u, r.horn_u))  # fmt: skip


def plastic_set() -> EffectSet:
    return next(s for s in EFFECT_SETS if s.name == PLASTIC_SET_NAME)


def compare_plasticity(study: PaperDriveStudy) -> list[Comparison]:
    """A `Comparison` per chain the study ran with both the paper's model and + plasticity at the paper's drive
    (where both root finders converged)."""
    elastic = {r.spheres: r for r in study.of(EFFECT_SETS[0]) if r.search.converged}
    plastic = {r.spheres: r for r in study.of(plastic_set()) if r.search.converged}
    out = []
    for n in sorted(set(elastic) & set(plastic)):
        e, p = elastic[n], plastic[n]
        ae, ap = e.scene.drive.amplitude, p.scene.drive.amplitude
        out.append(Comparison(
            n, run_at(e.scene), run_at(p.scene), run_at(e.scene.replaced({"horn.drive.amplitude": ap})),
            run_at(p.scene.replaced({"horn.drive.amplitude": ae})), e.k,
        ))  # fmt: skip
    return out

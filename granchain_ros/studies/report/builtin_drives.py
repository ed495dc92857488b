"""The paper's chains at the built-in drives (paper-3/6/10 as shipped): runs, peaks, periods, lines, speeds."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ...analysis.nesterenko import transit
from ...analysis.periodicity import multiple_of
from ...analysis.spectrum import amplitude_spectrum, spectral_lines
from ...physics import Scene, load_scene
from .paper import PAPER, paper_peak_velocity, wave_speed
from .paper_drive import yield_excess
from .robustness import CHECKS, Sensitivity, sensitivities


def line_marks(output: np.ndarray, rate: float, base: float, up_to: float = 200e3) -> list[tuple[float, int | None]]:
    """(frequency [Hz], m or None) of the output's spectral lines up to `up_to`: m when the line is m x `base`."""
    lines = spectral_lines(amplitude_spectrum(output, rate))
    resolution = rate / len(output)
    return [(float(f), multiple_of(float(f), base, resolution)) for f in lines.frequencies if f <= up_to]


def reached_tip(scene: Scene) -> float:
    """The largest tip displacement during the burst over the burst's amplitude (1 without the horn resonance)."""
    t = np.linspace(0.0, scene.drive.duration, 20 * scene.drive.cycles * 50, endpoint=False)
    return float(np.max(np.abs(scene.horn().tip_motion(t)[0]))) / scene.drive.amplitude


@dataclass
class BuiltinDrives:
    """paper-3/6/10 at their built-in drives: each chain's scene and run, and what the report reads from them."""

    runs: dict[int, tuple[Scene, Any]]  # spheres -> (scene, `simulate`'s result)
    c: float  # m/s, the long-wave speed of the spheres
    q_factor: float  # the horn's Q (paper-3's; the three share it)
    reached_tip: float  # `reached_tip` of paper-3
    implied: dict[int, float]  # m/s, the paper's implied sphere-1 peak (`paper_peak_velocity`)
    peaks: dict[int, float]  # m/s, sphere 1's peak here
    metrics: dict[int, dict]  # `analysis.metrics.run_metrics` of each run
    off_lines: dict[int, list[float]]  # Hz, the output's lines off every multiple of f/k
    yields: dict[int, dict[str, tuple[float, float, str]]]  # `yield_excess` of each run
    crossings: dict[int, Any]  # `analysis.nesterenko.transit` of each run
    resolution: float  # Hz, one bin of paper-3's output spectrum
    sensitivity: dict[int, Sensitivity]  # each run under `robustness.CHECKS` (empty: not run)

    @property
    def widths(self) -> list[tuple[int, float]]:
        """(spheres, half-maximum width [diameters]) of each chain's impulse at the middle sphere."""
        return [(n, crossing.width) for n, crossing in self.crossings.items()]


def builtin_drives(checks: Sequence[tuple[str, float, str]] = CHECKS) -> BuiltinDrives:
    """Run paper-3/6/10 as shipped and read their peaks, metrics, lines, yield flags and speeds; with `checks`,
    each again under `checks` (`robustness.CHECKS`; none: not checked)."""
    from ...analysis.metrics import run_metrics
    from ...physics import simulate

    runs = {}
    for n in PAPER:
        scene = load_scene(f"paper-{n}")
        runs[n] = (scene, simulate(scene))
    c = wave_speed(runs[3][0])
    metrics, off_lines = {}, {}
    for n, (scene, r) in runs.items():
        metrics[n] = run_metrics(scene, scene.output_rate, r.horn_v, r.v[:, 0], r.output)
        base = scene.drive.frequency / PAPER[n]["k"]
        off_lines[n] = [x for x, mult in line_marks(r.output, scene.output_rate, base) if mult is None]
    return BuiltinDrives(
        runs=runs,
        c=c,
        q_factor=runs[3][0].q_factor,
        reached_tip=reached_tip(runs[3][0]),
        implied={n: paper_peak_velocity(n, c) for n in PAPER},
        peaks={n: float(np.max(r.v[:, 0])) for n, (_, r) in runs.items()},
        metrics=metrics,
        off_lines=off_lines,
        yields={n: yield_excess(r.warnings) for n, (_, r) in runs.items()},
        crossings={n: transit(r.t, r.v, 2 * scene.radius) for n, (scene, r) in runs.items()},
        resolution=runs[3][0].output_rate / len(runs[3][1].output),
        sensitivity=dict(zip(runs, sensitivities([(s.name, s) for s, _ in runs.values()], checks), strict=True))
        if checks
        else {},
    )

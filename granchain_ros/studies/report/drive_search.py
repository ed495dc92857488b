"""The root finder: the tip amplitude at which sphere 1 peaks at a target velocity."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ...physics import Scene

#: The root finder: tip amplitudes searched [m] ...
DRIVE_BRACKET = (0.05e-6, 3.0e-6)
#: ... first scanned at this many log-spaced amplitudes (one batch-kernel call) ...
SCAN_POINTS = 16
#: ... then refined by Brent's method on log(amplitude) until the sphere-1 peak is within this share of the
#: target. 0.5% is the precision of the targets themselves: Eq. 8 gives V ~ v_m^(1/5), so the paper's speeds,
#: quoted to 3 digits (+-0.5 m/s of ~600), fix v_m to +-0.4%.
PEAK_TOLERANCE = 0.005
#: Brent stops short of the tolerance only when the bracket is this narrow (relative, in amplitude): the peak
#: jumps across the target there.
AMPLITUDE_TOLERANCE = 1e-5


@dataclass
class DriveSearch:
    """The tip amplitude at which sphere 1 peaks at `target` (`drive_for_peak`)."""

    target: float  # m/s
    amplitude: float  # m, the amplitude found (the closest evaluated when not converged)
    peak: float  # m/s, sphere 1's peak velocity there
    converged: bool  # |peak - target| <= PEAK_TOLERANCE x target
    evaluations: int  # simulations run (scan included)
    scan: list[tuple[float, float]]  # (amplitude [m], peak [m/s]) of the scan
    crossings: int  # times the scan crosses the target (the lowest crossing is refined)
    rising_share: float  # share of the scan's steps on which the peak rises
    note: str = ""  # why it did not converge

    @property
    def error(self) -> float:
        """(peak - target) / target."""
        return (self.peak - self.target) / self.target


def first_sphere_peaks(scenes: Sequence[Scene]) -> list[float]:
    """Sphere 1's peak velocity [m/s] over each scene's run (nan when it went non-finite); Verlet scenes in one
    batch-kernel call, others through `simulate`."""
    from ...physics.batch import simulate_batch
    from ...physics.simulate import simulate

    if all(s.default_solver.method == "verlet" for s in scenes):
        return [float(np.max(r.first_v)) if r.finite else float("nan") for r in simulate_batch(list(scenes))]
    return [float(np.max(simulate(s).v[:, 0])) for s in scenes]


class _Found(Exception):
    pass


def drive_for_peak(
    scene: Scene,
    target: float,
    bracket: tuple[float, float] = DRIVE_BRACKET,
    tolerance: float = PEAK_TOLERANCE,
    points: int = SCAN_POINTS,
) -> DriveSearch:
    """The tip amplitude [m] in `bracket` at which sphere 1's peak velocity over the run is `target` [m/s].

    Scan `points` log-spaced amplitudes, take the lowest scan step across the target (the
    threshold a physicist turning the drive up meets first) and refine it by Brent's method on
    log(amplitude), stopping once the peak is within `tolerance` x target. The peak is not
    monotone in the amplitude everywhere (it can drop, and it can jump), so the scan's crossings
    and rising share are kept, and a jump across the target is reported, not hidden.
    """
    from scipy.optimize import brentq

    amplitudes = np.geomspace(bracket[0], bracket[1], points)
    peaks = np.asarray(first_sphere_peaks([scene.replaced({"horn.drive.amplitude": float(a)}) for a in amplitudes]))
    seen = {float(a): float(p) for a, p in zip(amplitudes, peaks, strict=True)}
    above = peaks >= target
    crossings = int(np.sum(above[1:] != above[:-1]))
    rising = float(np.mean(np.diff(peaks) > 0))
    scan = [(float(a), float(p)) for a, p in zip(amplitudes, peaks, strict=True)]

    def result(note: str = "") -> DriveSearch:
        finite = {a: p for a, p in seen.items() if np.isfinite(p)} or seen
        a, p = min(finite.items(), key=lambda item: abs(item[1] - target))
        ok = abs(p - target) <= tolerance * target
        return DriveSearch(target, a, p, ok, len(seen), scan, crossings, rising, "" if ok else note)

    if above[0] or not above.any():
        where = "at the bracket's low end" if above[0] else "anywhere in the bracket"
        return result(f"sphere 1 peaks {'above' if above[0] else 'below'} the target {where} "
                      f"({bracket[0] * 1e6:.3g}-{bracket[1] * 1e6:.3g} um)")  # fmt: skip
    i = int(np.argmax(above[1:] & ~above[:-1]))

    lo, hi = math.log(amplitudes[i]), math.log(amplitudes[i + 1])

    def excess(x: float) -> float:
        # The bracket's ends are scan points (their peaks are known); others are run once each.
        a = float(amplitudes[i] if x == lo else amplitudes[i + 1] if x == hi else math.exp(x))
        if a not in seen:
            seen[a] = first_sphere_peaks([scene.replaced({"horn.drive.amplitude": a})])[0]
        value = seen[a] - target
        if abs(value) <= tolerance * target:
            raise _Found
        return value

    try:
        brentq(excess, lo, hi, xtol=AMPLITUDE_TOLERANCE, maxiter=80)
    except _Found:
        pass
    below = max((a for a, p in seen.items() if p < target and a <= amplitudes[i + 1]), default=amplitudes[i])
    over = min((a for a, p in seen.items() if p >= target and a > below), default=amplitudes[i + 1])
    return result(f"the peak jumps across the target at {below * 1e6:.5g} um (from {seen[below]:.3f} to "
                  f"{seen[over]:.3f} m/s within {over / below - 1:.1g} of the amplitude): no amplitude there gives "
                  f"it within {100 * tolerance:g}%")  # fmt: skip

"""Nesterenko's long-wave theory of the solitary wave in a Hertzian chain (the paper's Eqs. 5-9)."""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from .peaks import find_peaks


def long_wave_speed(youngs_modulus: float, density: float, poisson_ratio: float) -> float:
    """c = sqrt(2 E / (pi rho (1 - nu^2))) [m/s] (Eq. 5)."""
    return math.sqrt(2.0 * youngs_modulus / (math.pi * density * (1.0 - poisson_ratio**2)))


def solitary_wave_speed(peak_velocity: float, c: float) -> float:
    """V_s = (16/25)^(1/5) c^(4/5) v_m^(1/5) [m/s] for peak particle velocity v_m (Eq. 8)."""
    return (16.0 / 25.0) ** 0.2 * c**0.8 * peak_velocity**0.2


def solitary_wave_width(diameter: float) -> float:
    """L_s = pi 5a / sqrt(10) ~ 5a [m], the spatial period of Eq. 7 (Eq. 9)."""
    return math.pi * 5.0 * diameter / math.sqrt(10.0)


def solitary_wave_profile(x: np.ndarray, speed: float, c: float, diameter: float) -> np.ndarray:
    """Particle velocity v(x) = V_s (5 V_s^2 / 4 c^2)^2 cos^4(sqrt(10) x / 5a) on |x| <= L_s / 2 (Eq. 7b)."""
    x = np.asarray(x, dtype=float)
    amplitude = speed * (5.0 * speed**2 / (4.0 * c**2)) ** 2
    phase = math.sqrt(10.0) / (5.0 * diameter) * x
    return np.where(np.abs(phase) <= math.pi / 2, amplitude * np.cos(phase) ** 4, 0.0)


def profile_half_width(diameter: float) -> float:
    """Full width at half maximum [m] of the Eq. 7 profile: cos^4 = 1/2."""
    return 2.0 * math.acos(0.5**0.25) * 5.0 * diameter / math.sqrt(10.0)


class Transit(NamedTuple):
    """The largest impulse's crossing of the chain (`transit`)."""

    speed: float  # m/s, sphere 1 to sphere N (nan when the impulse was lost on the way)
    width: float  # diameters, full width at half maximum at the middle sphere (nan when not measurable)
    arrival: np.ndarray  # s, the impulse's peak time at each sphere (nan from the sphere where it was lost)
    peak: np.ndarray  # m/s, the impulse's peak velocity at each sphere (nan likewise)
    note: str  # "" when the impulse was followed to sphere N, else why not


#: The slowest wave `transit` looks for [m/s]: the impulse must reach the next sphere within a diameter at this speed.
SLOWEST_SPEED = 100.0
#: ... as a peak of at least this share of its peak at the sphere before.
FOLLOW_SHARE = 0.3


def transit(t: np.ndarray, v: np.ndarray, diameter: float) -> Transit:
    """The largest impulse crossing a chain, followed sphere by sphere: speed and half-maximum width.

    `v` is every sphere's velocity (T x N) at times `t` [s]. The impulse is sphere 1's largest
    peak; at each next sphere it is the first peak after its time at the sphere before, within
    one diameter at SLOWEST_SPEED, and at least FOLLOW_SHARE of its peak there (peak times refined
    by a parabola). Following it sphere by sphere matters: the largest peak of sphere N after the
    impulse left sphere 1 is often a later impulse of the train (6 spheres at 1.5 um: the old
    reading took one 40 us later and gave 99 m/s for a 505 m/s wave). The speed is the distance
    from sphere 1 to sphere N over the time between the impulse's peaks there; the width is the
    full width at half maximum of the impulse at the middle sphere, in time, times that speed.
    Speed and width are nan (and `note` says why) when the chain is too short or the impulse is lost.
    """
    n = v.shape[1]
    arrival = np.full(n, np.nan)
    peak = np.full(n, np.nan)
    if n < 2 or len(t) < 3:
        return Transit(float("nan"), float("nan"), arrival, peak, "needs at least 2 spheres and 3 samples")
    dt = t[1] - t[0]

    def refined(i: int, k: int) -> float:
        if 0 < k < len(t) - 1:
            y0, y1, y2 = v[k - 1 : k + 2, i]
            curvature = y0 - 2 * y1 + y2
            return t[k] + (0.5 * (y0 - y2) / curvature * dt if curvature != 0 else 0.0)
        return t[k]

    k = int(np.argmax(v[:, 0]))
    index = np.zeros(n, dtype=int)
    index[0], arrival[0], peak[0] = k, refined(0, k), v[k, 0]
    window = int(diameter / SLOWEST_SPEED / dt) + 2
    for i in range(1, n):
        x = v[k + 1 : k + 1 + window, i]
        candidates = find_peaks(x, height=FOLLOW_SHARE * peak[i - 1])
        if not len(candidates):
            note = (f"the impulse was lost at sphere {i + 1}: no peak of {FOLLOW_SHARE:.0%} of its "
                    f"{peak[i - 1]:.3g} m/s at sphere {i} within {window * dt * 1e6:.3g} us")  # fmt: skip
            return Transit(float("nan"), float("nan"), arrival, peak, note)
        k = k + 1 + int(candidates[0])
        index[i], arrival[i], peak[i] = k, refined(i, k), v[k, i]
    speed = (n - 1) * diameter / (arrival[-1] - arrival[0])
    m = n // 2
    x, km = v[:, m], index[m]
    half = x[km] / 2
    lo, hi = km, km
    while lo > 0 and x[lo - 1] >= half:
        lo -= 1
    while hi < len(x) - 1 and x[hi + 1] >= half:
        hi += 1
    if lo == 0 or hi == len(x) - 1:
        return Transit(speed, float("nan"), arrival, peak, "")
    left = t[lo - 1] + (half - x[lo - 1]) / (x[lo] - x[lo - 1]) * dt
    right = t[hi] + (x[hi] - half) / (x[hi] - x[hi + 1]) * dt
    return Transit(speed, (right - left) * speed / diameter, arrival, peak, "")

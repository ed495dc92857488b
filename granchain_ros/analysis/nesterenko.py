"""Nesterenko's long-wave theory of the solitary wave in a Hertzian chain (the paper's Eqs. 5-9)."""

from __future__ import annotations

import math

import numpy as np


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


def transit(t: np.ndarray, v: np.ndarray, diameter: float) -> tuple[float, float]:
    """(speed [m/s], half-maximum width [diameters]) of the largest impulse crossing a chain.

    `v` is every sphere's velocity (T x N). The impulse is sphere 1's largest peak; its speed
    is the distance from sphere 1 to sphere N over the time between their peaks (each refined
    by a parabola), and its width is the full width at half maximum of the pulse at the
    middle sphere, in time, times that speed. nan when the chain is too short (N < 2).
    """
    n = v.shape[1]
    if n < 2 or len(t) < 3:
        return float("nan"), float("nan")
    dt = t[1] - t[0]

    def peak_after(i: int, start: int, stop: int) -> tuple[int, float]:
        k = start + int(np.argmax(v[start:stop, i]))
        if 0 < k < len(t) - 1:
            y0, y1, y2 = v[k - 1 : k + 2, i]
            curvature = y0 - 2 * y1 + y2
            return k, t[k] + (0.5 * (y0 - y2) / curvature * dt if curvature != 0 else 0.0)
        return k, t[k]

    k1, t1 = peak_after(0, 0, len(t))
    # The pulse reaches sphere N within (N - 1) diameters at 100 m/s (far slower than any wave here).
    reach = k1 + int((n - 1) * diameter / 100.0 / dt) + 2
    _, tn = peak_after(n - 1, k1, min(len(t), reach))
    if tn <= t1:
        return float("nan"), float("nan")
    speed = (n - 1) * diameter / (tn - t1)
    m = n // 2
    km, _ = peak_after(m, k1, min(len(t), reach))
    x = v[:, m]
    half = x[km] / 2
    lo, hi = km, km
    while lo > 0 and x[lo - 1] >= half:
        lo -= 1
    while hi < len(x) - 1 and x[hi + 1] >= half:
        hi += 1
    if lo == 0 or hi == len(x) - 1:
        return speed, float("nan")
    left = t[lo - 1] + (half - x[lo - 1]) / (x[lo] - x[lo - 1]) * dt
    right = t[hi] + (x[hi] - half) / (x[hi] - x[hi + 1]) * dt
    return speed, (right - left) * speed / diameter

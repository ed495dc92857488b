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

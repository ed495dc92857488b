"""The paper's chain by velocity Verlet, written again without granchain: Eqs. 2-4 (tests/independent_rig.py's
constants), Thornton's elastic-plastic contact (Thornton 1997, J. Appl. Mech. 64, 383: yield at the pressure
p_y = 1.6 Y of the softer material, linear loading F_y + pi p_y R* (d - d_y) past it, Hertzian unloading from
the largest overlap), the horn as its ODE (solved by scipy at rtol 1e-12, sampled at the steps), and a reading of
the output's lowest spectral line. The damping takes v + share * dt * a: share 1 the predicted velocity,
1/2 the paper's half-step velocity. Nothing here imports granchain.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from scipy.integrate import solve_ivp
from scipy.signal import find_peaks

from tests.independent_rig import ACRYLIC, STEEL, Rig, constants

STEEL_YIELD, ACRYLIC_YIELD = 2.0e9, 0.07e9  # Pa


def tip_motion(rig: Rig, dt: float, steps: int) -> tuple[np.ndarray, np.ndarray]:
    """The horn tip (displacement [m], velocity [m/s]) at t = s dt, s = 0..steps: x'' + (w/Q) x' + w^2 x =
    w^2 (A/Q) sin(w t) during the burst, free after it."""
    w = 2 * math.pi * rig.frequency
    burst = rig.cycles / rig.frequency
    gain = rig.amplitude / rig.q_factor

    def rhs(t: float, y: np.ndarray, on: bool) -> list[float]:
        return [y[1], (w * w * gain * math.sin(w * t) if on else 0.0) - (w / rig.q_factor) * y[1] - w * w * y[0]]

    t = dt * np.arange(steps + 1)
    out = np.zeros((2, len(t)))
    first = solve_ivp(rhs, (0.0, burst), [0.0, 0.0], args=(True,), method="DOP853", rtol=1e-12, atol=[1e-18, 1e-12],
                      dense_output=True)  # fmt: skip
    second = solve_ivp(rhs, (burst, t[-1] + dt), first.y[:, -1], args=(False,), method="DOP853", rtol=1e-12,
                       atol=[1e-18, 1e-12], dense_output=True)  # fmt: skip
    during = t <= burst
    out[:, during] = first.sol(t[during])
    out[:, ~during] = second.sol(t[~during])
    return out[0], out[1]


def plastic_constants(rig: Rig) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(d_y [m], F_y [N], pi p_y R* [N/m]) of the N+1 contacts (horn: steel/steel, spheres, wall: steel/acrylic)."""
    _, e_s, nu_s = STEEL
    theta_m = e_s / (1 - nu_s**2)
    flat_steel = 1.0 / (2 * (1 - nu_s**2) / e_s)
    flat_wall = 1.0 / ((1 - ACRYLIC[1] ** 2) / ACRYLIC[0] + (1 - nu_s**2) / e_s)
    modulus = np.full(rig.spheres + 1, theta_m / 2)  # E* of two spheres
    modulus[0], modulus[-1] = flat_steel, flat_wall
    radius = np.full(rig.spheres + 1, rig.radius / 2)  # R* of two spheres
    radius[0] = radius[-1] = rig.radius
    p_y = np.full(rig.spheres + 1, 1.6 * STEEL_YIELD)
    p_y[-1] = 1.6 * ACRYLIC_YIELD
    d_y = (math.pi * p_y / (2 * modulus)) ** 2 * radius
    _, k, _ = constants(rig)
    return d_y, k * d_y**1.5, math.pi * p_y * radius


@njit(cache=False)
def _steps(mass, k, d0, lam, plastic, d_y, f_y, slope, tip_u, tip_v, dt, share, every, first, last, dents):  # noqa: ANN001, ANN202
    n = k.shape[0] - 1
    u, v, a, a_new = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
    d_max, k_p, d_p = d0.copy(), k.copy(), np.zeros(n + 1)
    f = np.zeros(n + 1)
    for s in range(tip_u.shape[0]):
        for j in range(n + 1):
            left_u = tip_u[s] if j == 0 else u[j - 1]
            right_u = 0.0 if j == n else u[j]
            left_v = tip_v[s] if j == 0 else v[j - 1] + share * dt * a[j - 1]
            right_v = 0.0 if j == n else v[j] + share * dt * a[j]
            if s == 0:
                left_v = tip_v[s] if j == 0 else v[j - 1]
                right_v = 0.0 if j == n else v[j]
            d = d0[j] + left_u - right_u
            if plastic:
                if d > d_y[j] and d > d_max[j]:
                    d_max[j] = d
                    peak = f_y[j] + slope[j] * (d - d_y[j])
                    e = peak / (k[j] * math.sqrt(d))
                    k_p[j], d_p[j] = peak / e**1.5, d - e
                    force = peak
                else:
                    e = max(d - d_p[j], 0.0)
                    force = k_p[j] * e**1.5
                closed = d > d_p[j]
            else:
                force = k[j] * max(d, 0.0) ** 1.5
                closed = d > 0.0
            f[j] = force + (lam * (left_v - right_v) if closed else 0.0)
        for i in range(n):
            a_new[i] = (f[i] - f[i + 1]) / mass
        if s > 0:
            for i in range(n):
                v[i] += 0.5 * dt * (a[i] + a_new[i])
        for i in range(n):
            a[i] = a_new[i]
        if s % every == 0:
            first[s // every], last[s // every] = v[0], v[n - 1]
        if s + 1 < tip_u.shape[0]:
            for i in range(n):
                u[i] += dt * v[i] + 0.5 * dt * dt * a[i]
    for j in range(n + 1):
        dents[j] = d_p[j]


def run(rig: Rig, dt: float, duration: float, share: float, plastic: bool, output_interval: float = 10e-9
        ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:  # fmt: skip
    """(t, sphere 1's velocity, the last sphere's velocity at the output interval, the dents d_p [m])."""
    mass, k, d0 = constants(rig)
    d_y, f_y, slope = plastic_constants(rig)
    assert np.all(d0 < d_y)  # the precompression alone yields no contact
    steps = int(round(duration / dt))
    every = int(round(output_interval / dt))
    tip_u, tip_v = tip_motion(rig, dt, steps)
    samples = steps // every + 1
    first, last, dents = np.zeros(samples), np.zeros(samples), np.zeros(rig.spheres + 1)
    _steps(mass, k, d0, rig.damping, plastic, d_y, f_y, slope, tip_u, tip_v, dt, share, every, first, last, dents)
    return np.arange(samples) * output_interval, first, last, dents


def lowest_line(output: np.ndarray, rate: float, floor: float = 5e3) -> float:
    """The lowest peak [Hz] above `floor` of the output's amplitude spectrum at least a quarter of its largest,
    refined by a parabola through it and its neighbours."""
    a = np.abs(np.fft.rfft(output))
    f = np.fft.rfftfreq(len(output), 1 / rate)
    band = f >= floor
    top = a[band].max()
    peaks, _ = find_peaks(a, height=0.25 * top, prominence=0.125 * top)
    p = int(peaks[f[peaks] >= floor][0])
    left, mid, right = a[p - 1], a[p], a[p + 1]
    return float(f[p] + 0.5 * (left - right) / (left - 2 * mid + right) * (f[1] - f[0]))


def spectral_order(line: float, frequency: float) -> int | None:
    """k when the line is within 5% of f/k, else None."""
    k = round(frequency / line)
    return k if k >= 1 and abs(line * k / frequency - 1) <= 0.05 else None

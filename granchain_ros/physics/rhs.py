"""The equations of motion as a right-hand side dy/dt = f(t, y), for the general-purpose integrators.

y = [u_1..u_N, v_1..v_N]; the horn tip is evaluated in closed form at any t (`tip_at`), the
contact forces are the same `contact_forces` the Verlet kernel uses, with the same effect flags.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .kernels import contact_forces


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def tip_at(t, c):  # noqa: ANN001, ANN201
    """Horn tip (displacement [m], velocity [m/s]) at time t for coefficients from `tip_coefficients`."""
    if t < 0.0:
        return 0.0, 0.0
    w, tb = c[2], c[3]
    if c[0] == 0.0:
        if t < tb:
            return c[1] * math.sin(w * t), c[1] * w * math.cos(w * t)
        return 0.0, 0.0
    decay, wd = c[4], c[5]
    if t < tb:
        hr, hi = c[6], c[7]
        s, co = math.sin(w * t), math.cos(w * t)
        x0, v0, tau = -hi, -w * hr, t
        px, pv = hr * s + hi * co, w * (hr * co - hi * s)
    else:
        x0, v0, tau = c[8], c[9], t - tb
        px, pv = 0.0, 0.0
    envelope = math.exp(-decay * tau)
    cd, sd = math.cos(wd * tau), math.sin(wd * tau)
    b = (v0 + decay * x0) / wd
    x = envelope * (x0 * cd + b * sd)
    v = envelope * ((wd * b - decay * x0) * cd - (wd * x0 + decay * b) * sd)
    return px + x, pv + v


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def derivative(damping, precompression, t, y, horn, k, d0, lam, inv_m, force, out, u, v):  # noqa: ANN001, ANN201
    """out = dy/dt at (t, y); `force` receives the N+1 contact forces; u, v are scratch arrays of N.

    (Copying into scratch arrays is three times faster than slicing y for short chains.)
    """
    n = k.shape[0] - 1
    for i in range(n):
        u[i] = y[i]
        v[i] = y[n + i]
    hu, hv = tip_at(t, horn)
    contact_forces(damping, precompression, u, v, v, hu, hv, k, d0, lam, 0.0, force)
    for i in range(n):
        out[i] = v[i]
        out[n + i] = (force[i] - force[i + 1]) * inv_m


def scipy_rhs(scene_constants: tuple, flags: tuple[bool, bool]):  # noqa: ANN201
    """f(t, y) for scipy's solve_ivp (a Python callback around the compiled derivative)."""
    horn, k, d0, lam, inv_m = scene_constants
    force = np.zeros(len(k))
    u, v = np.zeros(len(k) - 1), np.zeros(len(k) - 1)

    def f(t: float, y: np.ndarray) -> np.ndarray:
        out = np.empty_like(y)
        derivative(flags[0], flags[1], t, y, horn, k, d0, lam, inv_m, force, out, u, v)
        return out

    return f

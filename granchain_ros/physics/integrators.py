"""The integrators besides velocity Verlet: RK4, adaptive Dormand-Prince 5(4) with contact events,
and scipy's solve_ivp methods on the same right-hand side.

All of them honour the scene's effect set (the compiled code takes the same compile-time
flags as the Verlet kernel) and write the output on the same grid t_k = k * dt * every, so
results of different methods compare sample by sample.

Dormand-Prince 5(4) ("dopri5"): FSAL, error per component against atol + rtol |y| with atol
set from the drive's scales (tip amplitude A for displacements, A w for velocities),
step-size control 0.9 err^(-1/5) within [0.2, 5], the 4th-order continuous extension for
the output grid, and contact events: when a step changes the open/closed state of a contact,
the crossing of the overlap through zero is located on the continuous extension and the step
is retried to end just past it, so no step straddles the kink of delta^1.5 or the jump of the
damping term.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache

import numpy as np
from numba import njit
from scipy.integrate import solve_ivp

from ..instruments.horn import horn_for_scene, tip_coefficients
from .contact import chain_constants
from .kernels import contact_forces
from .rhs import derivative, scipy_rhs, tip_at
from .scene import Scene

# Bisections locating a contact change on the step's continuous extension (2^-32 of the step).
BISECTIONS = 32


@dataclass
class IntegratorStats:
    steps: int = 0  # accepted steps
    rejected: int = 0
    events: int = 0  # contact onsets and losses located
    evaluations: int = 0  # right-hand-side evaluations
    wall_time: float = 0.0  # s


# ----------------------------------------------------------------------------- RK4


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _rk4(damping, precompression, y, dt, steps, every, horn, k, d0, lam, inv_m, out_y):  # noqa: ANN001, ANN202
    n2 = y.shape[0]
    force = np.zeros(k.shape[0])
    su = np.empty(n2 // 2)
    sv = np.empty(n2 // 2)
    k1 = np.empty(n2)
    k2 = np.empty(n2)
    k3 = np.empty(n2)
    k4 = np.empty(n2)
    tmp = np.empty(n2)
    out_y[0, :] = y
    written = 1
    for s in range(steps):
        t = s * dt
        derivative(damping, precompression, t, y, horn, k, d0, lam, inv_m, force, k1, su, sv)
        for i in range(n2):
            tmp[i] = y[i] + 0.5 * dt * k1[i]
        derivative(damping, precompression, t + 0.5 * dt, tmp, horn, k, d0, lam, inv_m, force, k2, su, sv)
        for i in range(n2):
            tmp[i] = y[i] + 0.5 * dt * k2[i]
        derivative(damping, precompression, t + 0.5 * dt, tmp, horn, k, d0, lam, inv_m, force, k3, su, sv)
        for i in range(n2):
            tmp[i] = y[i] + dt * k3[i]
        derivative(damping, precompression, t + dt, tmp, horn, k, d0, lam, inv_m, force, k4, su, sv)
        for i in range(n2):
            y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        if (s + 1) % every == 0:
            out_y[written, :] = y
            written += 1
    return written


# ----------------------------------------------------------------------------- Dormand-Prince 5(4)

# Butcher tableau, 5th-order weights (= last row), error weights b5 - b4, dense-output weights.
_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
_A = np.zeros((7, 7))
_A[1, :1] = [1 / 5]
_A[2, :2] = [3 / 40, 9 / 40]
_A[3, :3] = [44 / 45, -56 / 15, 32 / 9]
_A[4, :4] = [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729]
_A[5, :5] = [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656]
_A[6, :6] = [35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84]
_E = np.array([71 / 57600, 0.0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40])
_D = np.array(
    [
        -12715105075 / 11282082432,
        0.0,
        87487479700 / 32700410799,
        -10690763975 / 1880347072,
        701980252875 / 199316789632,
        -1453857185 / 822651844,
        69997945 / 29380423,
    ]
)


@njit(cache=True, nogil=True, inline="always")
def _dense(theta, y0, r2, r3, r4, r5, i):  # noqa: ANN001, ANN202
    return y0[i] + theta * (r2[i] + (1.0 - theta) * (r3[i] + theta * (r4[i] + (1.0 - theta) * r5[i])))


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _overlap(precompression, j, t, y, horn, d0, n, theta, y0, r2, r3, r4, r5, use_dense):  # noqa: ANN001, ANN202
    """Overlap of contact j at state y (or at theta on the step's continuous extension)."""
    if j == 0:
        left = tip_at(t, horn)[0]
    elif use_dense:
        left = _dense(theta, y0, r2, r3, r4, r5, j - 1)
    else:
        left = y[j - 1]
    if j == n:
        right = 0.0
    elif use_dense:
        right = _dense(theta, y0, r2, r3, r4, r5, j)
    else:
        right = y[j]
    d = left - right
    if precompression:
        d += d0[j]
    return d


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _dopri5(  # noqa: ANN202
    damping,  # noqa: ANN001
    precompression,  # noqa: ANN001
    y,  # noqa: ANN001
    t_end,  # noqa: ANN001
    h_out,  # noqa: ANN001
    n_out,  # noqa: ANN001
    h0,  # noqa: ANN001
    rtol,  # noqa: ANN001
    atol,  # noqa: ANN001
    events,  # noqa: ANN001
    horn,  # noqa: ANN001
    k,  # noqa: ANN001
    d0,  # noqa: ANN001
    lam,  # noqa: ANN001
    inv_m,  # noqa: ANN001
    out_y,  # noqa: ANN001
    stats,  # noqa: ANN001
):
    n2 = y.shape[0]
    n = n2 // 2
    force = np.zeros(k.shape[0])
    su = np.empty(n)
    sv = np.empty(n)
    stages = np.zeros((7, n2))
    tmp = np.empty(n2)
    y_new = np.empty(n2)
    r2 = np.empty(n2)
    r3 = np.empty(n2)
    r4 = np.empty(n2)
    r5 = np.empty(n2)
    t = 0.0
    h = h0
    derivative(damping, precompression, t, y, horn, k, d0, lam, inv_m, force, stages[0], su, sv)
    stats[3] += 1
    out_y[0, :] = y
    next_out = 1
    h_min = 1e-9 * h_out
    rejected = False
    resume_h = 0.0
    while t < t_end and next_out < n_out:
        if t + h > t_end:
            h = t_end - t
        # Stages 2..7 (stage 7 is the derivative at the new point: FSAL).
        for s in range(1, 7):
            for i in range(n2):
                acc = 0.0
                for r in range(s):
                    acc += _A[s, r] * stages[r, i]
                tmp[i] = y[i] + h * acc
            if s == 6:
                y_new[:] = tmp
            derivative(damping, precompression, t + _C[s] * h, tmp, horn, k, d0, lam, inv_m, force, stages[s], su, sv)
        stats[3] += 6
        err = 0.0
        for i in range(n2):
            e = 0.0
            for r in range(7):
                e += _E[r] * stages[r, i]
            scale = atol[i] + rtol * max(abs(y[i]), abs(y_new[i]))
            err += (h * e / scale) ** 2
        err = math.sqrt(err / n2)
        if not math.isfinite(err):
            return t  # the caller reports a non-finite state
        if err > 1.0:
            h *= max(0.2, 0.9 * err**-0.2)
            stats[1] += 1
            rejected = True
            continue
        # Continuous extension of this step.
        for i in range(n2):
            r2[i] = y_new[i] - y[i]
            r3[i] = h * stages[0, i] - r2[i]
            r4[i] = r2[i] - h * stages[6, i] - r3[i]
            acc = 0.0
            for r in range(7):
                acc += _D[r] * stages[r, i]
            r5[i] = h * acc
        if events and h > h_min:
            theta_event = 2.0
            for j in range(n + 1):
                before = _overlap(precompression, j, t, y, horn, d0, n, 0.0, y, r2, r3, r4, r5, False)
                after = _overlap(precompression, j, t + h, y_new, horn, d0, n, 1.0, y, r2, r3, r4, r5, False)
                # A contact that only grazes (overlap within the displacement tolerance on both
                # sides) carries no force worth a step of its own: locating it would only chase
                # zero-overlap chatter with ever smaller steps.
                if (before > 0.0) != (after > 0.0) and max(abs(before), abs(after)) > atol[0]:
                    lo, hi = 0.0, 1.0
                    for _ in range(BISECTIONS):
                        mid = 0.5 * (lo + hi)
                        d = _overlap(precompression, j, t + mid * h, y, horn, d0, n, mid, y, r2, r3, r4, r5, True)
                        if (d > 0.0) == (before > 0.0):
                            lo = mid
                        else:
                            hi = mid
                    if hi < theta_event:
                        theta_event = hi
            if theta_event < 1.0 - 1e-6:
                # Retry the step so that it ends just past the first contact change; the step
                # after it may again be as long as this one, which passed the error test.
                resume_h = h
                h = max(theta_event * h * (1.0 + 1e-7), h_min)
                stats[2] += 1
                continue
        # Accepted: fill the output grid inside (t, t + h].
        while next_out < n_out and next_out * h_out <= t + h * (1.0 + 1e-12):
            theta = min(1.0, (next_out * h_out - t) / h)
            for i in range(n2):
                out_y[next_out, i] = _dense(theta, y, r2, r3, r4, r5, i)
            next_out += 1
        t += h
        y[:] = y_new
        stages[0, :] = stages[6, :]
        stats[0] += 1
        factor = 5.0 if err == 0.0 else min(5.0, max(0.2, 0.9 * err**-0.2))
        if rejected:  # no growth right after a rejection (Hairer's safeguard against oscillating steps)
            factor = min(factor, 1.0)
            rejected = False
        h *= factor
        if resume_h > 0.0:
            h = max(h, resume_h)
            resume_h = 0.0
    return t


# ----------------------------------------------------------------------------- per effect set


@cache
def rk4_kernel(damping: bool, precompression: bool) -> Callable:
    """RK4 compiled for one effect set (the flags are compile-time constants, as for Verlet)."""
    DAMPING, PRECOMPRESSION = damping, precompression

    @njit(cache=True, nogil=True, error_model="numpy")
    def run(y, dt, steps, every, horn, k, d0, lam, inv_m, out_y):  # noqa: ANN001, ANN202
        return _rk4(DAMPING, PRECOMPRESSION, y, dt, steps, every, horn, k, d0, lam, inv_m, out_y)

    return run


@cache
def dopri5_kernel(damping: bool, precompression: bool) -> Callable:
    """Dormand-Prince 5(4) with contact events, compiled for one effect set."""
    DAMPING, PRECOMPRESSION = damping, precompression

    @njit(cache=True, nogil=True, error_model="numpy")
    def run(y, t_end, h_out, n_out, h0, rtol, atol, events, horn, k, d0, lam, inv_m, out_y, stats):  # noqa: ANN001, ANN202
        return _dopri5(DAMPING, PRECOMPRESSION, y, t_end, h_out, n_out, h0, rtol, atol, events, horn, k, d0, lam,
                       inv_m, out_y, stats)  # fmt: skip

    return run


# ----------------------------------------------------------------------------- driver


def output_grid(scene: Scene) -> np.ndarray:
    """The output times every method writes: t_k = k * dt * every, up to the scene's steps."""
    count = scene.steps // scene.output_every + 1
    return np.arange(count) * (scene.dt * scene.output_every)


def _constants(scene: Scene) -> tuple:
    c = chain_constants(scene)
    horn = tip_coefficients(horn_for_scene(scene))
    return horn, c.stiffness, c.static_overlap, c.damping, 1.0 / c.mass


def tolerances(scene: Scene, rtol: float) -> np.ndarray:
    """Absolute tolerances per component from the drive's scales: A for u, A w for v."""
    a = max(scene.drive.amplitude, 1e-9)
    n = scene.spheres
    return np.concatenate([np.full(n, rtol * a), np.full(n, rtol * a * scene.drive.angular_frequency)])


def integrate(scene: Scene, y0: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, IntegratorStats]:
    """Integrate with the scene's (non-Verlet) method; returns (t, y on the output grid, stats)."""
    flags = (scene.has("contact_damping"), scene.has("precompression"))
    horn, k, d0, lam, inv_m = _constants(scene)
    n = scene.spheres
    t = output_grid(scene)
    y = np.zeros(2 * n) if y0 is None else np.array(y0, dtype=float)
    out = np.full((len(t), 2 * n), np.nan)
    stats = IntegratorStats()
    started = time.perf_counter()
    method = scene.method
    if method == "rk4":
        steps = (len(t) - 1) * scene.output_every
        rk4_kernel(*flags)(y, scene.dt, steps, scene.output_every, horn, k, d0, lam, inv_m, out)
        stats.steps, stats.evaluations = steps, 4 * steps
    elif method == "dopri5":
        counters = np.zeros(4, dtype=np.int64)
        dopri5_kernel(*flags)(y, t[-1], t[1] - t[0] if len(t) > 1 else scene.dt, len(t), scene.dt, scene.rtol,
                tolerances(scene, scene.rtol), True, horn, k, d0, lam, inv_m, out, counters)  # fmt: skip
        stats.steps, stats.rejected, stats.events, stats.evaluations = (int(x) for x in counters)
    elif method.startswith("scipy_"):
        rhs = scipy_rhs((horn, k, d0, lam, inv_m), flags)
        calls = [0]

        def counted(tt: float, yy: np.ndarray) -> np.ndarray:
            calls[0] += 1
            return rhs(tt, yy)

        name = {"scipy_dop853": "DOP853", "scipy_lsoda": "LSODA", "scipy_radau": "Radau"}[method]
        solution = solve_ivp(counted, (0.0, t[-1]), y, method=name, t_eval=t, rtol=scene.rtol,
                             atol=tolerances(scene, scene.rtol), first_step=scene.dt)  # fmt: skip
        out[: solution.y.shape[1]] = solution.y.T
        # solve_ivp does not report its step count; evaluations are its work measure.
        stats.steps, stats.evaluations = calls[0], calls[0]
    else:
        raise ValueError(f"integrate() does not run method {method!r}")
    stats.wall_time = time.perf_counter() - started
    return t, out, stats


@njit(cache=True, nogil=True, error_model="numpy")
def _forces_on_grid(damping, precompression, u, v, horn_u, horn_v, k, d0, lam, out):  # noqa: ANN001, ANN202
    for s in range(u.shape[0]):
        contact_forces(damping, precompression, u[s], v[s], v[s], horn_u[s], horn_v[s], k, d0, lam, 0.0, out[s])


def forces_on_grid(scene: Scene, u: np.ndarray, v: np.ndarray, horn_u: np.ndarray, horn_v: np.ndarray) -> np.ndarray:
    """Contact forces (T x N+1) for states on the output grid."""
    c = chain_constants(scene)
    out = np.empty((len(u), scene.spheres + 1))
    _forces_on_grid(scene.has("contact_damping"), scene.has("precompression"), np.ascontiguousarray(u),
                    np.ascontiguousarray(v), horn_u, horn_v, c.stiffness, c.static_overlap, c.damping, out)  # fmt: skip
    return out

"""The equations of motion as a right-hand side dy/dt = f(t, y), for the general-purpose integrators.

y = [u_1..u_N, v_1..v_N]; the horn tip is the drive's closed form at any t (`drive.drive_at` of
the drive's schedule), the contact forces are the same `contact_forces` the Verlet kernel uses,
and the holder's the same `holder_force`, with the same effect flags (a `KernelEffects`). The
right-hand side reads the contacts' plastic history in `chain` and never moves it: the
integrators move it after each accepted step (`kernels.record_plastic_history`).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numba import njit

from .contact import KernelChain
from .drive import drive_at
from .kernels import KernelEffects, contact_forces, holder_force


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def derivative(damping, precompression, nontensile_damping, plasticity, holder_friction, t, y, schedule, chain, force,  # noqa: ANN001, ANN201
               out, u, v):  # noqa: ANN001  # fmt: skip
    """out = dy/dt at (t, y) for the drive `schedule`; `force` receives the N+1 contact forces.

    u, v are scratch arrays of N (copying into scratch arrays is three times faster than slicing y for short chains).
    """
    hu, hv = drive_at(t, schedule)
    derivative_at_tip(damping, precompression, nontensile_damping, plasticity, holder_friction, hu, hv, y, chain, force,
                      out, u, v)  # fmt: skip


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def derivative_at_tip(damping, precompression, nontensile_damping, plasticity, holder_friction, horn_u, horn_v, y,  # noqa: ANN001, ANN201
                      chain, force, out, u, v):  # noqa: ANN001  # fmt: skip
    """`derivative` with the tip given (displacement horn_u [m], velocity horn_v [m/s] at the time meant).

    The adaptive kernel evaluates the tip at all the stage times of a step first (independent
    evaluations overlap in the processor, where one after another they wait on each other).
    """
    n = u.shape[0]
    for i in range(n):
        u[i] = y[i]
        v[i] = y[n + i]
    contact_forces(damping, precompression, nontensile_damping, plasticity, u, v, v, horn_u, horn_v, chain, 0.0, force,
                   False)  # fmt: skip
    inv_m, holder = chain.inverse_mass, chain.holder
    drag, friction, inverse_slip = holder[0], holder[1], 1.0 / holder[2]
    for i in range(n):
        out[i] = v[i]
        holder_i = holder_force(holder_friction, v[i], drag, friction, inverse_slip)
        out[n + i] = (force[i] - force[i + 1] - holder_i) * inv_m


def scipy_rhs(schedule: np.ndarray, chain: KernelChain, effects: KernelEffects) -> Callable:
    """f(t, y) for scipy's integrators (a Python callback around the compiled derivative)."""
    n = len(chain.stiffness) - 1
    force, u, v = np.zeros(n + 1), np.zeros(n), np.zeros(n)

    def f(t: float, y: np.ndarray) -> np.ndarray:
        out = np.empty_like(y)
        derivative(*effects, t, y, schedule, chain, force, out, u, v)
        return out

    return f

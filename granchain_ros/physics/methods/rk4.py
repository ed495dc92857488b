"""The classic 4th-order Runge-Kutta method at a fixed step, on the model's right-hand side."""

from __future__ import annotations

from collections.abc import Callable
from functools import cache

import numpy as np
from numba import njit

from ..drive import drive_times
from ..model import PLASTICITY, derivative_at_tip, record_plastic_history
from .base import GeneralIntegration


@njit(cache=True, nogil=True, error_model="numpy")
def _rk4(effects, y, dt, first_step, steps, every, schedule, chain, out):  # noqa: ANN001, ANN202
    """Take `steps` RK4 steps from step `first_step` (t = first_step dt); write y after each multiple of `every`.

    With `plasticity` the history moves to each step's end state (its stages only read it): a turn from
    loading to unloading inside a step is taken at the step's end, within one step of 1 ns.
    """
    n2 = y.shape[0]
    force = np.zeros(chain.stiffness.shape[0])
    su = np.empty(n2 // 2)
    sv = np.empty(n2 // 2)
    k1 = np.empty(n2)
    k2 = np.empty(n2)
    k3 = np.empty(n2)
    k4 = np.empty(n2)
    tmp = np.empty(n2)
    # The tip at the step's three stage times (t, t + dt/2, t + dt), in one call of the drive: the same numbers
    # as one `drive_at` per stage, with one call instead of four.
    times, tip_u, tip_v = np.empty(3), np.empty(3), np.empty(3)
    written = 0
    for s in range(first_step, first_step + steps):
        t = s * dt
        times[0], times[1], times[2] = t, t + 0.5 * dt, t + dt
        drive_times(schedule, times, tip_u, tip_v)
        derivative_at_tip(effects, tip_u[0], tip_v[0], y, chain, force, k1, su, sv)
        for i in range(n2):
            tmp[i] = y[i] + 0.5 * dt * k1[i]
        derivative_at_tip(effects, tip_u[1], tip_v[1], tmp, chain, force, k2, su, sv)
        for i in range(n2):
            tmp[i] = y[i] + 0.5 * dt * k2[i]
        derivative_at_tip(effects, tip_u[1], tip_v[1], tmp, chain, force, k3, su, sv)
        for i in range(n2):
            tmp[i] = y[i] + dt * k3[i]
        derivative_at_tip(effects, tip_u[2], tip_v[2], tmp, chain, force, k4, su, sv)
        for i in range(n2):
            y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        if effects & PLASTICITY:
            record_plastic_history(effects, tip_u[2], y, chain)
        if (s + 1) % every == 0:
            for i in range(n2):
                out[written, i] = y[i]
            written += 1
    return written


@cache
def rk4_kernel(effects: int) -> Callable:
    """RK4 compiled for the effect set `effects` (`EffectSet.code`, a constant of the closure, as for Verlet)."""

    @njit(cache=True, nogil=True, error_model="numpy")
    def run(y, dt, first_step, steps, every, schedule, chain, out):  # noqa: ANN001, ANN202
        return _rk4(effects, y, dt, first_step, steps, every, schedule, chain, out)

    return run


class RK4Integration(GeneralIntegration):
    """Classic 4th-order Runge-Kutta at the solver's fixed step."""

    EVALUATIONS_PER_STEP = 4

    def states(self, first: int, count: int) -> np.ndarray:
        out = self.y_out[first : first + count]
        if first == 0 and count:
            out[0] = self.y  # the t = 0 sample
            first, rows = 1, out[1:]
        else:
            rows = out
        every = self.grid.every
        steps = len(rows) * every
        run = rk4_kernel(self.effects.code)
        run(self.y, self.grid.dt, (first - 1) * every, steps, every, self.schedule, self.chain, rows)
        self.steps += steps
        return out

"""The integrators besides velocity Verlet: RK4, the adaptive Dormand-Prince pairs 5(4) and 8(5,3) with
contact events, and scipy's integrators (DOP853, LSODA, Radau) on the same right-hand side.

All of them honour the scene's effect set (the compiled code takes the same compile-time
flags as the Verlet kernel), see the drive through its compiled closed form at any time, and
write the output on the same grid t_k = k * dt * every, so results of different methods
compare sample by sample. Each is an `Integration` that `simulate`'s driver loop advances a
number of output samples at a time: the compiled ones keep their whole state between calls
(the adaptive kernel stops after an accepted step and goes on from there), so a run cut into
pieces gives bit for bit the numbers of one call. The output arrays of a run are allocated
once; the kernels write the states on the grid into them as they step, and one compiled pass
per piece adds the tip and the contact forces there.

The adaptive pairs ("dopri5", "dop853"; tableaus and sources in physics.tableaus) share one
kernel, `_adaptive`, specialised by a compile-time flag:
- Dormand-Prince 5(4): 7 stages with FSAL, the error of the 4th-order embedded solution, its
  4th-order continuous extension (Hairer's DOPRI5, after Shampine 1986);
- Dormand-Prince 8(5,3), as in Hairer's dop853.f: 12 stages of an 8th-order step, f at the new
  point (FSAL), the 5th-order error estimate corrected by the 3rd-order one,
  err = h E5^2 / sqrt(n (E5^2 + 0.01 E3^2)), and the 7th-order dense output from three more
  stages, evaluated only for a step that holds an output sample or a contact event.
Both measure the error per component against atol + rtol max(|y_n|, |y_n+1|), atol set from
the drive's scales (tip amplitude A for displacements, A w for velocities), and control the
step as E. Hairer, S. P. Norsett and G. Wanner, Solving Ordinary Differential Equations I, 2nd
ed., Sec. II.4 do (h_new = h min(MAX, max(MIN, SAFETY err^(-1/(q+1)))), no growth right after a
rejection; dopri5 q = 4 with h_new/h in [0.2, 5], dop853 q = 7 with [1/3, 6], dop853.f's
defaults). Contact events: when a step changes the open/closed state of a contact, the crossing
of the overlap through zero is located on the step's dense output and the step is retried to
end just past it, so no step straddles the kink of delta^1.5 or the jump of the damping term.
The events are looked for before the error test: a step across a contact change fails that
test for the kink rather than for its length, and shortening it by its error estimate alone
took one rejection after another (on paper-6, five in a row per contact change: half of all
steps tried). A failed step whose first contact change lies within the length its error allows
is cut there instead; only a step that passed the test may be followed by one as long.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import cache
from typing import NamedTuple

import numpy as np
from numba import njit

from ..base.errors import SimulationError
from .contact import MAX_OVERLAP, RESIDUAL_OVERLAP, YIELD_OVERLAP, chain_constants
from .drive import drive_at, drive_steps, drive_times
from .kernels import KernelEffects, kernel_effects, record_plastic_history, sampled_contact_terms
from .rhs import derivative, derivative_at_tip, scipy_rhs
from .scene import Scene
from .solver import Solver, TimeGrid
from .stepper import Block
from .tableaus import DOP853_A, DOP853_C, DOP853_D, DOP853_E3, DOP853_E5, DOPRI5_A, DOPRI5_C, DOPRI5_D, DOPRI5_E

#: A contact change is located on the step's dense output to 2^-32 of the step (Illinois iterations, at most
#: MAX_ROOT_ITERATIONS; bisection would take 32).
EVENT_RESOLUTION = 2.0**-32
MAX_ROOT_ITERATIONS = 64
#: A plastic contact's turn from loading to unloading (its closing speed through zero) is bisected to 2^-32 of the step.
BISECTIONS = 32
#: Step-size control (Hairer, Norsett, Wanner I, Sec. II.4): safety factor, bounds on the change
#: of h per step, and the exponent -1/(q+1) of the error for an embedded estimate of order q.
SAFETY = 0.9
MIN_FACTOR = 0.2
MAX_FACTOR = 5.0
ERROR_EXPONENT = -0.2
DOP853_MIN_FACTOR = 0.333
DOP853_MAX_FACTOR = 6.0
DOP853_ERROR_EXPONENT = -1.0 / 8.0


class Integration:
    """One method's run of one scene, advanced piece by piece by `simulate`'s driver loop.

    `advance(samples)` integrates on and returns the next output samples as a `Block` (a
    method may return fewer or more than asked: Verlet goes one block of steps at a time);
    `samples_done`, `steps` and `finished` say where the run stands; `output(blocks)` is the
    whole run's output from the blocks it returned.
    """

    def __init__(self, scene: Scene, solver: Solver, grid: TimeGrid) -> None:
        self.scene, self.solver, self.grid = scene, solver, grid
        self.samples_done = 0
        self.steps = 0  # integration steps (adaptive methods: accepted steps; scipy's: evaluations)

    @property
    def finished(self) -> bool:
        return self.samples_done >= self.grid.samples

    @property
    def fraction(self) -> float:
        """Share of the run done, 0..1."""
        return min(1.0, self.samples_done / self.grid.samples)

    def advance(self, samples: int) -> Block:
        raise NotImplementedError

    def output(self, blocks: list[Block]) -> Block:
        """The run's output so far, from the blocks `advance` returned."""
        return Block.concatenate(blocks, self.scene.spheres)


class GeneralIntegration(Integration):
    """The methods that see the tip in closed form at any time and write states y = [u, v] on the grid.

    The run's output arrays (every output sample) are allocated once; `states` fills rows of
    `y_out` (whose two halves are the output's u and v), `finish_block` the tip and forces of those
    rows; the blocks are views of them.
    """

    def __init__(
        self, scene: Scene, solver: Solver, grid: TimeGrid, initial_velocity: np.ndarray | None = None
    ) -> None:
        super().__init__(scene, solver, grid)
        self.flags = kernel_effects(scene)
        self.horn = scene.horn()
        self.schedule = scene.drive_schedule()
        constants = chain_constants(scene)
        self.chain = constants.arrays()  # its plastic history is the integration's, moved at accepted steps
        self.output_chain = constants.arrays()  # the history as the output samples see it (`_grid_outputs`)
        n, samples = scene.spheres, grid.samples
        self.y = np.zeros(2 * n)  # from rest, or with the spheres' velocities [m/s] given (as ChainStepper takes them)
        if initial_velocity is not None:
            self.y[n:] = initial_velocity
        self.y_out = np.empty((samples, 2 * n))  # `states` sets the rows a method could not reach to NaN
        self.t_out = np.arange(samples) * grid.output_interval
        self.u_out, self.v_out = self.y_out[:, :n], self.y_out[:, n:]  # the output's u and v are views of y
        self.force_out = np.empty((samples, n + 1))
        self.horn_u_out, self.horn_v_out = np.empty(samples), np.empty(samples)
        self.stopped = False  # a non-finite state ended the run

    @property
    def finished(self) -> bool:
        return self.stopped or self.samples_done >= self.grid.samples

    def advance(self, samples: int) -> Block:
        first = self.samples_done
        count = max(0, min(samples, self.grid.samples - first))
        return self.finish_block(first, self.states(first, count))

    def states(self, first: int, count: int) -> np.ndarray:
        """y (count x 2N) at output samples first .. first+count-1 (rows of `y_out`); unreached rows stay NaN."""
        raise NotImplementedError

    def finish_block(self, first: int, y: np.ndarray) -> Block:
        """The output block of states `y` from sample `first` on; a non-finite state ends the run there."""
        n = self.scene.spheres
        bad = _first_non_finite_row(y)
        good = len(y) if bad < 0 else bad
        rows = slice(first, first + good)
        if good and not np.shares_memory(y, self.y_out):  # states made elsewhere (never by the methods here)
            self.y_out[rows] = y[:good]
        _grid_outputs(self.flags, self.y_out[rows], first, self.grid.output_interval, self.schedule,
                      self.output_chain, self.force_out[rows], self.horn_u_out[rows],
                      self.horn_v_out[rows])  # fmt: skip
        block = self._view(first, first + good)
        self.samples_done += good
        if bad >= 0:
            row = y[bad]
            sphere = int(np.flatnonzero(~(np.isfinite(row[:n]) & np.isfinite(row[n:])))[0]) + 1
            self.stopped = True  # nothing more to do
            raise SimulationError(
                f"{self.solver.method} gave a non-finite state at output sample {first + bad} "
                f"(t = {self.t_out[first + bad]:.9g} s), first at sphere {sphere}; the output before it is kept",
                partial=block,
            )
        return block

    def _view(self, start: int, stop: int) -> Block:
        rows = slice(start, stop)
        return Block(self.t_out[rows], self.u_out[rows], self.v_out[rows], self.force_out[rows],
                     self.horn_u_out[rows], self.horn_v_out[rows], start * self.grid.every)  # fmt: skip

    def output(self, blocks: list[Block]) -> Block:
        """The samples written so far, as they lie in the run's arrays (no copy)."""
        return self._view(0, min(self.samples_done, self.grid.samples))


@njit(cache=True, nogil=True, error_model="numpy")
def _first_non_finite_row(y):  # noqa: ANN001, ANN202
    """Index of the first row of y holding a NaN or an infinity, -1 if none."""
    for s in range(y.shape[0]):
        for i in range(y.shape[1]):
            if not np.isfinite(y[s, i]):
                return s
    return -1


def _grid_outputs(effects, y, first, h_out, schedule, chain, force, horn_u, horn_v):  # noqa: ANN001, ANN202
    """For states y (T x 2N) at output samples first.. (t_k = k h_out): the tip and the contact forces.

    The contact forces are `kernels.sampled_contact_terms`' (the one contact law), with the plastic
    history of `chain` moved from sample to sample (a plastic run's forces need fine output to resolve
    the peaks; the integration itself moves its own history at every accepted step).
    """
    n = force.shape[1] - 1
    drive_steps(schedule, h_out, first, y.shape[0], horn_u, horn_v)  # = drive_at(k h_out), vectorised
    count = y.shape[0]
    sampled_contact_terms(*effects.contact, y[:, :n], y[:, n:], horn_u, horn_v, chain, force, np.empty((count, n + 1)),
                          np.empty(count), np.empty(count))  # fmt: skip


def tolerances(scene: Scene, rtol: float) -> np.ndarray:
    """Absolute tolerances per component from the drive's scales: A for u, A w for v."""
    a = max(scene.drive.amplitude, 1e-9)
    n = scene.spheres
    return np.concatenate([np.full(n, rtol * a), np.full(n, rtol * a * scene.drive.angular_frequency)])


# ----------------------------------------------------------------------------- RK4


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _rk4(damping, precompression, nontensile_damping, plasticity, holder_friction, y, dt, first_step, steps, every,  # noqa: ANN001, ANN202
         schedule, chain, out):  # noqa: ANN001  # fmt: skip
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
    written = 0
    for s in range(first_step, first_step + steps):
        t = s * dt
        derivative(damping, precompression, nontensile_damping, plasticity, holder_friction, t, y,
                   schedule, chain, force, k1, su, sv)  # fmt: skip
        for i in range(n2):
            tmp[i] = y[i] + 0.5 * dt * k1[i]
        derivative(damping, precompression, nontensile_damping, plasticity, holder_friction, t + 0.5 * dt, tmp,
                   schedule, chain, force, k2, su, sv)  # fmt: skip
        for i in range(n2):
            tmp[i] = y[i] + 0.5 * dt * k2[i]
        derivative(damping, precompression, nontensile_damping, plasticity, holder_friction, t + 0.5 * dt, tmp,
                   schedule, chain, force, k3, su, sv)  # fmt: skip
        for i in range(n2):
            tmp[i] = y[i] + dt * k3[i]
        # The tip at t + dt serves the last stage and the plastic history (one closed form inlined less).
        end_u, end_v = drive_at(t + dt, schedule)
        derivative_at_tip(damping, precompression, nontensile_damping, plasticity, holder_friction, end_u, end_v, tmp,
                          chain, force, k4, su, sv)  # fmt: skip
        for i in range(n2):
            y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        if plasticity:
            record_plastic_history(precompression, end_u, y, chain)
        if (s + 1) % every == 0:
            for i in range(n2):
                out[written, i] = y[i]
            written += 1
    return written


@cache
def rk4_kernel(
    damping: bool,
    precompression: bool,
    nontensile_damping: bool = False,
    plasticity: bool = False,
    holder_friction: bool = False,
) -> Callable:
    """RK4 compiled for one effect set (the flags, in KERNEL_EFFECTS order, compile-time constants as for Verlet)."""

    @njit(cache=True, nogil=True, error_model="numpy")
    def run(y, dt, first_step, steps, every, schedule, chain, out):  # noqa: ANN001, ANN202
        return _rk4(damping, precompression, nontensile_damping, plasticity, holder_friction, y, dt, first_step, steps,
                    every, schedule, chain, out)  # fmt: skip

    return run


class RK4Integration(GeneralIntegration):
    """Classic 4th-order Runge-Kutta at the solver's fixed step."""

    def states(self, first: int, count: int) -> np.ndarray:
        out = self.y_out[first : first + count]
        if first == 0 and count:
            out[0] = self.y  # the t = 0 sample
            first, rows = 1, out[1:]
        else:
            rows = out
        every = self.grid.every
        steps = len(rows) * every
        rk4_kernel(*self.flags)(self.y, self.grid.dt, (first - 1) * every, steps, every, self.schedule, self.chain,
                                rows)  # fmt: skip
        self.steps += steps
        return out


# ----------------------------------------------------------------------------- the adaptive Dormand-Prince pairs


class StepControl(NamedTuple):
    """What the adaptive kernel is asked for: the output grid, the tolerances, whether to locate contact events."""

    t_end: float  # s, the last output sample
    h_out: float  # s between output samples
    n_out: int  # output samples
    rtol: float
    atol: np.ndarray  # per component
    events: bool


class AdaptiveRun(NamedTuple):
    """The adaptive kernel's whole state between calls (allocated once per run)."""

    y: np.ndarray  # state at t
    y_new: np.ndarray
    y_last: np.ndarray  # state at the start of the last accepted step
    stages: np.ndarray  # S x 2N; stages[0] holds f(t, y) (FSAL)
    dense: np.ndarray  # P x 2N: the dense output of the last accepted step
    tmp: np.ndarray
    force: np.ndarray
    su: np.ndarray
    sv: np.ndarray
    clock: np.ndarray  # t, h, resume_h, rejected (0/1), t_last, h_last
    counters: np.ndarray  # accepted steps, rejected, events, evaluations, next output sample, failed (0/1)
    tips: np.ndarray  # 3 x S: the tip (displacement, velocity) at the stage times (third row) of the step tried
    opening: np.ndarray  # N+1: delta_0j - delta_pj [m], the overlap offset at which contact j opens


#: Stages of a step (the last one is f at the new point, FSAL) and rows of the dense output.
DOPRI5_STAGES, DOPRI5_DENSE = 7, 4
DOP853_STAGES, DOP853_DENSE = 13, 7
#: Stages the dop853 kernel keeps: the step's 13 and the dense output's 3.
DOP853_ALL_STAGES = 16


@njit(cache=True, nogil=True, inline="always")
def _dense(theta, y0, dense, levels, i):  # noqa: ANN001, ANN202
    """y_i at theta in [0, 1] of the step: y0 + theta (R0 + (1-theta) (R1 + theta (R2 + (1-theta) (R3 + ...)))).

    `levels` is the number of rows R (a compile-time constant in the kernels, so the loop unrolls).
    """
    acc = dense[levels - 1, i]
    for q in range(levels - 1, 0, -1):
        acc = dense[q - 1, i] + ((1.0 - theta) if q % 2 == 1 else theta) * acc
    return y0[i] + theta * acc


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _overlap(precompression, j, horn_u, y, d0, n, theta, y0, dense, levels, use_dense):  # noqa: ANN001, ANN202
    """Overlap of contact j at state y (or at theta on the step's dense output), the tip at horn_u [m]."""
    if j == 0:
        left = horn_u
    elif use_dense:
        left = _dense(theta, y0, dense, levels, j - 1)
    else:
        left = y[j - 1]
    if j == n:
        right = 0.0
    elif use_dense:
        right = _dense(theta, y0, dense, levels, j)
    else:
        right = y[j]
    d = left - right
    if precompression:
        d += d0[j]
    return d


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _closing_speed(j, horn_v, y, n, theta, y0, dense, levels, use_dense):  # noqa: ANN001, ANN202
    """v_{j-1} - v_j [m/s] of contact j at state y (or at theta on the step's dense output), the tip at horn_v."""
    if j == 0:
        left = horn_v
    elif use_dense:
        left = _dense(theta, y0, dense, levels, n + j - 1)
    else:
        left = y[n + j - 1]
    if j == n:
        right = 0.0
    elif use_dense:
        right = _dense(theta, y0, dense, levels, n + j)
    else:
        right = y[n + j]
    return left - right


@njit(cache=True, nogil=True, error_model="numpy")
def _plastic_turn_possible(tips, last, y, y_new, chain, n):  # noqa: ANN001, ANN202
    """Whether a contact that may be loading past yield turns to unloading (closing speed + to -) in the step."""
    for j in range(n + 1):
        if (
            _closing_speed(j, tips[1, 0], y, n, 0.0, y, y, 0, False)
            > 0.0
            >= _closing_speed(j, tips[1, last], y_new, n, 1.0, y, y, 0, False)
            and chain.plastic[YIELD_OVERLAP, j] < np.inf
        ):
            return True
    return False


@njit(cache=True, nogil=True, error_model="numpy")
def _plastic_turn(precompression, t, h, y, y_new, dense, levels, tips, last, schedule, chain, n):  # noqa: ANN001, ANN202
    """theta in (0, 1] of the step's first turn from loading to unloading of a contact past yield and past its
    largest overlap so far (the closing speed through zero, bisected on the dense output); 2.0 if none."""
    plastic, d0 = chain.plastic, chain.static_overlap
    theta_event = 2.0
    for j in range(n + 1):
        if not (_closing_speed(j, tips[1, 0], y, n, 0.0, y, dense, levels, False) > 0.0
                >= _closing_speed(j, tips[1, last], y_new, n, 1.0, y, dense, levels, False)):  # fmt: skip
            continue
        lo, hi = 0.0, 1.0
        for _ in range(BISECTIONS):
            mid = 0.5 * (lo + hi)
            tip_v = drive_at(t + mid * h, schedule)[1] if j == 0 else 0.0
            if _closing_speed(j, tip_v, y, n, mid, y, dense, levels, True) > 0.0:
                lo = mid
            else:
                hi = mid
        tip_u = drive_at(t + hi * h, schedule)[0] if j == 0 else 0.0
        peak = _overlap(precompression, j, tip_u, y, d0, n, hi, y, dense, levels, True)
        if peak > plastic[YIELD_OVERLAP, j] and peak > plastic[MAX_OVERLAP, j] and hi < theta_event:
            theta_event = hi
    return theta_event


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _fill(y_last, dense, levels, clock, counters, h_out, first, stop, out):  # noqa: ANN001, ANN202
    """Write output samples next .. stop-1 that lie inside the last accepted step, from its dense output."""
    t_last, h_last = clock[4], clock[5]
    next_out = counters[4]
    n2 = y_last.shape[0]
    while next_out < stop and next_out * h_out <= t_last + h_last * (1.0 + 1e-12):
        theta = min(1.0, (next_out * h_out - t_last) / h_last)
        for i in range(n2):
            out[next_out - first, i] = _dense(theta, y_last, dense, levels, i)
        next_out += 1
    counters[4] = next_out


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _combine(a, s, y, h, stages, out):  # noqa: ANN001, ANN202
    """out = y + h sum_r a[s, r] stages[r] over the stages r < s."""
    for i in range(y.shape[0]):
        acc = 0.0
        for r in range(s):
            acc += a[s, r] * stages[r, i]
        out[i] = y[i] + h * acc


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _stage_tips(c, lo, hi, t, h, schedule, tips):  # noqa: ANN001, ANN202
    """tips[0, s], tips[1, s] = the tip at t + c[s] h (`drive_at`) for the stages s = lo..hi-1, all in one call."""
    times = tips[2, lo:hi]
    for s in range(hi - lo):
        times[s] = t + c[lo + s] * h
    drive_times(schedule, times, tips[0, lo:hi], tips[1, lo:hi])


@njit(cache=True, nogil=True, error_model="numpy")
def _dop853_dense(damping, precompression, nontensile_damping, plasticity, holder_friction, t, h, y, y_new, stages,  # noqa: ANN001, ANN202
                  dense, tmp, schedule, tips, chain, force, su, sv):  # noqa: ANN001  # fmt: skip
    """The 7th-order dense output of a dop853 step from t to t + h: three more stages, then its 7 rows.

    Out of line, with the effect flags as ordinary arguments (one compiled function for every effect set):
    it runs at most once per step, and inlined at its three call sites it tripled the adaptive kernels'
    compile time (numba copies an inlined function's code into each site). Fresh-cache first compile,
    paper-3: dopri5 100 -> 45 s, dop853 112 -> 34 s.
    """
    _stage_tips(DOP853_C, DOP853_STAGES, DOP853_ALL_STAGES, t, h, schedule, tips)
    for s in range(DOP853_STAGES, DOP853_ALL_STAGES):
        _combine(DOP853_A, s, y, h, stages, tmp)
        derivative_at_tip(damping, precompression, nontensile_damping, plasticity, holder_friction, tips[0, s],
                          tips[1, s], tmp, chain, force, stages[s], su, sv)  # fmt: skip
    for i in range(y.shape[0]):
        dy = y_new[i] - y[i]
        dense[0, i] = dy
        dense[1, i] = h * stages[0, i] - dy
        dense[2, i] = 2.0 * dy - h * (stages[DOP853_STAGES - 1, i] + stages[0, i])
        for q in range(4):
            acc = 0.0
            for r in range(DOP853_ALL_STAGES):
                acc += DOP853_D[q, r] * stages[r, i]
            dense[3 + q, i] = h * acc


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _adaptive(damping, precompression, nontensile_damping, plasticity, holder_friction, high_order, run, control,  # noqa: ANN001, ANN202
              schedule, chain, first, stop, out):  # noqa: ANN001  # fmt: skip
    """Integrate on until output sample `stop` is written (or the end); `out` holds samples first .. stop-1.

    `high_order` (a compile-time constant) picks dop853, else dopri5. With `plasticity`, a step in which a
    contact loaded past yield turns from loading to unloading is retried to end just past the turn (an event
    located like the contact changes, on the closing speed), and the plastic history moves to the end of
    each accepted step: no step's stages straddle the switch of the force law, and the history holds the
    peak overlap to the event's resolution.
    """
    y, y_new, y_last, stages, dense, tmp = run.y, run.y_new, run.y_last, run.stages, run.dense, run.tmp
    force, su, sv, clock, stats, tips = run.force, run.su, run.sv, run.clock, run.counters, run.tips
    if high_order:
        a, c, last, levels = DOP853_A, DOP853_C, DOP853_STAGES - 1, DOP853_DENSE
        min_factor, max_factor, exponent = DOP853_MIN_FACTOR, DOP853_MAX_FACTOR, DOP853_ERROR_EXPONENT
    else:
        a, c, last, levels = DOPRI5_A, DOPRI5_C, DOPRI5_STAGES - 1, DOPRI5_DENSE
        min_factor, max_factor, exponent = MIN_FACTOR, MAX_FACTOR, ERROR_EXPONENT
    n2 = y.shape[0]
    n = n2 // 2
    # The overlaps as the contact events see them: a contact opens and closes where delta = delta_p (0 without
    # plasticity), so the offset of contact j is delta_0j - delta_pj (`run.opening`, moved with the history).
    shifted = precompression or plasticity
    d0 = run.opening
    atol, rtol, h_out, t_end = control.atol, control.rtol, control.h_out, control.t_end
    h_min = 1e-9 * h_out
    if stats[4] == 0:  # a new run: the derivative at t = 0 and the t = 0 sample
        tips[0, 0], tips[1, 0] = drive_at(0.0, schedule)
        derivative_at_tip(damping, precompression, nontensile_damping, plasticity, holder_friction, tips[0, 0],
                          tips[1, 0], y, chain, force, stages[0], su, sv)  # fmt: skip
        stats[3] += 1
        for i in range(n2):
            out[0, i] = y[i]
        stats[4] = 1
    else:  # samples of the last accepted step not written yet
        _fill(y_last, dense, levels, clock, stats, h_out, first, stop, out)
    t, h, resume_h, rejected = clock[0], clock[1], clock[2], clock[3] > 0.0
    while t < t_end and stats[4] < stop:
        if t + h > t_end:
            h = t_end - t
        # Stages 1..last; the last one's point is the new solution (its row of `a` holds the weights b).
        _stage_tips(c, 1, last + 1, t, h, schedule, tips)
        for s in range(1, last + 1):
            _combine(a, s, y, h, stages, tmp)
            if s == last:
                y_new[:] = tmp
            derivative_at_tip(damping, precompression, nontensile_damping, plasticity, holder_friction, tips[0, s],
                              tips[1, s], tmp, chain, force, stages[s], su, sv)  # fmt: skip
        stats[3] += last
        if high_order:
            err5, err3 = 0.0, 0.0
            for i in range(n2):
                e5, e3 = 0.0, 0.0
                for r in range(last + 1):
                    e5 += DOP853_E5[r] * stages[r, i]
                    e3 += DOP853_E3[r] * stages[r, i]
                scale = atol[i] + rtol * max(abs(y[i]), abs(y_new[i]))
                err5 += (e5 / scale) ** 2
                err3 += (e3 / scale) ** 2
            err = 0.0 if err5 == 0.0 and err3 == 0.0 else h * err5 / math.sqrt((err5 + 0.01 * err3) * n2)
        else:
            err = 0.0
            for i in range(n2):
                e = 0.0
                for r in range(last + 1):
                    e += DOPRI5_E[r] * stages[r, i]
                scale = atol[i] + rtol * max(abs(y[i]), abs(y_new[i]))
                err += (h * e / scale) ** 2
            err = math.sqrt(err / n2)
        if not math.isfinite(err):
            stats[5] = 1  # the caller reports a non-finite state
            break
        # Dense output of this step: dopri5's costs nothing; dop853's three stages are spent only when needed.
        dense_ready = False
        if not high_order:
            for i in range(n2):
                r0 = y_new[i] - y[i]
                r1 = h * stages[0, i] - r0
                dense[0, i] = r0
                dense[1, i] = r1
                dense[2, i] = r0 - h * stages[last, i] - r1
                acc = 0.0
                for r in range(last + 1):
                    acc += DOPRI5_D[r] * stages[r, i]
                dense[3, i] = h * acc
            dense_ready = True
        if control.events and h > h_min:
            theta_event = 2.0
            if plasticity and _plastic_turn_possible(tips, last, y, y_new, chain, n):
                if not dense_ready:
                    _dop853_dense(damping, precompression, nontensile_damping, plasticity, holder_friction, t, h, y,
                                  y_new, stages, dense, tmp, schedule, tips, chain, force, su, sv)  # fmt: skip
                    stats[3] += DOP853_ALL_STAGES - DOP853_STAGES
                    dense_ready = True
                theta_event = _plastic_turn(precompression, t, h, y, y_new, dense, levels, tips, last,
                                            schedule, chain, n)  # fmt: skip
            for j in range(n + 1):
                # The tips at t and t + h are those of stages 0 and `last` (c = 0 and 1).
                before = _overlap(shifted, j, tips[0, 0], y, d0, n, 0.0, y, dense, levels, False)
                after = _overlap(shifted, j, tips[0, last], y_new, d0, n, 1.0, y, dense, levels, False)
                # A contact that only grazes (overlap within the displacement tolerance on both
                # sides) carries no force worth a step of its own: locating it would only chase
                # zero-overlap chatter with ever smaller steps.
                if (before > 0.0) != (after > 0.0) and max(abs(before), abs(after)) > atol[0]:
                    if not dense_ready:
                        _dop853_dense(damping, precompression, nontensile_damping, plasticity, holder_friction, t, h, y,
                                      y_new, stages, dense, tmp, schedule, tips, chain, force, su, sv)  # fmt: skip
                        stats[3] += DOP853_ALL_STAGES - DOP853_STAGES
                        dense_ready = True
                    hi, f_hi = 1.0, after
                    if theta_event < 1.0:  # only the first change matters: is this one before it?
                        tip = drive_at(t + theta_event * h, schedule)[0] if j == 0 else 0.0
                        hi = theta_event
                        f_hi = _overlap(shifted, j, tip, y, d0, n, hi, y, dense, levels, True)
                        if (f_hi > 0.0) == (before > 0.0):
                            continue
                    lo, f_lo, side = 0.0, before, 0
                    for _ in range(MAX_ROOT_ITERATIONS):  # Illinois: regula falsi that halves a stuck end
                        if hi - lo <= EVENT_RESOLUTION:
                            break
                        mid = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
                        if not lo < mid < hi:
                            mid = 0.5 * (lo + hi)
                        tip = drive_at(t + mid * h, schedule)[0] if j == 0 else 0.0
                        d = _overlap(shifted, j, tip, y, d0, n, mid, y, dense, levels, True)
                        if (d > 0.0) == (before > 0.0):
                            lo, f_lo = mid, d
                            if side == 1:
                                f_hi *= 0.5
                            side = 1
                        else:
                            hi, f_hi = mid, d
                            if side == -1:
                                f_lo *= 0.5
                            side = -1
                    theta_event = hi
            h_event = max(theta_event * h * (1.0 + 1e-7), h_min)
            h_error = h * max(min_factor, SAFETY * err**exponent) if err > 1.0 else h
            if theta_event < 1.0 - 1e-6 and h_event <= h_error:
                # Retry the step so that it ends just past the first contact change, also when it
                # failed the error test but the change lies within the step its error would allow:
                # it failed for the kink then, and shortening it by its error alone would take one
                # rejection after another. The step after it may again be as long as this one if
                # this one passed the test.
                resume_h = h if err <= 1.0 else 0.0
                h = h_event
                stats[2] += 1
                continue
        if err > 1.0:
            h *= max(min_factor, SAFETY * err**exponent)
            stats[1] += 1
            rejected = True
            continue
        # Accepted: keep the step's start for its dense output, fill the output grid inside (t, t + h].
        if not dense_ready and stats[4] * h_out <= t + h * (1.0 + 1e-12):
            _dop853_dense(damping, precompression, nontensile_damping, plasticity, holder_friction, t, h, y, y_new,
                          stages, dense, tmp, schedule, tips, chain, force, su, sv)  # fmt: skip
            stats[3] += DOP853_ALL_STAGES - DOP853_STAGES
        y_last[:] = y
        clock[4], clock[5] = t, h
        _fill(y_last, dense, levels, clock, stats, h_out, first, stop, out)
        t += h
        y[:] = y_new
        if plasticity:  # f at the new point is the same under the moved history (the force is continuous)
            record_plastic_history(precompression, tips[0, last], y, chain)
            for j in range(n + 1):
                d0[j] = (chain.static_overlap[j] if precompression else 0.0) - chain.plastic[RESIDUAL_OVERLAP, j]
        stages[0, :] = stages[last, :]
        tips[0, 0], tips[1, 0] = tips[0, last], tips[1, last]
        stats[0] += 1
        factor = max_factor if err == 0.0 else min(max_factor, max(min_factor, SAFETY * err**exponent))
        if rejected:  # no growth right after a rejection (Hairer's safeguard against oscillating steps)
            factor = min(factor, 1.0)
            rejected = False
        h *= factor
        if resume_h > 0.0:
            h = max(h, resume_h)
            resume_h = 0.0
    clock[0], clock[1], clock[2], clock[3] = t, h, resume_h, 1.0 if rejected else 0.0


@cache
def adaptive_kernel(effects: KernelEffects, high_order: bool) -> Callable:
    """The adaptive Dormand-Prince kernel (dop853 if `high_order`, else dopri5) compiled for one effect set."""
    damping, precompression, nontensile_damping, plasticity, holder_friction = effects  # constants of `run`
    HIGH_ORDER = high_order

    @njit(cache=True, nogil=True, error_model="numpy")
    def run(state, control, schedule, chain, first, stop, out):  # noqa: ANN001, ANN202
        _adaptive(damping, precompression, nontensile_damping, plasticity, holder_friction, HIGH_ORDER, state, control,
                  schedule, chain, first, stop, out)  # fmt: skip

    return run


class AdaptiveIntegration(GeneralIntegration):
    """A Dormand-Prince pair, adaptive, with contact events (the kernel above); `HIGH_ORDER` picks the pair."""

    HIGH_ORDER = False

    def __init__(
        self, scene: Scene, solver: Solver, grid: TimeGrid, initial_velocity: np.ndarray | None = None
    ) -> None:
        super().__init__(scene, solver, grid, initial_velocity)
        n2 = len(self.y)
        samples = grid.samples
        self.control = StepControl(
            t_end=(samples - 1) * grid.output_interval,
            h_out=grid.output_interval,
            n_out=samples,
            rtol=solver.rtol,
            atol=tolerances(scene, solver.rtol),
            events=True,
        )
        clock = np.zeros(6)
        clock[1] = grid.dt  # the first step
        stages, rows = (DOP853_ALL_STAGES, DOP853_DENSE) if self.HIGH_ORDER else (DOPRI5_STAGES, DOPRI5_DENSE)
        self.run = AdaptiveRun(self.y, np.empty(n2), np.empty(n2), np.zeros((stages, n2)), np.zeros((rows, n2)),
                               np.empty(n2), np.zeros(scene.spheres + 1), np.empty(scene.spheres),
                               np.empty(scene.spheres), clock, np.zeros(6, dtype=np.int64),
                               np.zeros((3, stages)),
                               self.chain.static_overlap - self.chain.plastic[RESIDUAL_OVERLAP])  # fmt: skip
        self.kernel = adaptive_kernel(self.flags, self.HIGH_ORDER)

    def states(self, first: int, count: int) -> np.ndarray:
        out = self.y_out[first : first + count]
        if count:
            self.kernel(self.run, self.control, self.schedule, self.chain, first, first + count, out)
            out[self.run.counters[4] - first :] = np.nan  # rows after a failure
        self.steps = int(self.run.counters[0])
        return out

    @property
    def rejected(self) -> int:
        return int(self.run.counters[1])

    @property
    def events(self) -> int:
        return int(self.run.counters[2])

    @property
    def evaluations(self) -> int:
        """Right-hand side evaluations so far."""
        return int(self.run.counters[3])


class Dopri5Integration(AdaptiveIntegration):
    """Dormand-Prince 5(4), adaptive, with contact events."""

    HIGH_ORDER = False


class Dop853Integration(AdaptiveIntegration):
    """Dormand-Prince 8(5,3) with its 7th-order dense output, adaptive, with contact events."""

    HIGH_ORDER = True


# ----------------------------------------------------------------------------- scipy's integrators

SCIPY_CLASSES = {"scipy_dop853": "DOP853", "scipy_lsoda": "LSODA", "scipy_radau": "Radau"}


class ScipyIntegration(GeneralIntegration):
    """scipy's DOP853, LSODA or Radau on the compiled right-hand side, stepped as `solve_ivp` steps them
    (its step loop and its evaluation of t_eval from each step's dense output, kept across calls)."""

    def __init__(
        self, scene: Scene, solver: Solver, grid: TimeGrid, initial_velocity: np.ndarray | None = None
    ) -> None:
        import scipy.integrate

        super().__init__(scene, solver, grid, initial_velocity)
        rhs = scipy_rhs(self.schedule, self.chain, self.flags)
        self.evaluations = 0

        def counted(t: float, y: np.ndarray) -> np.ndarray:
            self.evaluations += 1
            return rhs(t, y)

        t_end = (grid.samples - 1) * grid.output_interval
        method = getattr(scipy.integrate, SCIPY_CLASSES[solver.method])
        self.ode = method(counted, 0.0, self.y.copy(), t_end, rtol=solver.rtol, atol=tolerances(scene, solver.rtol),
                          first_step=grid.dt)  # fmt: skip
        self.dense = None  # the dense output of the last step, made when a sample lies inside it
        self.failed = False

    def states(self, first: int, count: int) -> np.ndarray:
        out = self.y_out[first : first + count]
        h_out = self.grid.output_interval
        done, stop = first, first + count
        ode = self.ode
        while done < stop and not self.failed:
            # Samples up to the last step's end (solve_ivp: t_eval[i : searchsorted(t_eval, t, "right")]),
            # from that step's dense output, made only for a step that holds a sample (as solve_ivp does).
            if ode.t_old is not None and done * h_out <= ode.t:
                times = np.arange(done, stop) * h_out
                inside = times[times <= ode.t]
                if self.dense is None:
                    self.dense = ode.dense_output()
                out[done - first : done - first + len(inside)] = self.dense(inside).T
                done += len(inside)
                continue
            if ode.status != "running":
                break
            t_before, y_before = ode.t, ode.y.copy()
            ode.step()
            self.dense = None
            if ode.status == "failed":
                self.failed = True
            elif self.flags.plasticity:
                self._record_plastic_history(t_before, y_before)
        out[done - first :] = np.nan  # rows it could not reach
        self.steps = self.evaluations  # scipy reports no step count; evaluations are its work measure
        return out

    def _record_plastic_history(self, t_before: float, y_before: np.ndarray) -> None:
        """Move the plastic history over the step just taken: to the peak overlap of a contact whose closing speed
        turned from + to - inside it (bisected on the step's dense output), then to the step's end. scipy's
        steppers cannot be made to end a step at the turn, so their stages may straddle it (first order there)."""
        ode, n = self.ode, self.scene.spheres
        horn = self.horn.tip_motion

        def closing(t: float, y: np.ndarray) -> np.ndarray:
            tip_v = horn(np.array([t]))[1][0]
            return np.concatenate([[tip_v], y[n:]]) - np.concatenate([y[n:], [0.0]])

        turned = np.flatnonzero((closing(t_before, y_before) > 0.0) & (closing(ode.t, ode.y) <= 0.0))
        if len(turned):
            self.dense = ode.dense_output()
            for j in turned:
                lo, hi = t_before, ode.t
                for _ in range(BISECTIONS):
                    mid = 0.5 * (lo + hi)
                    lo, hi = (mid, hi) if closing(mid, self.dense(mid))[j] > 0.0 else (lo, mid)
                record_plastic_history(self.flags.precompression, horn(np.array([hi]))[0][0], self.dense(hi),
                                       self.chain)  # fmt: skip
        record_plastic_history(self.flags.precompression, horn(np.array([ode.t]))[0][0], ode.y, self.chain)

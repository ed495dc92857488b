"""The adaptive Dormand-Prince pairs 5(4) ("dopri5") and 8(5,3) ("dop853") with contact events: one step loop,
`_adaptive`, over their tableaus (physics.tableaus), specialised by a constant `high_order`.

The kernel keeps its whole state between calls (it stops after an accepted step and goes on from there),
so a run cut into pieces gives bit for bit the numbers of one call. The pairs:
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

from ..contact import MAX_OVERLAP, RESIDUAL_OVERLAP, YIELD_OVERLAP
from ..drive import drive_at, drive_times
from ..model import PLASTICITY, PRECOMPRESSION, derivative_at_tip, record_plastic_history
from ..scene import Scene
from ..solver import Solver, TimeGrid
from ..tableaus import DOP853_A, DOP853_C, DOP853_D, DOP853_E3, DOP853_E5, DOPRI5_A, DOPRI5_C, DOPRI5_D, DOPRI5_E
from .base import BISECTIONS, GeneralIntegration, tolerances

#: A contact change is located on the step's dense output to 2^-32 of the step (Illinois iterations, at most
#: MAX_ROOT_ITERATIONS; bisection would take 32).
EVENT_RESOLUTION = 2.0**-32
MAX_ROOT_ITERATIONS = 64
#: Step-size control (Hairer, Norsett, Wanner I, Sec. II.4): safety factor, bounds on the change
#: of h per step, and the exponent -1/(q+1) of the error for an embedded estimate of order q.
SAFETY = 0.9
MIN_FACTOR = 0.2
MAX_FACTOR = 5.0
ERROR_EXPONENT = -0.2
DOP853_MIN_FACTOR = 0.333
DOP853_MAX_FACTOR = 6.0
DOP853_ERROR_EXPONENT = -1.0 / 8.0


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


@njit(cache=True, nogil=True, error_model="numpy")
def _dense(theta, y0, dense, levels, i):  # noqa: ANN001, ANN202
    """y_i at theta in [0, 1] of the step: y0 + theta (R0 + (1-theta) (R1 + theta (R2 + (1-theta) (R3 + ...)))).

    `levels` is the number of rows R (a compile-time constant in the kernels, so the loop unrolls).
    """
    acc = dense[levels - 1, i]
    for q in range(levels - 1, 0, -1):
        acc = dense[q - 1, i] + ((1.0 - theta) if q % 2 == 1 else theta) * acc
    return y0[i] + theta * acc


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _overlap(precompression, j, horn_u, y, d0, n):  # noqa: ANN001, ANN202
    """Overlap of contact j at state y, the tip at horn_u [m]."""
    left = horn_u if j == 0 else y[j - 1]
    right = 0.0 if j == n else y[j]
    d = left - right
    if precompression:
        d += d0[j]
    return d


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _overlap_on_dense(precompression, j, horn_u, theta, y0, dense, levels, d0, n):  # noqa: ANN001, ANN202
    """Overlap of contact j at theta on the step's dense output, the tip at horn_u [m] (`_overlap`'s numbers there)."""
    left = horn_u if j == 0 else _dense(theta, y0, dense, levels, j - 1)
    right = 0.0 if j == n else _dense(theta, y0, dense, levels, j)
    d = left - right
    if precompression:
        d += d0[j]
    return d


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _closing_speed(j, horn_v, y, n):  # noqa: ANN001, ANN202
    """v_{j-1} - v_j [m/s] of contact j at state y, the tip at horn_v."""
    left = horn_v if j == 0 else y[n + j - 1]
    right = 0.0 if j == n else y[n + j]
    return left - right


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _closing_speed_on_dense(j, horn_v, theta, y0, dense, levels, n):  # noqa: ANN001, ANN202
    """v_{j-1} - v_j [m/s] of contact j at theta on the step's dense output, the tip at horn_v."""
    left = horn_v if j == 0 else _dense(theta, y0, dense, levels, n + j - 1)
    right = 0.0 if j == n else _dense(theta, y0, dense, levels, n + j)
    return left - right


@njit(cache=True, nogil=True, error_model="numpy")
def _plastic_turn_possible(tips, last, y, y_new, chain, n):  # noqa: ANN001, ANN202
    """Whether a contact that may be loading past yield turns to unloading (closing speed + to -) in the step."""
    for j in range(n + 1):
        if (
            _closing_speed(j, tips[1, 0], y, n) > 0.0 >= _closing_speed(j, tips[1, last], y_new, n)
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
        if not (_closing_speed(j, tips[1, 0], y, n) > 0.0
                >= _closing_speed(j, tips[1, last], y_new, n)):  # fmt: skip
            continue
        lo, hi = 0.0, 1.0
        for _ in range(BISECTIONS):
            mid = 0.5 * (lo + hi)
            tip_v = drive_at(t + mid * h, schedule)[1] if j == 0 else 0.0
            if _closing_speed_on_dense(j, tip_v, mid, y, dense, levels, n) > 0.0:
                lo = mid
            else:
                hi = mid
        tip_u = drive_at(t + hi * h, schedule)[0] if j == 0 else 0.0
        peak = _overlap_on_dense(precompression, j, tip_u, hi, y, dense, levels, d0, n)
        if peak > plastic[YIELD_OVERLAP, j] and peak > plastic[MAX_OVERLAP, j] and hi < theta_event:
            theta_event = hi
    return theta_event


@njit(cache=True, nogil=True, error_model="numpy")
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
def _copy(source, dest):  # noqa: ANN001, ANN202
    """dest[:] = source, as a loop: numba's slice assignment compiles a shape check with its error path (2 s)."""
    for i in range(source.shape[0]):
        dest[i] = source[i]


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _combine(a, s, y, h, stages, out):  # noqa: ANN001, ANN202
    """out = y + h sum_r a[s, r] stages[r] over the stages r < s."""
    for i in range(y.shape[0]):
        acc = 0.0
        for r in range(s):
            acc += a[s, r] * stages[r, i]
        out[i] = y[i] + h * acc


@njit(cache=True, nogil=True, error_model="numpy")
def _stage_tips(c, lo, hi, t, h, schedule, tips):  # noqa: ANN001, ANN202
    """tips[0, s], tips[1, s] = the tip at t + c[s] h (`drive_at`) for the stages s = lo..hi-1, all in one call."""
    times = tips[2, lo:hi]
    for s in range(hi - lo):
        times[s] = t + c[lo + s] * h
    drive_times(schedule, times, tips[0, lo:hi], tips[1, lo:hi])


@njit(cache=True, nogil=True, error_model="numpy")
def _dop853_dense(effects, t, h, y, y_new, stages,  # noqa: ANN001, ANN202
                  dense, tmp, schedule, tips, chain, force, su, sv):  # noqa: ANN001  # fmt: skip
    """The 7th-order dense output of a dop853 step from t to t + h: three more stages, then its 7 rows.

    It runs at most once per step, called from three places of the step loop.
    """
    _stage_tips(DOP853_C, DOP853_STAGES, DOP853_ALL_STAGES, t, h, schedule, tips)
    for s in range(DOP853_STAGES, DOP853_ALL_STAGES):
        _combine(DOP853_A, s, y, h, stages, tmp)
        derivative_at_tip(effects, tips[0, s],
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


# The parts of a step that do not depend on the effect set: ordinary compiled functions, called once per
# step (or per contact change), compiled once for every effect set (the kernel below is one per set).


@njit(cache=True, nogil=True, error_model="numpy")
def _dopri5_error(stages, y, y_new, atol, rtol, h, last):  # noqa: ANN001, ANN202
    """The RMS error of a dopri5 step from its 4th-order embedded solution, per component against its tolerance."""
    n2 = y.shape[0]
    err = 0.0
    for i in range(n2):
        e = 0.0
        for r in range(last + 1):
            e += DOPRI5_E[r] * stages[r, i]
        scale = atol[i] + rtol * max(abs(y[i]), abs(y_new[i]))
        err += (h * e / scale) ** 2
    return math.sqrt(err / n2)


@njit(cache=True, nogil=True, error_model="numpy")
def _dop853_error(stages, y, y_new, atol, rtol, h, last):  # noqa: ANN001, ANN202
    """dop853's error: the 5th-order estimate corrected by the 3rd-order one (dop853.f)."""
    n2 = y.shape[0]
    err5, err3 = 0.0, 0.0
    for i in range(n2):
        e5, e3 = 0.0, 0.0
        for r in range(last + 1):
            e5 += DOP853_E5[r] * stages[r, i]
            e3 += DOP853_E3[r] * stages[r, i]
        scale = atol[i] + rtol * max(abs(y[i]), abs(y_new[i]))
        err5 += (e5 / scale) ** 2
        err3 += (e3 / scale) ** 2
    return 0.0 if err5 == 0.0 and err3 == 0.0 else h * err5 / math.sqrt((err5 + 0.01 * err3) * n2)


@njit(cache=True, nogil=True, error_model="numpy")
def _dopri5_dense(stages, y, y_new, h, last, dense):  # noqa: ANN001, ANN202
    """dopri5's 4th-order continuous extension of the step (its rows cost no stage)."""
    for i in range(y.shape[0]):
        r0 = y_new[i] - y[i]
        r1 = h * stages[0, i] - r0
        dense[0, i] = r0
        dense[1, i] = r1
        dense[2, i] = r0 - h * stages[last, i] - r1
        acc = 0.0
        for r in range(last + 1):
            acc += DOPRI5_D[r] * stages[r, i]
        dense[3, i] = h * acc


@njit(cache=True, nogil=True, error_model="numpy")
def _next_contact_change(shifted, j, tips, last, y, y_new, d0, n, atol):  # noqa: ANN001, ANN202
    """The first contact from j on whose open/closed state differs between the step's ends (n + 1 if none).

    A contact that only grazes (overlap within the displacement tolerance `atol` on both sides) carries no
    force worth a step of its own: locating it would only chase zero-overlap chatter with ever smaller steps.
    The tips at t and t + h are those of stages 0 and `last` (c = 0 and 1).
    """
    while j <= n:
        before = _overlap(shifted, j, tips[0, 0], y, d0, n)
        after = _overlap(shifted, j, tips[0, last], y_new, d0, n)
        if (before > 0.0) != (after > 0.0) and max(abs(before), abs(after)) > atol:
            return j
        j += 1
    return j


@njit(cache=True, nogil=True, error_model="numpy")
def _locate_contact_change(shifted, j, theta_event, t, h, tips, last, y, y_new, d0, n, dense, levels, schedule):  # noqa: ANN001, ANN202
    """theta in (0, 1] of the step where contact j (which changes in the step) opens or closes, located on the step's
    dense output by Illinois iterations, if before `theta_event` (the first change found so far); else theta_event."""
    before = _overlap(shifted, j, tips[0, 0], y, d0, n)
    hi, f_hi = 1.0, _overlap(shifted, j, tips[0, last], y_new, d0, n)
    if theta_event < 1.0:  # only the first change matters: is this one before it?
        tip = drive_at(t + theta_event * h, schedule)[0] if j == 0 else 0.0
        hi = theta_event
        f_hi = _overlap_on_dense(shifted, j, tip, hi, y, dense, levels, d0, n)
        if (f_hi > 0.0) == (before > 0.0):
            return theta_event
    lo, f_lo, side = 0.0, before, 0
    for _ in range(MAX_ROOT_ITERATIONS):  # Illinois: regula falsi that halves a stuck end
        if hi - lo <= EVENT_RESOLUTION:
            break
        mid = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        if not lo < mid < hi:
            mid = 0.5 * (lo + hi)
        tip = drive_at(t + mid * h, schedule)[0] if j == 0 else 0.0
        d = _overlap_on_dense(shifted, j, tip, mid, y, dense, levels, d0, n)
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
    return hi


@cache
def adaptive_kernel(effects: int, high_order: bool) -> Callable:
    """The adaptive Dormand-Prince kernel (dop853 if `high_order`, else dopri5) compiled for the effect set `effects`
    (`EffectSet.code`).

    run(state, control, schedule, chain, first, stop, out): integrate on until output sample `stop` is written
    (or the end); `out` holds samples first .. stop-1.

    `high_order` picks dop853, else dopri5. With plasticity, a step in which a contact loaded past yield turns
    from loading to unloading is retried to end just past the turn (an event located like the contact changes,
    on the closing speed), and the plastic history moves to the end of each accepted step: no step's stages
    straddle the switch of the force law, and the history holds the peak overlap to the event's resolution.

    One function of ~250 lines on purpose: it is the step loop of a numba kernel, whose state lives in local
    variables between the stages, the error test, the event search and the acceptance.

    The step loop is a closure of the flags it branches on, `high_order`, `plastic` and `precompressed`: numba
    drops a branch on a closure's constant before typing it, so dopri5 compiles none of dop853's dense output
    and a kernel without plasticity none of the plastic turn (2-3 s less to compile each); `effects` reaches the
    model's functions as a literal (physics.model).
    """
    plastic = bool(effects & PLASTICITY)
    precompressed = bool(effects & PRECOMPRESSION)

    @njit(cache=True, nogil=True, error_model="numpy")
    def run(state, control, schedule, chain, first, stop, out):  # noqa: ANN001, ANN202
        y, y_new, y_last, stages, dense, tmp = state.y, state.y_new, state.y_last, state.stages, state.dense, state.tmp
        force, su, sv, clock, stats, tips = state.force, state.su, state.sv, state.clock, state.counters, state.tips
        if high_order:
            a, c, last, levels = DOP853_A, DOP853_C, DOP853_STAGES - 1, DOP853_DENSE
            min_factor, max_factor, exponent = DOP853_MIN_FACTOR, DOP853_MAX_FACTOR, DOP853_ERROR_EXPONENT
        else:
            a, c, last, levels = DOPRI5_A, DOPRI5_C, DOPRI5_STAGES - 1, DOPRI5_DENSE
            min_factor, max_factor, exponent = MIN_FACTOR, MAX_FACTOR, ERROR_EXPONENT
        n2 = y.shape[0]
        n = n2 // 2
        # The overlaps as the contact events see them: a contact opens and closes where delta = delta_p (0 without
        # plasticity), so the offset of contact j is delta_0j - delta_pj (`state.opening`, moved with the history).
        shifted = precompressed or plastic
        d0 = state.opening
        atol, rtol, h_out, t_end = control.atol, control.rtol, control.h_out, control.t_end
        h_min = 1e-9 * h_out
        if stats[4] == 0:  # a new run: the derivative at t = 0 and the t = 0 sample
            tips[0, 0], tips[1, 0] = drive_at(0.0, schedule)
            derivative_at_tip(effects, tips[0, 0],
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
                    _copy(tmp, y_new)
                derivative_at_tip(effects, tips[0, s],
                                  tips[1, s], tmp, chain, force, stages[s], su, sv)  # fmt: skip
            stats[3] += last
            if high_order:
                err = _dop853_error(stages, y, y_new, atol, rtol, h, last)
            else:
                err = _dopri5_error(stages, y, y_new, atol, rtol, h, last)
            if not math.isfinite(err):
                stats[5] = 1  # the caller reports a non-finite state
                break
            # Dense output of this step: dopri5's costs nothing; dop853's three stages are spent only when needed.
            dense_ready = False
            if not high_order:
                _dopri5_dense(stages, y, y_new, h, last, dense)
                dense_ready = True
            if control.events and h > h_min:
                theta_event = 2.0
                if plastic and _plastic_turn_possible(tips, last, y, y_new, chain, n):
                    if high_order and not dense_ready:
                        _dop853_dense(effects, t, h, y,
                                      y_new, stages, dense, tmp, schedule, tips, chain, force, su, sv)  # fmt: skip
                        stats[3] += DOP853_ALL_STAGES - DOP853_STAGES
                        dense_ready = True
                    theta_event = _plastic_turn(precompressed, t, h, y, y_new, dense, levels, tips, last,
                                                schedule, chain, n)  # fmt: skip
                j = _next_contact_change(shifted, np.int64(0), tips, last, y, y_new, d0, n, atol[0])
                while j <= n:
                    if high_order and not dense_ready:
                        _dop853_dense(effects, t, h, y,
                                      y_new, stages, dense, tmp, schedule, tips, chain, force, su, sv)  # fmt: skip
                        stats[3] += DOP853_ALL_STAGES - DOP853_STAGES
                        dense_ready = True
                    theta_event = _locate_contact_change(shifted, j, theta_event, t, h, tips, last, y, y_new, d0, n,
                                                         dense, levels, schedule)  # fmt: skip
                    j = _next_contact_change(shifted, j + 1, tips, last, y, y_new, d0, n, atol[0])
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
            if high_order and not dense_ready and stats[4] * h_out <= t + h * (1.0 + 1e-12):
                _dop853_dense(effects, t, h, y, y_new,
                              stages, dense, tmp, schedule, tips, chain, force, su, sv)  # fmt: skip
                stats[3] += DOP853_ALL_STAGES - DOP853_STAGES
            _copy(y, y_last)
            clock[4], clock[5] = t, h
            _fill(y_last, dense, levels, clock, stats, h_out, first, stop, out)
            t += h
            _copy(y_new, y)
            if plastic:  # f at the new point is the same under the moved history (the force is continuous)
                record_plastic_history(effects, tips[0, last], y, chain)
                for j in range(n + 1):
                    d0[j] = (chain.static_overlap[j] if precompressed else 0.0) - chain.plastic[RESIDUAL_OVERLAP, j]
            _copy(stages[last], stages[0])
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
        self.kernel = adaptive_kernel(self.effects.code, self.HIGH_ORDER)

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

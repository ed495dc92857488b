"""Many scenes in one numba call: the velocity-Verlet chain for a batch of scenes (sweeps, the regime map, the
calibration grid, an ensemble).

Each scene keeps its own chain length, time step, duration, output decimation, stiffnesses, static
overlaps, damping, plastic constants and history, holder and drive (the closed form of
`drive.drive_steps`, evaluated inside, a chunk of steps at a time, as the single-scene kernel does; or a
measured drive's samples, `measured.sampled_steps`, the same numbers `simulate` feeds its chain with).
Scenes are grouped by effect set, and each group runs in a kernel compiled for that set (the model's
functions specialised to it, as for the single-scene kernels).

Scenes in SIMD lanes. Within a set the scenes, in order of sphere count, are cut into groups of at most
LANES neighbours, and one core advances a group's scenes side by side: the state is laid out with the
scene index innermost (element b * w + lane of block b), and each step is three passes over all the lanes
(positions and predicted velocities; contact forces; accelerations and velocities), each one loop that
LLVM vectorises (8 doubles a vector with AVX-512, 4 with AVX2). Shorter chains are padded with massless
spheres that stay at exactly 0, a scene that ends sooner is written back and masked, each lane's drive is
evaluated in turn (scalar), and the start is one step of length 0 (the forces and accelerations of the
state). The operations are those of `verlet_steps`, `contact_forces` and `accelerations` on the same
numbers, so every scene is bit for bit what `simulate` computes (same steps, same tip), whatever its
neighbours do, a diverging one included. The groups run on numba's thread count of threads.

State in, state out: a scene may start from a given `BatchState` (displacements, velocities,
accelerations, plastic history, at an output sample's step) instead of from rest, and every output
carries the state it ended in, so a batch can be resumed (an ensemble advanced window by window). A
run resumed from a state a batch returned equals the uninterrupted run bit for bit.

Only the vibrometer's view is kept: the horn-tip velocity and every sphere's velocity at the
output rate would be T x N per scene; the batch keeps the tip, sphere 1 and sphere N, and each contact's
largest overlap over the output samples (N+1 numbers: what the elastic check of a design needs of the
interior contacts, which the three channels cannot give).
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from functools import cache
from typing import Callable

import numpy as np
from numba import get_num_threads, njit

from .contact import MAX_OVERLAP, PLASTIC_ROWS, chain_constants
from .drive import SCHEDULE_COLUMNS, drive_steps
from .measured import sampled_steps
from .methods.verlet import CHUNK_STEPS
from .model import EffectSet, contact_force, holder_force
from .scene import Scene
from .solver import Solver


@dataclass
class BatchState:
    """A chain's state as the batch kernel takes and gives it: u [m], v [m/s], a [m/s^2] (N each), the contacts'
    plastic history (3 x N+1: largest overlap delta* [m], unloading stiffness k_p, residual overlap delta_p [m]),
    and the integration step it is at (a multiple of the scene's output decimation)."""

    u: np.ndarray
    v: np.ndarray
    a: np.ndarray
    plastic_history: np.ndarray
    step: int


@dataclass
class BatchOutput:
    """Decimated velocities of one scene of a batch [m/s], at the scene's output rate, from its first step on."""

    scene: Scene
    t: np.ndarray  # s
    horn_v: np.ndarray  # tip
    first_v: np.ndarray  # sphere 1
    output: np.ndarray  # sphere N (the vibrometer's output channel)
    finite: bool  # False when the state became NaN or infinite (the arrays stop being meaningful there)
    state: BatchState | None = None  # the state at the scene's end
    peak_overlap: np.ndarray | None = None  # (N+1,) each contact's largest overlap [m] at the output samples above


#: The most scenes one core advances side by side (the lanes of one group). 16 doubles are two AVX-512
#: registers or four AVX2 ones. The passes alone, 6 spheres, this machine's AVX-512: 7.8 ns a sphere-step at 1
#: lane, 1.8 at 8, 1.4 at 16, 1.2 at 32; 16 keeps a batch of a few dozen scenes in a group per core.
LANES = 16


@njit(cache=True, nogil=True, error_model="numpy")
def _lane_steps(effects, x, p, x_in, p_in, x_left, x_right, p_left, p_right, v, a, f, f_left, f_right, horn_u,  # noqa: ANN001, ANN202
                horn_v, count, w, k, d0, lam, inv_m, dt, dt_predict, half_dt, half_dt2, plastic, drag, friction,  # noqa: ANN001
                inverse_slip, members, left, until_record, every, written, spheres, recording, peak, out_horn,  # noqa: ANN001
                out_first, out_last):  # noqa: ANN001  # fmt: skip
    """`count` velocity-Verlet steps of w scenes side by side, in place, to the tip in horn_u[:count], horn_v[:count]
    (one column per lane), writing each lane's output sample after every every[s]-th of its steps, and with
    `recording` each contact's largest overlap at the samples into `peak` (the contacts' layout).
    The steps are `verlet_steps`' operations on the same numbers, in passes over all the lanes at once
    (positions and predicted velocities; contact forces; accelerations and velocities), each one loop that LLVM
    vectorises.

    Lane `lane` of block b is element b * w + lane. x, p ((n+2) w): block 0 the tip, block i+1 sphere i's position
    and predicted velocity, block n+1 the wall (0); v, a (n w); f ((n+1) w) the contact forces, contact j
    between blocks j and j+1; k, d0, lam and the plastic columns per contact, the others per sphere. x_in,
    x_left, ... are the views of x, p and f that the passes read, made once by the caller (so is this call, once
    per chunk: with every argument's reference count, a call cost ~0.4 us, 5 ns a sphere-step when it was made
    once per output sample). A lane with left[lane] == 0 is done: it steps on, masked, and records nothing. A
    scene of fewer than n spheres is padded with spheres of no mass, stiffness or step (inv_m = dt = k = 0): they
    stay at exactly 0, so its last contact meets them as it meets the wall, bit for bit.
    """
    ns, nc = v.shape[0], f.shape[0]
    i = np.int64(0)
    while i < count:
        m = count - i
        for lane in range(w):
            if left[lane] > 0:
                m = min(m, until_record[lane])
        for step in range(i, i + m):
            for lane in range(w):
                x[lane] = horn_u[step, lane]
                p[lane] = horn_v[step, lane]
            for b in range(ns):
                x_in[b] = x_in[b] + (dt[b] * v[b] + half_dt2[b] * a[b])
                p_in[b] = v[b] + dt_predict[b] * a[b]
            for j in range(nc):
                f[j] = contact_force(effects, x_left[j] - x_right[j], p_left[j] - p_right[j], k[j], d0[j], lam[j],
                                     plastic, j, True)  # fmt: skip
            for b in range(ns):
                holder_b = holder_force(effects, p_in[b], drag[b], friction[b], inverse_slip[b])
                a_new = (f_left[b] - f_right[b] - holder_b) * inv_m[b]
                v[b] += half_dt[b] * (a[b] + a_new)
                a[b] = a_new
        i += m
        together = True  # every lane still running is at an output sample (the common case)
        for lane in range(w):
            if left[lane] > 0:
                until_record[lane] -= m
                together = together and until_record[lane] == 0
        if recording and together:  # the overlaps as `simulate.full_contacts` reads them, d0 + left - right, in
            for j in range(nc):  # one pass over every lane (the last contact's right is 0: d0 + u - 0.0 = d0 + u)
                peak[j] = max(peak[j], d0[j] + x_left[j] - x_right[j])
        for lane in range(w):
            if left[lane] > 0 and until_record[lane] == 0:
                s = members[lane]
                until_record[lane] = every[s]
                sample = written[lane]
                out_horn[s, sample], out_first[s, sample] = horn_v[i - 1, lane], v[lane]
                out_last[s, sample] = v[(spheres[s] - 1) * w + lane]
                written[lane] += 1
                if recording and not together:  # this lane alone
                    for j in range(spheres[s] + 1):
                        b = j * w + lane
                        peak[b] = max(peak[b], d0[b] + x_left[b] - x_right[b])


@njit(cache=True, nogil=True, error_model="numpy")
def _lane_tip(s, lane, done, count, dt, schedules, sampled, rates, tip_u, tip_v, horn_u, horn_v):  # noqa: ANN001, ANN202
    """Column `lane` of the tip buffers: scene s's tip at its steps done+1 .. done+count (model or measured drive)."""
    rate, tables = rates[s], sampled[s]
    if rate > 0.0:
        sampled_steps(tables[0], tables[1], tables[2], 0, rate, dt[s], done + 1, count, tip_u, tip_v)
    else:
        drive_steps(schedules[s], dt[s], done + 1, count, tip_u, tip_v)
    for i in range(count):
        horn_u[i, lane] = tip_u[i]
        horn_v[i, lane] = tip_v[i]


@njit(cache=True, nogil=True, error_model="numpy")
def _pack_lanes(members, spheres, k, d0, lam, inv_m, dt, predict, first, steps, every, u0, v0, a0, plastic, holder):  # noqa: ANN001, ANN202
    """The lanes' arrays of the scenes `members`, in `_lane_steps`' layout, as the rows of
    four arrays (a few allocations to compile, not twenty): blocks (x, p), spheres (v, a, inv_m, dt, dt_predict,
    dt / 2, dt^2 / 2, drag, friction, 1 / slip velocity), contacts (f, k, d0, lambda, largest overlap), the plastic
    columns, and counters (steps left, steps done, steps to the next output sample). Effect-free: compiled once."""
    w = members.shape[0]
    n = 0
    for lane in range(w):
        n = max(n, spheres[members[lane]])
    ns, nc = n * w, (n + 1) * w
    blocks, per_sphere, per_contact = np.zeros((2, (n + 2) * w)), np.zeros((10, ns)), np.zeros((5, nc))
    plastic_l, counters = np.zeros((plastic.shape[1], nc)), np.zeros((3, w), np.int64)
    for b in range(ns):
        per_sphere[9, b] = 1.0  # a padding sphere's 1 / slip velocity (it never moves)
    for j in range(nc):
        per_contact[4, j] = -np.inf
    for lane in range(w):
        s = members[lane]
        h = dt[s]
        for i in range(spheres[s]):
            b = i * w + lane
            blocks[0, b + w], per_sphere[0, b], per_sphere[1, b] = u0[s, i], v0[s, i], a0[s, i]
            per_sphere[2, b], per_sphere[3, b], per_sphere[4, b] = inv_m[s], h, predict[s]
            per_sphere[5, b], per_sphere[6, b] = 0.5 * h, 0.5 * h * h
            per_sphere[7, b], per_sphere[8, b], per_sphere[9, b] = holder[s, 0], holder[s, 1], 1.0 / holder[s, 2]
        for j in range(spheres[s] + 1):
            c = j * w + lane
            per_contact[1, c], per_contact[2, c], per_contact[3, c] = k[s, j], d0[s, j], lam[s]
            for r in range(plastic.shape[1]):  # loops, not slice assignments: each of those compiled a shape check
                plastic_l[r, c] = plastic[s, r, j]
        counters[0, lane], counters[1, lane], counters[2, lane] = steps[s] - first[s], first[s], every[s]
    return blocks, per_sphere, per_contact, plastic_l, counters


@njit(cache=True, nogil=True, error_model="numpy")
def _unpack_lane(s, lane, w, spheres, x, v, a, plastic_l, peak, u0, v0, a0, plastic, out_overlap, horn_u, horn_v):  # noqa: ANN001, ANN202
    """A lane that is done: its state and contacts' largest overlaps back to scene s's rows, its tip held at 0 from
    now on (masked)."""
    for i in range(spheres[s]):
        u0[s, i], v0[s, i], a0[s, i] = x[(i + 1) * w + lane], v[i * w + lane], a[i * w + lane]
    for j in range(spheres[s] + 1):
        for r in range(plastic.shape[1]):
            plastic[s, r, j] = plastic_l[r, j * w + lane]
        if out_overlap.shape[1] > 0:
            out_overlap[s, j] = peak[j * w + lane]
    for i in range(horn_u.shape[0]):
        horn_u[i, lane] = 0.0
        horn_v[i, lane] = 0.0


@cache
def batch_kernel(effects: int) -> Callable:
    """Compiled batch integrator for the effect set `effects` (`EffectSet.code`, a constant of the closure).

    run(spheres, k, d0, lam, inv_m, dt, predict, first, steps, every, schedules, sampled, rates, u, v, a, known,
        plastic, holder, out_horn, out_first, out_last, out_overlap)
    advances scene s of the batch from its state (u[s], v[s], a[s] (S, Nmax), plastic[s] (S, PLASTIC_ROWS,
    Nmax+1), at step first[s]; `known[s]`: a[s] is the state's own, else it is computed) to step steps[s],
    writing every every[s]-th step (and the first) into row s of the out_* arrays, the state arrays moved in
    place to the end state. k, d0 are padded (S, Nmax+1); schedules (S, 1, SCHEDULE_COLUMNS) holds each
    scene's model drive; a scene with rates[s] > 0 is driven by its measured drive instead, whose tables
    (velocity, slope, displacement: `SampledDrive.tables`) are sampled[s] (S, 3, Lmax, padded) at rates[s]
    [Hz]; holder (S, 3) each scene's `KernelChain.holder`. out_overlap (S, Nmax+1) receives each contact's largest
    overlap [m] at the samples written (padding columns untouched); give it (S, 0) to record none.

    The scenes, in order of sphere count, are cut into groups of neighbours (`lane_groups`); each group's scenes
    advance side by side in one call of the compiled group function, the groups on a pool of numba's thread
    count of Python threads (the function releases the GIL). A `prange` over the groups did the same, but its
    gufunc cost 6 s more to compile.
    """

    @njit(cache=True, nogil=True, error_model="numpy")
    def group_run(members, spheres, k, d0, lam, inv_m, dt, predict, first, steps, every, schedules, sampled, rates,  # noqa: ANN001, ANN202, C901
                  u0, v0, a0, known, plastic, holder, out_horn, out_first, out_last, out_overlap):  # noqa: ANN001  # fmt: skip
        """The scenes `members` side by side (`_lane_steps`), each from its state at step first[s] to step steps[s];
        their state rows move in place. A scene that is done sooner is written back then and runs on masked (its
        tip held at 0, nothing recorded) until the group is done. Only the steps depend on the effect set; the
        packing, the tip and the unpacking are compiled once for all sets."""
        w = members.shape[0]
        blocks, per_sphere, per_contact, plastic_l, counters = _pack_lanes(
            members, spheres, k, d0, lam, inv_m, dt, predict, first, steps, every, u0, v0, a0, plastic, holder
        )
        x, p, left, done, until_record = blocks[0], blocks[1], counters[0], counters[1], counters[2]
        v, a, inv_ml, dtl, predict_l = per_sphere[0], per_sphere[1], per_sphere[2], per_sphere[3], per_sphere[4]
        half_dt, half_dt2, drag, friction, inverse_slip = (per_sphere[5], per_sphere[6], per_sphere[7], per_sphere[8],
                                                           per_sphere[9])  # fmt: skip
        f, kl, d0l, laml, peak = per_contact[0], per_contact[1], per_contact[2], per_contact[3], per_contact[4]
        ns, nc = v.shape[0], f.shape[0]
        x_in, p_in, f_left, f_right = x[w : w + ns], p[w : w + ns], f[:ns], f[w : w + ns]
        x_left, x_right, p_left, p_right = x[:nc], x[w : w + nc], p[:nc], p[w : w + nc]
        horn_u, horn_v = np.zeros((CHUNK_STEPS, w)), np.zeros((CHUNK_STEPS, w))
        tip_u, tip_v = np.empty(CHUNK_STEPS), np.empty(CHUNK_STEPS)
        recording = out_overlap.shape[1] > 0
        # The start: one step of length 0 to each lane's tip at its first step (x + 0 dt = x, v + 0 dt = v: the
        # contact forces and accelerations of the state, `contact_forces` and `accelerations`' operations, which
        # the batch then never compiles), the plastic history moved by those forces, output sample 0 written.
        for lane in range(w):
            _lane_tip(members[lane], lane, done[lane] - 1, np.int64(1), dt, schedules, sampled, rates, tip_u, tip_v,
                      horn_u, horn_v)  # fmt: skip
        given_a, no_step = a.copy(), np.zeros(ns)
        written, start_record = np.zeros(w, np.int64), np.ones(w, np.int64)
        _lane_steps(effects, x, p, x_in, p_in, x_left, x_right, p_left, p_right, v, a, f, f_left, f_right, horn_u,
                    horn_v, np.int64(1), w, kl, d0l, laml, inv_ml, no_step, no_step, no_step, no_step, plastic_l, drag,
                    friction, inverse_slip, members, np.ones(w, np.int64), start_record, every, written, spheres,
                    recording, peak, out_horn, out_first, out_last)  # fmt: skip
        for lane in range(w):
            s = members[lane]
            until_record[lane] = every[s]
            if known[s]:  # a state that brings its accelerations keeps them
                for i in range(spheres[s]):
                    a[i * w + lane] = given_a[i * w + lane]
        active = 0
        for lane in range(w):
            if left[lane] > 0:
                active += 1
            else:  # a scene asked for no steps (resumed at its end): its started state goes back as it is
                _unpack_lane(members[lane], lane, w, spheres, x, v, a, plastic_l, peak, u0, v0, a0, plastic,
                             out_overlap, horn_u, horn_v)  # fmt: skip
        while active > 0:
            count = np.int64(CHUNK_STEPS)  # not the literal: it would type `_lane_steps` and `_lane_tip` a second time
            for lane in range(w):
                if left[lane] > 0:
                    count = min(count, left[lane])
            for lane in range(w):
                if left[lane] > 0:
                    _lane_tip(members[lane], lane, done[lane], count, dt, schedules, sampled, rates, tip_u, tip_v,
                              horn_u, horn_v)  # fmt: skip
            _lane_steps(effects, x, p, x_in, p_in, x_left, x_right, p_left, p_right, v, a, f, f_left, f_right, horn_u,
                        horn_v, count, w, kl, d0l, laml, inv_ml, dtl, predict_l, half_dt, half_dt2, plastic_l, drag,
                        friction, inverse_slip, members, left, until_record, every, written, spheres, recording,
                        peak, out_horn, out_first, out_last)  # fmt: skip
            for lane in range(w):
                if left[lane] > 0:
                    left[lane] -= count
                    done[lane] += count
                    if left[lane] == 0:
                        active -= 1
                        _unpack_lane(members[lane], lane, w, spheres, x, v, a, plastic_l, peak, u0, v0, a0, plastic,
                                     out_overlap, horn_u, horn_v)  # fmt: skip

    def run(spheres: np.ndarray, *arrays: np.ndarray) -> None:
        threads = get_num_threads()
        order, bounds = lane_groups(spheres, threads)
        groups = [order[lo:hi] for lo, hi in zip(bounds[:-1], bounds[1:], strict=True)]
        if threads == 1 or len(groups) == 1:
            for members in groups:
                group_run(members, spheres, *arrays)
            return
        pool = _pool(threads, os.getpid())  # the kernel releases the GIL (nogil)
        for done in [pool.submit(group_run, members, spheres, *arrays) for members in groups]:
            done.result()

    return run


@cache
def _pool(threads: int, pid: int) -> ThreadPoolExecutor:
    """The process's pool of `threads` threads for the batch kernel's groups, made once (per process `pid`: a forked
    child has none of its parent's threads): a pool made per call cost the assimilating twin (600 small calls)
    twice its integration (bench twin: 1.12 s against 0.36 s)."""
    return ThreadPoolExecutor(threads, thread_name_prefix="granchain-batch")


def lane_groups(spheres: np.ndarray, threads: int) -> tuple[np.ndarray, np.ndarray]:
    """The scenes in order of sphere count (`order`) cut into groups of neighbours, group g being order[bounds[g]:
    bounds[g+1]]: at most LANES scenes each, and at least one group per thread while there are scenes for it."""
    count = len(spheres)
    groups = max(-(-count // LANES), min(count, threads))
    bounds = np.arange(groups + 1, dtype=np.int64) * count // groups
    return np.argsort(spheres, kind="stable").astype(np.int64), bounds


def simulate_batch(
    scenes: list[Scene],
    solvers: list[Solver] | None = None,
    states: list[BatchState | None] | None = None,
) -> list[BatchOutput]:
    """Integrate `scenes` with velocity Verlet (`solvers`, one per scene; default: each file's), one kernel call per
    effect set; results in input order, each with its end state.

    Each scene starts from rest, or from `states[i]` (a `BatchState` at one of its output samples, e.g. the state
    a batch returned), and runs to its duration.
    """
    solvers = solvers or [scene.default_solver for scene in scenes]
    states = states or [None] * len(scenes)
    for scene, solver in zip(scenes, solvers, strict=True):
        if solver.method != "verlet":
            raise ValueError(f"{scene.name}: the batch kernel integrates with verlet, not {solver.method}")
    groups: dict[EffectSet, list[int]] = {}
    for i, scene in enumerate(scenes):
        groups.setdefault(EffectSet.of(scene), []).append(i)
    results: list[BatchOutput | None] = [None] * len(scenes)
    for effects, members in groups.items():
        batch = [(scenes[i], solvers[i], states[i]) for i in members]
        for i, out in zip(members, _run_group(effects, batch), strict=True):
            results[i] = out
    return results  # type: ignore[return-value]


def _run_group(effects: EffectSet, members: list[tuple[Scene, Solver, BatchState | None]]) -> list[BatchOutput]:
    scenes = [scene for scene, _, _ in members]
    grids = [scene.time_grid(solver) for scene, solver, _ in members]
    count = len(scenes)
    nmax = max(s.spheres for s in scenes)
    spheres = np.array([s.spheres for s in scenes], dtype=np.int64)
    k, d0 = np.zeros((count, nmax + 1)), np.zeros((count, nmax + 1))
    lam, inv_m, dt, predict = np.zeros(count), np.zeros(count), np.zeros(count), np.zeros(count)
    steps = np.array([g.steps for g in grids], dtype=np.int64)
    every = np.array([g.every for g in grids], dtype=np.int64)
    schedules = np.zeros((count, 1, SCHEDULE_COLUMNS))
    drives = [scene.sampled_drive for scene in scenes]
    sampled = np.zeros((count, 3, max([d.samples for d in drives if d is not None], default=1)))
    rates = np.zeros(count)
    plastic, holder = np.zeros((count, PLASTIC_ROWS, nmax + 1)), np.ones((count, 3))
    u, v, a = np.zeros((count, nmax)), np.zeros((count, nmax)), np.zeros((count, nmax))
    first, known = np.zeros(count, dtype=np.int64), np.zeros(count, dtype=np.bool_)
    for i, (scene, _, state) in enumerate(members):
        c = chain_constants(scene)
        n = scene.spheres
        k[i, : n + 1], d0[i, : n + 1] = c.stiffness, c.static_overlap
        chain = c.arrays()
        plastic[i, :, : n + 1], holder[i] = chain.plastic, chain.holder
        lam[i], inv_m[i], dt[i] = c.damping, 1.0 / c.mass, grids[i].dt
        predict[i] = 0.5 * grids[i].dt if members[i][1].half_step else grids[i].dt  # solver.damping_velocity
        if drives[i] is None:
            schedules[i] = scene.drive_schedule()
        else:
            drives[i].check(scene.drive.frequency, scene.duration, grids[i].dt)
            sampled[i, :, : drives[i].samples] = drives[i].tables
            rates[i] = drives[i].sample_rate
        if state is not None:
            first[i], known[i] = _take_state(scene, grids[i], state, u[i], v[i], a[i], plastic[i])
    samples = (steps - first) // every + 1
    width = int(samples.max())
    out_horn, out_first, out_last = (np.zeros((count, width)) for _ in range(3))
    out_overlap = np.zeros((count, nmax + 1))
    run = batch_kernel(effects.code)
    run(spheres, k, d0, lam, inv_m, dt, predict, first, steps, every, schedules, sampled, rates, u, v, a, known,
        plastic, holder, out_horn, out_first, out_last, out_overlap)  # fmt: skip
    results = []
    for i, scene in enumerate(scenes):
        m, n = int(samples[i]), scene.spheres
        t = (first[i] + np.arange(m) * grids[i].every) * grids[i].dt  # as the stepper writes it
        finite = bool(np.isfinite(u[i, :n]).all() and np.isfinite(v[i, :n]).all())
        state = BatchState(u[i, :n].copy(), v[i, :n].copy(), a[i, :n].copy(), plastic[i, MAX_OVERLAP:, : n + 1].copy(),
                           int(steps[i]))  # fmt: skip
        results.append(BatchOutput(scene, t, out_horn[i, :m], out_first[i, :m], out_last[i, :m], finite, state,
                                   out_overlap[i, : n + 1].copy()))  # fmt: skip
    return results


def _take_state(scene: Scene, grid, state: BatchState, u: np.ndarray, v: np.ndarray, a: np.ndarray,  # noqa: ANN001
                plastic: np.ndarray) -> tuple[int, bool]:  # fmt: skip
    """Copy a given state into the batch's rows; (its step, whether it brings its accelerations)."""
    n = scene.spheres
    if not (0 <= state.step <= grid.steps and state.step % grid.every == 0):
        raise ValueError(f"{scene.name}: a batch starts at an output sample's step (a multiple of {grid.every} up to "
                         f"{grid.steps}), not at step {state.step}")  # fmt: skip
    if np.shape(state.u) != (n,) or np.shape(state.v) != (n,):
        raise ValueError(f"{scene.name}: a state of {n} spheres has {n} displacements and velocities")
    u[:n], v[:n] = state.u, state.v
    if state.plastic_history is not None:
        plastic[MAX_OVERLAP:, : n + 1] = state.plastic_history
    if state.a is None:
        return state.step, False
    a[:n] = state.a
    return state.step, True

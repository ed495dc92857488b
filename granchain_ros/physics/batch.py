"""Many scenes in one numba call: the velocity-Verlet chain for a batch of scenes (sweeps, the regime map, the
calibration grid, an ensemble).

Each scene keeps its own chain length, time step, duration, output decimation, stiffnesses, static
overlaps, damping, plastic constants and history, holder and drive (the closed form of
`drive.drive_steps`, evaluated inside, a chunk of steps at a time, as the single-scene kernel does; or a
measured drive's samples, `measured.sampled_steps`, the same numbers `simulate` feeds its chain with).
Scenes are grouped by effect set, and each group runs in one call of a kernel compiled for that set (the
model's functions specialised to it, as for the single-scene kernels), with `prange` over its scenes: in
parallel when numba has more than one thread. The numbers are bit for bit those of `simulate` (same steps,
same tip).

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

from dataclasses import dataclass
from functools import cache
from typing import Callable

import numpy as np
from numba import njit, prange

from .contact import MAX_OVERLAP, PLASTIC_ROWS, KernelChain, chain_constants
from .drive import SCHEDULE_COLUMNS, drive_at, drive_steps
from .measured import sampled_at, sampled_steps
from .methods.verlet import CHUNK_STEPS, verlet_steps
from .model import EffectSet, accelerations, contact_forces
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


@njit(cache=True, nogil=True, error_model="numpy")
def _overlaps(u, horn_u, d0, n, peak):  # noqa: ANN001, ANN202
    """peak[j] = max(peak[j], overlap of contact j) for the state u with the tip at horn_u (horn contact first, as
    `simulate.full_contacts` reads them: d0 + left - right displacement). An empty `peak` records nothing."""
    if peak.shape[0] == 0:
        return
    peak[0] = max(peak[0], d0[0] + horn_u - u[0])
    for j in range(1, n):
        peak[j] = max(peak[j], d0[j] + u[j - 1] - u[j])
    peak[n] = max(peak[n], d0[n] + u[n - 1])


@njit(cache=True, nogil=True, error_model="numpy")
def _one_scene(effects, s, spheres, k, d0, lam, inv_m, dt, predict, first, steps, every, schedules, sampled, rates, u0,  # noqa: ANN001, ANN202
               v0, a0, known, plastic, holder, out_horn, out_first, out_last, out_overlap):  # noqa: ANN001  # fmt: skip
    """Scene s alone: from its state at step first[s] to step steps[s]; the state arrays move in place; row s of
    `out_overlap` (when it has columns) gets each contact's largest overlap at the samples written."""
    n = spheres[s]
    u, v, a, force = u0[s, :n], v0[s, :n], a0[s, :n], np.zeros(n + 1)
    horn_u, horn_v = np.empty(CHUNK_STEPS), np.empty(CHUNK_STEPS)
    ks, d0s, lam_s, inv_m_s, h, h_predict = k[s, : n + 1], d0[s, : n + 1], lam[s], inv_m[s], dt[s], predict[s]
    plastic_s, holder_s = plastic[s, :, : n + 1], holder[s]
    schedule, tables, rate = schedules[s], sampled[s], rates[s]
    t0 = first[s] * h
    if rate > 0.0:
        hu, hv = sampled_at(t0 * rate, tables[0], tables[1], tables[2], 0, 1.0 / rate)
    else:
        hu, hv = drive_at(t0, schedule)
    chain = KernelChain(ks, d0s, lam_s, inv_m_s, plastic_s, holder_s)
    contact_forces(effects, u, v, a, hu, hv, chain, 0.0, force, True)  # the forces at the first step
    if not known[s]:  # a state that brings its accelerations keeps them
        accelerations(effects, force, v, chain, a)
    out_horn[s, 0], out_first[s, 0], out_last[s, 0] = hv, v[0], v[n - 1]
    peak = out_overlap[s, : n + 1] if out_overlap.shape[1] > 0 else out_overlap[s, :0]
    peak[:] = -np.inf
    _overlaps(u, hu, d0s, n, peak)
    written = 1
    until_record = every[s]
    done = first[s]
    while done < steps[s]:
        count = min(CHUNK_STEPS, steps[s] - done)
        if rate > 0.0:
            sampled_steps(tables[0], tables[1], tables[2], 0, rate, h, done + 1, count, horn_u, horn_v)
        else:
            drive_steps(schedule, h, done + 1, count, horn_u, horn_v)
        i = np.int64(0)  # not a literal 0, which would compile `verlet_steps` a second time for it
        while i < count:
            m = min(until_record, count - i)
            verlet_steps(effects, u, v, a, force, horn_u, horn_v, i, i + m, ks, d0s, lam_s, inv_m_s, h, h_predict,
                         plastic_s, holder_s)  # fmt: skip
            i += m
            until_record -= m
            if until_record == 0:
                until_record = every[s]
                out_horn[s, written], out_first[s, written], out_last[s, written] = horn_v[i - 1], v[0], v[n - 1]
                _overlaps(u, horn_u[i - 1], d0s, n, peak)
                written += 1
        done += count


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
    """

    @njit(cache=True, nogil=True, parallel=True, error_model="numpy")
    def run(spheres, k, d0, lam, inv_m, dt, predict, first, steps, every, schedules, sampled, rates, u, v, a, known,  # noqa: ANN001, ANN202
            plastic, holder, out_horn, out_first, out_last, out_overlap):  # noqa: ANN001  # fmt: skip
        for s in prange(spheres.shape[0]):
            # np.int64: a parfor's index is typed unsigned inside its gufunc, which compiled `_one_scene` twice.
            _one_scene(effects, np.int64(s), spheres, k, d0, lam, inv_m, dt, predict, first, steps, every, schedules,
                       sampled, rates, u, v, a, known, plastic, holder, out_horn, out_first, out_last,
                       out_overlap)  # fmt: skip

    return run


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

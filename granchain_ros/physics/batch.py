"""Many scenes in one numba call: the velocity-Verlet chain for a batch of scenes, for sweeps.

Each scene keeps its own chain length, time step, duration, output decimation, stiffnesses,
static overlaps, damping, plastic constants and history, holder and drive (the closed form
of `drive.drive_steps`, evaluated inside, a chunk of steps at a time, as the single-scene kernel
does; or a measured drive's samples, `measured.sampled_steps`, the same numbers `simulate` feeds
its chain with). Scenes are grouped by effect set, and each group runs in one call of a kernel
compiled for that set (the same `verlet_steps` as the single-scene kernels, with the flags as
compile-time constants), with `prange` over the scenes of the batch: in parallel when numba has
more than one thread. The numbers are bit for bit those of `simulate` (same steps, same tip).

Only the vibrometer's view is kept: the horn-tip velocity and every sphere's velocity at the
output rate would be T x N per scene; the batch keeps the tip, sphere 1 and sphere N.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from typing import Callable

import numpy as np
from numba import njit, prange

from .contact import PLASTIC_ROWS, KernelChain, chain_constants
from .drive import SCHEDULE_COLUMNS, drive_at, drive_steps
from .measured import sampled_at, sampled_steps
from .methods.verlet import CHUNK_STEPS, verlet_steps
from .model import EffectSet, accelerations, contact_forces
from .scene import Scene
from .solver import Solver


@dataclass
class BatchOutput:
    """Decimated velocities of one scene of a batch [m/s], at the scene's output rate."""

    scene: Scene
    t: np.ndarray  # s
    horn_v: np.ndarray  # tip
    first_v: np.ndarray  # sphere 1
    output: np.ndarray  # sphere N (the vibrometer's output channel)
    finite: bool  # False when the state became NaN or infinite (the arrays stop being meaningful there)


@cache
def batch_kernel(effects: int) -> Callable:
    """Compiled batch integrator for the effect set `effects` (`EffectSet.code`, a constant of the closure).

    run(spheres, k, d0, lam, inv_m, dt, steps, every, schedules, sampled, rates, out_horn, out_first, out_last,
        finite, plastic, holder)
    integrates scene s of the batch from rest for steps[s] steps, writing every every[s]-th
    step (and t = 0) into row s of the out_* arrays. k, d0 are padded (S, Nmax+1); schedules
    (S, 1, SCHEDULE_COLUMNS) holds each scene's model drive (`Scene.drive_schedule`); a scene
    with rates[s] > 0 is driven by its measured drive instead, whose tables (velocity, slope,
    displacement: `SampledDrive.tables`) are sampled[s] (S, 3, Lmax, padded) at rates[s] [Hz];
    plastic (S, PLASTIC_ROWS, Nmax+1) each scene's plastic constants and history at rest
    (`ChainConstants.plastic_constants`: each scene moves its own copy), holder (S, 3) each
    scene's `KernelChain.holder`.
    """

    @njit(cache=True, nogil=True, parallel=True, error_model="numpy")
    def run(spheres, k, d0, lam, inv_m, dt, steps, every, schedules, sampled, rates, out_horn, out_first, out_last,
            finite, plastic, holder):  # compiled by numba  # fmt: skip
        for s in prange(spheres.shape[0]):
            n = spheres[s]
            u, v, a, force = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n + 1)
            horn_u, horn_v = np.empty(CHUNK_STEPS), np.empty(CHUNK_STEPS)
            ks, d0s, lam_s, inv_m_s, h = k[s, : n + 1], d0[s, : n + 1], lam[s], inv_m[s], dt[s]
            plastic_s, holder_s = plastic[s, :, : n + 1].copy(), holder[s].copy()
            schedule, tables, rate = schedules[s], sampled[s], rates[s]
            if rate > 0.0:
                hu, hv = sampled_at(0.0, tables[0], tables[1], tables[2], 0, 1.0 / rate)
            else:
                hu, hv = drive_at(0.0, schedule)
            chain = KernelChain(ks, d0s, lam_s, inv_m_s, plastic_s, holder_s)
            contact_forces(effects, u, v, a, hu, hv, chain, 0.0, force, True)
            accelerations(effects, force, v, chain, a)
            out_horn[s, 0], out_first[s, 0], out_last[s, 0] = hv, v[0], v[n - 1]
            written = 1
            until_record = every[s]
            done = 0
            while done < steps[s]:
                count = min(CHUNK_STEPS, steps[s] - done)
                if rate > 0.0:
                    sampled_steps(tables[0], tables[1], tables[2], 0, rate, h, done + 1, count, horn_u, horn_v)
                else:
                    drive_steps(schedule, h, done + 1, count, horn_u, horn_v)
                i = 0
                while i < count:
                    m = min(until_record, count - i)
                    verlet_steps(
                        effects,
                        u,
                        v,
                        a,
                        force,
                        horn_u,
                        horn_v,
                        i,
                        i + m,
                        ks,
                        d0s,
                        lam_s,
                        inv_m_s,
                        h,
                        plastic_s,
                        holder_s,
                    )
                    i += m
                    until_record -= m
                    if until_record == 0:
                        until_record = every[s]
                        out_horn[s, written], out_first[s, written], out_last[s, written] = (
                            horn_v[i - 1],
                            v[0],
                            v[n - 1],
                        )
                        written += 1
                done += count
            ok = True
            for i in range(n):
                if not (np.isfinite(u[i]) and np.isfinite(v[i])):
                    ok = False
            finite[s] = ok

    return run


def simulate_batch(scenes: list[Scene], solvers: list[Solver] | None = None) -> list[BatchOutput]:
    """Integrate `scenes` from rest with velocity Verlet (`solvers`, one per scene; default: each file's),
    one kernel call per effect set; results in input order."""
    solvers = solvers or [scene.default_solver for scene in scenes]
    for scene, solver in zip(scenes, solvers, strict=True):
        if solver.method != "verlet":
            raise ValueError(f"{scene.name}: the batch kernel integrates with verlet, not {solver.method}")
    groups: dict[EffectSet, list[int]] = {}
    for i, scene in enumerate(scenes):
        groups.setdefault(EffectSet.of(scene), []).append(i)
    results: list[BatchOutput | None] = [None] * len(scenes)
    for effects, members in groups.items():
        batch = [(scenes[i], solvers[i]) for i in members]
        for i, out in zip(members, _run_group(effects, batch), strict=True):
            results[i] = out
    return results  # type: ignore[return-value]


def _run_group(effects: EffectSet, members: list[tuple[Scene, Solver]]) -> list[BatchOutput]:
    scenes = [scene for scene, _ in members]
    grids = [scene.time_grid(solver) for scene, solver in members]
    count = len(scenes)
    nmax = max(s.spheres for s in scenes)
    spheres = np.array([s.spheres for s in scenes], dtype=np.int64)
    k = np.zeros((count, nmax + 1))
    d0 = np.zeros((count, nmax + 1))
    lam, inv_m, dt = np.zeros(count), np.zeros(count), np.zeros(count)
    steps = np.array([g.steps for g in grids], dtype=np.int64)
    every = np.array([g.every for g in grids], dtype=np.int64)
    schedules = np.zeros((count, 1, SCHEDULE_COLUMNS))
    drives = [scene.sampled_drive for scene in scenes]
    sampled = np.zeros((count, 3, max([d.samples for d in drives if d is not None], default=1)))
    rates = np.zeros(count)
    plastic, holder = np.zeros((count, PLASTIC_ROWS, nmax + 1)), np.ones((count, 3))
    for i, scene in enumerate(scenes):
        c = chain_constants(scene)
        n = scene.spheres
        k[i, : n + 1], d0[i, : n + 1] = c.stiffness, c.static_overlap
        chain = c.arrays()
        plastic[i, :, : n + 1], holder[i] = chain.plastic, chain.holder
        lam[i], inv_m[i], dt[i] = c.damping, 1.0 / c.mass, grids[i].dt
        if drives[i] is None:
            schedules[i] = scene.drive_schedule()
        else:
            drives[i].check(scene.drive.frequency, scene.duration, grids[i].dt)
            sampled[i, :, : drives[i].samples] = drives[i].tables
            rates[i] = drives[i].sample_rate
    samples = steps // every + 1
    width = int(samples.max())
    out_horn, out_first, out_last = (np.zeros((count, width)) for _ in range(3))
    finite = np.zeros(count, dtype=np.bool_)
    run = batch_kernel(effects.code)
    run(spheres, k, d0, lam, inv_m, dt, steps, every, schedules, sampled, rates, out_horn, out_first, out_last, finite,
        plastic, holder)  # fmt: skip
    results = []
    for i, scene in enumerate(scenes):
        m = int(samples[i])
        t = (np.arange(m) * grids[i].every) * grids[i].dt  # as the stepper writes it
        results.append(BatchOutput(scene, t, out_horn[i, :m], out_first[i, :m], out_last[i, :m], bool(finite[i])))
    return results

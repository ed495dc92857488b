"""Many scenes in one numba call: the velocity-Verlet chain for a batch of scenes, for sweeps.

Each scene keeps its own chain length, time step, duration, output decimation, stiffnesses,
static overlaps, damping and horn (tip motion in closed form, `tip_at`). Scenes are grouped
by effect set, and each group runs in one call of a kernel compiled for that set (the same
`contact_forces` as the single-scene kernel, with the flags as compile-time constants), with
`prange` over the scenes of the batch: in parallel when numba has more than one thread.

Only the vibrometer's view is kept: the horn-tip velocity and every sphere's velocity at the
output rate would be T x N per scene; the batch keeps the tip, sphere 1 and sphere N.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from typing import Callable

import numpy as np
from numba import njit, prange

from ..instruments.horn import horn_for_scene, tip_coefficients
from .contact import chain_constants
from .kernels import contact_forces
from .rhs import tip_at
from .scene import Scene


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
def batch_kernel(damping: bool, precompression: bool) -> Callable:
    """Compiled batch integrator for one effect set.

    run(spheres, k, d0, lam, inv_m, dt, steps, every, tips, out_horn, out_first, out_last, finite)
    integrates scene s of the batch from rest for steps[s] steps, writing every every[s]-th
    step (and t = 0) into row s of the out_* arrays. k, d0 are padded (S, Nmax+1); tips (S, 10).
    """
    DAMPING = damping
    PRECOMPRESSION = precompression

    @njit(cache=True, nogil=True, parallel=True, error_model="numpy")
    def run(spheres, k, d0, lam, inv_m, dt, steps, every, tips, out_horn, out_first, out_last, finite):  # compiled
        for s in prange(spheres.shape[0]):
            n = spheres[s]
            u = np.zeros(n)
            v = np.zeros(n)
            a = np.zeros(n)
            force = np.zeros(n + 1)
            ks, d0s, c = k[s, : n + 1], d0[s, : n + 1], tips[s]
            h = dt[s]
            hu, hv = tip_at(0.0, c)
            contact_forces(DAMPING, PRECOMPRESSION, u, v, a, hu, hv, ks, d0s, lam[s], 0.0, force)
            for i in range(n):
                a[i] = (force[i] - force[i + 1]) * inv_m[s]
            out_horn[s, 0], out_first[s, 0], out_last[s, 0] = hv, v[0], v[n - 1]
            written = 1
            half_dt, half_dt2 = 0.5 * h, 0.5 * h * h
            until_record = every[s]
            for step in range(1, steps[s] + 1):
                for i in range(n):
                    u[i] += h * v[i] + half_dt2 * a[i]
                hu, hv = tip_at(step * h, c)
                contact_forces(DAMPING, PRECOMPRESSION, u, v, a, hu, hv, ks, d0s, lam[s], h, force)
                for i in range(n):
                    a_new = (force[i] - force[i + 1]) * inv_m[s]
                    v[i] += half_dt * (a[i] + a_new)
                    a[i] = a_new
                until_record -= 1
                if until_record == 0:
                    until_record = every[s]
                    out_horn[s, written], out_first[s, written], out_last[s, written] = hv, v[0], v[n - 1]
                    written += 1
            ok = True
            for i in range(n):
                if not (np.isfinite(u[i]) and np.isfinite(v[i])):
                    ok = False
            finite[s] = ok

    return run


def simulate_batch(scenes: list[Scene]) -> list[BatchOutput]:
    """Integrate `scenes` (Verlet scenes) from rest, one kernel call per effect set; results in input order."""
    for scene in scenes:
        if scene.method != "verlet":
            raise ValueError(f"{scene.name}: the batch kernel integrates verlet scenes, not {scene.method}")
    groups: dict[tuple[bool, bool], list[int]] = {}
    for i, scene in enumerate(scenes):
        groups.setdefault((scene.has("contact_damping"), scene.has("precompression")), []).append(i)
    results: list[BatchOutput | None] = [None] * len(scenes)
    for flags, members in groups.items():
        batch = [scenes[i] for i in members]
        for i, out in zip(members, _run_group(flags, batch), strict=True):
            results[i] = out
    return results  # type: ignore[return-value]


def _run_group(flags: tuple[bool, bool], scenes: list[Scene]) -> list[BatchOutput]:
    count = len(scenes)
    nmax = max(s.spheres for s in scenes)
    spheres = np.array([s.spheres for s in scenes], dtype=np.int64)
    k = np.zeros((count, nmax + 1))
    d0 = np.zeros((count, nmax + 1))
    lam, inv_m, dt = np.zeros(count), np.zeros(count), np.zeros(count)
    steps = np.array([s.steps for s in scenes], dtype=np.int64)
    every = np.array([s.output_every for s in scenes], dtype=np.int64)
    tips = np.zeros((count, 10))
    for i, scene in enumerate(scenes):
        c = chain_constants(scene)
        n = scene.spheres
        k[i, : n + 1], d0[i, : n + 1] = c.stiffness, c.static_overlap
        lam[i], inv_m[i], dt[i] = c.damping, 1.0 / c.mass, scene.dt
        tips[i] = tip_coefficients(horn_for_scene(scene))
    samples = steps // every + 1
    width = int(samples.max())
    out_horn, out_first, out_last = (np.zeros((count, width)) for _ in range(3))
    finite = np.zeros(count, dtype=np.bool_)
    batch_kernel(*flags)(spheres, k, d0, lam, inv_m, dt, steps, every, tips, out_horn, out_first, out_last, finite)
    results = []
    for i, scene in enumerate(scenes):
        m = int(samples[i])
        t = np.arange(m) * (scene.dt * scene.output_every)
        results.append(BatchOutput(scene, t, out_horn[i, :m], out_first[i, :m], out_last[i, :m], bool(finite[i])))
    return results

"""`granchain bench throughput`: ns per sphere-step of `simulate` and of the chain kernel against a plain loop."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numba import njit

from ...physics import ChainStepper, load_scene, simulate
from ...physics.contact import chain_constants
from ...physics.simulate import horn_steps
from .common import Emit, best_time, ratio_of, reference_loop, timed_rounds


def _throughput_row(n: int, rounds: int, sphere_steps: float) -> dict:
    scene = load_scene("paper-6", {"chain.spheres": n, "output.every": 10_000_000})
    steps = max(1000, int(sphere_steps / n))
    dt = scene.time_grid().dt
    run = scene.replaced({"duration": steps * dt})  # simulate takes exactly `steps` steps, no output but t = 0
    assert run.time_grid().steps == steps
    hu, hv = horn_steps(scene.horn().tip_motion, dt, 1, steps)
    c = chain_constants(scene)

    def run_kernel() -> None:
        stepper = ChainStepper(scene)
        stepper.start(0.0, 0.0)
        stepper.advance(hu, hv)

    def run_simulate() -> None:
        simulate(run)

    schedule = scene.drive_schedule()

    def run_reference() -> None:
        z = np.zeros(n)
        reference_loop(z.copy(), z.copy(), z.copy(), np.zeros(n + 1), schedule, steps, c.stiffness, c.static_overlap,
                       c.damping, 1.0 / c.mass, dt)  # fmt: skip

    times = timed_rounds({"kernel": run_kernel, "simulate": run_simulate, "plain": run_reference}, rounds)
    per = 1e9 / (steps * n)
    row = {"N": n, "steps": steps, **{f"{k}_ns": float(v.min()) * per for k, v in times.items()}}
    row["kernel_ratio"] = ratio_of(times, "kernel", "plain")
    row["simulate_ratio"] = ratio_of(times, "simulate", "plain")
    return row


#: What `simulate` may cost at most, as a multiple of the plain loop (issue 16's goals), by chain length.
SIMULATE_GOALS = {10: 1.3, 200: 1.2}


def throughput(
    sizes: Sequence[int] = (10, 100, 200, 1000), repeats: int = 7, sphere_steps: float = 2.0e7, emit: Emit = print
) -> list[dict]:
    """ns per sphere-step of `simulate` end to end and of the chain kernel (paper-6 physics, no output)
    against `reference_loop`, timed in turn in one run; then what bounds the kernel on this CPU."""
    rows = []
    emit("ns per sphere-step, velocity Verlet, paper-6 physics (contact_damping, precompression, horn_resonance), no")
    emit("output. `simulate`: the whole call (checks, stepper, the drive's closed form evaluated in the kernel, the")
    emit("result); kernel: `ChainStepper.advance` fed precomputed tip arrays; plain loop: `benchmarks.common.")
    emit("reference_loop`, the tightest scalar numba loop of the same physics (one fused pass per step, the drive's")
    emit(f"closed form computed in the loop, no output). Timed in turn, {repeats} rounds after a warm-up: minimum")
    emit("times, and in brackets the lowest and highest ratio of a single round.")
    emit("")
    emit("| N | steps | simulate | kernel | plain loop | simulate / plain | kernel / plain | goal |")
    emit("|---|---|---|---|---|---|---|---|")
    for n in sizes:
        row = _throughput_row(n, repeats, sphere_steps)
        rows.append(row)
        s, k = row["simulate_ratio"], row["kernel_ratio"]
        goal = f"simulate <= {SIMULATE_GOALS[n]}" if n in SIMULATE_GOALS else ""
        emit(f"| {n} | {row['steps']} | {row['simulate_ns']:.3f} | {row['kernel_ns']:.3f} | {row['plain_ns']:.3f} "
             f"| {s[0]:.2f} ({s[1]:.2f}-{s[2]:.2f}) | {k[0]:.2f} ({k[1]:.2f}-{k[2]:.2f}) | {goal} |")  # fmt: skip
    emit("")
    for line in kernel_bounds(rows, repeats):
        emit(line)
    return rows


@njit(cache=True, nogil=True, error_model="numpy")
def _sqrt_loop(x, out, sweeps):  # noqa: ANN001, ANN202
    """out[i] = sqrt(x[i]), `sweeps` times over the array: what the compiler makes of a stream of square roots."""
    for _ in range(sweeps):
        for i in range(x.shape[0]):
            out[i] = math.sqrt(x[i] + out[i] * 1e-300)  # depends on the last sweep, so no sweep is skipped


@njit(cache=True, nogil=True, error_model="numpy")
def _traffic_loop(u, v, a, force, k, d0, sweeps):  # noqa: ANN001, ANN202
    """The kernel's memory traffic per sphere-step without its arithmetic: read u, v, a, k, d0; write u, v, a, force."""
    for _ in range(sweeps):
        for i in range(u.shape[0]):
            ui, vi, ai = u[i], v[i], a[i]
            u[i] = vi
            v[i] = ai
            a[i] = k[i]
            force[i] = ui + d0[i]


def kernel_bounds(rows: list[dict], repeats: int) -> list[str]:
    """Markdown lines: the cost of a square root and of the kernel's memory traffic on this CPU, against the kernel."""
    lines = ["What bounds the kernel at N >= 100 (one square root per contact and sphere-step; per sphere-step it",
             "reads u, v, a, k, delta_0 and writes u, v, a, F: 9 doubles, 72 bytes), measured on this CPU with numba",
             f"loops over arrays of the kernel's size (minimum of {repeats}):", "",
             "| N | kernel [ns/sphere-step] | sqrt [ns] | 72 bytes of traffic [ns] | kernel / max(sqrt, traffic) |",
             "|---|---|---|---|---|"]  # fmt: skip
    for row in rows:
        n = row["N"]
        if n < 100:
            continue
        sweeps = max(1, int(2e7 / n))
        x, out = np.random.default_rng(0).uniform(1e-9, 1e-7, n), np.zeros(n)
        sqrt_ns = best_time(lambda: _sqrt_loop(x, out, sweeps), repeats) / (sweeps * n) * 1e9  # noqa: B023
        arrays = [np.random.default_rng(1).uniform(0, 1, n) for _ in range(6)]
        traffic_ns = best_time(lambda: _traffic_loop(*arrays, sweeps), repeats) / (sweeps * n) * 1e9  # noqa: B023
        bound = max(sqrt_ns, traffic_ns)  # the square root unit and the load/store ports work in parallel
        lines.append(f"| {n} | {row['kernel_ns']:.3f} | {sqrt_ns:.3f} | {traffic_ns:.3f} "
                     f"| {row['kernel_ns'] / bound:.2f} |")  # fmt: skip
    return lines

"""Benchmarks. Each prints ratios measured side by side in the same run (the machines are noisy)."""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence

import numpy as np
from numba import njit

from .instruments.horn import horn_for_scene
from .physics import load_scene
from .physics.contact import chain_constants
from .physics.simulate import horn_steps
from .physics.stepper import ChainStepper


@njit(cache=True, nogil=True, error_model="numpy")
def reference_loop(u, v, a, force, horn_u, horn_v, k, d0, lam, inv_m, dt):  # noqa: ANN001, ANN201
    """The yardstick: the paper's Eq. 2 with damping and precompression as one plain scalar loop.

    No output, no effect switches; one force evaluation per step.
    """
    n = u.shape[0]
    for s in range(horn_u.shape[0]):
        for i in range(n):
            u[i] += dt * v[i] + 0.5 * dt * dt * a[i]
        for j in range(n + 1):
            left_u = horn_u[s] if j == 0 else u[j - 1]
            left_v = horn_v[s] if j == 0 else v[j - 1] + dt * a[j - 1]
            right_u = 0.0 if j == n else u[j]
            right_v = 0.0 if j == n else v[j] + dt * a[j]
            d = d0[j] + left_u - right_u
            if d > 0.0:
                force[j] = k[j] * d * math.sqrt(d) + lam * (left_v - right_v)
            else:
                force[j] = 0.0
        for i in range(n):
            a_new = (force[i] - force[i + 1]) * inv_m
            v[i] += 0.5 * dt * (a[i] + a_new)
            a[i] = a_new


def _best(fn: Callable[[], None], repeats: int) -> float:
    fn()  # warm-up (compilation, caches)
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def _throughput_row(n: int, repeats: int, sphere_steps: float) -> dict:
    scene = load_scene("paper-6", {"chain.spheres": n, "output.every": 10_000_000})
    steps = max(1000, int(sphere_steps / n))
    hu, hv = horn_steps(horn_for_scene(scene).tip_motion, scene.dt, 1, steps)
    c = chain_constants(scene)

    def run_kernel() -> None:
        stepper = ChainStepper(scene)
        stepper.start(0.0, 0.0)
        stepper.advance(hu, hv)

    def run_reference() -> None:
        z = np.zeros(n)
        reference_loop(
            z.copy(),
            z.copy(),
            z.copy(),
            np.zeros(n + 1),
            hu,
            hv,
            c.stiffness,
            c.static_overlap,
            c.damping,
            1.0 / c.mass,
            scene.dt,
        )

    kernel_s = _best(run_kernel, repeats)
    reference_s = _best(run_reference, repeats)
    per = 1e9 / (steps * n)
    row = {"N": n, "steps": steps, "kernel_ns": kernel_s * per, "reference_ns": reference_s * per}
    row["ratio"] = row["kernel_ns"] / row["reference_ns"]
    return row


def throughput(sizes: Sequence[int] = (10, 100, 1000), repeats: int = 5, sphere_steps: float = 2.0e7) -> list[dict]:
    """ns per sphere-step of the chain kernel (paper-6 physics, no output) against `reference_loop`."""
    rows = []
    print("ns per sphere-step, velocity Verlet, effects contact_damping + precompression, no output;")
    print("reference: the same physics as one plain scalar loop (numba), timed alternately in this run")
    print(f"{'N':>6} {'steps':>9} {'kernel':>9} {'reference':>10} {'ratio':>7}")
    for n in sizes:
        row = _throughput_row(n, repeats, sphere_steps)
        rows.append(row)
        print(f"{n:>6} {row['steps']:>9} {row['kernel_ns']:>9.3f} {row['reference_ns']:>10.3f} {row['ratio']:>7.2f}")
    return rows


def _min_time(fn: Callable[[], None], repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def pipeline(scene_name: str = "paper-6", repeats: int = 3, duration: float | None = None) -> dict:
    """Wall time of `granchain run` (the node graph) against `granchain simulate` for one scene.

    Two measurements, both in this one benchmark run, each after a warm-up, minimum of
    `repeats`: the two commands as a user types them (separate processes: imports, start-up,
    graph set-up and teardown included), and the two paths called in this process (the
    graph's own overhead over the solve). simulate's time includes its summary analysis, as
    the graph's includes its spectrum node.
    """
    import subprocess
    import sys

    from .analysis.summary import summarize
    from .nodes.graph import run_graph
    from .physics import simulate

    overrides = {"duration": duration} if duration else {}
    scene = load_scene(scene_name, overrides)
    extra = [f"--set=duration={duration!r}"] if duration else []

    def command(*args: str) -> Callable[[], None]:
        argv = [sys.executable, "-m", "granchain_ros.cli", *args, scene_name, *extra]
        return lambda: subprocess.run(argv, check=True, capture_output=True)

    def run_simulate() -> None:
        r = simulate(scene)
        summarize(r.t, r.v, r.horn_v, scene)

    def run_nodes() -> None:
        result = run_graph(scene)
        if result.errors or any(result.gaps.values()):
            raise RuntimeError(f"the graph reported {result.errors or result.gaps}")

    rows = {}
    for label, sim, graph in (
        ("commands", command("simulate"), command("run")),
        ("in-process", run_simulate, run_nodes),
    ):
        sim()
        graph()
        sim_s = _min_time(sim, repeats)
        run_s = _min_time(graph, repeats)
        rows[label] = {"simulate_s": sim_s, "run_s": run_s, "ratio": run_s / sim_s}
    print(f"{scene.name}, {scene.duration * 1e6:.0f} us simulated; min of {repeats} after a warm-up")
    print(f"{'':12s} {'simulate [s]':>13s} {'run [s]':>9s} {'run/simulate':>13s}")
    for label, row in rows.items():
        print(f"{label:12s} {row['simulate_s']:>13.3f} {row['run_s']:>9.3f} {row['ratio']:>13.2f}")
    return rows

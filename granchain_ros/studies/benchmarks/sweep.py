"""`granchain bench sweep`: scenes per second, the batch kernel against one scene at a time."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numba import njit

from ...physics import load_scene, simulate
from ...physics.batch import LANES
from ...physics.contact import chain_constants
from ...physics.drive import drive_steps
from ...physics.methods.verlet import CHUNK_STEPS
from ...physics.scene import Scene
from .common import Emit, ratio_of, reference_loop, timed_rounds

#: Batch against one scene at a time per core, and the batch kernel against the plain loop (issue 16's goals).
BATCH_GOAL = 5.0
BATCH_PLAIN_GOAL = 1.3
#: The lanes' integration against one scene at a time, per core, on paper-6-sized scenes (issue 28's goal).
LANES_GOAL = 3.0


def vector_doubles() -> tuple[int, str, str]:
    """(doubles in one vector register, the instruction set's name, the CPU's name) as LLVM sees this host: the
    target numba compiles for."""
    import llvmlite.binding as llvm

    features, cpu = llvm.get_host_cpu_features(), llvm.get_host_cpu_name()
    for name, width in (("avx512f", 8), ("avx2", 4), ("avx", 4), ("sse2", 2)):
        if features.get(name, False):
            return width, name.upper(), cpu
    return 1, "no SIMD", cpu


def _plain_loop(scenes: list[Scene]) -> Callable[[], None]:
    """`reference_loop` over each of `scenes`, its inputs made here, outside its timing (as in `throughput`)."""
    loops = []
    for scene in scenes:
        c, grid = chain_constants(scene), scene.time_grid()
        loops.append((scene.spheres, scene.drive_schedule(), grid.steps, c, grid.dt))

    def plain_loop() -> None:
        for n, schedule, steps, c, dt in loops:
            z = np.zeros(n)
            reference_loop(z.copy(), z.copy(), z.copy(), np.zeros(n + 1), schedule, steps, c.stiffness,
                           c.static_overlap, c.damping, 1.0 / c.mass, dt)  # fmt: skip

    return plain_loop


def sweep_throughput(
    scene_name: str = "paper-6", count: int = 16, duration: float = 200e-6, repeats: int = 3, emit: Emit = print
) -> dict:
    """Scenes per second of a sweep's work (integrate + metrics) one scene at a time (`simulate`) against
    the batch kernel, in one numba call, on one thread and on every thread; then the batch kernel's
    integration alone against the plain loop on the same scenes. All timed in turn in this run."""
    import numba

    from ...analysis.metrics import batch_spectra, run_metrics
    from ...physics.batch import simulate_batch

    amplitudes = np.geomspace(0.3e-6, 2.0e-6, count)
    scenes = [
        load_scene(scene_name, {"duration": duration, "horn.drive.amplitude": float(a), "chain.spheres": 3 + i % 8})
        for i, a in enumerate(amplitudes)
    ]
    threads = numba.config.NUMBA_NUM_THREADS
    batches = {}

    def one_at_a_time() -> None:
        for scene in scenes:
            r = simulate(scene)
            run_metrics(scene, scene.output_rate, r.horn_v, r.v[:, 0], r.output)

    def batch(n_threads: int) -> Callable[[], None]:
        def run() -> None:
            numba.set_num_threads(n_threads)
            batches[n_threads] = simulate_batch(scenes)
            spectra = batch_spectra(scenes, [r.output for r in batches[n_threads]], n_threads)
            for scene, r, spectrum in zip(scenes, batches[n_threads], spectra, strict=True):
                run_metrics(scene, scene.output_rate, r.horn_v, r.first_v, r.output, spectrum)

        return run

    def integrate_only() -> None:
        numba.set_num_threads(1)
        simulate_batch(scenes)

    def metrics_only() -> None:
        spectra = batch_spectra(scenes, [r.output for r in batches[1]], 1)
        for scene, r, spectrum in zip(scenes, batches[1], spectra, strict=True):
            run_metrics(scene, scene.output_rate, r.horn_v, r.first_v, r.output, spectrum)

    plain_loop = _plain_loop(scenes)
    paths = {"one at a time (`simulate` + metrics)": one_at_a_time, "batch kernel + metrics, 1 thread": batch(1),
             f"batch kernel + metrics, {threads} threads": batch(threads)}  # fmt: skip
    times = timed_rounds(paths, repeats)
    parts = timed_rounds({"batch": integrate_only, "plain": plain_loop, "metrics": metrics_only}, repeats)
    numba.set_num_threads(threads)
    base = "one at a time (`simulate` + metrics)"
    sphere_steps = sum(s.time_grid().steps * s.spheres for s in scenes)
    emit(f"{count} scenes of {scene_name} (3-10 spheres, {duration * 1e6:.0f} us each, {sphere_steps:.3g} sphere-steps "
         f"in all), timed in turn, {repeats} rounds after a warm-up: minimum times; in brackets the lowest and "
         "highest ratio of a single round.")  # fmt: skip
    emit("")
    emit("| path | scenes/s | x one at a time |")
    emit("|---|---|---|")
    rows = {}
    for label in paths:
        ratio = ratio_of(times, base, label)
        rows[label] = count / float(times[label].min())
        emit(f"| {label} | {rows[label]:.1f} | {ratio[0]:.2f} ({ratio[1]:.2f}-{ratio[2]:.2f}) |")
    per = 1e9 / sphere_steps
    ratio = ratio_of(parts, "batch", "plain")
    emit("")
    emit(
        f"- the batch kernel's integration alone, 1 thread: {parts['batch'].min() * per:.2f} ns per sphere-step "
        f"(the drive evaluated inside), the plain loop on the same scenes {parts['plain'].min() * per:.2f} "
        f"(tip arrays made beforehand): {ratio[0]:.2f}x ({ratio[1]:.2f}-{ratio[2]:.2f}; goal <= {BATCH_PLAIN_GOAL:g})"
    )
    lanes = _equal_scenes(scene_name, count, duration, repeats)
    width, isa, cpu = vector_doubles()
    ns = 1e9 / lanes["sphere_steps"]
    emit(f"- lanes: up to {LANES} scenes side by side per core ({cpu}: {isa}, {width} doubles a vector); "
         f"{count} {scene_name} scenes that differ only in tip amplitude, {duration * 1e6:.0f} us, integration "
         f"alone, 1 thread: {lanes['lanes'].min() * ns:.2f} ns per sphere-step in lanes, "
         f"{lanes['alone'].min() * ns:.2f} by `simulate` one at a time: {lanes['ratio'][0]:.2f}x "
         f"({lanes['ratio'][1]:.2f}-{lanes['ratio'][2]:.2f}; goal >= {LANES_GOAL:g}); the drive, evaluated for "
         f"each lane in turn, {lanes['drive'] * 1e9:.2f} ns per sphere-step of it")  # fmt: skip
    rows["lanes_over_alone"] = lanes["ratio"]
    emit(f"- the metrics alone: {parts['metrics'].min() / count * 1e3:.2f} ms per scene, "
         f"{parts['metrics'].min() / times[base].min() * 100:.0f}% of one at a time (goal for the batch, 1 thread: "
         f">= {BATCH_GOAL:g}x one at a time)")  # fmt: skip
    rows["batch_over_plain"] = ratio
    return rows


@njit(cache=True, nogil=True, error_model="numpy")
def _drive_only(schedule, dt, steps):  # noqa: ANN001, ANN202
    """The tip at every step 1..steps, CHUNK_STEPS at a time, as the batch kernel fills its lanes' buffers."""
    x, v = np.empty(CHUNK_STEPS), np.empty(CHUNK_STEPS)
    done = 0
    while done < steps:
        count = min(CHUNK_STEPS, steps - done)
        drive_steps(schedule, dt, done + 1, count, x, v)
        done += count
    return x[0]


def _equal_scenes(scene_name: str, count: int, duration: float, repeats: int) -> dict:
    """`count` scenes of `scene_name` that differ only in tip amplitude: the batch kernel's integration with all
    of them in one group of lanes against `simulate` one scene at a time (its Verlet kernel, fused, one scene a
    call), 1 thread, timed in turn; and the drive alone (`drive_steps` for every scene's steps)."""
    import numba

    from ...physics.batch import simulate_batch

    scenes = [load_scene(scene_name, {"duration": duration, "horn.drive.amplitude": float(a)})
              for a in np.geomspace(0.3e-6, 2.0e-6, count)]  # fmt: skip
    threads = numba.config.NUMBA_NUM_THREADS

    def lanes() -> None:
        simulate_batch(scenes)

    def alone() -> None:
        for scene in scenes:
            simulate(scene)

    def drive() -> None:
        for scene in scenes:
            _drive_only(scene.drive_schedule(), scene.time_grid().dt, scene.time_grid().steps)

    numba.set_num_threads(1)
    try:
        times = timed_rounds({"lanes": lanes, "alone": alone, "drive": drive}, repeats)
    finally:
        numba.set_num_threads(threads)
    sphere_steps = sum(s.time_grid().steps * s.spheres for s in scenes)
    return {"lanes": times["lanes"], "alone": times["alone"], "ratio": ratio_of(times, "alone", "lanes"),
            "drive": float(times["drive"].min()) / sphere_steps, "sphere_steps": sphere_steps}  # fmt: skip

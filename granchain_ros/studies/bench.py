"""Benchmarks. Each measures ratios side by side in the same run (the machines are noisy) and writes its
findings as Markdown through `emit` (the terminal by default; `granchain bench ... --markdown FILE`
also puts them into FILE, stamped with the machine and the date)."""

from __future__ import annotations

import math
import os
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
from numba import njit

from ..physics import ChainStepper, load_scene, simulate
from ..physics.contact import chain_constants
from ..physics.scene import Scene
from ..physics.simulate import horn_steps

#: Where a benchmark writes its Markdown lines.
Emit = Callable[[str], None]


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
    """Minimum wall time of `repeats` runs after a warm-up run (compilation, caches)."""
    fn()
    return _min_time(fn, repeats)


def _rounds(fns: dict[str, Callable[[], None]], rounds: int) -> dict[str, np.ndarray]:
    """Wall times of each function, timed in turn `rounds` times (after one warm-up each): side by side."""
    for fn in fns.values():
        fn()
    times = {label: np.empty(rounds) for label in fns}
    for r in range(rounds):
        for label, fn in fns.items():
            start = time.perf_counter()
            fn()
            times[label][r] = time.perf_counter() - start
    return times


def _ratio(times: dict[str, np.ndarray], top: str, bottom: str) -> tuple[float, float, float]:
    """(ratio of the minimum times, lowest and highest ratio of one round's times) of `top` over `bottom`."""
    per_round = times[top] / times[bottom]
    return float(times[top].min() / times[bottom].min()), float(per_round.min()), float(per_round.max())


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
            dt,
        )

    times = _rounds({"kernel": run_kernel, "simulate": run_simulate, "plain": run_reference}, rounds)
    per = 1e9 / (steps * n)
    row = {"N": n, "steps": steps, **{f"{k}_ns": float(v.min()) * per for k, v in times.items()}}
    row["kernel_ratio"] = _ratio(times, "kernel", "plain")
    row["simulate_ratio"] = _ratio(times, "simulate", "plain")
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
    emit("result); kernel: `ChainStepper.advance` fed precomputed tip arrays; plain loop: `bench.reference_loop`, the")
    emit(f"same physics as one scalar numba loop over precomputed tip arrays. Timed in turn, {repeats} rounds after a")
    emit("warm-up: minimum times, and in brackets the lowest and highest ratio of a single round.")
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
        sqrt_ns = _best(lambda: _sqrt_loop(x, out, sweeps), repeats) / (sweeps * n) * 1e9  # noqa: B023
        arrays = [np.random.default_rng(1).uniform(0, 1, n) for _ in range(6)]
        traffic_ns = _best(lambda: _traffic_loop(*arrays, sweeps), repeats) / (sweeps * n) * 1e9  # noqa: B023
        bound = max(sqrt_ns, traffic_ns)  # the square root unit and the load/store ports work in parallel
        lines.append(f"| {n} | {row['kernel_ns']:.3f} | {sqrt_ns:.3f} | {traffic_ns:.3f} "
                     f"| {row['kernel_ns'] / bound:.2f} |")  # fmt: skip
    return lines


def _min_time(fn: Callable[[], None], repeats: int) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


#: The goals of issue 16 for the node graph: in one process, run / simulate and run --rerun / run (paper-6, 600 us).
PIPELINE_GOALS = {"run": 1.3, "rerun": 1.2}


def _side_by_side(first: Callable[[], object], second: Callable[[], object], repeats: int) -> dict:
    """Both after a warm-up, then `repeats` rounds timing one and the other in turn [s]: minima and per-round ratios."""
    first(), second()
    a, b, kept = [], [], []
    for _ in range(repeats):
        for times, fn in ((a, first), (b, second)):
            start = time.perf_counter()
            out = fn()
            times.append(time.perf_counter() - start)
        kept.append(out)
    ratios = [y / x for x, y in zip(a, b, strict=True)]
    return {"first_s": min(a), "second_s": min(b), "ratio": min(b) / min(a), "low": min(ratios), "high": max(ratios),
            "best_second": kept[int(np.argmin(b))]}  # fmt: skip


def pipeline(scene_name: str = "paper-6", repeats: int = 3, duration: float | None = None, emit: Emit = print) -> dict:
    """Wall time of `granchain run` (the node graph) against `granchain simulate` for one scene, and of `--rerun`.

    Two measurements, both in this one benchmark run, each after a warm-up, `repeats` rounds
    timing the two in turn: the two commands as a user types them (separate processes:
    imports, start-up, graph set-up and teardown included), and the two paths called in this
    process (the graph's own overhead over the solve). simulate's time includes its summary
    analysis, as the graph's includes its spectrum node. Then the graph with `--rerun FILE.rrd`
    against the same graph without, the same two ways. Prints minimum times, the ratio of the
    minima and the lowest and highest ratio of a single round, against `PIPELINE_GOALS`, and
    where the fastest in-process run spent its time (`RunResult.phases`).
    """
    import subprocess
    import sys

    from ..analysis.summary import summarize
    from ..nodes.graph import run_graph
    from ..physics import simulate

    overrides = {"duration": duration} if duration else {}
    scene = load_scene(scene_name, overrides)
    extra = [f"--set=duration={duration!r}"] if duration else []

    def command(name: str, *options: str) -> Callable[[], None]:
        argv = [sys.executable, "-m", "granchain_ros.cli", name, scene_name, *extra, *options]  # noqa: S603
        return lambda: subprocess.run(argv, check=True, capture_output=True)

    def run_simulate() -> None:
        r = simulate(scene)
        summarize(r.t, r.v, r.horn_v, scene)

    def graph(**options: object) -> Callable[[], object]:
        def run() -> object:
            result = run_graph(scene, **options)
            if result.errors or any(result.gaps.values()):
                raise RuntimeError(f"the graph reported {result.errors or result.gaps}")
            return result

        return run

    with tempfile.TemporaryDirectory() as folder:
        rrd = str(Path(folder) / "bench.rrd")
        rows = {
            "commands (separate processes)": _side_by_side(command("simulate"), command("run"), repeats),
            "in one process": _side_by_side(run_simulate, graph(), repeats),
        }
        cost = {
            "commands (separate processes)": _side_by_side(command("run"), command("run", f"--rerun={rrd}"), repeats),
            "in one process": _side_by_side(graph(), graph(rerun={"rrd": rrd}), repeats),
        }

    def spread(row: dict) -> str:
        return f"{row['ratio']:.2f} ({row['low']:.2f}-{row['high']:.2f})"

    emit(f"{scene.name}, {scene.duration * 1e6:.0f} us simulated; {repeats} rounds after a warm-up, each timing the "
         "two in turn: minimum times, the ratio of the minima and in brackets the lowest and highest ratio of one "
         "round.")  # fmt: skip
    emit("")
    emit("| | simulate [s] | run [s] | run / simulate | goal |")
    emit("|---|---|---|---|---|")
    for label, row in rows.items():
        goal = f"<= {PIPELINE_GOALS['run']}" if label == "in one process" else ""
        emit(f"| {label} | {row['first_s']:.3f} | {row['second_s']:.3f} | {spread(row)} | {goal} |")
    emit("")
    emit("| | run [s] | run --rerun [s] | rerun / run | goal |")
    emit("|---|---|---|---|---|")
    for label, row in cost.items():
        goal = f"<= {PIPELINE_GOALS['rerun']}" if label == "in one process" else ""
        emit(f"| {label} | {row['first_s']:.3f} | {row['second_s']:.3f} | {spread(row)} | {goal} |")
    phases = rows["in one process"]["best_second"].phases
    emit("")
    emit("The fastest in-process run: " + ", ".join(f"{name} {seconds * 1e3:.0f} ms" for name, seconds in
         phases.items()) + " (start: nodes made and taken through their transitions, up to the fire; run: to the "
         "last block and the spectrum; end: draining and teardown).")  # fmt: skip
    for row in (*rows.values(), *cost.values()):
        row.pop("best_second")
    return {"graph": rows, "rerun": cost, "phases": phases}


def _interpolated_cost(points: list[tuple[float, float]], error: float) -> float:
    """Wall time at which a method's (error, time) curve reaches `error` (log-log interpolation); nan if never."""
    pts = sorted(points, key=lambda p: p[1])  # by time
    best = float("nan")
    for (e0, t0), (e1, t1) in zip(pts, pts[1:], strict=False):
        if (e0 - error) * (e1 - error) <= 0 and e0 != e1:
            f = (np.log(error) - np.log(e0)) / (np.log(e1) - np.log(e0))
            t = float(np.exp(np.log(t0) + f * (np.log(t1) - np.log(t0))))
            best = t if not best == best else min(best, t)
    reached = [t for e, t in pts if e <= error]
    if reached and not best == best:
        best = min(reached)
    return best


def convergence_order(measurements: list) -> float:
    """Measured order: -slope of log(error) against log(steps), over the points above the reference's floor."""
    pts = [(m.steps, m.errors.relative_l2) for m in measurements if 1e-9 < m.errors.relative_l2 < 0.3]
    if len(pts) < 2:
        return float("nan")
    steps, errors = np.log([p[0] for p in pts]), np.log([p[1] for p in pts])
    return float(-np.polyfit(steps, errors, 1)[0])


def accuracy(scene_name: str, methods: Sequence[str] | None = None, out_dir: str = ".", repeats: int = 3,
             window: float | None = None, emit: Emit = print, include_numpy: bool = True) -> dict:  # fmt: skip
    """Work-precision of every integrator on one scene, against its reference; table, figure, orders, targets.

    With `include_numpy`, scipy's DOP853, LSODA and RK45 also run on `numpy_rhs` (the comparison
    with a right-hand side a user would write).
    """
    from matplotlib.figure import Figure

    from ..analysis.accuracy import LADDERS, REFERENCE_METHOD, REFERENCE_RTOL, measure, reference_solution
    from ..physics.solver import Solver
    from ..viz.figures import save_figure

    scene = load_scene(scene_name, {"duration": window} if window else None)
    methods = list(methods or LADDERS)
    emit(f"{scene.name}: {scene.duration * 1e6:.0f} us simulated; reference {REFERENCE_METHOD} rtol "
         f"{REFERENCE_RTOL:g}; wall time: minimum of {repeats} after a warm-up.")  # fmt: skip
    emit("")
    reference = reference_solution(scene)
    results: dict[str, list] = {}
    emit("| method | dt / rtol | steps | ms wall / ms simulated | rel L2 | max error [m/s] | lowest line error [Hz] "
         "| period error [us] | energy balance |")  # fmt: skip
    emit("|---|---|---|---|---|---|---|---|---|")
    for method in methods:
        results[method] = []
        for setting in LADDERS[method]:
            m = measure(scene, Solver.at(method, setting, scene.output_interval), reference, repeats=repeats)
            results[method].append(m)
            e = m.errors
            emit(f"| {method} | {setting:.2g} | {m.steps} | {m.cost:.3g} | {e.relative_l2:.2e} | {e.max_error:.2e} "
                 f"| {e.lowest_line:.1f} | {e.impulse_period * 1e6:.3f} | {m.energy_error:.1e} |")  # fmt: skip
    orders = {m: convergence_order(r) for m, r in results.items()}
    curves = {m: [(x.errors.relative_l2, x.wall_time) for x in r] for m, r in results.items()}
    peers = numpy_peers(scene, reference, repeats, emit) if include_numpy else {}
    emit("")
    emit("- measured order (error against steps): " + ", ".join(f"{m} {o:.2f}" for m, o in orders.items()))
    targets = target_lines(curves, peers, emit)
    fig = Figure(figsize=(7, 5), layout="constrained")
    ax = fig.subplots()
    for method, r in results.items():
        ax.loglog([x.wall_time for x in r], [max(x.errors.relative_l2, 1e-12) for x in r], "o-", label=method)
    for method, points in peers.items():
        ax.loglog([t for _, t in points], [max(e, 1e-12) for e, _ in points], "s--", label=f"{method}, numpy rhs")
    ax.set_xlabel("wall time per run [s] (minimum of repeats, after a warm-up)")
    ax.set_ylabel("relative L2 error of the output velocity")
    ax.set_title(f"work-precision, {scene.name}, {scene.duration * 1e6:.0f} us")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize="small")
    path = Path(out_dir) / f"work-precision-{scene.name}.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    save_figure(fig, path)
    emit("")
    emit(f"Figure: {path}")
    return {"results": results, "orders": orders, "targets": targets, "peers": peers, "figure": str(path)}


#: granchain's own methods (the "best granchain method" of a comparison is the cheapest of these).
GRANCHAIN_METHODS = ("verlet", "rk4", "dopri5", "dop853")
#: Speed-up goals at relative L2 1e-4 (issue 16): against scipy's DOP853 on the compiled right-hand side,
#: and against the fastest of scipy's DOP853, LSODA, RK45 on a right-hand side written in numpy.
TARGET_ERROR = 1e-4
COMPILED_RHS_GOAL = 50.0
NUMPY_RHS_GOAL = 150.0
#: scipy methods and tolerances run on `numpy_rhs`.
NUMPY_PEERS = ("DOP853", "LSODA", "RK45")
NUMPY_LADDER = (1e-5, 1e-6, 1e-7, 1e-8)


def _cost_line(curve: list[tuple[float, float]], error: float) -> tuple[float, str]:
    """(wall time [s] at `error`, how it was found): interpolated, or a lower bound when the ladder never gets there."""
    t = _interpolated_cost(curve, error)
    if t == t:
        return t, ""
    best = min(curve)
    return max(
        t for _, t in curve
    ), f" (does not reach it: best {best[0]:.2g} in {best[1] * 1e3:.0f} ms; a lower bound)"


def target_lines(curves: dict[str, list[tuple[float, float]]], peers: dict[str, list[tuple[float, float]]],
                 emit: Emit) -> dict:  # fmt: skip
    """The comparisons at relative L2 1e-4 (and Verlet against dopri5 at 1e-3), as Markdown lines; the ratios."""
    targets: dict = {}
    own = {m: _interpolated_cost(curves[m], TARGET_ERROR) for m in GRANCHAIN_METHODS if m in curves}
    own = {m: t for m, t in own.items() if t == t}
    if not own:
        emit(f"- at relative L2 {TARGET_ERROR:g}: no granchain method of the ladders gets there")
        return targets
    best = min(own, key=own.get)
    t_best = own[best]
    emit(
        f"- at relative L2 {TARGET_ERROR:g}, the cheapest granchain method: {best} {t_best * 1e3:.2f} ms ("
        + ", ".join(f"{m} {t * 1e3:.2f} ms" for m, t in sorted(own.items(), key=lambda x: x[1]))
        + ")"
    )
    if "scipy_dop853" in curves:
        t, note = _cost_line(curves["scipy_dop853"], TARGET_ERROR)
        targets["compiled_rhs"] = t / t_best
        emit(f"- scipy's DOP853 on the compiled right-hand side: {t * 1e3:.1f} ms{note}: "
             f"{'more than ' if note else ''}{t / t_best:.0f}x {best} (goal >= {COMPILED_RHS_GOAL:g}x)")  # fmt: skip
    if peers:
        costs = {m: _cost_line(points, TARGET_ERROR) for m, points in peers.items()}
        fastest = min(costs, key=lambda m: costs[m][0])
        t, note = costs[fastest]
        targets["numpy_rhs"] = t / t_best
        emit(f"- the fastest of scipy's {', '.join(peers)} on the numpy right-hand side: {fastest} {t * 1e3:.0f} ms"
             f"{note}: {'more than ' if note else ''}{t / t_best:.0f}x {best} (goal >= {NUMPY_RHS_GOAL:g}x; "
             + ", ".join(f"{m} {c[0] * 1e3:.0f} ms" for m, c in costs.items()) + ")")  # fmt: skip
    if "dopri5" in curves and "verlet" in curves:
        t_fast = _interpolated_cost(curves["dopri5"], 1e-3)
        t_slow, note = _cost_line(curves["verlet"], 1e-3)
        if t_fast == t_fast:
            targets["verlet_1e-3"] = t_slow / t_fast
            emit(f"- at relative L2 0.001: dopri5 {t_fast * 1e3:.2f} ms, verlet {t_slow * 1e3:.2f} ms{note}, "
                 f"verlet/dopri5 = {'more than ' if note else ''}{t_slow / t_fast:.1f}x")  # fmt: skip
    return targets


def numpy_rhs(scene: Scene) -> Callable[[float, np.ndarray], np.ndarray]:
    """dy/dt of the paper's Eq. 2 for `scene`, written in numpy the way a user would write it (no numba).

    y = [u_1..u_N, v_1..v_N]; the contacts are vectorised; the horn tip is the resonator's closed
    form written out in numpy (complex phasor for the steady part, the damped transient that starts
    the tip at rest, the free ring-down after the burst). Same physics as `physics.model.derivative`
    (tests/physics/test_integrators.py holds the two together).
    """
    c = chain_constants(scene)
    n = scene.spheres
    k, d0, lam, m = c.stiffness, c.static_overlap, c.damping, c.mass
    burst = scene.drive
    amplitude, w, tb = burst.amplitude, burst.angular_frequency, burst.duration
    resonant = scene.has("horn_resonance")
    if resonant:
        wr = 2.0 * np.pi * scene.resonance_frequency
        zeta = 1.0 / (2.0 * scene.q_factor)
        decay, wd = zeta * wr, wr * np.sqrt(1.0 - zeta**2)
        denominator = complex(wr**2 - w**2, 2.0 * zeta * wr * w)
        h = amplitude * abs(denominator) / denominator

    def free(tau: float, x0: float, v0: float) -> tuple[float, float]:
        envelope, cos, sin = np.exp(-decay * tau), np.cos(wd * tau), np.sin(wd * tau)
        b = (v0 + decay * x0) / wd
        return envelope * (x0 * cos + b * sin), envelope * ((wd * b - decay * x0) * cos - (wd * x0 + decay * b) * sin)

    def during(t: float) -> tuple[float, float]:
        steady = h * np.exp(1j * w * t)
        x, v = free(t, -h.imag, -w * h.real)
        return steady.imag + x, w * steady.real + v

    end = during(tb) if resonant else (0.0, 0.0)

    def tip(t: float) -> tuple[float, float]:
        if t < 0.0:
            return 0.0, 0.0
        if not resonant:
            return (amplitude * np.sin(w * t), amplitude * w * np.cos(w * t)) if t < tb else (0.0, 0.0)
        return during(t) if t < tb else free(t - tb, *end)

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        u, v = y[:n], y[n:]
        horn_u, horn_v = tip(t)
        overlap = d0 + np.concatenate(([horn_u], u)) - np.append(u, 0.0)
        closing = np.concatenate(([horn_v], v)) - np.append(v, 0.0)
        force = np.where(overlap > 0.0, k * np.clip(overlap, 0.0, None) ** 1.5 + lam * closing, 0.0)
        return np.concatenate((v, (force[:-1] - force[1:]) / m))

    return rhs


def numpy_peers(scene: Scene, reference, repeats: int, emit: Emit) -> dict[str, list[tuple[float, float]]]:  # noqa: ANN001
    """scipy's DOP853, LSODA and RK45 (`solve_ivp` with t_eval, as a user calls it) on `numpy_rhs`:
    (relative L2 error, wall time [s]) per tolerance, and their table."""
    from scipy.integrate import solve_ivp

    from ..analysis.errors import output_errors
    from ..physics.methods.base import tolerances

    grid = scene.time_grid()
    t_eval = grid.sample_times()
    rhs = numpy_rhs(scene)
    emit("")
    emit("scipy's `solve_ivp` on the right-hand side written in numpy (`bench.numpy_rhs`), the same tolerances; "
         f"minimum of {repeats} (one run when a run takes over a second):")  # fmt: skip
    emit("")
    emit("| method | rtol | evaluations | ms wall / ms simulated | rel L2 |")
    emit("|---|---|---|---|---|")
    curves: dict[str, list[tuple[float, float]]] = {}
    for method in NUMPY_PEERS:
        curves[method] = []
        for rtol in NUMPY_LADDER:
            times = []
            for _ in range(repeats):
                start = time.perf_counter()
                sol = solve_ivp(rhs, (0.0, t_eval[-1]), np.zeros(2 * scene.spheres), method=method, t_eval=t_eval,
                                rtol=rtol, atol=tolerances(scene, rtol))  # fmt: skip
                times.append(time.perf_counter() - start)
                if times[-1] > 1.0:
                    break
            if not sol.success or sol.y.shape[1] != len(t_eval):
                emit(f"| {method} | {rtol:.0e} | {sol.nfev} | failed: {sol.message} | |")
                continue
            error = output_errors(sol.y[-1], reference.output, scene.output_rate).relative_l2
            curves[method].append((error, min(times)))
            emit(f"| {method} | {rtol:.0e} | {sol.nfev} | {min(times) / scene.duration * 1e-3:.3g} | {error:.2e} |")
    return curves


def effects(scene_name: str, repeats: int = 5, emit: Emit = print) -> list[dict]:
    """Cost per step of the Verlet kernel for each effect set: effects not called for cost nothing."""
    from ..physics.model import KERNEL_EFFECTS

    base = load_scene(scene_name)
    steps = 400_000
    hu, hv = horn_steps(base.horn().tip_motion, base.time_grid().dt, 1, steps)
    rows = []
    emit(f"{base.name}, {base.spheres} spheres: ns per step of the Verlet kernel (no output), minimum of {repeats}.")
    emit("")
    emit("| effects | ns per step | x the bare kernel |")
    emit("|---|---|---|")
    # None, each effect alone, the paper's pair, the pair with each effect beyond the paper, and all of them
    # (each set is a kernel of its own to compile: the 2^5 combinations would take minutes to compile).
    paper = ("contact_damping", "precompression")
    sets = list(dict.fromkeys([frozenset(), *(frozenset([e]) for e in KERNEL_EFFECTS), frozenset(paper),
                               *(frozenset([*paper, e]) for e in KERNEL_EFFECTS if e not in paper),
                               frozenset(KERNEL_EFFECTS)]))  # fmt: skip
    for effect_set in sets:
        overrides = {"effects": sorted(effect_set), "damping": None, "precompression": None, "horn.q_factor": None,
                     "output.every": 10_000_000}  # fmt: skip
        if "holder_friction" in effect_set:  # a drag and a friction: both terms priced
            overrides |= {"holder.drag": 0.01, "holder.friction": 1e-4}
        scene = load_scene(scene_name, overrides)

        def run(scene: Scene = scene) -> None:
            stepper = ChainStepper(scene)
            stepper.start(0.0, 0.0)
            stepper.advance(hu, hv)

        ns = _best(run, repeats) / steps * 1e9
        rows.append({"effects": sorted(effect_set), "ns_per_step": ns})
    plain = rows[0]["ns_per_step"]
    for row in rows:
        label = " + ".join(row["effects"]) or "(none)"
        emit(f"| {label} | {row['ns_per_step']:.2f} | {row['ns_per_step'] / plain:.2f} |")
    return rows


#: Batch against one scene at a time per core, and the batch kernel against the plain loop (issue 16's goals).
BATCH_GOAL = 5.0
BATCH_PLAIN_GOAL = 1.3


def sweep_throughput(
    scene_name: str = "paper-6", count: int = 16, duration: float = 200e-6, repeats: int = 3, emit: Emit = print
) -> dict:
    """Scenes per second of a sweep's work (integrate + metrics) one scene at a time (`simulate`) against
    the batch kernel, in one numba call, on one thread and on every thread; then the batch kernel's
    integration alone against the plain loop on the same scenes. All timed in turn in this run."""
    import numba

    from ..analysis.metrics import run_metrics
    from ..physics.batch import simulate_batch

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
            for scene, r in zip(scenes, batches[n_threads], strict=True):
                run_metrics(scene, scene.output_rate, r.horn_v, r.first_v, r.output)

        return run

    def integrate_only() -> None:
        numba.set_num_threads(1)
        simulate_batch(scenes)

    def metrics_only() -> None:
        for scene, r in zip(scenes, batches[1], strict=True):
            run_metrics(scene, scene.output_rate, r.horn_v, r.first_v, r.output)

    loops = []
    for scene in scenes:  # the plain loop's inputs, made outside its timing (as in `throughput`)
        c, grid = chain_constants(scene), scene.time_grid()
        hu, hv = horn_steps(scene.horn().tip_motion, grid.dt, 1, grid.steps)
        loops.append((scene.spheres, hu, hv, c, grid.dt))

    def plain_loop() -> None:
        for n, hu, hv, c, dt in loops:
            z = np.zeros(n)
            reference_loop(z.copy(), z.copy(), z.copy(), np.zeros(n + 1), hu, hv, c.stiffness, c.static_overlap,
                           c.damping, 1.0 / c.mass, dt)  # fmt: skip

    paths = {"one at a time (`simulate` + metrics)": one_at_a_time, "batch kernel + metrics, 1 thread": batch(1),
             f"batch kernel + metrics, {threads} threads": batch(threads)}  # fmt: skip
    times = _rounds(paths, repeats)
    parts = _rounds({"batch": integrate_only, "plain": plain_loop, "metrics": metrics_only}, repeats)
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
        ratio = _ratio(times, base, label)
        rows[label] = count / float(times[label].min())
        emit(f"| {label} | {rows[label]:.1f} | {ratio[0]:.2f} ({ratio[1]:.2f}-{ratio[2]:.2f}) |")
    per = 1e9 / sphere_steps
    ratio = _ratio(parts, "batch", "plain")
    emit("")
    emit(
        f"- the batch kernel's integration alone, 1 thread: {parts['batch'].min() * per:.2f} ns per sphere-step "
        f"(the drive evaluated inside), the plain loop on the same scenes {parts['plain'].min() * per:.2f} "
        f"(tip arrays made beforehand): {ratio[0]:.2f}x ({ratio[1]:.2f}-{ratio[2]:.2f}; goal <= {BATCH_PLAIN_GOAL:g})"
    )
    emit(f"- the metrics alone: {parts['metrics'].min() / count * 1e3:.2f} ms per scene, "
         f"{parts['metrics'].min() / times[base].min() * 100:.0f}% of one at a time (goal for the batch, 1 thread: "
         f">= {BATCH_GOAL:g}x one at a time)")  # fmt: skip
    rows["batch_over_plain"] = ratio
    return rows


#: The calibration's goal on this 2-core machine (issue 14): a 6-sphere, 300 us session, two keys.
CALIBRATE_GOAL = 30.0  # s


def _measured_scene(scene: Scene, velocity: np.ndarray, rate: float) -> Scene:
    """`scene` driven by the tip velocity `velocity` [m/s] sampled at `rate` [Hz] (`Scene.driven_by`)."""
    from ..physics.measured import SampledDrive

    return scene.driven_by(SampledDrive(velocity, rate, source="synthetic.csv"))


def calibrate_benchmark(repeats: int = 1, emit: Emit = print) -> dict:
    """`granchain calibrate`'s work on a synthetic session, and what the measured drive costs in accuracy.

    The session: paper-6 (6 spheres, resonant horn) simulated for 300 us from damping 0.40 N s/m
    and precompression 0.018 N (away from the paper's 0.32 and 0.012), both channels sampled at
    10 MHz with 1 mm/s rms of white noise; the two keys fitted from the paper's values. Then the
    accuracy of the measured drive: the closed-form burst against the same burst sampled at
    10 MHz, without and with 1 mm/s rms noise, as the relative L2 of the output.
    """
    from ..analysis.calibration.data import Data, calibration_scene
    from ..analysis.calibration.fit import calibrate

    rate, duration, noise = 10.0e6, 300e-6, 1.0e-3
    truth = {"damping": 0.40, "precompression": 0.018}
    base = load_scene("paper-6")
    true_scene = base.replaced({**truth, "duration": duration + 5 / rate})
    run = simulate(true_scene)
    k = int(round(true_scene.output_rate / rate))
    rng = np.random.default_rng(14)
    tip = run.horn_v[::k] + noise * rng.standard_normal(len(run.horn_v[::k]))
    out = run.output[::k] + noise * rng.standard_normal(len(run.output[::k]))
    samples = int(round(duration * rate))
    short = base.replaced({"duration": duration})
    scene = calibration_scene(short, rate, samples / rate, _measured_scene(short, tip, rate).sampled_drive)
    data = Data(out[: samples + 1], rate, input=tip[: samples + 1])
    walls, result = [], None
    for _ in range(repeats):
        started = time.perf_counter()
        result = calibrate(scene, list(truth), data)
        walls.append(time.perf_counter() - started)
    one = _min_time(lambda: simulate(result.scene), 3)
    wall = min(walls)
    per = wall / result.evaluations
    emit(f"paper-6, 6 spheres, {duration * 1e6:.0f} us at {rate / 1e6:g} MHz, {noise * 1e3:g} mm/s rms noise on "
         f"both channels, keys {', '.join(truth)} fitted from the paper's values; "
         f"{os.cpu_count()} cores.")  # fmt: skip
    emit("")
    emit("| key | true | fitted | 1 sigma | error / sigma |")
    emit("|---|---|---|---|---|")
    for key in result.keys:
        emit(f"| {key.name} | {truth[key.name]:g} | {key.value:.5g} | {key.sigma:.2g} | "
             f"{(key.value - truth[key.name]) / key.sigma:+.2f} |")  # fmt: skip
    emit("")
    emit("| evaluations | wall time | goal | per evaluation | one `simulate` of the window | ratio |")
    emit("|---|---|---|---|---|---|")
    met = "met" if wall <= CALIBRATE_GOAL else "missed"
    emit(f"| {result.evaluations} | {wall:.1f} s | <= {CALIBRATE_GOAL:.0f} s ({met}) | {per * 1e3:.1f} ms "
         f"| {one * 1e3:.1f} ms | {per / one:.3f} |")  # fmt: skip
    emit("")
    emit(f"Residual rms after the fit {result.residual_after * 1e3:.3f} mm/s against the estimated noise floor "
         f"{result.noise_floor * 1e3:.3f} mm/s ({result.residual_after / result.noise_floor:.2f} x).")  # fmt: skip
    # what the measured drive costs: closed form against sampled, same scene
    reference = simulate(base.replaced({"duration": duration})).output
    t = np.arange(samples + 5) / rate
    closed = base.horn().tip_motion(t)[1]
    rows = []
    noisy = closed + noise * np.random.default_rng(0).standard_normal(len(t))
    for label, velocity in (("sampled at 10 MHz", closed), ("sampled at 10 MHz + 1 mm/s rms noise", noisy)):
        twin = simulate(_measured_scene(base.replaced({"duration": duration}), velocity, rate)).output
        rows.append((label, float(np.linalg.norm(twin - reference) / np.linalg.norm(reference))))
    emit("")
    emit("The measured drive's cost in accuracy (paper-6, 300 us): the output driven by the burst sampled at "
         "10 MHz against the closed-form burst, relative L2.")  # fmt: skip
    emit("")
    emit("| drive | relative L2 of the output |")
    emit("|---|---|")
    for label, l2 in rows:
        emit(f"| {label} | {l2:.2e} |")
    return {"evaluations": result.evaluations, "wall": wall, "per_evaluation": per, "simulate": one,
            "accuracy": dict(rows)}  # fmt: skip

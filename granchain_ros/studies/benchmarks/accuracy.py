"""`granchain bench accuracy`: work-precision of every integrator against the reference, and scipy's peers."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from ...physics import load_scene
from ...physics.contact import chain_constants
from ...physics.scene import Scene
from .common import Emit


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

    from ...analysis.accuracy import LADDERS, REFERENCE_METHOD, REFERENCE_RTOL, measure, reference_solution
    from ...physics.solver import Solver
    from ...viz.figures import save_figure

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

    from ...analysis.errors import output_errors
    from ...physics.methods.base import tolerances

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

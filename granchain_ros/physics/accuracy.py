"""What accuracy costs: reference solutions, measured runs, and choosing a solver for a target error.

The reference for a scene is scipy's DOP853 (an 8th-order method and code independent of
granchain's integrators) at rtol = 1e-13 with the drive-scaled absolute tolerances; it agrees
with granchain's dopri5 at rtol = 1e-13 to 2.5e-8 relative L2 on paper-6 (two codes, one
answer). References are cached on disk, keyed by the scene's physics.
"""

from __future__ import annotations

import hashlib
import os
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..analysis.energy import energy_balance
from ..analysis.errors import Errors, output_errors
from .contact import chain_constants
from .scene import Scene, scene_from_dict
from .simulate import SimulationResult, simulate

REFERENCE_METHOD = "scipy_dop853"
REFERENCE_RTOL = 1e-13

#: The settings each method is measured at (fixed step: dt [s], must divide the output interval;
#: adaptive: rtol).
LADDERS: dict[str, tuple[float, ...]] = {
    "verlet": (10e-9, 5e-9, 2.5e-9, 1e-9, 0.5e-9, 0.25e-9),
    "rk4": (10e-9, 5e-9, 2.5e-9, 1e-9, 0.5e-9),
    "dopri5": (1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11),
    "scipy_dop853": (1e-6, 1e-7, 1e-8, 1e-9, 1e-10),
    "scipy_lsoda": (1e-6, 1e-7, 1e-8, 1e-9),
    "scipy_radau": (1e-5, 1e-6, 1e-7),
}


#: What each method delivers on the paper's chains: the relative L2 error of the output over the
#: first 150 us at a setting, measured by `granchain bench accuracy SCENE --duration 150e-6`
#: (paper-6: verlet 1.5e-4, rk4 1.1e-4, dopri5 3.2e-6, DOP853 1.8e-5, LSODA 3.2e-6, Radau 2.4e-4)
#: and stated here with a margin of about two. The tests hold every method to it.
STATED_ERRORS: dict[tuple[str, float], float] = {
    ("verlet", 1e-9): 3e-4,
    ("rk4", 1e-9): 3e-4,
    ("dopri5", 1e-8): 1e-5,
    ("scipy_dop853", 1e-8): 4e-5,
    ("scipy_lsoda", 1e-8): 1e-5,
    ("scipy_radau", 1e-6): 5e-4,
}


def cache_dir() -> Path:
    """Where references are kept: $GRANCHAIN_CACHE, else ~/.cache/granchain."""
    return Path(os.environ.get("GRANCHAIN_CACHE", Path.home() / ".cache" / "granchain"))


def with_solver(scene: Scene, method: str, setting: float | None = None, output_interval: float | None = None) -> Scene:
    """The scene with another integrator (dt or rtol = `setting`), on the same output grid."""
    raw = dict(scene.raw)
    interval = output_interval or scene.dt * scene.output_every
    solver: dict = {"method": method}
    if method in ("verlet", "rk4"):
        dt = setting or scene.dt
        every = round(interval / dt)
        if abs(every * dt - interval) > 1e-9 * interval:
            raise ValueError(f"dt = {dt:g} s does not divide the output interval {interval:g} s")
        solver["dt"], output = dt, {"every": every}
    else:
        # Adaptive: dt only sets the output grid (dt * every) and the first step.
        solver["dt"], solver["rtol"], output = interval / 10, setting or 1e-6, {"every": 10}
    raw["solver"], raw["output"] = solver, output
    return scene_from_dict(raw)


def physics_key(scene: Scene) -> str:
    """A hash of everything but the solver: scenes with equal keys have the same exact solution."""
    raw = {k: v for k, v in scene.raw.items() if k not in ("solver", "name", "description")}
    raw["output_interval"] = scene.dt * scene.output_every
    return hashlib.sha256(repr(sorted(raw.items())).encode()).hexdigest()[:20]


def reference_solution(scene: Scene, use_cache: bool = True) -> SimulationResult:
    """The scene solved by the reference method (cached on disk)."""
    ref_scene = with_solver(scene, REFERENCE_METHOD, REFERENCE_RTOL)
    path = cache_dir() / f"reference-{physics_key(scene)}.npz"
    if use_cache and path.is_file():
        data = np.load(path)
        return SimulationResult(ref_scene, *(data[k] for k in ("t", "u", "v", "force", "horn_u", "horn_v")))
    result = simulate(ref_scene)
    if use_cache:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(".tmp.npz")
        result.save_npz(tmp)
        tmp.replace(path)
    return result


@dataclass(frozen=True)
class Measurement:
    method: str
    setting: float  # dt [s] or rtol
    steps: int  # integration steps (adaptive: accepted steps) per run
    wall_time: float  # s, minimum over the repeats
    cost: float  # wall ms per simulated ms
    errors: Errors
    energy_error: float  # max |work - energy change - dissipation| / work


def measure(scene: Scene, reference: SimulationResult, repeats: int = 3) -> Measurement:
    """Run `scene` (warm-up, then the minimum of `repeats` when a run is shorter than a second)."""
    result = simulate(scene)
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        result = simulate(scene)
        times.append(time.perf_counter() - start)
        if times[-1] > 1.0:
            break
    wall = min(times)
    errors = output_errors(result.output, reference.output, 1.0 / (result.t[1] - result.t[0]))
    balance = energy_balance(result.t, result.u, result.v, result.horn_u, result.horn_v, chain_constants(scene))
    work = abs(balance.work[-1]) or 1.0
    setting = scene.dt if scene.method in ("verlet", "rk4") else scene.rtol
    return Measurement(
        method=scene.method,
        setting=setting,
        steps=result.steps,
        wall_time=wall,
        cost=wall / scene.duration * 1e-3,
        errors=errors,
        energy_error=float(np.max(np.abs(balance.residual)) / work),
    )


@dataclass(frozen=True)
class Choice:
    scene: Scene
    method: str
    setting: float
    calibration_error: float
    calibration_cost: float  # wall ms per simulated ms in the calibration

    def describe(self) -> str:
        what = f"dt = {self.setting:g} s" if self.method in ("verlet", "rk4") else f"rtol = {self.setting:g}"
        return (f"solver.accuracy: picked {self.method} with {what} (relative L2 {self.calibration_error:.2g} "
                f"in calibration, {self.calibration_cost:.3g} ms wall per simulated ms)")  # fmt: skip


def choose_solver(
    scene: Scene, window: float = 100e-6, candidates: tuple[str, ...] = ("verlet", "rk4", "dopri5")
) -> Choice:
    """The cheapest method and setting whose relative L2 error meets `scene.accuracy`.

    Calibration: the first `window` seconds of the scene against its reference; each
    candidate's ladder is walked from coarse to fine until the error is at most half the
    target (a margin for the longer run), and the cheapest that gets there wins. Long runs
    of a chain that clatters lose accuracy faster than the window shows; the choice says
    what it measured.
    """
    target = scene.accuracy
    if target is None:
        raise ValueError("choose_solver needs a scene with solver.accuracy")
    raw = dict(scene.raw)
    raw["solver"] = {"method": "verlet", "dt": scene.dt}
    base = scene_from_dict(raw)
    short = scene_from_dict({**base.raw, "duration": min(window, base.duration)})
    reference = reference_solution(short)
    best: Measurement | None = None
    for method in candidates:
        for setting in LADDERS[method]:
            try:
                trial = with_solver(short, method, setting)
            except ValueError:
                continue
            m = measure(trial, reference, repeats=1)
            if m.errors.relative_l2 <= 0.5 * target:
                if best is None or m.cost < best.cost:
                    best = m
                break
    if best is None:
        method, setting = "dopri5", LADDERS["dopri5"][-1]
        error, cost = float("nan"), float("nan")
    else:
        method, setting, error, cost = best.method, best.setting, best.errors.relative_l2, best.cost
    chosen = with_solver(base, method, setting)
    return Choice(replace(chosen, accuracy=target), method, setting, error, cost)

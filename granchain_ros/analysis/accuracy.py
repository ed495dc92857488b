"""What accuracy costs: reference solutions, measured runs, and choosing a solver for a target error.

`choose_solver` resolves method "auto" (a scene file's `solver: {accuracy: ...}`) into a
concrete `Solver` once, before anything is simulated: `simulate` itself refuses "auto". It ranks
the candidates by a cost model (`COST_PER_EVALUATION`, the work each method's run counted times a
stated price per pass over the chain), not by a stopwatch, so a scene gets the same choice on
any machine and at any load.

The reference for a scene is scipy's DOP853 (an 8th-order method and code independent of
granchain's integrators) at rtol = 1e-13 with the drive-scaled absolute tolerances; over the
first 150 us of paper-6 it agrees with granchain's dopri5 and dop853 at rtol = 1e-13 to 3.5e-10
and 3.3e-10 relative L2, which agree with each other to 1.1e-10 (two codes, one answer; the rest
is the reference's, which steps across contact changes). References are cached on disk, keyed by
the scene's physics.
"""

from __future__ import annotations

import hashlib
import math
import os
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..base.errors import SceneError, SimulationError
from ..physics.contact import chain_constants
from ..physics.scene import Scene
from ..physics.simulate import SimulationResult, simulate
from ..physics.solver import Solver
from .energy import energy_balance
from .errors import Errors, output_errors

REFERENCE_METHOD = "scipy_dop853"
REFERENCE_RTOL = 1e-13

#: The settings each method is measured at (fixed step: dt [s], must divide the output interval;
#: adaptive: rtol).
LADDERS: dict[str, tuple[float, ...]] = {
    "verlet": (10e-9, 5e-9, 2.5e-9, 1e-9, 0.5e-9, 0.25e-9),
    "rk4": (10e-9, 5e-9, 2.5e-9, 1e-9, 0.5e-9),
    "dopri5": (1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11),
    "dop853": (1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12),
    "scipy_dop853": (1e-6, 1e-7, 1e-8, 1e-9, 1e-10),
    "scipy_lsoda": (1e-6, 1e-7, 1e-8, 1e-9),
    "scipy_radau": (1e-5, 1e-6, 1e-7),
}


#: What each method delivers on the paper's chains: the relative L2 error of the output over the
#: first 150 us at a setting, measured by `granchain bench accuracy SCENE --duration 150e-6`
#: (paper-6: verlet 1.5e-4, rk4 1.1e-4, dopri5 2.7e-6, dop853 2.5e-6, DOP853 2.3e-5, LSODA 2.8e-6,
#: Radau 2.6e-4) and stated here with a margin of about two. (Where a chain clatters, a perturbation
#: at the level of the tolerance, e.g. where a contact change is located, moves the error by a
#: factor of up to 2-3 either way; the margin is for that, not for a trend.) The tests hold every
#: method to it.
STATED_ERRORS: dict[tuple[str, float], float] = {
    ("verlet", 1e-9): 3e-4,
    ("rk4", 1e-9): 3e-4,
    ("dopri5", 1e-8): 1e-5,
    ("dop853", 1e-8): 6e-6,
    ("scipy_dop853", 1e-8): 4e-5,
    ("scipy_lsoda", 1e-8): 1e-5,
    ("scipy_radau", 1e-6): 5e-4,
}


def cache_dir() -> Path:
    """Where references are kept: $GRANCHAIN_CACHE, else ~/.cache/granchain."""
    return Path(os.environ.get("GRANCHAIN_CACHE", Path.home() / ".cache" / "granchain"))


def physics_key(scene: Scene) -> str:
    """A hash of the scene's physics and output grid: scenes with equal keys have the same exact solution.

    The solver, the name and description, and the vibrometer (it never touches the chain) are not part of it.
    """
    effects = sorted(e for e in scene.effects if not e.startswith("vibrometer_"))
    physics = (scene.spheres, scene.radius, scene.sphere_material, scene.horn_material, scene.wall_material,
               scene.drive, effects, scene.precompression, scene.damping, scene.q_factor, scene.resonance_frequency,
               scene.duration, scene.output_interval)  # fmt: skip
    return hashlib.sha256(repr(physics).encode()).hexdigest()[:20]


def reference_solver(scene: Scene) -> Solver:
    """The reference method (REFERENCE_METHOD at REFERENCE_RTOL) on the scene's output grid."""
    return Solver.at(REFERENCE_METHOD, REFERENCE_RTOL, scene.output_interval)


def reference_solution(scene: Scene, use_cache: bool = True) -> SimulationResult:
    """The scene solved by the reference method (cached on disk)."""
    solver = reference_solver(scene)
    path = cache_dir() / f"reference-{physics_key(scene)}.npz"
    if use_cache and path.is_file():
        data = np.load(path)
        return SimulationResult(scene, solver, *(data[k] for k in ("t", "u", "v", "force", "horn_u", "horn_v")))
    result = simulate(scene, solver)
    if use_cache:
        path.parent.mkdir(parents=True, exist_ok=True)
        # Processes filling the cache at once each write a temporary of their own (no lock: the same reference,
        # last rename wins); one killed mid-write leaves a temporary the next writer removes.
        result.save_npz(path, lock=False)
    return result


#: The cost model `choose_solver` ranks by: wall time [ns] of one pass over the chain's forces (a right-hand side
#: evaluation; Verlet's fused step) as a + b N for N spheres, fitted to runs of paper-6 with 3, 6, 12 and 24 spheres
#: (100 us; Verlet and RK4 at 1 ns, dopri5 and dop853 at rtol 1e-8; minimum of 3) on the 2-core development machine,
#: 2026-12-18, under load (docs/accuracy.md, "How auto chooses"). scipy's methods are not candidates.
COST_PER_EVALUATION: dict[str, tuple[float, float]] = {
    "verlet": (35.0, 1.2),
    "rk4": (150.0, 2.6),
    "dopri5": (128.0, 62.0),  # its per-step work (error norm, contact events on the dense output) grows with N
    "dop853": (123.0, 44.0),
}


def modelled_cost(method: str, spheres: int, evaluations: int, duration: float) -> float:
    """Wall ms per simulated ms the cost model gives a run of `evaluations` passes over `spheres` spheres."""
    a, b = COST_PER_EVALUATION[method]
    return evaluations * (a + b * spheres) * 1e-9 / duration


@dataclass(frozen=True)
class Measurement:
    method: str
    setting: float  # dt [s] or rtol
    steps: int  # integration steps (adaptive: accepted steps) per run
    wall_time: float  # s, minimum over the repeats
    cost: float  # wall ms per simulated ms
    errors: Errors
    energy_error: float  # max |work - energy change - dissipation| / work


def measure(scene: Scene, solver: Solver, reference: SimulationResult, repeats: int = 3) -> Measurement:
    """Run `scene` with `solver` (warm-up, then the minimum of `repeats` when a run is shorter than a second)."""
    result = simulate(scene, solver)
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        result = simulate(scene, solver)
        times.append(time.perf_counter() - start)
        if times[-1] > 1.0:
            break
    wall = min(times)
    errors = output_errors(result.output, reference.output, 1.0 / (result.t[1] - result.t[0]))
    balance = energy_balance(result.t, result.u, result.v, result.horn_u, result.horn_v, chain_constants(scene))
    work = abs(balance.work[-1]) or 1.0
    return Measurement(
        method=solver.method,
        setting=solver.setting,
        steps=result.steps,
        wall_time=wall,
        cost=wall / scene.duration * 1e-3,
        errors=errors,
        energy_error=float(np.max(np.abs(balance.residual)) / work),
    )


@dataclass(frozen=True)
class Trial:
    """One candidate of `choose_solver`: its error in the calibration window and its modelled cost."""

    method: str
    setting: float
    error: float  # relative L2 of the output against the reference
    evaluations: int
    cost: float  # modelled wall ms per simulated ms (`modelled_cost`)

    def describe(self) -> str:
        what = f"dt = {self.setting:g} s" if self.method in ("verlet", "rk4") else f"rtol = {self.setting:g}"
        return f"{self.method} with {what}"


@dataclass(frozen=True)
class Choice:
    solver: Solver
    method: str
    setting: float
    calibration_error: float
    calibration_cost: float  # modelled wall ms per simulated ms in the calibration (`modelled_cost`)
    accuracy: float = float("nan")  # the target relative L2
    runner_up: Trial | None = None  # the cheapest other method that met the target

    def describe(self) -> str:
        what = f"dt = {self.setting:g} s" if self.method in ("verlet", "rk4") else f"rtol = {self.setting:g}"
        if math.isnan(self.calibration_error):
            return (f"solver.accuracy: no candidate met relative L2 {self.accuracy:g} in calibration; picked the "
                    f"finest, {self.method} with {what}")  # fmt: skip
        line = (f"solver.accuracy: picked {self.method} with {what}: relative L2 {self.calibration_error:.2g} in "
                f"calibration (target {self.accuracy:g}, with a margin of 2), the lowest modelled cost, "
                f"{self.calibration_cost:.3g} ms wall per simulated ms")  # fmt: skip
        if self.runner_up is not None:
            line += f" (next: {self.runner_up.describe()}, {self.runner_up.cost:.3g} ms)"
        return line


def calibration_window(scene: Scene, window: float = 100e-6) -> Scene:
    """The part of `scene` a solver is chosen on: its first `window` seconds."""
    return scene.replaced({"duration": min(window, scene.duration)}) if window < scene.duration else scene


def choose_solver(
    scene: Scene,
    accuracy: float,
    window: float = 100e-6,
    candidates: tuple[str, ...] = ("verlet", "rk4", "dopri5"),
) -> Choice:
    """The method and setting of lowest modelled cost whose relative L2 error of the output meets `accuracy`.

    Calibration: the first `window` seconds of the scene against its reference; each
    candidate's ladder is walked from coarse to fine until the error is at most half the
    target (a margin for the longer run); the one that gets there at the lowest cost of the
    model (`modelled_cost` of the passes over the chain its run counted) wins. Errors and
    counts are the same on any machine, so the choice is too. Long runs of a chain that
    clatters lose accuracy faster than the window shows; the choice says what it measured.
    Scenes with the same `physics_key` of their window get the same choice.
    """
    short = calibration_window(scene, window)
    reference = reference_solution(short)
    met: list[Trial] = []
    for method in candidates:
        for setting in LADDERS[method]:
            try:
                result = simulate(short, Solver.at(method, setting, scene.output_interval))
            except (ValueError, SceneError, SimulationError):  # a step that does not fit the grid, or is unstable
                continue
            error = output_errors(result.output, reference.output, 1.0 / short.output_interval).relative_l2
            if error <= 0.5 * accuracy:
                cost = modelled_cost(method, short.spheres, result.evaluations, short.duration)
                met.append(Trial(method, setting, error, result.evaluations, cost))
                break
    met.sort(key=lambda trial: (trial.cost, candidates.index(trial.method)))
    if not met:
        method, setting = "dopri5", LADDERS["dopri5"][-1]
        solver = replace(Solver.at(method, setting, scene.output_interval), accuracy=accuracy)
        return Choice(solver, method, setting, float("nan"), float("nan"), accuracy)
    best = met[0]
    solver = replace(Solver.at(best.method, best.setting, scene.output_interval), accuracy=accuracy)
    return Choice(solver, best.method, best.setting, best.error, best.cost, accuracy, met[1] if len(met) > 1 else None)

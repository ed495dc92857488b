"""`simulate(scene, solver)`: the solve. One driver loop for every method in the registry.

The driver advances the method's `Integration` (the registry, physics.methods, names its class) a piece
at a time (Verlet: one block of `BLOCK_STEPS` steps; the others: a number of output samples sized to
take about a quarter of a second), so every method reports progress the same way, every method answers Ctrl-C within
a piece (keeping what was computed), and every method returns the same `SimulationResult`.
Every method evaluates the drive's closed form inside its compiled kernel; the tip-motion
blocks (`tip_motion_block`, `feed_tip_block`) remain for a chain fed samples: the horn node's
stream, or a measured drive.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterator

import numpy as np

from ..base.errors import SceneError, SimulationError
from .methods import METHODS
from .methods.base import Block, Integration
from .methods.verlet import BLOCK_STEPS, ChainStepper, VerletIntegration
from .scene import Scene
from .solver import Solver
from .stability import check_step, hertz_flags

#: Wall time [s] the driver aims each piece of an adaptive or RK4 run at (Ctrl-C is acted on between pieces).
PIECE_SECONDS = 0.25


@dataclass
class SimulationResult:
    """Decimated output of a run, SI units: t [s], u and v [m, m/s] of shape (T, N),
    force [N] of shape (T, N+1) (horn contact first), horn_u [m], horn_v [m/s]."""

    scene: Scene
    solver: Solver
    t: np.ndarray
    u: np.ndarray
    v: np.ndarray
    force: np.ndarray
    horn_u: np.ndarray
    horn_v: np.ndarray
    interrupted: bool = False  # True when the run was stopped (Ctrl-C) before `scene.duration`
    warnings: list[str] = field(default_factory=list)  # near the step limit, beyond Hertz theory, ...
    error: str | None = None  # why the run stopped early (the arrays hold what came before)
    steps: int = 0  # integration steps taken (adaptive methods: accepted steps; scipy's: evaluations)
    evaluations: int = 0  # passes over the chain's forces (right-hand side evaluations; Verlet: one per step)

    @property
    def output(self) -> np.ndarray:
        """Velocity of the last sphere [m/s]: the vibrometer's output channel."""
        return self.v[:, -1]

    def save_npz(self, path: str | Path, lock: bool = True) -> None:
        """Write t, u, v, force, horn_u, horn_v (SI units) and the scene YAML (with its solver) to an .npz file.

        Atomically, under the output's lock (`granchain_ros.base.outputs`; `lock=False` for a cache that several
        processes may fill with the same content): `path` is complete or untouched, and is exactly the name
        given (no ".npz" is added).
        """
        from ..base.outputs import atomic_output

        with atomic_output(path, lock=lock) as f:
            np.savez(
                f,
                t=self.t,
                u=self.u,
                v=self.v,
                force=self.force,
                horn_u=self.horn_u,
                horn_v=self.horn_v,
                scene=np.array(self.scene.to_yaml(self.solver)),
            )


TipMotion = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]


def horn_steps(tip_motion: TipMotion, dt: float, first: int, count: int) -> tuple[np.ndarray, np.ndarray]:
    """Tip displacement and velocity at integration steps first .. first+count-1."""
    return tip_motion(dt * np.arange(first, first + count, dtype=np.float64))


def tip_motion_block(
    tip_motion: TipMotion, dt: float, index: int, block_steps: int = BLOCK_STEPS
) -> tuple[int, np.ndarray, np.ndarray]:
    """Block `index` of the tip-motion stream: (first step, displacement, velocity).

    Block 0 holds steps 0 .. B (the t = 0 sample the stepper starts from, then B steps),
    block k > 0 holds steps kB+1 .. (k+1)B. `simulate` and the horn node both cut the
    stream this way, so the chain sees bit-identical tip samples on either path.
    """
    if index == 0:
        u0, v0 = horn_steps(tip_motion, dt, 0, 1)
        u, v = horn_steps(tip_motion, dt, 1, block_steps)
        return 0, np.concatenate([u0, u]), np.concatenate([v0, v])
    first = index * block_steps + 1
    u, v = horn_steps(tip_motion, dt, first, block_steps)
    return first, u, v


def feed_tip_block(stepper: ChainStepper, first_step: int, u: np.ndarray, v: np.ndarray) -> Block | None:
    """Advance `stepper` with one tip-motion block, up to the scene's duration; None when nothing was left to do."""
    total = stepper.grid.steps
    pieces = []
    if first_step == 0:
        pieces.append(stepper.start(u[0], v[0]))
        u, v, first_step = u[1:], v[1:], 1
    if first_step != stepper.step + 1:
        raise ValueError(f"tip motion starts at step {first_step}, the chain is at step {stepper.step}")
    count = max(0, min(len(u), total - stepper.step))
    if count:
        pieces.append(stepper.advance(u[:count], v[:count]))
    return Block.concatenate(pieces, stepper.scene.spheres) if pieces else None


def iter_blocks(
    scene: Scene, block_steps: int = BLOCK_STEPS, stepper: ChainStepper | None = None, solver: Solver | None = None
) -> Iterator[Block]:
    """Yield the Verlet run's decimated output block by block; the first block starts with the t = 0 sample."""
    solver = solver or (stepper.scene.default_solver if stepper is not None else scene.default_solver)
    run = VerletIntegration(scene, solver, scene.time_grid(solver), block_steps=block_steps, stepper=stepper,
                            whole_run=False)  # fmt: skip
    while not run.finished:
        block = run.advance()
        if len(block):
            yield block


def simulate(
    scene: Scene,
    solver: Solver | None = None,
    progress: Callable[[float], None] | None = None,
    keep_partial: bool = False,
) -> SimulationResult:
    """Integrate a scene over its duration with `solver` (default: the scene file's) and return the output.

    A step beyond the method's stability limit is refused (SceneError); warnings (near the
    limit, overlaps beyond Hertz theory) come back in `warnings`. With `keep_partial`,
    Ctrl-C or a non-finite state ends the run and returns what was computed so far,
    flagged `interrupted` or with `error` set, instead of losing it. Method "auto" must be
    resolved first (`analysis.accuracy.choose_solver`).
    """
    solver = solver or scene.default_solver
    if solver.method not in METHODS:
        raise SceneError(
            "solver.method", solver.method, "must be resolved to a method first (analysis.accuracy.choose_solver)"
        )
    grid = scene.time_grid(solver)
    if scene.measured is not None and solver.method != "verlet":
        raise SceneError("solver.method", solver.method, "a measured drive (horn.drive.measured) is integrated with "
                         "verlet, which takes the tip at its steps; use solver {method: verlet}")  # fmt: skip
    warnings = check_step(scene, solver)
    run = METHODS[solver.method].integration(scene, solver, grid)
    blocks: list[Block] = []
    interrupted, error = False, None
    piece = 1024  # output samples per piece of a non-Verlet run, resized to about PIECE_SECONDS
    try:
        while not run.finished:
            started = time.perf_counter()
            blocks.append(run.advance(piece))
            elapsed = time.perf_counter() - started
            piece = int(min(max(piece * PIECE_SECONDS / max(elapsed, 1e-4), piece // 4, 16), 8 * piece, 1 << 22))
            if progress is not None:
                progress(run.fraction)
    except KeyboardInterrupt:
        if not keep_partial:
            raise
        interrupted = True
    except SimulationError as exc:
        if exc.partial is not None:
            blocks.append(exc.partial)
        if not keep_partial:
            raise SimulationError(str(exc), partial=_result(scene, solver, blocks, run, warnings)) from None
        error = str(exc)
    result = _result(scene, solver, blocks, run, warnings)
    result.interrupted, result.error = interrupted, error
    return result


def _result(
    scene: Scene, solver: Solver, blocks: list[Block], run: Integration, warnings: list[str]
) -> SimulationResult:
    out = run.output(blocks)
    flags = warnings + hertz_flags(scene, out.u, out.horn_u)
    return SimulationResult(scene, solver, out.t, out.u, out.v, out.force, out.horn_u, out.horn_v, warnings=flags,
                            steps=run.steps, evaluations=run.evaluations)  # fmt: skip

"""`simulate(scene)`: the solve. Runs the horn and the chain stepper block by block."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterator

import numpy as np

from ..errors import SimulationError
from ..instruments.horn import horn_for_scene
from .scene import Scene
from .stepper import Block, ChainStepper

#: Integration steps handed to the kernel at a time (bounded memory, progress, streaming).
BLOCK_STEPS = 65536


@dataclass
class SimulationResult:
    """Decimated output of a run, SI units: t [s], u and v [m, m/s] of shape (T, N),
    force [N] of shape (T, N+1) (horn contact first), horn_u [m], horn_v [m/s]."""

    scene: Scene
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

    @property
    def output(self) -> np.ndarray:
        """Velocity of the last sphere [m/s]: the vibrometer's output channel."""
        return self.v[:, -1]

    def save_npz(self, path: str | Path) -> None:
        """Write t, u, v, force, horn_u, horn_v (SI units) and the scene YAML to an .npz file."""
        np.savez(
            path,
            t=self.t,
            u=self.u,
            v=self.v,
            force=self.force,
            horn_u=self.horn_u,
            horn_v=self.horn_v,
            scene=np.array(self.scene.to_yaml()),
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
    total = stepper.scene.steps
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


def iter_blocks(scene: Scene, block_steps: int = BLOCK_STEPS, stepper: ChainStepper | None = None) -> Iterator[Block]:
    """Yield the decimated output block by block; the first block starts with the t = 0 sample."""
    tip_motion = horn_for_scene(scene).tip_motion
    stepper = stepper or ChainStepper(scene)
    index = 0
    while not stepper.started or stepper.step < scene.steps:
        first, u, v = tip_motion_block(tip_motion, scene.dt, index, block_steps)
        block = feed_tip_block(stepper, first, u, v)
        index += 1
        if block is not None:
            yield block


def simulate(
    scene: Scene,
    progress: Callable[[float], None] | None = None,
    keep_partial: bool = False,
) -> SimulationResult:
    """Integrate a scene over its duration and return the decimated output.

    A step beyond the method's stability limit is refused (SceneError); warnings (near the
    limit, overlaps beyond Hertz theory) come back in `warnings`. With `keep_partial`,
    Ctrl-C or a non-finite state ends the run and returns what was computed so far,
    flagged `interrupted` or with `error` set, instead of losing it.
    """
    from .stability import check_step, hertz_flags

    if scene.method == "auto":
        from .accuracy import choose_solver

        scene = choose_solver(scene).scene
    warnings = check_step(scene)
    if scene.method != "verlet":
        result = _simulate_general(scene, keep_partial)
        result.warnings = warnings + hertz_flags(scene, result.u, result.horn_u)
        return result
    blocks = []
    total = scene.steps
    interrupted = False
    error = None
    stepper = ChainStepper(scene)
    try:
        for block in iter_blocks(scene, stepper=stepper):
            blocks.append(block)
            if progress is not None:
                last = block.first_step + (len(block) - 1) * scene.output_every if len(block) else 0
                progress(min(1.0, last / total))
    except KeyboardInterrupt:
        if not keep_partial:
            raise
        interrupted = True
    except SimulationError as exc:
        if not keep_partial:
            raise
        error = str(exc)
        if exc.partial is not None:
            blocks.append(exc.partial)
    out = Block.concatenate(blocks, scene.spheres)
    warnings += hertz_flags(scene, out.u, out.horn_u)
    return SimulationResult(
        scene, out.t, out.u, out.v, out.force, out.horn_u, out.horn_v, interrupted, warnings, error, stepper.step
    )


def _simulate_general(scene: Scene, keep_partial: bool = False) -> SimulationResult:
    """simulate() for the methods other than Verlet (they need the tip at any time, not in blocks)."""
    from .integrators import forces_on_grid, integrate

    t, y, stats = integrate(scene)
    n = scene.spheres
    error = None
    finite = np.isfinite(y).all(axis=1)
    if not finite.all():
        bad = int(np.flatnonzero(~finite)[0])
        row = y[bad]
        sphere = int(np.flatnonzero(~(np.isfinite(row[:n]) & np.isfinite(row[n:])))[0]) + 1
        error = (f"{scene.method} gave a non-finite state at output sample {bad} (t = {t[bad]:.9g} s), "
                 f"first at sphere {sphere}; the output before it is kept")  # fmt: skip
        t, y = t[:bad], y[:bad]
    horn_u, horn_v = horn_for_scene(scene).tip_motion(t)
    u, v = y[:, :n].copy(), y[:, n:].copy()
    result = SimulationResult(scene, t, u, v, forces_on_grid(scene, u, v, horn_u, horn_v), horn_u, horn_v)
    result.steps = stats.steps
    if error is not None:
        if not keep_partial:
            raise SimulationError(error, partial=result)
        result.error = error
    return result

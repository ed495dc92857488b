"""`simulate(scene)`: the solve. Runs the horn and the chain stepper block by block."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterator

import numpy as np

from ..instruments.horn import Horn, horn_for_scene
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

    @property
    def output(self) -> np.ndarray:
        """Velocity of the last sphere [m/s]: the vibrometer's output channel."""
        return self.v[:, -1]

    def save_npz(self, path: str | Path) -> None:
        """Write t, u, v, force, horn_u, horn_v (SI units) and the scene YAML to an .npz file."""
        np.savez(
            path, t=self.t, u=self.u, v=self.v, force=self.force, horn_u=self.horn_u, horn_v=self.horn_v,
            scene=np.array(self.scene.to_yaml()),
        )  # fmt: skip


def horn_steps(horn: Horn, dt: float, first: int, count: int) -> tuple[np.ndarray, np.ndarray]:
    """Tip displacement and velocity at integration steps first .. first+count-1."""
    return horn.tip_motion(dt * np.arange(first, first + count, dtype=np.float64))


def iter_blocks(scene: Scene, block_steps: int = BLOCK_STEPS, stepper: ChainStepper | None = None) -> Iterator[Block]:
    """Yield the decimated output block by block; the first block starts with the t = 0 sample."""
    horn = horn_for_scene(scene)
    stepper = stepper or ChainStepper(scene)
    u0, v0 = horn_steps(horn, scene.dt, 0, 1)
    pending = [stepper.start(u0[0], v0[0])]
    total = scene.steps
    while stepper.step < total:
        count = min(block_steps, total - stepper.step)
        hu, hv = horn_steps(horn, scene.dt, stepper.step + 1, count)
        pending.append(stepper.advance(hu, hv))
        yield Block.concatenate(pending, scene.spheres)
        pending = []


def simulate(
    scene: Scene,
    progress: Callable[[float], None] | None = None,
    keep_partial_on_interrupt: bool = False,
) -> SimulationResult:
    """Integrate a scene over its duration and return the decimated output.

    With `keep_partial_on_interrupt`, Ctrl-C ends the run and returns what was computed
    so far, flagged `interrupted`, instead of losing it.
    """
    blocks = []
    total = scene.steps
    interrupted = False
    try:
        for block in iter_blocks(scene):
            blocks.append(block)
            if progress is not None:
                last = block.first_step + (len(block) - 1) * scene.output_every if len(block) else 0
                progress(min(1.0, last / total))
    except KeyboardInterrupt:
        if not keep_partial_on_interrupt:
            raise
        interrupted = True
    out = Block.concatenate(blocks, scene.spheres)
    return SimulationResult(scene, out.t, out.u, out.v, out.force, out.horn_u, out.horn_v, interrupted)

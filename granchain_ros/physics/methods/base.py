"""What every method shares: the `Integration` contract `simulate`'s driver loop advances, the output `Block`,
and, for the methods that see the tip in closed form at any time (`GeneralIntegration`), the run's output
arrays, the non-finite check and the tip and contact forces on the output grid.

A method is one module of this package with one `Integration` subclass, named in the registry
(`methods.METHODS`); see docs/methods.md.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from ...base.errors import SimulationError
from ..contact import chain_constants
from ..drive import drive_steps
from ..model import EffectSet, sampled_forces
from ..scene import Scene
from ..solver import Solver, TimeGrid

#: A plastic contact's turn from loading to unloading (its closing speed through zero) is bisected to 2^-32 of a step.
BISECTIONS = 32


@dataclass
class Block:
    """Decimated output of a stretch of steps. Arrays are in SI units."""

    t: np.ndarray  # s, (T,)
    u: np.ndarray  # m, (T, N) sphere displacements from the (precompressed) rest position
    v: np.ndarray  # m/s, (T, N)
    force: np.ndarray  # N, (T, N+1) contact forces, horn contact first, wall contact last
    horn_u: np.ndarray  # m, (T,) tip displacement
    horn_v: np.ndarray  # m/s, (T,) tip velocity
    first_step: int  # integration step of the first sample

    def __len__(self) -> int:
        return len(self.t)

    @staticmethod
    def concatenate(blocks: list[Block], spheres: int) -> Block:
        if not blocks:
            empty = np.zeros((0, spheres))
            return Block(np.zeros(0), empty, empty.copy(), np.zeros((0, spheres + 1)), np.zeros(0), np.zeros(0), 0)
        return Block(
            t=np.concatenate([b.t for b in blocks]),
            u=np.concatenate([b.u for b in blocks]),
            v=np.concatenate([b.v for b in blocks]),
            force=np.concatenate([b.force for b in blocks]),
            horn_u=np.concatenate([b.horn_u for b in blocks]),
            horn_v=np.concatenate([b.horn_v for b in blocks]),
            first_step=blocks[0].first_step,
        )


class Integration:
    """One method's run of one scene, advanced piece by piece by `simulate`'s driver loop.

    `advance(samples)` integrates on and returns the next output samples as a `Block` (a
    method may return fewer or more than asked: Verlet goes one block of steps at a time);
    `samples_done`, `steps` and `finished` say where the run stands; `output(blocks)` is the
    whole run's output from the blocks it returned.
    """

    #: Passes over the chain's forces per step (a right-hand side evaluation, or Verlet's fused force pass).
    EVALUATIONS_PER_STEP = 1

    def __init__(self, scene: Scene, solver: Solver, grid: TimeGrid) -> None:
        self.scene, self.solver, self.grid = scene, solver, grid
        self.samples_done = 0
        self.steps = 0  # integration steps (adaptive methods: accepted steps; scipy's: evaluations)

    @property
    def evaluations(self) -> int:
        """Passes over the chain's forces so far: the work measure `analysis.accuracy`'s cost model counts."""
        return self.steps * self.EVALUATIONS_PER_STEP

    @property
    def finished(self) -> bool:
        return self.samples_done >= self.grid.samples

    @property
    def fraction(self) -> float:
        """Share of the run done, 0..1."""
        return min(1.0, self.samples_done / self.grid.samples)

    def advance(self, samples: int) -> Block:
        raise NotImplementedError

    def output(self, blocks: list[Block]) -> Block:
        """The run's output so far, from the blocks `advance` returned."""
        return Block.concatenate(blocks, self.scene.spheres)


class GeneralIntegration(Integration):
    """The methods that see the tip in closed form at any time and write states y = [u, v] on the grid.

    The run's output arrays (every output sample) are allocated once; `states` fills rows of
    `y_out` (whose two halves are the output's u and v), `finish_block` the tip and forces of those
    rows; the blocks are views of them.
    """

    def __init__(
        self, scene: Scene, solver: Solver, grid: TimeGrid, initial_velocity: np.ndarray | None = None
    ) -> None:
        super().__init__(scene, solver, grid)
        self.effects = EffectSet.of(scene)
        self.horn = scene.horn()
        self.schedule = scene.drive_schedule()
        constants = chain_constants(scene)
        self.chain = constants.arrays()  # its plastic history is the integration's, moved at accepted steps
        self.output_chain = constants.arrays()  # the history as the output samples see it (`_grid_outputs`)
        n, samples = scene.spheres, grid.samples
        self.y = np.zeros(2 * n)  # from rest, or with the spheres' velocities [m/s] given (as ChainStepper takes them)
        if initial_velocity is not None:
            self.y[n:] = initial_velocity
        self.y_out = np.empty((samples, 2 * n))  # `states` sets the rows a method could not reach to NaN
        self.t_out = np.arange(samples) * grid.output_interval
        self.u_out, self.v_out = self.y_out[:, :n], self.y_out[:, n:]  # the output's u and v are views of y
        self.force_out = np.empty((samples, n + 1))
        self.horn_u_out, self.horn_v_out = np.empty(samples), np.empty(samples)
        self.stopped = False  # a non-finite state ended the run

    @property
    def finished(self) -> bool:
        return self.stopped or self.samples_done >= self.grid.samples

    def advance(self, samples: int) -> Block:
        first = self.samples_done
        count = max(0, min(samples, self.grid.samples - first))
        return self.finish_block(first, self.states(first, count))

    def states(self, first: int, count: int) -> np.ndarray:
        """y (count x 2N) at output samples first .. first+count-1 (rows of `y_out`); unreached rows stay NaN."""
        raise NotImplementedError

    def finish_block(self, first: int, y: np.ndarray) -> Block:
        """The output block of states `y` from sample `first` on; a non-finite state ends the run there."""
        n = self.scene.spheres
        bad = _first_non_finite_row(y)
        good = len(y) if bad < 0 else bad
        rows = slice(first, first + good)
        if good and not np.shares_memory(y, self.y_out):  # states made elsewhere (never by the methods here)
            self.y_out[rows] = y[:good]
        _grid_outputs(self.effects, self.y_out[rows], first, self.grid.output_interval, self.schedule,
                      self.output_chain, self.force_out[rows], self.horn_u_out[rows],
                      self.horn_v_out[rows])  # fmt: skip
        block = self._view(first, first + good)
        self.samples_done += good
        if bad >= 0:
            row = y[bad]
            sphere = int(np.flatnonzero(~(np.isfinite(row[:n]) & np.isfinite(row[n:])))[0]) + 1
            self.stopped = True  # nothing more to do
            raise SimulationError(
                f"{self.solver.method} gave a non-finite state at output sample {first + bad} "
                f"(t = {self.t_out[first + bad]:.9g} s), first at sphere {sphere}; the output before it is kept",
                partial=block,
            )
        return block

    def _view(self, start: int, stop: int) -> Block:
        rows = slice(start, stop)
        return Block(self.t_out[rows], self.u_out[rows], self.v_out[rows], self.force_out[rows],
                     self.horn_u_out[rows], self.horn_v_out[rows], start * self.grid.every)  # fmt: skip

    def output(self, blocks: list[Block]) -> Block:
        """The samples written so far, as they lie in the run's arrays (no copy)."""
        return self._view(0, min(self.samples_done, self.grid.samples))


@njit(cache=True, nogil=True, error_model="numpy")
def _first_non_finite_row(y):  # noqa: ANN001, ANN202
    """Index of the first row of y holding a NaN or an infinity, -1 if none."""
    for s in range(y.shape[0]):
        for i in range(y.shape[1]):
            if not np.isfinite(y[s, i]):
                return s
    return -1


def _grid_outputs(effects, y, first, h_out, schedule, chain, force, horn_u, horn_v):  # noqa: ANN001, ANN202
    """For states y (T x 2N) at output samples first.. (t_k = k h_out): the tip and the contact forces.

    The contact forces are `model.sampled_forces`' (the one contact law), with the plastic
    history of `chain` moved from sample to sample (a plastic run's forces need fine output to resolve
    the peaks; the integration itself moves its own history at every accepted step).
    """
    n = force.shape[1] - 1
    drive_steps(schedule, h_out, first, y.shape[0], horn_u, horn_v)  # = drive_at(k h_out), in one call
    sampled_forces(effects.code, y[:, :n], y[:, n:], horn_u, horn_v, chain, force)


def tolerances(scene: Scene, rtol: float) -> np.ndarray:
    """Absolute tolerances per component from the drive's scales: A for u, A w for v."""
    a = max(scene.drive.amplitude, 1e-9)
    n = scene.spheres
    return np.concatenate([np.full(n, rtol * a), np.full(n, rtol * a * scene.drive.angular_frequency)])

"""The chain stepper: state of the chain advanced block by block (used by `simulate` and the chain node)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..base.errors import SceneError, SimulationError
from .contact import MAX_OVERLAP, ChainConstants, chain_constants
from .drive import Horn, HornDrive, as_schedule, schedule_motion
from .kernels import (
    ChainState,
    Samples,
    accelerations,
    contact_forces,
    kernel_effects,
    verlet_drive_kernel,
    verlet_kernel,
)
from .scene import Scene
from .solver import Solver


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


class ChainStepper:
    """Integrates the chain with velocity Verlet, fed with the horn tip motion step by step.

    Two ways to give it the tip. Sampled: `start(u0, v0)` takes the tip motion at step 0 and
    returns the first output sample; `advance(horn_u, horn_v)` takes the tip motion at the
    next len(horn_u) steps and returns the decimated output of those steps. Described:
    `advance_drive(drive, steps)` evaluates the drive's closed form inside the kernel (the
    same numbers the sampled path gets from `drive.tip_motion` at those steps). Memory does
    not grow with run length. `solver` (default: the scene file's) must be a verlet solver;
    its dt is the step.
    """

    def __init__(
        self,
        scene: Scene,
        initial_displacement: np.ndarray | None = None,
        initial_velocity: np.ndarray | None = None,
        solver: Solver | None = None,
    ) -> None:
        solver = solver or scene.default_solver
        if solver.method != "verlet":
            raise SceneError("solver.method", solver.method, "the chain stepper steps with verlet")
        self.scene = scene
        self.grid = scene.time_grid(solver)
        self.constants: ChainConstants = chain_constants(scene)
        n = scene.spheres
        self.u = np.zeros(n) if initial_displacement is None else np.array(initial_displacement, dtype=float)
        self.v = np.zeros(n) if initial_velocity is None else np.array(initial_velocity, dtype=float)
        if self.u.shape != (n,) or self.v.shape != (n,):
            raise ValueError(f"initial displacement and velocity must have {n} entries")
        self.a = np.zeros(n)
        self.force = np.zeros(n + 1)
        self._state = ChainState(self.u, self.v, self.a, self.force)
        self.step = 0
        self.started = False
        self._flags = kernel_effects(scene)
        self._advance = verlet_kernel(*self._flags)
        self._advance_drive = verlet_drive_kernel(*self._flags)
        self._chain = self.constants.arrays()  # with the contacts' plastic history, which the kernels move

    @property
    def plastic_history(self) -> np.ndarray:
        """The contacts' plastic history (3 x N+1, a view): largest overlap past yield delta* [m] (the static
        overlap until the contact yields), unloading stiffness k_p [N/m^1.5], residual overlap delta_p [m]."""
        return self._chain.plastic[MAX_OVERLAP:]

    @property
    def time(self) -> float:
        """Simulated time of the current state [s]."""
        return self.step * self.grid.dt

    def start(self, horn_u: float, horn_v: float) -> Block:
        """Set the accelerations for the tip motion at t = 0; return the t = 0 sample."""
        contact_forces(*self._flags.contact, self.u, self.v, self.a, float(horn_u), float(horn_v), self._chain, 0.0,
                       self.force, True)  # fmt: skip
        accelerations(self._flags.holder_friction, self.force, self.v, self._chain, self.a)
        self.started = True
        return Block(
            t=np.zeros(1),
            u=self.u[None, :].copy(),
            v=self.v[None, :].copy(),
            force=self.force[None, :].copy(),
            horn_u=np.array([float(horn_u)]),
            horn_v=np.array([float(horn_v)]),
            first_step=0,
        )

    def advance(self, horn_u: np.ndarray, horn_v: np.ndarray) -> Block:
        """Take len(horn_u) steps; horn_u/horn_v are the tip motion at steps step+1 .. step+len."""
        if not self.started:
            raise RuntimeError("call start() with the tip motion at t = 0 first")
        horn_u = np.ascontiguousarray(horn_u, dtype=float)
        horn_v = np.ascontiguousarray(horn_v, dtype=float)
        steps = len(horn_u)
        every = self.grid.every
        # Steps in (step, step+steps] that are multiples of `every`.
        count = (self.step + steps) // every - self.step // every
        saved = self._saved()
        out = self._buffers(count)
        written = self._run(horn_u, horn_v, out)
        assert written == count
        if not (np.isfinite(self.u).all() and np.isfinite(self.v).all()):
            self._fail(saved, horn_u, horn_v)
        return self._block(steps, out)

    def advance_drive(self, drive: Horn | HornDrive | np.ndarray, steps: int, out: Samples | None = None) -> Block:
        """Take `steps` steps with the tip from `drive`'s closed form at t = (step + 1 .. step + steps) dt.

        `drive` is a Horn, a HornDrive or a schedule array (drive.py). A stepper not yet
        started is started first, from the drive at t = 0; the block then begins with that
        t = 0 sample, as `simulate`'s first block does. `out` (optional) receives the decimated
        samples of the steps (`output_samples(steps)` rows; the t = 0 sample not included), and
        the block's arrays are then views of it.
        """
        schedule = as_schedule(drive)
        pieces = []
        if not self.started:
            u0, v0 = schedule_motion(schedule, np.array([self.time]))
            pieces.append(self.start(u0[0], v0[0]))
        if steps > 0:
            count = self.output_samples(steps)
            if out is None:
                out = self._buffers(count)
            elif len(out.horn_u) != count:
                raise ValueError(f"{steps} steps from step {self.step} write {count} samples, not {len(out.horn_u)}")
            saved = self._saved()
            written = self._advance_drive(self._state, schedule, self._chain, self.grid.dt, self.step, steps,
                                          self.grid.every, out)  # fmt: skip
            assert written == count
            self.step += steps
            if not (np.isfinite(self.u).all() and np.isfinite(self.v).all()):
                # The same tip the kernel computed, as arrays, for the step-by-step search of the failure.
                t = self.grid.dt * np.arange(saved[4] + 1, saved[4] + steps + 1, dtype=np.float64)
                self._fail(saved, *schedule_motion(schedule, t))
            pieces.append(self._block(steps, out))
        if not pieces:
            return Block.concatenate([], self.scene.spheres)
        return pieces[0] if len(pieces) == 1 else Block.concatenate(pieces, self.scene.spheres)

    def output_samples(self, steps: int) -> int:
        """Decimated samples the next `steps` steps write (the multiples of every in (step, step + steps])."""
        every = self.grid.every
        return (self.step + steps) // every - self.step // every

    def _buffers(self, count: int) -> Samples:
        """Output arrays (u, v, force, horn_u, horn_v) for `count` decimated samples."""
        n = self.scene.spheres
        return Samples(np.empty((count, n)), np.empty((count, n)), np.empty((count, n + 1)), np.empty(count),
                       np.empty(count))  # fmt: skip

    def _saved(self) -> tuple:
        """The state as (u, v, a, force, step, plastic history), copied."""
        return (self.u.copy(), self.v.copy(), self.a.copy(), self.force.copy(), self.step, self._chain.plastic.copy())

    def _restore(self, saved: tuple) -> None:
        """Put back a state saved by `_saved`."""
        self.u[:], self.v[:], self.a[:], self.force[:] = saved[:4]
        self.step = saved[4]
        self._chain.plastic[:] = saved[5]

    def _run(self, horn_u: np.ndarray, horn_v: np.ndarray, out: Samples) -> int:
        """Take len(horn_u) steps with the kernel, writing the decimated output into `out`."""
        written = self._advance(self._state, horn_u, horn_v, self._chain, self.grid.dt, self.step, self.grid.every, out)
        self.step += len(horn_u)
        return written

    def _block(self, steps: int, out: Samples) -> Block:
        every = self.grid.every
        count = len(out.horn_u)
        first_recorded = (self.step - steps) // every * every + every
        t = (first_recorded + every * np.arange(count)) * self.grid.dt
        return Block(t, *out, first_recorded)

    def _fail(self, saved: tuple, horn_u: np.ndarray, horn_v: np.ndarray) -> None:
        """The block went non-finite: find the first bad step and sphere, keep the output before it."""
        self._restore(saved)
        every = self.grid.every
        bad_step, bad_sphere = len(horn_u), 0
        for s in range(len(horn_u)):
            self._run(horn_u[s : s + 1], horn_v[s : s + 1], self._buffers(1))
            # Positions are updated first within a step: a bad position points at the sphere it started in.
            bad_u, bad_v = ~np.isfinite(self.u), ~np.isfinite(self.v)
            if bad_u.any() or bad_v.any():
                bad_step, bad_sphere = s, int(np.flatnonzero(bad_u if bad_u.any() else bad_v)[0])
                break
        # Redo the good steps with output, so nothing computed before the failure is lost.
        self._restore(saved)
        good = bad_step
        out = self._buffers((self.step + good) // every - self.step // every)
        self._run(horn_u[:good], horn_v[:good], out)
        partial = self._block(good, out)
        step = self.step + 1
        raise SimulationError(
            f"the state became non-finite at step {step} (t = {step * self.grid.dt:.9g} s), "
            f"first at sphere {bad_sphere + 1}; the output up to step {self.step} is kept",
            partial=partial,
        )

"""Velocity Verlet, the paper's method: the compiled step loop, the chain stepper and the method's `Integration`.

`verlet_steps` is the one velocity-Verlet loop: the single-scene kernels here and the batch kernel
(physics.batch) all take their steps with it. `verlet_kernel(code)` and `verlet_drive_kernel(code)`
compile it for one effect set (`model.EffectSet.code`, a constant of the closure they return, so the
model's functions are specialised to it): the first is fed the horn tip as arrays (a sampled drive: a
measured one, or the horn node's stream), the second evaluates the drive's closed form itself
(`drive.drive_steps`, CHUNK_STEPS steps at a time), bit for bit the numbers the arrays would hold.

`ChainStepper` holds the chain's state between blocks (`simulate`, the chain node, the twin);
`VerletIntegration` is the method `simulate`'s driver loop advances.
"""

from __future__ import annotations

from functools import cache
from typing import Callable, NamedTuple

import numpy as np
from numba import njit

from ...base.errors import SceneError, SimulationError
from ..contact import MAX_OVERLAP, ChainConstants, chain_constants
from ..drive import Horn, HornDrive, as_schedule, drive_steps, schedule_motion
from ..model import EffectSet, contact_force, holder_force
from ..scene import Scene
from ..solver import Solver, TimeGrid
from .base import Block, Integration

#: Steps whose tip motion the closed-form kernels evaluate at a time (two buffers of 4 KiB: they stay in L1).
CHUNK_STEPS = 512
#: Integration steps handed to the Verlet kernel at a time (bounded memory, progress, streaming).
BLOCK_STEPS = 65536


class ChainState(NamedTuple):
    """The chain's state, advanced in place: u [m], v [m/s], a [m/s^2] (N each), contact forces [N] (N+1).

    The plastic history of the contacts is part of the state too; it lives in the `KernelChain` beside it
    (rows MAX_OVERLAP.. of `plastic`), since every kernel that reads the chain's constants reads it as well.
    """

    u: np.ndarray
    v: np.ndarray
    a: np.ndarray
    force: np.ndarray


class Samples(NamedTuple):
    """Decimated output buffers a kernel writes: u, v (T x N), force (T x N+1), horn_u, horn_v (T)."""

    u: np.ndarray
    v: np.ndarray
    force: np.ndarray
    horn_u: np.ndarray
    horn_v: np.ndarray


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def verlet_steps(effects, u, v, a, force, horn_u, horn_v, lo, hi, k, d0, lam, inv_m, dt, dt_predict, plastic,  # noqa: ANN001, ANN201
                 holder):  # noqa: ANN001  # fmt: skip
    """Velocity-Verlet steps of the state (u, v, a, force), in place, to the tip at horn_u[s], horn_v[s], s = lo..hi-1.

    One pass over the contacts j = 0..N per step: sphere j's new position (the tip left of contact
    0, the wall right of contact N), contact j's force, then sphere j-1's new acceleration and
    velocity (both its contacts are known by then). The tip's contact and the wall's are peeled off the
    loop: with them inside it (two branches on j) LLVM did not vectorise the pass, and at N = 200 on an
    AMD EPYC (znver5) the steps took 2.70 ns a sphere-step against 0.56 peeled, the same bits (at N = 10
    both 2.9 ns). The velocity-dependent forces at t_{n+1} (contact damping, the holder's drag) take the
    velocity v_n + dt_predict a_n: dt_predict = dt, the predicted velocity (granchain's default), or dt / 2,
    the half-step velocity of the paper's scheme (`solver.damping_velocity`); both keep the scheme
    second order. Each step moves the plastic
    history (`plastic`, with `plasticity`). The arrays are unpacked by the caller (a NamedTuple
    field read inside the loop would cost a reference count per step).
    """
    n = u.shape[0]
    half_dt = 0.5 * dt
    half_dt2 = 0.5 * dt * dt
    drag, friction, inverse_slip = holder[0], holder[1], 1.0 / holder[2]
    first = np.int64(0)  # not a literal 0, which would type the contact law's plastic part once more for it
    for s in range(lo, hi):
        u_left = u[0] + (dt * v[0] + half_dt2 * a[0])  # contact 0: the tip on sphere 0
        u[0] = u_left
        p_left = v[0] + dt_predict * a[0]
        f_left = contact_force(effects, horn_u[s] - u_left, horn_v[s] - p_left, k[0], d0[0], lam, plastic, first,
                               True)  # fmt: skip
        force[0] = f_left
        for j in range(1, n):
            uj = u[j] + (dt * v[j] + half_dt2 * a[j])
            u[j] = uj
            pj = v[j] + dt_predict * a[j]
            f = contact_force(effects, u_left - uj, p_left - pj, k[j], d0[j], lam, plastic, j, True)
            force[j] = f
            a_new = (f_left - f - holder_force(effects, p_left, drag, friction, inverse_slip)) * inv_m
            v[j - 1] += half_dt * (a[j - 1] + a_new)
            a[j - 1] = a_new
            u_left, p_left, f_left = uj, pj, f
        f = contact_force(effects, u_left, p_left, k[n], d0[n], lam, plastic, n, True)  # contact N: the wall
        force[n] = f
        a_new = (f_left - f - holder_force(effects, p_left, drag, friction, inverse_slip)) * inv_m
        v[n - 1] += half_dt * (a[n - 1] + a_new)
        a[n - 1] = a_new


@njit(cache=True, nogil=True, error_model="numpy")
def _steps_and_record(effects, state, horn_u, horn_v, count, chain, dt, dt_predict, until_record, every, out,  # noqa: ANN001, ANN202
                      written):  # noqa: ANN001  # fmt: skip
    """`count` steps to the tip in horn_u[:count], horn_v[:count], writing the state after every `every`-th step."""
    u, v, a, force = state.u, state.v, state.a, state.force
    k, d0, lam, inv_m = chain.stiffness, chain.static_overlap, chain.damping, chain.inverse_mass
    plastic, holder = chain.plastic, chain.holder
    n = u.shape[0]
    out_u, out_v, out_force, out_hu, out_hv = out.u, out.v, out.force, out.horn_u, out.horn_v
    s = np.int64(0)  # not a literal 0, which numba would type the first call of `verlet_steps` with (a second copy)
    while s < count:
        run = min(until_record, count - s)
        verlet_steps(effects, u, v, a, force, horn_u, horn_v, s, s + run, k, d0, lam, inv_m, dt, dt_predict, plastic,
                     holder)  # fmt: skip
        s += run
        until_record -= run
        if until_record == 0:
            until_record = every
            for i in range(n):
                out_u[written, i] = u[i]
                out_v[written, i] = v[i]
            for j in range(n + 1):
                out_force[written, j] = force[j]
            out_hu[written] = horn_u[s - 1]
            out_hv[written] = horn_v[s - 1]
            written += 1
    return until_record, written


@cache
def verlet_kernel(effects: int, half_step: bool = False) -> Callable:
    """Compiled velocity-Verlet block integrator for the effect set `effects` (`EffectSet.code`), fed the tip
    motion as arrays; with `half_step` its velocity-dependent forces take the half-step velocity (a second
    specialisation, as the effect code: the default's machine code is the one it always was).

    advance(state, horn_u, horn_v, chain, dt, step0, every, out) -> samples written

    Takes len(horn_u) steps from `state` (a ChainState) at step `step0`; horn_u[s], horn_v[s]
    are the tip motion at step step0 + s + 1. Each step whose index is a multiple of
    `every` is written to `out` (Samples). The state arrays are updated in place.
    """
    # Only the code (a plain int) and a boolean are captured, so numba's on-disk cache keys stay stable across
    # processes; numba folds the captured boolean's branch before typing.

    @njit(cache=True, nogil=True, error_model="numpy")
    def advance(state, horn_u, horn_v, chain, dt, step0, every, out):  # noqa: ANN001, ANN202
        until_record = every - step0 % every  # steps until the next multiple of `every`
        written = np.int64(0)  # not a literal 0: one specialisation serves both kernels
        dt_predict = 0.5 * dt if half_step else dt
        return _steps_and_record(effects, state, horn_u, horn_v, horn_u.shape[0], chain, dt, dt_predict,
                                 until_record, every, out, written)[1]  # fmt: skip

    return advance


@cache
def verlet_drive_kernel(effects: int, half_step: bool = False) -> Callable:
    """Compiled velocity-Verlet block integrator for the effect set `effects` that evaluates the drive itself
    (`half_step`: as `verlet_kernel`).

    advance(state, schedule, chain, dt, step0, steps, every, out) -> samples written

    As `verlet_kernel`, with the tip at step s the closed form of `schedule` (a drive's
    `schedule()`, drive.py) at t = s dt, computed inside, CHUNK_STEPS steps at a time.
    """

    @njit(cache=True, nogil=True, error_model="numpy")
    def advance(state, schedule, chain, dt, step0, steps, every, out):  # noqa: ANN001, ANN202
        horn_u, horn_v = np.empty(CHUNK_STEPS), np.empty(CHUNK_STEPS)
        until_record = every - step0 % every
        written = np.int64(0)
        dt_predict = 0.5 * dt if half_step else dt
        done = 0
        while done < steps:
            count = min(CHUNK_STEPS, steps - done)
            drive_steps(schedule, dt, step0 + done + 1, count, horn_u, horn_v)
            until_record, written = _steps_and_record(effects, state, horn_u, horn_v, count, chain, dt, dt_predict,
                                                      until_record, every, out, written)  # fmt: skip
            done += count
        return written

    return advance


class ChainStepper:
    """Integrates the chain with velocity Verlet, fed with the horn tip motion step by step.

    Two ways to give it the tip. Sampled: `start(u0, v0)` takes the tip motion at step 0 and
    returns the first output sample; `advance(horn_u, horn_v)` takes the tip motion at the
    next len(horn_u) steps and returns the decimated output of those steps. Described:
    `advance_drive(drive, steps)` evaluates the drive's closed form inside the kernel (the
    same numbers the sampled path gets from `drive.tip_motion` at those steps). Memory does
    not grow with run length. `solver` (default: the scene file's) must be a verlet solver;
    its dt is the step, its damping_velocity the velocity the damping and holder forces take.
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
        self._effects = EffectSet.of(scene).code
        self.half_step = solver.half_step
        self._advance = verlet_kernel(self._effects, self.half_step)
        self._advance_drive = verlet_drive_kernel(self._effects, self.half_step)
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
        return self._start(lambda out: self._advance(self._state, np.array([float(horn_u)]), np.array([float(horn_v)]),
                                                     self._chain, 0.0, 0, 1, out))  # fmt: skip

    def _start(self, zero_step: Callable[[Samples], int]) -> Block:
        """The t = 0 sample, from `zero_step`: one kernel step of length 0 from t = 0, recorded.

        A step of length 0 leaves u and v as they are and computes the contact forces (moving the
        plastic history) and the accelerations from them, the same operations on the same numbers as a
        start by `model.contact_forces` and `model.accelerations`: so a Verlet run compiles no model
        function beside its step loop (those two cost 0.6 s of a first call).
        """
        out = self._buffers(1)
        zero_step(out)
        self.started = True
        return Block(np.zeros(1), *out, first_step=0)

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
        if not self.started:  # the t = 0 sample: the drive kernel's step of length 0 (its tip at 0 dt = 0)
            pieces.append(self._start(lambda out: self._advance_drive(self._state, schedule, self._chain, 0.0, 0, 1, 1,
                                                                      out)))  # fmt: skip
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


class VerletIntegration(Integration):
    """Velocity Verlet through the chain stepper, the drive's closed form evaluated inside the kernel,
    one block of `block_steps` steps at a time (the first block also holds the t = 0 sample).

    With `whole_run` (what `simulate` uses) the output of the whole run is allocated once and the
    kernel writes each block into it: the blocks are views and the result needs no copy. Without
    it (`iter_blocks`, streaming), each block has its own arrays and memory does not grow.
    `initial_velocity` [m/s] (N) starts the spheres moving, as the other methods take it.
    """

    def __init__(
        self,
        scene: Scene,
        solver: Solver,
        grid: TimeGrid,
        initial_velocity: np.ndarray | None = None,
        *,
        block_steps: int = BLOCK_STEPS,
        stepper: ChainStepper | None = None,
        whole_run: bool = True,
    ) -> None:
        super().__init__(scene, solver, grid)
        self.stepper = stepper or ChainStepper(scene, initial_velocity=initial_velocity, solver=solver)
        self.block_steps = block_steps
        self.schedule = scene.drive_schedule()
        self.sampled = scene.sampled_drive  # a measured drive: the tip from its samples (`physics.measured`)
        if self.sampled is not None:
            self.sampled.check(scene.drive.frequency, scene.duration, grid.dt)
        self.out: Samples | None = None
        if whole_run and not self.stepper.started and self.sampled is None:
            n, samples = scene.spheres, grid.samples
            self.out = Samples(np.empty((samples, n)), np.empty((samples, n)), np.empty((samples, n + 1)),
                               np.empty(samples), np.empty(samples))  # fmt: skip
            self.t = (np.arange(samples) * grid.every) * grid.dt  # as the stepper writes it

    @property
    def finished(self) -> bool:
        return self.stepper.started and self.stepper.step >= self.grid.steps

    @property
    def fraction(self) -> float:
        return min(1.0, self.stepper.step / self.grid.steps)

    def advance(self, samples: int = 0) -> Block:
        """The next block's output (however many samples that is)."""
        stepper = self.stepper
        steps = max(0, min(self.block_steps, self.grid.steps - stepper.step))
        if self.sampled is not None:
            block = self._advance_sampled(steps)
        elif self.out is None:
            block = stepper.advance_drive(self.schedule, steps)
        else:
            block = self._advance_into(steps)
        self.steps = stepper.step
        self.samples_done += len(block)
        return block

    def _advance_sampled(self, steps: int) -> Block:
        """`advance` with the tip of the measured drive at the steps (evaluated in numba), fed as arrays."""
        stepper, pieces = self.stepper, []
        if not stepper.started:
            u0, v0 = self.sampled.tip_steps(self.grid.dt, 0, 1)
            pieces.append(stepper.start(u0[0], v0[0]))
        if steps:
            pieces.append(stepper.advance(*self.sampled.tip_steps(self.grid.dt, stepper.step + 1, steps)))
        return pieces[0] if len(pieces) == 1 else Block.concatenate(pieces, self.scene.spheres)

    def _advance_into(self, steps: int) -> Block:
        """`advance` writing into the whole run's arrays (after a failure, `output` concatenates the blocks)."""
        stepper, out = self.stepper, self.out
        first = row = self.samples_done
        if not stepper.started:
            start = stepper.advance_drive(self.schedule, 0)
            for dest, value in zip(out, (start.u, start.v, start.force, start.horn_u, start.horn_v), strict=True):
                dest[0] = value[0]
            row += 1
        count = stepper.output_samples(steps)
        try:
            stepper.advance_drive(self.schedule, steps, Samples(*(a[row : row + count] for a in out)))
        except SimulationError:
            self.out = None  # the blocks returned so far are views, the partial block has its own arrays
            raise
        return self._view(first, row + count)

    def _view(self, start: int, stop: int) -> Block:
        out = self.out
        return Block(self.t[start:stop], out.u[start:stop], out.v[start:stop], out.force[start:stop],
                     out.horn_u[start:stop], out.horn_v[start:stop], start * self.grid.every)  # fmt: skip

    def output(self, blocks: list[Block]) -> Block:
        if self.out is None:
            return Block.concatenate(blocks, self.scene.spheres)
        return self._view(0, self.samples_done)

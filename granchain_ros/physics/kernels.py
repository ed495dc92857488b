"""Numba kernels of the chain's equations of motion (the paper's Eq. 2), one per effect set.

`verlet_kernel(*kernel_effects(scene))` and `verlet_drive_kernel(...)` (flags in the order of
KERNEL_EFFECTS: damping, precompression, nontensile_damping, plasticity, holder_friction) return
compiled functions specialised to the effects a scene calls for: the effect flags are
compile-time constants of the generated closure, passed down as separate booleans (`KernelEffects`
says why), so a kernel compiled without `contact_damping` contains no damping arithmetic at all, one without
`precompression` adds no static overlaps, and so on. `contact_force` is the one place a
contact's force is computed and `holder_force` the one place of the holder's: adding an effect
means adding a flag and its term there; the other effects' code is untouched.
`verlet_steps` is the one velocity-Verlet loop: the single-scene kernels here and the batch
kernel (physics.batch) all take their steps with it.

The two single-scene kernels differ only in where the horn tip comes from: `verlet_kernel`
reads it from arrays (a sampled drive: a measured one, or the horn node's stream), and
`verlet_drive_kernel` evaluates the drive's closed form itself (`drive.drive_steps`, a chunk of
CHUNK_STEPS steps at a time), bit for bit the numbers the arrays would hold.

Contacts j = 0..N (horn/sphere 1, sphere j/sphere j+1, sphere N/wall); overlap
delta_j = delta_0j + u_{j-1} - u_j with u_0 the horn tip and u_{N+1} = 0 (the wall);
force F_j = k_j max(delta_j, 0)^1.5 + lambda (v_{j-1} - v_j) H(delta_j) (Thornton's elastic-plastic
law in place of Hertz with `plasticity`, clipped at 0 with `nontensile_damping`);
sphere i feels F_{i-1} - F_i (1-based spheres), i.e. force[i] - force[i+1] (0-based), less the
holder's c v_i + F_c tanh(v_i / v_r) with `holder_friction`.
The chain's constants reach the kernels as one `KernelChain` (physics.contact).
"""

from __future__ import annotations

import math
from functools import cache
from typing import Callable, NamedTuple

import numpy as np
from numba import njit

from .contact import (
    MAX_OVERLAP,
    PLASTIC_SLOPE,
    RESIDUAL_OVERLAP,
    UNLOADING_STIFFNESS,
    YIELD_FORCE,
    YIELD_OVERLAP,
    unloading_curve,
)
from .drive import drive_steps
from .scene import Scene

#: Effects that change the chain kernel (others live in the instruments), in the order of the kernels' flags.
KERNEL_EFFECTS: tuple[str, ...] = ("contact_damping", "precompression", "nontensile_damping", "plasticity",
                                   "holder_friction")  # fmt: skip
#: Steps whose tip motion the closed-form kernels evaluate at a time (two buffers of 4 KiB: they stay in L1).
CHUNK_STEPS = 512


class KernelEffects(NamedTuple):
    """The effect flags of a compiled kernel, one per `KERNEL_EFFECTS` entry.

    The kernel factories take them as plain booleans, captured by the generated closure and passed down
    one by one: numba types a boolean constant passed to an inlined function as a literal and drops the
    branch of an effect that is off before it types anything, so that effect's code is not in the kernel.
    (A tuple of flags would not do: its fields are typed as plain booleans and every branch is compiled.)
    """

    contact_damping: bool = False
    precompression: bool = False
    nontensile_damping: bool = False
    plasticity: bool = False
    holder_friction: bool = False

    @property
    def contact(self) -> tuple[bool, bool, bool, bool]:
        """The flags the contact law takes (`contact_force`): all but the holder's."""
        return self.contact_damping, self.precompression, self.nontensile_damping, self.plasticity


def kernel_effects(scene: Scene) -> KernelEffects:
    """The kernel flags of a scene's effect set (the one place a scene's effects become compile-time flags)."""
    return KernelEffects(*(scene.has(effect) for effect in KERNEL_EFFECTS))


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


@njit(cache=True, nogil=True, error_model="numpy")
def plastic_force(d, stiffness, plastic, j, record):  # noqa: ANN001, ANN201
    """Thornton's elastic-plastic force [N] of contact j at overlap d [m] (physics.contact): linear loading
    past the yield overlap when d exceeds the largest overlap so far, else the Hertzian unloading curve
    k_p (d - delta_p)^1.5. With `record` a loading past yield moves the history (delta*, k_p, delta_p).

    Out of line on purpose: numba copies an inlined function's code into every call site before it drops
    the branches of effects a kernel lacks, so a large inlined plastic law would slow every kernel's compile.
    """
    yield_overlap = plastic[YIELD_OVERLAP, j]
    if d > yield_overlap and d > plastic[MAX_OVERLAP, j]:
        if record:
            plastic[MAX_OVERLAP, j] = d
            plastic[UNLOADING_STIFFNESS, j], plastic[RESIDUAL_OVERLAP, j] = unloading_curve(
                stiffness, yield_overlap, plastic[YIELD_FORCE, j], plastic[PLASTIC_SLOPE, j], d
            )
        return plastic[YIELD_FORCE, j] + plastic[PLASTIC_SLOPE, j] * (d - yield_overlap)
    e = max(d - plastic[RESIDUAL_OVERLAP, j], 0.0)
    return plastic[UNLOADING_STIFFNESS, j] * e * math.sqrt(e)


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def contact_force(damping, precompression, nontensile_damping, plasticity, approach, closing_speed, stiffness,  # noqa: ANN001, ANN201
                  static_overlap, damping_coefficient, plastic, j, record):  # noqa: ANN001  # fmt: skip
    """F_j [N] of contact j: approach u_{j-1} - u_j [m], closing speed v_{j-1} - v_j [m/s],
    its k_j, delta_0j, lambda; `plastic` the KernelChain's plastic rows (read with `plasticity` only).

    The one place a contact's force is computed. The flags are constants of the calling kernel, so the
    terms of effects a scene does not call for are compiled away. Elastic part: Hertz k delta^1.5, or
    with `plasticity` Thornton's contact (`plastic_force`). With `record` (a constant at each call) the
    kernel takes a real step to this state and moves the plastic history; the general integrators'
    stages leave it alone. The damping term, lambda dv while the contact is closed (delta > delta_p), is
    switched by a factor, not a branch, so loops over contacts vectorise; `nontensile_damping` clips the
    sum at 0: the contact never pulls.
    """
    d = approach
    if precompression:
        d += static_overlap
    if plasticity:
        f = plastic_force(d, stiffness, plastic, j, record)
        closed = d > plastic[RESIDUAL_OVERLAP, j]
    else:
        dp = max(d, 0.0)
        f = stiffness * dp * math.sqrt(dp)
        closed = d > 0.0
    if damping:
        f += damping_coefficient * closing_speed * (1.0 if closed else 0.0)
    if nontensile_damping:
        f = max(f, 0.0)
    return f


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def holder_force(holder_friction, v, drag, friction, inverse_slip):  # noqa: ANN001, ANN201
    """The holder's drag on a sphere moving at v [m/s], as the force it resists with [N] (the sphere feels minus it):
    c v + F_c tanh(v / v_r), with `holder_friction` (else 0). tanh regularises Coulomb's sign(v) over |v| ~ v_r."""
    if not holder_friction:
        return 0.0
    f = drag * v
    if friction != 0.0:
        f += friction * math.tanh(v * inverse_slip)
    return f


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def contact_forces(damping, precompression, nontensile_damping, plasticity, u, v, a, horn_u, horn_v, chain,  # noqa: ANN001, ANN201
                   dt_predict, out, record):  # noqa: ANN001  # fmt: skip
    """Contact forces out[j] = F_j for the state (u, v, a) and the tip at (horn_u, horn_v).

    Damping uses the predicted velocities v + dt_predict * a (dt_predict = 0 gives v); `record`: see
    `contact_force`.
    """
    k, d0, lam, plastic = chain.stiffness, chain.static_overlap, chain.damping, chain.plastic
    n = u.shape[0]
    p_right = v[0] + dt_predict * a[0]
    out[0] = contact_force(damping, precompression, nontensile_damping, plasticity, horn_u - u[0], horn_v - p_right,
                           k[0], d0[0], lam, plastic, 0, record)  # fmt: skip
    for j in range(1, n):
        p_left, p_right = p_right, v[j] + dt_predict * a[j]
        out[j] = contact_force(damping, precompression, nontensile_damping, plasticity, u[j - 1] - u[j],
                               p_left - p_right, k[j], d0[j], lam, plastic, j, record)  # fmt: skip
    out[n] = contact_force(damping, precompression, nontensile_damping, plasticity, u[n - 1], p_right, k[n], d0[n],
                           lam, plastic, n, record)  # fmt: skip


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def accelerations(holder_friction, force, v, chain, a):  # noqa: ANN001, ANN201
    """a_i = (F_{i-1} - F_i - holder force at v_i) / m from the N+1 contact forces."""
    inverse_mass, holder = chain.inverse_mass, chain.holder
    drag, friction, inverse_slip = holder[0], holder[1], 1.0 / holder[2]
    for i in range(a.shape[0]):
        holder_i = holder_force(holder_friction, v[i], drag, friction, inverse_slip)
        a[i] = (force[i] - force[i + 1] - holder_i) * inverse_mass


@njit(cache=True, nogil=True, error_model="numpy")
def record_plastic_history(precompression, horn_u, y, chain):  # noqa: ANN001, ANN201
    """Move the plastic history of `chain` to the state y = [u, v] (2N) with the tip at horn_u [m]: the general
    integrators call it after each accepted step (their stages only read the history)."""
    k, d0, plastic = chain.stiffness, chain.static_overlap, chain.plastic
    n = k.shape[0] - 1
    for j in range(n + 1):
        left = horn_u if j == 0 else y[j - 1]
        right = 0.0 if j == n else y[j]
        d = left - right
        if precompression:
            d += d0[j]
        plastic_force(d, k[j], plastic, j, True)  # the one place the history moves; its force is not needed here


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def verlet_steps(damping, precompression, nontensile_damping, plasticity, holder_friction, u, v, a, force, horn_u,  # noqa: ANN001, ANN201
                 horn_v, lo, hi, k, d0, lam, inv_m, dt, plastic, holder):  # noqa: ANN001  # fmt: skip
    """Velocity-Verlet steps of the state (u, v, a, force), in place, to the tip at horn_u[s], horn_v[s], s = lo..hi-1.

    One pass over the chain per step: sphere j's new position, contact j's force, then
    sphere j-1's new acceleration and velocity (both its contacts are known by then). The
    velocity-dependent forces at t_{n+1} (contact damping, the holder's drag) use the predicted
    velocity v_n + dt a_n, which keeps the scheme second order. Each step moves the plastic
    history (`plastic`, with `plasticity`). The arrays are unpacked by the caller (a NamedTuple
    field read inside the loop would cost a reference count per step).
    """
    n = u.shape[0]
    half_dt = 0.5 * dt
    half_dt2 = 0.5 * dt * dt
    drag, friction, inverse_slip = holder[0], holder[1], 1.0 / holder[2]
    for s in range(lo, hi):
        u_left = u[0] + (dt * v[0] + half_dt2 * a[0])
        u[0] = u_left
        p_left = v[0] + dt * a[0]
        f_left = contact_force(damping, precompression, nontensile_damping, plasticity, horn_u[s] - u_left,
                               horn_v[s] - p_left, k[0], d0[0], lam, plastic, 0, True)  # fmt: skip
        force[0] = f_left
        for j in range(1, n):
            uj = u[j] + (dt * v[j] + half_dt2 * a[j])
            u[j] = uj
            pj = v[j] + dt * a[j]
            f = contact_force(damping, precompression, nontensile_damping, plasticity, u_left - uj, p_left - pj, k[j],
                              d0[j], lam, plastic, j, True)  # fmt: skip
            force[j] = f
            a_new = (f_left - f - holder_force(holder_friction, p_left, drag, friction, inverse_slip)) * inv_m
            v[j - 1] += half_dt * (a[j - 1] + a_new)
            a[j - 1] = a_new
            u_left, p_left, f_left = uj, pj, f
        f = contact_force(damping, precompression, nontensile_damping, plasticity, u_left, p_left, k[n], d0[n], lam,
                          plastic, n, True)  # fmt: skip
        force[n] = f
        a_new = (f_left - f - holder_force(holder_friction, p_left, drag, friction, inverse_slip)) * inv_m
        v[n - 1] += half_dt * (a[n - 1] + a_new)
        a[n - 1] = a_new


@njit(cache=True, nogil=True, error_model="numpy")
def sampled_contact_terms(damping, precompression, nontensile_damping, plasticity, u, v, horn_u, horn_v, chain, force,  # noqa: ANN001, ANN201
                          elastic, stored, plastic_loss):  # noqa: ANN001  # fmt: skip
    """For output samples u, v (T x N) and the tip (T), in time order: the contact forces F [N] into force
    (T x N+1), their elastic parts [N] into elastic (T x N+1), the elastic energy stored in the contacts [J]
    into stored (T) and the energy the contacts have dissipated plastically since the chain was at rest [J]
    into plastic_loss (T). The plastic history of `chain` moves sample by sample (the largest overlap seen
    on the samples: fine output resolves the peaks).

    Stored: (2/5) k_p (delta - delta_p)^2.5 per closed contact (Hertz: (2/5) k delta^2.5). Plastic loss of a
    contact loaded to delta* past yield: the loading work (2/5) F_y delta_y + F_y (delta* - delta_y) +
    (pi p_y R* / 2) (delta* - delta_y)^2 less what its unloading would give back, (2/5) F* (delta* - delta_p).
    """
    k, d0, lam, plastic = chain.stiffness, chain.static_overlap, chain.damping, chain.plastic
    n = u.shape[1]
    for s in range(u.shape[0]):
        total_stored, total_loss = 0.0, 0.0
        for j in range(n + 1):
            left_u, left_v = (horn_u[s], horn_v[s]) if j == 0 else (u[s, j - 1], v[s, j - 1])
            right_u, right_v = (0.0, 0.0) if j == n else (u[s, j], v[s, j])
            # The elastic part is the law without its damping terms, read before this sample moves the history.
            elastic[s, j] = contact_force(False, precompression, False, plasticity, left_u - right_u, 0.0, k[j], d0[j],
                                          0.0, plastic, j, False)  # fmt: skip
            force[s, j] = contact_force(damping, precompression, nontensile_damping, plasticity, left_u - right_u,
                                        left_v - right_v, k[j], d0[j], lam, plastic, j, True)  # fmt: skip
            d = left_u - right_u + (d0[j] if precompression else 0.0)
            if plasticity:
                e = max(d - plastic[RESIDUAL_OVERLAP, j], 0.0)
                total_stored += 0.4 * plastic[UNLOADING_STIFFNESS, j] * e * e * math.sqrt(e)
                dy, d_max = plastic[YIELD_OVERLAP, j], plastic[MAX_OVERLAP, j]
                if d_max > dy:
                    f_y, slope = plastic[YIELD_FORCE, j], plastic[PLASTIC_SLOPE, j]
                    work = 0.4 * f_y * dy + f_y * (d_max - dy) + 0.5 * slope * (d_max - dy) ** 2
                    f_max = f_y + slope * (d_max - dy)
                    total_loss += work - 0.4 * f_max * (d_max - plastic[RESIDUAL_OVERLAP, j])
            else:
                e = max(d, 0.0)
                total_stored += 0.4 * k[j] * e * e * math.sqrt(e)
        stored[s] = total_stored
        plastic_loss[s] = total_loss


@njit(cache=True, nogil=True, error_model="numpy")
def holder_power(holder_friction, v, chain, out):  # noqa: ANN001, ANN201
    """out[s] = sum_i v_i (c v_i + F_c tanh(v_i / v_r)) [W]: the power the holder takes from the spheres, v (T x N)."""
    holder = chain.holder
    drag, friction, inverse_slip = holder[0], holder[1], 1.0 / holder[2]
    for s in range(v.shape[0]):
        acc = 0.0
        for i in range(v.shape[1]):
            acc += v[s, i] * holder_force(holder_friction, v[s, i], drag, friction, inverse_slip)
        out[s] = acc


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def _steps_and_record(damping, precompression, nontensile_damping, plasticity, holder_friction, state, horn_u, horn_v,  # noqa: ANN001, ANN202
                      count, chain, dt, until_record, every, out, written):  # noqa: ANN001  # fmt: skip
    """`count` steps to the tip in horn_u[:count], horn_v[:count], writing the state after every `every`-th step."""
    u, v, a, force = state.u, state.v, state.a, state.force
    k, d0, lam, inv_m = chain.stiffness, chain.static_overlap, chain.damping, chain.inverse_mass
    plastic, holder = chain.plastic, chain.holder
    n = u.shape[0]
    out_u, out_v, out_force, out_hu, out_hv = out.u, out.v, out.force, out.horn_u, out.horn_v
    s = 0
    while s < count:
        run = min(until_record, count - s)
        verlet_steps(damping, precompression, nontensile_damping, plasticity, holder_friction, u, v, a, force, horn_u,
                     horn_v, s, s + run, k, d0, lam, inv_m, dt, plastic, holder)  # fmt: skip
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
def verlet_kernel(
    damping: bool,
    precompression: bool,
    nontensile_damping: bool = False,
    plasticity: bool = False,
    holder_friction: bool = False,
) -> Callable:
    """Compiled velocity-Verlet block integrator for one effect set, fed the tip motion as arrays.

    advance(state, horn_u, horn_v, chain, dt, step0, every, out) -> samples written

    Takes len(horn_u) steps from `state` (a ChainState) at step `step0`; horn_u[s], horn_v[s]
    are the tip motion at step step0 + s + 1. Each step whose index is a multiple of
    `every` is written to `out` (Samples). The state arrays are updated in place.
    """
    # Only plain booleans are captured, so numba's on-disk cache keys stay stable.

    @njit(cache=True, nogil=True, error_model="numpy")
    def advance(state, horn_u, horn_v, chain, dt, step0, every, out):  # compiled by numba
        until_record = every - step0 % every  # steps until the next multiple of `every`
        return _steps_and_record(damping, precompression, nontensile_damping, plasticity, holder_friction, state,
                                 horn_u, horn_v, horn_u.shape[0], chain, dt, until_record, every, out,
                                 0)[1]  # fmt: skip

    return advance


@cache
def verlet_drive_kernel(
    damping: bool,
    precompression: bool,
    nontensile_damping: bool = False,
    plasticity: bool = False,
    holder_friction: bool = False,
) -> Callable:
    """Compiled velocity-Verlet block integrator for one effect set that evaluates the drive itself.

    advance(state, schedule, chain, dt, step0, steps, every, out) -> samples written

    As `verlet_kernel`, with the tip at step s the closed form of `schedule` (a drive's
    `schedule()`, drive.py) at t = s dt, computed inside, CHUNK_STEPS steps at a time.
    """

    @njit(cache=True, nogil=True, error_model="numpy")
    def advance(state, schedule, chain, dt, step0, steps, every, out):  # compiled by numba
        horn_u, horn_v = np.empty(CHUNK_STEPS), np.empty(CHUNK_STEPS)
        until_record = every - step0 % every
        written = 0
        done = 0
        while done < steps:
            count = min(CHUNK_STEPS, steps - done)
            drive_steps(schedule, dt, step0 + done + 1, count, horn_u, horn_v)
            until_record, written = _steps_and_record(damping, precompression, nontensile_damping, plasticity,
                                                      holder_friction, state, horn_u, horn_v, count, chain, dt,
                                                      until_record, every, out, written)  # fmt: skip
            done += count
        return written

    return advance

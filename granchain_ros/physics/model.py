"""The chain's equations of motion (the paper's Eq. 2) for one effect set: the one model every method shares.

An effect set is one whole number, `EffectSet.code`: a bit per effect of KERNEL_EFFECTS (contact_damping 1,
precompression 2, nontensile_damping 4, plasticity 8, holder_friction 16). Every function here takes it as its
first argument, `effects`, and tests its bits (`if effects & PLASTICITY:`). A method's compiled entry point is a
closure that holds the code as a constant, so numba types the code as a literal and compiles each function
here once per effect set, with the literal folded into a constant: LLVM then drops the code of every effect
that is off (tests/physics/test_effects.py reads the machine code to check it).

What is inlined at numba's IR level, and why (docs/methods.md): only the small leaves of the hot loops,
`contact_force` and `holder_force` (numba's calls between compiled functions are not inlined by LLVM and
cost 10-100 ns each: verlet ran 2x and dopri5 6x slower with them called). `contact_forces`,
`accelerations`, `derivative_at_tip` and `derivative` are ordinary compiled functions, one per effect set,
called by every method; the drive, the dense output and the step control do not depend on the effects and
are compiled once for all of them. (IR-level `inline="always"` copies a callee's IR into every call site
before anything is pruned: inlined everywhere, the adaptive kernels had grown to ~1000 statements and a
minute of compiling per effect set.)

`contact_force` is the one place a contact's force is computed and `holder_force` the one place of the
holder's: a new effect is one bit in KERNEL_EFFECTS and its term there; no method changes.

Contacts j = 0..N (horn/sphere 1, sphere j/sphere j+1, sphere N/wall); overlap
delta_j = delta_0j + u_{j-1} - u_j with u_0 the horn tip and u_{N+1} = 0 (the wall);
force F_j = k_j max(delta_j, 0)^1.5 + lambda (v_{j-1} - v_j) H(delta_j) (Thornton's elastic-plastic
law in place of Hertz with `plasticity`, clipped at 0 with `nontensile_damping`);
sphere i feels F_{i-1} - F_i (1-based spheres), i.e. force[i] - force[i+1] (0-based), less the
holder's c v_i + F_c tanh(v_i / v_r) with `holder_friction`.
The chain's constants reach the functions as one `KernelChain` (physics.contact).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NamedTuple

import numpy as np
from numba import njit, types
from numba.extending import overload

from .contact import (
    MAX_OVERLAP,
    PLASTIC_SLOPE,
    RESIDUAL_OVERLAP,
    UNLOADING_STIFFNESS,
    YIELD_FORCE,
    YIELD_OVERLAP,
    KernelChain,
    unloading_curve,
)
from .drive import drive_at
from .scene import Scene

#: Effects that change the chain's equations (others live in the instruments), in the order of their bits.
KERNEL_EFFECTS: tuple[str, ...] = ("contact_damping", "precompression", "nontensile_damping", "plasticity",
                                   "holder_friction")  # fmt: skip
#: The bits of `EffectSet.code`, one per KERNEL_EFFECTS entry.
CONTACT_DAMPING, PRECOMPRESSION, NONTENSILE_DAMPING, PLASTICITY, HOLDER_FRICTION = (1 << i for i in range(5))


class EffectSet(NamedTuple):
    """The effects of a scene that change the equations, one flag per `KERNEL_EFFECTS` entry."""

    contact_damping: bool = False
    precompression: bool = False
    nontensile_damping: bool = False
    plasticity: bool = False
    holder_friction: bool = False

    @property
    def code(self) -> int:
        """The set as one whole number (a bit per effect): what the compiled functions take as `effects`."""
        return sum(1 << i for i, on in enumerate(self) if on)

    @classmethod
    def of(cls, scene: Scene) -> EffectSet:
        """A scene's effect set (the one place a scene's effects become the model's flags)."""
        return cls(*(scene.has(effect) for effect in KERNEL_EFFECTS))


@njit(cache=True, nogil=True, error_model="numpy")
def plastic_force(d, stiffness, plastic, j, record):  # noqa: ANN001, ANN201
    """Thornton's elastic-plastic force [N] of contact j at overlap d [m] (physics.contact): linear loading
    past the yield overlap when d exceeds the largest overlap so far, else the Hertzian unloading curve
    k_p (d - delta_p)^1.5. With `record` a loading past yield moves the history (delta*, k_p, delta_p)."""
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


def plastic_law(effects: int, d: float, stiffness: float, plastic: np.ndarray, j: int, record: bool) -> float:
    """`plastic_force` when the effect set `effects` has plasticity: for the compiled functions only (below)."""
    raise TypeError("plastic_law is called from compiled code only; from Python call plastic_force")


@overload(plastic_law, prefer_literal=True)
def _plastic_law(effects, d, stiffness, plastic, j, record):  # noqa: ANN001, ANN202
    """Chosen when a compiled caller is typed: for an effect set without plasticity (a literal code, as every
    method's kernel passes it) a function that is never called and compiles to nothing, so `plastic_force` is
    not compiled for it. (`if effects & PLASTICITY:` is not pruned before typing: numba prunes branches on
    constants, not on expressions of a literal argument, and typing the dead branch compiled `plastic_force`,
    0.4 s of a first call.) A code that is not a literal (a call from Python) gets `plastic_force`."""
    if isinstance(effects, types.IntegerLiteral) and not effects.literal_value & PLASTICITY:
        return lambda effects, d, stiffness, plastic, j, record: 0.0
    return lambda effects, d, stiffness, plastic, j, record: plastic_force(d, stiffness, plastic, j, record)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def contact_force(effects, approach, closing_speed, stiffness, static_overlap, damping_coefficient, plastic, j,  # noqa: ANN001, ANN201
                  record):  # noqa: ANN001  # fmt: skip
    """F_j [N] of contact j: approach u_{j-1} - u_j [m], closing speed v_{j-1} - v_j [m/s],
    its k_j, delta_0j, lambda; `plastic` the KernelChain's plastic rows (read with plasticity only).

    The one place a contact's force is computed. Elastic part: Hertz k delta^1.5, or with plasticity
    Thornton's contact (`plastic_force`). With `record` the caller takes a real step to this state and
    the plastic history moves; the general integrators' stages leave it alone. The damping term,
    lambda dv while the contact is closed (delta > delta_p), is switched by a factor, not a branch, so
    loops over contacts vectorise; nontensile_damping clips the sum at 0: the contact never pulls.
    """
    d = approach
    if effects & PRECOMPRESSION:
        d += static_overlap
    if effects & PLASTICITY:
        f = plastic_law(effects, d, stiffness, plastic, j, record)
        closed = d > plastic[RESIDUAL_OVERLAP, j]
    else:
        dp = max(d, 0.0)
        f = stiffness * dp * math.sqrt(dp)
        closed = d > 0.0
    if effects & CONTACT_DAMPING:
        f += damping_coefficient * closing_speed * (1.0 if closed else 0.0)
    if effects & NONTENSILE_DAMPING:
        f = max(f, 0.0)
    return f


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def holder_force(effects, v, drag, friction, inverse_slip):  # noqa: ANN001, ANN201
    """The holder's drag on a sphere moving at v [m/s], as the force it resists with [N] (the sphere feels minus it):
    c v + F_c tanh(v / v_r) with holder_friction (else 0). tanh regularises Coulomb's sign(v) over |v| ~ v_r."""
    if not effects & HOLDER_FRICTION:
        return 0.0
    f = drag * v
    if friction != 0.0:
        f += friction * math.tanh(v * inverse_slip)
    return f


@njit(cache=True, nogil=True, error_model="numpy")
def contact_forces(effects, u, v, a, horn_u, horn_v, chain, dt_predict, out, record):  # noqa: ANN001, ANN201
    """Contact forces out[j] = F_j for the state (u, v, a) and the tip at (horn_u, horn_v).

    Damping uses the predicted velocities v + dt_predict * a (dt_predict = 0 gives v); `record`: see
    `contact_force`.
    """
    k, d0, lam, plastic = chain.stiffness, chain.static_overlap, chain.damping, chain.plastic
    n = u.shape[0]
    p_right = v[0] + dt_predict * a[0]
    first = np.int64(0)  # contact 0 as a plain integer: a literal 0 would compile a copy of the contact law for it
    out[0] = contact_force(effects, horn_u - u[0], horn_v - p_right, k[0], d0[0], lam, plastic, first, record)
    for j in range(1, n):
        p_left, p_right = p_right, v[j] + dt_predict * a[j]
        out[j] = contact_force(effects, u[j - 1] - u[j], p_left - p_right, k[j], d0[j], lam, plastic, j, record)
    out[n] = contact_force(effects, u[n - 1], p_right, k[n], d0[n], lam, plastic, n, record)


@njit(cache=True, nogil=True, error_model="numpy")
def accelerations(effects, force, v, chain, a):  # noqa: ANN001, ANN201
    """a_i = (F_{i-1} - F_i - holder force at v_i) / m from the N+1 contact forces."""
    inverse_mass, holder = chain.inverse_mass, chain.holder
    drag, friction, inverse_slip = holder[0], holder[1], 1.0 / holder[2]
    for i in range(a.shape[0]):
        holder_i = holder_force(effects, v[i], drag, friction, inverse_slip)
        a[i] = (force[i] - force[i + 1] - holder_i) * inverse_mass


@njit(cache=True, nogil=True, error_model="numpy")
def derivative_at_tip(effects, horn_u, horn_v, y, chain, force, out, u, v):  # noqa: ANN001, ANN201
    """out = dy/dt at the state y = [u_1..u_N, v_1..v_N] with the tip at (horn_u [m], horn_v [m/s]); `force`
    receives the N+1 contact forces. The right-hand side of the general integrators: it reads the contacts'
    plastic history in `chain` and never moves it (the integrators move it after each accepted step).

    u, v are scratch arrays of N (copying into scratch arrays is three times faster than slicing y for short chains).
    """
    n = u.shape[0]
    for i in range(n):
        u[i] = y[i]
        v[i] = y[n + i]
    contact_forces(effects, u, v, v, horn_u, horn_v, chain, 0.0, force, False)
    inv_m, holder = chain.inverse_mass, chain.holder
    drag, friction, inverse_slip = holder[0], holder[1], 1.0 / holder[2]
    for i in range(n):
        out[i] = v[i]
        holder_i = holder_force(effects, v[i], drag, friction, inverse_slip)
        out[n + i] = (force[i] - force[i + 1] - holder_i) * inv_m


@njit(cache=True, nogil=True, error_model="numpy")
def derivative(effects, t, y, schedule, chain, force, out, u, v):  # noqa: ANN001, ANN201
    """`derivative_at_tip` with the tip of the drive `schedule` at time t [s] (`drive.drive_at`)."""
    hu, hv = drive_at(t, schedule)
    derivative_at_tip(effects, hu, hv, y, chain, force, out, u, v)


@njit(cache=True, nogil=True, error_model="numpy")
def record_plastic_history(effects, horn_u, y, chain):  # noqa: ANN001, ANN201
    """Move the plastic history of `chain` to the state y = [u, v] (2N) with the tip at horn_u [m]: the general
    integrators call it after each accepted step (their stages only read the history)."""
    k, d0, plastic = chain.stiffness, chain.static_overlap, chain.plastic
    n = k.shape[0] - 1
    for j in range(n + 1):
        left = horn_u if j == 0 else y[j - 1]
        right = 0.0 if j == n else y[j]
        d = left - right
        if effects & PRECOMPRESSION:
            d += d0[j]
        plastic_law(effects, d, k[j], plastic, j, True)  # the one place the history moves; its force is not needed here


@njit(cache=True, nogil=True, error_model="numpy")
def sampled_forces(effects, u, v, horn_u, horn_v, chain, force):  # noqa: ANN001, ANN201
    """The contact forces F [N] into force (T x N+1) for output samples u, v (T x N) and the tip (T), in time order,
    the plastic history of `chain` moving sample by sample: `sampled_contact_terms`' forces without its energies
    (the general methods' output grid; called from Python, compiled once for every effect set)."""
    k, d0, lam, plastic = chain.stiffness, chain.static_overlap, chain.damping, chain.plastic
    n = u.shape[1]
    for s in range(u.shape[0]):
        for j in range(n + 1):
            left_u, left_v = (horn_u[s], horn_v[s]) if j == 0 else (u[s, j - 1], v[s, j - 1])
            right_u, right_v = (0.0, 0.0) if j == n else (u[s, j], v[s, j])
            force[s, j] = contact_force(effects, left_u - right_u, left_v - right_v, k[j], d0[j], lam, plastic, j,
                                        True)  # fmt: skip


@njit(cache=True, nogil=True, error_model="numpy")
def sampled_contact_terms(effects, u, v, horn_u, horn_v, chain, force, elastic, stored, plastic_loss):  # noqa: ANN001, ANN201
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
    elastic_effects = effects & (PRECOMPRESSION | PLASTICITY)  # the law without its damping terms
    n = u.shape[1]
    for s in range(u.shape[0]):
        total_stored, total_loss = 0.0, 0.0
        for j in range(n + 1):
            left_u, left_v = (horn_u[s], horn_v[s]) if j == 0 else (u[s, j - 1], v[s, j - 1])
            right_u, right_v = (0.0, 0.0) if j == n else (u[s, j], v[s, j])
            # The elastic part is read before this sample moves the history.
            elastic[s, j] = contact_force(elastic_effects, left_u - right_u, 0.0, k[j], d0[j], 0.0, plastic, j, False)
            force[s, j] = contact_force(effects, left_u - right_u, left_v - right_v, k[j], d0[j], lam, plastic, j,
                                        True)  # fmt: skip
            d = left_u - right_u + (d0[j] if effects & PRECOMPRESSION else 0.0)
            if effects & PLASTICITY:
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
def holder_power(effects, v, chain, out):  # noqa: ANN001, ANN201
    """out[s] = sum_i v_i (c v_i + F_c tanh(v_i / v_r)) [W]: the power the holder takes from the spheres, v (T x N)."""
    holder = chain.holder
    drag, friction, inverse_slip = holder[0], holder[1], 1.0 / holder[2]
    for s in range(v.shape[0]):
        acc = 0.0
        for i in range(v.shape[1]):
            acc += v[s, i] * holder_force(effects, v[s, i], drag, friction, inverse_slip)
        out[s] = acc


def scipy_rhs(schedule: np.ndarray, chain: KernelChain, effects: EffectSet) -> Callable:
    """f(t, y) for scipy's integrators (a Python callback around the compiled derivative).

    Called from Python, `derivative` sees the code as a plain integer (compiled once for every effect set,
    the effects' branches taken at run time): scipy's own step loop costs far more than those branches.
    """
    n = len(chain.stiffness) - 1
    force, u, v = np.zeros(n + 1), np.zeros(n), np.zeros(n)
    code = effects.code

    def f(t: float, y: np.ndarray) -> np.ndarray:
        out = np.empty_like(y)
        derivative(code, t, y, schedule, chain, force, out, u, v)
        return out

    return f

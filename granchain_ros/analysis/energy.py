"""Energy bookkeeping of a run, computed from its output alone (independent of the integrator).

Mechanical energy: kinetic (1/2) m sum v_i^2 plus the elastic energy stored in the contacts,
(2/5) k_j delta_j^(5/2) per closed contact (with `plasticity`, (2/5) k_p (delta - delta_p)^(5/2)
on the unloading curve, physics.contact). Work done by the horn: integral of F_0 v_tip dt with F_0
the horn contact force (elastic plus damping). Dissipated by the contacts' damping: integral of
sum_j (F_j - F_j elastic) (v_{j-1} - v_j) dt, which is lambda dv^2 H(delta) without
`nontensile_damping` and less where the clipped force does not pull. Dissipated plastically: the
loading work of each contact past yield less what its unloading gives back, a function of its
largest overlap (`kernels.sampled_contact_terms`, the contact law of the kernels themselves, its
history followed on the output samples: the output must resolve the peaks). Taken by the holder:
integral of sum_i v_i (c v_i + F_c tanh(v_i / v_r)) dt. Integrals by the trapezoid rule.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import cumulative_trapezoid

from ..physics.contact import ChainConstants, relative_velocities
from ..physics.model import EffectSet, holder_power, sampled_contact_terms


def _effects(constants: ChainConstants) -> EffectSet:
    """The effects the constants carry (an effect with no constants, nontensile_damping, shows in the forces)."""
    return EffectSet(
        contact_damping=constants.damping != 0.0,
        precompression=bool(np.any(constants.static_overlap != 0.0)),
        nontensile_damping=constants.nontensile_damping,
        plasticity=constants.yield_overlap is not None,
        holder_friction=constants.holder_drag != 0.0 or constants.holder_friction != 0.0,
    )


def contact_terms(
    u: np.ndarray, v: np.ndarray, horn_u: np.ndarray, horn_v: np.ndarray, constants: ChainConstants
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(force [N] T x N+1, its elastic part [N] T x N+1, stored elastic energy [J] T, plastic loss [J] T)."""
    t_count, n = u.shape
    force, elastic = np.empty((t_count, n + 1)), np.empty((t_count, n + 1))
    stored, plastic = np.empty(t_count), np.empty(t_count)
    sampled_contact_terms(_effects(constants).code, np.ascontiguousarray(u), np.ascontiguousarray(v),
                          np.ascontiguousarray(horn_u, dtype=float), np.ascontiguousarray(horn_v, dtype=float),
                          constants.arrays(), force, elastic, stored, plastic)  # fmt: skip
    return force, elastic, stored, plastic


def mechanical_energy(u: np.ndarray, v: np.ndarray, horn_u: np.ndarray, constants: ChainConstants) -> np.ndarray:
    """Kinetic plus elastic contact energy of the chain at each sample [J]."""
    stored = contact_terms(u, v, horn_u, np.zeros(len(horn_u)), constants)[2]
    return 0.5 * constants.mass * (v**2).sum(axis=1) + stored


@dataclass(frozen=True)
class EnergyBalance:
    energy: np.ndarray  # J, mechanical energy at each sample
    work: np.ndarray  # J, cumulative work done by the horn
    dissipated: np.ndarray  # J, cumulative energy dissipated by contact damping
    plastic: np.ndarray | None = None  # J, energy dissipated plastically in the contacts so far (plasticity)
    holder: np.ndarray | None = None  # J, cumulative work of the holder's drag and friction (holder_friction)

    @property
    def residual(self) -> np.ndarray:
        """work - (energy - energy[0]) - dissipated - plastic - holder [J]; zero for an exact solution."""
        lost = self.dissipated.copy()
        for part in (self.plastic, self.holder):
            if part is not None:
                lost += part - part[0]
        return self.work - (self.energy - self.energy[0]) - lost


def energy_balance(
    t: np.ndarray, u: np.ndarray, v: np.ndarray, horn_u: np.ndarray, horn_v: np.ndarray, constants: ChainConstants
) -> EnergyBalance:
    """Energy, horn work and the dissipations of a run's output, integrated with the trapezoid rule."""
    force, elastic, stored, plastic = contact_terms(u, v, horn_u, horn_v, constants)
    dv = relative_velocities(v, horn_v)
    power_in = force[:, 0] * horn_v
    power_lost = ((force - elastic) * dv).sum(axis=1)
    effects = _effects(constants)
    holder = None
    if effects.holder_friction:
        power = np.empty(len(t))
        holder_power(effects.code, np.ascontiguousarray(v), constants.arrays(), power)
        holder = cumulative_trapezoid(power, t, initial=0.0)
    return EnergyBalance(
        energy=0.5 * constants.mass * (v**2).sum(axis=1) + stored,
        work=cumulative_trapezoid(power_in, t, initial=0.0),
        dissipated=cumulative_trapezoid(power_lost, t, initial=0.0),
        plastic=plastic if effects.plasticity else None,
        holder=holder,
    )

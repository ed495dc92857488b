"""Hertzian contact constants of the chain: the paper's Eqs. 3 and 4, and those of the effects beyond it.

Contacts are numbered j = 0 .. N: contact 0 is horn face / sphere 1, contact j is
sphere j / sphere j+1, contact N is sphere N / end wall. The force at contact j is
F_j = k_j * delta_j^1.5 for overlap delta_j > 0 and zero otherwise.

With `plasticity` a contact follows C. Thornton, "Coefficient of restitution for collinear
collisions of elastic-perfectly plastic spheres", J. Appl. Mech. 64, 383-386 (1997): Hertz up to
the yield overlap delta_y = (pi p_y / 2E*)^2 R*, where the peak pressure reaches the limiting
pressure p_y (Eq. 4 there); past it linear loading F = F_y + pi p_y R* (delta - delta_y) (Eq. 6);
unloading from the largest overlap delta* (force F*) is Hertzian with the enlarged radius
R_p = R* F_Hertz(delta*) / F* (Eqs. 8-9: the contact radius a* = sqrt(R* delta*) of the loaded
contact carries F* = 4 E* a*^3 / 3 R_p) about the residual overlap delta_p, with
delta* - delta_p = a*^2 / R_p (Eq. 10): F = (4/3) E* sqrt(R_p) (delta - delta_p)^1.5. In the
chain's constants: k_p = k sqrt(R_p / R*) = F* / (delta* - delta_p)^1.5 and
delta* - delta_p = F* / (k sqrt(delta*)). p_y is YIELD_ONSET x the smaller yield strength of the
two bodies (physics.materials); a contact whose bodies have none never yields.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numba import njit

from .materials import Material
from .scene import Scene

#: Rows of the per-contact plasticity array (KernelChain.plastic, PLASTIC_ROWS x N+1). The first three
#: are constants, the last three the contact's history, updated in place by the kernels.
YIELD_OVERLAP, YIELD_FORCE, PLASTIC_SLOPE, MAX_OVERLAP, UNLOADING_STIFFNESS, RESIDUAL_OVERLAP = range(6)
PLASTIC_ROWS = 6


def flat_contact_modulus(sphere: Material, flat: Material) -> float:
    """theta for a sphere on a flat (Eq. 3): 1/theta = (1-nu_f^2)/E_f + (1-nu_s^2)/E_s [Pa]."""
    return 1.0 / (1.0 / flat.plane_modulus + 1.0 / sphere.plane_modulus)


@dataclass(frozen=True)
class ChainConstants:
    """Everything the integrators need from a scene, in SI units."""

    mass: float  # kg, one sphere
    stiffness: np.ndarray  # N/m^1.5, k_j for the N+1 contacts
    static_overlap: np.ndarray  # m, delta_0j for the N+1 contacts (zeros without precompression)
    damping: float  # N s/m, lambda (0 without contact_damping)
    #: m, delta_y of the N+1 contacts (inf: never yields; all inf without plasticity)
    yield_overlap: np.ndarray | None = None
    yield_pressure: np.ndarray | None = None  # Pa, p_y of the N+1 contacts (inf: never yields)
    contact_radius: np.ndarray | None = None  # m, R* of the N+1 contacts
    holder_drag: float = 0.0  # N s/m, c of the holder on each sphere (0 without holder_friction)
    holder_friction: float = 0.0  # N, F_c of the holder (0 without holder_friction)
    slip_velocity: float = 1.0e-4  # m/s, v_r of F_c tanh(v / v_r)
    nontensile_damping: bool = False  # the contact force is clipped at 0 (nontensile_damping)

    @property
    def spheres(self) -> int:
        return len(self.stiffness) - 1

    def plastic_constants(self) -> np.ndarray:
        """The PLASTIC_ROWS x N+1 array of `KernelChain.plastic`: constants, and the history of a chain at rest."""
        n1 = len(self.stiffness)
        out = np.empty((PLASTIC_ROWS, n1))
        dy = np.full(n1, np.inf) if self.yield_overlap is None else self.yield_overlap
        p_y = np.full(n1, np.inf) if self.yield_pressure is None else self.yield_pressure
        radius = np.ones(n1) if self.contact_radius is None else self.contact_radius
        finite = np.isfinite(dy)
        out[YIELD_OVERLAP] = dy
        out[YIELD_FORCE] = np.where(finite, self.stiffness * np.where(finite, dy, 0.0) ** 1.5, np.inf)
        out[PLASTIC_SLOPE] = np.where(finite, np.pi * np.where(finite, p_y, 0.0) * radius, 0.0)
        out[MAX_OVERLAP] = self.static_overlap
        out[UNLOADING_STIFFNESS] = self.stiffness
        out[RESIDUAL_OVERLAP] = 0.0
        for j in np.flatnonzero(self.static_overlap > dy):  # a precompression past yield: on its unloading curve
            out[UNLOADING_STIFFNESS, j], out[RESIDUAL_OVERLAP, j] = unloading_curve(
                self.stiffness[j], out[YIELD_OVERLAP, j], out[YIELD_FORCE, j], out[PLASTIC_SLOPE, j],
                self.static_overlap[j])  # fmt: skip
        return out

    def arrays(self) -> KernelChain:
        """The constants as the compiled kernels take them, with a fresh contact history (a chain at rest)."""
        holder = np.array([self.holder_drag, self.holder_friction, self.slip_velocity])
        return KernelChain(self.stiffness, self.static_overlap, self.damping, 1.0 / self.mass,
                           self.plastic_constants(), holder)  # fmt: skip


class KernelChain(NamedTuple):
    """The chain's constants in one argument of the compiled kernels (numba reads a NamedTuple natively),
    with the contacts' plastic history: rows MAX_OVERLAP.. of `plastic`, which the kernels update in place
    (each run, stepper and batch member has its own, from `ChainConstants.arrays`)."""

    stiffness: np.ndarray  # N/m^1.5, k_j of the N+1 contacts
    static_overlap: np.ndarray  # m, delta_0j
    damping: float  # N s/m, lambda
    inverse_mass: float  # 1/kg
    #: PLASTIC_ROWS x N+1: delta_y [m], F_y [N], pi p_y R* [N/m]; history delta* [m], k_p [N/m^1.5], delta_p [m]
    plastic: np.ndarray
    holder: np.ndarray  # 3: drag c [N s/m], Coulomb friction F_c [N], slip velocity v_r [m/s]


@njit(cache=True, nogil=True, error_model="numpy")
def unloading_curve(stiffness, yield_overlap, yield_force, plastic_slope, max_overlap):  # noqa: ANN001, ANN201
    """(k_p [N/m^1.5], delta_p [m]) of Thornton's Hertzian unloading from the largest overlap delta* [m].

    F* = F_y + pi p_y R* (delta* - delta_y); delta* - delta_p = F* / (k sqrt(delta*)); k_p = F* / (delta* -
    delta_p)^1.5. Below yield (delta* <= delta_y) it is Hertz itself: (k, 0).
    """
    if max_overlap <= yield_overlap:
        return stiffness, 0.0
    f_max = yield_force + plastic_slope * (max_overlap - yield_overlap)
    elastic = f_max / (stiffness * math.sqrt(max_overlap))
    return f_max / (elastic * math.sqrt(elastic)), max_overlap - elastic


def plastic_loading_overlap(force: np.ndarray, stiffness: np.ndarray, yield_overlap: np.ndarray,
                            yield_pressure: np.ndarray, radius: np.ndarray) -> np.ndarray:  # fmt: skip
    """Overlap [m] at which a static force [N] is carried on the loading curve (Hertz, then Thornton's line)."""
    hertz = (force / stiffness) ** (2.0 / 3.0)
    with np.errstate(invalid="ignore"):
        yield_force = stiffness * yield_overlap**1.5
        plastic = yield_overlap + (force - yield_force) / (np.pi * yield_pressure * radius)
    return np.where(hertz > yield_overlap, plastic, hertz)


def sphere_mass(radius: float, density: float) -> float:
    """m = 4/3 pi R^3 rho [kg]."""
    return 4.0 / 3.0 * math.pi * radius**3 * density


def contact_coefficients(scene: Scene) -> tuple[float, float, float]:
    """(horn-sphere, sphere-sphere, sphere-wall) Hertz coefficients [N/m^1.5] of Eq. 2.

    horn: 4 sqrt(R)/3 theta_l; sphere-sphere: sqrt(2R)/3 theta_m; wall: 4 sqrt(R)/3 theta_r.
    """
    r = scene.radius
    theta_l = flat_contact_modulus(scene.sphere_material, scene.horn_material)
    theta_m = scene.sphere_material.plane_modulus
    theta_r = flat_contact_modulus(scene.sphere_material, scene.wall_material)
    return (
        4.0 * math.sqrt(r) / 3.0 * theta_l,
        math.sqrt(2.0 * r) / 3.0 * theta_m,
        4.0 * math.sqrt(r) / 3.0 * theta_r,
    )


def static_overlaps(force: float, stiffness: np.ndarray) -> np.ndarray:
    """Mutual approach under a static force F0 (Eq. 4): delta_0 = (F0 / k)^(2/3) [m]."""
    return (force / np.asarray(stiffness, dtype=float)) ** (2.0 / 3.0)


def _yield_pressure(*materials: Material) -> float:
    """p_y [Pa] of a contact: the onset of yield of the softer body (inf when neither has a yield strength)."""
    pressures = [m.yield_pressure for m in materials if m.yield_pressure is not None]
    return min(pressures) if pressures else math.inf


def contact_moduli(scene: Scene) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """E* [Pa], R* [m] and p_y [Pa] of the N+1 contacts (horn, sphere-sphere, wall): F = (4/3) E* sqrt(R*) delta^1.5."""
    n, r, sphere = scene.spheres, scene.radius, scene.sphere_material
    modulus = np.full(n + 1, sphere.plane_modulus / 2.0)
    radius = np.full(n + 1, r / 2.0)
    pressure = np.full(n + 1, _yield_pressure(sphere))
    modulus[0], radius[0], pressure[0] = flat_contact_modulus(sphere, scene.horn_material), r, _yield_pressure(
        sphere, scene.horn_material)  # fmt: skip
    modulus[n], radius[n], pressure[n] = flat_contact_modulus(sphere, scene.wall_material), r, _yield_pressure(
        sphere, scene.wall_material)  # fmt: skip
    return modulus, radius, pressure


def chain_constants(scene: Scene) -> ChainConstants:
    """The masses, contact stiffnesses and static overlaps of a scene's chain, and its effects' constants."""
    k_horn, k_chain, k_wall = contact_coefficients(scene)
    n = scene.spheres
    stiffness = np.full(n + 1, k_chain)
    stiffness[0] = k_horn
    stiffness[n] = k_wall
    plastic = {}
    if scene.has("plasticity"):
        modulus, radius, pressure = contact_moduli(scene)
        yield_overlap = (np.pi * pressure / (2.0 * modulus)) ** 2 * radius  # Thornton's delta_y (inf: never)
        plastic = {"yield_overlap": yield_overlap, "yield_pressure": pressure, "contact_radius": radius}
    if scene.has("precompression"):
        force = np.full(n + 1, scene.precompression)
        overlap = (plastic_loading_overlap(force, stiffness, plastic["yield_overlap"], plastic["yield_pressure"],
                                           plastic["contact_radius"]) if plastic
                   else static_overlaps(scene.precompression, stiffness))  # fmt: skip
    else:
        overlap = np.zeros(n + 1)
    return ChainConstants(
        mass=sphere_mass(scene.radius, scene.sphere_material.density),
        stiffness=stiffness,
        static_overlap=overlap,
        damping=scene.damping if scene.has("contact_damping") else 0.0,
        holder_drag=scene.holder_drag,
        holder_friction=scene.holder_friction,
        slip_velocity=scene.slip_velocity,
        nontensile_damping=scene.has("nontensile_damping"),
        **plastic,
    )


def overlaps(u: np.ndarray, horn_u: np.ndarray, constants: ChainConstants) -> np.ndarray:
    """delta_j (T x N+1) [m]: horn contact, sphere contacts, wall contact, for displacements u (T x N)."""
    t_count = u.shape[0]
    left = np.concatenate([horn_u[:, None], u], axis=1)
    right = np.concatenate([u, np.zeros((t_count, 1))], axis=1)
    return constants.static_overlap[None, :] + left - right


def relative_velocities(v: np.ndarray, horn_v: np.ndarray) -> np.ndarray:
    """v_{j-1} - v_j (T x N+1) [m/s] across each contact."""
    t_count = v.shape[0]
    left = np.concatenate([horn_v[:, None], v], axis=1)
    right = np.concatenate([v, np.zeros((t_count, 1))], axis=1)
    return left - right

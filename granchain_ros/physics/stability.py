"""Where a run can be trusted: the explicit integrators' step limit and the range of Hertz theory.

Step limit. The stiffest contact is the horn face (largest k); at an overlap delta its
linearised stiffness is k_lin = 1.5 k delta^0.5, and a sphere held by two such contacts
oscillates at up to w_max = 2 sqrt(k_lin / m). The largest overlap to expect is the static
one plus the compression of a head-on hit at twice the horn's peak velocity (a reflected
wave meeting the horn): (2/5) k d^2.5 = (1/2) m (2 A w)^2. Velocity Verlet is stable for
dt w_max < 2, RK4 for dt w_max < 2.78; a scene beyond the limit is refused with the limit
in the message, one beyond half the limit gets a warning.

With `plasticity` the overlap to expect is that of the elastic-plastic loading curve (softer past
yield: larger), and the stiffness of the unloading from it, 1.5 k_p (delta* - delta_p)^0.5 =
1.5 k sqrt(delta*), is the Hertz stiffness at delta*: the same w_max formula at that overlap. With
`holder_friction` the holder adds the rate gamma = (c + F_c / v_r) / m (the drag and the largest
slope of the regularised Coulomb force). Velocity Verlet, whose velocity-dependent forces use the
predicted velocity v_n + dt a_n, is stable for dt gamma < 1 on pure drag and for
dt (w_max + 2 gamma) < 2 on the damped oscillator x'' = -w^2 x - gamma x' (its amplification matrix,
tests/physics/test_effects.py); RK4 for dt (w_max + gamma) < 2.78. The limit is dt < bound / (w_max +
DRAG_WEIGHT gamma).

Hertz range. Hertz's law assumes small strains and elastic material: a run whose overlap
exceeds 1% of the radius, or whose peak contact pressure p0 = (2 E*/pi) sqrt(delta/R*)
exceeds the onset of yield of a material with a known yield strength (1.6 Y), is flagged. With
`plasticity` the yield is modelled (Thornton's contacts): the flags then say, per contact type, the
largest overlap against the yield overlap delta_y, the permanent dent it leaves (the residual overlap
delta_p of Thornton's unloading from it) and how many contacts yielded (`yield_report`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..base.errors import SceneError
from .contact import PLASTIC_SLOPE, YIELD_FORCE, chain_constants, flat_contact_modulus, unloading_curve
from .materials import YIELD_ONSET
from .scene import Scene
from .solver import Solver

#: dt * w_max at which each fixed-step method becomes unstable.
STABILITY_BOUND = {"verlet": 2.0, "rk4": 2.78}
#: Largest overlap, as a fraction of the radius, where the run is taken as within Hertz theory.
MAX_OVERLAP_FRACTION = 0.01
#: Weight of the holder's rate gamma against w_max in the step limit of each fixed-step method (see above).
DRAG_WEIGHT = {"verlet": 2.0, "rk4": 1.0}


@dataclass(frozen=True)
class StepLimit:
    expected_overlap: float  # m
    max_angular_frequency: float  # rad/s
    dt_limit: float | None  # s; None for the adaptive methods
    holder_rate: float = 0.0  # 1/s, gamma = (c + F_c / v_r) / m of holder_friction

    def describe(self) -> str:
        holder = f", holder rate {self.holder_rate:.3g} 1/s" if self.holder_rate else ""
        return (f"stability limit dt < {self.dt_limit:.3g} s (stiffest contact at the expected overlap "
                f"{self.expected_overlap:.3g} m: w_max = {self.max_angular_frequency:.3g} rad/s{holder})")  # fmt: skip


def hit_overlap(energy: float, stiffness: float, yield_overlap: float = math.inf) -> float:
    """Overlap [m] at which a contact has taken up `energy` [J]: Hertz, (2/5) k d^2.5 = energy, below the yield
    overlap; past it Thornton's loading curve, whose work is (2/5) F_y d_y (1 + 5/2 z + 15/8 z^2) at
    d = d_y (1 + z)."""
    hertz = (2.5 * energy / stiffness) ** 0.4 if energy > 0 else 0.0
    if hertz <= yield_overlap:
        return hertz
    ratio = energy / (0.4 * stiffness * yield_overlap**2.5)
    z = (-2.5 + math.sqrt(6.25 - 7.5 * (1.0 - ratio))) / 3.75
    return yield_overlap * (1.0 + z)


def step_limit(scene: Scene, solver: Solver | None = None) -> StepLimit:
    """The explicit step limit of `solver`'s method (default: the scene file's) at the largest overlap to expect."""
    solver = solver or scene.default_solver
    c = chain_constants(scene)
    hit_velocity = 2.0 * scene.drive.amplitude * scene.drive.angular_frequency
    energy = 0.5 * c.mass * hit_velocity**2
    yield_overlap = c.yield_overlap if c.yield_overlap is not None else np.full(len(c.stiffness), math.inf)
    k_lin, overlap = 0.0, 0.0
    for k, d_y, d0 in zip(c.stiffness, yield_overlap, c.static_overlap, strict=True):  # the stiffest contact wins
        d = float(d0) + hit_overlap(energy, float(k), float(d_y))
        k_j = 1.5 * k * math.sqrt(max(d, 1e-12 * scene.radius))
        if k_j > k_lin:
            k_lin, overlap = k_j, d
    w_max = 2.0 * math.sqrt(k_lin / c.mass)
    rate = (c.holder_drag + c.holder_friction / c.slip_velocity) / c.mass  # 1/s, 0 without holder_friction
    bound = STABILITY_BOUND.get(solver.method)
    dt_limit = None if bound is None else bound / (w_max + DRAG_WEIGHT[solver.method] * rate)
    return StepLimit(overlap, w_max, dt_limit, rate)


def check_step(scene: Scene, solver: Solver | None = None) -> list[str]:
    """Refuse a step beyond the stability limit (SceneError naming solver.dt); warn near it."""
    solver = solver or scene.default_solver
    limit = step_limit(scene, solver)
    if limit.dt_limit is None:
        return []
    if solver.dt >= limit.dt_limit:
        raise SceneError("solver.dt", solver.dt, f"is beyond the {solver.method} {limit.describe()}")
    if solver.dt > 0.5 * limit.dt_limit:
        return [f"solver.dt = {solver.dt:g} s is near the {solver.method} {limit.describe()}"]
    return []


@dataclass(frozen=True)
class ContactYield:
    """How far the contacts of one type (horn, sphere, wall) went past yield in a run with `plasticity`."""

    label: str  # horn, sphere or wall
    largest_overlap: float  # m, the largest overlap of these contacts over the run (precompression included)
    yield_overlap: float  # m, Thornton's delta_y of these contacts (inf: they never yield)
    dent: float  # m, the largest permanent dent: the residual overlap delta_p of the unloading from the largest
    yielded: int  # contacts of this type loaded past delta_y
    contacts: int  # contacts of this type

    @property
    def ratio(self) -> float:
        """The largest overlap over the yield overlap (above 1: yielded)."""
        return self.largest_overlap / self.yield_overlap


#: Samples per chunk of `peak_overlaps` (its temporaries: PEAK_CHUNK x N+1 doubles).
PEAK_CHUNK = 65536


def contact_types(spheres: int) -> list[tuple[str, int | slice]]:
    """(label, index of the N+1 contacts) of the three contact types."""
    return [("horn", 0), ("sphere", slice(1, spheres)), ("wall", spheres)]


def peak_overlaps(scene: Scene, u: np.ndarray, horn_u: np.ndarray) -> np.ndarray:
    """The largest overlap [m] of each of the N+1 contacts over a run's samples u (T x N), horn_u (T)."""
    d0, n = chain_constants(scene).static_overlap, scene.spheres
    out = np.full(n + 1, -np.inf)
    for lo in range(0, len(u), PEAK_CHUNK):  # a chunk of samples at a time: no T x N+1 array of a long run
        uc, hc = u[lo : lo + PEAK_CHUNK], horn_u[lo : lo + PEAK_CHUNK]
        out[0] = max(out[0], float(np.max((d0[0] + hc) - uc[:, 0])))
        out[1:n] = np.maximum(out[1:n], np.max((d0[1:n] + uc[:, :-1]) - uc[:, 1:], axis=0))
        out[n] = max(out[n], float(np.max(d0[n] + uc[:, -1])))
    return out


def yield_report(scene: Scene, u: np.ndarray, horn_u: np.ndarray) -> list[ContactYield]:
    """Per contact type, the largest overlap of a `plasticity` run against the yield overlap, its permanent dent
    and the contacts that yielded (the samples' overlaps: fine output resolves the peaks). Empty without
    plasticity or samples."""
    if len(u) == 0 or not scene.has("plasticity"):
        return []
    c = chain_constants(scene)
    d = peak_overlaps(scene, u, horn_u)
    plastic = c.plastic_constants()
    report = []
    for label, j in contact_types(scene.spheres):
        index = np.atleast_1d(np.arange(scene.spheres + 1)[j])
        if index.size == 0:
            continue
        dents = [unloading_curve(float(c.stiffness[i]), float(c.yield_overlap[i]), float(plastic[YIELD_FORCE, i]),
                                 float(plastic[PLASTIC_SLOPE, i]), float(d[i]))[1] for i in index]  # fmt: skip
        worst = index[int(np.argmax(d[index] / c.yield_overlap[index]))]
        report.append(ContactYield(label, float(d[worst]), float(c.yield_overlap[worst]), float(max(dents)),
                                   int(np.sum(d[index] > c.yield_overlap[index])), int(index.size)))  # fmt: skip
    return report


def yield_flags(report: list[ContactYield]) -> list[str]:
    """The flags of `yield_report`: one per contact type that yielded, and the share of contacts that did."""
    flags = [f"the {y.label} contacts yielded (plasticity): largest overlap {y.largest_overlap:.3g} m, "
             f"{y.ratio:.2f}x the yield overlap {y.yield_overlap:.3g} m; permanent dent {y.dent:.3g} m; "
             f"{y.yielded} of {y.contacts} contacts yielded" for y in report if y.yielded]  # fmt: skip
    if flags:
        total, yielded = sum(y.contacts for y in report), sum(y.yielded for y in report)
        flags.append(f"{yielded} of {total} contacts ({100 * yielded / total:.0f}%) yielded (plasticity)")
    return flags


def hertz_flags(scene: Scene, u: np.ndarray, horn_u: np.ndarray) -> list[str]:
    """Flags for a run's output whose overlaps leave the range of Hertz theory (empty when within it); with
    `plasticity`, the contacts that yielded (`yield_flags`)."""
    if len(u) == 0:
        return []
    d = peak_overlaps(scene, u, horn_u)  # the largest overlap of each contact over the run
    flags = []
    peak = float(np.max(d))
    if peak > MAX_OVERLAP_FRACTION * scene.radius:
        j = int(np.argmax(d))
        flags.append(f"overlap {peak:.3g} m at contact {j} is {100 * peak / scene.radius:.2g}% of the radius "
                     f"(Hertz theory is taken to hold up to {100 * MAX_OVERLAP_FRACTION:g}%)")  # fmt: skip
    if scene.has("plasticity"):
        return flags + yield_flags(yield_report(scene, u, horn_u))  # the yield is modelled: what it did
    r = scene.radius
    sphere = scene.sphere_material
    contacts = [
        ("horn", 0, flat_contact_modulus(sphere, scene.horn_material), r, (sphere, scene.horn_material)),
        ("sphere", slice(1, scene.spheres), sphere.plane_modulus / 2.0, r / 2.0, (sphere,)),
        ("wall", scene.spheres, flat_contact_modulus(sphere, scene.wall_material), r, (sphere, scene.wall_material)),
    ]
    for label, j, modulus, radius, materials in contacts:
        column = d[j]
        if column.size == 0:
            continue
        delta = float(np.max(column))
        if delta <= 0:
            continue
        pressure = 2.0 * modulus / math.pi * math.sqrt(delta / radius)
        for material in materials:
            strength = material.yield_strength
            if strength is not None and pressure > YIELD_ONSET * strength:
                flags.append(f"peak contact pressure {pressure:.3g} Pa at the {label} contact exceeds the onset "
                             f"of yield of {material.name} ({YIELD_ONSET:g} x {strength:.3g} Pa): Hertz's elastic "
                             "law no longer holds there (the plasticity effect models it)")  # fmt: skip
    return flags

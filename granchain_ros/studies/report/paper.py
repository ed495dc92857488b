"""The paper's numbers (Yang et al. 2016) and what they imply for this model's chains."""

from __future__ import annotations

from ...analysis.nesterenko import long_wave_speed
from ...physics import Scene

#: The paper's numbers (Yang et al. 2016): chains, impulse periods, lowest lines, soliton speeds.
PAPER = {
    3: {"period": 27e-6, "k": 2, "eq8": 568.0, "numerical": 444.0},
    6: {"period": 41e-6, "k": 3, "eq8": 674.0, "numerical": 588.0},
    10: {"period": 55e-6, "k": 4, "eq8": 706.0, "numerical": 621.0},
}


def paper_peak_velocity(spheres: int, c: float) -> float:
    """The sphere-1 peak velocity v_m [m/s] that the paper's Eq. 8 speed for this chain implies: Eq. 8 inverted,
    v_m = (V_s / ((16/25)^(1/5) c^(4/5)))^5, for the long-wave speed c [m/s] of the spheres."""
    return (PAPER[spheres]["eq8"] / ((16 / 25) ** 0.2 * c**0.8)) ** 5


def wave_speed(scene: Scene) -> float:
    m = scene.sphere_material
    return long_wave_speed(m.youngs_modulus, m.density, m.poisson_ratio)

"""Elastic constants and yield strengths of the materials a scene can name (SI units)."""

from __future__ import annotations

from dataclasses import dataclass

#: Peak Hertz pressure at the onset of yield, as a multiple of the yield strength Y: p0 = 1.60 Y
#: (von Mises, nu = 0.3; K. L. Johnson, Contact Mechanics, 1985, Sec. 6.2). It is the limiting contact
#: pressure p_y of the `plasticity` effect and the onset that `physics.stability` flags.
YIELD_ONSET = 1.6


@dataclass(frozen=True)
class Material:
    """An isotropic elastic material, elastic-perfectly plastic past its yield strength."""

    name: str
    density: float  # kg/m^3
    youngs_modulus: float  # Pa
    poisson_ratio: float  # 1
    yield_strength: float | None = None  # Pa, uniaxial yield strength Y; None: not known (never yields)

    @property
    def plane_modulus(self) -> float:
        """E / (1 - nu^2) [Pa], the paper's theta_m for a sphere of this material."""
        return self.youngs_modulus / (1.0 - self.poisson_ratio**2)

    @property
    def yield_pressure(self) -> float | None:
        """Peak contact pressure at the onset of yield, YIELD_ONSET x Y [Pa]; None without a yield strength."""
        return None if self.yield_strength is None else YIELD_ONSET * self.yield_strength


MATERIALS: dict[str, Material] = {
    m.name: m
    for m in (
        # The paper's spheres and horn (Sec. III A): density, E, nu; Y of hardened AISI 52100.
        Material("chrome_steel", 7833.0, 201.0e9, 0.30, 2.0e9),
        # The paper's far-end wall / polymer holder.
        Material("acrylic", 1190.0, 2.45e9, 0.35, 0.07e9),
        Material("stainless_steel", 8000.0, 193.0e9, 0.29, 0.5e9),
        Material("brass", 8500.0, 100.0e9, 0.34, 0.2e9),
        Material("aluminium", 2700.0, 70.0e9, 0.33, 0.27e9),
        Material("titanium", 4430.0, 114.0e9, 0.34, 0.88e9),
        Material("tungsten_carbide", 15630.0, 400.0e9, 0.24, 3.0e9),
        Material("ptfe", 2200.0, 0.5e9, 0.46, 0.02e9),
    )
}

"""Elastic constants of the materials a scene can name (SI units)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Material:
    """An isotropic elastic material."""

    name: str
    density: float  # kg/m^3
    youngs_modulus: float  # Pa
    poisson_ratio: float  # 1

    @property
    def plane_modulus(self) -> float:
        """E / (1 - nu^2) [Pa], the paper's theta_m for a sphere of this material."""
        return self.youngs_modulus / (1.0 - self.poisson_ratio**2)


MATERIALS: dict[str, Material] = {
    m.name: m
    for m in (
        # The paper's spheres and horn (Sec. III A).
        Material("chrome_steel", 7833.0, 201.0e9, 0.30),
        # The paper's far-end wall / polymer holder.
        Material("acrylic", 1190.0, 2.45e9, 0.35),
        Material("stainless_steel", 8000.0, 193.0e9, 0.29),
        Material("brass", 8500.0, 100.0e9, 0.34),
        Material("aluminium", 2700.0, 70.0e9, 0.33),
        Material("titanium", 4430.0, 114.0e9, 0.34),
        Material("tungsten_carbide", 15630.0, 400.0e9, 0.24),
        Material("ptfe", 2200.0, 0.5e9, 0.46),
    )
}

"""The integration methods, one module each, and the one registry of them (as scipy's `integrate/_ivp` lays out its
solvers): `METHODS` is the one list of method names, which the solver's checks, `simulate`'s driver loop, the
command line's help and docs/accuracy.md read.

A method is an `Integration` (methods.base) in a module of this package and one line of `METHODS`; it takes its
right-hand side, contact law and holder force from the shared model (physics.model), so a new method touches no
effect and a new effect touches no method (docs/methods.md).
"""

from __future__ import annotations

from importlib import import_module
from typing import NamedTuple


class Method(NamedTuple):
    """One registry line: the method's name, whether it steps at a fixed dt (else it is adaptive, set by rtol),
    the module of this package and the `Integration` class that run it, and what it is, in a few words."""

    name: str
    fixed_step: bool
    module: str
    integration_class: str
    summary: str

    @property
    def integration(self) -> type:
        """The method's `Integration` class (methods.base), its module imported on first use: the registry imports
        nothing, so the solver's checks can read it without an import cycle, and scipy loads only for its methods."""
        return getattr(import_module(f"{__name__}.{self.module}"), self.integration_class)


METHODS: dict[str, Method] = {
    m.name: m
    for m in (
        Method("verlet", True, "verlet", "VerletIntegration", "velocity Verlet, 2nd order: the paper's method"),
        Method("rk4", True, "rk4", "RK4Integration", "classic Runge-Kutta, 4th order"),
        Method(
            "dopri5", False, "dormand_prince", "Dopri5Integration", "Dormand-Prince 5(4), adaptive, with contact events"
        ),  # fmt: skip
        Method(
            "dop853",
            False,
            "dormand_prince",
            "Dop853Integration",
            "Dormand-Prince 8(5,3), adaptive, with contact events and 7th-order dense output",
        ),  # fmt: skip
        Method("scipy_dop853", False, "scipy_methods", "ScipyIntegration", "scipy's DOP853 on the compiled model"),
        Method("scipy_lsoda", False, "scipy_methods", "ScipyIntegration", "scipy's LSODA on the compiled model"),
        Method("scipy_radau", False, "scipy_methods", "ScipyIntegration", "scipy's Radau on the compiled model"),
    )
}
#: The method names, in the registry's order, and those of the fixed-step and the adaptive methods.
METHOD_NAMES: tuple[str, ...] = tuple(METHODS)
FIXED_STEP_METHODS: tuple[str, ...] = tuple(name for name, m in METHODS.items() if m.fixed_step)
ADAPTIVE_METHODS: tuple[str, ...] = tuple(name for name, m in METHODS.items() if not m.fixed_step)

"""Solvers: the algorithm a scene is integrated with, apart from the scene (the problem).

A `Solver` names a method and its settings: the step of a fixed-step method, the relative
tolerance of an adaptive one, or an accuracy target that `auto` resolves into one of those
(`analysis.accuracy.choose_solver`, never inside `simulate`). A scene file's `solver:`
section is read into a `Solver` (`solver_from_dict`); the scene keeps it as the solver its
file asks for. Scene and solver meet in `time_grid`, which checks that they fit together.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

from ..base.errors import SceneError
from ..base.validation import number
from .methods import ADAPTIVE_METHODS, FIXED_STEP_METHODS
from .methods import METHOD_NAMES as METHODS  # the registry's names; "auto" with an accuracy target picks one

#: The step a scene file gets when its solver section names none [s].
DEFAULT_DT = 1.0e-9
DEFAULT_RTOL = 1.0e-6
#: Adaptive methods' first step when `Solver.at` makes one: this fraction of the output interval.
FIRST_STEP_FRACTION = 0.1
#: The velocity that velocity Verlet's velocity-dependent forces (contact damping, the holder) take at t_{n+1}:
#: `predicted` v_n + dt a_n (granchain's default) or `half_step` v_n + dt/2 a_n (the paper's scheme: the
#: half-step velocity of the kick-drift-kick form).
DAMPING_VELOCITIES = ("predicted", "half_step")


@dataclass(frozen=True)
class Solver:
    """An integration method and its settings.

    `dt` [s] is the step of a fixed-step method and the first step of an adaptive one;
    `rtol` applies to the adaptive methods; `accuracy` is the target relative L2 error of the
    output that method "auto" is resolved for; `damping_velocity` (verlet only, `DAMPING_VELOCITIES`)
    the velocity its damping and holder forces take.
    """

    method: str = "verlet"
    dt: float = DEFAULT_DT
    rtol: float = DEFAULT_RTOL
    accuracy: float | None = None
    damping_velocity: str = "predicted"

    @property
    def half_step(self) -> bool:
        """Verlet's velocity-dependent forces take the half-step velocity v_n + dt/2 a_n (the paper's scheme)."""
        return self.damping_velocity == "half_step"

    @property
    def fixed_step(self) -> bool:
        return self.method in FIXED_STEP_METHODS

    @property
    def setting(self) -> float:
        """What a work-precision ladder varies: dt [s] for a fixed-step method, rtol for an adaptive one."""
        return self.dt if self.fixed_step else self.rtol

    @classmethod
    def at(cls, method: str, setting: float, output_interval: float) -> Solver:
        """`method` at `setting` (dt [s] of a fixed-step method, rtol of an adaptive one).

        Adaptive methods start with a step of a tenth of the output interval [s]. A fixed
        step that does not divide the output interval is a ValueError (ladders skip it).
        """
        if method in FIXED_STEP_METHODS:
            every = round(output_interval / setting)
            if every < 1 or abs(every * setting - output_interval) > 1e-9 * output_interval:
                raise ValueError(f"dt = {setting:g} s does not divide the output interval {output_interval:g} s")
            return cls(method, dt=setting)
        if method in ADAPTIVE_METHODS:
            return cls(method, dt=output_interval * FIRST_STEP_FRACTION, rtol=setting)
        raise ValueError(f"unknown method {method!r}")

    def describe(self) -> str:
        """ "verlet, dt 1e-09 s" or "dopri5, rtol 1e-08"."""
        if self.method == "auto":
            return f"auto for relative L2 {self.accuracy:g}"
        if self.half_step:
            return f"{self.method}, dt {self.dt:g} s, half-step damping velocity"
        return f"{self.method}, dt {self.dt:g} s" if self.fixed_step else f"{self.method}, rtol {self.rtol:g}"

    def to_dict(self) -> dict[str, Any]:
        """The solver as a scene file's `solver:` section."""
        if self.method == "auto":
            return {"method": "auto", "dt": self.dt, "accuracy": self.accuracy}
        section: dict[str, Any] = {"method": self.method, "dt": self.dt}
        if not self.fixed_step:
            section["rtol"] = self.rtol
        if self.half_step:
            section["damping_velocity"] = self.damping_velocity
        return section


def solver_from_dict(section: Mapping[str, Any]) -> Solver:
    """A checked `Solver` from a scene file's `solver:` section (keys method, dt, rtol, accuracy)."""
    accuracy = None
    if section.get("accuracy") is not None:
        accuracy = number(section["accuracy"], "solver.accuracy", "(relative L2 error)", 0.0, 1.0)
    method = section.get("method", "auto" if accuracy is not None else "verlet")
    if method not in METHODS and not (method == "auto" and accuracy is not None):
        allowed = ", ".join(METHODS) + " (or auto, with solver.accuracy)"
        raise SceneError("solver.method", method, f"must be one of {allowed}")
    if accuracy is not None and method != "auto":
        raise SceneError(
            "solver.accuracy", accuracy, "picks the method itself: leave solver.method out or set it to auto"
        )
    rtol = DEFAULT_RTOL
    if section.get("rtol") is not None:
        if method not in ADAPTIVE_METHODS:
            raise SceneError(
                "solver.rtol", section["rtol"], f"applies to the adaptive methods {', '.join(ADAPTIVE_METHODS)}"
            )
        rtol = number(section["rtol"], "solver.rtol", "", 1e-14, 1.0)
    dt = number(section.get("dt", DEFAULT_DT), "solver.dt", "s", 0.0, 1.0e-3)
    damping_velocity = section.get("damping_velocity", "predicted")
    if damping_velocity not in DAMPING_VELOCITIES:
        raise SceneError("solver.damping_velocity", damping_velocity, f"must be one of {', '.join(DAMPING_VELOCITIES)}")
    if damping_velocity != "predicted" and method != "verlet":
        raise SceneError("solver.damping_velocity", damping_velocity,
                         "applies to verlet (other methods take the forces at their stages' velocities)")  # fmt: skip
    return Solver(method=method, dt=dt, rtol=rtol, accuracy=accuracy, damping_velocity=damping_velocity)


@dataclass(frozen=True)
class TimeGrid:
    """Where a scene and a solver meet: the steps taken and the output samples written.

    Output sample k is at t_k = k * every * dt; a fixed-step method takes `steps` steps and
    writes every `every`-th; an adaptive method writes the same samples from its continuous
    extension.
    """

    dt: float  # s: the step (fixed-step methods) or the first step (adaptive)
    steps: int  # steps of dt that cover the scene's duration
    every: int  # steps per output sample

    @property
    def samples(self) -> int:
        """Output samples, the t = 0 sample included."""
        return self.steps // self.every + 1

    @property
    def output_interval(self) -> float:
        """Time between output samples [s]."""
        return self.dt * self.every

    def sample_times(self):  # noqa: ANN201 - numpy array
        """t_k [s] of every output sample."""
        import numpy as np

        return np.arange(self.samples) * self.output_interval


def time_grid(duration: float, output_interval: float, solver: Solver) -> TimeGrid:
    """The grid of a scene's `duration` and `output_interval` [s] integrated by `solver`, checked.

    The step must divide the output interval by a whole number and the duration must hold at
    least one step; each failure is a SceneError naming solver.dt.
    """
    if solver.method == "auto":
        raise SceneError(
            "solver.method", "auto", "must be resolved to a method first (analysis.accuracy.choose_solver)"
        )
    dt = solver.dt
    every = round(output_interval / dt)
    if every < 1 or abs(every * dt - output_interval) > 1e-9 * output_interval:
        raise SceneError(
            "solver.dt", dt, f"must divide the scene's output interval {output_interval:g} s by a whole number"
        )
    if duration < dt:
        raise SceneError("duration", duration, f"must be at least one step (solver.dt = {dt:g} s)")
    return TimeGrid(dt=dt, steps=int(math.ceil(duration / dt - 1e-9)), every=every)

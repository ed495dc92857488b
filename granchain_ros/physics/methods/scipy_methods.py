"""scipy's integrators (DOP853, LSODA, Radau) on the model's compiled right-hand side, stepped as `solve_ivp`
steps them: independent implementations to check the compiled methods against."""

from __future__ import annotations

import numpy as np

from ..model import record_plastic_history, scipy_rhs
from ..scene import Scene
from ..solver import Solver, TimeGrid
from .base import BISECTIONS, GeneralIntegration, tolerances

SCIPY_CLASSES = {"scipy_dop853": "DOP853", "scipy_lsoda": "LSODA", "scipy_radau": "Radau"}


class ScipyIntegration(GeneralIntegration):
    """scipy's DOP853, LSODA or Radau on the compiled right-hand side, stepped as `solve_ivp` steps them
    (its step loop and its evaluation of t_eval from each step's dense output, kept across calls)."""

    def __init__(
        self, scene: Scene, solver: Solver, grid: TimeGrid, initial_velocity: np.ndarray | None = None
    ) -> None:
        import scipy.integrate

        super().__init__(scene, solver, grid, initial_velocity)
        rhs = scipy_rhs(self.schedule, self.chain, self.effects)
        self.calls = 0

        def counted(t: float, y: np.ndarray) -> np.ndarray:
            self.calls += 1
            return rhs(t, y)

        t_end = (grid.samples - 1) * grid.output_interval
        method = getattr(scipy.integrate, SCIPY_CLASSES[solver.method])
        self.ode = method(counted, 0.0, self.y.copy(), t_end, rtol=solver.rtol, atol=tolerances(scene, solver.rtol),
                          first_step=grid.dt)  # fmt: skip
        self.dense = None  # the dense output of the last step, made when a sample lies inside it
        self.failed = False

    def states(self, first: int, count: int) -> np.ndarray:
        out = self.y_out[first : first + count]
        h_out = self.grid.output_interval
        done, stop = first, first + count
        ode = self.ode
        while done < stop and not self.failed:
            # Samples up to the last step's end (solve_ivp: t_eval[i : searchsorted(t_eval, t, "right")]),
            # from that step's dense output, made only for a step that holds a sample (as solve_ivp does).
            if ode.t_old is not None and done * h_out <= ode.t:
                times = np.arange(done, stop) * h_out
                inside = times[times <= ode.t]
                if self.dense is None:
                    self.dense = ode.dense_output()
                out[done - first : done - first + len(inside)] = self.dense(inside).T
                done += len(inside)
                continue
            if ode.status != "running":
                break
            t_before, y_before = ode.t, ode.y.copy()
            ode.step()
            self.dense = None
            if ode.status == "failed":
                self.failed = True
            elif self.effects.plasticity:
                self._record_plastic_history(t_before, y_before)
        out[done - first :] = np.nan  # rows it could not reach
        self.steps = self.calls  # scipy reports no step count; evaluations are its work measure
        return out

    def _record_plastic_history(self, t_before: float, y_before: np.ndarray) -> None:
        """Move the plastic history over the step just taken: to the peak overlap of a contact whose closing speed
        turned from + to - inside it (bisected on the step's dense output), then to the step's end. scipy's
        steppers cannot be made to end a step at the turn, so their stages may straddle it (first order there)."""
        ode, n = self.ode, self.scene.spheres
        horn, code = self.horn.tip_motion, self.effects.code

        def closing(t: float, y: np.ndarray) -> np.ndarray:
            tip_v = horn(np.array([t]))[1][0]
            return np.concatenate([[tip_v], y[n:]]) - np.concatenate([y[n:], [0.0]])

        turned = np.flatnonzero((closing(t_before, y_before) > 0.0) & (closing(ode.t, ode.y) <= 0.0))
        if len(turned):
            self.dense = ode.dense_output()
            for j in turned:
                lo, hi = t_before, ode.t
                for _ in range(BISECTIONS):
                    mid = 0.5 * (lo + hi)
                    lo, hi = (mid, hi) if closing(mid, self.dense(mid))[j] > 0.0 else (lo, mid)
                record_plastic_history(code, horn(np.array([hi]))[0][0], self.dense(hi),
                                       self.chain)  # fmt: skip
        record_plastic_history(code, horn(np.array([ode.t]))[0][0], ode.y, self.chain)

"""The model a fit evaluates: the scenes of points in the keys' search coordinates and their weighted residuals
against the record (`Model`), evaluated in batches; the Jacobian by central differences; one least-squares run."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ...physics.batch import BatchOutput, simulate_batch
from ...physics.scene import Scene
from .data import Data
from .keys import FitKey
from .levels import LineProjector

#: Relative step of the central differences (of the value, or of the bound range for linear keys).
DIFF_STEP = 1.0e-3


#: Iterations of least squares per continuation stage.
MAX_ITERATIONS = 30


#: Scenes per batch-kernel call (bounded memory; one call per effect set).
BATCH = 64


Evaluator = Callable[[list[Scene]], list[BatchOutput]]


def local_evaluator(scenes: list[Scene]) -> list[BatchOutput]:
    """Outputs of `scenes` from the batch kernel in this process (both cores through numba's threads)."""
    out: list[BatchOutput] = []
    for i in range(0, len(scenes), BATCH):
        out.extend(simulate_batch(scenes[i : i + BATCH]))
    return out


class Model:
    """The scenes of a fit and their residuals; counts the evaluations."""

    def __init__(self, base: Scene, keys: list[FitKey], data: Data, evaluate: Evaluator, compare_input: bool) -> None:
        self.base, self.keys, self.data, self.evaluate = base, keys, data, evaluate
        self.compare_input = compare_input
        self.evaluations = 0
        self.dt_out = base.output_interval
        self.project = LineProjector(data.compare_rate)  # the output's offset and drift: fitted by projection

    def scene(self, x: np.ndarray, window: float) -> Scene:
        values = {k.name: k.value(float(xi)) for k, xi in zip(self.keys, x, strict=True)}
        return self.base.replaced({**values, "duration": window})

    def samples(self, window: float) -> int:
        """Output samples compared over `window` [s] (at the data's compared rate)."""
        return int(round(window * self.data.rate)) // self.data.step + 1

    def record_samples(self, window: float) -> int:
        return int(round(window * self.data.rate)) + 1

    def residuals(self, xs: list[np.ndarray], window: float) -> list[np.ndarray]:
        """Residuals (model - data) / noise of each point, over `window` [s]; non-finite runs get a large constant.

        The output part has its least-squares line removed: the output channel's offset and drift, nuisance
        parameters fitted with the keys (variable projection)."""
        scenes = [self.scene(x, window) for x in xs]
        outputs = self.evaluate(scenes)
        self.evaluations += len(scenes)
        n, full = self.samples(window), self.record_samples(window)
        d = self.data
        result = []
        for out in outputs:
            compared = d.compared(out.output[:full])[:n]
            parts = [self.project((compared - d.compare[:n]) / d.compare_model.rms)]
            if self.compare_input:
                parts.append((out.horn_v[:full] - d.input[:full]) / d.input_noise)
            r = np.concatenate(parts)
            if not (out.finite and np.isfinite(r).all()):
                r = np.full_like(r, 1.0e6)
            result.append(r)
        return result


def jacobian(model: Model, x: np.ndarray, lo: np.ndarray, hi: np.ndarray, window: float,
              step: float = DIFF_STEP) -> np.ndarray:  # fmt: skip
    """d residual / d x by central differences of `step` (one-sided at a bound), all points in one batch."""
    points, spans = [], []
    for i in range(len(x)):
        up, down = x.copy(), x.copy()
        up[i] = min(x[i] + step, hi[i])
        down[i] = max(x[i] - step, lo[i])
        points += [up, down]
        spans.append(up[i] - down[i])
    r = model.residuals(points, window)
    return np.stack([(r[2 * i] - r[2 * i + 1]) / spans[i] for i in range(len(x))], axis=1)


def local_fit(model: Model, x0: np.ndarray, lo: np.ndarray, hi: np.ndarray, window: float) -> tuple:
    from scipy.optimize import least_squares

    cache: dict[bytes, np.ndarray] = {}

    def fun(x: np.ndarray) -> np.ndarray:
        key = np.asarray(x, dtype=float).tobytes()
        if key not in cache:
            cache[key] = model.residuals([np.asarray(x, dtype=float)], window)[0]
        return cache[key]

    def jac(x: np.ndarray) -> np.ndarray:
        return jacobian(model, np.asarray(x, dtype=float), lo, hi, window)

    x0 = np.clip(x0, lo, hi)
    fit = least_squares(fun, x0, jac=jac, bounds=(lo, hi), method="trf", x_scale="jac", max_nfev=MAX_ITERATIONS,
                        ftol=1e-8, xtol=1e-8, gtol=1e-10)  # fmt: skip
    return fit.x, float(fit.cost), fit.fun

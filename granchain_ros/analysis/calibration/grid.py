"""The grids of a fit: the global stage's points over the search bounds (a full grid up to 2 keys, a scrambled Sobol
set beyond) and the distinct best of them the local stage starts from; the misfit landscape over two keys."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from .keys import FitKey
from .model import Evaluator, Model
from .result import Landscape

#: Points of the global stage (a full grid up to 2 keys, e.g. 15 x 15; a Sobol set beyond).
GRID_POINTS = 225


#: Grid points the local stage starts from (the best ones, not neighbours of each other).
STARTS = 3


def global_points(keys: list[FitKey], lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    p = len(keys)
    if p <= 2:
        per_axis = int(round(GRID_POINTS ** (1.0 / p))) if p == 2 else 48
        axes = [np.linspace(a, b, per_axis) for a, b in zip(lo, hi, strict=True)]
        return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, p)
    from scipy.stats import qmc

    unit = qmc.Sobol(p, scramble=True, seed=0).random(GRID_POINTS)
    return lo + unit * (hi - lo)


def distinct_best(points: np.ndarray, costs: np.ndarray, lo: np.ndarray, hi: np.ndarray, count: int) -> list:
    """The `count` lowest-cost points, each farther than a tenth of the bounds from the ones chosen before."""
    chosen: list[np.ndarray] = []
    for i in np.argsort(costs):
        x = points[i]
        if all(np.max(np.abs(x - c) / (hi - lo)) > 0.1 for c in chosen):
            chosen.append(x)
        if len(chosen) == count:
            break
    return chosen


def global_starts(model: Model, evaluate: Evaluator, lo: np.ndarray, hi: np.ndarray, window: float,
                  say: Callable[[str], None]) -> list:  # fmt: skip
    """The global stage: every point of `global_points` evaluated on `window` [s] with `evaluate` (e.g. on Dask),
    counted in `model`'s evaluations; the `STARTS` distinct best of them."""
    points = global_points(model.keys, lo, hi)
    say(f"global stage: {len(points)} points on the first {window * 1e6:.1f} us")
    spread = Model(model.base, model.keys, model.data, evaluate, model.compare_input)
    costs = np.array([float(r @ r) for r in spread.residuals(list(points), window)])
    model.evaluations += spread.evaluations
    return distinct_best(points, costs, lo, hi, STARTS)


def misfit_landscape(model: Model, keys: list[FitKey], x: np.ndarray, correlation: np.ndarray, lo: np.ndarray,
               hi: np.ndarray, window: float, points: int = 15) -> Landscape:  # fmt: skip
    c = np.abs(np.nan_to_num(correlation, nan=1.0))
    np.fill_diagonal(c, -1.0)
    i, j = np.unravel_index(int(np.argmax(c)), c.shape)
    i, j = sorted((int(i), int(j)))
    a = np.linspace(lo[i], hi[i], points)
    b = np.linspace(lo[j], hi[j], points)
    xs = []
    for xb in b:
        for xa in a:
            p = x.copy()
            p[i], p[j] = xa, xb
            xs.append(p)
    r = model.residuals(xs, window)
    n = model.samples(window)
    cost = np.array([math.sqrt(float(np.mean(ri[:n] ** 2))) for ri in r]).reshape(points, points)
    return Landscape((keys[i].name, keys[j].name), np.array([keys[i].value(v) for v in a]),
                     np.array([keys[j].value(v) for v in b]), cost)  # fmt: skip

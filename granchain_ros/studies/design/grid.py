"""The exhaustive grid: every cell of a regular grid over a target's search space, instead of a search.

Where the Optuna search (search.py) can only say that it did not find a design, the grid says what a
stated resolution rules out: every whole-number count of a `spheres` range, every member of a set, and
`levels` values of each continuous range (log-spaced where the search samples on a log scale:
`search.log_scale`), the fixed keys fixed. The cells run in rounds through the same batch path
(`search._evaluate`: `evaluate_scenes`, one `simulate_batch` call a round, or one per Dask worker) and
are judged by the same `violations`; the cells that meet the target then go the search's finalist
path (`search._choose`: full runs of every contact, the margin grid, the dop853 verification), so a
grid's design is as trustworthy as a search's. When none meets, `binding_constraint` names what binds,
with numbers.
"""

from __future__ import annotations

import itertools
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from ...physics.scene import scene_from_dict
from .constraints import Candidate, violations
from .search import DEFAULT_ROUND, DesignResult, _checked, _choose, _evaluate, base_data, log_scale, scene_data
from .target import Target, TargetError

#: Levels per continuous range: at least both ends; the cells of a grid at most MAX_CELLS.
MIN_LEVELS, MAX_LEVELS, MAX_CELLS = 2, 1000, 1_000_000


@dataclass
class GridResult(DesignResult):
    """A `DesignResult` whose candidates are the grid's cells (number: the cell's index, in `cells` order)."""

    levels: int = 0
    axes: dict[str, tuple] = field(default_factory=dict)  # scene key -> the values the grid takes (one: fixed)
    scales: dict[str, str] = field(default_factory=dict)  # scene key -> "log", "linear", "whole", "set", "fixed"
    cells: int = 0  # cells in the grid (evaluated: `evaluated`, fewer when interrupted)
    base: dict = field(default_factory=dict)  # the base scene's data the cells were set on

    @property
    def meeting(self) -> list[Candidate]:
        """The cells that meet the target on the batch's screen, highest peak first."""
        return sorted((c for c in self.candidates if c.meets), key=lambda c: -c.peak)


def all_but(c: Candidate, name: str) -> bool:
    """The candidate ran and meets every constraint but `name` (which it may meet or not)."""
    return not c.metrics.get("error") and all(v <= 0 for n, v in c.violations.items() if n != name)


def check_levels(levels: Any) -> int:
    """`levels` (--grid) as a whole number from MIN_LEVELS to MAX_LEVELS, else a one-line TargetError."""
    if isinstance(levels, bool) or not isinstance(levels, int) or not MIN_LEVELS <= levels <= MAX_LEVELS:
        raise TargetError("--grid", levels, f"must be a whole number from {MIN_LEVELS} to {MAX_LEVELS} (levels of "
                          "each continuous range of the search space)")  # fmt: skip
    return levels


def grid_axes(target: Target, levels: int) -> tuple[dict[str, tuple], dict[str, str]]:
    """(scene key -> the grid's values, scene key -> how they are spaced) over the target's search space."""
    levels = check_levels(levels)
    axes, scales = {}, {}
    for axis in target.axes:
        if axis.fixed is not None:
            axes[axis.key], scales[axis.key] = (axis.fixed,), "fixed"
        elif axis.low is not None:
            space = np.geomspace if log_scale(axis) else np.linspace
            values = [float(x) for x in space(axis.low, axis.high, levels)]
            values[0], values[-1] = axis.low, axis.high  # the ends as written (geomspace rounds them)
            axes[axis.key], scales[axis.key] = tuple(values), "log" if log_scale(axis) else "linear"
        else:
            axes[axis.key], scales[axis.key] = tuple(axis.values), "whole" if axis.whole else "set"
    return axes, scales


def grid_cells(axes: dict[str, tuple]) -> list[dict[str, Any]]:
    """Every cell of the grid (scene key -> value), the last axis fastest."""
    keys = list(axes)
    return [dict(zip(keys, values, strict=True)) for values in itertools.product(*(axes[k] for k in keys))]


def design_grid(
    target: Target | str | Path,
    levels: int = 8,
    round_size: int | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    scene: str | None = None,
    finalists: int = 4,
    progress: Callable[[int, int, float | None], None] | None = None,
    keep_going: Callable[[], bool] | None = None,
    verify: bool = True,
    measured: GridResult | None = None,
) -> GridResult:
    """Evaluate every cell of the regular grid over `target`'s search space (`levels` per continuous range).

    The cells run in rounds of `round_size` (default: the target's round, else DEFAULT_ROUND); `keep_going()` is
    asked after each round (False: stop there; the result says interrupted and has no design), `progress(cells
    done, cells, best peak so far among the cells that meet)`. The meeting cells then go the search's finalist
    path (full contacts, margin, verification): `found` and `design` as for `design`.

    `measured`: a finished grid over the same base scene and cells (another order asked of the same chain family):
    its cells' measurements are judged against this target instead of running the cells again.
    """
    from ..cluster import close_client, open_client

    started = time.perf_counter()
    target = _checked(target, scene, "tpe", workers, scheduler)
    axes, scales = grid_axes(target, levels)
    total = math.prod(len(v) for v in axes.values())
    if total > MAX_CELLS:
        raise TargetError("--grid", levels, f"gives {total} cells over this search space; at most {MAX_CELLS} "
                          "(fewer levels, or a narrower search)")  # fmt: skip
    base, folder = base_data(target)
    cells = grid_cells(axes)
    scene_from_dict(scene_data(base, cells[0]), folder)  # the base scene and the first cell checked before any run
    round_size = round_size or target.round or DEFAULT_ROUND
    reused = _measurements(measured, base, axes)
    result = GridResult(target, False, None, None, None, None, None, [], [], {}, 0, "", "grid", 0, 0, False, 0.0,
                        {"search": 0.0}, levels=levels, axes=axes, scales=scales, cells=total,
                        base=base)  # fmt: skip
    client = cluster = None
    try:
        if workers or scheduler:
            client, cluster = open_client(scheduler, workers or 1)
            workers = workers or max(1, len(client.scheduler_info().get("workers", {})))
        best = None
        for start in range(0, total, round_size):
            if progress:
                progress(start, total, best)
            if keep_going is not None and result.rounds and not keep_going():
                result.interrupted = True
                break
            step = time.perf_counter()
            chunk = cells[start : start + round_size]
            if reused is not None:
                metrics = reused[start : start + round_size]
            else:
                metrics = _evaluate([scene_data(base, p) for p in chunk], client, workers or 1)
            result.timings["search"] += time.perf_counter() - step
            for i, (p, m) in enumerate(zip(chunk, metrics, strict=True)):
                c = Candidate(start + i, p, m, violations(target, m))
                result.candidates.append(c)
                if c.meets and (best is None or c.peak > best):
                    best = c.peak
            result.evaluated += len(chunk)
            result.rounds += 1
        else:
            if progress:
                progress(total, total, best)
    finally:
        close_client(client, cluster)
    if not result.interrupted:
        _choose(result, base, folder, finalists, verify)
    result.wall_time = time.perf_counter() - started
    return result


def _measurements(measured: GridResult | None, base: dict, axes: dict[str, tuple]) -> list[dict] | None:
    """The cells' measurements of a finished grid over the same base scene and axes, else a ValueError."""
    if measured is None:
        return None
    if measured.interrupted or measured.axes != axes or len(measured.candidates) != measured.cells:
        raise ValueError("measured: a finished grid over the same cells is needed to judge them again")
    if measured.base != base:
        raise ValueError("measured: that grid ran on another base scene")
    return [c.metrics for c in measured.candidates]


def neighbour_steps(result: GridResult, only: Callable[[Candidate], bool] | None = None) -> dict[str, tuple]:
    """How much the yield excess (the largest contact's peak pressure / onset) changes from a cell to its neighbour
    along each continuous axis, over the pairs of cells that ran and both pass `only` (default: every pair):
    scene key -> (median, largest |difference|, pairs); an axis without such a pair is left out. What the grid's
    resolution leaves unseen between two cells that both show the train."""
    index = {tuple(c.params[k] for k in result.axes): c for c in result.candidates if not c.metrics.get("error")}
    out = {}
    keys = list(result.axes)
    for a, name in enumerate(keys):
        if result.scales[name] not in ("log", "linear"):
            continue
        values = result.axes[name]
        steps = []
        for cell, c in index.items():
            i = values.index(cell[a])
            if i + 1 == len(values):
                continue
            other = index.get(cell[:a] + (values[i + 1],) + cell[a + 1 :])
            if other is None or (only is not None and not (only(c) and only(other))):
                continue
            x = max(c.metrics.get("contacts", {}).values(), default=0.0)
            y = max(other.metrics.get("contacts", {}).values(), default=0.0)
            steps.append(abs(x - y))
        if steps:
            out[name] = (float(np.median(steps)), float(max(steps)), len(steps))
    return out

"""The regime map's study: which chains lock, and at what drive (two sweeps on Dask, `run_regime_sweeps`).

A sweep (N = 2..12 spheres x 48 tip amplitudes from 0.05 to 3 um at 73 kHz, with the paper's
damping, precompression and horn), run twice: a 20-cycle burst (the paper's experiment), whose
locking order k is where the spectrum (lowest line at f/k) and the impulse timing (period k/f)
agree, a reading of a transient train; and a 60-cycle drive, whose sustained order is where the
output repeats every kT over the drive's last periods (`analysis.periodicity`).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from ...analysis.periodicity import SUSTAINED_CYCLES
from ...base.outputs import write_atomic
from ...physics import load_scene
from ..sweep import Sweep, parse_sweep, row_id, run_sweep
from .effect_sets import EffectSet


@dataclass(frozen=True)
class RegimeGrid:
    """The chains and tip amplitudes of a regime map."""

    spheres: tuple[int, ...]
    amplitudes: tuple[float, ...]  # m

    @property
    def size(self) -> int:
        return len(self.spheres) * len(self.amplitudes)


#: The shipped map: N = 2..12 x 48 tip amplitudes, log-spaced from 0.05 to 3 um.
FULL_GRID = RegimeGrid(tuple(range(2, 13)), tuple(float(a) for a in np.geomspace(0.05e-6, 3.0e-6, 48)))
#: The map of `--quick` (tests): the paper's chains at the lowest amplitude, two between, and the built-in drives.
SMALL_GRID = RegimeGrid((3, 6, 10), (FULL_GRID.amplitudes[0], 0.3e-6, 1.0e-6, 1.4e-6, 2.0e-6, 3.0e-6))
REGIME_SPHERES = list(FULL_GRID.spheres)
REGIME_AMPLITUDES = list(FULL_GRID.amplitudes)  # m


# -- the regime map ---------------------------------------------------------------------------
def regime_sweep_data(
    grid: RegimeGrid = FULL_GRID, overrides: Mapping[str, Any] | None = None, sustained: bool = False
) -> dict:
    """The regime map as a sweep file's contents (written beside the map, so it can be rerun).

    `overrides` are an effect set's scene keys (every row); `sustained` gives the 60-cycle drive
    of the sustained test (duration: the drive itself, which ends where the compared stretch ends).
    """
    fixed = dict(overrides or {})
    if sustained:
        frequency = load_scene("paper-6").drive.frequency
        fixed.update({"horn.drive.cycles": SUSTAINED_CYCLES, "duration": SUSTAINED_CYCLES / frequency})
    data: dict[str, Any] = {"scene": "paper-6", "grid": {"chain.spheres": list(grid.spheres),
                            "horn.drive.amplitude": list(grid.amplitudes)}, "batch": 12}  # fmt: skip
    if fixed:
        data["set"] = fixed
    return data


@dataclass
class RegimeMap:
    """Both sweeps of a regime map: the 20-cycle burst (`rows`) and the 60-cycle drive (`sustained`)."""

    label: str  # the effect set drawn
    rows: list[dict]
    sustained: list[dict]
    seconds: float  # wall time of both sweeps
    workers: int | None
    ran: int = 0  # rows run by this call (the others were already ok in the Parquet files: resumed)
    files: list[Path] = field(default_factory=list)
    checks: dict[str, list[dict]] = field(default_factory=dict)  # the burst sweep under each of REGIME_CHECKS
    checks_ran: int = 0  # check rows run by this call
    inputs: str = ""  # the map's inputs: scene, method, dt, version (`record.inputs_line`)

    def fragile(self) -> dict[tuple[int, float], list[str]]:
        """`fragile_cells` of the map (empty when the checks were not run)."""
        return fragile_cells(self.rows, self.checks)


def run_regime_sweeps(
    out: Path,
    workers: int | None,
    scheduler: str | None,
    progress: Callable[[int, int], None] | None,
    grid: RegimeGrid,
    effect_set: EffectSet,
    stem: str,
) -> RegimeMap:
    """Run both regime-map sweeps of `effect_set` (resumable: out/STEM.parquet, out/STEM_sustained.parquet),
    each beside the sweep file that reruns it (out/STEM.sweep.yaml, out/STEM_sustained.sweep.yaml)."""
    started = time.perf_counter()
    results, ran = {}, 0
    for name, sustained in ((stem, False), (f"{stem}_sustained", True)):
        data = regime_sweep_data(grid, effect_set.overrides, sustained)
        what = (f"the sustained order: a {SUSTAINED_CYCLES}-cycle drive" if sustained
                else "the locking order: the transient train a 20-cycle burst leaves")  # fmt: skip
        header = (f"# Regime map of {effect_set.name}, written by `granchain report` (granchain_ros/report.py):\n"
                  f"# {what} (analysis/periodicity.py).\n"
                  f"# Rerun or extend: granchain sweep {name}.sweep.yaml --out {name}.parquet (rows already ok are "
                  "kept).\n# Result columns: docs/sweeps.md, \"Running it\".\n")  # fmt: skip
        write_atomic(out / f"{name}.sweep.yaml", header + yaml.safe_dump(data, sort_keys=False))
        sweep: Sweep = parse_sweep(data)
        report = run_sweep(sweep, out / f"{name}.parquet", scheduler=scheduler, workers=workers, progress=progress)
        if report.interrupted:  # the sweep kept its finished rows; a map of part of them would mislead
            done = sum(r["status"] == "ok" for r in report.rows)
            raise KeyboardInterrupt(f"{out / name}.parquet keeps the {done} of {len(sweep.rows)} rows done; "
                                    "the same command goes on from there")  # fmt: skip
        results[name], ran = report.rows, ran + report.ran
    result = RegimeMap(effect_set.name, results[stem], results[f"{stem}_sustained"], time.perf_counter() - started,
                       None if scheduler else workers, ran)  # fmt: skip
    return result


def axes_of(rows: list[dict]) -> tuple[list[int], list[float]]:
    """The spheres and tip amplitudes [m] a map's rows cover, ascending."""
    return (sorted({int(r["chain.spheres"]) for r in rows}), sorted({float(r["horn.drive.amplitude"]) for r in rows}))


def order_grid(rows: list[dict], column: str) -> np.ndarray:
    """`column` of the rows as spheres x amplitudes (nan where a row failed or the value is null)."""
    spheres, amplitudes = axes_of(rows)
    grid = np.full((len(spheres), len(amplitudes)), np.nan)
    for r in rows:
        if r.get("status") != "ok":
            continue
        value = r.get(column)
        i, j = spheres.index(int(r["chain.spheres"])), amplitudes.index(float(r["horn.drive.amplitude"]))
        grid[i, j] = np.nan if value is None else value
    return grid


def subharmonic_windows(
    rows: list[dict], spheres: int, column: str = "locking_order"
) -> list[tuple[int, float, float]]:
    """(k, lowest, highest tip amplitude [m]) of each run of neighbouring amplitudes at the same k >= 2."""
    all_spheres, amplitudes = axes_of(rows)
    k = order_grid(rows, column)[all_spheres.index(spheres)]
    windows: list[tuple[int, float, float]] = []
    for j, value in enumerate(k):
        if np.isnan(value) or value < 2:
            continue
        a = amplitudes[j]
        if windows and windows[-1][0] == int(value) and j > 0 and k[j - 1] == value:
            windows[-1] = (windows[-1][0], windows[-1][1], a)
        else:
            windows.append((int(value), a, a))
    return windows


# -- fragility: the map again under a subset of the report's checks ----------------------------------
#: The checks each cell of the map is run under (a subset of `robustness.CHECKS`, for cost: the 20-cycle burst
#: only, one sweep of four times the map's rows): (name, tip amplitude factor, scene keys).
REGIME_CHECKS: tuple[tuple[str, float, dict[str, Any]], ...] = (
    ("drive x0.99", 0.99, {}),
    ("drive x1.01", 1.01, {}),
    ("dt/2", 1.0, {"solver.dt": 0.5e-9, "output.every": 20}),
    ("half-step damping velocity", 1.0, {"solver.damping_velocity": "half_step"}),
)


def run_check_sweeps(
    out: Path,
    workers: int | None,
    scheduler: str | None,
    progress: Callable[[int, int], None] | None,
    grid: RegimeGrid,
    effect_set: EffectSet,
    stem: str,
) -> tuple[dict[str, list[dict]], int]:
    """The 20-cycle burst of the map under each of `REGIME_CHECKS`, as one sweep of explicit rows (one Dask start:
    resumable, out/STEM_checks.parquet beside its sweep file); ({check: rows}, rows run by this call)."""
    base = load_scene("paper-6").default_solver.dt
    every = load_scene("paper-6").time_grid().every
    rows, owner = [], []
    for name, factor, keys in REGIME_CHECKS:
        for n in grid.spheres:
            for a in grid.amplitudes:
                rows.append({"chain.spheres": n, "horn.drive.amplitude": factor * a,
                             "solver.dt": keys.get("solver.dt", base), "output.every": keys.get("output.every", every),
                             "solver.damping_velocity": keys.get("solver.damping_velocity", "predicted")})  # fmt: skip
                owner.append(name)
    data: dict[str, Any] = {"scene": "paper-6", "list": rows, "batch": 12}
    if effect_set.overrides:
        data["set"] = dict(effect_set.overrides)
    header = (
        f"# Regime map of {effect_set.name} under the checks {', '.join(n for n, _, _ in REGIME_CHECKS)} (a cell "
        "whose locking order one changes is fragile), written by `granchain report`.\n"
        f"# Rerun or extend: granchain sweep {stem}_checks.sweep.yaml --out {stem}_checks.parquet\n"
    )
    write_atomic(out / f"{stem}_checks.sweep.yaml", header + yaml.safe_dump(data, sort_keys=False))
    sweep = parse_sweep(data)
    report = run_sweep(sweep, out / f"{stem}_checks.parquet", scheduler=scheduler, workers=workers, progress=progress)
    if report.interrupted:
        raise KeyboardInterrupt(f"{out / stem}_checks.parquet keeps its rows done; the same command goes on from there")
    by_id = {r["row_id"]: r for r in report.rows}
    checks: dict[str, list[dict]] = {name: [] for name, _, _ in REGIME_CHECKS}
    for name, r in zip(owner, sweep.rows, strict=True):
        checks[name].append(by_id.get(row_id({**sweep.fixed, **r}), {"status": "missing"}))
    return checks, report.ran


def fragile_cells(rows: list[dict], checks: Mapping[str, list[dict]]) -> dict[tuple[int, float], list[str]]:
    """{(spheres, tip amplitude [m]) of the map: ['check: k', ...]} of the cells whose locking order a check changes
    (a check's rows are matched to the map's by chain and by the rank of their amplitude)."""
    spheres, amplitudes = axes_of(rows)
    base = order_grid(rows, "locking_order")
    fragile: dict[tuple[int, float], list[str]] = {}
    for name, check_rows in checks.items():
        if not check_rows:
            continue
        other = order_grid(check_rows, "locking_order")
        if other.shape != base.shape:
            continue
        for i, n in enumerate(spheres):
            for j, a in enumerate(amplitudes):
                x, y = base[i, j], other[i, j]
                if not (np.isnan(x) and np.isnan(y)) and x != y:
                    fragile.setdefault((n, a), []).append(f"{name}: {'-' if np.isnan(y) else int(y)}")
    return fragile

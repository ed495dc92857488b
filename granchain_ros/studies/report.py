"""The regime map and the paper reproduction report (`granchain report paper`, `granchain regime-map`).

The regime map is a sweep (N = 2..12 spheres x 48 tip amplitudes from 0.05 to 3 um at 73 kHz,
with the paper's damping, precompression and horn), run on Dask like any sweep, twice: a
20-cycle burst (the paper's experiment), whose locking order k is where the spectrum (lowest
line at f/k) and the impulse timing (period k/f) agree, a reading of a transient train; and a
60-cycle drive, whose sustained order is where the output repeats every kT over the drive's last
periods (`analysis.periodicity`). The report reproduces the paper's analyses with this model,
runs the paper's chains at the paper's own drive for a list of effect sets (`EFFECT_SETS`), and
says where and by how much the model and the paper differ.
"""

from __future__ import annotations

import math
import re
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from ..analysis.nesterenko import long_wave_speed, profile_half_width, solitary_wave_speed, solitary_wave_width, transit
from ..analysis.periodicity import (
    LINE_TOLERANCE_BINS,
    SUSTAINED_CYCLES,
    SUSTAINED_MAX_ORDER,
    SUSTAINED_PERIODS,
    SUSTAINED_THRESHOLD,
    multiple_of,
)
from ..analysis.spectrum import amplitude_spectrum, spectral_lines
from ..base.errors import SceneError
from ..base.outputs import write_atomic
from ..physics import EFFECTS, Scene, load_scene
from ..physics.materials import MATERIALS
from .sweep import Sweep, parse_sweep, run_sweep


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


def _wave_speed(scene: Scene) -> float:
    m = scene.sphere_material
    return long_wave_speed(m.youngs_modulus, m.density, m.poisson_ratio)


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


def regime_map(
    out: str | Path,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: Callable[[int, int], None] | None = None,
    grid: RegimeGrid = FULL_GRID,
    effect_set: EffectSet | None = None,
    stem: str = "regime_map",
    marks: Mapping[int, float] | None = None,
) -> RegimeMap:
    """Run both regime-map sweeps (resumable: out/STEM.parquet, out/STEM_sustained.parquet) and draw them.

    `marks` ({spheres: tip amplitude [m]}) are drawn on the map: the report marks the paper's drive.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    effect_set = effect_set or EFFECT_SETS[0]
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
    result.files = [_regime_figure(result, out / f"{stem}.png", marks or {}), out / f"{stem}.parquet",
                    out / f"{stem}_sustained.parquet"]  # fmt: skip
    legend = (f"Regime map of {effect_set.name} ({effect_set.keys()}): in each cell the locking order k after a "
              "20-cycle burst (a transient impulse train of period k/f: lowest line at f/k and impulses every k "
              f"periods) / the sustained order under a {SUSTAINED_CYCLES}-cycle drive (the smallest k <= "
              f"{SUSTAINED_MAX_ORDER} whose residual rho_k is below {SUSTAINED_THRESHOLD:g}); '-': none. "
              f"Rows: {stem}.parquet, {stem}_sustained.parquet.")  # fmt: skip
    write_atomic(out / f"{stem}.md", f"{legend}\n\n{regime_table(result)}\n\n{regime_summary(result)}\n")
    result.files.append(out / f"{stem}.md")
    return result


def _axes_of(rows: list[dict]) -> tuple[list[int], list[float]]:
    """The spheres and tip amplitudes [m] a map's rows cover, ascending."""
    return (sorted({int(r["chain.spheres"]) for r in rows}), sorted({float(r["horn.drive.amplitude"]) for r in rows}))


def _grid(rows: list[dict], column: str) -> np.ndarray:
    """`column` of the rows as spheres x amplitudes (nan where a row failed or the value is null)."""
    spheres, amplitudes = _axes_of(rows)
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
    all_spheres, amplitudes = _axes_of(rows)
    k = _grid(rows, column)[all_spheres.index(spheres)]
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


def _span(lo: float, hi: float) -> str:
    return f"{lo * 1e6:.2g}" if lo == hi else f"{lo * 1e6:.2g}-{hi * 1e6:.2g}"


def regime_table(result: RegimeMap) -> str:
    """Markdown: tip amplitude down, spheres across; each cell 'k / s': the locking order after the 20-cycle
    burst and the sustained order under the 60-cycle drive ('-': none)."""
    spheres, amplitudes = _axes_of(result.rows)
    k, s = _grid(result.rows, "locking_order"), _grid(result.sustained, "sustained_order")

    def cell(x: float) -> str:
        return "-" if np.isnan(x) else f"{int(x)}"

    lines = ["| tip amplitude [um] \\ N | " + " | ".join(str(n) for n in spheres) + " |",
             "|---|" + "---|" * len(spheres)]  # fmt: skip
    for j, a in enumerate(amplitudes):
        cells = [f"{cell(k[i, j])} / {cell(s[i, j]) if s.shape == k.shape else '?'}" for i in range(len(spheres))]
        lines.append(f"| {a * 1e6:.3g} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def regime_summary(result: RegimeMap) -> str:
    """One line: what the map cost."""
    where = f"{result.workers} local workers" if result.workers else "the Dask workers (one per core by default)"
    frequency = next((r["drive_frequency"] for r in result.rows if r.get("drive_frequency")), 73e3)
    total = len(result.rows) + len(result.sustained)
    if result.ran < total:
        cost = (
            f"{result.ran} of them were run by this call ({result.seconds:.0f} s), the other {total - result.ran} "
            "read back from the Parquet files of an earlier run; the cost of a full run: `seconds` per row there"
        )
    else:
        cost = f"took {result.seconds:.0f} s on {where}, the sweeps' Dask start-up included"
    return (f"{len(result.rows)} scenes of a 20-cycle burst (600 us) and {len(result.sustained)} of a "
            f"{SUSTAINED_CYCLES}-cycle drive ({SUSTAINED_CYCLES / frequency * 1e6:.0f} us): {cost}.")  # fmt: skip


_ORDER_COLOURS = ["#bdbdbd", "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"]


def _order_axes(ax: Any, rows: list[dict], column: str, title: str) -> Any:
    """One panel of a regime map: `column` (an order k) over spheres x tip amplitude, k in each cell; the mesh."""
    from matplotlib.colors import BoundaryNorm, ListedColormap

    spheres, amplitudes = _axes_of(rows)
    k = _grid(rows, column)
    shown = np.where(np.isnan(k), 0, np.clip(k, 0, 8))
    a = np.asarray(amplitudes)
    # Cell edges halfway (in log) between neighbouring amplitudes; the outer cells as wide as their neighbours.
    mids = np.sqrt(a[1:] * a[:-1])
    first, last = (a[1] / a[0], a[-1] / a[-2]) if len(a) > 1 else (2.0, 2.0)
    x_edges = np.concatenate([[a[0] / math.sqrt(first)], mids, [a[-1] * math.sqrt(last)]]) * 1e6
    y_edges = np.arange(len(spheres) + 1) - 0.5
    mesh = ax.pcolormesh(x_edges, y_edges, shown, cmap=ListedColormap(_ORDER_COLOURS),
                         norm=BoundaryNorm(np.arange(-0.5, 9.5), len(_ORDER_COLOURS)))  # fmt: skip
    small = len(amplitudes) > 20
    for i in range(len(spheres)):
        for j, a in enumerate(amplitudes):
            if not np.isnan(k[i, j]):
                ax.text(a * 1e6, i, f"{int(k[i, j])}", ha="center", va="center", fontsize=5 if small else 7,
                        color="white")  # fmt: skip
    ax.set_xscale("log")
    ax.set_yticks(range(len(spheres)), [str(n) for n in spheres])
    ax.set(xlabel="tip amplitude [um] (73 kHz)", ylabel="spheres N", title=title)
    for n, spec in PAPER.items():
        if n in spheres:
            ax.annotate(f"paper: f/{spec['k']}", (x_edges[-1], spheres.index(n)), xytext=(4, 0),
                        textcoords="offset points", va="center", fontsize=7, annotation_clip=False)  # fmt: skip
    return mesh


def _regime_figure(result: RegimeMap, path: Path, marks: Mapping[int, float]) -> Path:
    from ..viz.figures import save_figure, subplots

    fig, (left, right) = subplots(1, 2, figsize=(15, 5.5))
    _order_axes(
        left,
        result.rows,
        "locking_order",
        "locking order k after a 20-cycle burst\n(a transient train of period k/f; grey: not locked)",
    )
    mesh = _order_axes(right, result.sustained, "sustained_order",
                       f"sustained order k under a {SUSTAINED_CYCLES}-cycle drive\n(repeats every kT within "
                       f"{SUSTAINED_THRESHOLD:g} rms; grey: no k <= {SUSTAINED_MAX_ORDER})")  # fmt: skip
    spheres, _ = _axes_of(result.rows)
    shown = [(a * 1e6, spheres.index(n)) for n, a in marks.items() if n in spheres]
    for ax in (left, right):
        if shown:
            ax.plot(*zip(*shown, strict=True), "*", ms=11, color="yellow", mec="k", label="the paper's drive")
            ax.legend(loc="upper right", fontsize=7)
    cbar = fig.colorbar(mesh, ax=[left, right], ticks=range(9))
    cbar.ax.set_yticklabels(["none"] + [str(i) for i in range(1, 9)])
    fig.suptitle(f"regime map: {result.label}")
    return save_figure(fig, path)


# -- effect sets: the paper's chains at the paper's own drive -----------------------------------
#: The effects of the paper's model (the built-in scenes' list).
PAPER_EFFECTS = ("contact_damping", "precompression", "horn_resonance")


@dataclass(frozen=True, eq=False)
class EffectSet:
    """A variant of the model: scene overrides on paper-3/6/10 (`effects`, the full list, and the effects' keys).

    An empty mapping is the built-in scenes' model (the paper's). A key set to None is removed
    (a key whose effect the set leaves out must be removed, e.g. horn.q_factor without horn_resonance).
    Two sets are the same set only when they are the same object (the entries of EFFECT_SETS).
    """

    name: str
    overrides: Mapping[str, Any] = field(default_factory=dict)

    @property
    def effects(self) -> tuple[str, ...]:
        return tuple(self.overrides.get("effects", PAPER_EFFECTS))

    def awaits(self) -> list[str]:
        """The effects this set names that the physics does not have yet (`physics.scene.EFFECTS`)."""
        return [e for e in self.effects if e not in EFFECTS]

    def keys(self) -> str:
        """Its keys other than `effects`, as `key = value` ('-' when none)."""
        shown = [f"{k} = {'(removed)' if v is None else f'{v:g}' if isinstance(v, float) else v}"
                 for k, v in self.overrides.items() if k != "effects"]  # fmt: skip
        return ", ".join(shown) or "-"


def _plus(*added: str, **keys: Any) -> dict[str, Any]:
    """Overrides: the paper's effects plus `added`, and scene keys (dots written as __)."""
    return {"effects": [*PAPER_EFFECTS, *added], **{k.replace("__", "."): v for k, v in keys.items()}}


#: The effect sets the report runs at the paper's drive, in order (the first is the paper's model, the
#: reference). Append an entry to add one; a set naming an effect the physics lacks is skipped with a line.
EFFECT_SETS: tuple[EffectSet, ...] = (
    EffectSet("the paper's model"),
    EffectSet(
        "pure tone burst (no horn resonance)", {"effects": ["contact_damping", "precompression"], "horn.q_factor": None}
    ),  # fmt: skip
    EffectSet("horn Q = 10", {"horn.q_factor": 10.0}),
    EffectSet("horn Q = 160", {"horn.q_factor": 160.0}),
    EffectSet("damping x 1/2", {"damping": 0.16}),
    EffectSet("damping x 2", {"damping": 0.64}),
    EffectSet("precompression x 1/3", {"precompression": 0.004}),
    EffectSet("precompression x 3", {"precompression": 0.036}),
    EffectSet("+ nontensile_damping", _plus("nontensile_damping")),
    EffectSet("+ plasticity", _plus("plasticity")),
    EffectSet("+ plasticity, softer spheres", _plus("plasticity", chain__yield_strength=1.0e9)),
    EffectSet("+ holder_friction, drag 0.01", _plus("holder_friction", holder__drag=0.01)),
    EffectSet("+ holder_friction, drag 0.03", _plus("holder_friction", holder__drag=0.03)),
    EffectSet("+ holder_friction, drag 0.1", _plus("holder_friction", holder__drag=0.1)),
    EffectSet("+ nontensile_damping + plasticity", _plus("nontensile_damping", "plasticity")),
    EffectSet(
        "+ nontensile_damping + plasticity + holder_friction, drag 0.03",
        _plus("nontensile_damping", "plasticity", "holder_friction", holder__drag=0.03),
    ),  # fmt: skip
)


def quick_effect_sets() -> tuple[EffectSet, ...]:
    """`--quick`: the paper's model, the pure tone burst and the sets still awaiting an effect (they cost nothing)."""
    return EFFECT_SETS[:2] + tuple(s for s in EFFECT_SETS[2:] if s.awaits())


#: The root finder: tip amplitudes searched [m] ...
DRIVE_BRACKET = (0.05e-6, 3.0e-6)
#: ... first scanned at this many log-spaced amplitudes (one batch-kernel call) ...
SCAN_POINTS = 16
#: ... then refined by Brent's method on log(amplitude) until the sphere-1 peak is within this share of the
#: target. 0.5% is the precision of the targets themselves: Eq. 8 gives V ~ v_m^(1/5), so the paper's speeds,
#: quoted to 3 digits (+-0.5 m/s of ~600), fix v_m to +-0.4%.
PEAK_TOLERANCE = 0.005
#: Brent stops short of the tolerance only when the bracket is this narrow (relative, in amplitude): the peak
#: jumps across the target there.
AMPLITUDE_TOLERANCE = 1e-5


@dataclass
class DriveSearch:
    """The tip amplitude at which sphere 1 peaks at `target` (`drive_for_peak`)."""

    target: float  # m/s
    amplitude: float  # m, the amplitude found (the closest evaluated when not converged)
    peak: float  # m/s, sphere 1's peak velocity there
    converged: bool  # |peak - target| <= PEAK_TOLERANCE x target
    evaluations: int  # simulations run (scan included)
    scan: list[tuple[float, float]]  # (amplitude [m], peak [m/s]) of the scan
    crossings: int  # times the scan crosses the target (the lowest crossing is refined)
    rising_share: float  # share of the scan's steps on which the peak rises
    note: str = ""  # why it did not converge

    @property
    def error(self) -> float:
        """(peak - target) / target."""
        return (self.peak - self.target) / self.target


def first_sphere_peaks(scenes: Sequence[Scene]) -> list[float]:
    """Sphere 1's peak velocity [m/s] over each scene's run (nan when it went non-finite); Verlet scenes in one
    batch-kernel call, others through `simulate`."""
    from ..physics.batch import simulate_batch
    from ..physics.simulate import simulate

    if all(s.default_solver.method == "verlet" for s in scenes):
        return [float(np.max(r.first_v)) if r.finite else float("nan") for r in simulate_batch(list(scenes))]
    return [float(np.max(simulate(s).v[:, 0])) for s in scenes]


class _Found(Exception):
    pass


def drive_for_peak(
    scene: Scene,
    target: float,
    bracket: tuple[float, float] = DRIVE_BRACKET,
    tolerance: float = PEAK_TOLERANCE,
    points: int = SCAN_POINTS,
) -> DriveSearch:
    """The tip amplitude [m] in `bracket` at which sphere 1's peak velocity over the run is `target` [m/s].

    Scan `points` log-spaced amplitudes, take the lowest scan step across the target (the
    threshold a physicist turning the drive up meets first) and refine it by Brent's method on
    log(amplitude), stopping once the peak is within `tolerance` x target. The peak is not
    monotone in the amplitude everywhere (it can drop, and it can jump), so the scan's crossings
    and rising share are kept, and a jump across the target is reported, not hidden.
    """
    from scipy.optimize import brentq

    amplitudes = np.geomspace(bracket[0], bracket[1], points)
    peaks = np.asarray(first_sphere_peaks([scene.replaced({"horn.drive.amplitude": float(a)}) for a in amplitudes]))
    seen = {float(a): float(p) for a, p in zip(amplitudes, peaks, strict=True)}
    above = peaks >= target
    crossings = int(np.sum(above[1:] != above[:-1]))
    rising = float(np.mean(np.diff(peaks) > 0))
    scan = [(float(a), float(p)) for a, p in zip(amplitudes, peaks, strict=True)]

    def result(note: str = "") -> DriveSearch:
        finite = {a: p for a, p in seen.items() if np.isfinite(p)} or seen
        a, p = min(finite.items(), key=lambda item: abs(item[1] - target))
        ok = abs(p - target) <= tolerance * target
        return DriveSearch(target, a, p, ok, len(seen), scan, crossings, rising, "" if ok else note)

    if above[0] or not above.any():
        where = "at the bracket's low end" if above[0] else "anywhere in the bracket"
        return result(f"sphere 1 peaks {'above' if above[0] else 'below'} the target {where} "
                      f"({bracket[0] * 1e6:.3g}-{bracket[1] * 1e6:.3g} um)")  # fmt: skip
    i = int(np.argmax(above[1:] & ~above[:-1]))

    lo, hi = math.log(amplitudes[i]), math.log(amplitudes[i + 1])

    def excess(x: float) -> float:
        # The bracket's ends are scan points (their peaks are known); others are run once each.
        a = float(amplitudes[i] if x == lo else amplitudes[i + 1] if x == hi else math.exp(x))
        if a not in seen:
            seen[a] = first_sphere_peaks([scene.replaced({"horn.drive.amplitude": a})])[0]
        value = seen[a] - target
        if abs(value) <= tolerance * target:
            raise _Found
        return value

    try:
        brentq(excess, lo, hi, xtol=AMPLITUDE_TOLERANCE, maxiter=80)
    except _Found:
        pass
    below = max((a for a, p in seen.items() if p < target and a <= amplitudes[i + 1]), default=amplitudes[i])
    over = min((a for a, p in seen.items() if p >= target and a > below), default=amplitudes[i + 1])
    return result(f"the peak jumps across the target at {below * 1e6:.5g} um (from {seen[below]:.3f} to "
                  f"{seen[over]:.3f} m/s within {over / below - 1:.1g} of the amplitude): no amplitude there gives "
                  f"it within {100 * tolerance:g}%")  # fmt: skip


#: A yield flag of `physics.stability.hertz_flags` (the one place contact pressures are computed).
_YIELD_FLAG = re.compile(r"peak contact pressure (\S+) Pa at the (\w+) contact exceeds the onset of yield of "
                         r"(\w+) \(1\.6 x (\S+) Pa\)")  # fmt: skip
CONTACTS = ("horn", "sphere", "wall")


def yield_excess(warnings: Sequence[str]) -> dict[str, tuple[float, float, str]]:
    """{contact type: (peak pressure [Pa], onset of yield 1.6 Y [Pa], material)} of each contact type that
    `hertz_flags` found past the onset of yield of one of its materials (the larger excess when both)."""
    found: dict[str, tuple[float, float, str]] = {}
    for line in warnings:
        m = _YIELD_FLAG.search(line)
        if not m:
            continue
        pressure, label, material, strength = float(m[1]), m[2], m[3], float(m[4])
        onset = 1.6 * strength
        if label not in found or pressure / onset > found[label][0] / found[label][1]:
            found[label] = (pressure, onset, material)
    return found


def _excess_text(found: Mapping[str, tuple[float, float, str]]) -> str:
    if not found:
        return "none"
    return ", ".join(f"{label} {p / onset:.2f}x" for label in CONTACTS if label in found
                     for p, onset, _ in [found[label]])  # fmt: skip


@dataclass
class PaperDrive:
    """One chain of one effect set at the tip amplitude where sphere 1 peaks at the paper's implied v_m."""

    effect_set: EffectSet
    spheres: int
    search: DriveSearch
    metrics: dict  # `analysis.metrics.run_metrics` of the 20-cycle run at the amplitude found
    sustained: tuple[int | None, float]  # (k, residual) of a 60-cycle drive at that amplitude
    yields: dict[str, tuple[float, float, str]]  # `yield_excess` of the 20-cycle run
    speed: float  # m/s, `transit` of the 20-cycle run (nan when the impulse was lost)
    speed_note: str
    t: np.ndarray  # s
    output: np.ndarray  # m/s, the last sphere

    @property
    def k(self) -> int:
        return PAPER[self.spheres]["k"]

    @property
    def reproduces(self) -> bool:
        """At the paper's drive (the root finder converged), the output locks at the paper's order: lowest line
        at f/k and impulses every k periods."""
        return self.search.converged and self.metrics["locking_order"] == self.k

    @property
    def readings(self) -> int:
        """How many of the two readings (spectrum, impulses) give the paper's k."""
        return int(self.metrics["spectral_order"] == self.k) + int(self.metrics["impulse_order"] == self.k)

    @property
    def miss(self) -> float:
        """|ln(lowest line / (f/k))| + |ln(impulse period / the paper's)|: 0 on the paper's numbers, inf if absent."""
        f = self.metrics["drive_frequency"]
        line, period = self.metrics["lowest_line"], self.metrics["impulse_period"]
        total = 0.0
        for value, reference in ((line, f / self.k), (period, PAPER[self.spheres]["period"])):
            total += abs(math.log(value / reference)) if value and np.isfinite(value) and value > 0 else math.inf
        return total

    def closeness(self) -> tuple[int, int, int, float]:
        """Sort key, closest first: reproduces, then at the paper's drive, then readings giving k, then `miss`."""
        return (-int(self.reproduces), -int(self.search.converged), -self.readings, self.miss)


@dataclass
class PaperDriveStudy:
    results: list[PaperDrive]
    skipped: list[str]  # one line per effect set not run, and why
    seconds: float

    def of(self, effect_set: EffectSet) -> list[PaperDrive]:
        return [r for r in self.results if r.effect_set == effect_set]

    def sets(self) -> list[EffectSet]:
        return list(dict.fromkeys(r.effect_set for r in self.results))

    def reproducing(self, spheres: int) -> list[PaperDrive]:
        return [r for r in self.results if r.spheres == spheres and r.reproduces]

    def closest(self, spheres: int) -> PaperDrive:
        return min((r for r in self.results if r.spheres == spheres), key=PaperDrive.closeness)

    def best_set(self) -> EffectSet:
        """The effect set that reproduces the most chains, then with the smallest summed miss."""

        def key(s: EffectSet) -> tuple[int, float]:
            runs = self.of(s)
            return (-sum(r.reproduces for r in runs), sum(r.miss for r in runs))

        return min(self.sets(), key=key)


def paper_drive(
    effect_sets: Sequence[EffectSet] = EFFECT_SETS,
    progress: Callable[[int, int], None] | None = None,
) -> PaperDriveStudy:
    """Run paper-3/6/10 of each effect set at the tip amplitude where sphere 1 peaks at the paper's implied v_m."""
    from ..analysis.metrics import run_metrics
    from ..analysis.periodicity import sustained_order
    from ..base.errors import SimulationError
    from ..physics.batch import simulate_batch
    from ..physics.simulate import simulate

    started = time.perf_counter()
    results, skipped = [], []
    runnable = [s for s in effect_sets if not s.awaits()]
    total = len(runnable) * len(PAPER)
    for effect_set in effect_sets:
        missing = effect_set.awaits()
        if missing:
            skipped.append(f"{effect_set.name}: awaits the effect{'s' if len(missing) > 1 else ''} "
                           f"{', '.join(missing)} (not in physics.scene.EFFECTS yet)")  # fmt: skip
            continue
        try:
            scenes = {n: load_scene(f"paper-{n}", dict(effect_set.overrides)) for n in PAPER}
        except SceneError as exc:
            skipped.append(f"{effect_set.name}: refused by the scene checks: {exc}")
            continue
        for n, scene in scenes.items():
            try:
                search = drive_for_peak(scene, paper_peak_velocity(n, _wave_speed(scene)))
                at = scene.replaced({"horn.drive.amplitude": search.amplitude})
                r = simulate(at)
            except (SceneError, SimulationError) as exc:
                skipped.append(f"{effect_set.name}, {n} spheres: {exc}")
                continue
            metrics = run_metrics(at, at.output_rate, r.horn_v, r.v[:, 0], r.output)
            long = at.replaced({"horn.drive.cycles": SUSTAINED_CYCLES,
                                "duration": SUSTAINED_CYCLES / at.drive.frequency})  # fmt: skip
            (lr,) = simulate_batch([long]) if long.default_solver.method == "verlet" else (simulate(long),)
            sustained = sustained_order(lr.output, long.output_rate, long.drive.frequency, long.drive.duration)
            crossing = transit(r.t, r.v, 2 * at.radius)
            results.append(PaperDrive(effect_set, n, search, metrics, sustained, yield_excess(r.warnings),
                                      crossing.speed, crossing.note, r.t, r.output))  # fmt: skip
            if progress:
                progress(len(results), total)
    return PaperDriveStudy(results, skipped, time.perf_counter() - started)


def _order_text(metrics: Mapping[str, Any]) -> str:
    """'f/k' when locked, else what each reading says."""
    k = metrics["locking_order"]
    if k:
        return f"f/{k}"
    spec, imp = metrics["spectral_order"], metrics["impulse_order"]
    return (f"not locked (spectrum {f'f/{spec}' if spec else 'none'}, "
            f"impulses {f'every {imp} T' if imp else 'irregular'})")  # fmt: skip


def _line_text(metrics: Mapping[str, Any]) -> str:
    f, line = metrics["drive_frequency"], metrics["lowest_line"]
    return f"{line / 1e3:.2f} kHz = f/{f / line:.2f}" if np.isfinite(line) and line > 0 else "none"


def effect_set_table(study: PaperDriveStudy) -> list[str]:
    """Markdown: one row per effect set and chain at the paper's drive."""
    lines = [
        "| effect set | keys | N | tip amplitude | sphere-1 peak (target) | lowest line | order (paper) | impulses "
        "| impulse period (paper) | sustained, 60 cycles | yield excess | reproduces |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in study.results:
        m, s = r.metrics, r.search
        period = m["impulse_period"]
        k_s, rho = r.sustained
        flag = "" if s.converged else " (target not reached)"
        lines.append(
            f"| {r.effect_set.name} | {r.effect_set.keys()} | {r.spheres} | {s.amplitude * 1e6:.4g} um{flag} "
            f"| {s.peak:.4f} m/s ({s.target:.4f}) | {_line_text(m)} | {_order_text(m)} (f/{r.k}) "
            f"| {m['impulse_count']} "
            f"| {period * 1e6:.1f} us ({PAPER[r.spheres]['period'] * 1e6:.0f} us) "
            f"| {f'k = {k_s}' if k_s else 'none'} (rho {rho:.2f}) | {_excess_text(r.yields)} "
            f"| {'yes' if r.reproduces else 'no'} |"
        )
    return lines


def effect_set_answer(study: PaperDriveStudy) -> list[str]:
    """The plain answer: which effect sets reproduce f/2, f/3, f/4 at the paper's drive, else what comes closest."""
    lines = []
    for n, spec in PAPER.items():
        found = study.reproducing(n)
        if found:
            names = "; ".join(f"{r.effect_set.name} ({r.search.amplitude * 1e6:.3g} um)" for r in found)
            lines.append(f"- {n} spheres: f/{spec['k']} at the paper's drive with {names}.")
            continue
        best = study.closest(n)
        m = best.metrics
        lines.append(
            f"- {n} spheres: no effect set gives f/{spec['k']} at the paper's drive. Closest: "
            f"{best.effect_set.name} (keys: {best.effect_set.keys()}; tip amplitude "
            f"{best.search.amplitude * 1e6:.3g} um), which gives {_order_text(m)}: lowest line {_line_text(m)}, "
            f"impulses every {m['impulse_period'] * 1e6:.1f} us (the paper: {spec['period'] * 1e6:.0f} us)."
        )
    return lines


def _effect_set_figure(study: PaperDriveStudy, path: Path) -> Path:
    from ..viz.figures import save_figure, subplots

    sets = study.sets()
    fig, axes = subplots(1, len(PAPER), figsize=(15, 1.6 + 0.42 * len(sets)), sharey=True)
    for ax, (n, spec) in zip(np.atleast_1d(axes), PAPER.items(), strict=True):
        for y, s in enumerate(sets):
            (r,) = [x for x in study.of(s) if x.spheres == n]
            f, line = r.metrics["drive_frequency"], r.metrics["lowest_line"]
            x = line / f if np.isfinite(line) else np.nan
            colour = "tab:green" if r.reproduces else "tab:red" if r.search.converged else "0.5"
            ax.plot([x], [y], "o", ms=7, color=colour, mfc=colour if r.reproduces else "white")
            text = _order_text(r.metrics).split(" (")[0] + ("" if r.search.converged else " (target not reached)")
            ax.annotate(text, (x, y), xytext=(6, 0), textcoords="offset points", va="center", fontsize=7)
        ax.axvline(1 / spec["k"], color="k", lw=0.8, ls="--")
        ax.set_xscale("log")
        ax.set_xticks([1 / k for k in range(1, 8)], ["f"] + [f"f/{k}" for k in range(2, 8)])
        ax.minorticks_off()
        ax.set(xlim=(0.12, 1.3), title=f"N = {n}: the paper's lowest line f/{spec['k']} (dashed)",
               xlabel="lowest line")  # fmt: skip
    first = np.atleast_1d(axes)[0]
    first.set_yticks(range(len(sets)), [s.name for s in sets])
    first.invert_yaxis()
    fig.suptitle("at the paper's drive (sphere 1 peaks at 0.29/0.67/0.85 m/s): filled green = locked at the "
                 "paper's order, open red = not, grey = the peak not reached in 0.05-3 um")  # fmt: skip
    return save_figure(fig, path)


def _paper_drive_figure(study: PaperDriveStudy, best: EffectSet, path: Path) -> Path:
    from ..viz.figures import save_figure, subplots

    shown = list(dict.fromkeys([EFFECT_SETS[0], best]))
    fig, axes = subplots(len(PAPER), 2, figsize=(13, 2.6 * len(PAPER)))
    for row, n in zip(axes, PAPER, strict=True):
        for s, colour in zip(shown, ("k", "tab:red"), strict=False):
            runs = [r for r in study.of(s) if r.spheres == n]
            if not runs:
                continue
            r = runs[0]
            label = f"{s.name}, {r.search.amplitude * 1e6:.3g} um"
            row[0].plot(r.t * 1e6, r.output, color=colour, lw=0.8, label=label)
            spectrum = amplitude_spectrum(r.output, 1.0 / (r.t[1] - r.t[0]))
            keep = spectrum.frequencies <= 200e3
            row[1].plot(spectrum.frequencies[keep] / 1e3, spectrum.amplitudes[keep] * 1e3, color=colour, lw=0.8)
        f = 73e3
        row[1].axvline(f / PAPER[n]["k"] / 1e3, color="tab:blue", lw=0.8, ls="--", label=f"f/{PAPER[n]['k']}")
        row[0].set(ylabel=f"N = {n}: output [m/s]")
        row[1].set(ylabel="amplitude [mm/s]")
        row[0].legend(loc="upper right", fontsize=7)
        row[1].legend(loc="upper right", fontsize=7)
    axes[-1][0].set_xlabel("time [us]")
    axes[-1][1].set_xlabel("frequency [kHz]")
    axes[0][0].set_title("output velocity at the paper's drive")
    axes[0][1].set_title("its amplitude spectrum")
    return save_figure(fig, path)


# -- the paper report -----------------------------------------------------------------------------
def _chain_figure(scene, r, path: Path) -> Path:  # noqa: ANN001
    from ..viz.figures import waveform_and_spectrum

    title = f"{scene.spheres} spheres, tip amplitude {scene.drive.amplitude * 1e6:.1f} um"
    return waveform_and_spectrum(r.t, r.horn_v, r.output, path, title, scene.drive.frequency)


def _line_marks(output: np.ndarray, rate: float, base: float, up_to: float = 200e3) -> list[tuple[float, int | None]]:
    """(frequency [Hz], m or None) of the output's spectral lines up to `up_to`: m when the line is m x `base`."""
    lines = spectral_lines(amplitude_spectrum(output, rate))
    resolution = rate / len(output)
    return [(float(f), multiple_of(float(f), base, resolution)) for f in lines.frequencies if f <= up_to]


def _spectra_figure(runs: dict, path: Path) -> Path:
    from ..viz.figures import save_figure, subplots

    fig, axes = subplots(len(runs), 1, figsize=(9, 2.4 * len(runs)), sharex=True)
    for ax, (n, (scene, r)) in zip(axes, runs.items(), strict=True):
        s = amplitude_spectrum(r.output, scene.output_rate)
        keep = s.frequencies <= 200e3
        ax.plot(s.frequencies[keep] / 1e3, s.amplitudes[keep] * 1e3, color="k", lw=0.9)
        f = scene.drive.frequency
        k = PAPER[n]["k"]
        ax.axvline(f / k / 1e3, color="tab:red", lw=0.8, ls="--", label=f"f/{k} (paper's lowest line)")
        marks = _line_marks(r.output, scene.output_rate, f / k)
        on = [x for x, m in marks if m is not None]
        off = [x for x, m in marks if m is None]
        top = float(np.max(s.amplitudes[keep])) * 1e3
        ax.plot(np.array(on) / 1e3, np.full(len(on), 1.05 * top), "v", color="tab:blue", ms=5,
                label=f"line at a multiple of f/{k}")  # fmt: skip
        ax.plot(np.array(off) / 1e3, np.full(len(off), 1.05 * top), "x", color="tab:red", ms=6,
                label=f"line off the multiples of f/{k}")  # fmt: skip
        ax.set_ylabel(f"N = {n} [mm/s]")
        ax.legend(loc="upper right", fontsize=7)
    axes[-1].set_xlabel("frequency [kHz]")
    axes[0].set_title("output spectra of the 3-, 6- and 10-sphere chains")
    return save_figure(fig, path)


def _reached_tip(scene: Scene) -> float:
    """The largest tip displacement during the burst over the burst's amplitude (1 without the horn resonance)."""
    t = np.linspace(0.0, scene.drive.duration, 20 * scene.drive.cycles * 50, endpoint=False)
    return float(np.max(np.abs(scene.horn().tip_motion(t)[0]))) / scene.drive.amplitude


def paper_report(
    out: str | Path,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: Callable[[int, int], None] | None = None,
    grid: RegimeGrid = FULL_GRID,
    effect_sets: Sequence[EffectSet] = EFFECT_SETS,
    status: Callable[[int, int], None] | None = None,
) -> Path:
    """Write out/report.md with its figures; returns the report's path.

    `grid` is the regime map's (the shipped report: FULL_GRID), `effect_sets` those run at the
    paper's drive; `status` hears (runs done, runs in all) of the root finder's stage.
    """
    from ..analysis.metrics import run_metrics
    from ..physics import simulate
    from ..viz.figures import scene_data, write_figures

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    runs = {}
    for n in PAPER:
        scene = load_scene(f"paper-{n}")
        runs[n] = (scene, simulate(scene))
    figures = {n: _chain_figure(s, r, out / f"fig{4 + i}_{n}_spheres.png")
               for i, (n, (s, r)) in enumerate(runs.items(), start=1)}  # fmt: skip
    spectra = _spectra_figure(runs, out / "fig8_spectra.png")
    chain10 = write_figures(scene_data(runs[10][0]), out / "paper-10")
    study = paper_drive(effect_sets, progress=status)
    best = study.best_set()
    effect_figure = _effect_set_figure(study, out / "effect_sets.png")
    drive_figure = _paper_drive_figure(study, best, out / "paper_drive.png")
    marks = {r.spheres: r.search.amplitude for r in study.of(EFFECT_SETS[0]) if r.search.converged}
    regime = regime_map(out, workers=workers, scheduler=scheduler, progress=progress, grid=grid, marks=marks)
    best_regime = None
    if best != EFFECT_SETS[0]:
        marks = {r.spheres: r.search.amplitude for r in study.of(best) if r.search.converged}
        best_regime = regime_map(out, workers=workers, scheduler=scheduler, progress=progress, grid=grid,
                                 effect_set=best, stem="regime_map_best", marks=marks)  # fmt: skip
    rows = regime.rows
    c = _wave_speed(runs[3][0])
    implied = {n: paper_peak_velocity(n, c) for n in PAPER}
    peaks = {n: float(np.max(r.v[:, 0])) for n, (_, r) in runs.items()}
    q = runs[3][0].q_factor

    lines = ["# granchain reproduces Yang, Hutchins et al., Phys. Rev. E 93, 063002 (2016)", ""]
    lines += [
        "Written by `granchain report paper`. Model: the paper's Eqs. 2-4 (Hertz contacts, contact-only damping",
        "0.32 N s/m, precompression 0.012 N, flat steel horn, acrylic wall), 1 mm chrome-steel spheres, a",
        f"20-cycle 73 kHz tone burst through a resonant horn (Q = {q:g}: our addition, see below), velocity Verlet",
        "at 1 ns, output every 10 ns.",
        "",
        *_summary(runs, peaks, implied, study, regime),
        "## Drive amplitudes",
        "",
        "The paper does not state its drive amplitudes. This report uses the tip amplitudes of the built-in",
        "scenes: 1.4 um (3 spheres), 2.0 um (6), 3.0 um (10), chosen by us as amplitudes at which each chain",
        "locks into the paper's impulse train in this model. The regime map below shows how narrow or wide each",
        "locked region is, so the choice can be checked, not taken on trust.",
        "",
        f"Both the amplitudes and the horn's resonance (Q = {q:g}) are our choices, not the paper's: the paper says",
        "only that the tip motion is an elongated version of the burst. With the resonance the tip builds up",
        f"slowly and reaches {100 * _reached_tip(runs[3][0]):.0f}% of the labelled amplitude within the 20 cycles "
        "(it would reach 100%",
        "only in the steady state), so the labelled 1.4/2.0/3.0 um are not the amplitudes the tip reaches.",
        "",
        "At these drives sphere 1 peaks well above the peaks the paper's own Eq. 8 speeds imply (its",
        f"568/674/706 m/s, inverted: v_m = (V_s / ((16/25)^(1/5) c^(4/5)))^5 with c = {c:.0f} m/s):",
        "",
        "| spheres | tip amplitude | sphere-1 peak here | paper's implied v_m | ratio |",
        "|---|---|---|---|---|",
    ]
    for n, (scene, _) in runs.items():
        lines.append(f"| {n} | {scene.drive.amplitude * 1e6:.1f} um | {peaks[n]:.2f} m/s | {implied[n]:.3f} m/s "
                     f"| {peaks[n] / implied[n]:.1f}x |")  # fmt: skip
    lines += [
        "",
        'The section "The paper at its own drive" runs each chain where sphere 1 peaks at the paper\'s v_m.',
        "",
        "## Yield: the built-in drives are past the range of Hertz's elastic law",
        "",
        "Peak contact pressure p0 = (2 E*/pi) sqrt(delta/R*) against the onset of yield (1.6 Y: chrome steel",
        f"Y = {MATERIALS['chrome_steel'].yield_strength / 1e9:g} GPa, "
        f"acrylic Y = {MATERIALS['acrylic'].yield_strength / 1e9:g} GPa), "
        "per contact type, as `physics.stability.hertz_flags` computes them",
        "(`granchain simulate` warns with the same numbers). Past the onset the contact deforms plastically and",
        "Eq. 2 overstates the force; the elastic model is used there all the same.",
        "",
        "| scene | contact | peak pressure | onset of yield (material) | excess |",
        "|---|---|---|---|---|",
    ]
    for scene, r in runs.values():
        found = yield_excess(r.warnings)
        for label in CONTACTS:
            if label in found:
                p, onset, material = found[label]
                lines.append(f"| {scene.name} | {label} | {p / 1e9:.3g} GPa | {onset / 1e9:.3g} GPa ({material}) "
                             f"| {p / onset:.2f}x |")  # fmt: skip
            else:
                lines.append(f"| {scene.name} | {label} | below the onset | - | none |")
    lines += [
        "",
        "## Periods and lowest lines (the paper's Figs. 5-8)",
        "",
        "| spheres | tip amplitude | impulse period (paper) | difference | lowest line (paper) "
        "| lines off the multiples of f/k | impulses | locking order |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for n, (scene, r) in runs.items():
        m = run_metrics(scene, scene.output_rate, r.horn_v, r.v[:, 0], r.output)
        p = PAPER[n]
        f = scene.drive.frequency
        diff = (m["impulse_period"] - p["period"]) / p["period"]
        line_diff = (m["lowest_line"] - f / p["k"]) / (f / p["k"])
        k = m["locking_order"]
        off = [x for x, mult in _line_marks(r.output, scene.output_rate, f / p["k"]) if mult is None]
        off_text = ", ".join(f"{x / 1e3:.1f} ({x * p['k'] / f:.2f} f/{p['k']})" for x in off) or "none"
        lines.append(
            f"| {n} | {scene.drive.amplitude * 1e6:.1f} um | {m['impulse_period'] * 1e6:.1f} us "
            f"({p['period'] * 1e6:.0f} us) | {100 * diff:+.1f}% | {m['lowest_line'] / 1e3:.2f} kHz "
            f"(f/{p['k']} = {f / p['k'] / 1e3:.2f} kHz, {100 * line_diff:+.1f}%) | {off_text} "
            f"| {m['impulse_count']} | {f'f/{k}' if k else 'none'} |"
        )
    resolution = runs[3][0].output_rate / len(runs[3][1].output)
    lines += [
        "",
        "The locking order takes the lowest line as f/k when it lies within 5% of f/k. A line counts as a",
        f"multiple of f/k only within {LINE_TOLERANCE_BINS:g} bins of one (a bin is {resolution / 1e3:.2f} kHz "
        f"for 600 us, so {LINE_TOLERANCE_BINS * resolution / 1e3:.2f} kHz),",
        "1.4x the error of a refined line of a pure tone on such a record. Lines off every multiple are listed",
        "(kHz, and in units of f/k) and marked x in the spectra below: a lowest line a few % off f/k, or lines",
        "between the multiples, mean the output is not strictly periodic with period k/f, whatever its label.",
        "'impulses' counts the output's impulses (peaks of at least half the largest) in the 600 us: the train a",
        "locking verdict rests on, a transient of a few impulses (see the regime map's sustained test).",
        "",
        "Velocity of the horn tip (input, grey) and of the last sphere (output, black), and the output's",
        "amplitude spectrum with its lines:",
        "",
    ]
    for n, path in figures.items():
        lines += [f"![{n} spheres]({path.name})", ""]
    lines += [f"![spectra]({spectra.name})", ""]
    lines += ["## Every sphere of the 10-sphere chain (the paper's Figs. 9-11)", ""]
    for path in chain10:
        if path.stem in ("fig9_velocities", "fig11_displacements", "chain_forces"):
            lines += [f"![{path.stem}]({path.parent.name}/{path.name})", ""]

    lines += ["## Solitary waves against Nesterenko's theory (Eqs. 7-9)", ""]
    lines += [
        "Speed: the largest impulse's time of flight from sphere 1 to sphere N, the impulse followed sphere by",
        "sphere (`analysis.nesterenko.transit`). At the built-in drives (first table) sphere 1 peaks 1.3-2.9x",
        "higher than in the paper, so measured speeds and the paper's are not compared like for like there;",
        "the second table compares them at matched sphere-1 peaks.",
        "",
        "| spheres | v_m | Eq. 8 here | measured here | paper: Eq. 8, numerical | measured vs paper "
        "| paper's implied v_m |",
        "|---|---|---|---|---|---|---|",
    ]
    widths = []
    for n, (scene, r) in runs.items():
        d = 2 * scene.radius
        crossing = transit(r.t, r.v, d)
        vm = peaks[n]
        p = PAPER[n]
        widths.append((n, crossing.width))
        against = (crossing.speed - p["numerical"]) / p["numerical"]
        lines.append(
            f"| {n} | {vm:.2f} m/s | {solitary_wave_speed(vm, c):.0f} m/s | {crossing.speed:.0f} m/s | "
            f"{p['eq8']:.0f}, {p['numerical']:.0f} m/s | {100 * against:+.1f}% | {implied[n]:.2f} m/s |"
        )
    lines += [
        "",
        "At matched peaks: each chain with the paper's model at the tip amplitude where sphere 1 peaks at the",
        "paper's implied v_m (found by the root finder below), so Eq. 8 here is the paper's Eq. 8 value (within",
        f"the root finder's {100 * PEAK_TOLERANCE:g}% on v_m, 0.1% on V_s):",
        "",
        "| spheres | tip amplitude | v_m here (paper's) | measured here | paper's numerical | difference "
        "| measured / Eq. 8: here, paper |",
        "|---|---|---|---|---|---|---|",
    ]
    matched = {r.spheres: r for r in study.of(EFFECT_SETS[0])}
    for n, r in matched.items():
        p = PAPER[n]
        measured = f"{r.speed:.0f} m/s" if np.isfinite(r.speed) else f"not measured ({r.speed_note})"
        eq8 = solitary_wave_speed(r.search.peak, c)
        lines.append(
            f"| {n} | {r.search.amplitude * 1e6:.3g} um | {r.search.peak:.3f} m/s ({r.search.target:.3f}) "
            f"| {measured} | {p['numerical']:.0f} m/s | {100 * (r.speed - p['numerical']) / p['numerical']:+.1f}% "
            f"| {r.speed / eq8:.2f}, {p['numerical'] / p['eq8']:.2f} |"
        )
    eq7 = profile_half_width(1.0)
    lines += [
        "",
        f"Width: Eq. 9 gives a solitary wave {solitary_wave_width(1.0):.2f} diameters long (about 5), whose",
        f"Eq. 7 profile is {eq7:.2f} diameters wide at half maximum. Measured at the middle sphere (half-maximum",
        "width in time times the measured speed), at the built-in drives:",
        "",
        "| spheres | half-maximum width | against Eq. 7 |",
        "|---|---|---|",
    ]
    for n, width in widths:
        lines.append(f"| {n} | {width:.2f} diameters | {100 * (width - eq7) / eq7:+.0f}% |")
    lines += [
        "",
        "These chains are shorter than a solitary wave needs to form (the tests' 150-sphere chain reaches",
        "Eq. 8 within 1% and Eq. 7's width within 15%); the impulses here are narrower than Eq. 7's",
        "long-wave profile, and their speed is below Eq. 8 (last column of the matched table: measured over",
        "Eq. 8, here and in the paper).",
        "",
    ]
    lines += _paper_drive_section(study, best, effect_figure, drive_figure, effect_sets)
    lines += _regime_section(regime, "the paper's model")
    for n in PAPER:
        amplitudes = sorted({r["horn.drive.amplitude"] for r in rows if r.get("status") == "ok"
                             and r["chain.spheres"] == n and r.get("locking_order") == PAPER[n]["k"]})  # fmt: skip
        where = (
            f"at {', '.join(f'{a * 1e6:.2g}' for a in amplitudes)} um" if amplitudes else "at none of the amplitudes"
        )
        lines.append(f"- {n} spheres lock at the paper's f/{PAPER[n]['k']} {where} (20-cycle burst).")
    lines += [
        "- Every length repeats with the drive itself (k = 1: the weakly nonlinear response) at the lowest",
        "  drives; transient impulse trains at a subharmonic (k >= 2) appear only in windows of drive:",
    ]
    spheres, _ = _axes_of(rows)
    for n in spheres:
        windows = subharmonic_windows(rows, n)
        text = "; ".join(f"f/{k} at {_span(lo, hi)} um" for k, lo, hi in windows) or "none"
        sustained = subharmonic_windows(regime.sustained, n, "sustained_order")
        kept = "; ".join(f"k = {k} at {_span(lo, hi)} um" for k, lo, hi in sustained) or "none"
        lines.append(f"  - N = {n}: {text} (sustained, {SUSTAINED_CYCLES} cycles: {kept})")
    for n, spec in PAPER.items():
        if n not in spheres:
            continue
        k = spec["k"]
        locked = [
            r for r in rows if r.get("status") == "ok" and r["chain.spheres"] == n and r.get("locking_order") == k
        ]
        held = {q["horn.drive.amplitude"] for q in regime.sustained
                if q["chain.spheres"] == n and q.get("sustained_order") == k}  # fmt: skip
        kept = [r for r in locked if r["horn.drive.amplitude"] in held]
        lines.append(f"- {n} spheres: of the {len(locked)} amplitudes locked at f/{k} after the burst, {len(kept)} "
                     f"repeat every {k}T under the {SUSTAINED_CYCLES}-cycle drive.")  # fmt: skip
    failed = [r for r in rows + regime.sustained if r.get("status") != "ok"]
    if failed:
        lines.append(f"- {len(failed)} rows of the map failed: {failed[0]['error']}")
    lines += _sustained_distribution(regime)
    if best_regime is not None:
        lines += ["", f"### The regime map of the best effect set: {best.name} ({best.keys()})", "",
                  f"![regime map, {best.name}](regime_map_best.png)", "", regime_table(best_regime), "",
                  regime_summary(best_regime), ""]  # fmt: skip
    else:
        lines += ["", "The best effect set at the paper's drive is the paper's model itself: its map is the one above.",
                  ""]  # fmt: skip
    path = out / "report.md"
    write_atomic(path, "\n".join(lines) + "\n")
    return path


def _summary(runs: dict, peaks: dict, implied: dict, study: PaperDriveStudy, regime: RegimeMap) -> list[str]:
    """The report in a few computed lines."""
    ratios = [peaks[n] / implied[n] for n in runs]
    excess = [max(p / onset for p, onset, _ in yield_excess(r.warnings).values()) for _, r in runs.values()]
    lines = [
        "## In short",
        "",
        f"- At the built-in drives sphere 1 peaks {min(ratios):.1f}-{max(ratios):.1f}x above the peaks the paper's "
        f"Eq. 8 speeds imply, and the contacts are past the onset of yield (up to {max(excess):.2f}x): the drives "
        "and the Q = 40 horn are our choices.",
    ]
    model = {r.spheres: r for r in study.of(EFFECT_SETS[0])}
    parts = []
    for n, spec in PAPER.items():
        r = model.get(n)
        if r is not None:
            got = "yes" if r.reproduces else f"no, {_order_text(r.metrics)}"
            parts.append(f"{n} spheres f/{spec['k']}: {got}")
    if parts:
        lines.append(f"- At the paper's own drive the paper's model gives: {'; '.join(parts)}.")
        past = {n: max((p / onset for p, onset, _ in r.yields.values()), default=0.0) for n, r in model.items()}
        over = [f"{n} spheres {x:.2f}x" for n, x in past.items() if x > 1]
        lines.append(f"  Past the onset of yield there too: {', '.join(over)}." if over
                     else "  There every contact stays below the onset of yield.")  # fmt: skip
    for n, spec in PAPER.items():
        if n in model and not model[n].reproduces:
            others = [r.effect_set.name for r in study.reproducing(n)]
            lines.append(
                f"  For {n} spheres f/{spec['k']} comes with: {', '.join(others) or 'none of the effect sets run'}."
            )
    speeds = [(r.speed - PAPER[n]["numerical"]) / PAPER[n]["numerical"] for n, r in model.items()]
    if speeds:
        lines.append("- Solitary-wave speeds at matched sphere-1 peaks against the paper's numerical ones: "
                     + ", ".join(f"{100 * x:+.1f}%" for x in speeds) + " (3, 6, 10 spheres).")  # fmt: skip
    held = 0
    locked = 0
    for n, spec in PAPER.items():
        sustained = {q["horn.drive.amplitude"] for q in regime.sustained
                     if q["chain.spheres"] == n and q.get("sustained_order") == spec["k"]}  # fmt: skip
        cells = [r for r in regime.rows if r["chain.spheres"] == n and r.get("locking_order") == spec["k"]]
        locked += len(cells)
        held += sum(r["horn.drive.amplitude"] in sustained for r in cells)
    lead = "Locking is a transient: of" if held == 0 else "Of"
    lines.append(f"- {lead} the {locked} regime-map cells where the paper's chains lock at the paper's order after a "
                 f"20-cycle burst, {held} repeat with that period under a {SUSTAINED_CYCLES}-cycle drive.")  # fmt: skip
    return lines + [""]


def _paper_drive_section(study: PaperDriveStudy, best: EffectSet, effect_figure: Path, drive_figure: Path,
                         effect_sets: Sequence[EffectSet]) -> list[str]:  # fmt: skip
    searches = [r.search for r in study.results]
    rising = [s.rising_share for s in searches]
    multi = [r for r in study.results if r.search.crossings > 1]
    missed = [r for r in study.results if not r.search.converged]
    lines = [
        "## The paper at its own drive",
        "",
        "The paper's Eq. 8 speeds imply sphere-1 peaks of "
        + ", ".join(f"{r.search.target:.3f}" for r in study.of(EFFECT_SETS[0]))
        + " m/s (3, 6, 10 spheres).",
        "For each effect set (a variant of the model: scene keys over paper-3/6/10, `report.EFFECT_SETS`) and",
        "chain, a root finder finds the tip amplitude at which sphere 1 peaks there, and the chain is run at it:",
        f"a scan of {SCAN_POINTS} log-spaced amplitudes over {DRIVE_BRACKET[0] * 1e6:g}-{DRIVE_BRACKET[1] * 1e6:g} um "
        "(the regime map's range), then Brent's method on log(amplitude) in the lowest scan step that crosses",
        f"the target, until the peak is within {100 * PEAK_TOLERANCE:g}% of it (the precision of the targets: "
        "V_s ~ v_m^(1/5), so",
        "the paper's 3-digit speeds fix v_m to 0.4%). The peak is not monotone in the amplitude: on the scans it",
        f"rises on {100 * min(rising):.0f}-{100 * max(rising):.0f}% of the steps, and the scan crosses the target "
        f"more than once for {len(multi)} of the {len(searches)} searches",
        "(the lowest crossing is taken: the threshold a physicist turning the drive up meets first).",
    ]
    if missed:
        lines.append(f"{len(missed)} searches did not reach the tolerance:")
        lines += [f"- {r.effect_set.name}, {r.spheres} spheres: {r.search.note}" for r in missed]
    else:
        lines.append(f"Every search reached the tolerance ({min(s.evaluations for s in searches)}-"
                     f"{max(s.evaluations for s in searches)} runs each, the scan included).")  # fmt: skip
    lines += [
        "",
        "Orders as in the regime map: 'f/k' locked (lowest line at f/k and impulses every k periods), else what",
        f"each reading gives; 'sustained': the same chain and amplitude under a {SUSTAINED_CYCLES}-cycle drive, the "
        "smallest k whose",
        f"residual rho is below {SUSTAINED_THRESHOLD:g} (else none, with the smallest rho); yield excess: peak "
        "pressure over the onset of yield",
        "per contact type (none: all below); impulses: the output's peaks of at least half the largest.",
        "",
        *effect_set_table(study),
        "",
        f"{len(study.results)} runs at the paper's drive in {study.seconds:.0f} s (root finding included).",
        "",
        "**Which effect sets reproduce f/2, f/3, f/4 at the paper's drive:**",
        "",
        *effect_set_answer(study),
    ]
    if study.skipped:
        lines += ["", "Effect sets not run:", ""] + [f"- {line}" for line in study.skipped]
    if len(effect_sets) < len(EFFECT_SETS):
        lines += ["", f"(A quick report: {len(effect_sets)} of the {len(EFFECT_SETS)} effect sets.)"]
    lines += [
        "",
        f"The best effect set at the paper's drive: {best.name} (most chains reproduced, then the smallest summed",
        "distance |ln(line / (f/k))| + |ln(period / paper's)|). Lowest line of each effect set and chain:",
        "",
        f"![effect sets]({effect_figure.name})",
        "",
        "Output at the paper's drive, the paper's model" + (f" and {best.name}:" if best != EFFECT_SETS[0] else ":"),
        "",
        f"![paper's drive]({drive_figure.name})",
        "",
    ]
    return lines


def _regime_section(regime: RegimeMap, label: str) -> list[str]:
    return [
        "## Regime map: which chains lock, and at what drive",
        "",
        "Locking is a reading of a transient: k where the output after the 20-cycle burst is an impulse train of",
        "period k/f, the lowest spectral line at f/k and at least 75% of consecutive impulses k periods apart",
        "(within 10%); a train of a few impulses is enough. Whether the train lasts is a second test: the same",
        f"chain under a {SUSTAINED_CYCLES}-cycle drive (the tip then within 4% of its steady amplitude), whose "
        f"output is compared with itself k periods later over the drive's last {SUSTAINED_PERIODS} periods:",
        "rho_k = rms(v(t + kT) - v(t)) / sqrt(rms(v(t))^2 + rms(v(t + kT))^2), 0 for a train that repeats every",
        "kT, about 1 for unrelated waveforms. The sustained order is the smallest k <= "
        f"{SUSTAINED_MAX_ORDER} with rho_k < {SUSTAINED_THRESHOLD:g}",
        f"({_floor_text(regime)}; unrelated waveforms give about 1). Each cell: 'locking order /",
        f"sustained order' ('-': none). Computed as two sweeps of {label} (`regime_map.sweep.yaml`,",
        "`regime_map_sustained.sweep.yaml`; results in `regime_map.parquet`, `regime_map_sustained.parquet`,",
        "columns `locking_order`, `sustained_order`, `sustained_residual`).",
        "",
        "![regime map](regime_map.png)",
        "",
        regime_table(regime),
        "",
        regime_summary(regime),
        "",
    ]


def _floor_text(regime: RegimeMap) -> str:
    """What the weakest drive of the map gives: the floor of the residual."""
    ok = [r for r in regime.sustained if r.get("status") == "ok" and r.get("sustained_residual") is not None]
    if not ok:
        return "no sustained rows"
    lowest = min(r["horn.drive.amplitude"] for r in ok)
    floor = max(r["sustained_residual"] for r in ok if r["horn.drive.amplitude"] == lowest)
    return f"the weakest drive, {lowest * 1e6:.3g} um, gives rho_1 <= {floor:.1e} for every N"


def _sustained_distribution(regime: RegimeMap) -> list[str]:
    """How the sustained residuals of the map spread (so the threshold's choice can be judged)."""
    rho = np.array([r["sustained_residual"] for r in regime.sustained
                    if r.get("status") == "ok" and r.get("sustained_residual") is not None])  # fmt: skip
    rho = rho[np.isfinite(rho)]
    if not len(rho):
        return []
    edges = [0.0, 0.01, SUSTAINED_THRESHOLD, 0.2, 0.5, np.inf]
    counts = np.histogram(rho, bins=edges)[0]
    labels = ["< 0.01", f"0.01-{SUSTAINED_THRESHOLD:g}", f"{SUSTAINED_THRESHOLD:g}-0.2", "0.2-0.5", ">= 0.5"]
    text = ", ".join(f"{label}: {c}" for label, c in zip(labels, counts, strict=True))
    transient = sum(1 for r in regime.rows if r.get("status") == "ok" and (r.get("locking_order") or 0) >= 2)
    held = 0
    for r in regime.rows:
        if r.get("status") == "ok" and (r.get("locking_order") or 0) >= 2:
            twin = next((s for s in regime.sustained if s["chain.spheres"] == r["chain.spheres"]
                         and s["horn.drive.amplitude"] == r["horn.drive.amplitude"]), None)  # fmt: skip
            held += int(twin is not None and twin.get("sustained_order") == r["locking_order"])
    return [
        f"- The smallest residual rho_k (k <= {SUSTAINED_MAX_ORDER}) of the {len(rho)} sustained runs: {text}. "
        "The threshold",
        "  is a choice; these counts say how many cells another one would move.",
        f"- Of the {transient} cells locked at a subharmonic after the 20-cycle burst, {held} repeat with the same "
        f"period under the {SUSTAINED_CYCLES}-cycle drive.",
    ]

"""The report's writers: `regime_map` (`granchain report regime-map`) and `paper_report` (`granchain report paper`).

Each runs its studies, draws their figures and fills its Markdown (`markdown`, `template`) from the results.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

from ...base.outputs import write_atomic
from .builtin_drives import BuiltinDrives, builtin_drives
from .effect_sets import EFFECT_SETS, EffectSet
from .figures import chain_figure, effect_set_figure, paper_drive_figure, regime_figure, spectra_figure
from .markdown import regime_markdown
from .paper_drive import PaperDriveStudy, paper_drive
from .plasticity import compare_plasticity
from .record import inputs_line
from .regime import FULL_GRID, RegimeGrid, RegimeMap, regime_sweep_data, run_check_sweeps, run_regime_sweeps
from .robustness import CHECKS
from .template import PaperReport, ReportFigures, render_report


def regime_map(
    out: str | Path,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: Callable[[int, int], None] | None = None,
    grid: RegimeGrid = FULL_GRID,
    effect_set: EffectSet | None = None,
    stem: str = "regime_map",
    marks: Mapping[int, float] | None = None,
    checks: bool = True,
) -> RegimeMap:
    """Run both regime-map sweeps (resumable: out/STEM.parquet, out/STEM_sustained.parquet) and, with `checks`, the
    burst sweep under each of `regime.REGIME_CHECKS` (out/STEM_check_I.parquet), and draw them.

    `marks` ({spheres: tip amplitude [m]}) are drawn on the map: the report marks the paper's drive.
    """
    from ...physics import load_scene

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    effect_set = effect_set or EFFECT_SETS[0]
    result = run_regime_sweeps(out, workers, scheduler, progress, grid, effect_set, stem)
    if checks:
        result.checks, result.checks_ran = run_check_sweeps(out, workers, scheduler, progress, grid, effect_set, stem)
    fixed = {k: v for k, v in regime_sweep_data(grid, effect_set.overrides).get("set", {}).items()}
    keys = ", ".join(f"{k} = {v}" for k, v in fixed.items())
    result.inputs = inputs_line(f"paper-6 with chain.spheres and horn.drive.amplitude swept ({stem}.sweep.yaml)",
                                load_scene("paper-6", fixed or None),
                                keys)  # fmt: skip
    result.files = [regime_figure(result, out / f"{stem}.png", marks or {}), out / f"{stem}.parquet",
                    out / f"{stem}_sustained.parquet"]  # fmt: skip
    write_atomic(out / f"{stem}.md", regime_markdown(result, effect_set, stem))
    result.files.append(out / f"{stem}.md")
    return result


def _builtin_figures(builtin: BuiltinDrives, out: Path) -> tuple[dict[int, Path], Path, list[Path]]:
    """The chains' waveforms and spectra at the built-in drives, and every figure of paper-10."""
    from ...viz.figures import scene_data, write_figures

    runs = builtin.runs
    chains = {n: chain_figure(s, r, out / f"fig{4 + i}_{n}_spheres.png")
              for i, (n, (s, r)) in enumerate(runs.items(), start=1)}  # fmt: skip
    spectra = spectra_figure(runs, out / "fig8_spectra.png")
    return chains, spectra, write_figures(scene_data(runs[10][0]), out / "paper-10")


def _paper_drive_marks(study: PaperDriveStudy, effect_set: EffectSet) -> dict[int, float]:
    """{spheres: tip amplitude [m]} of the paper's drive where the root finder converged."""
    return {r.spheres: r.search.amplitude for r in study.of(effect_set) if r.search.converged}


def paper_report(
    out: str | Path,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: Callable[[int, int], None] | None = None,
    grid: RegimeGrid = FULL_GRID,
    effect_sets: Sequence[EffectSet] = EFFECT_SETS,
    status: Callable[[int, int], None] | None = None,
    checks: Sequence[tuple[str, float, str]] = CHECKS,
) -> Path:
    """Write out/report.md with its figures; returns the report's path.

    `grid` is the regime map's (the shipped report: FULL_GRID), `effect_sets` those run at the
    paper's drive; `status` hears (runs done, runs in all) of the root finder's stage; `checks` (default
    `robustness.CHECKS`) those every run is put to.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    builtin = builtin_drives(checks)
    chains, spectra, chain10 = _builtin_figures(builtin, out)
    study = paper_drive(effect_sets, progress=status, checks=checks)
    comparisons = compare_plasticity(study)
    best = study.best_set()
    figures = ReportFigures(chains, spectra, chain10, effect_set_figure(study, out / "effect_sets.png"),
                            paper_drive_figure(study, best, out / "paper_drive.png"))  # fmt: skip
    sweeps = {"out": out, "workers": workers, "scheduler": scheduler, "progress": progress, "grid": grid}
    regime = regime_map(**sweeps, marks=_paper_drive_marks(study, EFFECT_SETS[0]))
    best_regime = None
    if best != EFFECT_SETS[0]:
        best_regime = regime_map(**sweeps, effect_set=best, stem="regime_map_best",
                                 marks=_paper_drive_marks(study, best))  # fmt: skip
    report = PaperReport(builtin, study, effect_sets, best, regime, best_regime, figures, comparisons, checks)
    path = out / "report.md"
    write_atomic(path, render_report(report))
    return path

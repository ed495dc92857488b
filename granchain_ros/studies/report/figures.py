"""The report's figures: the regime map, the effect sets and the output at the paper's drive, the chains'
waveforms and spectra."""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from ...analysis.periodicity import SUSTAINED_CYCLES, SUSTAINED_MAX_ORDER, SUSTAINED_THRESHOLD
from ...analysis.spectrum import amplitude_spectrum
from .builtin_drives import line_marks
from .effect_sets import EFFECT_SETS, EffectSet
from .markdown import order_text
from .paper import PAPER
from .paper_drive import PaperDriveStudy
from .regime import RegimeMap, axes_of, order_grid

_ORDER_COLOURS = ["#bdbdbd", "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"]


def _order_axes(ax: Any, rows: list[dict], column: str, title: str) -> Any:
    """One panel of a regime map: `column` (an order k) over spheres x tip amplitude, k in each cell; the mesh."""
    from matplotlib.colors import BoundaryNorm, ListedColormap

    spheres, amplitudes = axes_of(rows)
    k = order_grid(rows, column)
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


def regime_figure(result: RegimeMap, path: Path, marks: Mapping[int, float]) -> Path:
    from ...viz.figures import save_figure, subplots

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
    spheres, _ = axes_of(result.rows)
    fragile = [(a * 1e6, spheres.index(n)) for n, a in result.fragile() if n in spheres]
    if fragile:
        left.plot(*zip(*fragile, strict=True), "s", ms=9 if len(spheres) > 5 else 14, mfc="none", mec="k", mew=1.2,
                  label=f"fragile: one of {len(result.checks)} checks changes k")  # fmt: skip
    shown = [(a * 1e6, spheres.index(n)) for n, a in marks.items() if n in spheres]
    for ax in (left, right):
        if shown:
            ax.plot(*zip(*shown, strict=True), "*", ms=11, color="yellow", mec="k", label="the paper's drive")
        if shown or (fragile and ax is left):
            ax.legend(loc="upper right", fontsize=7)
    cbar = fig.colorbar(mesh, ax=[left, right], ticks=range(9))
    cbar.ax.set_yticklabels(["none"] + [str(i) for i in range(1, 9)])
    fig.suptitle(f"regime map: {result.label}")
    return save_figure(fig, path)


def effect_set_figure(study: PaperDriveStudy, path: Path) -> Path:
    from ...viz.figures import save_figure, subplots

    sets = study.sets()
    fig, axes = subplots(1, len(PAPER), figsize=(15, 1.6 + 0.42 * len(sets)), sharey=True)
    for ax, (n, spec) in zip(np.atleast_1d(axes), PAPER.items(), strict=True):
        for y, s in enumerate(sets):
            (r,) = [x for x in study.of(s) if x.spheres == n]
            f, line = r.metrics["drive_frequency"], r.metrics["lowest_line"]
            x = line / f if np.isfinite(line) else np.nan
            colour = "tab:green" if r.reproduces else "tab:red" if r.search.converged else "0.5"
            ax.plot([x], [y], "o", ms=7, color=colour, mfc=colour if r.reproduces else "white")
            text = order_text(r.metrics).split(" (")[0] + ("" if r.search.converged else " (target not reached)")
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


def paper_drive_figure(study: PaperDriveStudy, best: EffectSet, path: Path) -> Path:
    from ...viz.figures import save_figure, subplots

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


def chain_figure(scene, r, path: Path) -> Path:  # noqa: ANN001
    from ...viz.figures import waveform_and_spectrum

    title = f"{scene.spheres} spheres, tip amplitude {scene.drive.amplitude * 1e6:.1f} um"
    return waveform_and_spectrum(r.t, r.horn_v, r.output, path, title, scene.drive.frequency)


def spectra_figure(runs: dict, path: Path) -> Path:
    from ...viz.figures import save_figure, subplots

    fig, axes = subplots(len(runs), 1, figsize=(9, 2.4 * len(runs)), sharex=True)
    for ax, (n, (scene, r)) in zip(axes, runs.items(), strict=True):
        s = amplitude_spectrum(r.output, scene.output_rate)
        keep = s.frequencies <= 200e3
        ax.plot(s.frequencies[keep] / 1e3, s.amplitudes[keep] * 1e3, color="k", lw=0.9)
        f = scene.drive.frequency
        k = PAPER[n]["k"]
        ax.axvline(f / k / 1e3, color="tab:red", lw=0.8, ls="--", label=f"f/{k} (paper's lowest line)")
        marks = line_marks(r.output, scene.output_rate, f / k)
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

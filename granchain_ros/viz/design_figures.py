"""`granchain design --report DIR`: the trade-off front, the margin map, the design's waveform and spectrum."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np


def design_figures(result: Any, folder: str | Path) -> list[Path]:  # noqa: ANN401 - a studies.design DesignResult
    """Write the design's figures into `folder`; returns their paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    t = result.target
    ok = [c for c in result.candidates if c.meets]
    rest = [c for c in result.candidates if not c.meets and not c.metrics.get("error")]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    ax1.scatter([c.params.get("horn.drive.amplitude", np.nan) * 1e6 for c in rest], [c.peak for c in rest], s=8,
                c="0.7", label="misses the target")  # fmt: skip
    ax1.scatter([c.params.get("horn.drive.amplitude", np.nan) * 1e6 for c in ok], [c.peak for c in ok], s=12,
                c="C0", label="meets it")  # fmt: skip
    if result.design is not None:
        ax1.scatter([result.design.params["horn.drive.amplitude"] * 1e6], [result.design.peak], marker="*", s=160,
                    c="C3", label="design")  # fmt: skip
    if t.peak_min is not None:
        ax1.axhline(t.peak_min, color="C3", ls="--", lw=0.8)
    ax1.set(xlabel="tip amplitude [um]", ylabel="peak output velocity [m/s]", title="candidates: peak against drive")
    ax1.legend(fontsize=8)
    if result.margins:
        numbers = list(result.margins)
        by_number = {c.number: c for c in result.candidates}
        ax2.scatter([result.margins[n].level for n in numbers], [by_number[n].peak for n in numbers], c="C0")
        for n in numbers:
            ax2.annotate(str(n), (result.margins[n].level, by_number[n].peak), fontsize=7)
    ax2.set(xlabel="margin (fraction of the robustness box held)", ylabel="peak output velocity [m/s]",
            title="finalists: peak against margin")  # fmt: skip
    fig.tight_layout()
    paths.append(folder / "tradeoff.png")
    fig.savefig(paths[-1], dpi=120)
    plt.close(fig)
    if result.margin is not None:
        m = result.margin
        levels = np.asarray(m.levels)
        fig, ax = plt.subplots(figsize=(5.5, 4.5))
        image = ax.pcolormesh(levels * t.robust_precompression * 100, levels * t.robust_amplitude * 100, m.grid,
                              shading="nearest", cmap="viridis")  # fmt: skip
        for i, la in enumerate(levels):
            for j, lp in enumerate(levels):
                if not m.meets[i, j]:
                    ax.plot(lp * t.robust_precompression * 100, la * t.robust_amplitude * 100, "x", c="C3")
        fig.colorbar(image, label="peak output [m/s] where the target holds")
        ax.set(xlabel="precompression change [%]", ylabel="drive amplitude change [%]",
               title=f"margin map (x: target missed); held {m.level:.0%} of the box")  # fmt: skip
        fig.tight_layout()
        paths.append(folder / "margin_map.png")
        fig.savefig(paths[-1], dpi=120)
        plt.close(fig)
    v = result.verification
    if v is not None and v.t is not None:
        paths.append(_waveform_spectrum(result, folder, plt))
    return paths


def _waveform_spectrum(result: Any, folder: Path, plt: Any) -> Path:  # noqa: ANN401 - a DesignResult, pyplot
    """The verification run's tip and output velocities, and the output's spectrum with the target marked."""
    t, v = result.target, result.verification
    f = result.scene.drive.frequency
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    ax1.plot(v.t * 1e6, v.horn_v, lw=0.6, c="0.6", label="horn tip")
    ax1.plot(v.t * 1e6, v.output, lw=0.8, c="C0", label="last sphere")
    if t.peak_min is not None:
        ax1.axhline(t.peak_min, color="C3", ls="--", lw=0.8, label="target peak")
    ax1.set(xlabel="time [us]", ylabel="velocity [m/s]", title=f"design, verified with {v.method}")
    ax1.legend(fontsize=8)
    spectrum = np.abs(np.fft.rfft(v.output)) * 2 / len(v.output)
    freqs = np.fft.rfftfreq(len(v.output), float(v.t[1] - v.t[0]))
    keep = freqs <= 3 * f
    ax2.plot(freqs[keep] / 1e3, spectrum[keep], c="C0")
    if t.order:
        ax2.axvline(f / t.order / 1e3, color="C3", ls="--", lw=0.8, label=f"f/{t.order}")
    else:
        ax2.axvline(1e-3 / t.period, color="C3", ls="--", lw=0.8, label="1 / target period")
    ax2.axvline(f / 1e3, color="0.5", ls=":", lw=0.8, label="f")
    if "centre" in t.band:  # the centre asked, and where the largest impulse's own spectrum peaks
        low, high = t.band["centre"]
        ax2.axvspan((low or 0.0) / 1e3, (high if high is not None else 3 * f) / 1e3, color="C2", alpha=0.12,
                    label="target band centre")  # fmt: skip
        if v.metrics.get("band_centre") is not None:
            ax2.axvline(v.metrics["band_centre"] / 1e3, color="C2", lw=0.8, label="largest impulse's centre")
    ax2.set(xlabel="frequency [kHz]", ylabel="amplitude [m/s]", title="output spectrum")
    ax2.legend(fontsize=8)
    fig.tight_layout()
    path = folder / "waveform_spectrum.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path

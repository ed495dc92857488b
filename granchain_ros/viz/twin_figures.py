"""Figures of a calibration (`granchain calibrate --report DIR`): measured against twin, the residual, the landscape."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .figures import save_figure, subplots

if TYPE_CHECKING:
    from ..analysis.calibration.result import Calibration


def calibration_figures(result: Calibration, out: str | Path) -> list[Path]:
    """twin_output.png (measured and twin output, the residual below) and, with two keys or more,
    misfit_landscape.png (residual rms / noise floor over the two most correlated keys)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    t = np.arange(len(result.data_output)) / result.rate
    fig, (top, bottom) = subplots(2, 1, figsize=(10, 7), sharex=True)
    top.plot(t * 1e6, result.data_output, color="0.55", lw=0.8, label="measured output")
    top.plot(t * 1e6, result.model_output, color="tab:red", lw=0.8, label="twin output (calibrated)")
    top.set(ylabel="velocity [m/s]", title=f"{result.scene.name}: measured and twin output over the fit's "
            f"{result.window * 1e6:.1f} us")  # fmt: skip
    top.legend(loc="upper right")
    bottom.plot(t * 1e6, result.residual * 1e3, color="k", lw=0.6, label="residual (measured - twin)")
    for sign in (-1, 1):
        bottom.axhline(sign * result.noise_floor * 1e3, color="tab:blue", lw=0.8, ls=":")
    bottom.set(xlabel="time [us]", ylabel="residual [mm/s]",
               title=f"residual rms {result.residual_after * 1e3:.3g} mm/s; dotted: +/- the noise floor "
               f"{result.noise_floor * 1e3:.3g} mm/s")  # fmt: skip
    written = [save_figure(fig, out / "twin_output.png")]
    land = result.landscape
    if land is not None:
        fig, ax = subplots(figsize=(7, 6))
        levels = np.geomspace(max(land.cost.min(), 1e-3), land.cost.max(), 25)
        image = ax.contourf(land.a, land.b, land.cost, levels=levels, norm=_log_norm(), cmap="viridis")
        fig.colorbar(image, ax=ax, label="residual rms / noise floor")
        fitted = {k.name: k.value for k in result.keys}
        ax.plot(fitted[land.keys[0]], fitted[land.keys[1]], "r+", ms=14, mew=2, label="fitted")
        ax.set(xscale="log" if land.a.min() > 0 and land.a.max() / land.a.min() > 20 else "linear",
               yscale="log" if land.b.min() > 0 and land.b.max() / land.b.min() > 20 else "linear",
               xlabel=land.keys[0], ylabel=land.keys[1],
               title="misfit over the two most correlated keys (the others at their fitted values)")  # fmt: skip
        ax.legend(loc="upper right")
        written.append(save_figure(fig, out / "misfit_landscape.png"))
    return written


def _log_norm():  # noqa: ANN202 - a matplotlib norm
    from matplotlib.colors import LogNorm

    return LogNorm()

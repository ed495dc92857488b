"""Static figures (matplotlib, no screen needed): waveforms and spectra as in the paper's Figs. 2-3."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from matplotlib.figure import Figure

from ..analysis.spectrum import amplitude_spectrum, spectral_lines, spectrogram_db

if TYPE_CHECKING:
    from ..physics.scene import Scene


def _waveform_axes(ax: Any, t: np.ndarray, input_velocity: np.ndarray, output_velocity: np.ndarray) -> None:
    """Input (grey; skipped when empty) and output (black) velocity against time [us]."""
    if len(input_velocity):
        ax.plot(t * 1e6, input_velocity, color="0.65", lw=0.8, label="input (horn tip)")
    ax.plot(t * 1e6, output_velocity, color="k", lw=0.9, label="output (last sphere)")
    ax.set(xlabel="time [us]", ylabel="velocity [m/s]")
    ax.legend(loc="upper right")


def _spectrum_axes(ax: Any, output_velocity: np.ndarray, rate: float, drive_frequency: float | None) -> Any:
    """The output's amplitude spectrum up to 500 kHz with its lines (and f/k marks); returns the lines."""
    spectrum = amplitude_spectrum(output_velocity, rate)
    lines = spectral_lines(spectrum)
    keep = spectrum.frequencies <= 500e3
    ax.plot(spectrum.frequencies[keep] / 1e3, spectrum.amplitudes[keep] * 1e3, color="k", lw=0.9)
    ax.plot(lines.frequencies / 1e3, lines.amplitudes * 1e3, "v", color="tab:red", ms=5, label="spectral lines")
    if drive_frequency:
        for k in (1, 2, 3, 4):
            ax.axvline(drive_frequency / k / 1e3, color="tab:blue", lw=0.6, ls=":")
    ax.set(xlabel="frequency [kHz] (dotted: f, f/2, f/3, f/4)", ylabel="amplitude [mm/s]")
    ax.legend(loc="upper right")
    return lines


def waveform_and_spectrum(
    t: np.ndarray,
    input_velocity: np.ndarray,
    output_velocity: np.ndarray,
    path: str | Path,
    title: str = "",
    drive_frequency: float | None = None,
) -> Path:
    """Input and output velocity against time, and the output's amplitude spectrum with its lines."""
    fig, (top, bottom) = subplots(2, 1, figsize=(9, 7))
    _waveform_axes(top, t, input_velocity, output_velocity)
    top.set_title(title)
    _spectrum_axes(bottom, output_velocity, 1.0 / (t[1] - t[0]), drive_frequency)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    return save_figure(fig, path)


@dataclass
class RunData:
    """What the figures show: the vibrometer channels and, when there is one, the chain's state."""

    title: str
    t: np.ndarray  # s
    input: np.ndarray  # m/s (may be empty: a one-channel measurement)
    output: np.ndarray  # m/s
    drive_frequency: float | None = None  # Hz
    chain_t: np.ndarray | None = None  # s
    displacement: np.ndarray | None = None  # m, T x N
    velocity: np.ndarray | None = None  # m/s, T x N
    force: np.ndarray | None = None  # N, T x N+1
    radius: float | None = None  # m

    @property
    def sample_rate(self) -> float:
        return 1.0 / (self.t[1] - self.t[0])


def scene_data(scene: Scene) -> RunData:
    """Simulate `scene` (the virtual vibrometer's input and output, and the chain)."""
    from ..physics.simulate import simulate

    r = simulate(scene)
    return RunData(scene.name, r.t, r.horn_v, r.output, scene.drive.frequency, r.t, r.u, r.v, r.force, scene.radius)


def subplots(*grid: int, figsize: tuple[float, float], **kwargs: Any) -> tuple[Figure, Any]:
    """A figure and its axes (matplotlib's object API: no pyplot, no GUI backend, nothing global)."""
    fig = Figure(figsize=figsize, layout="constrained")
    return fig, fig.subplots(*grid, **kwargs)


def image_formats() -> list[str]:
    """The file endings (without the dot) matplotlib can write here: pgf only where xelatex is installed."""
    import shutil

    from matplotlib.backend_bases import FigureCanvasBase

    formats = sorted(FigureCanvasBase.get_supported_filetypes())
    return [f for f in formats if f != "pgf" or shutil.which("xelatex")]


def save_figure(fig: Any, path: str | Path, dpi: int = 110) -> Path:
    """Write `fig` to `path` atomically (`granchain_ros.base.outputs.atomic_path`), in the format its ending names."""
    from ..base.outputs import atomic_path

    path = Path(path)
    with atomic_path(path) as temporary:
        fig.savefig(temporary, dpi=dpi, format=path.suffix[1:].lower() or None)
    return path


def write_figures(data: RunData, out: str | Path) -> list[Path]:
    """PNG figures of the Rerun views: fig2_waveforms, fig3_spectrum, spectrogram, and with a chain
    fig9_velocities, fig11_displacements, chain_forces (space-time map of contact forces)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    fig, ax = subplots(figsize=(9, 4))
    _waveform_axes(ax, data.t, data.input, data.output)
    ax.set_title(f"{data.title}: input and output velocity")
    written.append(save_figure(fig, out / "fig2_waveforms.png"))

    fig, ax = subplots(figsize=(9, 4))
    lines = _spectrum_axes(ax, data.output, data.sample_rate, data.drive_frequency)
    ax.set_title(f"{data.title}: output spectrum, lowest line {lines.lowest / 1e3:.2f} kHz")
    written.append(save_figure(fig, out / "fig3_spectrum.png"))

    result = spectrogram_db(data.output, data.sample_rate)
    if result is not None:
        f, ts, db = result
        fig, ax = subplots(figsize=(9, 4))
        mesh = ax.pcolormesh((data.t[0] + ts) * 1e6, f / 1e3, db, shading="auto", cmap="viridis")
        fig.colorbar(mesh, ax=ax, label="dB re 1 m/s")
        ax.set(xlabel="time [us]", ylabel="frequency [kHz]", title=f"{data.title}: output spectrogram")
        written.append(save_figure(fig, out / "spectrogram.png"))

    if data.displacement is not None and data.velocity is not None:
        n = data.displacement.shape[1]
        for name, values, unit, scale in (("fig9_velocities", data.velocity, "m/s", 1.0),
                                          ("fig11_displacements", data.displacement, "um", 1e6)):  # fmt: skip
            fig, axes = subplots(n, 1, figsize=(9, 1.2 + 0.9 * n), sharex=True)
            for i, ax in enumerate(np.atleast_1d(axes)):
                ax.plot(data.chain_t * 1e6, values[:, i] * scale, color="k", lw=0.8)
                ax.set_ylabel(f"{i + 1} [{unit}]")
            np.atleast_1d(axes)[-1].set_xlabel("time [us]")
            np.atleast_1d(axes)[0].set_title(f"{data.title}: {name.split('_')[1]} of spheres 1 (top) to {n}")
            written.append(save_figure(fig, out / f"{name}.png"))
        if data.force is not None:
            fig, ax = subplots(figsize=(9, 4))
            mesh = ax.pcolormesh(data.chain_t * 1e6, np.arange(data.force.shape[1]), data.force.T, shading="nearest",
                                 cmap="viridis")  # fmt: skip
            fig.colorbar(mesh, ax=ax, label="contact force [N] (0: open)")
            ax.set(xlabel="time [us]", ylabel="contact (0: horn, N: wall)", title=f"{data.title}: contact forces")
            written.append(save_figure(fig, out / "chain_forces.png"))
    return written

"""Static figures (matplotlib, no screen needed): waveforms and spectra as in the paper's Figs. 2-3."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..analysis.spectrum import amplitude_spectrum, spectral_lines  # noqa: E402


def waveform_and_spectrum(
    t: np.ndarray,
    input_velocity: np.ndarray,
    output_velocity: np.ndarray,
    path: str | Path,
    title: str = "",
    drive_frequency: float | None = None,
) -> Path:
    """Input and output velocity against time, and the output's amplitude spectrum with its lines."""
    rate = 1.0 / (t[1] - t[0])
    spectrum = amplitude_spectrum(output_velocity, rate)
    lines = spectral_lines(spectrum)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 7), constrained_layout=True)
    top.plot(t * 1e6, input_velocity, color="0.65", lw=0.8, label="input (horn tip)")
    top.plot(t * 1e6, output_velocity, color="k", lw=0.9, label="output (last sphere)")
    top.set_xlabel("time [us]")
    top.set_ylabel("velocity [m/s]")
    top.legend(loc="upper right")
    top.set_title(title)
    keep = spectrum.frequencies <= 500e3
    bottom.plot(spectrum.frequencies[keep] / 1e3, spectrum.amplitudes[keep] * 1e3, color="k", lw=0.9)
    bottom.plot(lines.frequencies / 1e3, lines.amplitudes * 1e3, "v", color="tab:red", ms=5, label="spectral lines")
    if drive_frequency:
        for k in (1, 2, 3, 4):
            bottom.axvline(drive_frequency / k / 1e3, color="tab:blue", lw=0.6, ls=":")
    bottom.set_xlabel("frequency [kHz] (dotted: f, f/2, f/3, f/4)")
    bottom.set_ylabel("amplitude [mm/s]")
    bottom.legend(loc="upper right")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path

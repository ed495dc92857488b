"""The metrics of one driven run: locking orders (spectral, impulse, sustained), spectral lines, impulse period
and peak velocities, as the sweep rows, the regime map, the paper-drive study and the benchmarks record them."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .periodicity import impulse_order, impulses, sustained_order
from .spectrum import Spectrum, amplitude_spectra, amplitude_spectrum, impulse_period, locking_order, spectral_lines

if TYPE_CHECKING:
    from ..physics.scene import Scene


def run_metrics(scene: Scene, rate: float, horn_v: np.ndarray, first_v: np.ndarray, output: np.ndarray,
                spectrum: Spectrum | None = None) -> dict:  # fmt: skip
    """The metrics of one driven run, by name: a sweep's row (the sweep's `METRICS` lists its columns), the
    regime map's and the paper-drive study's numbers, the batch benchmark's check. `spectrum`: the output's
    `amplitude_spectrum` when already computed (`batch_spectra`)."""
    f = scene.drive.frequency
    lines = spectral_lines(spectrum if spectrum is not None else amplitude_spectrum(output, rate))
    # `periodicity.spectral_order`'s reading of the same spectrum (computed once: the FFT is most of a row's cost).
    k_spec, k_imp = locking_order(lines.lowest, f), impulse_order(output, rate, f)
    # Over the last drive periods of the burst: meaningful for a long drive (the regime map's 60-cycle sweep).
    k_sustained, residual = sustained_order(output, rate, f, scene.drive.duration)
    return {
        "spheres": scene.spheres,
        "drive_frequency": f,
        "tip_amplitude": scene.drive.amplitude,
        "locking_order": k_spec if k_spec is not None and k_spec == k_imp else None,
        "spectral_order": k_spec,
        "impulse_order": k_imp,
        "impulse_count": len(impulses(output, rate)),
        "sustained_order": k_sustained,
        "sustained_residual": residual if np.isfinite(residual) else None,  # None: the record is too short
        "lowest_line": lines.lowest,
        "impulse_period": impulse_period(output, rate),
        "peak_input_velocity": float(np.max(np.abs(horn_v))),
        "peak_first_velocity": float(np.max(first_v)),
        "peak_output_velocity": float(np.max(output)),
    }


def batch_spectra(scenes: list[Scene], outputs: list[np.ndarray], workers: int = 1) -> list[Spectrum | None]:
    """The output spectra of a batch's runs for `run_metrics`: the records of one length and output rate in one
    `amplitude_spectra` call (on `workers` threads), the same numbers as one `amplitude_spectrum` a run. A record
    too short for a spectrum gets None (`run_metrics` then raises for that run alone)."""
    spectra: list[Spectrum | None] = [None] * len(scenes)
    groups: dict[tuple[int, float], list[int]] = {}
    for i, (scene, output) in enumerate(zip(scenes, outputs, strict=True)):
        groups.setdefault((len(output), scene.output_rate), []).append(i)
    for (length, rate), members in groups.items():
        if length < 2:
            continue
        for i, spectrum in zip(members, amplitude_spectra(np.stack([outputs[i] for i in members]), rate, workers),
                               strict=True):  # fmt: skip
            spectra[i] = spectrum
    return spectra

"""The metrics of one driven run: locking orders (spectral, impulse, sustained), spectral lines, impulse period
and peak velocities, as the sweep rows, the regime map, the paper-drive study and the benchmarks record them."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .periodicity import impulse_order, impulses, sustained_order
from .spectrum import amplitude_spectrum, impulse_period, locking_order, spectral_lines

if TYPE_CHECKING:
    from ..physics.scene import Scene


def run_metrics(scene: Scene, rate: float, horn_v: np.ndarray, first_v: np.ndarray, output: np.ndarray) -> dict:
    """The metrics of one driven run, by name: a sweep's row (the sweep's `METRICS` lists its columns), the
    regime map's and the paper-drive study's numbers, the batch benchmark's check."""
    f = scene.drive.frequency
    lines = spectral_lines(amplitude_spectrum(output, rate))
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

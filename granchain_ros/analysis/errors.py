"""Error metrics of a run against a reference run on the same output grid."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .spectrum import amplitude_spectrum, impulse_period, spectral_lines


@dataclass(frozen=True)
class Errors:
    relative_l2: float  # ||v - v_ref|| / ||v_ref|| of the output velocity
    max_error: float  # m/s, max |v - v_ref|
    lowest_line: float  # Hz, lowest line minus the reference's
    impulse_period: float  # s, period minus the reference's


def output_errors(output: np.ndarray, reference: np.ndarray, sample_rate: float) -> Errors:
    """Errors of an output-velocity record against the reference record (same samples)."""
    x, r = np.asarray(output, dtype=float), np.asarray(reference, dtype=float)
    if x.shape != r.shape:
        raise ValueError(f"the run has {x.shape} samples, the reference {r.shape}")
    diff = x - r
    line = spectral_lines(amplitude_spectrum(x, sample_rate)).lowest
    line_ref = spectral_lines(amplitude_spectrum(r, sample_rate)).lowest
    return Errors(
        relative_l2=float(np.linalg.norm(diff) / np.linalg.norm(r)),
        max_error=float(np.max(np.abs(diff))),
        lowest_line=line - line_ref,
        impulse_period=impulse_period(x, sample_rate) - impulse_period(r, sample_rate),
    )

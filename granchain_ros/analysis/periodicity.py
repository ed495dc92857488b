"""Is the output an impulse train of period k / f? The locking order of the regime map.

Two readings, each a test of "the output is periodic with period k/f":
- the spectrum: the lowest spectral line sits at f/k (`spectrum.locking_order`, the paper's);
- the impulses: the spacing of consecutive output impulses (peaks of at least half the
  largest) is k drive periods for at least 75% of them, within 10% (`impulse_order`).
`locked_order` is k when both readings give the same k, else None: a line at f/k with
impulses at irregular times is not a locked train, nor is a regular train whose spectrum
puts its lowest line elsewhere.
"""

from __future__ import annotations

import numpy as np
from scipy.signal import find_peaks

from .spectrum import amplitude_spectrum, locking_order, spectral_lines

#: Impulses: peaks of at least this share of the largest, at least 2 us apart.
RELATIVE_HEIGHT = 0.5
#: A spacing counts as k periods when within this share of k/f ...
SPACING_TOLERANCE = 0.10
#: ... and the train is periodic when at least this share of the spacings do.
REGULAR_SHARE = 0.75


def impulse_order(signal: np.ndarray, sample_rate: float, drive_frequency: float) -> int | None:
    """k when the output's impulses come every k drive periods (see the module text), else None."""
    x = np.asarray(signal, dtype=float)
    if len(x) < 3 or not np.any(x > 0):
        return None
    peaks, _ = find_peaks(x, height=RELATIVE_HEIGHT * x.max(), distance=max(1, int(2.0e-6 * sample_rate)))
    if len(peaks) < 3:
        return None
    spacing = np.diff(peaks) / sample_rate * drive_frequency  # in drive periods
    k = int(round(float(np.median(spacing))))
    if k < 1:
        return None
    regular = np.mean(np.abs(spacing - k) <= SPACING_TOLERANCE * k)
    return k if regular >= REGULAR_SHARE else None


def spectral_order(signal: np.ndarray, sample_rate: float, drive_frequency: float) -> int | None:
    """k when the lowest spectral line is at f/k (the paper's reading), else None."""
    return locking_order(spectral_lines(amplitude_spectrum(signal, sample_rate)).lowest, drive_frequency)


def locked_order(signal: np.ndarray, sample_rate: float, drive_frequency: float) -> int | None:
    """k when spectrum and impulses agree on period k/f, else None."""
    k = spectral_order(signal, sample_rate, drive_frequency)
    return k if k is not None and impulse_order(signal, sample_rate, drive_frequency) == k else None

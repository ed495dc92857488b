"""Is the output an impulse train of period k / f? The locking order of the regime map, and whether it lasts.

Locking is a reading of a transient: the train of impulses a 20-cycle burst leaves at the
output (the paper's experiment), often only a handful of impulses. Two readings, each a test
of "the output is periodic with period k/f":
- the spectrum: the lowest spectral line sits at f/k (`spectrum.locking_order`, the paper's);
- the impulses: the spacing of consecutive output impulses (peaks of at least half the
  largest) is k drive periods for at least 75% of them, within 10% (`impulse_order`).
`locked_order` is k when both readings give the same k, else None: a line at f/k with
impulses at irregular times is not a locked train, nor is a regular train whose spectrum
puts its lowest line elsewhere.

Whether the train lasts is a separate test (`sustained_order`): under a long drive (the
regime map uses 60 cycles), compare the output with itself k drive periods later over the last
SUSTAINED_PERIODS periods of the drive. The normalised residual

    rho_k = rms(x(t + kT) - x(t)) / sqrt(rms(x(t))^2 + rms(x(t + kT))^2)

is 0 for a waveform that repeats every kT, about 1 for two unrelated stretches of waveform
(uncorrelated, equal rms) and at most sqrt(2) (x(t + kT) = -x(t)). The output is sustained-periodic
at the smallest k <= SUSTAINED_MAX_ORDER with rho_k < SUSTAINED_THRESHOLD.
"""

from __future__ import annotations

import math

import numpy as np

from .peaks import find_peaks
from .spectrum import amplitude_spectrum, locking_order, spectral_lines

#: Impulses: peaks of at least this share of the largest, at least 2 us apart.
RELATIVE_HEIGHT = 0.5
#: A spacing counts as k periods when within this share of k/f ...
SPACING_TOLERANCE = 0.10
#: ... and the train is periodic when at least this share of the spacings do.
REGULAR_SHARE = 0.75

#: The sustained-periodicity test: the drive periods compared (ending where the drive ends) ...
SUSTAINED_PERIODS = 12
#: ... the largest order tried ...
SUSTAINED_MAX_ORDER = 6
#: ... and the residual below which the output repeats. 0.05 is 40x or more above what the weakest drive of the
#: regime map (0.05 um, 60 cycles) gives for every chain length (4e-4 to 1.2e-3: the horn's last growth and linear
#: interpolation between samples) and 20x below the 1 of unrelated waveforms; a waveform that repeats within 5% rms
#: is the same train to the eye. The residuals of the map spread without a gap, so this is a choice: the report
#: counts the cells on either side of it.
SUSTAINED_THRESHOLD = 0.05
#: The drive of the sustained test in the regime map and the report [cycles]: with the Q = 40 horn the tip is
#: within 4% of its steady amplitude (1 - exp(-pi n / Q)) from cycle 42, where the compared stretch begins.
SUSTAINED_CYCLES = 60


def impulses(signal: np.ndarray, sample_rate: float) -> np.ndarray:
    """Sample indices of the output's impulses: peaks of at least RELATIVE_HEIGHT of the largest, 2 us apart."""
    x = np.asarray(signal, dtype=float)
    if len(x) < 3 or not np.any(x > 0):
        return np.zeros(0, dtype=int)
    peaks = find_peaks(x, height=RELATIVE_HEIGHT * x.max(), distance=max(1, int(2.0e-6 * sample_rate)))
    return peaks


def impulse_order(signal: np.ndarray, sample_rate: float, drive_frequency: float) -> int | None:
    """k when the output's impulses come every k drive periods (see the module text), else None."""
    peaks = impulses(signal, sample_rate)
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


def periodicity_residual(
    signal: np.ndarray, sample_rate: float, drive_frequency: float, k: int, end: float,
    periods: int = SUSTAINED_PERIODS,
) -> float:  # fmt: skip
    """rho_k (module text) over t in [end - (periods + k) T, end - kT], T = 1/f, times [s] from the first sample
    (`end` is taken as the record's last sample when it lies beyond it).

    x(t + kT) is interpolated linearly between samples (kT is rarely a whole number of samples).
    nan when the record does not reach back that far or the signal is zero there.
    """
    x = np.asarray(signal, dtype=float)
    period = 1.0 / drive_frequency
    end = min(end, (len(x) - 1) / sample_rate)
    start = end - (periods + k) * period
    if start < 0.0 or start >= end - k * period:
        return float("nan")
    first, last = int(math.ceil(start * sample_rate)), int(math.floor((end - k * period) * sample_rate))
    now = x[first : last + 1]
    position = np.arange(first, last + 1) + k * period * sample_rate  # in samples
    index = np.minimum(position.astype(np.int64), len(x) - 2)
    fraction = position - index
    later = x[index] * (1.0 - fraction) + x[index + 1] * fraction
    scale = np.sqrt(np.mean(now**2) + np.mean(later**2))
    if not scale > 0:
        return float("nan")
    return float(np.sqrt(np.mean((later - now) ** 2)) / scale)


def sustained_order(
    signal: np.ndarray, sample_rate: float, drive_frequency: float, end: float
) -> tuple[int | None, float]:
    """(k, rho_k): the smallest k <= SUSTAINED_MAX_ORDER with rho_k < SUSTAINED_THRESHOLD over the last
    SUSTAINED_PERIODS drive periods before `end` [s] (the end of the drive); (None, the smallest rho_k) when
    none repeats; (None, nan) when the record is too short."""
    residuals = [periodicity_residual(signal, sample_rate, drive_frequency, k, end)
                 for k in range(1, SUSTAINED_MAX_ORDER + 1)]  # fmt: skip
    for k, rho in enumerate(residuals, start=1):
        if rho < SUSTAINED_THRESHOLD:
            return k, rho
    finite = [r for r in residuals if np.isfinite(r)]
    return None, (min(finite) if finite else float("nan"))


#: A spectral line sits at a multiple of f/k when within this share of the spectrum's bin (1 / record length) of
#: one. A parabola-refined line of a 600 us record lies within 0.21 bins of a pure tone's frequency (measured for
#: tones of 18-40 kHz with a flat or a burst-shaped envelope and a third harmonic), so 0.3 bins is 1.4x that error.
LINE_TOLERANCE_BINS = 0.3


def multiple_of(frequency: float, base: float, resolution: float) -> int | None:
    """m >= 1 when `frequency` [Hz] is within LINE_TOLERANCE_BINS x `resolution` [Hz] of m x `base` [Hz], else None."""
    if not (np.isfinite(frequency) and base > 0):
        return None
    m = int(round(frequency / base))
    if m >= 1 and abs(frequency - m * base) <= LINE_TOLERANCE_BINS * resolution:
        return m
    return None

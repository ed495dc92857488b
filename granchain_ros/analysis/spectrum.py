"""The paper's amplitude spectrum, its spectral lines and the period of an impulse train."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.fft

from .peaks import find_peaks


@dataclass(frozen=True)
class Spectrum:
    frequencies: np.ndarray  # Hz
    amplitudes: np.ndarray  # same unit as the signal


def amplitude_spectrum(signal: np.ndarray, sample_rate: float, pad_to: int | None = None) -> Spectrum:
    """Vector magnitude of the two Fourier-series coefficients at each frequency (the paper's Sec. II).

    For x(t) = a0 + sum_k (a_k cos + b_k sin), amplitude_k = sqrt(a_k^2 + b_k^2) = 2 |X_k| / N
    (and |X_0| / N at DC), with X the FFT of the N samples. `pad_to` zero-pads for a finer
    frequency grid; amplitudes stay normalised to the real number of samples. The FFT is scipy.fft's:
    numpy's pocketfft gives the same bits, but scipy's keeps the plan of a length between calls (a sweep's
    or a design's records all have one length: 60001 samples took 4.3 ms in numpy, 2.9 ms in scipy).
    """
    x = np.asarray(signal, dtype=float)
    n = len(x)
    if n < 2:
        raise ValueError("a spectrum needs at least two samples")
    size = max(n, pad_to or n)
    return Spectrum(np.fft.rfftfreq(size, d=1.0 / sample_rate), _amplitudes(scipy.fft.rfft(x, n=size), n, size))


def amplitude_spectra(signals: np.ndarray, sample_rate: float, workers: int = 1) -> list[Spectrum]:
    """`amplitude_spectrum` of each row of `signals` (R x N, one length and rate), in one FFT call over the 2-D
    array on `workers` threads: the same numbers, bit for bit, as one call a row (pocketfft transforms each row
    alike), in half the time on two cores (a batch's records: 60001 samples, 3.3 ms a row one at a time, 1.6 ms
    in one call on two threads)."""
    x = np.asarray(signals, dtype=float)
    if x.ndim != 2 or x.shape[1] < 2:
        raise ValueError("spectra need a 2-D array of records of at least two samples")
    n = x.shape[1]
    amplitudes = _amplitudes(scipy.fft.rfft(x, axis=1, workers=max(1, workers)), n, n)
    frequencies = np.fft.rfftfreq(n, d=1.0 / sample_rate)
    return [Spectrum(frequencies, row) for row in amplitudes]


def _amplitudes(coefficients: np.ndarray, n: int, size: int) -> np.ndarray:
    """2 |X_k| / n, halved at DC and (for an even length) at Nyquist, along the last axis."""
    amplitudes = 2.0 * np.abs(coefficients) / n
    amplitudes[..., 0] /= 2.0
    if size % 2 == 0:
        amplitudes[..., -1] /= 2.0
    return amplitudes


@dataclass(frozen=True)
class Lines:
    frequencies: np.ndarray  # Hz, ascending
    amplitudes: np.ndarray

    @property
    def lowest(self) -> float:
        """Frequency of the lowest line [Hz] (nan when there is none)."""
        return float(self.frequencies[0]) if len(self.frequencies) else float("nan")


def spectral_lines(
    spectrum: Spectrum,
    relative_height: float = 0.25,
    min_frequency: float = 5.0e3,
    max_frequency: float | None = None,
) -> Lines:
    """Peaks of an amplitude spectrum at least `relative_height` of its largest peak.

    Peaks below `min_frequency` (DC drift, slow offsets) are ignored. Each line's frequency
    is refined by a parabola through the peak and its neighbours.
    """
    f, a = spectrum.frequencies, spectrum.amplitudes
    band = f >= min_frequency
    if max_frequency is not None:
        band &= f <= max_frequency
    if not band.any() or not np.any(a[band] > 0):
        return Lines(np.zeros(0), np.zeros(0))
    top = a[band].max()
    peaks = find_peaks(a, height=relative_height * top, prominence=0.5 * relative_height * top)
    peaks = peaks[band[peaks]]
    freqs, amps = [], []
    df = f[1] - f[0]
    for p in peaks:
        if 0 < p < len(a) - 1:
            left, mid, right = a[p - 1], a[p], a[p + 1]
            curvature = left - 2.0 * mid + right
            shift = 0.5 * (left - right) / curvature if curvature != 0 else 0.0
            freqs.append(f[p] + shift * df)
            amps.append(mid - 0.25 * (left - right) * shift)
        else:
            freqs.append(f[p])
            amps.append(a[p])
    return Lines(np.asarray(freqs), np.asarray(amps))


def impulse_period(signal: np.ndarray, sample_rate: float, relative_height: float = 0.5) -> float:
    """Median spacing [s] of the impulses of a train: peaks above `relative_height` of the largest.

    Returns nan when fewer than two impulses are found.
    """
    x = np.asarray(signal, dtype=float)
    if len(x) < 3 or not np.any(x > 0):
        return float("nan")
    peaks = find_peaks(x, height=relative_height * x.max(), distance=max(1, int(2.0e-6 * sample_rate)))
    if len(peaks) < 2:
        return float("nan")
    return float(np.median(np.diff(peaks))) / sample_rate


def locking_order(lowest_line: float, drive_frequency: float, tolerance: float = 0.05) -> int | None:
    """k when the lowest line sits at drive_frequency / k (within `tolerance` relative), else None."""
    if not np.isfinite(lowest_line) or lowest_line <= 0:
        return None
    k = round(drive_frequency / lowest_line)
    if k >= 1 and abs(drive_frequency / k - lowest_line) <= tolerance * drive_frequency / k:
        return int(k)
    return None


#: The spectrogram's view of the output: averaged down to this rate [Hz], 256-point segments, up to this frequency.
SPECTROGRAM_RATE = 2.0e6
SPECTROGRAM_MAX_FREQUENCY = 400.0e3


def spectrogram_db(signal: np.ndarray, sample_rate: float) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """(frequencies [Hz], segment centres [s from the first sample], power [dB re 1 (unit)^2], F x T) of a signal.

    The signal is first averaged over blocks down to about SPECTROGRAM_RATE (a boxcar low-pass
    before decimating), then cut into 256-point segments overlapping by 7/8. None when too short.
    """
    from scipy.signal import spectrogram

    x = np.asarray(signal, dtype=float)
    factor = max(1, int(round(sample_rate / SPECTROGRAM_RATE)))
    usable = len(x) // factor * factor
    x = x[:usable].reshape(-1, factor).mean(axis=1)
    nperseg = min(256, len(x))
    if nperseg < 16:
        return None
    f, t, power = spectrogram(x, fs=sample_rate / factor, nperseg=nperseg, noverlap=nperseg * 7 // 8,
                              scaling="spectrum")  # fmt: skip
    keep = f <= SPECTROGRAM_MAX_FREQUENCY
    return f[keep], t, 10.0 * np.log10(np.maximum(power[keep], 1e-16))

"""The band of one impulse: the centre frequency and the -6 dB width of the amplitude spectrum of the output's
largest impulse (a design target's `band`, docs/design.md).

What is measured, step by step:

- **The impulse.** The largest of the output's impulses (`periodicity.impulses`: peaks of at least half the
  largest, 2 us apart), i.e. the impulse that carries the record's peak velocity, the one a target's `peak` is
  read on, so that band and peak describe the same impulse. It is taken over the whole record, not only while
  the horn is driven: the chain delays and rings, and its largest impulse often comes after the burst ends (the
  2-sphere f/2 train at 0.5 um: the burst ends at 274 us, the largest impulse arrives at 296 us).
- **The window.** From the midpoint between that impulse and the previous one to the midpoint between it and
  the next: the widest window that holds this impulse and no other, whatever the train's period (a fixed
  fraction of the period would cut a long impulse of a slow train or take in a neighbour of an irregular one).
  An impulse with a neighbour on one side only gets the same half-width on the other side (cut at the record's
  ends); a lone impulse has no window and no band (None). The window is rectangular: no taper, which would
  reshape an impulse that fills its window; the signal's level at the window's edges stays in. The spectrum's
  second lobe is then 0.27-0.38 of its maximum for the paper-6 chains measured (2 spheres at 0.3-0.8 um, 6 at
  1 um, 400 us), below the half that would move the -6 dB ends onto it.
- **The spectrum.** `numpy.fft.rfft` of the window zero-padded to PADDING times its length (rounded up to a
  power of two): bins of 1 / (PADDING x window duration), 1.5 kHz for the 27 us window of an f/2 train at
  73 kHz, against -6 dB widths of tens of kHz.
- **The centre** is the frequency of the spectrum's maximum, refined by a parabola through the highest bin
  and its two neighbours (0 Hz when the maximum is the DC bin). Not the amplitude-weighted mean frequency: the
  1/f sidelobes of the window's edges (and of every kink in the waveform) carry a weight that grows with the
  bandwidth, so that mean depends on the sample rate (5.5 MHz at 100 MHz sampling for the f/2 impulse above,
  whose spectrum peaks at 43 kHz), while the peak does not.
- **The -6 dB width** is the span from the lowest to the highest frequency where the amplitude is at least half
  its maximum (20 log10(1/2) = -6.02 dB), each end interpolated linearly between the bins on either side of the
  crossing; 0 Hz is the lowest end when the DC bin is within half of the maximum (a one-signed impulse).

What the window does to the band: a rectangle of length T alone has a spectrum |sinc(f T)| that falls to half at
f = 0.603 / T, a -6 dB width of 1.21 / T for a carrier under a flat envelope (0.60 / T for one-signed). The
chain's impulses fill their window (its velocity never rests between impulses), so for a regular train (T the
impulse period) that width is a floor of the same order as what is measured: 44 kHz for the 2-sphere f/2 train's
27.3 us, against the 46-54 kHz measured over 0.3-0.8 um; 30 kHz for the 6-sphere chain's 39.7 us window, against
64 kHz. The band of a train's impulse reads its period as much as its shape, and a width well below 1.2 / T is
out of reach of a band-pass impulse.

For a Gaussian impulse exp(-t^2 / (2 s^2)) the amplitude spectrum is a Gaussian in f of sigma_f = 1 / (2 pi s),
whose maximum is at 0 Hz and which falls to half at f = sigma_f sqrt(2 ln 2): centre 0, width
sqrt(2 ln 2) / (2 pi s). A Gaussian-windowed carrier f0 (f0 >> sigma_f) has centre f0 and width
2 sigma_f sqrt(2 ln 2) (tests/studies/test_design.py holds both).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .periodicity import impulses

#: The window is zero-padded to this many times its length (then to a power of two) before its FFT.
PADDING = 16


@dataclass(frozen=True)
class Band:
    centre: float  # Hz: the frequency of the spectrum's maximum
    width: float  # Hz: from the lowest to the highest frequency within half of the maximum (-6 dB)
    low: float  # Hz: the lowest of those frequencies
    high: float  # Hz: the highest
    resolution: float  # Hz: the zero-padded spectrum's bin
    window: tuple[int, int]  # the impulse's samples [start, stop)


def _crossing(f: np.ndarray, a: np.ndarray, inside: int, outside: int, half: float) -> float:
    """The frequency between bins `inside` (a >= half) and `outside` (a < half) where a crosses half, linearly."""
    share = (a[inside] - half) / (a[inside] - a[outside])
    return float(f[inside] + share * (f[outside] - f[inside]))


def pulse_band(pulse: np.ndarray, sample_rate: float, padding: int = PADDING) -> tuple[float, float, float, float,
                                                                                          float]:  # fmt: skip
    """(centre, width, low, high, resolution) [Hz] of one windowed impulse's amplitude spectrum (module text)."""
    x = np.asarray(pulse, dtype=float)
    if len(x) < 2 or not np.all(np.isfinite(x)) or not np.any(x != 0):
        raise ValueError("an impulse's band needs at least two finite samples, not all zero")
    size = 1 << math.ceil(math.log2(padding * len(x)))
    a = np.abs(np.fft.rfft(x, n=size))
    f = np.fft.rfftfreq(size, d=1.0 / sample_rate)
    top = int(np.argmax(a))
    centre = float(f[top])
    if 0 < top < len(a) - 1:
        left, mid, right = a[top - 1], a[top], a[top + 1]
        curvature = left - 2.0 * mid + right
        if curvature < 0:
            centre += 0.5 * (left - right) / curvature * float(f[1])
    half = 0.5 * a[top]
    above = np.flatnonzero(a >= half)
    first, last = int(above[0]), int(above[-1])
    low = _crossing(f, a, first, first - 1, half) if first > 0 else 0.0
    high = _crossing(f, a, last, last + 1, half) if last < len(a) - 1 else float(f[-1])
    return centre, high - low, low, high, float(f[1])


def impulse_window(signal: np.ndarray, sample_rate: float) -> tuple[int, int] | None:
    """[start, stop) of the largest impulse's window (module text); None with fewer than two impulses."""
    x = np.asarray(signal, dtype=float)
    peaks = impulses(x, sample_rate)
    if len(peaks) < 2:
        return None
    j = int(np.argmax(x[peaks]))
    p = int(peaks[j])
    before = (p - int(peaks[j - 1])) // 2 if j > 0 else None
    after = (int(peaks[j + 1]) - p) // 2 if j < len(peaks) - 1 else None
    before = before if before is not None else after
    after = after if after is not None else before
    return max(0, p - before), min(len(x), p + after + 1)


def impulse_band(signal: np.ndarray, sample_rate: float) -> Band | None:
    """The band of the output's largest impulse (module text); None when the output has no train (< 2 impulses)."""
    window = impulse_window(signal, sample_rate)
    if window is None:
        return None
    centre, width, low, high, resolution = pulse_band(np.asarray(signal, dtype=float)[slice(*window)], sample_rate)
    return Band(centre, width, low, high, resolution, window)

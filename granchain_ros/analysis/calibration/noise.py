"""A channel's noise: its level and colour (`Noise`), estimated robustly from the samples before the channel first
leaves its starting level (the quiet start: pre-trigger samples, or the last sphere at rest before the first
impulse reaches it), else from the spectrum: above fs/4, or for the drive channel between 2 f and fs/4.

The level is the rms of one sample (what a residual is weighted by): 1.4826 x the median absolute deviation of
the quiet start after a straight line is removed (an offset and a drift do not enter it, an outlier hardly does).
The colour is an AR(p) model fitted to the same samples (Yule-Walker): a decoder's low-pass makes neighbouring
samples correlated, and the misfit test whitens residuals with this model, the uncertainty takes the correlation
into the covariance, and the input-noise refits draw noise of this colour. Without a quiet start the level is the
periodogram's mean above fs/4 (white assumed there), or for the drive channel (the horn tip, which holds nothing
but the drive's line) its median between 2 f and fs/4 (`estimate_noise`), and a channel may borrow another
channel's colour (the two channels of one vibrometer pass the same decoder band).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

#: Fewest quiet samples a level and colour are estimated from.
QUIET_SAMPLES = 48

#: Samples of the moving average that finds where a record first leaves its starting level.
SMOOTHING = 16

#: The moving average leaves the starting level at DEPARTURE x the robust scale x sqrt(g) (`quiet_start`).
DEPARTURE = 1.5

#: Share of the detected quiet start kept, and the largest ratio of its halves' robust scales (a quiet start is
#: noise: stationary), x sqrt((1 + rho) / (1 - rho)) for correlated samples.
QUIET_KEPT = 0.75
QUIET_STATIONARY = 3.0

#: A channel that borrows another's colour (the input) takes its own quiet start only if its robust scale is
#: within this factor of the channel's spectral level above fs/4: a tip already moving at the first sample (no
#: pre-trigger) looks quiet to the moving average for a few microseconds, and is far above that level.
QUIET_CONSISTENT = 2.0

#: Fewest quiet samples whose colour the drive channel borrows: the input's offset, drift and refits feel the noise
#: at low frequencies, where an AR model of a short quiet start is rough (measured: from 48 samples under a 1.5 MHz
#: low-pass, rho_1 = -0.08 where the decoder's is about +0.3, and the input offset's sigma 0.095 mm/s against a
#: scatter of 0.19). Below it the drive channel is drawn white at its level between 2 f and fs/4.
LEND_SAMPLES = 192

#: Highest AR order of the colour model (a 2nd-order low-pass is ARMA(2, 2): a few more AR terms stand for it).
AR_ORDER = 8

#: Taps of the colour model's impulse response used for its autocorrelation and long-run variance.
IMPULSE_TAPS = 256


@dataclass
class Noise:
    """rms [m/s] of one sample, the AR whitening filter `ar` (ar[0] = 1), how it was estimated."""

    rms: float
    method: str
    ar: np.ndarray = field(default_factory=lambda: np.ones(1))
    quiet: int = 0  # samples of the quiet start (0: none)
    level: float = float("nan")  # m/s, mean of the quiet start
    level_sigma: float = float("nan")  # m/s, its standard error (the colour's long-run variance)

    @property
    def impulse(self) -> np.ndarray:
        """Impulse response of 1 / A(z), normalised to unit rms of its output for unit-variance innovations."""
        from scipy.signal import lfilter

        x = np.zeros(IMPULSE_TAPS)
        x[0] = 1.0
        h = lfilter([1.0], self.ar, x)
        return h / math.sqrt(float(h @ h))

    def autocorrelation(self, lags: int) -> np.ndarray:
        """rho_0 .. rho_lags of the noise (rho_0 = 1)."""
        h = self.impulse
        return np.array([float(h[: len(h) - k] @ h[k:]) for k in range(lags + 1)])

    @property
    def long_run(self) -> float:
        """Variance of a long mean / (rms^2 / n): 1 for white noise, (sum h)^2 / sum h^2."""
        return float(np.sum(self.impulse) ** 2)

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """A realisation [m/s] of n samples of this noise."""
        from scipy.signal import lfilter

        burn = IMPULSE_TAPS
        x = lfilter(self.impulse, [1.0], rng.standard_normal(n + burn))[burn:]
        return self.rms * x

    def whiten(self, x: np.ndarray) -> np.ndarray:
        """`x` in units of this noise's rms, filtered by A(z) and scaled so that the noise itself comes out white with
        unit variance (the first len(ar) - 1 samples dropped: the filter's start)."""
        from scipy.signal import lfilter

        scale = 1.0 / abs(self.impulse[0])  # sqrt(sum h^2) of 1 / A(z)'s impulse response, which starts at 1
        return (lfilter(self.ar, [1.0], np.asarray(x, dtype=float)) * scale)[len(self.ar) - 1 :]

    def line(self) -> str:
        return f"{self.rms:.3g} m/s rms ({self.method})"


def quiet_start(x: np.ndarray) -> int:
    """Samples before a `SMOOTHING`-sample moving average of `x` first leaves the starting level by 1.5 x the robust
    scale of the first `QUIET_SAMPLES` (their median absolute deviation) x sqrt((1 + rho) / (1 - rho)), rho their
    lag-1 correlation (coloured noise: an average of correlated samples scatters more than sigma / 4); 0 when
    fewer than `QUIET_SAMPLES`, or when the stretch is not stationary."""
    head = x[:QUIET_SAMPLES]  # the first arrival may come early: a short head
    scale = 1.4826 * float(np.median(np.abs(head - np.median(head))))
    if not scale > 0:
        return 0
    smooth = np.convolve(x - float(np.median(head)), np.full(SMOOTHING, 1.0 / SMOOTHING), mode="valid")
    d = head - head.mean()
    rho = float(d[:-1] @ d[1:]) / float(d @ d) if float(d @ d) > 0 else 0.0
    g = min(float(SMOOTHING), max(1.0, (1 + rho) / (1 - rho) if rho < 1 else float(SMOOTHING)))
    away = np.flatnonzero(np.abs(smooth) > DEPARTURE * scale * math.sqrt(g))  # coloured: the average scatters more
    end = int(away[0]) if len(away) else len(x)
    end = int(QUIET_KEPT * end)  # the last part may hold the first arrival's foot, below the threshold
    if end < QUIET_SAMPLES:
        return 0
    halves = [1.4826 * float(np.median(np.abs(q - np.median(q)))) for q in np.array_split(x[:end], 2)]
    stationary = QUIET_STATIONARY * math.sqrt(g)  # correlated samples: fewer independent ones, rougher scales
    return end if min(halves) > 0 and max(halves) < stationary * min(halves) else 0


def _detrended(x: np.ndarray) -> np.ndarray:
    t = np.arange(len(x), dtype=float)
    a = np.stack([np.ones_like(t), t], axis=1)
    return x - a @ np.linalg.lstsq(a, x, rcond=None)[0]


def quiet_rms(x: np.ndarray) -> float:
    """The level of a quiet stretch: 1.4826 x the median absolute deviation of `x` after a straight line is removed."""
    return _mad_rms(_detrended(np.asarray(x, dtype=float)))


def _mad_rms(seg: np.ndarray) -> float:
    return 1.4826 * float(np.median(np.abs(seg - np.median(seg))))


def differences_rms(r: np.ndarray, noise: Noise) -> float:
    """The rms of the noise in `r` (`noise`'s colour), in `r`'s units: 1.4826 x the median absolute deviation of its
    first differences / sqrt(2 (1 - rho_1)), rho_1 the noise's lag-1 correlation (the differences keep the noise and
    drop a slow part; the median ignores sharp impulses)."""
    rho = float(noise.autocorrelation(1)[1])
    d = np.diff(np.asarray(r, dtype=float))
    return 1.4826 * float(np.median(np.abs(d - np.median(d)))) / math.sqrt(2.0 * (1.0 - rho))


def yule_walker(x: np.ndarray, order: int) -> np.ndarray:
    """AR coefficients [1, -phi_1 .. -phi_p] of `x` by Yule-Walker, p <= `order` chosen by Schwarz's criterion (white
    noise gets p = 0: no colour read into a short stretch)."""
    from scipy.linalg import solve_toeplitz

    x = x - x.mean()
    n = len(x)
    r = np.array([float(x[: n - k] @ x[k:]) / n for k in range(order + 1)])
    if not r[0] > 0:
        return np.ones(1)
    best, best_bic = np.ones(1), n * math.log(r[0])
    for p in range(1, order + 1):
        phi = solve_toeplitz(r[:p], r[1 : p + 1])
        innovation = r[0] - float(phi @ r[1 : p + 1])
        if not innovation > 0:
            break
        bic = n * math.log(innovation) + math.log(n) * p  # Schwarz's penalty: colour only where it is clear
        if bic < best_bic:
            best, best_bic = np.concatenate(([1.0], -phi)), bic
    return best


def _periodogram(x: np.ndarray, sample_rate: float) -> tuple[np.ndarray, np.ndarray]:
    """(frequencies [Hz], Hann periodogram normalised so white noise of rms s has the mean s^2 in every bin)."""
    w = np.hanning(len(x))
    spectrum = np.abs(np.fft.rfft((x - x.mean()) * w)) ** 2 / float(w @ w)
    return np.fft.rfftfreq(len(x), 1.0 / sample_rate), spectrum


def spectral_level(x: np.ndarray, sample_rate: float) -> float:
    """sqrt of the Hann periodogram's mean above fs/4, normalised so white noise of rms s gives s."""
    f, spectrum = _periodogram(x, sample_rate)
    band = (f >= sample_rate / 4) & (f < sample_rate / 2)
    return float(math.sqrt(np.mean(spectrum[band]))) if band.any() else float("nan")


def _model_band_level(ar: np.ndarray, low: float = 0.25, high: float = 0.5) -> float:
    """sqrt of the mean PSD between `low` and `high` x fs of unit-rms noise of colour `ar` (white: 1)."""
    h = Noise(1.0, "", ar).impulse
    spectrum = np.abs(np.fft.rfft(h, 4096)) ** 2
    f = np.fft.rfftfreq(4096)
    return float(math.sqrt(np.mean(spectrum[(f >= low) & (f < high)])))


#: A drive channel's noise is read between `DRIVE_BAND` x the drive frequency and fs/4 (see `estimate_noise`).
DRIVE_BAND = 2.0


#: Fewest periodogram bins in that band.
DRIVE_BAND_BINS = 32


def _drive_band_level(x: np.ndarray, sample_rate: float, frequency: float) -> tuple[float, float, float]:
    """(sqrt of the periodogram's median / ln 2 between `DRIVE_BAND` f and fs/4, the band's edges [Hz]); nan when
    the band holds fewer than `DRIVE_BAND_BINS` bins."""
    low, high = DRIVE_BAND * frequency, sample_rate / 4
    f, spectrum = _periodogram(x, sample_rate)
    band = (f >= low) & (f < high)
    if int(band.sum()) < DRIVE_BAND_BINS:
        return float("nan"), low, high
    return float(math.sqrt(np.median(spectrum[band]) / math.log(2.0))), low, high


def estimate_noise(x: np.ndarray, sample_rate: float, colour: Noise | None = None,
                   drive_frequency: float | None = None) -> Noise:  # fmt: skip
    """The noise of channel `x` (see the module text); `colour`: another channel's, borrowed without a quiet start.

    `drive_frequency` [Hz] says the channel holds only the drive (the horn tip): without a quiet start its level is
    then read between `DRIVE_BAND` x f and fs/4, above the drive's line, by the periodogram's median (which the
    drive's harmonics hardly move; a chi-square of 2 degrees of freedom has its median at ln 2 x its mean), not
    above fs/4: a decoder's low-pass takes the upper band down (measured: 1.8 mm/s read above fs/4 for 3 mm/s
    under a 1.5 MHz low-pass at 5 MHz), and the drive's integral, which sets every static approach, feels the noise
    at low frequencies."""
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    if len(x) < 32:
        return Noise(float("nan"), f"{len(x)} samples: too few to estimate")
    quiet = quiet_start(x)
    if quiet and colour is not None:
        head = _detrended(x[:quiet])
        if 1.4826 * float(np.median(np.abs(head - np.median(head)))) > QUIET_CONSISTENT * spectral_level(
            x, sample_rate
        ):
            quiet = 0
    if quiet:
        seg = _detrended(x[:quiet])
        rms = _mad_rms(seg)  # `quiet_rms` of the stretch, its line removed once
        order = int(min(AR_ORDER, quiet // 16))
        ar = yule_walker(seg, order) if order else np.ones(1)
        noise = Noise(rms, f"MAD of the {quiet} quiet samples before the channel leaves its starting level "
                      f"({quiet / sample_rate * 1e6:.1f} us), a line removed; colour AR({len(ar) - 1})",
                      ar, quiet)  # fmt: skip
        noise.level = float(np.mean(x[:quiet]))
        noise.level_sigma = rms * math.sqrt(noise.long_run / quiet)
        return noise
    coloured = colour is not None and len(colour.ar) > 1
    if coloured and drive_frequency is not None and colour.quiet < LEND_SAMPLES:
        coloured = False  # too short a quiet start to carry its colour down to the drive's low frequencies
    ar = colour.ar.copy() if coloured else np.ones(1)
    which = "with the output channel's colour" if coloured else "white assumed"
    if drive_frequency is not None and math.isfinite(drive_frequency):
        level, low, high = _drive_band_level(x, sample_rate, drive_frequency)
        if math.isfinite(level):
            rms = level / _model_band_level(ar, low / sample_rate, high / sample_rate)
            return Noise(rms, f"no quiet start: the periodogram's median between {low / 1e3:.0f} kHz and fs/4 = "
                         f"{high / 1e3:.0f} kHz, above the drive's line ({which})", ar)  # fmt: skip
    band = spectral_level(x, sample_rate)
    return Noise(band / _model_band_level(ar), f"no quiet start: the spectrum above fs/4 ({which})", ar)

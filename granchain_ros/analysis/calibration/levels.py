"""Each channel's DC offset and linear drift (`Level`), removed before the model sees the record.

The input channel drives the model through its integral (the tip's displacement), so an offset c and a drift d
on it become a displacement c t + d t^2 / 2: a few mm/s are micrometres after 300 us, against static contact
approaches of tens of nanometres. They are taken from the tip's own motion: the horn tip oscillates about its
rest position, so its displacement averaged over one drive period (which cancels the drive line and its
harmonics) stays near zero, pre-trigger samples included (the tip at rest); a least-squares line of that
average against the period-averages of t and t^2 / 2 gives c and d. The channel is corrected before it is
integrated. Their sigma is the scatter of the same estimator applied to `LEVEL_REALISATIONS` draws of the
channel's noise (its level and colour), and the input-noise refits of the uncertainty draw their noise with its
own estimated line removed, so the offset's uncertainty reaches the keys' sigmas.

The output channel is compared directly: its offset and drift enter the residual linearly, so they are fitted as
nuisance parameters of the calibration by projection (each residual has its least-squares line removed, the
variable-projection form of fitting them beside the keys), and reported at the optimum with the sigma of a
straight-line fit to noise of the channel's colour.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...base.numbers import plus_minus
from .noise import Noise

#: Noise draws the input's offset and drift sigmas are estimated from.
LEVEL_REALISATIONS = 64

#: Pre-burst level / its standard error above which a channel's level before the burst is "not zero".
PREBURST_SIGMAS = 4.0


@dataclass
class Level:
    """A channel's offset [m/s] and drift [m/s per s, from the first sample], each with its 1-sigma."""

    channel: str
    offset: float
    offset_sigma: float
    drift: float
    drift_sigma: float
    method: str

    def line(self) -> str:
        offset, drift = plus_minus(self.offset * 1e3, self.offset_sigma * 1e3), plus_minus(self.drift, self.drift_sigma)
        sign = ("+" if self.offset >= 0 else "", "+" if self.drift >= 0 else "")
        return (f"{self.channel} offset {sign[0]}{offset.replace(' +/-', ' mm/s +/-', 1)}, drift "
                f"{sign[1]}{drift.replace(' +/-', ' m/s^2 +/-', 1)} ({self.method})")  # fmt: skip


def preburst_line(channel: str, noise: Noise, rate: float) -> str | None:
    """One line when the channel's mean before the burst is not zero within its noise, else None."""
    if not noise.quiet or not math.isfinite(noise.level_sigma):
        return None
    if abs(noise.level) <= PREBURST_SIGMAS * noise.level_sigma:
        return None
    return (f"the {channel} channel's level before the burst is {noise.level * 1e3:+.3g} mm/s +/- "
            f"{noise.level_sigma * 1e3:.2g} over its first {noise.quiet / rate * 1e6:.1f} us, not zero within its "
            "noise: an offset, removed (below)")  # fmt: skip


def _period_average(y: np.ndarray, t: np.ndarray, period: float) -> np.ndarray:
    """Mean of the piecewise-linear `y` over [t_k, t_k + period] for every t_k with t_k + period <= t[-1]."""
    integral = np.concatenate(([0.0], np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(t))))
    m = int(np.searchsorted(t, t[-1] - period, side="right"))
    return (np.interp(t[:m] + period, t, integral) - integral[:m]) / period


def ramp(velocity: np.ndarray, rate: float, frequency: float) -> tuple[float, float]:
    """(offset c [m/s], drift d [m/s^2]) of a tip velocity record whose displacement oscillates about rest."""
    v = np.asarray(velocity, dtype=float)
    t = np.arange(len(v)) / rate
    period = 1.0 / frequency
    x = np.concatenate(([0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) / rate)))
    avg = _period_average(x, t, period)
    m = len(avg)
    basis = np.stack([t[:m] + period / 2, ((t[:m] + period) ** 3 - t[:m] ** 3) / (6 * period)], axis=1)
    c, d = np.linalg.lstsq(basis, avg, rcond=None)[0]
    return float(c), float(d)


def input_level(velocity: np.ndarray, rate: float, frequency: float, noise: Noise, seed: int = 1) -> Level:
    """The input channel's offset and drift (`ramp`), their sigmas from noise draws (see the module text)."""
    if len(velocity) / rate < 3.0 / frequency:
        return Level("input", 0.0, math.inf, 0.0, math.inf, "too short to estimate")
    c, d = ramp(velocity, rate, frequency)
    rng = np.random.default_rng(seed)
    draws = np.array([ramp(noise.sample(rng, len(velocity)), rate, frequency) for _ in range(LEVEL_REALISATIONS)])
    sc, sd = np.sqrt(np.mean(draws**2, axis=0))
    return Level("input", c, float(sc), d, float(sd), "the tip's period-averaged displacement; removed before the "
                 "drive is integrated")  # fmt: skip


def without_ramp(velocity: np.ndarray, rate: float, c: float, d: float) -> np.ndarray:
    return velocity - c - d * (np.arange(len(velocity)) / rate)


class LineProjector:
    """Removes the least-squares line a + b t_k from residuals of the first n samples (cached per n)."""

    def __init__(self, rate: float) -> None:
        self.rate = rate
        self._q: dict[int, np.ndarray] = {}

    def basis(self, n: int) -> np.ndarray:
        if n not in self._q:
            t = np.arange(n) / self.rate
            self._q[n] = np.linalg.qr(np.stack([np.ones(n), t - t.mean()], axis=1))[0]
        return self._q[n]

    def __call__(self, r: np.ndarray) -> np.ndarray:
        q = self.basis(len(r))
        return r - q @ (q.T @ r)

    def line(self, r: np.ndarray) -> tuple[float, float]:
        """(a, b) of the least-squares line a + b t through `r`."""
        t = np.arange(len(r)) / self.rate
        b, a = np.polyfit(t, r, 1)
        return float(a), float(b)


def output_level(residual: np.ndarray, rate: float, noise: Noise) -> Level:
    """The output's offset and drift at the optimum: the line through data - model [m/s], sigmas of that line fitted
    to noise of the channel's level and colour (the long-run variance)."""
    n = len(residual)
    t = np.arange(n) / rate
    b, a = np.polyfit(t, residual, 1)
    cov = np.linalg.inv(np.stack([np.ones(n), t], axis=1).T @ np.stack([np.ones(n), t], axis=1))
    scale = noise.rms**2 * noise.long_run
    return Level("output", float(a), math.sqrt(scale * cov[0, 0]), float(b), math.sqrt(scale * cov[1, 1]),
                 "fitted with the keys (a straight line, projected out of the residual)")  # fmt: skip

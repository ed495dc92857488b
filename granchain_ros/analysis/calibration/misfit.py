"""The misfit test: is the output residual after the fit what noise alone leaves, whatever the noise level?

The residual (data - model over the fitted window, in units of the output's noise rms, its fitted line removed)
is whitened by the output channel's colour model (`Noise.whiten`: a decoder's low-pass makes the noise itself
correlated, which a test on the raw residual would read as a misfit), and its Ljung-Box statistic
Q = n (n + 2) sum_k rho_k^2 / (n - k) over `LAGS` lags from `FIRST_LAG` is compared with the Q of null residuals:
what a correct model leaves. A null residual is a draw of the output noise (its colour, its line removed) plus,
with a measured drive, what another draw of the input channel's noise does to the fitted model (a refit of the
uncertainty's input-noise refits minus the fit: the measured drive is noisy, so even the right model departs from
the record as the clattering chain amplifies the drive's noise). The nulls' Q are fitted by a scaled chi-square
(a chi^2_nu with a nu matching their mean and variance: Satterthwaite) and the fit is flagged when the
residual's Q has a p-value under `FALSE_ALARM` (1%): the stated false-alarm rate.

What the residual looks like is measured against the same nulls, each as a z-score: a slow trend (the share of its
power below f/4), a periodic part at f/k (the share within 10% of f/k, k = 1..4), growth over time (the rms of its
last third over its first third). The message names those more than `FEATURE_Z` nulls' standard deviations above
the nulls' mean.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .levels import LineProjector
from .noise import Noise, quiet_rms

#: Lags of the Ljung-Box statistic, from `FIRST_LAG` on: lag 1 is where a colour model estimated from a short quiet
#: start errs most (a misfit's structure, a trend, a drive period of 34 compared samples, spans many lags).
LAGS = 20
FIRST_LAG = 2

#: p-value under which the residual is flagged: the test's false-alarm rate.
FALSE_ALARM = 0.01

#: z-score (against the nulls) above which a feature of the residual is named.
FEATURE_Z = 3.0

#: Null residuals drawn from the output noise alone (without input-noise refits).
NULLS = 48

SUBHARMONICS = 4


@dataclass
class MisfitTest:
    q: float  # Ljung-Box Q of the whitened residual
    p: float  # its p-value against the nulls
    nulls: int
    flagged: bool
    features: dict[str, float] = field(default_factory=dict)  # z-scores against the nulls
    looks_like: list[str] = field(default_factory=list)
    level: float = float("nan")  # the residual's rms over the nulls' median rms (nan: the level is not tested)
    level_p: float = float("nan")  # its p-value against the nulls

    @property
    def threshold(self) -> float:
        """Each test's p-value threshold: `FALSE_ALARM` shared by the tests run."""
        return FALSE_ALARM / (2 if math.isfinite(self.level_p) else 1)

    def line(self) -> str:
        verdict = "not noise" if self.flagged else "consistent with noise"
        level = (
            f"; its rms {self.level:.2f} x the nulls', p = {self.level_p:.2g}"
            if math.isfinite(self.level_p)
            else "; its level not tested (the floor came from the residual or the spectrum: no quiet start)"
        )
        return (f"misfit test: the residual is {verdict} (Ljung-Box Q = {self.q:.1f} over lags {FIRST_LAG}-"
                f"{FIRST_LAG + LAGS - 1} of the whitened residual, p = {self.p:.2g} against {self.nulls} null "
                f"residuals{level}; {self._rule()})")  # fmt: skip

    def _rule(self) -> str:
        if math.isfinite(self.level_p):
            return f"each flagged below p = {self.threshold:.2g}, {FALSE_ALARM:g} in all"
        return f"flagged below p = {FALSE_ALARM:g}"

    def warning(self) -> str:
        shape = "; ".join(self.looks_like) if self.looks_like else "no single pattern (a broad misfit)"
        tests = []
        if self.p < self.threshold:
            tests.append(f"Ljung-Box p = {self.p:.2g}")
        if self.level_p < self.threshold:
            tests.append(f"its level {self.level:.2f} x what noise leaves, p = {self.level_p:.2g}")
        return (f"the residual after the fit is not noise ({'; '.join(tests)}; below {self.threshold:.2g}, the "
                f"noise's colour and the input channel's noise accounted for): it shows {shape}. The model is missing "
                "something (an effect, a key not fitted, an artefact of the record); the fitted values describe the "
                "model's best compromise, not the rig")  # fmt: skip


def ljung_box(x: np.ndarray, lags: int = LAGS, first: int = FIRST_LAG) -> float:
    """n (n + 2) sum_k rho_k^2 / (n - k) over lags k = first .. first + lags - 1."""
    x = np.asarray(x, dtype=float) - float(np.mean(x))
    n = len(x)
    c0 = float(x @ x)
    k = np.arange(first, first + lags)
    if n <= k[-1] + 1 or not c0 > 0:
        return float("nan")
    rho = np.array([float(x[: n - j] @ x[j:]) / c0 for j in k])
    return float(n * (n + 2) * np.sum(rho**2 / (n - k)))


def features(x: np.ndarray, rate: float, frequency: float) -> dict[str, float]:
    n = len(x)
    power = np.abs(np.fft.rfft(x)) ** 2
    f = np.fft.rfftfreq(n, 1.0 / rate)
    total = float(power[1:].sum()) or 1.0
    out = {"slow": float(power[1:][f[1:] < frequency / 4].sum()) / total}
    for k in range(1, SUBHARMONICS + 1):
        band = np.abs(f - frequency / k) <= 0.1 * frequency / k
        out[f"f/{k}"] = float(power[band].sum()) / total
    third = max(1, n // 3)
    first = math.sqrt(float(np.mean(x[:third] ** 2))) or 1e-300
    out["growth"] = math.sqrt(float(np.mean(x[-third:] ** 2))) / first
    return out


def _describe(name: str, value: float, frequency: float) -> str:
    if name == "slow":
        return f"a slow trend ({100 * value:.0f}% of its power below f/4 = {frequency / 4e3:.1f} kHz)"
    if name == "growth":
        return f"growth over time (its last third's rms {value:.1f} x its first third's)"
    k = int(name.split("/")[1])
    where = f"the drive frequency ({frequency / 1e3:.1f} kHz)" if k == 1 else f"f/{k} ({frequency / k / 1e3:.1f} kHz)"
    return f"a periodic part at {where} ({100 * value:.0f}% of its power)"


def misfit_test(residual: np.ndarray, noise: Noise, rate: float, frequency: float,
                input_effects: list[np.ndarray] | None = None, seed: int = 7,
                quiet_floor: Noise | None = None, scale: float = 1.0) -> MisfitTest:  # fmt: skip
    """The test of the module text on `residual` (data - model, in units of the floor, `noise`'s rms x `scale`);
    `input_effects`: refit - fit outputs in the same units (the input channel's noise through the model), one per
    null residual; `quiet_floor`: the record-rate noise whose quiet start (`Noise.quiet` samples) set `noise`'s
    rms, against which the residual's level is tested (None: not tested)."""
    from scipy.stats import chi2, norm

    project = LineProjector(rate)
    rng = np.random.default_rng(seed)
    n = len(residual)
    effects = input_effects or [np.zeros(n)] * NULLS
    nulls = [project(e[:n] + noise.sample(rng, n) / noise.rms) for e in effects]
    q = ljung_box(noise.whiten(residual))
    q_null = np.array([ljung_box(noise.whiten(s)) for s in nulls])
    mean, var = float(np.mean(q_null)), float(np.var(q_null, ddof=1))
    nu = 2.0 * mean**2 / var if var > 0 else float(LAGS)
    p = float(chi2.sf(q / (mean / nu), nu)) if math.isfinite(q) else 0.0
    got = features(residual, rate, frequency)
    null_features = [features(s, rate, frequency) for s in nulls]
    z = {}
    for name, value in got.items():
        values = np.array([nf[name] for nf in null_features])
        z[name] = (value - float(values.mean())) / max(float(values.std(ddof=1)), 1e-12)
    level = level_p = float("nan")
    if quiet_floor is not None and quiet_floor.quiet:  # in units of the quiet start's level
        redrawn = [quiet_rms(quiet_floor.sample(rng, quiet_floor.quiet)) / quiet_floor.rms for _ in effects]
        level_nulls = [project(e[:n] * scale + noise.sample(rng, n) / noise.rms) for e in effects]
        null_levels = np.log([float(np.mean(s**2)) / f**2 for s, f in zip(level_nulls, redrawn, strict=True)])
        got_level = math.log(float(np.mean((residual * scale) ** 2)))
        spread = max(float(np.std(null_levels, ddof=1)), 1e-12)
        level = math.exp(0.5 * (got_level - float(np.median(null_levels))))
        level_p = float(norm.sf((got_level - float(np.mean(null_levels))) / spread))
    named = sorted((k for k in z if z[k] > FEATURE_Z), key=lambda k: -z[k])
    test = MisfitTest(q, p, len(nulls), False, z, [_describe(k, got[k], frequency) for k in named], level, level_p)
    test.flagged = p < test.threshold or level_p < test.threshold
    return test

"""The uncertainty at the optimum: the covariance s^2 (J^T J)^-1, the scatter of refits on a perturbed input
channel, and each key's sigma, correlations and whether the data determine it."""

from __future__ import annotations

import math

import numpy as np

from ...physics.measured import SampledDrive
from .keys import FitKey
from .model import Model, local_fit
from .result import FittedKey

#: Relative 1-sigma above which a key is undetermined.
UNDETERMINED_SIGMA = 0.25


#: |correlation| above which a key is undetermined when its relative sigma also exceeds `CORRELATED_SIGMA`.
UNDETERMINED_CORRELATION = 0.95


CORRELATED_SIGMA = 0.05


#: The step of the Jacobian the covariance is computed from: above the jitter that fixed-step contacts opening and
#: closing put on the output (two keys that enter the model only together, the spheres' E and nu through
#: E / (1 - nu^2), give difference columns 0.974 correlated at 1e-3, 0.9998 at 1e-2), so the covariance sees
#: the directions the data cannot tell apart.
COVARIANCE_STEP = 1.0e-2


#: Refits with the input channel perturbed by its own noise floor (the input-noise part of sigma), and their seed.
INPUT_REFITS = 24


INPUT_REFIT_SEED = 20160630


#: Lags of the output noise's autocorrelation the covariance takes in (a decoder's low-pass correlates neighbours).
COVARIANCE_LAGS = 32


def covariance(jac: np.ndarray, rho: np.ndarray | None = None, n_out: int | None = None) -> np.ndarray:
    """The covariance in x of the output noise's part: (J^T J)^-1 J^T R J (J^T J)^-1 with R the noise's correlation
    over the first `n_out` rows (`rho`: its autocorrelation, rho[0] = 1; None: white, (J^T J)^-1).

    The residuals are in units of each channel's noise rms, which is estimated from the record (not from the
    residual: that holds the input channel's noise too, which the refits account for); directions the data do not
    see get infinite variance."""
    n, p = jac.shape
    u, sv, vt = np.linalg.svd(jac, full_matrices=False)
    with np.errstate(divide="ignore"):
        inverse = np.where(sv > sv.max() * 1e-12, 1.0 / sv**2, np.inf) if sv.max() > 0 else np.full(p, np.inf)
    if not np.isfinite(inverse).all():
        return _singular_cov(vt, inverse)
    bread = (vt.T * inverse) @ vt
    if rho is None or len(rho) < 2:
        return bread
    j = jac[: n_out or n]
    meat = jac.T @ jac
    for k in range(1, min(len(rho), len(j))):
        cross = j[:-k].T @ j[k:]
        meat += rho[k] * (cross + cross.T)
    return bread @ meat @ bread


def _singular_cov(vt: np.ndarray, inverse: np.ndarray) -> np.ndarray:
    """The covariance when some direction is unseen: infinite variance for every key that direction involves."""
    finite = np.where(np.isfinite(inverse), inverse, 0.0)
    cov = (vt.T * finite) @ vt
    unseen = np.abs(vt[~np.isfinite(inverse)]).max(axis=0) > 1e-6
    cov[unseen, :] = np.inf
    cov[:, unseen] = np.inf
    return cov


def input_noise_scatter(model: Model, x: np.ndarray, lo: np.ndarray, hi: np.ndarray,
                        window: float) -> tuple[np.ndarray, list[np.ndarray]]:  # fmt: skip
    """Covariance in x of the fit that the input channel's noise causes, from `INPUT_REFITS` refits, and each refit's
    output minus the fit's over `window` (in units of the output's noise rms: the misfit test's nulls).

    The measured drive is the input channel, noise included, so its noise moves the fitted
    values as the output's does. Each refit drives the model with the input channel plus
    another draw of the channel's noise (its level and colour; with its own offset and drift,
    estimated as the record's were, removed, so the offset's uncertainty is in the scatter too)
    and fits again from `x`; to first order the refits scatter as the fit itself does.
    """
    from .levels import ramp, without_ramp

    drive = model.base.sampled_drive
    data = model.data
    rng = np.random.default_rng(INPUT_REFIT_SEED)
    r0 = model.residuals([x], window)[0]
    n = model.samples(window)
    xs, effects = [], []
    for _ in range(INPUT_REFITS):
        if data.input_model is not None:
            noise = data.input_model.sample(rng, drive.samples)
        else:
            noise = data.input_noise * rng.standard_normal(drive.samples)
        if data.input_level is not None and math.isfinite(data.frequency):
            noise = without_ramp(noise, drive.sample_rate, *ramp(noise, drive.sample_rate, data.frequency))
        perturbed = model.base.with_samples(SampledDrive(drive.velocity + noise, drive.sample_rate, drive.start,
                                                         drive.source))  # fmt: skip
        refit = Model(perturbed, model.keys, data, model.evaluate, model.compare_input)
        xj, _, rj = local_fit(refit, x, lo, hi, window)
        xs.append(xj)
        effects.append(np.asarray(rj[:n]) - r0[:n])
        model.evaluations += refit.evaluations
    return np.atleast_2d(np.cov(np.array(xs), rowvar=False)), effects


def key_uncertainties(
    keys: list[FitKey],
    start_x: np.ndarray,
    x: np.ndarray,
    cov_jacobian: np.ndarray,
    cov_input: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
) -> tuple[list[FittedKey], np.ndarray]:
    cov_x = cov_jacobian + cov_input
    sigma_x = np.sqrt(np.diag(cov_x))
    with np.errstate(invalid="ignore", divide="ignore"):
        correlation = cov_x / np.outer(sigma_x, sigma_x)
    correlation = np.where(np.isfinite(correlation), correlation, np.nan)
    np.fill_diagonal(correlation, 1.0)
    out = []
    for i, k in enumerate(keys):
        value = k.value(x[i])
        sigma = k.slope(x[i]) * sigma_x[i]
        relative = sigma / abs(value) if value else math.inf
        others = [(abs(correlation[i, j]), keys[j].name) for j in range(len(keys)) if j != i]
        strongest = max(others, default=(0.0, ""))
        reason = ""
        if not math.isfinite(sigma):
            reason = "the data do not constrain it"
        elif relative > UNDETERMINED_SIGMA:
            reason = f"1-sigma {100 * relative:.0f}% of its value"
        elif strongest[0] > UNDETERMINED_CORRELATION and relative > CORRELATED_SIGMA:
            reason = f"correlation {strongest[0]:.3f} with {strongest[1]}, 1-sigma {100 * relative:.0f}%"
        at_bound = bool(x[i] <= lo[i] + 1e-9 * (hi[i] - lo[i]) or x[i] >= hi[i] - 1e-9 * (hi[i] - lo[i]))
        parts = (k.slope(x[i]) * math.sqrt(cov_jacobian[i, i]), k.slope(x[i]) * math.sqrt(cov_input[i, i]))
        out.append(FittedKey(k.name, k.value(start_x[i]), value, float(sigma), k.low, k.high, bool(reason), reason,
                             at_bound, *parts))  # fmt: skip
    return out, correlation

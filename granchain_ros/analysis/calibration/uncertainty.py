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


def covariance(jac: np.ndarray, r: np.ndarray) -> np.ndarray:
    """s^2 (J^T J)^-1 in x, s^2 = sum r^2 / (n - p); directions the data do not see get infinite variance."""
    n, p = jac.shape
    s2 = float(r @ r) / max(1, n - p)
    u, sv, vt = np.linalg.svd(jac, full_matrices=False)
    with np.errstate(divide="ignore"):
        inverse = np.where(sv > sv.max() * 1e-12, 1.0 / sv**2, np.inf) if sv.max() > 0 else np.full(p, np.inf)
    cov = (vt.T * inverse) @ vt if np.isfinite(inverse).all() else _singular_cov(vt, inverse)
    return s2 * cov


def _singular_cov(vt: np.ndarray, inverse: np.ndarray) -> np.ndarray:
    """The covariance when some direction is unseen: infinite variance for every key that direction involves."""
    finite = np.where(np.isfinite(inverse), inverse, 0.0)
    cov = (vt.T * finite) @ vt
    unseen = np.abs(vt[~np.isfinite(inverse)]).max(axis=0) > 1e-6
    cov[unseen, :] = np.inf
    cov[:, unseen] = np.inf
    return cov


def input_noise_scatter(model: Model, x: np.ndarray, lo: np.ndarray, hi: np.ndarray, window: float) -> np.ndarray:
    """Covariance in x of the fit that the input channel's noise causes, from `INPUT_REFITS` refits.

    The measured drive is the input channel, noise included, so its noise moves the fitted
    values as the output's does. Each refit drives the model with the input channel plus
    another white noise at the channel's floor (as large as the one the record already holds)
    and fits again from `x`; to first order the refits scatter as the fit itself does.
    """
    drive = model.base.sampled_drive
    rng = np.random.default_rng(INPUT_REFIT_SEED)
    xs = []
    for _ in range(INPUT_REFITS):
        noise = model.data.input_noise * rng.standard_normal(drive.samples)
        perturbed = model.base.with_samples(SampledDrive(drive.velocity + noise, drive.sample_rate, drive.start,
                                                         drive.source))  # fmt: skip
        refit = Model(perturbed, model.keys, model.data, model.evaluate, model.compare_input)
        xs.append(local_fit(refit, x, lo, hi, window)[0])
        model.evaluations += refit.evaluations
    return np.atleast_2d(np.cov(np.array(xs), rowvar=False))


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

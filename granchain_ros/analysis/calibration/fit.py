"""The fit: `calibrate` runs the global stage, the local stage with continuation over growing windows, and the
uncertainty at the optimum (the method is described in the package's text)."""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence

import numpy as np

from ...physics.scene import Scene
from .data import Data, first_arrival
from .grid import global_starts, misfit_landscape
from .keys import fit_keys, scene_value
from .model import Evaluator, Model, jacobian, local_evaluator, local_fit
from .result import Calibration
from .uncertainty import COVARIANCE_STEP, INPUT_REFITS, covariance, input_noise_scatter, key_uncertainties

#: Growth of the window from one continuation stage to the next.
GROWTH = 1.4


#: Drive periods after the first impulse at the output that make the first window.
FIRST_WINDOW_PERIODS = 2.0


#: Residual rms / noise floor on the part a continuation stage adds above which the model no longer follows the record.
FOLLOW_RATIO = 2.0


#: Residual rms / noise floor after the fit above which the fit is a warning.
WARN_RATIO = 3.0


def calibrate(
    base: Scene,
    names: Sequence[str],
    data: Data,
    window: float | None = None,
    bounds: dict[str, tuple[float, float]] | None = None,
    evaluate: Evaluator = local_evaluator,
    landscape: bool = False,
    progress: Callable[[str], None] | None = None,
    global_evaluate: Evaluator | None = None,
) -> Calibration:
    """Fit `names` of `base` to `data`; see the module text. `base`'s output interval must be 1 / data.rate.

    `window` [s] is the longest stretch compared (default: all the data); the scene's drive
    (measured or model) must cover it. `global_evaluate` (default: `evaluate`) runs the global
    stage's points, e.g. on Dask. With `landscape`, the misfit over the two most correlated
    keys is evaluated too (for the report's figure).
    """
    started = time.perf_counter()
    if abs(base.output_interval * data.rate - 1.0) > 1e-9:
        raise ValueError(f"the scene's output interval {base.output_interval:g} s is not the data's 1/{data.rate:g} Hz")
    keys = fit_keys(base, names, bounds)
    compare_input = base.measured is None and data.input is not None
    model = Model(base, keys, data, evaluate, compare_input)
    full = window if window is not None else (len(data.output) - 1) / data.rate
    full = min(full, (len(data.output) - 1) / data.rate)
    windows = _windows(data, base.drive.frequency, full)
    say = progress or (lambda text: None)
    start_x = np.array([k.to_x(min(max(float(scene_value(base, k.name)), k.low), k.high)) for k in keys])
    lo = np.array([k.x_bounds[0] for k in keys])
    hi = np.array([k.x_bounds[1] for k in keys])

    # 1. global stage on the first window
    starts = global_starts(model, global_evaluate or evaluate, lo, hi, windows[0], say)

    # 2. local stage: least squares on the first window from each start; from the best of them,
    #    continuation while the model follows the record
    say(f"local stage: {len(starts)} starts on the first window")
    first = min((local_fit(model, x0, lo, hi, windows[0])[:2] for x0 in starts), key=lambda fit: fit[1])
    x_fit, _, stage = _continuation(model, first[0], lo, hi, windows,
                                    lambda w: say(f"local stage: window {w * 1e6:.1f} us"))  # fmt: skip
    full = windows[stage]
    followed = windows[: stage + 1]

    # 3. uncertainty at the optimum, on the final window
    r = model.residuals([x_fit], full)[0]
    jac = jacobian(model, x_fit, lo, hi, full, COVARIANCE_STEP)
    n_out = model.samples(full)
    residual_after = float(np.sqrt(np.mean((r[:n_out] * data.output_noise) ** 2)))
    r_start = model.residuals([start_x], full)[0]
    residual_before = float(np.sqrt(np.mean((r_start[:n_out] * data.output_noise) ** 2)))
    cov_jacobian = covariance(jac, r)
    cov_input = np.zeros_like(cov_jacobian)
    if base.measured is not None and math.isfinite(data.input_noise) and data.input_noise > 0:
        say(f"input-noise refits: {INPUT_REFITS} on {full * 1e6:.1f} us")
        cov_input = input_noise_scatter(model, x_fit, lo, hi, full)
    fitted, correlation = key_uncertainties(keys, start_x, x_fit, cov_jacobian, cov_input, lo, hi)
    scene = model.scene(x_fit, full)
    model_output = data.output[:n_out] + r[:n_out] * data.output_noise
    warnings = _warnings(windows, stage, residual_after / data.output_noise)
    result = Calibration(
        keys=fitted, correlation=correlation, scene=scene, window=full, windows=followed,
        residual_before=residual_before, residual_after=residual_after, noise_floor=data.output_noise,
        evaluations=0, wall_time=0.0, model_output=model_output, data_output=data.output[:n_out].copy(),
        rate=data.rate, starts_tried=len(starts), warnings=warnings,
    )  # fmt: skip
    if landscape and len(keys) >= 2:
        say("misfit landscape over the two most correlated keys")
        result.landscape = misfit_landscape(model, keys, x_fit, correlation, lo, hi, full)
    result.evaluations = model.evaluations
    result.wall_time = time.perf_counter() - started
    return result


def _warnings(windows: list[float], stage: int, ratio: float) -> list[str]:
    """What the fit warns of: a twin that follows the record for only the first `stage` + 1 of the `windows` [s], and
    a residual `ratio` x the noise floor above `WARN_RATIO`."""
    full = windows[stage]
    warnings = []
    if stage < len(windows) - 1:
        warnings.append(f"the twin follows the record for {full * 1e6:.1f} us of the {windows[-1] * 1e6:.1f} us "
                        f"asked: on the next window ({windows[stage + 1] * 1e6:.1f} us) its residual there exceeds "
                        f"{FOLLOW_RATIO:g} x the noise floor, so the fit uses the first {full * 1e6:.1f} us "
                        "(a clattering chain is sensitive: the input channel's noise, which drives the model, moves "
                        "the impulses more and more as time goes on)")  # fmt: skip
    if ratio > WARN_RATIO:
        warnings.append(f"the residual after the fit is {ratio:.1f} x the noise floor (more than {WARN_RATIO:g} x): "
                        "the model is missing something (an effect, a key not fitted, a drive it does not "
                        "reproduce); the fitted values describe the model's best compromise, not the rig")  # fmt: skip
    return warnings


def _continuation(model: Model, x0: np.ndarray, lo: np.ndarray, hi: np.ndarray, windows: list[float],
                  say: Callable[[float], None]) -> tuple[np.ndarray, float, int]:  # fmt: skip
    """Least squares on each window in turn from `x0`, while the fitted model follows the record.

    After each stage the residual rms of the output on the part the stage added is compared
    with the noise floor; above `FOLLOW_RATIO` x it (the model no longer follows the record
    there), the previous stage's fit is kept. Returns (x, cost per output sample, stage reached).
    """
    kept: tuple[np.ndarray, float, int] | None = None
    x, done = x0, 0
    for stage, w in enumerate(windows):
        say(w)
        x, cost, r = local_fit(model, x, lo, hi, w)
        n = model.samples(w)
        added = r[done:n]
        follows = math.sqrt(float(np.mean(added**2))) <= FOLLOW_RATIO
        if kept is not None and not follows:
            break
        kept, done = (x, 2.0 * cost / n, stage), n
        if not follows:  # the first window already: nothing shorter to fall back to
            break
    return kept


def _windows(data: Data, frequency: float, full: float) -> list[float]:
    """The continuation windows [s]: the first impulses + `FIRST_WINDOW_PERIODS` periods, x `GROWTH`, to full."""
    arrival = first_arrival(data.output, data.output_noise)
    if arrival is None:
        return [full]
    w = arrival / data.rate + FIRST_WINDOW_PERIODS / frequency
    windows = []
    while w < full / GROWTH**0.5:
        windows.append(round(w * data.rate) / data.rate)
        w *= GROWTH
    return windows + [full]

"""The fit: `calibrate` runs the global stage, the local stage with continuation over growing windows, and the
uncertainty at the optimum (the method is described in the package's text)."""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable, Sequence

import numpy as np

from ...base.errors import FileError
from ...physics.scene import Scene
from .data import Data, first_arrival
from .grid import global_starts, misfit_landscape
from .keys import fit_keys, scene_value
from .levels import output_level
from .misfit import MisfitTest, misfit_test
from .model import Evaluator, Model, jacobian, local_evaluator, local_fit
from .noise import Noise, differences_rms
from .result import Calibration
from .uncertainty import (
    COVARIANCE_LAGS,
    COVARIANCE_STEP,
    INPUT_REFITS,
    covariance,
    input_noise_scatter,
    key_uncertainties,  # fmt: skip
)

#: Growth of the window from one continuation stage to the next.
GROWTH = 1.4


#: Drive periods after the first impulse at the output that make the first window.
FIRST_WINDOW_PERIODS = 2.0


#: Residual rms / noise floor on the part a continuation stage adds above which the model no longer follows the record.
FOLLOW_RATIO = 2.0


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
    _check_data(data, base.drive.frequency)
    if compare_input and data.step > 1:  # the model drive compares the input channel too, at the record's rate
        data = dataclasses.replace(data, decimate=False)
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
    r, floor, scale, cov_jacobian, cov_input, effects = _uncertainty(model, x_fit, lo, hi, full, say)
    n_out = model.samples(full)
    noise = data.compare_model
    r_start = model.residuals([start_x], full)[0]
    residual_before = float(np.sqrt(np.mean((r_start[:n_out] * noise.rms) ** 2)))
    residual_after = float(np.sqrt(np.mean((r[:n_out] * noise.rms) ** 2)))
    fitted, correlation = key_uncertainties(keys, start_x, x_fit, cov_jacobian, cov_input, lo, hi)
    scene = model.scene(x_fit, full)
    raw = data.compared(model.evaluate([scene])[0].output[: model.record_samples(full)])[:n_out]
    model_output = data.compare[:n_out] + r[:n_out] * data.compare_model.rms
    levels = [data.input_level] if data.input_level is not None else []
    levels.append(output_level(data.compare[:n_out] - raw, data.compare_rate, _scaled(noise, floor.rms)))
    quiet = data.output_model if noise.quiet and not model.compare_input else None  # the level tested against it
    misfit = misfit_test(r[:n_out] / scale, noise, data.compare_rate, base.drive.frequency,
                         [e / scale for e in effects] if effects else None, quiet_floor=quiet, scale=scale)  # fmt: skip
    warnings = _warnings(windows, stage, misfit)
    result = Calibration(
        keys=fitted, correlation=correlation, scene=scene, window=full, windows=followed,
        residual_before=residual_before, residual_after=residual_after, noise_floor=floor.rms,
        evaluations=0, wall_time=0.0, model_output=model_output, data_output=data.compare[:n_out].copy(),
        rate=data.compare_rate, starts_tried=len(starts), warnings=warnings, noise_method=floor.method, levels=levels,
        misfit=misfit,
    )  # fmt: skip
    if landscape and len(keys) >= 2:
        say("misfit landscape over the two most correlated keys")
        result.landscape = misfit_landscape(model, keys, x_fit, correlation, lo, hi, full)
    result.evaluations = model.evaluations
    result.wall_time = time.perf_counter() - started
    return result


def _uncertainty(model: Model, x: np.ndarray, lo: np.ndarray, hi: np.ndarray, window: float,
                 say: Callable[[str], None]) -> tuple:  # fmt: skip
    """At the optimum `x` on `window` [s]: (residuals, the floor [m/s] (`Floor`), that floor over the one the
    residuals are in units of, the output noise's covariance, the input noise's, the refits' effects)."""
    data, base = model.data, model.base
    r = model.residuals([x], window)[0]
    jac = jacobian(model, x, lo, hi, window, COVARIANCE_STEP)
    n_out = model.samples(window)
    cov_input = np.zeros((len(x), len(x)))
    effects: list[np.ndarray] | None = None
    if base.measured is not None and math.isfinite(data.input_noise) and data.input_noise > 0:
        say(f"input-noise refits: {INPUT_REFITS} on {window * 1e6:.1f} us")
        cov_input, effects = input_noise_scatter(model, x, lo, hi, window)
    floor = refined_floor(data, r[:n_out], model.compare_input, effects, len(x))
    scale = floor.rms / data.compare_model.rms
    noise = data.compare_model
    rho = noise.autocorrelation(COVARIANCE_LAGS) if len(noise.ar) > 1 else None
    cov_jacobian = covariance(jac, rho, n_out) * scale**2
    return r, floor, scale, cov_jacobian, cov_input, effects


#: Output samples over the quiet start's above which the floor is refined from the fitted residual (white noise).
REFINE_RATIO = 10


@dataclasses.dataclass
class Floor:
    """The compared output's noise rms [m/s] and how it was estimated."""

    rms: float
    method: str


def refined_floor(data: Data, r: np.ndarray, compare_input: bool, effects: list[np.ndarray] | None = None,
                  keys: int = 0) -> Floor:  # fmt: skip
    """The compared output's noise floor (`Floor`) at the optimum, `r` the fitted output residual in units of the
    compared noise model's rms, `effects` the input-noise refits' outputs minus the fit's (same units).

    - With a quiet start, its floor (`noise.estimate_noise`); on a fitted window `REFINE_RATIO` x longer than
      the quiet start, the fitted residual's `noise.differences_rms` (the differences drop most of the slow part a
      clattering chain's sensitivity to the drive's noise leaves).
    - Without one, the spectrum above fs/4 assumes white noise, and a decoder's low-pass makes that level too low
      for the band the chain's impulses fill (measured: 1.8 mm/s read for 3 mm/s of noise under a 1.5 MHz
      low-pass at 5 MHz, and 1.5-3 sigma errors that the sigmas did not cover). The floor is then the fitted
      residual's own level where that is higher: its mean square over the n - p - 2 degrees of freedom the keys
      and the output's line leave, less the mean square the input channel's noise explains (the refits' effects).
      A misfit raises it too, so this errs on the safe side, and the residual's level cannot then be tested.
    """
    noise = data.compare_model
    method = noise.method
    if data.step > 1:
        method += f" (the output anti-aliased and compared at {data.compare_rate / 1e6:.4g} MHz)"
    if compare_input:
        return Floor(noise.rms, method)
    if not noise.quiet:
        explained = float(np.mean([np.mean(e[: len(r)] ** 2) for e in effects])) if effects else 0.0
        free = len(r) - keys - 2
        excess = float(r @ r) / free - explained if free > 0 else float("nan")
        if math.isfinite(excess) and excess > 1.0:
            rms = noise.rms * math.sqrt(excess)
            return Floor(rms, f"the fitted residual's rms over {len(r)} samples and {free} degrees of freedom, less "
                         f"the input noise's share, which is above the floor without a quiet start ({method}: "
                         f"{noise.rms:.3g} m/s)")  # fmt: skip
        return Floor(noise.rms, method)
    if len(r) < REFINE_RATIO * noise.quiet:
        return Floor(noise.rms, method)
    floor = differences_rms(r, noise) * noise.rms
    if not floor > 0:
        return Floor(noise.rms, method)
    rho = float(noise.autocorrelation(1)[1])
    return Floor(floor, f"MAD of the fitted residual's differences over {len(r)} samples / sqrt(2 (1 - rho_1)), "
                 f"rho_1 = {rho:.3f} from the colour of the quiet start's noise: {method}")  # fmt: skip


def _scaled(noise: Noise | None, rms: float) -> Noise:
    if noise is None:
        return Noise(rms, "given")
    return Noise(rms, noise.method, noise.ar, noise.quiet, noise.level, noise.level_sigma)


def _warnings(windows: list[float], stage: int, misfit: MisfitTest | None) -> list[str]:
    """What the fit warns of: a twin that follows the record for only the first `stage` + 1 of the `windows` [s], and
    a residual that the misfit test finds is not noise."""
    full = windows[stage]
    warnings = []
    if stage < len(windows) - 1:
        warnings.append(f"the twin follows the record for {full * 1e6:.1f} us of the {windows[-1] * 1e6:.1f} us "
                        f"asked: on the next window ({windows[stage + 1] * 1e6:.1f} us) its residual there exceeds "
                        f"{FOLLOW_RATIO:g} x the noise floor, so the fit uses the first {full * 1e6:.1f} us "
                        "(a clattering chain is sensitive: the input channel's noise, which drives the model, moves "
                        "the impulses more and more as time goes on)")  # fmt: skip
    if misfit is not None and misfit.flagged:
        warnings.append(misfit.warning())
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
    arrival = first_arrival(data.output - data.output_baseline, data.output_noise)
    if arrival is None:
        return [full]
    w = arrival / data.rate + FIRST_WINDOW_PERIODS / frequency
    windows = []
    while w < full / GROWTH**0.5:
        windows.append(round(w * data.rate) / data.rate)
        w *= GROWTH
    return windows + [full]


#: Drive periods a record must cover to be fitted.
MIN_PERIODS = 3.0


def refuse_unusable_channel(name: str, x: np.ndarray, where: str = "") -> None:
    """A channel that cannot determine anything is refused (FileError, one line, `where` before it): non-finite
    samples, or every sample the same."""
    bad = int(np.count_nonzero(~np.isfinite(x)))
    if bad:
        raise FileError(f"{where}the {name} channel has {bad} non-finite samples (NaN or Inf): nothing can be fitted")
    if len(x) and float(np.ptp(x)) == 0.0:
        raise FileError(f"{where}the {name} channel is flat (every sample {float(x[0]):g} m/s): it cannot determine "
                        "the keys")  # fmt: skip


def _check_data(data: Data, frequency: float) -> None:
    """A record that cannot determine the keys is refused (FileError, one line): a flat channel, fewer than
    `MIN_PERIODS` drive periods, non-finite samples or a noise floor that cannot be estimated."""
    channels = [("output", data.output)] + ([("input", data.input)] if data.input is not None else [])
    for name, x in channels:
        refuse_unusable_channel(name, x)
    span = (len(data.output) - 1) / data.rate
    if span < MIN_PERIODS / frequency:
        raise FileError(f"the record covers {span * 1e6:.3g} us, fewer than {MIN_PERIODS:g} drive periods "
                        f"({MIN_PERIODS / frequency * 1e6:.3g} us at {frequency / 1e3:g} kHz): it cannot determine "
                        "the keys")  # fmt: skip
    if not (math.isfinite(data.output_noise) and data.output_noise > 0):
        raise FileError(f"the output channel's noise floor cannot be estimated ({data.output_noise!r} m/s from "
                        f"{len(data.output)} samples): the residuals could not be weighted")  # fmt: skip

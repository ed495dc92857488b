"""Calibration: scene keys fitted to a record of the rig, so the twin reproduces what the rig measured.

The misfit is the model's output velocity (the last sphere) against the record's output
channel, compared at the record's own sample times (the model's output grid is made to hold
them: no interpolation). With the model drive (`drive="model"`) the input channel is compared
too, since it is what the horn keys shape. Residuals are weighted by each channel's noise floor.

Once the chain clatters the misfit has many minima (a least-squares start from the paper's
values on the full 300 us of a session ends in a wrong one), so the fit goes in two stages:

1. Global: a grid over the keys' search bounds (log-spaced for scale keys; up to 2 keys a
   full grid of `GRID_POINTS` points, more keys a scrambled Sobol set of as many), every
   point evaluated with the batch kernel (`physics.batch`), on Dask when the caller passes a
   Dask evaluator, and scored on the first window: the first impulses at the output.
2. Local: scipy.optimize.least_squares (trust region, bounds), its Jacobian by central
   differences evaluated as one batch, from the best `STARTS` distinct grid points, on a
   window that grows from the first impulses by `GROWTH` per stage to the full window
   (continuation: each stage starts where the last ended). The lowest final misfit wins.

At the optimum: the covariance s^2 (J^T J)^-1 with s^2 the residual variance (sum r^2 / (n - p)),
plus, with a measured drive, the scatter of `INPUT_REFITS` refits whose input channel carries
another noise at its floor (the input channel drives the model, so its noise moves the fit as
much as the output's); sigma and the correlation matrix from their sum. A key with sigma above
`UNDETERMINED_SIGMA` of its value, or
correlated beyond `UNDETERMINED_CORRELATION` with another while its sigma exceeds
`CORRELATED_SIGMA`, is reported as undetermined, never as a precise value. The noise floor of
each channel is estimated from its spectrum above a quarter of its sample rate (the chain's
impulses hold almost no power there: white noise is the rest); a residual rms above
`WARN_RATIO` x the floor after the fit is a warning: the model is missing something.
"""

from __future__ import annotations

import copy
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..base.errors import OptionError
from ..physics.batch import BatchOutput, simulate_batch
from ..physics.measured import SampledDrive
from ..physics.scene import Scene, scene_from_dict

#: Points of the global stage (a full grid up to 2 keys, e.g. 15 x 15; a Sobol set beyond).
GRID_POINTS = 225
#: Grid points the local stage starts from (the best ones, not neighbours of each other).
STARTS = 3
#: Growth of the window from one continuation stage to the next.
GROWTH = 1.4
#: Drive periods after the first impulse at the output that make the first window.
FIRST_WINDOW_PERIODS = 2.0
#: Noise floors above which an output sample counts as the first impulse.
ARRIVAL_FLOORS = 6.0
#: Relative 1-sigma above which a key is undetermined.
UNDETERMINED_SIGMA = 0.25
#: |correlation| above which a key is undetermined when its relative sigma also exceeds `CORRELATED_SIGMA`.
UNDETERMINED_CORRELATION = 0.95
CORRELATED_SIGMA = 0.05
#: Residual rms / noise floor on the part a continuation stage adds above which the model no longer follows the record.
FOLLOW_RATIO = 2.0
#: Residual rms / noise floor after the fit above which the fit is a warning.
WARN_RATIO = 3.0
#: Relative step of the central differences (of the value, or of the bound range for linear keys).
DIFF_STEP = 1.0e-3
#: The step of the Jacobian the covariance is computed from: above the jitter that fixed-step contacts opening and
#: closing put on the output (two keys that enter the model only together, the spheres' E and nu through
#: E / (1 - nu^2), give difference columns 0.974 correlated at 1e-3, 0.9998 at 1e-2), so the covariance sees
#: the directions the data cannot tell apart.
COVARIANCE_STEP = 1.0e-2
#: Refits with the input channel perturbed by its own noise floor (the input-noise part of sigma), and their seed.
INPUT_REFITS = 24
INPUT_REFIT_SEED = 20160630
#: Iterations of least squares per continuation stage.
MAX_ITERATIONS = 30
#: Scenes per batch-kernel call (bounded memory; one call per effect set).
BATCH = 64

#: Search bounds per key: (low, high, log-spaced) in the key's SI unit. "frequency-relative" keys are
#: fractions of horn.drive.frequency. Any other numeric key: 1/2 to 2 x its base value (log).
BOUNDS: dict[str, tuple[float, float, bool]] = {
    "damping": (0.01, 3.0, True),  # N s/m; the paper fits 0.2-0.4
    "precompression": (1.0e-4, 0.2, True),  # N; the paper's 0.012
    "wall.youngs_modulus": (0.1e9, 400.0e9, True),  # Pa: soft polymer to tungsten carbide
    "wall.poisson_ratio": (0.0, 0.49, False),
    "chain.radius": (0.1e-3, 5.0e-3, True),  # m
    "chain.youngs_modulus": (50.0e9, 450.0e9, True),  # Pa
    "chain.poisson_ratio": (0.0, 0.49, False),
    "chain.density": (1000.0, 20000.0, True),  # kg/m^3
    "horn.youngs_modulus": (50.0e9, 450.0e9, True),  # Pa
    "horn.poisson_ratio": (0.0, 0.49, False),
    "horn.drive.amplitude": (0.01e-6, 10.0e-6, True),  # m
    "horn.q_factor": (2.0, 1000.0, True),
    "horn.drive.start": (0.0, 50.0e-6, False),  # s after the record's first sample
}
FREQUENCY_RELATIVE: dict[str, tuple[float, float]] = {
    "horn.resonance_frequency": (0.9, 1.1),
    "horn.drive.frequency": (0.95, 1.05),
}
#: Keys that belong to the model drive (`--drive model`) and its horn.
MODEL_DRIVE_KEYS = ("horn.drive.amplitude", "horn.q_factor", "horn.resonance_frequency", "horn.drive.start",
                    "horn.drive.frequency")  # fmt: skip
#: Scene keys that are not numbers one can fit.
NOT_FITTABLE = ("chain.spheres", "output.every", "solver.dt", "duration", "horn.drive.cycles", "vibrometer.seed",
                "vibrometer.bits")  # fmt: skip

Evaluator = Callable[[list[Scene]], list[BatchOutput]]


def local_evaluator(scenes: list[Scene]) -> list[BatchOutput]:
    """Outputs of `scenes` from the batch kernel in this process (both cores through numba's threads)."""
    out: list[BatchOutput] = []
    for i in range(0, len(scenes), BATCH):
        out.extend(simulate_batch(scenes[i : i + BATCH]))
    return out


# ----------------------------------------------------------------------------- keys and bounds


@dataclass(frozen=True)
class FitKey:
    """A fitted key and its search bounds [its SI unit]; log keys are searched in ln(value)."""

    name: str
    low: float
    high: float
    log: bool

    def to_x(self, value: float) -> float:
        return math.log(value) if self.log else (value - self.low) / (self.high - self.low)

    def value(self, x: float) -> float:
        return float(math.exp(x) if self.log else self.low + x * (self.high - self.low))

    def slope(self, x: float) -> float:
        """d value / d x at x."""
        return float(math.exp(x) if self.log else self.high - self.low)

    @property
    def x_bounds(self) -> tuple[float, float]:
        return self.to_x(self.low), self.to_x(self.high)


def parse_bounds(texts: Sequence[str]) -> dict[str, tuple[float, float]]:
    """--bounds KEY=LOW:HIGH ... as {key: (low, high)}."""
    out = {}
    for text in texts:
        key, _, rest = text.partition("=")
        low, _, high = rest.partition(":")
        try:
            lo, hi = float(low), float(high)
        except ValueError:
            raise OptionError("--bounds", text, "must look like KEY=LOW:HIGH, e.g. damping=0.01:2") from None
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
            raise OptionError("--bounds", text, "needs finite LOW < HIGH")
        out[key.strip()] = (lo, hi)
    return out


def scene_value(scene: Scene, key: str) -> Any:
    """The value of dotted `key` in the scene as validated (defaults filled in), None when absent."""
    node: Any = scene.raw
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            return _material_value(scene, key)
        node = node[part]
    return node


def _material_value(scene: Scene, key: str) -> float | None:
    parts = key.split(".")
    materials = {"chain": scene.sphere_material, "horn": scene.horn_material, "wall": scene.wall_material}
    if len(parts) == 2 and parts[0] in materials and parts[1] in ("youngs_modulus", "poisson_ratio", "density"):
        return getattr(materials[parts[0]], parts[1])
    if key == "horn.resonance_frequency" and scene.has("horn_resonance"):
        return scene.resonance_frequency
    if key == "horn.drive.start":
        return scene.drive_start
    return None


def fit_keys(
    scene: Scene, names: Sequence[str], overrides: dict[str, tuple[float, float]] | None = None
) -> list[FitKey]:
    """The keys to fit with their search bounds (`BOUNDS`, overridden by `overrides`), checked against the scene."""
    overrides = dict(overrides or {})
    for key in overrides:
        if key not in names:
            raise OptionError("--bounds", key, f"is not among the fitted keys ({', '.join(names)})")
    keys = []
    for name in names:
        if name in NOT_FITTABLE:
            raise OptionError("--fit", name, "is not a number one can fit (a whole number or the grid itself)")
        if scene.measured is not None and name in MODEL_DRIVE_KEYS:
            raise OptionError("--fit", name, "belongs to the model drive; give --drive model to fit it")
        value = scene_value(scene, name)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise OptionError("--fit", name, f"is not a numeric key of the scene {scene.name} (its value: {value!r}; "
                              "an effect's key needs the effect listed)")  # fmt: skip
        if name in overrides:
            low, high = overrides[name]
            log = BOUNDS.get(name, (0, 0, low > 0))[2] and low > 0
        elif name in BOUNDS:
            low, high, log = BOUNDS[name]
        elif name in FREQUENCY_RELATIVE:
            a, b = FREQUENCY_RELATIVE[name]
            low, high, log = a * scene.drive.frequency, b * scene.drive.frequency, False
        elif value > 0:
            low, high, log = value / 2.0, value * 2.0, True
        else:
            raise OptionError("--fit", name, "has no default search bounds; give them with --bounds KEY=LOW:HIGH")
        keys.append(FitKey(name, float(low), float(high), bool(log)))
    if len(set(names)) != len(names):
        raise OptionError("--fit", list(names), "names a key twice")
    return keys


# ----------------------------------------------------------------------------- the data


def noise_floor(signal: np.ndarray, sample_rate: float) -> float:
    """rms [signal's unit] of the white noise on `signal`: the smaller of two estimates, each only ever too high.

    Before the first excursion (pre-trigger samples: the last sphere rests until the first
    impulse reaches it): the samples before a 16-sample moving average first leaves the starting
    level by 1.5 x a robust scale of the first 5% (the median absolute deviation of their
    differences), whose differences have the rms sqrt(2) s. The spectrum above fs/4: with a
    Hann window w, white noise of variance s^2 has a mean periodogram |X_k|^2 = s^2 sum w^2 in
    every bin, and a 73 kHz drive holds almost no power in the upper half of the band (the horn
    tip's channel; the sharp impulses at the output put some there).
    """
    x = np.asarray(signal, dtype=float)
    x = x[np.isfinite(x)]
    if len(x) < 32:
        return float("nan")
    estimates = [_quiet_start_noise(x), _spectral_noise(x, sample_rate)]
    estimates = [e for e in estimates if math.isfinite(e) and e > 0]
    return min(estimates) if estimates else float("nan")


#: Fewest samples an estimate of the noise floor is made from.
NOISE_SAMPLES = 32


#: Samples of the moving average that finds where a record first leaves its starting level.
SMOOTHING = 16


def _quiet_start_noise(x: np.ndarray) -> float:
    head = x[: max(NOISE_SAMPLES, len(x) // 20)]
    d = np.diff(head)
    scale = 1.4826 * float(np.median(np.abs(d - np.median(d)))) / math.sqrt(2.0)
    if not scale > 0:
        return float("nan")
    smooth = np.convolve(x - float(np.median(head)), np.full(SMOOTHING, 1.0 / SMOOTHING), mode="valid")
    away = np.flatnonzero(np.abs(smooth) > 1.5 * scale)
    end = int(away[0]) if len(away) else len(x)  # the average over samples end .. end+15 has left: stop before
    if end < NOISE_SAMPLES:
        return float("nan")
    return float(np.std(np.diff(x[:end]))) / math.sqrt(2.0)


def _spectral_noise(x: np.ndarray, sample_rate: float) -> float:
    w = np.hanning(len(x))
    spectrum = np.abs(np.fft.rfft((x - x.mean()) * w)) ** 2 / float(w @ w)
    f = np.fft.rfftfreq(len(x), 1.0 / sample_rate)
    band = (f >= sample_rate / 4) & (f < sample_rate / 2)
    return float(math.sqrt(np.mean(spectrum[band]))) if band.any() else float("nan")


def first_arrival(output: np.ndarray, noise: float) -> int | None:
    """Index of the first output sample above `ARRIVAL_FLOORS` noise floors (the first impulse), None if none."""
    above = np.flatnonzero(np.abs(output) > ARRIVAL_FLOORS * noise)
    return int(above[0]) if len(above) else None


@dataclass
class Data:
    """What the model is fitted to, at t_k = k / rate of the scene's clock (k = 0 is the record's first sample)."""

    output: np.ndarray  # m/s, the output channel
    rate: float  # Hz
    input: np.ndarray | None = None  # m/s, the input channel (compared only with the model drive)
    output_noise: float = float("nan")  # m/s rms
    input_noise: float = float("nan")  # m/s rms

    def __post_init__(self) -> None:
        if math.isnan(self.output_noise):
            self.output_noise = noise_floor(self.output, self.rate)
        if self.input is not None and math.isnan(self.input_noise):
            self.input_noise = noise_floor(self.input, self.rate)


def calibration_scene(base: Scene, rate: float, duration: float, drive: SampledDrive | None = None,
                      every: int | None = None) -> Scene:  # fmt: skip
    """`base` made to hold the data's sample times: verlet with a step dt dividing 1 / rate [Hz], over `duration` [s].

    The output interval is 1 / rate (or `every` steps, which must divide the steps per sample);
    with `drive` (the record's input channel) the drive is that measured one: horn_resonance
    and its keys go. The vibrometer's effects (base keys that never touch the chain) go too: the
    fit compares the chain's own velocity.
    """
    data = copy.deepcopy(dict(base.raw))
    dt = base.default_solver.dt
    per_sample = 1.0 / (rate * dt)
    steps = round(per_sample)
    if abs(per_sample - steps) > 1e-9 * per_sample:  # the step is shortened to divide the sample interval
        steps = math.ceil(per_sample)
        dt = 1.0 / (rate * steps)
    if every is not None and steps % every:
        raise ValueError(f"output.every = {every} does not divide the {steps} steps per data sample")
    data["solver"] = {"method": "verlet", "dt": dt}
    data["output"] = {"every": every or steps}
    data["duration"] = duration
    effects = [e for e in data.get("effects", []) if not e.startswith("vibrometer_")]
    data.pop("vibrometer", None)
    if drive is not None:
        effects = [e for e in effects if e != "horn_resonance"]
        horn = data["horn"]
        horn.pop("q_factor", None)
        horn.pop("resonance_frequency", None)
        section = {"measured": drive.source, "frequency": base.drive.frequency}
        if base.measured is not None and base.measured.sensitivity is not None:
            section["sensitivity"] = base.measured.sensitivity
        horn["drive"] = section
    data["effects"] = effects
    scene = scene_from_dict(data)
    return scene.with_samples(drive) if drive is not None else scene


def steps_per_sample(scene: Scene, rate: float) -> int:
    """Integration steps between two data samples at `rate` [Hz] (a whole number, as `calibration_scene` makes it)."""
    return int(round(1.0 / (rate * scene.default_solver.dt)))


# ----------------------------------------------------------------------------- the result


@dataclass
class FittedKey:
    name: str
    start: float
    value: float
    sigma: float  # 1-sigma [the key's unit]
    low: float
    high: float
    undetermined: bool = False
    reason: str = ""
    at_bound: bool = False
    sigma_jacobian: float = float("nan")  # the part from J at the optimum and the residual variance
    sigma_input: float = 0.0  # the part the input channel's noise causes (refits)

    def line(self) -> str:
        if self.undetermined:
            fitted = f"undetermined ({self.reason})"
        else:
            fitted = (f"{self.value:.6g} +/- {self.sigma:.2g} (1 sigma, {100 * self.sigma / abs(self.value):.2g}%: "
                      f"Jacobian {self.sigma_jacobian:.2g}, input noise {self.sigma_input:.2g})")  # fmt: skip
        bound = " at its search bound" if self.at_bound else ""
        return f"{self.name:24s} start {self.start:<11.6g} fitted {fitted}{bound}; bounds [{self.low:g}, {self.high:g}]"


@dataclass
class Landscape:
    """The misfit over the two most correlated keys (the others at their fitted values), on the final window."""

    keys: tuple[str, str]
    a: np.ndarray  # values of keys[0]
    b: np.ndarray  # values of keys[1]
    cost: np.ndarray  # (len(b), len(a)) residual rms / noise floor


@dataclass
class Calibration:
    keys: list[FittedKey]
    correlation: np.ndarray
    scene: Scene  # the base scene with the fitted values, over the final window
    window: float  # s, the final window
    windows: list[float]  # s, the continuation stages
    residual_before: float  # m/s rms of the output residual at the start values, final window
    residual_after: float  # m/s rms at the fitted values
    noise_floor: float  # m/s rms of the output channel's noise
    evaluations: int
    wall_time: float  # s
    model_output: np.ndarray  # m/s, the fitted model's output at the data's sample times (final window)
    data_output: np.ndarray  # m/s, the record's output over the final window
    rate: float  # Hz
    starts_tried: int = 0
    warnings: list[str] = field(default_factory=list)
    landscape: Landscape | None = None

    @property
    def residual(self) -> np.ndarray:
        """measured - twin [m/s] at the data's sample times."""
        return self.data_output - self.model_output

    def lines(self) -> list[str]:
        out = [f"fitted {len(self.keys)} key{'s' * (len(self.keys) != 1)} on {self.window * 1e6:.1f} us "
               f"({len(self.data_output)} samples at {self.rate / 1e6:g} MHz), windows "
               f"{', '.join(f'{w * 1e6:.1f}' for w in self.windows)} us"]  # fmt: skip
        out += ["  " + k.line() for k in self.keys]
        if len(self.keys) > 1:
            out.append("  correlation matrix:")
            width = max(len(k.name) for k in self.keys)
            for k, row in zip(self.keys, self.correlation, strict=True):
                out.append(f"    {k.name:{width}s} " + " ".join(f"{c:+6.3f}" for c in row))
        ratio = self.residual_after / self.noise_floor
        out.append(f"  residual rms {self.residual_before:.4g} m/s before, {self.residual_after:.4g} m/s after "
                   f"({ratio:.2f} x the noise floor {self.noise_floor:.3g} m/s: pre-trigger samples or the output "
                   "channel's spectrum above fs/4, the smaller)")  # fmt: skip
        out.append(f"  {self.evaluations} model evaluations ({self.starts_tried} local starts) in "
                   f"{self.wall_time:.1f} s")  # fmt: skip
        return out


# ----------------------------------------------------------------------------- the fit


class _Model:
    """The scenes of a fit and their residuals; counts the evaluations."""

    def __init__(self, base: Scene, keys: list[FitKey], data: Data, evaluate: Evaluator, compare_input: bool) -> None:
        self.base, self.keys, self.data, self.evaluate = base, keys, data, evaluate
        self.compare_input = compare_input
        self.evaluations = 0
        self.dt_out = base.output_interval

    def scene(self, x: np.ndarray, window: float) -> Scene:
        values = {k.name: k.value(float(xi)) for k, xi in zip(self.keys, x, strict=True)}
        return self.base.replaced({**values, "duration": window})

    def samples(self, window: float) -> int:
        return int(round(window * self.data.rate)) + 1

    def residuals(self, xs: list[np.ndarray], window: float) -> list[np.ndarray]:
        """Residuals (model - data) / noise of each point, over `window` [s]; non-finite runs get a large constant."""
        scenes = [self.scene(x, window) for x in xs]
        outputs = self.evaluate(scenes)
        self.evaluations += len(scenes)
        n = self.samples(window)
        result = []
        for out in outputs:
            parts = [(out.output[:n] - self.data.output[:n]) / self.data.output_noise]
            if self.compare_input:
                parts.append((out.horn_v[:n] - self.data.input[:n]) / self.data.input_noise)
            r = np.concatenate(parts)
            if not (out.finite and np.isfinite(r).all()):
                r = np.full_like(r, 1.0e6)
            result.append(r)
        return result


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
    model = _Model(base, keys, data, evaluate, compare_input)
    full = window if window is not None else (len(data.output) - 1) / data.rate
    full = min(full, (len(data.output) - 1) / data.rate)
    windows = _windows(data, base.drive.frequency, full)
    say = progress or (lambda text: None)
    start_x = np.array([k.to_x(min(max(float(scene_value(base, k.name)), k.low), k.high)) for k in keys])
    lo = np.array([k.x_bounds[0] for k in keys])
    hi = np.array([k.x_bounds[1] for k in keys])

    # 1. global stage on the first window
    points = _global_points(keys, lo, hi)
    say(f"global stage: {len(points)} points on the first {windows[0] * 1e6:.1f} us")
    spread = _Model(base, keys, data, global_evaluate or evaluate, compare_input)
    costs = np.array([float(r @ r) for r in spread.residuals(list(points), windows[0])])
    model.evaluations += spread.evaluations
    starts = _distinct_best(points, costs, lo, hi, STARTS)

    # 2. local stage: least squares on the first window from each start; from the best of them,
    #    continuation while the model follows the record
    say(f"local stage: {len(starts)} starts on the first window")
    first = min((_least_squares(model, x0, lo, hi, windows[0])[:2] for x0 in starts), key=lambda fit: fit[1])
    x_fit, _, stage = _continuation(model, first[0], lo, hi, windows,
                                    lambda w: say(f"local stage: window {w * 1e6:.1f} us"))  # fmt: skip
    full = windows[stage]
    followed = windows[: stage + 1]

    # 3. uncertainty at the optimum, on the final window
    r = model.residuals([x_fit], full)[0]
    jac = _jacobian(model, x_fit, lo, hi, full, COVARIANCE_STEP)
    n_out = model.samples(full)
    residual_after = float(np.sqrt(np.mean((r[:n_out] * data.output_noise) ** 2)))
    r_start = model.residuals([start_x], full)[0]
    residual_before = float(np.sqrt(np.mean((r_start[:n_out] * data.output_noise) ** 2)))
    cov_jacobian = _covariance(jac, r)
    cov_input = np.zeros_like(cov_jacobian)
    if base.measured is not None and math.isfinite(data.input_noise) and data.input_noise > 0:
        say(f"input-noise refits: {INPUT_REFITS} on {full * 1e6:.1f} us")
        cov_input = _input_noise_scatter(model, x_fit, lo, hi, full)
    fitted, correlation = _fitted(keys, start_x, x_fit, cov_jacobian, cov_input, lo, hi)
    scene = model.scene(x_fit, full)
    model_output = data.output[:n_out] + r[:n_out] * data.output_noise
    warnings = []
    if stage < len(windows) - 1:
        warnings.append(f"the twin follows the record for {full * 1e6:.1f} us of the {windows[-1] * 1e6:.1f} us "
                        f"asked: on the next window ({windows[stage + 1] * 1e6:.1f} us) its residual there exceeds "
                        f"{FOLLOW_RATIO:g} x the noise floor, so the fit uses the first {full * 1e6:.1f} us "
                        "(a clattering chain is sensitive: the input channel's noise, which drives the model, moves "
                        "the impulses more and more as time goes on)")  # fmt: skip
    ratio = residual_after / data.output_noise
    if ratio > WARN_RATIO:
        warnings.append(f"the residual after the fit is {ratio:.1f} x the noise floor (more than {WARN_RATIO:g} x): "
                        "the model is missing something (an effect, a key not fitted, a drive it does not "
                        "reproduce); the fitted values describe the model's best compromise, not the rig")  # fmt: skip
    result = Calibration(
        keys=fitted, correlation=correlation, scene=scene, window=full, windows=followed,
        residual_before=residual_before, residual_after=residual_after, noise_floor=data.output_noise,
        evaluations=0, wall_time=0.0, model_output=model_output, data_output=data.output[:n_out].copy(),
        rate=data.rate, starts_tried=len(starts), warnings=warnings,
    )  # fmt: skip
    if landscape and len(keys) >= 2:
        say("misfit landscape over the two most correlated keys")
        result.landscape = _landscape(model, keys, x_fit, correlation, lo, hi, full)
    result.evaluations = model.evaluations
    result.wall_time = time.perf_counter() - started
    return result


def _continuation(model: _Model, x0: np.ndarray, lo: np.ndarray, hi: np.ndarray, windows: list[float],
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
        x, cost, r = _least_squares(model, x, lo, hi, w)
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


def _global_points(keys: list[FitKey], lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    p = len(keys)
    if p <= 2:
        per_axis = int(round(GRID_POINTS ** (1.0 / p))) if p == 2 else 48
        axes = [np.linspace(a, b, per_axis) for a, b in zip(lo, hi, strict=True)]
        return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, p)
    from scipy.stats import qmc

    unit = qmc.Sobol(p, scramble=True, seed=0).random(GRID_POINTS)
    return lo + unit * (hi - lo)


def _distinct_best(points: np.ndarray, costs: np.ndarray, lo: np.ndarray, hi: np.ndarray, count: int) -> list:
    """The `count` lowest-cost points, each farther than a tenth of the bounds from the ones chosen before."""
    chosen: list[np.ndarray] = []
    for i in np.argsort(costs):
        x = points[i]
        if all(np.max(np.abs(x - c) / (hi - lo)) > 0.1 for c in chosen):
            chosen.append(x)
        if len(chosen) == count:
            break
    return chosen


def _jacobian(model: _Model, x: np.ndarray, lo: np.ndarray, hi: np.ndarray, window: float,
              step: float = DIFF_STEP) -> np.ndarray:  # fmt: skip
    """d residual / d x by central differences of `step` (one-sided at a bound), all points in one batch."""
    points, spans = [], []
    for i in range(len(x)):
        up, down = x.copy(), x.copy()
        up[i] = min(x[i] + step, hi[i])
        down[i] = max(x[i] - step, lo[i])
        points += [up, down]
        spans.append(up[i] - down[i])
    r = model.residuals(points, window)
    return np.stack([(r[2 * i] - r[2 * i + 1]) / spans[i] for i in range(len(x))], axis=1)


def _least_squares(model: _Model, x0: np.ndarray, lo: np.ndarray, hi: np.ndarray, window: float) -> tuple:
    from scipy.optimize import least_squares

    cache: dict[bytes, np.ndarray] = {}

    def fun(x: np.ndarray) -> np.ndarray:
        key = np.asarray(x, dtype=float).tobytes()
        if key not in cache:
            cache[key] = model.residuals([np.asarray(x, dtype=float)], window)[0]
        return cache[key]

    def jac(x: np.ndarray) -> np.ndarray:
        return _jacobian(model, np.asarray(x, dtype=float), lo, hi, window)

    x0 = np.clip(x0, lo, hi)
    fit = least_squares(fun, x0, jac=jac, bounds=(lo, hi), method="trf", x_scale="jac", max_nfev=MAX_ITERATIONS,
                        ftol=1e-8, xtol=1e-8, gtol=1e-10)  # fmt: skip
    return fit.x, float(fit.cost), fit.fun


def _covariance(jac: np.ndarray, r: np.ndarray) -> np.ndarray:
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


def _input_noise_scatter(model: _Model, x: np.ndarray, lo: np.ndarray, hi: np.ndarray, window: float) -> np.ndarray:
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
        refit = _Model(perturbed, model.keys, model.data, model.evaluate, model.compare_input)
        xs.append(_least_squares(refit, x, lo, hi, window)[0])
        model.evaluations += refit.evaluations
    return np.atleast_2d(np.cov(np.array(xs), rowvar=False))


def _fitted(keys: list[FitKey], start_x: np.ndarray, x: np.ndarray, cov_jacobian: np.ndarray, cov_input: np.ndarray,
            lo: np.ndarray, hi: np.ndarray) -> tuple[list[FittedKey], np.ndarray]:  # fmt: skip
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


def _landscape(model: _Model, keys: list[FitKey], x: np.ndarray, correlation: np.ndarray, lo: np.ndarray,
               hi: np.ndarray, window: float, points: int = 15) -> Landscape:  # fmt: skip
    c = np.abs(np.nan_to_num(correlation, nan=1.0))
    np.fill_diagonal(c, -1.0)
    i, j = np.unravel_index(int(np.argmax(c)), c.shape)
    i, j = sorted((int(i), int(j)))
    a = np.linspace(lo[i], hi[i], points)
    b = np.linspace(lo[j], hi[j], points)
    xs = []
    for xb in b:
        for xa in a:
            p = x.copy()
            p[i], p[j] = xa, xb
            xs.append(p)
    r = model.residuals(xs, window)
    n = model.samples(window)
    cost = np.array([math.sqrt(float(np.mean(ri[:n] ** 2))) for ri in r]).reshape(points, points)
    return Landscape((keys[i].name, keys[j].name), np.array([keys[i].value(v) for v in a]),
                     np.array([keys[j].value(v) for v in b]), cost)  # fmt: skip


# ----------------------------------------------------------------------------- the drive chain


@dataclass
class DriveGain:
    """`function_generator.horn_gain` [m/V] fitted from commanded volts and the measured tip velocity."""

    gain: float  # m of tip amplitude per V of generator amplitude (Vpp / 2)
    sigma: float  # 1-sigma [m/V]
    bursts: int  # bursts the fit used
    samples: int
    residual: float  # m/s rms of measured - model tip velocity
    noise_floor: float  # m/s rms of the input channel's noise

    def lines(self, source: str) -> list[str]:
        return [
            f"function_generator.horn_gain = {self.gain:.6g} m/V +/- {self.sigma:.2g} (1 sigma, "
            f"{100 * self.sigma / self.gain:.2g}%) from {self.bursts} burst{'s' * (self.bursts != 1)}, "
            f"{self.samples} samples of the input channel",
            f"  residual rms {self.residual:.4g} m/s ({self.residual / self.noise_floor:.2f} x the noise floor "
            f"{self.noise_floor:.3g} m/s)",
            "the lab.yaml line (under function_generator:):",
            f"  horn_gain: {self.gain:.6g}   # m/V, fitted by granchain calibrate --drive-gain from {source}",
        ]


def fit_drive_gain(scene: Scene, times: np.ndarray, tip_velocity: np.ndarray, bursts: Sequence[dict]) -> DriveGain:
    """Least squares for the gain g in v(t) = g sum_b (Vpp_b / 2) w_b(t - t_b): the tip velocity is linear in g.

    `bursts` are the settings sent, each {trigger_time [s], frequency [Hz], cycles, vpp [V]};
    w_b is the horn's tip velocity [m/s per m of amplitude] for that burst (the scene's horn:
    its Q and resonance, `drive.Horn`), at the record's times [s]. sigma^2 = s^2 / sum u^2
    with s^2 the residual variance.
    """
    from ..physics.drive import Horn, ToneBurst

    t = np.asarray(times, dtype=float)
    v = np.asarray(tip_velocity, dtype=float)
    shape = np.zeros_like(t)
    for burst in bursts:
        horn = Horn(ToneBurst(float(burst["frequency"]), int(burst["cycles"]), 1.0),
                    scene.q_factor if scene.has("horn_resonance") else math.inf,
                    scene.resonance_frequency if scene.has("horn_resonance") else None)  # fmt: skip
        shape += 0.5 * float(burst["vpp"]) * horn.tip_motion(t - float(burst["trigger_time"]))[1]
    norm = float(shape @ shape)
    if not norm > 0:
        raise OptionError("--drive-gain", True, "the bursts sent do not overlap the record's input channel")
    gain = float(shape @ v) / norm
    residual = v - gain * shape
    s2 = float(residual @ residual) / max(1, len(v) - 1)
    return DriveGain(gain, math.sqrt(s2 / norm), len(bursts), len(v), math.sqrt(float(np.mean(residual**2))),
                     noise_floor(v, 1.0 / (t[1] - t[0])) if len(t) > 1 else float("nan"))  # fmt: skip

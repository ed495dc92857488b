"""The record a fit compares with: `Data` and its channels' noise floors, the first arrival at the output, and the
scene made to hold the record's sample times (`calibration_scene`)."""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field

import numpy as np

from ...physics.measured import SampledDrive
from ...physics.scene import Scene, scene_from_dict
from .levels import Level, input_level, preburst_line, without_ramp
from .noise import Noise, estimate_noise, spectral_level

#: Noise floors above which an output sample counts as the first impulse.
ARRIVAL_FLOORS = 6.0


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
    with np.errstate(over="ignore", invalid="ignore"):  # a channel of absurd values (1e300): an infinite estimate
        estimates = [_quiet_start_noise(x), spectral_level(x, sample_rate)]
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


def first_arrival(output: np.ndarray, noise: float) -> int | None:
    """Index of the first output sample above `ARRIVAL_FLOORS` noise floors (the first impulse), None if none."""
    above = np.flatnonzero(np.abs(output) > ARRIVAL_FLOORS * noise)
    return int(above[0]) if len(above) else None


#: The rate [Hz] the output is compared at (at least): above it the record is anti-aliased (`ANTI_ALIAS_ORDER`
#: Butterworth at `ANTI_ALIAS_CUT` x the compared Nyquist frequency, causal, on model and record alike) and every
#: k-th sample kept. A decoder's low-pass above the compared band then leaves the compared noise white and the
#: chain's impulses, which hold little above 1 MHz, as they were; the same filter on both sides cancels its delay.
COMPARE_RATE = 2.5e6
ANTI_ALIAS_ORDER = 6
ANTI_ALIAS_CUT = 0.8

#: Compared samples of the noise draw that carries the record-rate noise to the compared rate.
COMPARED_NOISE = 16384


def _anti_alias(rate: float, step: int) -> np.ndarray:
    from scipy.signal import butter

    return butter(ANTI_ALIAS_ORDER, ANTI_ALIAS_CUT * rate / (2 * step), fs=rate, output="sos")


@dataclass
class Data:
    """What the model is fitted to, at t_k = k / rate of the scene's clock (k = 0 is the record's first sample).

    `output_model` / `input_model`: each channel's noise, level and colour (`noise.estimate_noise`, the input
    borrowing the output's colour without a quiet start of its own); `input_level`: the offset and drift removed
    from the input channel (`levels.input_level`), None when none was; `frequency` [Hz]: the drive's.
    """

    output: np.ndarray  # m/s, the output channel
    rate: float  # Hz
    input: np.ndarray | None = None  # m/s, the input channel (compared only with the model drive)
    output_noise: float = float("nan")  # m/s rms
    input_noise: float = float("nan")  # m/s rms
    output_model: Noise | None = None
    input_model: Noise | None = None
    input_level: Level | None = None
    frequency: float = float("nan")
    decimate: bool = True  # compare at about `COMPARE_RATE` (see `compare`); False with the model drive
    step: int = field(init=False, default=1)  # record samples per compared sample
    compare: np.ndarray = field(init=False)  # m/s, the output as compared: anti-aliased, every `step`-th sample
    compare_model: Noise = field(init=False)  # the compared samples' noise (level, colour, how estimated)

    @property
    def compare_rate(self) -> float:
        return self.rate / self.step

    def compared(self, output: np.ndarray, level: float = 0.0) -> np.ndarray:
        """A record-rate output [m/s] as compared: `ANTI_ALIAS` from rest at `level`, every `step`-th sample."""
        if self.step == 1:
            return np.asarray(output, dtype=float)
        from scipy.signal import sosfilt, sosfilt_zi

        sos = _anti_alias(self.rate, self.step)
        return sosfilt(sos, output, zi=sosfilt_zi(sos) * level)[0][:: self.step]

    def __post_init__(self) -> None:
        if self.output_model is None:
            self.output_model = estimate_noise(self.output, self.rate)
        if math.isnan(self.output_noise):
            self.output_noise = self.output_model.rms
        if self.input is not None and self.input_model is None:
            self.input_model = estimate_noise(self.input, self.rate, self.output_model, self.frequency)
        if self.input is not None and math.isnan(self.input_noise):
            self.input_noise = self.input_model.rms
        self.step = max(1, int(self.rate // COMPARE_RATE)) if self.decimate else 1
        self.compare = self.compared(self.output, self.output_baseline)
        self.compare_model = self.output_model if self.step == 1 else self._compared_noise()

    def _compared_noise(self) -> Noise:
        """The output noise as compared: a long draw of the record-rate noise (its level and colour) through
        `compared`, its rms and colour (AR) read off: the anti-aliasing filter is known, so nothing is guessed."""
        from .noise import AR_ORDER, yule_walker

        m = self.output_model
        y = self.compared(m.sample(np.random.default_rng(0), COMPARED_NOISE * self.step))
        rms = float(np.std(y))
        return Noise(rms, f"{m.line()}, carried through the anti-aliasing to {self.compare_rate / 1e6:.4g} MHz",
                     yule_walker(y / rms, AR_ORDER), m.quiet // self.step, m.level, m.level_sigma)  # fmt: skip

    @property
    def output_baseline(self) -> float:
        """The output's level before the burst (0 without a quiet start), for finding the first arrival."""
        m = self.output_model
        return m.level if m is not None and m.quiet else 0.0


@dataclass
class Prepared:
    """A record's channels made lab-grade (see `prepare`)."""

    input: np.ndarray  # m/s, the input channel with its offset and drift removed
    output_model: Noise
    input_model: Noise
    input_level: Level
    notes: list[str]  # one line per channel whose level before the burst is not zero within its noise


def prepare(output: np.ndarray, input: np.ndarray, rate: float, frequency: float) -> Prepared:
    """Each channel's noise (level, colour, how estimated), the input's offset and drift (`levels.input_level`)
    removed before the model integrates it, and the pre-burst levels that are not zero within the noise."""
    out_model = estimate_noise(output, rate)
    in_model = estimate_noise(input, rate, out_model, frequency)
    level = input_level(input, rate, frequency, in_model)
    corrected = without_ramp(input, rate, level.offset, level.drift) if math.isfinite(level.offset_sigma) else input
    notes = [
        line for line in (preburst_line("input", in_model, rate), preburst_line("output", out_model, rate)) if line
    ]
    return Prepared(corrected, out_model, in_model, level, notes)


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

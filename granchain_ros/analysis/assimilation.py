"""The assimilating twin: an ensemble Kalman filter that keeps the model chain on the rig's trajectory.

Driven only by the measured input channel, the model chain drifts off the rig once it clatters:
the input channel's noise, integrated into the tip's displacement, is a random walk of a few
nanometres over 300 us, comparable to the static overlaps, and the chaotic chain amplifies it.
Here an ensemble of `members` chains follows the record, each advanced by the batch kernel
(`physics.batch.batch_kernel`, the members one batch, side by side in its SIMD lanes, their state in
place between windows) and corrected by the measured output velocity as it arrives.

- **State** of a member: the N displacements and N velocities of the spheres, and the offset of
  its tip displacement (the integrated drive's error, applied to the member's drive table from the
  update on). The scene's keys (damping, precompression) are not estimated: they are the
  calibration's, so a rig that changes shows in the innovation instead of being absorbed.
- **Process noise**: each member is driven by the measured input plus its own white noise at the
  input channel's floor (the truth is the record minus a noise like that), so the ensemble's
  spread is the twin's real uncertainty, and multiplicative inflation (`inflation`) of the
  anomalies before each update against sampling error.
- **Update**: every `block` output samples, a deterministic ensemble transform (ETKF, Hunt et al.
  2007) of the members' states at the window's end with the block's samples (the asynchronous
  form: the samples inside the window relate to the end state through the ensemble's
  cross-covariance). The forecast (ensemble mean before the update) is what the residual and the
  innovation are measured on: the update never sees the sample it is compared with first.
- **Change detection**: the block's normalised innovation squared NIS = d^T S^-1 d (S the forecast
  covariance of the block plus the noise), chi-square with `block` degrees of freedom while the
  model holds. A one-sided CUSUM of the log-likelihood ratio for a variance grown by
  `CUSUM_RATIO` flags a change when it passes `cusum_threshold` (docs/twin.md: its false-alarm rate).

Physics takes arrays: `assimilate` (a whole record, offline) and `EnsembleTwin.feed` (block by
block, the twin node) give the same numbers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..physics.batch import batch_kernel
from ..physics.contact import PLASTIC_ROWS, chain_constants
from ..physics.drive import SCHEDULE_COLUMNS
from ..physics.measured import LOOKAHEAD, extend_tables
from ..physics.model import EffectSet
from ..physics.scene import Scene

#: Variance ratio the change detector's log-likelihood ratio is tuned to (innovations that doubled in variance).
CUSUM_RATIO = 2.0
#: Drift of the tip-offset CUSUM [standard deviations per block]: half a sigma of persistent pull.
OFFSET_DRIFT = 0.5


#: Output samples `inflation` is stated per: an update of a `block` samples inflates by inflation^(block / this),
#: so a smaller block does not compound it faster (per update, 1.05 every sample or two grew the directions the
#: updates do not shrink until the members ran off, residuals of 1e4-1e15 m/s at --block 1 and 2).
INFLATION_SAMPLES = 5


@dataclass(frozen=True)
class AssimilationSettings:
    """How the ensemble twin runs (docs/twin.md, "Assimilation")."""

    members: int = 32
    block: int = 5  # output samples per update
    inflation: float = 1.02  # multiplicative, on the anomalies, per INFLATION_SAMPLES output samples
    seed: int = 0  # of the members' drive noise
    assimilate: bool = True  # False: one member on the record alone (the open-loop twin; no change detector)
    cusum_threshold: float = 40.0  # the NIS CUSUM's level for the change flag (log-likelihood units)
    offset_threshold: float = 10.0  # the tip-offset CUSUM's level for the change flag (standard deviations)

    def check(self) -> None:
        """ValueError naming the setting for a value out of its range."""
        if self.assimilate and not 4 <= self.members <= 1024:
            raise ValueError(f"members = {self.members}: 4 .. 1024")
        if not 1 <= self.block <= 1000:
            raise ValueError(f"block = {self.block}: 1 .. 1000 output samples")
        if not 1.0 <= self.inflation <= 2.0:
            raise ValueError(f"inflation = {self.inflation}: 1 .. 2")
        if not self.cusum_threshold > 0 or not self.offset_threshold > 0:
            raise ValueError(f"cusum thresholds {self.cusum_threshold}, {self.offset_threshold}: > 0")


@dataclass
class TwinSamples:
    """What the twin gives for output samples first .. first+len-1 (index from the twin's t = 0) [m/s]."""

    first: int
    forecast: np.ndarray  # the ensemble mean before the update that uses the sample
    residual: np.ndarray  # measured - forecast
    innovation: np.ndarray  # residual / sqrt(forecast variance + noise^2): the normalised innovation
    spread: np.ndarray  # the ensemble's standard deviation of the output, before the update
    analysis: np.ndarray  # the ensemble mean after the update
    nis: np.ndarray  # one per block of the update: d^T S^-1 d
    offset_z: np.ndarray  # one per block: the update's step of the tip offset over its standard deviation
    cusum: np.ndarray  # the change detector's level after each block (>= 1: flagged)
    block_end: np.ndarray  # sample index of each block's last sample


def cusum_increment(nis: float, dof: int, ratio: float = CUSUM_RATIO) -> float:
    """Log-likelihood ratio of innovations with `ratio` x the variance, for a block's NIS with `dof` samples."""
    return 0.5 * nis * (1.0 - 1.0 / ratio) - 0.5 * dof * math.log(ratio)


class ChangeDetector:
    """Two one-sided CUSUMs on what the filter sees block by block (docs/twin.md, "Assimilation"):

    - on the block's NIS, for innovations grown in variance (a model that no longer explains the
      output: a damping that changed);
    - two-sided on z, the update's step of the tip offset over its standard deviation under the
      model (N(0, 1) while it holds), drift `OFFSET_DRIFT`: the filter pulling the chain's compression
      one way block after block (a precompression that changed reads as a tip offset).

    `flagged_at`: the sample of the first block either passed its threshold (None: no change seen).
    """

    def __init__(self, settings: AssimilationSettings) -> None:
        self.settings = settings
        self.nis = 0.0
        self.up = 0.0
        self.down = 0.0
        self.flagged_at: int | None = None

    @property
    def level(self) -> float:
        """The larger of the two statistics, each over its threshold (>= 1: flagged)."""
        return max(self.nis / self.settings.cusum_threshold, max(self.up, self.down) / self.settings.offset_threshold)

    def add(self, nis: float, dof: int, offset_z: float, sample: int) -> float:
        """Take one block's statistics (its last sample `sample`); the level after it. A non-finite statistic (the
        members ran off) raises the flag: max(0, nan) would reset the CUSUM and hide it."""
        if math.isfinite(nis) and math.isfinite(offset_z):
            self.nis = max(0.0, self.nis + cusum_increment(nis, dof))
            self.up = max(0.0, self.up + offset_z - OFFSET_DRIFT)
            self.down = max(0.0, self.down - offset_z - OFFSET_DRIFT)
        else:
            self.nis = math.inf
        level = self.level
        if self.flagged_at is None and level >= 1.0:
            self.flagged_at = sample
        return level


class _Members:
    """The ensemble's chains as the batch kernel takes them: one row per member, moved in place window by window."""

    def __init__(self, scene: Scene, rate: float, count: int) -> None:
        c = chain_constants(scene)
        n = scene.spheres
        self.n, self.count = n, count
        solver = scene.default_solver
        self.dt = solver.dt
        per_sample = 1.0 / (rate * self.dt)
        self.steps_per_sample = round(per_sample)
        if abs(per_sample - self.steps_per_sample) > 1e-6 * per_sample:
            raise ValueError(f"solver.dt = {self.dt:g} s: a whole number of steps must fit between two samples at "
                             f"{rate:g} Hz (a scene from granchain calibrate has one)")  # fmt: skip
        self.run = batch_kernel(EffectSet.of(scene).code)
        self._no_overlaps = np.zeros((count, 0))  # the contacts' largest overlaps: not recorded here
        chain = c.arrays()
        self.spheres = np.full(count, n, dtype=np.int64)
        self.k = np.tile(c.stiffness, (count, 1))
        self.d0 = np.tile(c.static_overlap, (count, 1))
        self.lam = np.full(count, c.damping)
        self.inv_m = np.full(count, 1.0 / c.mass)
        self.dts = np.full(count, self.dt)
        self.predict = np.full(count, 0.5 * self.dt if solver.half_step else self.dt)  # solver.damping_velocity
        self.every = np.full(count, self.steps_per_sample, dtype=np.int64)
        self.schedules = np.zeros((count, 1, SCHEDULE_COLUMNS))
        self.rates = np.full(count, rate)
        self.plastic = np.tile(chain.plastic[None], (count, 1, 1))
        self.holder = np.tile(chain.holder[None], (count, 1))
        self.u, self.v, self.a = (np.zeros((count, n)) for _ in range(3))
        self.known = np.zeros(count, dtype=np.bool_)
        self.tables = np.zeros((count, 3, 1024))  # each member's drive: velocity, slope, displacement
        self.base = np.zeros((count, 1024))  # m, the displacement integrated from the velocities alone
        self.offset = np.zeros(count)  # m, the updates' shifts of the tip's displacement, summed
        assert self.plastic.shape[1] == PLASTIC_ROWS

    def hold(self, samples: int) -> None:
        """Room in the drive tables for `samples` samples (doubling)."""
        size = self.tables.shape[2]
        if samples > size:
            grown = np.zeros((self.count, 3, max(samples, 2 * size)))
            grown[:, :, :size] = self.tables
            self.tables = grown
            base = np.zeros((self.count, grown.shape[2]))
            base[:, :size] = self.base
            self.base = base

    def shift_tip(self, lo: int, hi: int) -> None:
        """The displacement table of samples lo <= k < hi: the integrated velocities plus the members' offsets (the
        same sum whichever call fills an entry, so the numbers do not depend on how the record arrives)."""
        self.tables[:, 2, lo:hi] = self.base[:, lo:hi] + self.offset[:, None]

    def advance(self, first: int, last: int) -> np.ndarray:
        """Every member from output sample `first` to `last`; the last sphere's velocity at samples first..last."""
        width = last - first + 1
        out = [np.zeros((self.count, width)) for _ in range(3)]
        starts = np.full(self.count, first * self.steps_per_sample, dtype=np.int64)
        ends = np.full(self.count, last * self.steps_per_sample, dtype=np.int64)
        self.run(self.spheres, self.k, self.d0, self.lam, self.inv_m, self.dts, self.predict, starts, ends, self.every,
                 self.schedules, self.tables, self.rates, self.u, self.v, self.a, self.known, self.plastic,
                 self.holder, *out, self._no_overlaps)  # fmt: skip
        self.known[:] = True
        return out[2]


@dataclass
class _Record:
    """The samples received so far (index from the twin's t = 0)."""

    input: list[np.ndarray] = field(default_factory=list)
    output: list[np.ndarray] = field(default_factory=list)
    inputs: int = 0
    outputs: int = 0

    def output_array(self) -> np.ndarray:
        if len(self.output) > 1:
            self.output = [np.concatenate(self.output)]
        return self.output[0] if self.output else np.zeros(0)


class EnsembleTwin:
    """The assimilating twin of `scene` (a verlet scene whose step divides the sample interval), fed the record at
    `rate` [Hz] block by block; `output_noise`, `input_noise` [m/s rms]: the channels' noise floors."""

    def __init__(self, scene: Scene, rate: float, output_noise: float, input_noise: float,
                 settings: AssimilationSettings | None = None, duration: float | None = None) -> None:  # fmt: skip
        self.settings = settings or AssimilationSettings()
        self.settings.check()
        if not (output_noise > 0 and math.isfinite(output_noise)):
            raise ValueError(f"output noise floor {output_noise!r} m/s: a finite rms > 0 is needed")
        self.scene, self.rate = scene, rate
        self.output_noise = output_noise
        self.input_noise = input_noise if self.settings.assimilate else 0.0
        count = self.settings.members if self.settings.assimilate else 1
        self.members = _Members(scene, rate, count)
        self.last_sample = int(math.floor((duration or scene.duration) * rate + 1e-9))  # the last sample compared
        # one generator per member: its drive noise is the same however the record is cut into blocks
        self.rngs = [np.random.default_rng([self.settings.seed, s]) for s in range(count)]
        self.record = _Record()
        self.done = 0  # output samples the twin has given (sample 0: the chain at rest)
        self.detector = ChangeDetector(self.settings)
        self._filled = 0  # drive table entries filled (slopes and displacements)
        self._inflation = self.settings.inflation ** (self.settings.block / INFLATION_SAMPLES)  # per update

    @property
    def flagged_at(self) -> int | None:
        """The output sample where the change flag first rose (None: not raised)."""
        return self.detector.flagged_at

    def feed(self, input_samples: np.ndarray, output_samples: np.ndarray) -> TwinSamples | None:
        """Take more samples of both channels [m/s]; the samples the twin could give since the last call (None:
        none yet). A block is processed once the input determines the tip to its end and its output is there."""
        self._take_input(np.asarray(input_samples, dtype=float))
        if len(output_samples):
            self.record.output.append(np.asarray(output_samples, dtype=float))
            self.record.outputs += len(output_samples)
        pieces = []
        block = self.settings.block
        while self.done <= self.last_sample:
            if self.done == 0:  # sample 0: the chain at rest, the tip at rest
                if self.record.outputs < 1:
                    break
                pieces.append(self._rest_sample())
                continue
            last = min(self.done - 1 + block, self.last_sample)
            if not self.settings.assimilate:  # no update: one window as far as the record goes (the same numbers)
                last = min(self.last_sample, self.record.inputs - LOOKAHEAD - 1, self.record.outputs - 1)
                if last < self.done:
                    break
            elif last >= self.record.inputs - LOOKAHEAD or last >= self.record.outputs:
                break
            pieces.append(self._window(self.done - 1, last))
        return _joined(pieces) if pieces else None

    def _take_input(self, samples: np.ndarray) -> None:
        if not len(samples):
            return
        m = self.members
        start, count = self.record.inputs, m.count
        m.hold(start + len(samples))
        noise = 0.0
        if self.input_noise:
            noise = self.input_noise * np.array([rng.standard_normal(len(samples)) for rng in self.rngs])
        m.tables[:, 0, start : start + len(samples)] = samples[None, :] + noise
        self.record.inputs += len(samples)
        hi = self.record.inputs - 1
        if hi > self._filled:
            h = 1.0 / self.rate
            for s in range(count):
                extend_tables(m.tables[s, 0], m.tables[s, 1], m.base[s], 0, self._filled, hi, h)
            m.shift_tip(self._filled, hi)
            self._filled = hi

    def _rest_sample(self) -> TwinSamples:
        y = float(self.record.output_array()[0])
        z = y / self.output_noise
        self.done = 1
        one = np.array
        return TwinSamples(0, one([0.0]), one([y]), one([z]), one([0.0]), one([0.0]), np.zeros(0), np.zeros(0),
                           np.zeros(0), np.zeros(0, dtype=np.int64))  # fmt: skip

    def _window(self, first: int, last: int) -> TwinSamples:
        """Advance the members from sample `first` to `last`, then update them with samples first+1 .. last."""
        m = self.members
        predicted = m.advance(first, last)[:, 1:]  # (members, p)
        y = self.record.output_array()[first + 1 : last + 1]
        mean = predicted.mean(axis=0)
        d = y - mean
        r2 = self.output_noise**2
        if self.settings.assimilate:
            anomalies = (predicted - mean) * self._inflation
            spread2 = np.sum(anomalies**2, axis=0) / (m.count - 1)
            s = anomalies.T @ anomalies / (m.count - 1) + r2 * np.eye(len(y))
            nis = float(d @ np.linalg.solve(s, d))
            change, offset_z = self._update(anomalies, d, last, s)
            analysis = mean + change
        else:
            spread2 = np.zeros(len(y))
            nis = float(d @ d / r2)
            analysis, offset_z = mean, 0.0
        level = self.detector.add(nis, len(y), offset_z, last) if self.settings.assimilate else 0.0
        self.done = last + 1
        one = np.array
        return TwinSamples(first + 1, mean, d, d / np.sqrt(spread2 + r2), np.sqrt(spread2), analysis, one([nis]),
                           one([offset_z]), one([level]), one([last]))  # fmt: skip

    def _update(self, y_anomalies: np.ndarray, d: np.ndarray, last: int, s: np.ndarray) -> tuple[np.ndarray, float]:
        """ETKF update of the members' states at sample `last` with the block's innovation `d`; the analysis's
        change of the block's output mean."""
        m = self.members
        count = m.count
        offsets = m.tables[:, 2, last]
        states = np.hstack([m.u, m.v, offsets[:, None]])
        x_mean = states.mean(axis=0)
        x_anom = (states - x_mean) * self._inflation
        r2 = self.output_noise**2
        a = (count - 1) * np.eye(count) + y_anomalies @ y_anomalies.T / r2
        lam, vec = np.linalg.eigh(a)
        w_mean = vec @ ((vec.T @ (y_anomalies @ d / r2)) / lam)
        w = vec @ (np.sqrt((count - 1) / lam)[:, None] * vec.T)
        new = x_mean + (w_mean[None, :] + w) @ x_anom
        if not np.isfinite(new).all():
            return np.full(len(d), np.nan), 0.0
        n = m.n
        m.u[:], m.v[:] = new[:, :n], new[:, n : 2 * n]
        m.offset += new[:, 2 * n] - offsets
        m.shift_tip(last, self._filled)  # the tip's displacement from the update on
        m.known[:] = False  # the accelerations follow the new state
        p_by = x_anom[:, 2 * n] @ y_anomalies / (count - 1)
        scale = float(p_by @ np.linalg.solve(s, p_by))
        z = float(p_by @ np.linalg.solve(s, d)) / math.sqrt(scale) if scale > 0 else 0.0
        return y_anomalies.T @ w_mean, z


def _joined(pieces: list[TwinSamples]) -> TwinSamples:
    cat = np.concatenate
    return TwinSamples(
        pieces[0].first, *(cat([getattr(p, name) for p in pieces]) for name in
                           ("forecast", "residual", "innovation", "spread", "analysis", "nis", "offset_z", "cusum",
                            "block_end"))
    )  # fmt: skip


def assimilate(scene: Scene, rate: float, input_channel: np.ndarray, output_channel: np.ndarray,
               output_noise: float, input_noise: float, settings: AssimilationSettings | None = None,
               duration: float | None = None) -> tuple[TwinSamples, EnsembleTwin]:  # fmt: skip
    """The twin over a whole record (both channels from the twin's t = 0 at `rate` [Hz]): its samples, and the twin
    (its flag). The same numbers as feeding it block by block."""
    twin = EnsembleTwin(scene, rate, output_noise, input_noise, settings, duration)
    out = twin.feed(input_channel, output_channel)
    if out is None:
        raise ValueError("the record is too short for one sample of the twin")
    return out, twin


#: The run summary's and the replay's segment of the residual [s].
SEGMENT = 50e-6


@dataclass
class ResidualSummary:
    """The residual's rms [m/s] over the whole record, over the calibration's window and per segment, against the
    noise floor."""

    noise: float  # m/s, the output channel's floor
    whole: float
    samples: int
    rate: float  # Hz
    window: float | None = None  # s, the calibration's fitted window
    fitted: float | None = None  # rms over it
    segments: list[tuple[float, float, float]] = field(default_factory=list)  # (from [s], to [s], rms)

    def lines(self, what: str = "residual") -> list[str]:
        """The summary's lines (indented two spaces)."""

        def of(x: float) -> str:
            return f"{x:.4g} m/s = {x / self.noise:.2f} x the noise floor" if self.noise > 0 else f"{x:.4g} m/s"

        out = [f"  {what} rms over the whole record ({self.samples / self.rate * 1e6:.1f} us): {of(self.whole)}"]
        if self.fitted is not None:
            out.append(f"  {what} rms over the fitted window ({self.window * 1e6:.1f} us): {of(self.fitted)}")
        elif self.window:
            out.append(f"  {what} rms over the fitted window ({self.window * 1e6:.1f} us): none, the record ends "
                       "before the window does")  # fmt: skip
        if self.segments:
            parts = [f"{x / self.noise:.2f}" if self.noise > 0 else f"{x:.3g}" for _, _, x in self.segments]
            step = (self.segments[0][1] - self.segments[0][0]) * 1e6
            unit = "x the noise floor" if self.noise > 0 else "m/s"
            out.append(f"  {what} rms per {step:.0f} us segment ({unit}): {', '.join(parts)}")
        return out


def residual_summary(residual: np.ndarray, rate: float, noise: float, window: float | None = None,
                     segment: float = SEGMENT) -> ResidualSummary:  # fmt: skip
    """The rms of `residual` [m/s] (samples from the twin's t = 0 at `rate` [Hz]): whole, over the first `window`
    [s] (the calibration's) and per `segment` [s], with the noise floor `noise` [m/s] for the ratios."""
    r = np.asarray(residual, dtype=float)
    r = r[np.isfinite(r)]

    def rms(x: np.ndarray) -> float:
        return float(np.sqrt(np.mean(x**2))) if len(x) else math.nan

    per = max(1, int(round(segment * rate)))
    segments = [(i / rate, (i + per) / rate, rms(r[i : i + per])) for i in range(0, len(r), per)]
    # over the first `window` (its samples from t = 0 to the window's end); none when the record ends before it (an
    # rms over a shorter span would be printed as the fitted window's)
    within = bool(window) and int(round(window * rate)) + 1 <= len(r)
    fitted = rms(r[: int(round(window * rate)) + 1]) if within else None
    return ResidualSummary(noise, rms(r), len(r), rate, window, fitted, segments)

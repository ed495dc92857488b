"""A measured drive: the horn tip's velocity as the vibrometer's input channel sampled it, as the chain's drive.

The samples y_k [m/s] at t_k = k h (h = 1 / sample_rate, t_0 = 0 is the first sample and the
scene's t = 0) are interpolated by a local piecewise cubic: cubic Hermite on each interval
[t_k, t_k+1] with finite-difference slopes (Catmull-Rom),

    m_0 = (y_1 - y_0) / h,   m_k = (y_k+1 - y_k-1) / (2 h) for k >= 1,

so the velocity on [t_k, t_k+1] needs y_k-1 .. y_k+2: a look-ahead of two samples. The tip
displacement is the velocity integrated analytically, interval by interval, from rest at the
first sample: X_0 = 0, X_k+1 = X_k + h (y_k + y_k+1) / 2 + h^2 (m_k - m_k+1) / 12, and inside
an interval X_k plus the integral of the cubic. The last sample only gives the last slope:
n samples cover 0 <= t < (n - 2) h.

Physics takes arrays; reading the files is `granchain_ros.io.records`. The tables (y, m, X) are
built by one compiled function, `extend_tables`, whether the whole record is there (`simulate`,
the batch kernel) or arrives block by block (`DriveStream`, the twin node): the same
operations in the same order, so both paths give the same numbers bit for bit. `sampled_steps`
evaluates the tip at integration steps inside numba (no Python per step).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numba import njit

from ..base.errors import FileError

#: Samples per drive period below which a record is refused (the cubic's error grows as (2 pi / samples)^3).
MIN_SAMPLES_PER_PERIOD = 20
#: Samples the interpolant needs beyond the interval it evaluates (the slope at t_k+1 needs y_k+2).
LOOKAHEAD = 2


@njit(cache=True, nogil=True, error_model="numpy")
def extend_tables(y, m, x, k0, lo, hi, h):  # noqa: ANN001, ANN201
    """Fill slopes m [m/s^2] and displacements x [m] of samples lo <= k < hi from the velocities y [m/s].

    The arrays hold samples k0, k0 + 1, ... (index k - k0). Sample k needs y of k + 1 (and, for
    k >= 1, y, m and x of k - 1, filled by an earlier call).
    """
    for k in range(lo, hi):
        i = k - k0
        if k == 0:
            m[i] = (y[i + 1] - y[i]) / h
            x[i] = 0.0
        else:
            m[i] = (y[i + 1] - y[i - 1]) / (2.0 * h)
            x[i] = x[i - 1] + h * (0.5 * (y[i - 1] + y[i]) + h * (m[i - 1] - m[i]) / 12.0)


@njit(cache=True, nogil=True, error_model="numpy")
def sampled_at(tau, y, m, x, k0, h):  # noqa: ANN001, ANN201
    """Tip (displacement [m], velocity [m/s]) at tau = t / h samples; the tables hold samples k0 .. (a window)."""
    k = math.floor(tau)
    s = tau - k
    i = np.int64(k) - k0
    y0, y1, m0, m1 = y[i], y[i + 1], h * m[i], h * m[i + 1]
    s2 = s * s
    s3 = s2 * s
    v = (2.0 * s3 - 3.0 * s2 + 1.0) * y0 + (s3 - 2.0 * s2 + s) * m0 + (3.0 * s2 - 2.0 * s3) * y1 + (s3 - s2) * m1
    s4 = s2 * s2
    u = x[i] + h * ((0.5 * s4 - s3 + s) * y0 + (0.25 * s4 - s3 / 1.5 + 0.5 * s2) * m0 + (s3 - 0.5 * s4) * y1
                    + (0.25 * s4 - s3 / 3.0) * m1)  # fmt: skip
    return u, v


@njit(cache=True, nogil=True, error_model="numpy")
def sampled_steps(y, m, x, k0, rate, dt, first, count, out_u, out_v):  # noqa: ANN001, ANN201
    """out_u[j], out_v[j] = the tip at integration step first + j (t = (first + j) dt), j < count."""
    h = 1.0 / rate
    for j in range(count):
        out_u[j], out_v[j] = sampled_at(np.float64(first + j) * dt * rate, y, m, x, k0, h)


@njit(cache=True, nogil=True, error_model="numpy")
def _sampled_times(y, m, x, rate, t, out_u, out_v):  # noqa: ANN001, ANN202
    h = 1.0 / rate
    for j in range(t.shape[0]):
        out_u[j], out_v[j] = sampled_at(t[j] * rate, y, m, x, 0, h)


def evaluable_steps(samples: int, rate: float, dt: float) -> int:
    """Steps j >= 0 whose tip `samples` samples determine: (j dt) rate < samples - 2, computed as the kernel does."""
    if samples <= LOOKAHEAD:
        return 0
    limit = samples - LOOKAHEAD
    j = max(0, int(limit / (dt * rate)) - 2)
    while np.float64(j) * dt * rate < limit:
        j += 1
    while j > 0 and not np.float64(j - 1) * dt * rate < limit:
        j -= 1
    return j


@dataclass(frozen=True, eq=False)
class SampledDrive:
    """A measured tip velocity [m/s] at `sample_rate` [Hz]; sample 0 is the scene's t = 0 (the tip at rest there).

    `start` [s] is the record's own time of its first sample (reports only); `source` names the
    file it came from (the messages of `check`).
    """

    velocity: np.ndarray  # m/s
    sample_rate: float  # Hz
    start: float = 0.0  # s
    source: str = ""
    tables: tuple[np.ndarray, np.ndarray, np.ndarray] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        y = np.ascontiguousarray(self.velocity, dtype=np.float64)
        object.__setattr__(self, "velocity", y)
        n = len(y)
        m, x = np.zeros(n), np.zeros(n)
        if n >= 2:
            extend_tables(y, m, x, 0, 0, n - 1, 1.0 / self.sample_rate)
        object.__setattr__(self, "tables", (y, m, x))

    @property
    def samples(self) -> int:
        return len(self.velocity)

    @property
    def covered(self) -> float:
        """The time the record determines the tip over [s]: (samples - 2) / rate (the last sample gives a slope)."""
        return max(0, self.samples - LOOKAHEAD) / self.sample_rate

    def check_finite(self) -> None:
        """Refuse (FileError naming the file) a record whose tip velocity holds NaN or Inf."""
        bad = ~np.isfinite(self.velocity)
        if bad.any():
            first = int(np.flatnonzero(bad)[0])
            raise FileError(f"{self.source or 'the measured drive'}: the input channel has {int(bad.sum())} "
                            f"non-finite samples (NaN or Inf), the first at sample {first}")  # fmt: skip

    def check(self, frequency: float, duration: float, dt: float) -> None:
        """Refuse (FileError naming the file) what cannot drive `duration` [s] at `frequency` [Hz], step dt [s]."""
        self.check_finite()
        where = self.source or "the measured drive"
        per_period = self.sample_rate / frequency
        if per_period < MIN_SAMPLES_PER_PERIOD:
            raise FileError(f"{where}: {per_period:.3g} samples per drive period ({self.sample_rate:g} Hz at "
                            f"{frequency:g} Hz); a measured drive needs at least {MIN_SAMPLES_PER_PERIOD}")  # fmt: skip
        steps = int(math.ceil(duration / dt - 1e-9))
        if steps > evaluable_steps(self.samples, self.sample_rate, dt) - 1:
            raise FileError(f"{where}: its {self.samples} samples at {self.sample_rate:g} Hz cover "
                            f"{self.covered:.6g} s "
                            f"(the last {LOOKAHEAD - 1} gives the last slope), less than the scene's duration "
                            f"{duration:.6g} s")  # fmt: skip

    def tip_steps(self, dt: float, first: int, count: int) -> tuple[np.ndarray, np.ndarray]:
        """Tip displacement [m] and velocity [m/s] at integration steps first .. first+count-1."""
        u, v = np.empty(count), np.empty(count)
        sampled_steps(*self.tables, 0, self.sample_rate, dt, first, count, u, v)
        return u, v

    def tip_motion(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Tip displacement [m] and velocity [m/s] at times `t` [s] within [0, covered)."""
        t = np.asarray(t, dtype=float)
        flat = np.ascontiguousarray(t.ravel())
        if len(flat) and not (flat.min() >= 0.0 and flat.max() * self.sample_rate < self.samples - LOOKAHEAD):
            raise ValueError(f"times outside the measured drive's span [0, {self.covered:g}) s")
        u, v = np.empty_like(flat), np.empty_like(flat)
        _sampled_times(*self.tables, self.sample_rate, flat, u, v)
        return u.reshape(t.shape), v.reshape(t.shape)

    def peak_velocity(self) -> float:
        """Largest |velocity| of the record [m/s]."""
        return float(np.max(np.abs(self.velocity))) if self.samples else 0.0


class DriveStream:
    """The measured drive as it arrives, block by block: the same tables as `SampledDrive`, in a bounded window.

    `extend(samples)` appends velocities [m/s]; `tip_steps(dt, first, count)` evaluates steps
    the samples so far determine (`ready_steps`), with the numbers `SampledDrive.tip_steps`
    gives for the whole record. Samples no later step needs are dropped once the window holds
    more than `keep`.
    """

    def __init__(self, sample_rate: float, keep: int = 1 << 16) -> None:
        self.sample_rate = sample_rate
        self.keep = keep
        self.k0 = 0  # absolute index of the window's first sample
        self.y, self.m, self.x = np.zeros(0), np.zeros(0), np.zeros(0)
        self.count = 0  # samples received
        self._filled = 0  # slopes and displacements are known for samples < this

    def extend(self, samples: np.ndarray) -> None:
        """Append velocity samples [m/s]."""
        samples = np.asarray(samples, dtype=np.float64)
        more = np.zeros(len(samples))
        self.y = np.concatenate([self.y, samples])
        self.m, self.x = np.concatenate([self.m, more]), np.concatenate([self.x, more])
        self.count += len(samples)
        if self.count - 1 > self._filled:
            extend_tables(self.y, self.m, self.x, self.k0, self._filled, self.count - 1, 1.0 / self.sample_rate)
            self._filled = self.count - 1

    def ready_steps(self, dt: float) -> int:
        """Steps 0 .. ready-1 the samples so far determine."""
        return evaluable_steps(self.count, self.sample_rate, dt)

    def tip_steps(self, dt: float, first: int, count: int) -> tuple[np.ndarray, np.ndarray]:
        """Tip displacement [m] and velocity [m/s] at steps first .. first+count-1 (all below `ready_steps`)."""
        ready = self.ready_steps(dt)
        if first + count > ready:
            raise ValueError(f"steps up to {first + count - 1} asked for; the samples so far determine {ready}")
        u, v = np.empty(count), np.empty(count)
        sampled_steps(self.y, self.m, self.x, self.k0, self.sample_rate, dt, first, count, u, v)
        self._drop(int(math.floor(np.float64(first + count) * dt * self.sample_rate)) - 1)
        return u, v

    def _drop(self, oldest: int) -> None:
        """Forget samples before absolute index `oldest` once the window holds more than `keep`."""
        cut = oldest - self.k0
        if len(self.y) > self.keep and cut > 0:
            self.y, self.m, self.x = self.y[cut:].copy(), self.m[cut:].copy(), self.x[cut:].copy()
            self.k0 += cut


@dataclass(frozen=True)
class MeasuredDrive:
    """A scene's `horn.drive.measured`: the record's file and how to read it; `samples` once it has been read."""

    path: str  # the file (absolute), as io.records reads it
    sensitivity: float | None = None  # (m/s)/V for a record of volts (a WAV file); None: the file holds m/s
    samples: SampledDrive | None = field(default=None, compare=False, repr=False)

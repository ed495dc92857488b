"""The drive: the function generator's tone burst and the ultrasonic horn that turns it into tip motion.

The tone burst is u(t) = A sin(2 pi f t) for 0 <= t < cycles / f. Without the
`horn_resonance` effect the tip follows the burst exactly. With it, the tip is a resonator
of natural frequency f_r and quality factor Q driven by the burst,

    x'' + (w_r / Q) x' + w_r^2 x = w_r^2 g s(t),   s(t) = sin(w t) on 0 <= t < T_b,

starting at rest. The gain g is chosen so that the steady-state tip amplitude equals
the burst amplitude, so `amplitude` keeps its meaning; the resonance elongates the
burst (slow build-up, ringing after it ends) as the paper describes.

One closed form, compiled. The response is evaluated in closed form (no time stepping, so
any time is exact) by one set of numba functions: `drive_at(t, schedule)` at one time (the
general integrators call it at every stage), `drive_steps` for a run of integration steps
(the Verlet and batch kernels fill their tip buffers with it), and `Horn.tip_motion` /
`HornDrive.tip_motion` for arrays of times (the horn node's stream, the output grid). All of
them perform the same floating-point operations on the same numbers, so they agree bit for
bit: a chain fed the streamed samples and a kernel that evaluates the drive itself compute
the same run.

Compiled once for every method and effect set, and only once: every entry point (`drive_at`,
`drive_steps`, `drive_times`) goes through `drive_times` and its three phase loops, the only copies
of the closed form. A burst's phases (`_free`, `_resonant_burst`, `_sine_burst`) are inlined at
numba's IR level into their loop; the elementary functions `_sincos` and `_exp` are ordinary calls
(inlined into every site, they were deep-copied and typed again at each: a third more compile time
for the same run time, docs/methods.md).

A drive is a schedule of bursts (`Horn.schedule()`, `HornDrive.schedule()`): one row per
burst, [start, life, kind, amplitude, w, t_burst, decay, w_d, Re h, Im h, x_end, v_end]
(SI units; columns 2.. are `tip_coefficients`). The horn is linear, so the tip is the sum of
the rows' responses, added in order of start time. A burst contributes from its start until
`life` after it: the burst's length without resonance; with resonance, until the ring-down
envelope has fallen by 2^-80 (RINGDOWN_DECAYS decay times), after which its contribution
(below 1e-24 of the amplitude) is taken as exactly zero.

The tone burst's own sine (no resonance) is libm's, as `ToneBurst.displacement` computes it.
The resonant response uses this module's sin/cos and exp: fdlibm's polynomials (Sun
Microsystems' freely distributable libm, __kernel_sin, __kernel_cos, __ieee754_exp) behind a
Cody-Waite reduction, written without branches (selects, so a loop over them could vectorise). They are
within one unit in the last place of libm (the tests measure it); arguments beyond 2^20 pi/2
(1.6e6 rad: 3.6 s at 73 kHz) lose accuracy only as fast as the argument w t itself does.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic


@dataclass(frozen=True)
class ToneBurst:
    """u(t) = amplitude * sin(2 pi frequency t) for 0 <= t < cycles / frequency, else 0.

    The amplitude is the tip displacement [m] the burst asks of the horn.
    """

    frequency: float  # Hz
    cycles: int
    amplitude: float  # m

    @property
    def duration(self) -> float:
        """Length of the burst [s]."""
        return self.cycles / self.frequency

    @property
    def angular_frequency(self) -> float:
        """omega = 2 pi f [rad/s]."""
        return 2.0 * np.pi * self.frequency

    def displacement(self, t: np.ndarray) -> np.ndarray:
        """The burst at times `t` [s] -> [m]."""
        t = np.asarray(t, dtype=float)
        on = (t >= 0.0) & (t < self.duration)
        return np.where(on, self.amplitude * np.sin(self.angular_frequency * t), 0.0)

    def velocity(self, t: np.ndarray) -> np.ndarray:
        """Time derivative of `displacement` [m/s] (it jumps at the start of the burst)."""
        t = np.asarray(t, dtype=float)
        on = (t >= 0.0) & (t < self.duration)
        w = self.angular_frequency
        return np.where(on, self.amplitude * w * np.cos(w * t), 0.0)


#: Decay times a resonant burst rings for before its contribution is taken as zero: 80 ln 2 (envelope 2^-80).
RINGDOWN_DECAYS = 80.0 * math.log(2.0)
#: Columns of a schedule row (`Horn.schedule`): start [s] and life [s] of the burst, then `tip_coefficients`.
START, LIFE = 0, 1
SCHEDULE_COLUMNS = 12


@dataclass(frozen=True)
class Horn:
    """Tip motion of the horn for a tone burst."""

    burst: ToneBurst
    q_factor: float = math.inf  # inf: no resonance, the tip follows the burst
    resonance_frequency: float | None = None  # Hz; None: the burst frequency

    @property
    def resonant(self) -> bool:
        return math.isfinite(self.q_factor)

    def tip_motion(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Tip displacement [m] and velocity [m/s] at times `t` [s] (the compiled closed form, `drive_at`)."""
        return schedule_motion(self.schedule(), t)

    def schedule(self, start: float = 0.0) -> np.ndarray:
        """This horn's burst starting at `start` [s] as a one-row schedule (1 x SCHEDULE_COLUMNS)."""
        c = tip_coefficients(self)
        life = c[3] if not self.resonant else c[3] + RINGDOWN_DECAYS / c[4]
        return np.concatenate([[start, life], c])[None, :]

    def _constants(self) -> tuple[float, float, float, complex]:
        """(decay [1/s], w_d [rad/s], w [rad/s], h [m]): the resonator's rates and the steady-state phasor."""
        w = self.burst.angular_frequency
        wr = 2.0 * math.pi * (self.resonance_frequency or self.burst.frequency)
        zeta = 1.0 / (2.0 * self.q_factor)
        wd = wr * math.sqrt(1.0 - zeta * zeta)
        denominator = complex(wr * wr - w * w, 2.0 * zeta * wr * w)
        # Steady-state complex amplitude with the gain that makes |H| = amplitude.
        h = self.burst.amplitude * abs(denominator) / denominator
        return zeta * wr, wd, w, h


class HornDrive:
    """Tip motion for a schedule of bursts: the horn is linear, so responses to bursts add up.

    Bursts are keyed by trigger time [s]; a burst added for a trigger time the stream has
    already passed is the caller's business (the horn node reports it as late).
    """

    def __init__(self, q_factor: float = math.inf, resonance_frequency: float | None = None) -> None:
        self.q_factor = q_factor
        self.resonance_frequency = resonance_frequency
        self.bursts: list[tuple[float, Horn]] = []
        self._schedule: np.ndarray | None = None

    def add(self, trigger_time: float, burst: ToneBurst, repetition_period: float = 0.0, count: int = 1) -> None:
        """Schedule `count` bursts, the first at `trigger_time`, then every `repetition_period` seconds."""
        horn = Horn(burst, self.q_factor, self.resonance_frequency)
        for k in range(count):
            self.bursts.append((trigger_time + k * repetition_period, horn))
        self._schedule = None

    def schedule(self) -> np.ndarray:
        """The bursts as schedule rows (B x SCHEDULE_COLUMNS), in order of start time."""
        if self._schedule is None:
            rows = [horn.schedule(start) for start, horn in sorted(self.bursts, key=lambda b: b[0])]
            self._schedule = np.concatenate(rows) if rows else np.zeros((0, SCHEDULE_COLUMNS))
        return self._schedule

    def tip_motion(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Tip displacement [m] and velocity [m/s] at times `t` [s]."""
        return schedule_motion(self.schedule(), t)


def tip_coefficients(horn: Horn) -> np.ndarray:
    """The horn's closed form as numbers for `tip_at` (one burst starting at t = 0).

    [kind, amplitude, w, t_burst, decay, w_d, Re h, Im h, x_end, v_end]; kind 0 follows the
    burst, kind 1 is the resonator (x_end, v_end: its state at the end of the burst).
    """
    burst = horn.burst
    if not horn.resonant:
        return np.array([0.0, burst.amplitude, burst.angular_frequency, burst.duration, 0, 0, 0, 0, 0, 0])
    decay, wd, w, h = horn._constants()
    c = np.array([1.0, burst.amplitude, w, burst.duration, decay, wd, h.real, h.imag, 0.0, 0.0])
    # The state at the end of the burst, from the burst-side formula (the motion is continuous there).
    c[8], c[9] = tip_at(np.nextafter(burst.duration, 0.0), c)
    return c


def tip_at(t: float, c: np.ndarray) -> tuple[float, float]:
    """Horn tip (displacement [m], velocity [m/s]) at time t [s] of one burst starting at t = 0 (`tip_coefficients`):
    the drive of a one-burst schedule that never ends, at t (`tip_at_time`)."""
    return tip_at_time(np.concatenate([[0.0, np.inf], np.asarray(c, dtype=float)])[None, :], t)


def tip_at_time(schedule: np.ndarray, t: float) -> tuple[float, float]:
    """Tip (displacement [m], velocity [m/s]) of a schedule at one time t [s]: the numbers `drive_at` gives."""
    x, v = np.empty(1), np.empty(1)
    drive_times(np.ascontiguousarray(schedule, dtype=float), np.array([float(t)]), x, v)
    return float(x[0]), float(v[0])


def as_schedule(drive: Horn | HornDrive | np.ndarray) -> np.ndarray:
    """The schedule (B x SCHEDULE_COLUMNS) of a drive: a Horn's or a HornDrive's `schedule()`, or one already made."""
    schedule = drive.schedule() if isinstance(drive, (Horn, HornDrive)) else np.asarray(drive, dtype=float)
    if schedule.ndim != 2 or schedule.shape[1] != SCHEDULE_COLUMNS:
        raise ValueError(f"a drive schedule has {SCHEDULE_COLUMNS} columns per burst, not shape {schedule.shape}")
    return np.ascontiguousarray(schedule)


def schedule_motion(schedule: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Tip displacement [m] and velocity [m/s] of a schedule at times `t` [s] (any shape)."""
    t = np.asarray(t, dtype=float)
    flat = np.ascontiguousarray(t.ravel())
    x, v = np.empty_like(flat), np.empty_like(flat)
    _motion(np.ascontiguousarray(schedule, dtype=float), flat, x, v)
    return x.reshape(t.shape), v.reshape(t.shape)


# ----------------------------------------------------------------------------- elementary functions


@intrinsic
def _float_from_bits(typingctx, bits):  # noqa: ANN001, ANN202
    """The float64 whose IEEE bits are the int64 `bits` (a bit cast, as C's memcpy would do)."""
    sig = types.float64(types.int64)

    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        return builder.bitcast(args[0], ir.DoubleType())

    return sig, codegen


# fdlibm's constants (e_rem_pio2.c, k_sin.c, k_cos.c, e_exp.c).
_INV_PIO2 = 6.36619772367581382433e-01  # 2/pi
_PIO2_1 = 1.57079632673412561417e00  # first 33 bits of pi/2
_PIO2_2 = 6.07710050630396597660e-11  # second 33 bits
_PIO2_2T = 2.02226624879595063154e-21  # pi/2 - (_PIO2_1 + _PIO2_2)
_S1, _S2, _S3 = -1.66666666666666324348e-01, 8.33333333332248946124e-03, -1.98412698298579493134e-04
_S4, _S5, _S6 = 2.75573137070700676789e-06, -2.50507602534068634195e-08, 1.58969099521155010221e-10
_C1, _C2, _C3 = 4.16666666666666019037e-02, -1.38888888888741095749e-03, 2.48015872894767294178e-05
_C4, _C5, _C6 = -2.75573143513906633035e-07, 2.08757232129817482790e-09, -1.13596475577881948265e-11
_LN2_HI, _LN2_LO, _INV_LN2 = 6.93147180369123816490e-01, 1.90821492927058770002e-10, 1.44269504088896338700e00
_P1, _P2, _P3 = 1.66666666666666019037e-01, -2.77777777770155933842e-03, 6.61375632143793436117e-05
_P4, _P5 = -1.65339022054652515390e-06, 4.13813679705723846039e-08
#: Below this argument e^x is returned as 0 (e^-708 = 3e-308, the edge of the normal numbers).
_EXP_FLOOR = -708.0


@njit(cache=True, nogil=True, error_model="numpy")
def _sincos(x):  # noqa: ANN001, ANN202
    """(sin x, cos x): Cody-Waite reduction by pi/2 in three parts, fdlibm's kernels on [-pi/4, pi/4]."""
    fn = math.floor(x * _INV_PIO2 + 0.5)
    quadrant = np.int64(fn) & 3
    r = x - fn * _PIO2_1
    w = fn * _PIO2_2
    t = r
    r = t - w
    w = fn * _PIO2_2T - ((t - r) - w)
    y0 = r - w  # the reduced argument y0 + y1
    y1 = (r - y0) - w
    z = y0 * y0
    v = z * y0
    rs = _S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * _S6)))
    sin_y = y0 - ((z * (0.5 * y1 - v * rs) - y1) - v * _S1)
    zz = z * z
    rc = z * (_C1 + z * (_C2 + z * _C3)) + zz * zz * (_C4 + z * (_C5 + z * _C6))
    hz = 0.5 * z
    one_minus = 1.0 - hz
    cos_y = one_minus + (((1.0 - one_minus) - hz) + (z * rc - y0 * y1))
    odd = (quadrant & 1) != 0
    s = cos_y if odd else sin_y
    c = sin_y if odd else cos_y
    s = -s if (quadrant & 2) != 0 else s
    c = -c if ((quadrant + 1) & 2) != 0 else c
    return s, c


@njit(cache=True, nogil=True, error_model="numpy")
def _exp(x):  # noqa: ANN001, ANN202
    """e^x for x <= 0 (fdlibm's reduction by ln 2 and its rational approximation); 0 below _EXP_FLOOR."""
    xc = max(x, _EXP_FLOOR)
    kf = math.floor(xc * _INV_LN2 + 0.5)
    hi = xc - kf * _LN2_HI
    lo = kf * _LN2_LO
    r = hi - lo
    t = r * r
    c = r - t * (_P1 + t * (_P2 + t * (_P3 + t * (_P4 + t * _P5))))
    y = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi)
    scale = _float_from_bits((np.int64(kf) + 1023) << 52)  # 2^k
    return 0.0 if x < _EXP_FLOOR else y * scale


# ----------------------------------------------------------------------------- the closed form


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _sine_burst(tau, amplitude, w):  # noqa: ANN001, ANN202
    """The bare burst at tau after its start (libm's sine, as ToneBurst computes it)."""
    return amplitude * math.sin(w * tau), amplitude * w * math.cos(w * tau)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _free(tau, x0, v0, decay, wd):  # noqa: ANN001, ANN202
    """Damped free response at tau from the state (x0 [m], v0 [m/s]) at tau = 0."""
    envelope = _exp(-decay * tau)
    sd, cd = _sincos(wd * tau)
    b = (v0 + decay * x0) / wd
    x = envelope * (x0 * cd + b * sd)
    v = envelope * ((wd * b - decay * x0) * cd - (wd * x0 + decay * b) * sd)
    return x, v


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _resonant_burst(tau, w, decay, wd, hr, hi):  # noqa: ANN001, ANN202
    """The resonator during the burst: the steady phasor h e^{i w tau} plus the transient that starts it at rest."""
    s, co = _sincos(w * tau)
    x, v = _free(tau, -hi, -w * hr, decay, wd)
    return (hr * s + hi * co) + x, w * (hr * co - hi * s) + v


# One loop per phase of a burst (the bare burst; the resonator's burst and its ring-down), over every time
# handed in, each adding its phase's response where tau = t - start lies in that phase and nothing elsewhere
# (a select, not a branch). These three are the only copies of the closed form: every
# entry point (`drive_times`, `drive_steps`, `drive_at`) goes through them, so each method compiles them once.


@njit(cache=True, nogil=True, error_model="numpy")
def _add_sine_burst(times, start, tb, amplitude, w, x, v):  # noqa: ANN001, ANN202
    for i in range(times.shape[0]):
        tau = times[i] - start
        on = (tau >= 0.0) & (tau < tb)
        dx, dv = _sine_burst(tau, amplitude, w)
        x[i] += dx if on else 0.0
        v[i] += dv if on else 0.0


@njit(cache=True, nogil=True, error_model="numpy")
def _add_resonant_burst(times, start, tb, w, decay, wd, h_re, h_im, x, v):  # noqa: ANN001, ANN202
    for i in range(times.shape[0]):
        tau = times[i] - start
        on = (tau >= 0.0) & (tau < tb)
        dx, dv = _resonant_burst(tau, w, decay, wd, h_re, h_im)
        x[i] += dx if on else 0.0
        v[i] += dv if on else 0.0


@njit(cache=True, nogil=True, error_model="numpy")
def _add_ringdown(times, start, tb, life, x_end, v_end, decay, wd, x, v):  # noqa: ANN001, ANN202
    for i in range(times.shape[0]):
        tau = times[i] - start
        on = (tau >= tb) & (tau < life)
        dx, dv = _free(tau - tb, x_end, v_end, decay, wd)
        x[i] += dx if on else 0.0
        v[i] += dv if on else 0.0


@njit(cache=True, nogil=True, error_model="numpy")
def drive_times(schedule, times, x, v):  # noqa: ANN001, ANN201
    """x[s], v[s] = the tip (displacement [m], velocity [m/s]) of a schedule of bursts (`Horn.schedule`) at times[s]
    [s], burst by burst in schedule order. The times need not be sorted; a phase of a burst that holds none of
    them is skipped (the stage times of an integration step, a chunk of steps, nearly always lie in one phase)."""
    count = times.shape[0]
    t_min, t_max = np.inf, -np.inf
    for s in range(count):
        x[s] = 0.0
        v[s] = 0.0
        t_min = min(t_min, times[s])
        t_max = max(t_max, times[s])
    for b in range(schedule.shape[0]):
        start, life, kind, amplitude, w, tb = (schedule[b, START], schedule[b, LIFE], schedule[b, 2], schedule[b, 3],
                                               schedule[b, 4], schedule[b, 5])  # fmt: skip
        first, last = t_min - start, t_max - start  # (rounding is monotonic: every tau lies in [first, last])
        if last < 0.0 or first >= life:
            continue
        if kind == 0.0:
            _add_sine_burst(times, start, tb, amplitude, w, x, v)
            continue
        decay, wd = schedule[b, 6], schedule[b, 7]
        if first < tb and last >= 0.0:
            _add_resonant_burst(times, start, tb, w, decay, wd, schedule[b, 8], schedule[b, 9], x, v)
        if last >= tb:
            _add_ringdown(times, start, tb, life, schedule[b, 10], schedule[b, 11], decay, wd, x, v)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def drive_steps(schedule, dt, first, count, x, v):  # noqa: ANN001, ANN201
    """x[j], v[j] = `drive_times` at t = (first + j) dt for j < count: the tip at integration steps
    first .. first+count-1 (the Verlet and batch kernels fill their tip buffers with it)."""
    times = np.empty(count)
    for j in range(count):
        times[j] = np.float64(first + j) * dt
    drive_times(schedule, times, x, v)


@njit(cache=True, nogil=True, error_model="numpy")
def drive_at(t, schedule):  # noqa: ANN001, ANN201
    """Tip (displacement [m], velocity [m/s]) at one time t [s] of a schedule of bursts: `drive_times` at one time."""
    times, x, v = np.empty(1), np.empty(1), np.empty(1)
    times[0] = t
    drive_times(schedule, times, x, v)
    return x[0], v[0]


#: Times `schedule_motion` hands to `drive_times` at a time (the horn node's stream, the output grid).
MOTION_CHUNK = 512


@njit(cache=True, nogil=True, error_model="numpy")
def _motion(schedule, t, x, v):  # noqa: ANN001, ANN202
    for lo in range(0, t.shape[0], MOTION_CHUNK):
        hi = min(lo + MOTION_CHUNK, t.shape[0])
        drive_times(schedule, t[lo:hi], x[lo:hi], v[lo:hi])

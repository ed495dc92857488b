"""Sessions of the rig written by code that shares nothing with granchain: scipy's DOP853 on a numpy right-hand side.

The paper's Eqs. 2-4 (Yang et al., Phys. Rev. E 93, 063002, 2016) are written out here again
from the paper: Hertz coefficients 4 sqrt(R) theta_l / 3 (horn), sqrt(2R) theta_m / 3 (spheres),
4 sqrt(R) theta_r / 3 (wall); static approaches delta_0 = (F0 / k)^(2/3); damping lambda only
while a contact is closed. The horn is integrated as an ODE beside the chain (not granchain's
closed form): x'' + (w_r / Q) x' + w_r^2 x = w_r^2 g sin(w t) during the burst, free after it,
g chosen so the steady amplitude would be A. The CSV is what a vibrometer export holds: a
header, time [s], input (horn tip) [m/s], output (last sphere) [m/s], white noise on both.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

STEEL = (7833.0, 201.0e9, 0.30)  # density [kg/m^3], Young's modulus [Pa], Poisson ratio
ACRYLIC = (2.45e9, 0.35)


@dataclass(frozen=True)
class Rig:
    spheres: int = 6
    damping: float = 0.32  # N s/m
    precompression: float = 0.012  # N
    amplitude: float = 2.0e-6  # m, steady tip amplitude the burst asks for
    q_factor: float = 40.0
    frequency: float = 73.0e3  # Hz
    cycles: int = 20
    radius: float = 0.5e-3  # m
    wall_modulus: float = ACRYLIC[0]  # Pa
    wall_poisson: float = ACRYLIC[1]


def constants(rig: Rig) -> tuple[float, np.ndarray, np.ndarray]:
    """(mass [kg], k_j [N/m^1.5], delta_0j [m]) for the N+1 contacts, from Eqs. 2-4."""
    rho, e_s, nu_s = STEEL
    r = rig.radius
    theta_m = e_s / (1 - nu_s**2)
    theta_l = 1.0 / ((1 - nu_s**2) / e_s + (1 - nu_s**2) / e_s)
    theta_r = 1.0 / ((1 - rig.wall_poisson**2) / rig.wall_modulus + (1 - nu_s**2) / e_s)
    k = np.full(rig.spheres + 1, math.sqrt(2 * r) * theta_m / 3)
    k[0] = 4 * math.sqrt(r) * theta_l / 3
    k[-1] = 4 * math.sqrt(r) * theta_r / 3
    delta0 = (rig.precompression / k) ** (2.0 / 3.0)
    return 4.0 / 3.0 * math.pi * r**3 * rho, k, delta0


def integrate(rig: Rig, duration: float, rate: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(t, tip velocity, last-sphere velocity) at `rate` [Hz] from t = 0 for `duration` [s], without noise."""
    mass, k, d0 = constants(rig)
    n = rig.spheres
    w = 2 * math.pi * rig.frequency
    burst = rig.cycles / rig.frequency
    gain = rig.amplitude / rig.q_factor  # |w_r^2 - w^2 + i w w_r / Q| / w_r^2 at w_r = w is 1 / Q
    lam = rig.damping

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        xh, vh, u, v = y[0], y[1], y[2 : 2 + n], y[2 + n :]
        drive = w * w * gain * math.sin(w * t) if t < burst else 0.0
        left_u = np.concatenate(([xh], u))
        right_u = np.concatenate((u, [0.0]))
        left_v = np.concatenate(([vh], v))
        right_v = np.concatenate((v, [0.0]))
        delta = d0 + left_u - right_u
        closed = delta > 0
        f = np.where(closed, k * np.maximum(delta, 0.0) ** 1.5 + lam * (left_v - right_v), 0.0)
        dy = np.empty_like(y)
        dy[0] = vh
        dy[1] = drive - (w / rig.q_factor) * vh - w * w * xh
        dy[2 : 2 + n] = v
        dy[2 + n :] = (f[:-1] - f[1:]) / mass
        return dy

    t = np.arange(int(round(duration * rate)) + 1) / rate
    atol = np.concatenate(([1e-15, 1e-9], np.full(n, 1e-15), np.full(n, 1e-9)))
    sol = solve_ivp(rhs, (0.0, t[-1]), np.zeros(2 + 2 * n), method="DOP853", t_eval=t, rtol=1e-10, atol=atol)
    assert sol.success, sol.message
    return t, sol.y[1], sol.y[1 + n + n]


# ----------------------------------------------------------------------------- a vibrometer export's artefacts


@dataclass(frozen=True)
class Artefacts:
    """What a real vibrometer export adds to the rig's velocities (each channel: (input, output)).

    The decoder's band is a 2nd-order Butterworth low-pass at `lowpass` [Hz] (scipy.signal, causal, as an analog
    filter is), applied to signal and noise at a fine rate (>= 20 MHz, a whole multiple of the record's) before
    the samples are taken; `noise` [m/s] is the white noise's rms at the record's rate before that filter (the
    filtered samples' rms is lower; without a filter it is the samples' rms); `offset` [m/s] and `drift` [m/s per s,
    from the first sample] are added after
    it. `pretrigger` [s] of samples precede the burst (the rig at rest; the CSV's time starts at -pretrigger).
    """

    noise: float = 1e-3
    offset: tuple[float, float] = (0.0, 0.0)
    drift: tuple[float, float] = (0.0, 0.0)
    lowpass: float | None = None
    pretrigger: float = 0.0


def lab_channels(rig: Rig, duration: float, rate: float, art: Artefacts, seed: int = 0) -> tuple[np.ndarray, ...]:
    """(t [s], input [m/s], output [m/s]) of an export at `rate` with the artefacts `art` (see `Artefacts`)."""
    from scipy.signal import butter, lfilter

    fine = rate * max(1, math.ceil(20e6 / rate))
    k = int(round(fine / rate))
    _, tip, out = integrate(rig, duration, fine)
    pre = int(round(art.pretrigger * rate)) * k
    rng = np.random.default_rng(seed)
    channels = []
    for i, x in enumerate((tip, out)):
        x = np.concatenate((np.zeros(pre), x))
        if art.lowpass is None:
            x = x[::k] + art.noise * rng.standard_normal(len(x[::k]))
        else:  # the noise's density that of `noise` rms at the record's rate, before the filter
            b, a = butter(2, art.lowpass, fs=fine)
            x = lfilter(b, a, x + art.noise * math.sqrt(k) * rng.standard_normal(len(x)))[::k]
        tk = np.arange(len(x)) / rate
        channels.append(x + art.offset[i] + art.drift[i] * tk)
    t = np.arange(len(channels[0])) / rate - pre // k / rate
    return t, channels[0], channels[1]


def write_lab_session(path: Path, rig: Rig, art: Artefacts, duration: float = 300e-6, rate: float = 10.0e6,
                      seed: int = 0) -> Path:  # fmt: skip
    """A CSV export like `write_session`'s with the artefacts `art` of a real vibrometer (`lab_channels`)."""
    t, tip, out = lab_channels(rig, duration, rate, art, seed)
    with open(path, "w") as f:
        f.write("time [s],input [m/s],output [m/s]\n")
        for row in zip(t, tip, out, strict=True):
            f.write(f"{row[0]:.10e},{row[1]:.10e},{row[2]:.10e}\n")
    return path


def write_session(path: Path, rig: Rig, duration: float = 300e-6, rate: float = 10.0e6, noise: float = 1e-3,
                  seed: int = 0) -> Path:  # fmt: skip
    """A CSV export of the rig: header, time [s], input [m/s], output [m/s], `noise` m/s rms on both channels."""
    t, tip, out = integrate(rig, duration, rate)
    rng = np.random.default_rng(seed)
    tip = tip + noise * rng.standard_normal(len(t))
    out = out + noise * rng.standard_normal(len(t))
    with open(path, "w") as f:
        f.write("time [s],input [m/s],output [m/s]\n")
        for row in zip(t, tip, out, strict=True):
            f.write(f"{row[0]:.10e},{row[1]:.10e},{row[2]:.10e}\n")
    return path


def write_changed_session(path: Path, rig: Rig, changed: Rig, at: float, duration: float = 300e-6,
                          rate: float = 10.0e6, noise: float = 1e-3, seed: int = 0) -> Path:  # fmt: skip
    """A CSV export like `write_session` of a rig whose damping and precompression become `changed`'s at time `at`
    [s] (a mid-record change; the static approaches follow the new precompression at once). Written out again here,
    self-contained: DOP853 on Eqs. 2-4, the horn as an ODE, `noise` m/s rms on both channels."""
    mass, k, _ = constants(rig)
    n = rig.spheres
    w = 2 * math.pi * rig.frequency
    burst = rig.cycles / rig.frequency
    gain = rig.amplitude / rig.q_factor
    before = (rig.damping, (rig.precompression / k) ** (2.0 / 3.0))
    after = (changed.damping, (changed.precompression / k) ** (2.0 / 3.0))

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        lam, d0 = before if t < at else after
        xh, vh, u, v = y[0], y[1], y[2 : 2 + n], y[2 + n :]
        drive = w * w * gain * math.sin(w * t) if t < burst else 0.0
        delta = d0 + np.concatenate(([xh], u)) - np.concatenate((u, [0.0]))
        rel = np.concatenate(([vh], v)) - np.concatenate((v, [0.0]))
        f = np.where(delta > 0, k * np.maximum(delta, 0.0) ** 1.5 + lam * rel, 0.0)
        return np.concatenate(([vh, drive - (w / rig.q_factor) * vh - w * w * xh], v, (f[:-1] - f[1:]) / mass))

    t = np.arange(int(round(duration * rate)) + 1) / rate
    atol = np.concatenate(([1e-15, 1e-9], np.full(n, 1e-15), np.full(n, 1e-9)))
    y0 = np.zeros(2 + 2 * n)
    parts = []
    for lo, hi in ((0.0, at), (at, t[-1])):  # integrated across the change in two pieces (the step does not smear it)
        inside = t[(t >= lo) & ((t < hi) if hi < t[-1] else (t <= hi))]
        sol = solve_ivp(rhs, (lo, hi), y0, method="DOP853", t_eval=inside, rtol=1e-10, atol=atol, dense_output=True)
        assert sol.success, sol.message
        parts.append(sol.y)
        y0 = sol.sol(hi)
    y = np.concatenate(parts, axis=1)
    rng = np.random.default_rng(seed)
    tip = y[1] + noise * rng.standard_normal(len(t))
    out = y[1 + n + n] + noise * rng.standard_normal(len(t))
    with open(path, "w") as f:
        f.write("time [s],input [m/s],output [m/s]\n")
        for row in zip(t, tip, out, strict=True):
            f.write(f"{row[0]:.10e},{row[1]:.10e},{row[2]:.10e}\n")
    return path

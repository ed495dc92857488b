"""The drive chain: `function_generator.horn_gain` [m/V] fitted from the volts sent and the measured tip velocity."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ...base.errors import OptionError
from ...physics.scene import Scene
from .data import noise_floor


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
    from ...physics.drive import Horn, ToneBurst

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

"""The function generator: a tone burst, as the rig's Agilent 33120A produces it."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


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

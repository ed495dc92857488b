"""The virtual laser vibrometer: one channel's instrument chain, applied block by block.

Order of the opt-in instrument effects, as in the real instrument: the analogue velocity
decoder's bandwidth (2nd-order Butterworth low-pass), the digitiser's sampling (every m-th
sample of the chain's output stream), the noise floor (white, Gaussian, rms given), the
digitiser's quantisation (2 * range / 2^bits steps, clipped to the range). With no effect
the channel passes the chain's samples through unchanged.
"""

from __future__ import annotations

import numpy as np
from scipy.signal import butter, sosfilt, sosfilt_zi

from ..physics.scene import VibrometerSettings


class VibrometerChannel:
    """Streams one channel's samples through the instrument effects; state carries across blocks."""

    def __init__(self, input_rate: float, settings: VibrometerSettings, channel: int = 0) -> None:
        self.input_rate = input_rate
        self.settings = settings
        self.decimation = 1 if settings.sample_rate is None else int(round(input_rate / settings.sample_rate))
        self.sample_rate = input_rate / self.decimation
        self._sos = None
        if settings.bandwidth is not None:
            self._sos = butter(2, settings.bandwidth, btype="low", fs=input_rate, output="sos")
            self._zi = sosfilt_zi(self._sos) * 0.0
        self._rng = np.random.default_rng([settings.seed, channel]) if settings.noise_floor is not None else None
        self._consumed = 0  # input samples seen so far (decimation phase)

    def process(self, samples: np.ndarray) -> tuple[int, np.ndarray]:
        """Measured samples [m/s] for the next block of true velocities [m/s].

        Returns (offset, measured): the first measured sample is input sample `offset` of this block.
        """
        x = np.asarray(samples, dtype=float)
        if self._sos is not None:
            x, self._zi = sosfilt(self._sos, x, zi=self._zi)
        first = (-self._consumed) % self.decimation
        self._consumed += len(samples)
        if self.decimation > 1:
            x = x[first :: self.decimation]
        s = self.settings
        if self._rng is not None:
            x = x + self._rng.normal(0.0, s.noise_floor, size=len(x))
        if s.bits is not None:
            step = 2.0 * s.range / 2**s.bits
            x = np.clip(np.round(x / step) * step, -s.range, s.range - step)
        return first, x

"""One-screen summary of a run: peak velocities, lowest spectral line, impulse period."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .nesterenko import long_wave_speed, solitary_wave_speed
from .spectrum import amplitude_spectrum, impulse_period, locking_order, spectral_lines

if TYPE_CHECKING:
    from ..physics.scene import Scene


@dataclass(frozen=True)
class Summary:
    spheres: int
    simulated_time: float  # s
    peak_horn_velocity: float  # m/s
    peak_first_velocity: float  # m/s
    peak_output_velocity: float  # m/s
    lowest_line: float  # Hz
    locking_order: int | None
    impulse_period: float  # s
    soliton_speed: float  # m/s, Eq. 8 at the first sphere's peak velocity
    drive_frequency: float  # Hz

    def lines(self) -> list[str]:
        k = f"f/{self.locking_order}" if self.locking_order else "not locked to f/k"
        return [
            f"spheres                     {self.spheres}",
            f"simulated time              {self.simulated_time * 1e6:.1f} us",
            f"peak velocity, horn tip     {self.peak_horn_velocity:.4f} m/s",
            f"peak velocity, sphere 1     {self.peak_first_velocity:.4f} m/s",
            f"peak velocity, sphere {self.spheres:<5} {self.peak_output_velocity:.4f} m/s (output)",
            f"lowest spectral line        {self.lowest_line / 1e3:.2f} kHz ({k})",
            f"impulse-train period        {self.impulse_period * 1e6:.2f} us",
            f"Eq. 8 soliton speed         {self.soliton_speed:.0f} m/s at the sphere-1 peak",
        ]


def summarize(t: np.ndarray, v: np.ndarray, horn_v: np.ndarray, scene: Scene) -> Summary:
    """Summary of velocities `v` (T x N) sampled at times `t` for `scene`."""
    rate = 1.0 / (t[1] - t[0]) if len(t) > 1 else scene.output_rate
    output = v[:, -1]
    lines = spectral_lines(amplitude_spectrum(output, rate)) if len(t) > 1 else None
    lowest = lines.lowest if lines is not None else float("nan")
    m = scene.sphere_material
    c = long_wave_speed(m.youngs_modulus, m.density, m.poisson_ratio)
    peak_first = float(np.max(v[:, 0])) if len(t) else 0.0
    return Summary(
        spheres=scene.spheres,
        simulated_time=float(t[-1]) if len(t) else 0.0,
        peak_horn_velocity=float(np.max(np.abs(horn_v))) if len(t) else 0.0,
        peak_first_velocity=peak_first,
        peak_output_velocity=float(np.max(output)) if len(t) else 0.0,
        lowest_line=lowest,
        locking_order=locking_order(lowest, scene.drive.frequency),
        impulse_period=impulse_period(output, rate),
        soliton_speed=solitary_wave_speed(peak_first, c) if peak_first > 0 else float("nan"),
        drive_frequency=scene.drive.frequency,
    )

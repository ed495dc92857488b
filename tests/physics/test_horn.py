"""The horn's closed-form resonance against an independent ODE solution."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from granchain_ros.physics.drive import Horn, ToneBurst


@pytest.mark.parametrize("q, f_r", [(40.0, 73e3), (5.0, 70e3), (0.8, 73e3)])
def test_resonant_tip_motion_matches_ode(q, f_r):
    burst = ToneBurst(73e3, 20, 1e-6)
    horn = Horn(burst, q, f_r)
    wr, w = 2 * np.pi * f_r, burst.angular_frequency
    gain = burst.amplitude * abs(complex(wr**2 - w**2, wr * w / q)) / wr**2

    def rhs(t, y):
        drive = np.sin(w * t) if t < burst.duration else 0.0
        return [y[1], wr**2 * gain * drive - wr / q * y[1] - wr**2 * y[0]]

    t = np.linspace(0, 600e-6, 3001)
    ode = solve_ivp(rhs, (0, t[-1]), [0.0, 0.0], t_eval=t, rtol=1e-11, atol=1e-18, max_step=1e-7, method="DOP853")
    x, v = horn.tip_motion(t)
    assert np.abs(x - ode.y[0]).max() < 1e-5 * np.abs(ode.y[0]).max()
    assert np.abs(v - ode.y[1]).max() < 1e-5 * np.abs(ode.y[1]).max()


def test_steady_state_amplitude_is_the_burst_amplitude():
    burst = ToneBurst(73e3, 2000, 1e-6)
    x, _ = Horn(burst, 40.0).tip_motion(np.linspace(2.0e-3, 2.1e-3, 20001))
    assert np.abs(x).max() == pytest.approx(1e-6, rel=1e-4)


def test_resonance_elongates_the_burst():
    burst = ToneBurst(73e3, 20, 1e-6)
    t = np.linspace(0, 600e-6, 60001)
    x, _ = Horn(burst, 40.0).tip_motion(t)
    after = t > burst.duration + 50e-6
    assert np.abs(x[after]).max() > 0.3e-6  # still ringing 50 us after the burst ends
    assert np.abs(burst.displacement(t[after])).max() == 0.0


def test_without_resonance_the_tip_follows_the_burst():
    burst = ToneBurst(73e3, 3, 2e-6)
    t = np.linspace(0, 60e-6, 601)
    x, v = Horn(burst).tip_motion(t)
    np.testing.assert_array_equal(x, np.where(t < 3 / 73e3, 2e-6 * np.sin(2 * np.pi * 73e3 * t), 0.0))
    assert v[0] == pytest.approx(2e-6 * 2 * np.pi * 73e3)


@pytest.mark.parametrize("q, f_r", [(40.0, 73e3), (5.0, 70e3), (0.8, 73e3), (float("inf"), 73e3)])
def test_the_numpy_and_numba_closed_forms_agree(q, f_r):
    """`Horn.tip_motion` (blocks of times, the horn's schedule with its ring-down cut off) and `tip_at` (one time,
    the burst's coefficients alone, no cut-off) give the same tip."""
    from granchain_ros.physics.drive import tip_at, tip_coefficients

    def at(times, c):
        return np.array([tip_at(t, c) for t in times]).T

    burst = ToneBurst(73e3, 20, 1e-6)
    horn = Horn(burst, q, f_r)
    rng = np.random.default_rng(3)
    t = np.sort(
        np.concatenate([rng.uniform(-1e-5, 600e-6, 20000), [0.0, burst.duration, np.nextafter(burst.duration, 0)]])
    )
    x, v = horn.tip_motion(t)
    xn, vn = at(t, tip_coefficients(horn))
    assert np.abs(x - xn).max() <= 1e-12 * burst.amplitude
    assert np.abs(v - vn).max() <= 1e-12 * burst.amplitude * burst.angular_frequency

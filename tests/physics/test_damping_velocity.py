"""solver.damping_velocity: the velocity Verlet's damping and holder forces take, against an independent numpy Verlet.

The independent stepper below shares nothing with granchain: the contact constants are Eqs. 2-4 written out again
(tests/independent_rig.py), the scheme is the textbook kick-drift-kick form with the damping at either
v_n + dt/2 a_n (the half-step velocity, the paper's) or v_n + dt a_n (the predicted velocity, granchain's default).
"""

from __future__ import annotations

import numpy as np
import pytest

from granchain_ros.cli import main
from granchain_ros.physics import load_scene, simulate
from granchain_ros.physics.batch import simulate_batch
from granchain_ros.physics.methods.verlet import ChainStepper
from granchain_ros.physics.solver import Solver
from tests.independent_rig import Rig, constants

STEPS = 400
DT = 1.0e-9


def numpy_verlet(u, v, tip_u, tip_v, predict_share: float) -> tuple[np.ndarray, np.ndarray]:  # noqa: ANN001
    """Velocity Verlet of the paper's 6-sphere chain (Hertz, damping while closed, precompression, wall), the tip
    at tip_u[s], tip_v[s] for s = 0..S; the damping takes v + predict_share * dt * a. Returns u, v (S+1 x N)."""
    mass, k, d0 = constants(Rig(spheres=6))
    lam = 0.32

    def accel(x: np.ndarray, w: np.ndarray, hu: float, hv: float) -> np.ndarray:
        left_u, right_u = np.concatenate(([hu], x)), np.concatenate((x, [0.0]))
        left_v, right_v = np.concatenate(([hv], w)), np.concatenate((w, [0.0]))
        d = d0 + left_u - right_u
        f = k * np.clip(d, 0.0, None) ** 1.5 + lam * (left_v - right_v) * (d > 0)
        return (f[:-1] - f[1:]) / mass

    us, vs = [u.copy()], [v.copy()]
    a = accel(u, v, tip_u[0], tip_v[0])
    for s in range(1, len(tip_u)):
        u = u + DT * v + 0.5 * DT * DT * a
        a_new = accel(u, v + predict_share * DT * a, tip_u[s], tip_v[s])
        v = v + 0.5 * DT * (a + a_new)
        a = a_new
        us.append(u.copy())
        vs.append(v.copy())
    return np.array(us), np.array(vs)


def granchain_steps(half_step: bool, v0: np.ndarray, tip_u: np.ndarray, tip_v: np.ndarray) -> np.ndarray:
    scene = load_scene("paper-6", {"output.every": 1})
    solver = Solver("verlet", dt=DT, damping_velocity="half_step" if half_step else "predicted")
    stepper = ChainStepper(scene, initial_velocity=v0, solver=solver)
    first = stepper.start(tip_u[0], tip_v[0])
    block = stepper.advance(tip_u[1:], tip_v[1:])
    return np.concatenate((first.v, block.v))


@pytest.fixture(scope="module")
def kicked() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Spheres moving at ~1 m/s into a tip that oscillates at 73 kHz: every contact's damping works."""
    t = DT * np.arange(STEPS + 1)
    w = 2 * np.pi * 73e3
    tip_u, tip_v = 2e-6 * np.sin(w * t), 2e-6 * w * np.cos(w * t)
    v0 = np.array([0.9, -0.7, 0.5, -0.3, 0.8, -0.6])
    return v0, tip_u, tip_v


@pytest.mark.parametrize("half_step, share", [(True, 0.5), (False, 1.0)])
def test_verlet_damping_velocity_matches_an_independent_numpy_verlet(kicked, half_step, share):
    v0, tip_u, tip_v = kicked
    ours = granchain_steps(half_step, v0, tip_u, tip_v)
    _, theirs = numpy_verlet(np.zeros(6), v0, tip_u, tip_v, share)
    _, other = numpy_verlet(np.zeros(6), v0, tip_u, tip_v, 1.5 - share)  # the other choice
    scale = np.max(np.abs(theirs))
    # Same scheme: agreement to rounding (the constants are computed in two codes: ~1e-15 relative each).
    assert np.max(np.abs(ours - theirs)) < 1e-11 * scale
    # The other scheme differs by far more than that over 400 steps (the test can fail).
    assert np.max(np.abs(ours - other)) > 1e-7 * scale


def test_half_step_by_hand_over_one_step():
    """One sphere between the horn and the wall, at rest with a = 0 except for the damping: after one step the
    damping saw v0 + dt/2 a0 with half_step. By hand: a0 from the damping of both contacts at v0."""
    v0, tip_u, tip_v = np.full(6, 0.5), np.zeros(2), np.zeros(2)
    ours = granchain_steps(True, v0, tip_u, tip_v)
    mass, k, d0 = constants(Rig(spheres=6))
    lam = 0.32
    # At t = 0 the static forces balance (equal precompression in every contact); all spheres move at v0, so only
    # the first contact (tip at rest) and the wall contact damp: a0 = (-lam v0) / m on sphere 1, -lam v0 / m on 6.
    a0 = np.zeros(6)
    a0[0], a0[-1] = -lam * 0.5 / mass, -lam * 0.5 / mass
    # After the drift u1 = dt v0 + dt^2/2 a0 the elastic forces change by 1.5 k d0^0.5 x (approach change).
    u1 = DT * v0 + 0.5 * DT * DT * a0
    vh = v0 + 0.5 * DT * a0
    left_u, right_u = np.concatenate(([0.0], u1)), np.concatenate((u1, [0.0]))
    left_v, right_v = np.concatenate(([0.0], vh)), np.concatenate((vh, [0.0]))
    d = d0 + left_u - right_u
    f = k * d**1.5 + lam * (left_v - right_v)
    a1 = (f[:-1] - f[1:]) / mass
    assert ours[1] == pytest.approx(v0 + 0.5 * DT * (a0 + a1), rel=1e-13, abs=1e-15)


def test_damping_velocity_reaches_simulate_and_the_batch_and_is_checked(capsys):
    scene = load_scene("paper-3", {"duration": 50e-6, "solver.damping_velocity": "half_step"})
    assert scene.default_solver.half_step and "damping_velocity: half_step" in scene.to_yaml()
    r = simulate(scene)
    (b,) = simulate_batch([scene])
    assert np.array_equal(r.output, b.output)  # the batch kernel takes the same steps
    plain = simulate(load_scene("paper-3", {"duration": 50e-6}))
    assert not np.array_equal(r.output, plain.output)
    assert main(["simulate", "paper-3", "--set", "solver.damping_velocity=midpoint"]) == 2
    assert "solver.damping_velocity" in capsys.readouterr().err
    assert main(["simulate", "paper-3", "--set", "solver={method: rk4, damping_velocity: half_step}"]) == 2
    assert "applies to verlet" in capsys.readouterr().err

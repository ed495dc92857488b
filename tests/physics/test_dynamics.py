"""The integrator against physics: rest, energy conservation and balance, Nesterenko's soliton, effects."""

import numpy as np
import pytest

from granchain_ros.analysis.energy import energy_balance, mechanical_energy
from granchain_ros.analysis.nesterenko import (
    long_wave_speed,
    profile_half_width,
    solitary_wave_speed,
    solitary_wave_width,
)
from granchain_ros.physics import Block, ChainStepper, chain_constants, iter_blocks, load_scene, simulate
from granchain_ros.physics.methods.verlet import verlet_kernel
from granchain_ros.physics.model import EffectSet

UNDAMPED = {"effects": ["precompression"], "damping": None, "horn.q_factor": None}


def test_precompressed_chain_with_still_horn_stays_at_rest():
    scene = load_scene("paper-6", {"horn.drive.amplitude": 0.0, "duration": 100e-6})
    r = simulate(scene)
    delta0 = chain_constants(scene).static_overlap[1]
    assert r.t[-1] == pytest.approx(100e-6)
    # Static forces balance to rounding: the chain moves by far less than its static overlap.
    assert np.abs(r.u).max() < 1e-9 * delta0
    assert np.abs(r.v).max() < 1e-12
    assert np.allclose(r.force, 0.012, rtol=1e-9)


def test_energy_is_conserved_after_the_drive_with_second_order_error():
    errors = []
    dts = (4e-9, 2e-9, 1e-9)
    for dt in dts:
        scene = load_scene(
            "paper-6",
            {
                **UNDAMPED,
                "horn.drive.amplitude": 0.5e-6,
                "solver.dt": dt,
                "output.every": round(8e-9 / dt),
                "duration": 400e-6,
            },
        )
        r = simulate(scene)
        energy = mechanical_energy(r.u, r.v, r.horn_u, chain_constants(scene))
        after = energy[r.t > scene.drive.duration + 1e-6]
        errors.append((after.max() - after.min()) / after.mean())
    order = np.polyfit(np.log(dts), np.log(errors), 1)[0]
    assert errors[-1] < 1e-6
    assert order == pytest.approx(2.0, abs=0.3), (errors, order)


def test_with_damping_horn_work_equals_energy_change_plus_dissipation():
    scene = load_scene("paper-6", {"output.every": 1, "duration": 300e-6})
    r = simulate(scene)
    b = energy_balance(r.t, r.u, r.v, r.horn_u, r.horn_v, chain_constants(scene))
    assert b.dissipated[-1] > 0.5 * b.work[-1]  # damping matters in this run
    assert abs(b.residual[-1]) < 1e-3 * b.work[-1]
    assert np.abs(b.residual).max() < 1e-3 * b.work[-1]


def test_soliton_speed_and_width_follow_nesterenko():
    n = 150
    scene = load_scene(
        "paper-6",
        {
            "chain.spheres": n,
            "effects": [],
            "damping": None,
            "precompression": None,
            "horn.q_factor": None,
            "horn.drive.amplitude": 0.0,
            "duration": 200e-6,
            "output.every": 5,
        },
    )
    push = np.zeros(n)
    push[0] = 0.5
    b = Block.concatenate(list(iter_blocks(scene, stepper=ChainStepper(scene, initial_velocity=push))), n)
    step = b.t[1] - b.t[0]

    def peak_time(i):
        k = int(np.argmax(b.v[:, i]))
        y0, y1, y2 = b.v[k - 1 : k + 2, i]
        return b.t[k] + 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2) * step

    first, last = 40, 110
    diameter = 2 * scene.radius
    speed = (last - first) * diameter / (peak_time(last) - peak_time(first))
    peak = b.v[:, first : last + 1].max(axis=0)
    assert peak.std() < 1e-4 * peak.mean()  # a steady solitary wave, not a dispersing pulse
    m = scene.sphere_material
    c = long_wave_speed(m.youngs_modulus, m.density, m.poisson_ratio)
    ratio = speed / solitary_wave_speed(peak.mean(), c)
    assert ratio == pytest.approx(0.992, abs=0.02 * 0.992)

    # Width: the time profile at one sphere, mapped to space by the speed, against Eq. 7's
    # half width (the discrete wave is about 13% narrower than the long-wave cos^4) ...
    x = b.v[:, 75]
    half = x.max() / 2
    above = np.flatnonzero(x >= half)
    t_left = b.t[above[0] - 1] + (half - x[above[0] - 1]) / (x[above[0]] - x[above[0] - 1]) * step
    t_right = b.t[above[-1]] + (x[above[-1]] - half) / (x[above[-1]] - x[above[-1] + 1]) * step
    fwhm = (t_right - t_left) * speed
    assert fwhm == pytest.approx(profile_half_width(diameter), rel=0.15)
    # ... and its equivalent width (area over peak), which for Eq. 7's cos^4 over the
    # Eq. 9 length L_s is 3/8 L_s.
    k = int(np.argmax(x))
    lo, hi = k, k
    while x[lo - 1] > 1e-3 * x[k]:
        lo -= 1
    while x[hi + 1] > 1e-3 * x[k]:
        hi += 1
    equivalent = x[lo : hi + 1].sum() * step * speed / x[k]
    assert equivalent == pytest.approx(3 / 8 * solitary_wave_width(diameter), rel=0.15)


def test_scene_without_contact_damping_matches_damping_zero_exactly():
    base = {"horn.drive.amplitude": 1.0e-6, "duration": 100e-6}
    without = load_scene("paper-6", {**base, "effects": ["precompression", "horn_resonance"], "damping": None})
    zero = load_scene("paper-6", {**base, "damping": 0.0})
    a, b = simulate(without), simulate(zero)
    assert np.abs(a.v).max() > 0.1
    np.testing.assert_array_equal(a.v, b.v)
    np.testing.assert_array_equal(a.u, b.u)
    # Two different compiled kernels did it: the effect set picks the code.
    assert verlet_kernel(EffectSet(False, True).code) is not verlet_kernel(EffectSet(True, True).code)


def test_output_blocks_do_not_depend_on_block_length():
    scene = load_scene("paper-3", {"duration": 50e-6})
    whole = Block.concatenate(list(iter_blocks(scene, block_steps=50_000)), 3)
    pieces = Block.concatenate(list(iter_blocks(scene, block_steps=777)), 3)
    np.testing.assert_array_equal(whole.t, pieces.t)
    np.testing.assert_array_equal(whole.v, pieces.v)
    assert len(whole.t) == scene.time_grid().samples


# ----------------------------------------------------------------------------- the drive, evaluated inside


@pytest.mark.parametrize("q_factor", [40.0, 0.8, float("inf")])
def test_the_tip_is_one_closed_form_bit_for_bit(q_factor):
    """drive_steps (the kernels' chunks), drive_at (the general integrators, one time at a time) and
    Horn/HornDrive.tip_motion (the horn node's stream, the output grid) give the same bits, for one burst and for a
    schedule of bursts, across the ends of the bursts and their ring-downs."""
    from numba import njit

    from granchain_ros.physics.drive import Horn, HornDrive, ToneBurst, drive_at, drive_steps

    @njit
    def by_steps(schedule, dt, first, count):
        x, v = np.empty(count), np.empty(count)
        drive_steps(schedule, dt, first, count, x, v)
        return x, v

    @njit
    def one_at_a_time(schedule, t):
        x, v = np.empty_like(t), np.empty_like(t)
        for i in range(t.shape[0]):
            x[i], v[i] = drive_at(t[i], schedule)
        return x, v

    burst = ToneBurst(73e3, 20, 1e-6)
    single = Horn(burst, q_factor)
    schedule = HornDrive(q_factor)
    schedule.add(3e-6, burst, 150e-6, 3)
    schedule.add(100e-6, ToneBurst(50e3, 4, 0.5e-6))
    for drive in (single, schedule):
        dt, first, count = 1e-9, 1234, 700_000
        t = dt * np.arange(first, first + count, dtype=np.float64)  # as the horn node's blocks make the times
        x, v = by_steps(drive.schedule(), dt, first, count)
        xs, vs = drive.tip_motion(t)
        xa, va = one_at_a_time(drive.schedule(), t)
        for a, b in ((x, xs), (v, vs), (x, xa), (v, va)):
            np.testing.assert_array_equal(a, b)
        assert np.abs(x).max() > 0.5e-6
    # One burst at t = 0 in a schedule is the horn's own closed form.
    alone = HornDrive(q_factor)
    alone.add(0.0, burst)
    t = np.linspace(-1e-6, 700e-6, 100_001)
    for a, b in zip(alone.tip_motion(t), single.tip_motion(t), strict=True):
        np.testing.assert_array_equal(a, b)


def test_the_schedule_adds_the_bursts_and_a_ring_down_ends():
    """A schedule is the sum of its bursts, each shifted to its start (to rounding); a resonant burst's contribution
    is exactly zero once its ring-down envelope has fallen by 2^-80, and it is below 1e-24 of the amplitude there."""
    from granchain_ros.physics.drive import LIFE, Horn, HornDrive, ToneBurst

    burst = ToneBurst(73e3, 20, 1e-6)
    drive = HornDrive(40.0)
    drive.add(0.0, burst)
    drive.add(120e-6, burst)
    t = np.linspace(0.0, 800e-6, 80_001)
    x, _ = drive.tip_motion(t)
    x0, _ = Horn(burst, 40.0).tip_motion(t)
    x1, _ = Horn(burst, 40.0).tip_motion(t - 120e-6)
    np.testing.assert_allclose(x, x0 + x1, rtol=0, atol=1e-15 * burst.amplitude)
    life = Horn(burst, 40.0).schedule()[0, LIFE]
    just_before, after = Horn(burst, 40.0).tip_motion(np.array([np.nextafter(life, 0.0), life]))[0]
    assert 0.0 < abs(just_before) < 1e-24 * burst.amplitude and after == 0.0


def test_the_own_sine_cosine_and_exponential_are_within_an_ulp_of_libm():
    """The resonant closed form's sin/cos (Cody-Waite reduction, fdlibm kernels) and exp (fdlibm), against libm."""
    import math

    from numba import njit

    from granchain_ros.physics.drive import _exp, _sincos

    @njit
    def evaluate(x, y):
        s, c, e = np.empty_like(x), np.empty_like(x), np.empty_like(y)
        for i in range(x.shape[0]):
            s[i], c[i] = _sincos(x[i])
            e[i] = _exp(y[i])
        return s, c, e

    rng = np.random.default_rng(11)
    x = np.concatenate([rng.uniform(-4, 4, 100_000), rng.uniform(0, 1e4, 100_000), rng.uniform(1e5, 1.6e6, 100_000)])
    y = -np.concatenate([rng.uniform(0, 1, 100_000), rng.uniform(0, 700, 200_000)])
    s, c, e = evaluate(x, y)
    ulp = np.spacing(1.0)
    assert np.abs(s - np.sin(x)).max() <= ulp and np.abs(c - np.cos(x)).max() <= ulp
    exact = np.array([math.exp(v) for v in y])
    assert (np.abs(e - exact) <= 2 * np.spacing(exact)).all()
    assert evaluate(np.zeros(1), np.array([-710.0]))[2][0] == 0.0  # below e^-708: 0


def test_the_stepper_advanced_from_a_drive_equals_it_fed_the_streamed_samples():
    """ChainStepper.advance_drive (the closed form inside the kernel) against the array API fed the horn node's
    blocks (tip_motion_block + feed_tip_block) of a HornDrive with several bursts: the same numbers, bit for bit,
    whatever the blocks."""
    from granchain_ros.physics.drive import HornDrive
    from granchain_ros.physics.simulate import feed_tip_block, tip_motion_block

    scene = load_scene("paper-3", {"duration": 120e-6})
    drive = HornDrive(scene.q_factor)
    drive.add(0.0, scene.drive, 60e-6, 2)
    streamed, described = ChainStepper(scene), ChainStepper(scene)
    blocks, index = [], 0
    while not (streamed.started and streamed.step >= streamed.grid.steps):
        first, u, v = tip_motion_block(drive.tip_motion, streamed.grid.dt, index, 7919)
        blocks.append(feed_tip_block(streamed, first, u, v))
        index += 1
    pieces = []
    while not (described.started and described.step >= described.grid.steps):
        pieces.append(described.advance_drive(drive, min(5000, described.grid.steps - described.step)))
    a, b = Block.concatenate(blocks, 3), Block.concatenate(pieces, 3)
    for field in ("t", "u", "v", "force", "horn_u", "horn_v"):
        np.testing.assert_array_equal(getattr(a, field), getattr(b, field))
    assert np.abs(a.v).max() > 0.1


def test_simulate_writes_the_run_in_place_and_equals_the_streamed_blocks():
    """simulate's Verlet run (whole-run arrays, the kernel writing each block into them) equals iter_blocks (each
    block its own arrays), bit for bit."""
    scene = load_scene("paper-6", {"duration": 150e-6})
    r = simulate(scene)
    b = Block.concatenate(list(iter_blocks(scene, block_steps=40_000)), 6)
    for field in ("t", "u", "v", "force", "horn_u", "horn_v"):
        np.testing.assert_array_equal(getattr(r, field), getattr(b, field))

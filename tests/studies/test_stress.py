"""Hard cases stay numerically stable, for every integrator, or are refused before they start.

Fast cases run in `make test`; the long ones are marked `hard` and run in `make test-hard`
(they print what they measured).
"""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from granchain_ros.base.errors import SceneError, SimulationError
from granchain_ros.cli import main
from granchain_ros.physics import Block, ChainStepper, Solver, chain_constants, iter_blocks, load_scene, simulate
from granchain_ros.physics.stability import step_limit
from granchain_ros.studies import stress
from granchain_ros.studies.stress import ALL_METHODS, FAST_METHODS, balance_error


def run(scene, method, setting):
    return simulate(scene, Solver.at(method, setting, scene.output_interval))


@pytest.mark.parametrize("method, setting", ALL_METHODS)
def test_sonic_vacuum_at_3_um_drive(method, setting):
    f = stress.sonic_vacuum(method, setting)
    assert f["finite"]
    assert f["open_fraction"] > 0.3  # contacts really do open (47% of contact-samples with Verlet)
    assert 1.0 < f["peak_velocity"] < 5.0  # the tip moves at 1.38 m/s; a hit can double it, no more
    assert f["balance_error"] < 5e-3


@pytest.mark.parametrize("method, setting", FAST_METHODS)
def test_clatter_after_the_burst(method, setting):
    f = stress.clatter(method, setting)
    assert f["finite"] and f["contact_changes"] > 1500
    assert f["energy_spread"] < (1e-5 if method == "verlet" else 1e-3)  # the undamped chain keeps its energy


@pytest.mark.parametrize("modulus", [0.5e9, 2.45e9, 70e9, 400e9])
@pytest.mark.parametrize("method, setting", FAST_METHODS)
def test_wall_stiffness_contrast(method, setting, modulus):
    f = stress.wall_stiffness(method, setting, modulus)
    assert f["finite"] and f["balance_error"] < 5e-3


@pytest.mark.parametrize("spheres", [1, 2])
@pytest.mark.parametrize("method, setting", FAST_METHODS)
def test_one_and_two_spheres(method, setting, spheres):
    f = stress.few_spheres(method, setting, spheres)
    assert f["finite"] and f["spheres"] == spheres and f["balance_error"] < 5e-3


def test_huge_precompression_is_static_and_flagged():
    scene = load_scene("paper-6", {"precompression": 500.0, "horn.drive.amplitude": 0.0, "duration": 20e-6})
    r = simulate(scene)
    assert np.abs(r.u).max() < 1e-9 * chain_constants(scene).static_overlap.min()
    assert any("yield" in w or "radius" in w for w in r.warnings)


@pytest.mark.parametrize("frequency", [1e3, 2e6])
@pytest.mark.parametrize("method, setting", FAST_METHODS)
def test_drive_frequencies_from_1_khz_to_2_mhz(method, setting, frequency):
    f = stress.drive_frequency(method, setting, frequency)
    assert f["finite"] and f["peak_velocity"] > 0


def test_step_near_the_limit_warns_and_beyond_it_is_refused(capsys):
    scene = load_scene("paper-6")
    limit = step_limit(scene, Solver("verlet", 1e-9)).dt_limit
    assert 1e-7 < limit < 1e-5  # sub-microsecond contact periods at the expected overlap
    # A scene whose output interval admits a step near the limit:
    near = load_scene("paper-6", {"solver.dt": 0.6 * limit, "output.every": 1, "duration": 50 * limit})
    assert any("near" in w for w in simulate(near).warnings)
    with pytest.raises(SceneError, match="solver.dt") as refused:
        simulate(load_scene("paper-6", {"solver.dt": 1.1 * limit, "output.every": 1, "duration": 50 * limit}))
    assert f"{limit:.3g}" in str(refused.value)
    assert main(["simulate", "paper-6", "--set", f"solver.dt={1.1 * limit!r}", "--set", "output.every=1"]) == 2
    assert "stability limit" in capsys.readouterr().err


def test_overlaps_beyond_hertz_are_flagged(capsys):
    scene = load_scene("paper-6", {"horn.drive.amplitude": 40e-6, "duration": 40e-6})
    r = simulate(scene)
    assert r.warnings and any("Hertz" in w for w in r.warnings)
    assert main(["simulate", "paper-6", "--set", "horn.drive.amplitude=40e-6", "--set", "duration=40e-6"]) == 0
    assert "warning:" in capsys.readouterr().err


def test_nan_arising_in_a_run_names_step_time_and_sphere_and_keeps_the_output():
    scene = load_scene("paper-6", {"duration": 100e-6, "output.every": 1})
    push = np.zeros(6)
    push[2] = 1e300  # overflows to inf within a step, then inf - inf = nan
    stepper = ChainStepper(scene, initial_velocity=push)
    with pytest.raises(SimulationError, match=r"step 1 \(t = 1e-09 s\), first at sphere") as failure:
        list(iter_blocks(scene, stepper=stepper))
    assert failure.value.partial is not None and len(failure.value.partial) == 0

    # Later in a run: everything before the failing step is kept.
    short = load_scene("paper-6", {"duration": 10e-6, "output.every": 1})
    stepper = ChainStepper(short)
    blocks = list(iter_blocks(short, stepper=stepper))
    kept = len(Block.concatenate(blocks, 6))
    stepper.v[4] = np.nan
    with pytest.raises(SimulationError, match=r"step 10001 \(t = 1.0001e-05 s\), first at sphere 5") as failure:
        stepper.advance(np.zeros(100), np.zeros(100))
    assert kept == 10001 and len(failure.value.partial) == 0


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    spheres=st.integers(1, 12),
    amplitude=st.floats(0.05e-6, 2.5e-6),
    frequency=st.floats(30e3, 150e3),
    precompression=st.one_of(st.none(), st.floats(1e-3, 1.0)),
    damping=st.one_of(st.none(), st.floats(0.0, 1.0)),
    wall=st.sampled_from(["acrylic", "ptfe", "chrome_steel", "tungsten_carbide"]),
)
def test_random_valid_scenes(spheres, amplitude, frequency, precompression, damping, wall):
    effects = ["horn_resonance"]
    overrides = {"chain.spheres": spheres, "horn.drive.amplitude": amplitude, "horn.drive.frequency": frequency,
                 "wall.material": wall, "duration": 40e-6, "output.every": 1,
                 "precompression": precompression, "damping": damping}  # fmt: skip
    if precompression is not None:
        effects.append("precompression")
    if damping is not None:
        effects.append("contact_damping")
    scene = load_scene("paper-6", {**overrides, "effects": effects})
    verlet = simulate(scene)
    assert np.isfinite(verlet.v).all()
    assert balance_error(scene, verlet) < 1e-2
    adaptive = run(scene, "dopri5", 1e-9)
    scale = np.linalg.norm(adaptive.v)
    # Verlet at 1 ns is first order through contact changes: agreement to its measured error level.
    assert np.linalg.norm(verlet.v - adaptive.v) <= 2e-2 * scale


# ----------------------------------------------------------------------------- make test-hard


@pytest.mark.hard
def test_long_chain_of_10000_spheres_without_nan_or_memory_growth():
    f = stress.long_chain()
    print(f"\n10000 spheres, {f['steps']} steps: peak RSS grew {f['rss_growth_mib']:.1f} MiB after the first blocks")
    assert f["finite"] and f["rss_growth_mib"] < 50


@pytest.mark.hard
@pytest.mark.parametrize("method, setting", FAST_METHODS)
def test_energy_over_ten_million_steps_without_damping(method, setting):
    f = stress.long_energy(method, setting)
    print(f"\n{method}: 10 ms undamped: energy spread {f['energy_spread']:.2e}, drift {f['drift']:.2e} "
          f"({f['drift_per_second']:.2e} per second)")  # fmt: skip
    assert f["finite"]
    if method == "verlet":
        assert f["energy_spread"] < 1e-5 and abs(f["drift"]) < 1e-6  # bounded, no secular drift
    else:
        assert abs(f["drift"]) < 1e-3


@pytest.mark.parametrize("method", ["rk4", "dopri5", "dop853", "scipy_dop853"])
def test_nan_in_a_general_integrator_names_time_and_sphere(method, monkeypatch):
    """A non-finite state from the other integrators: the message names time and sphere; the output before it stays."""
    from granchain_ros.physics.methods.base import GeneralIntegration

    real = GeneralIntegration.finish_block

    def poisoned(self, first, y):
        y = y.copy()
        y[np.arange(first, first + len(y)) >= 40, 3] = np.nan  # sphere 4 goes bad at sample 40
        return real(self, first, y)

    monkeypatch.setattr(GeneralIntegration, "finish_block", poisoned)
    scene = load_scene("paper-3", {"chain.spheres": 6, "duration": 2e-6})
    solver = Solver.at(method, 1e-9 if method == "rk4" else 1e-8, scene.output_interval)
    with pytest.raises(SimulationError, match=r"sample 40 \(t = 4e-07 s\), first at sphere 4") as failure:
        simulate(scene, solver)
    assert len(failure.value.partial.t) == 40
    kept = simulate(scene, solver, keep_partial=True)
    assert kept.error and len(kept.t) == 40 and np.isfinite(kept.v).all()


SCIPY_METHODS = [m for m in ALL_METHODS if m[0].startswith("scipy_")]


@pytest.mark.parametrize("method, setting", SCIPY_METHODS)
def test_the_scipy_peers_pass_the_other_cases_too(method, setting):
    """The cases above for scipy's integrators (one test per method: about 5 s each)."""
    figures = {
        "wall 0.5 GPa": stress.wall_stiffness(method, setting, 0.5e9),
        "wall 400 GPa": stress.wall_stiffness(method, setting, 400e9),
        "one sphere": stress.few_spheres(method, setting, 1),
        "two spheres": stress.few_spheres(method, setting, 2),
        "drive 2 MHz": stress.drive_frequency(method, setting, 2e6),
        "drive 1 kHz": stress.drive_frequency(method, setting, 1e3),
        "clatter": stress.clatter(method, setting),
    }
    for case, f in figures.items():
        print(f"\n{method} {case}: {f}")
        assert f["finite"], case
        if "balance_error" in f:
            assert f["balance_error"] < 5e-3, case
    assert figures["clatter"]["contact_changes"] > 1500 and figures["clatter"]["energy_spread"] < 1e-3


# ----------------------------------------------------------------------------- the contact effects (issue 17)
#: verlet and rk4 in `make test`; the adaptive pairs compile a kernel per effect set and run long: `make test-hard`.
EFFECT_METHODS = [m if m[0] in ("verlet", "rk4") else pytest.param(*m, marks=pytest.mark.hard) for m in FAST_METHODS]


@pytest.mark.parametrize("method, setting", EFFECT_METHODS)
def test_plastic_yield_at_the_horn_face_under_a_3_um_drive(method, setting):
    f = stress.horn_yield(method, setting)
    assert f["finite"]
    assert f["horn_residual_overlap"] > 0.0  # the horn face has yielded: a permanent dent
    assert f["plastic_share"] > 0.01
    assert f["balance_error"] < 5e-3


@pytest.mark.parametrize("method, setting", EFFECT_METHODS)
def test_holder_drag_stops_the_chain_within_a_period(method, setting):
    f = stress.holder_stop(method, setting)
    assert f["finite"] and f["balance_error"] < 5e-3
    assert f["stopped_ratio"] < 0.02  # e^-5 of the speed a period after the burst, and less with the contacts'


@pytest.mark.parametrize("method, setting", EFFECT_METHODS)
def test_holder_friction_with_a_1_khz_drive(method, setting):
    f = stress.holder_friction_slow(method, setting)
    assert f["finite"] and f["peak_velocity"] > 0
    assert f["holder_share"] > 0.01

"""Every integrator: its convergence order on a smooth case, its agreement with the reference, its effects."""

import numpy as np
import pytest

from granchain_ros.analysis.accuracy import STATED_ERRORS, choose_solver, physics_key, reference_solution
from granchain_ros.cli import main
from granchain_ros.physics import Solver, chain_constants, load_scene, simulate
from granchain_ros.physics.contact import overlaps


def run(scene, method, setting):
    return simulate(scene, Solver.at(method, setting, scene.output_interval))


def rel_l2(run, reference):
    return np.linalg.norm(run.output - reference.output) / np.linalg.norm(reference.output)


@pytest.fixture(scope="module")
def smooth():
    """Precompressed chain, tiny drive: no contact ever opens, so the right-hand side is smooth."""
    scene = load_scene(
        "paper-6",
        {
            "horn.drive.amplitude": 5e-9,
            "horn.drive.cycles": 3,
            "duration": 60e-6,
            "output.every": 80,
            "solver.dt": 1e-9,
        },
    )
    reference = reference_solution(scene, use_cache=False)
    assert overlaps(reference.u, reference.horn_u, chain_constants(scene)).min() > 0.5 * 2.984e-8
    return scene, reference


@pytest.mark.parametrize(
    "method, settings, design",
    [
        ("verlet", (20e-9, 10e-9, 5e-9), 2.0),
        ("rk4", (80e-9, 40e-9, 20e-9), 4.0),
        ("dopri5", (1e-6, 1e-7, 1e-8, 1e-9, 1e-10), 5.0),
        ("dop853", (1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11), 8.0),
    ],
)
def test_convergence_order_on_a_smooth_case(smooth, method, settings, design):
    """Order = -slope of log(error) against log(steps), for granchain's own integrators. (scipy's peers
    report no step count, and their error-against-evaluations slopes on a 60 us run are dominated by
    start-up; they are held to the reference by the next test instead.)"""
    scene, reference = smooth
    errors, work = [], []
    for setting in settings:
        result = run(scene, method, setting)
        errors.append(rel_l2(result, reference))
        work.append(result.steps)
    order = -np.polyfit(np.log(work), np.log(errors), 1)[0]
    assert order == pytest.approx(design, abs=0.3), (errors, work)


@pytest.fixture(scope="module")
def paper6_window():
    scene = load_scene("paper-6", {"duration": 150e-6})
    return scene, reference_solution(scene)


@pytest.mark.parametrize("method, setting", list(STATED_ERRORS))
def test_every_method_agrees_with_the_reference_within_its_stated_error(paper6_window, method, setting):
    scene, reference = paper6_window
    error = rel_l2(run(scene, method, setting), reference)
    assert error < STATED_ERRORS[(method, setting)]


def test_reference_agrees_with_an_independent_code(paper6_window):
    # The reference is scipy's DOP853; granchain's own dopri5 at a tighter tolerance must agree.
    scene, reference = paper6_window
    assert rel_l2(run(scene, "dopri5", 1e-12), reference) < 1e-7


def test_dop853_at_rtol_1e_13_agrees_with_the_reference_to_its_floor(paper6_window):
    """granchain's compiled DOP853 against scipy's (the reference) at the same rtol 1e-13: 3.3e-10 relative L2 on
    paper-6's first 150 us. That is the reference's own floor, not dop853's: dop853 agrees with granchain's dopri5 at
    1e-13 to 1.1e-10 and with itself at 1e-14 to 4e-11 (scipy's DOP853 steps across contact changes)."""
    scene, reference = paper6_window
    tight = run(scene, "dop853", 1e-13)
    assert rel_l2(tight, reference) < 1e-9
    assert rel_l2(tight, run(scene, "dop853", 1e-14)) < 2e-10
    assert rel_l2(tight, run(scene, "dopri5", 1e-13)) < 5e-10


def test_dop853_tableau_holds_its_order_conditions_and_matches_a_second_transcription():
    """The 8(5,3) tableau: its rows sum to the nodes, its weights satisfy the quadrature conditions up to order 8,
    the error weights annihilate constants, and the numbers equal scipy's transcription of Hairer's dop853.f."""
    from scipy.integrate._ivp import dop853_coefficients as scipy_tableau

    from granchain_ros.physics import tableaus as t

    np.testing.assert_allclose(t.DOP853_A.sum(axis=1), t.DOP853_C, rtol=0, atol=1e-14)
    for q in range(1, 9):  # sum b_i c_i^(q-1) = 1/q
        assert np.dot(t.DOP853_B, t.DOP853_C[:12] ** (q - 1)) == pytest.approx(1.0 / q, abs=1e-14)
    assert t.DOP853_E5.sum() == pytest.approx(0.0, abs=1e-14) and t.DOP853_E3.sum() == pytest.approx(0.0, abs=1e-14)
    for ours, theirs in ((t.DOP853_C, scipy_tableau.C), (t.DOP853_A, scipy_tableau.A), (t.DOP853_B, scipy_tableau.B),
                         (t.DOP853_E3, scipy_tableau.E3), (t.DOP853_E5, scipy_tableau.E5),
                         (t.DOP853_D, scipy_tableau.D)):  # fmt: skip
        np.testing.assert_array_equal(ours, theirs)


def test_dop853_dense_output_is_of_order_7():
    """The dense output between the steps: on a smooth case whose steps are far longer than the output interval,
    the error at the samples inside the steps falls as steps^-8 (local order 7 + 1), like the steps' own error."""
    scene = load_scene("paper-6", {"horn.drive.amplitude": 5e-9, "horn.drive.cycles": 3, "duration": 60e-6,
                                   "output.every": 10, "solver.dt": 1e-9})  # fmt: skip
    reference = reference_solution(scene, use_cache=False)
    errors, work = [], []
    for rtol in (1e-6, 1e-8, 1e-10):
        result = run(scene, "dop853", rtol)
        assert len(result.t) / result.steps > 50  # most samples lie inside steps: the dense output writes them
        errors.append(rel_l2(result, reference))
        work.append(result.steps)
    assert -np.polyfit(np.log(work), np.log(errors), 1)[0] > 7.0, (errors, work)


def test_the_numpy_right_hand_side_of_the_benchmark_is_the_same_physics():
    """bench.numpy_rhs (the right-hand side a user would write in numpy) against the compiled one, at states with
    open and closed contacts, during the burst and in the ring-down, with and without the effects."""
    from granchain_ros.physics.methods.base import GeneralIntegration
    from granchain_ros.physics.model import scipy_rhs
    from granchain_ros.studies.benchmarks.accuracy import numpy_rhs

    rng = np.random.default_rng(7)
    for overrides in ({}, {"effects": [], "damping": None, "precompression": None, "horn.q_factor": None}):
        scene = load_scene("paper-6", overrides)
        general = GeneralIntegration(scene, scene.default_solver, scene.time_grid())
        compiled, user = scipy_rhs(general.schedule, general.chain, general.effects), numpy_rhs(scene)
        for t in (1e-6, 100e-6, 273e-6, 400e-6):
            y = np.concatenate([rng.normal(0, 3e-7, 6), rng.normal(0, 0.3, 6)])
            a, b = compiled(t, y), user(t, y)
            assert np.abs(a - b).max() <= 1e-11 * np.abs(a).max(), (t, overrides)
            assert np.abs(a[6:]).max() > 0  # forces act


@pytest.mark.parametrize("method", ["rk4", "dopri5", "dop853"])
def test_effect_sets_hold_for_every_integrator(method):
    base = {"duration": 40e-6, "solver.method": method}
    without = load_scene("paper-3", {**base, "effects": ["precompression", "horn_resonance"], "damping": None})
    zero = load_scene("paper-3", {**base, "damping": 0.0})
    np.testing.assert_array_equal(simulate(without).v, simulate(zero).v)


def test_accuracy_target_picks_a_solver_that_meets_it():
    scene = load_scene("paper-3", {"solver": {"accuracy": 1e-3}})  # the whole solver section: no method
    choice = choose_solver(scene, scene.default_solver.accuracy, window=60e-6)
    assert choice.method in ("verlet", "rk4", "dopri5") and choice.calibration_error <= 0.5e-3
    assert "picked" in choice.describe()
    window = load_scene("paper-3", {"duration": 60e-6})
    assert rel_l2(simulate(window, choice.solver), reference_solution(window)) <= 1e-3


def test_solver_keys_are_checked(capsys):
    assert main(["simulate", "paper-3", "--set", "solver.rtol=1e-6"]) == 2
    assert "solver.rtol" in capsys.readouterr().err
    assert main(["simulate", "paper-3", "--set", "solver.method=dopri5", "--set", "solver.accuracy=1e-3"]) == 2
    assert "solver.accuracy" in capsys.readouterr().err


@pytest.mark.parametrize("method, setting", [("rk4", 1e-9), ("dopri5", 1e-8), ("dop853", 1e-8), ("scipy_dop853", 1e-8)])
def test_a_run_cut_into_many_pieces_equals_one_piece(method, setting, monkeypatch):
    """The driver loop advances a run a piece at a time; the pieces must not change a single number."""
    import importlib

    driver = importlib.import_module("granchain_ros.physics.simulate")  # the module (the package exports the function)

    scene = load_scene("paper-3", {"duration": 30e-6})
    whole = run(scene, method, setting)
    monkeypatch.setattr(driver, "PIECE_SECONDS", 1e-9)  # pieces of 16 samples
    pieces = run(scene, method, setting)
    for field in ("t", "u", "v", "force", "horn_u", "horn_v"):
        np.testing.assert_array_equal(getattr(pieces, field), getattr(whole, field))
    assert pieces.steps == whole.steps


def test_simulate_refuses_an_unresolved_auto():
    from granchain_ros.base.errors import SceneError

    scene = load_scene("paper-3", {"solver": {"accuracy": 1e-3}})
    with pytest.raises(SceneError, match="solver.method = 'auto'"):
        simulate(scene)


def test_every_method_of_the_solver_list_is_in_the_registry():
    from granchain_ros.physics.methods import METHODS
    from granchain_ros.physics.methods.base import Integration
    from granchain_ros.physics.solver import METHODS as NAMES

    assert tuple(METHODS) == NAMES
    assert all(issubclass(m.integration, Integration) for m in METHODS.values())


def test_the_reference_cache_is_written_atomically_and_cleans_up_after_a_killed_writer(tmp_path, monkeypatch):
    monkeypatch.setenv("GRANCHAIN_CACHE", str(tmp_path))
    scene = load_scene("paper-3", {"duration": 1e-5})
    fresh = reference_solution(scene, use_cache=False)
    name = f"reference-{physics_key(scene)}.npz"
    # A writer killed mid-write: its temporary (a PID no process has) holds half a file.
    dead = 2**22 + 12345
    half = tmp_path / f".{name}.{dead}.0123abcd.tmp.npz"
    half.write_bytes(b"PK\x03\x04 half a file")
    cached = reference_solution(scene)
    assert sorted(p.name for p in tmp_path.iterdir()) == [name]  # the half file is gone, no lock file left
    np.testing.assert_array_equal(reference_solution(scene).output, cached.output)  # read back from the cache
    np.testing.assert_array_equal(cached.output, fresh.output)

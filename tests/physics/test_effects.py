"""The contact effects beyond the paper (issue 17): nontensile_damping, holder_friction, plasticity.

Each against theory: a force that never pulls, the closed-form decay of a sphere under the
holder's drag and friction, Thornton's coefficient of restitution, and the energy balance with
the plastic and friction losses. Every integrator runs the effects it compiles in.
"""

from __future__ import annotations

import dataclasses
import math
import subprocess
import sys

import numpy as np
import pytest

from granchain_ros.analysis.energy import energy_balance
from granchain_ros.physics import ChainStepper
from granchain_ros.physics.contact import chain_constants
from granchain_ros.physics.methods import METHODS, base, verlet
from granchain_ros.physics.model import EffectSet, contact_force
from granchain_ros.physics.scene import load_scene
from granchain_ros.physics.simulate import simulate
from granchain_ros.physics.solver import Solver
from granchain_ros.physics.stability import step_limit

GENERAL = ("rk4", "dopri5", "dop853", "scipy_dop853")
#: Every kernel flag on: the effect set all the tests here run with, so that each method compiles one kernel for them
#: (an adaptive kernel takes minutes to compile on a loaded 2-core machine). A case that needs an effect out gives
#: it a value too small to measure (NEGLIGIBLE).
ALL_SET = ["contact_damping", "precompression", "nontensile_damping", "plasticity", "holder_friction"]
#: No damping, a static force of 1 nN (overlap 0.5 pm against a yield overlap of 1 um) and a drag of 1 nN s/m (it
#: takes a 1e-9 share of a sphere's speed in 4 us).
NEGLIGIBLE = {"damping": 0.0, "precompression": 1e-9, "holder.drag": 1e-9}


def _run(scene, method, initial_velocity, rtol=1e-9):  # noqa: ANN001, ANN202
    """The whole run of `scene` by `method` from u = 0 and the given sphere velocities [m/s]: (t, u, v, force)."""
    if method == "verlet":
        s = ChainStepper(scene, initial_velocity=initial_velocity)
        first = s.start(0.0, 0.0)
        steps = s.grid.steps
        rest = s.advance(np.zeros(steps), np.zeros(steps))  # the scenes here have a still horn (amplitude 0)
        return (np.concatenate([first.t, rest.t]), np.concatenate([first.u, rest.u]),
                np.concatenate([first.v, rest.v]), np.concatenate([first.force, rest.force]))  # fmt: skip
    solver = Solver(method, dt=scene.default_solver.dt, rtol=rtol)
    grid = scene.time_grid(solver)
    run = METHODS[method].integration(scene, solver, grid, initial_velocity=initial_velocity)
    block = run.advance(grid.samples)
    return block.t, block.u, block.v, block.force


# ----------------------------------------------------------------------------- nontensile_damping


def test_the_nontensile_contact_force_is_never_negative():
    """A closed contact opening fast: Hertz + damping pulls (k d^1.5 + lambda dv < 0); with nontensile_damping 0."""
    plastic = np.zeros((6, 1))
    k, lam, d, dv = 1.0e10, 0.32, 1.0e-9, -1.0  # N/m^1.5, N s/m, m, m/s: k d^1.5 = 3.2e-4 N < 0.32 N
    pulling = contact_force(EffectSet(contact_damping=True).code, d, dv, k, 0.0, lam, plastic, 0, False)
    assert pulling == pytest.approx(k * d**1.5 + lam * dv)
    assert pulling < 0.0
    effects = EffectSet(contact_damping=True, nontensile_damping=True)
    assert contact_force(effects.code, d, dv, k, 0.0, lam, plastic, 0, False) == 0.0
    closing = contact_force(effects.code, d, 0.1, k, 0.0, lam, plastic, 0, False)
    assert closing == pytest.approx(k * d**1.5 + lam * 0.1)


def test_simulate_paper_6_with_nontensile_damping_has_no_negative_contact_force(tmp_path):
    """The command of issue 17 (shortened to 120 us): no negative contact force with the effect, some without."""
    forces = {}
    for name, effects in (("with", "[contact_damping, precompression, horn_resonance, nontensile_damping]"),
                          ("without", "[contact_damping, precompression, horn_resonance]")):  # fmt: skip
        out = tmp_path / f"{name}.npz"
        done = subprocess.run(
            [sys.executable, "-m", "granchain_ros.cli", "simulate", "paper-6", "--set", f"effects={effects}",
             "--set", "duration=120e-6", "--out", str(out)],
            capture_output=True, text=True, timeout=600,
        )  # fmt: skip
        assert done.returncode == 0, done.stderr
        forces[name] = np.load(out)["force"]
    assert forces["with"].min() == 0.0  # contacts open: the force is 0 there, never below
    assert forces["without"].min() < -1e-3  # N: the damping term pulls as contacts open
    assert forces["with"].max() > 0.1


@pytest.mark.parametrize("method", ("verlet", *GENERAL))
def test_every_integrator_keeps_the_driven_chain_nontensile(method):
    """paper-3 driven (60 us) with all the effects (nontensile_damping, plasticity, a holder drag): no method lets a
    contact pull, and each agrees with verlet at dt = 1 ns on the last sphere's velocity."""
    scene = load_scene("paper-3", {"effects": ALL_SET, "holder.drag": 0.01, "horn.q_factor": None, "duration": 60e-6})
    if method == "verlet":
        r = simulate(scene)
    else:
        r = simulate(scene, Solver(method, dt=1e-9, rtol=1e-7))
    assert r.error is None
    assert r.force.min() >= 0.0
    reference = simulate(scene)
    scale = np.abs(reference.v).max()
    assert scale > 0.05
    # scipy's steppers cannot be made to end a step at a plastic contact's loading/unloading turn (the history is
    # moved to the turn after the step): first order there, 3.2e-3 measured against the compiled methods' < 2e-3.
    assert np.abs(r.v - reference.v).max() < (5e-3 if method.startswith("scipy") else 2e-3) * scale


# ----------------------------------------------------------------------------- holder_friction


def _without_contact_forces(monkeypatch):  # noqa: ANN001, ANN202
    """Contacts that carry no force (k = 0, no static overlap, no damping, no yield): the holder's force alone."""
    real = chain_constants

    def free(scene):  # noqa: ANN001, ANN202
        c = real(scene)
        zero = np.zeros_like(c.stiffness)
        return dataclasses.replace(c, stiffness=zero, static_overlap=zero, damping=0.0, yield_overlap=None)

    monkeypatch.setattr(verlet, "chain_constants", free)
    monkeypatch.setattr(base, "chain_constants", free)


@pytest.mark.parametrize("method", ("verlet", *GENERAL))
def test_holder_drag_and_friction_decay_as_their_closed_form(method, monkeypatch):
    """One sphere, no contact force, v0 = 0.1 m/s under m dv/dt = -c v - F_c tanh(v / v_r): with v >> v_r the
    tanh is 1 (to e^-300) and v(t) = (v0 + F_c/c) exp(-c t / m) - F_c/c (integrated by hand)."""
    _without_contact_forces(monkeypatch)
    drag, friction, v0 = 0.16, 0.008, 0.1  # N s/m, N, m/s: F_c / c = 0.05 m/s
    scene = load_scene("paper-3", {"chain.spheres": 1, "horn.drive.amplitude": 0.0, "effects": ALL_SET,
                                   "damping": 0.0, "horn.q_factor": None, "holder.drag": drag,
                                   "holder.friction": friction, "duration": 20e-6})  # fmt: skip
    m = chain_constants(scene).mass
    t, _, v, _ = _run(scene, method, np.array([v0]))
    exact = (v0 + friction / drag) * np.exp(-drag * t / m) - friction / drag
    assert exact[-1] > 100 * scene.slip_velocity  # still sliding fast: the closed form holds
    assert exact[-1] < 0.25 * v0  # and the holder has taken most of it
    tolerance = 1e-8 if method in ("verlet", "rk4") else 1e-6
    np.testing.assert_allclose(v[:, 0], exact, rtol=0, atol=tolerance * v0)


def test_verlet_under_holder_drag_is_stable_up_to_the_step_limit(monkeypatch):
    """Velocity Verlet with the drag on the predicted velocity v_n + dt a_n: on pure drag its amplification is 1 for
    dt gamma < 1 and grows past it (the 3 x 3 matrix of (u, v, a) has an eigenvalue 1.013 at dt gamma = 1.01); the
    step limit of physics/stability.py, dt < 2 / (w_max + 2 gamma), is 1 / gamma there (w_max ~ 0, a still horn)."""
    _without_contact_forces(monkeypatch)
    dt = 1e-9
    for rate_dt, stable in ((0.95, True), (1.1, False)):
        scene = load_scene("paper-3", {"chain.spheres": 1, "horn.drive.amplitude": 0.0, "effects": ALL_SET,
                                       **NEGLIGIBLE, "horn.q_factor": None, "duration": 300 * dt,
                                       "output.every": 1})  # fmt: skip
        m = chain_constants(scene).mass
        scene = scene.replaced({"holder.drag": rate_dt * m / dt})
        limit = step_limit(scene, Solver("verlet", dt)).dt_limit
        assert limit == pytest.approx(dt / rate_dt, rel=1e-3)
        _, _, v, _ = _run(scene, "verlet", np.array([1.0]))
        if stable:
            assert np.abs(v).max() <= 1.0 and abs(v[-1, 0]) < 1e-6
        else:
            assert abs(v[-1, 0]) > 1e3


def test_energy_balance_with_plastic_and_friction_dissipation_within_1e_3():
    """paper-6's 2 um burst from the first cycle (past yield) with plasticity and the holder: the horn's work equals
    the change of mechanical energy plus the damping, plastic and holder losses to 1e-3 of the work, and both new losses
    matter."""
    scene = load_scene("paper-6", {"effects": ALL_SET, "horn.q_factor": None, "holder.drag": 0.02,
                                   "holder.friction": 1e-3, "output.every": 1, "duration": 100e-6})  # fmt: skip
    r = simulate(scene)
    b = energy_balance(r.t, r.u, r.v, r.horn_u, r.horn_v, chain_constants(scene))
    work = b.work[-1]
    assert b.plastic[-1] > 0.01 * work
    assert b.holder[-1] > 0.01 * work
    assert b.dissipated[-1] > 0.1 * work
    assert np.abs(b.residual).max() < 1e-3 * work


# ----------------------------------------------------------------------------- plasticity


#: One chrome-steel sphere between a still horn and a chrome-steel wall, plasticity the only effect that matters.
SPHERE_ON_STEEL_WALL = {"chain.spheres": 1, "wall.material": "chrome_steel", "effects": ALL_SET, **NEGLIGIBLE,
                        "horn.q_factor": None, "horn.drive.amplitude": 0.0}  # fmt: skip


def thornton_restitution(ratio: float) -> float:
    """Thornton's coefficient of restitution for V_i > V_y, ratio = V_y / V_i (C. Thornton, J. Appl. Mech. 64,
    383-386 (1997), his closed form of e for elastic-perfectly plastic spheres):
    e = sqrt(6 sqrt(3) / 5) sqrt(1 - ratio^2 / 6) [ratio / (ratio + 2 sqrt(6/5 - ratio^2 / 5))]^(1/4)."""
    return (math.sqrt(6.0 * math.sqrt(3.0) / 5.0) * math.sqrt(1.0 - ratio**2 / 6.0)
            * (ratio / (ratio + 2.0 * math.sqrt(1.2 - 0.2 * ratio**2))) ** 0.25)  # fmt: skip


def _wall_impact(method: str, speed_ratio: float, rtol: float = 1e-9) -> tuple[float, float]:
    """One chrome-steel sphere hitting a chrome-steel wall at speed_ratio x V_y: (e measured, e Thornton)."""
    scene = load_scene("paper-3", {**SPHERE_ON_STEEL_WALL, "duration": 12e-6, "output.every": 1})
    c = chain_constants(scene)
    d_y = c.yield_overlap[1]  # m, wall contact
    f_y = c.stiffness[1] * d_y**1.5
    v_y = math.sqrt(2.0 * 0.4 * f_y * d_y / c.mass)  # (1/2) m V_y^2 = (2/5) F_y d_y: Hertz's work to yield
    v_in = speed_ratio * v_y
    t, u, v, force = _run(scene, method, np.array([v_in]), rtol)
    wall = force[:, 1]
    opened = np.flatnonzero((wall[:-1] > 0.0) & (wall[1:] == 0.0))
    assert len(opened), "the sphere left the wall within the run"
    after = opened[0] + 1  # the first sample after the impact (it then rattles between wall and horn)
    # The horn contact opened after t = 0 (its 1 nN static force) and stayed open: the rebound is the wall's alone.
    assert (force[1:after, 0] == 0.0).all()
    return -v[after, 0] / v_in, thornton_restitution(1.0 / speed_ratio)


def test_yield_velocity_of_steel_on_steel_is_about_a_metre_a_second():
    """Thornton's V_y = 1.56 sqrt(p_y^5 / (E*^4 rho)) (sphere on a rigid flat: (1/2) m V_y^2 = (2/5) F_y d_y with
    1.56 = sqrt(pi^4 / 40)) against the model's d_y and F_y: ~0.84 m/s for p_y = 1.6 x 2 GPa, E* = 110 GPa."""
    scene = load_scene("paper-3", SPHERE_ON_STEEL_WALL)
    c = chain_constants(scene)
    d_y = c.yield_overlap[1]
    v_y = math.sqrt(0.8 * c.stiffness[1] * d_y**2.5 / c.mass)
    e_star = 201e9 / (1 - 0.3**2) / 2
    thornton = 1.56 * math.sqrt((1.6 * 2.0e9) ** 5 / (e_star**4 * 7833.0))
    assert v_y == pytest.approx(thornton, rel=1e-3)
    assert v_y == pytest.approx(0.84, abs=0.01)


@pytest.mark.parametrize("speed_ratio", (1.5, 4.0, 15.0, 50.0))
def test_verlet_restitution_of_a_sphere_on_a_wall_follows_thornton(speed_ratio):
    e, theory = _wall_impact("verlet", speed_ratio)
    assert theory < 0.99
    assert e == pytest.approx(theory, rel=1e-6)  # 1.7e-7 measured at 50 V_y, dt = 1 ns


def test_below_yield_the_impact_is_elastic():
    e, _ = _wall_impact("verlet", 0.8)
    assert e == pytest.approx(1.0, abs=1e-5)


@pytest.mark.parametrize("method", GENERAL)
def test_general_integrators_restitution_follows_thornton(method):
    """The adaptive methods move the history at accepted steps and end a step at the loading/unloading turn (an
    event, as the contact changes are); scipy's steppers cannot end a step there (the history is bisected on the
    dense output after the step)."""
    e, theory = _wall_impact(method, 10.0, rtol=1e-9)
    # Measured at rtol 1e-9: rk4 1.2e-8, dopri5 1.8e-8, dop853 1.4e-9; scipy_dop853 6.9e-4 (first order at the turn).
    assert e == pytest.approx(theory, rel=2e-3 if method.startswith("scipy") else 1e-6)


def test_the_batch_kernel_carries_each_scenes_plastic_history():
    """Two yielding scenes of different lengths in one batch call (each moves its own copy of the history): the
    same numbers as simulate, bit for bit, and plasticity changes them."""
    from granchain_ros.physics.batch import simulate_batch

    overrides = {"effects": ALL_SET, "horn.q_factor": None, "holder.drag": 0.01, "duration": 80e-6}
    scenes = [load_scene("paper-3", overrides), load_scene("paper-6", {**overrides, "horn.drive.amplitude": 3e-6})]
    for scene, batch in zip(scenes, simulate_batch(scenes), strict=True):
        r = simulate(scene)
        assert batch.finite
        np.testing.assert_array_equal(batch.output, r.output)
        np.testing.assert_array_equal(batch.first_v, r.v[:, 0])
    elastic = simulate(scenes[1].replaced({"effects": [e for e in ALL_SET if e != "plasticity"]}))
    assert np.abs(elastic.output - simulate(scenes[1]).output).max() > 1e-3


# ----------------------------------------------------------------------------- effects off are compiled out


def test_an_effect_that_is_off_is_not_in_the_machine_code():
    """The model's functions are specialised to the effect-set code (a literal of the caller): the holder's tanh
    and the plastic law are in the machine code only of an effect set that has them."""
    from numba import njit

    from granchain_ros.physics.model import contact_force, holder_force

    def machine_code(effects):  # noqa: ANN001, ANN202
        @njit(error_model="numpy")  # not cached: the machine code of a cached function cannot be inspected
        def forces(d, v, plastic):  # noqa: ANN001, ANN202
            f = contact_force(effects, d, v, 1e10, 0.0, 0.32, plastic, 0, True)
            return f + holder_force(effects, v, 0.01, 0.001, 1e4)

        forces(1e-9, 0.1, np.zeros((6, 1)))
        return next(iter(forces.inspect_asm().values()))

    bare, full = machine_code(EffectSet().code), machine_code(EffectSet(True, True, True, True, True).code)
    assert "tanh" in full and "tanh" not in bare
    assert "plastic_force" in full and "plastic_force" not in bare


def test_a_first_verlet_run_compiles_only_what_its_effect_set_needs(tmp_path):
    """What a first Verlet run compiles (a child process with a fresh, empty cache): no model function beside its
    step loop (the t = 0 sample is a step of length 0), no plastic law for a set without plasticity (numba types
    `if effects & PLASTICITY:` unless `model.plastic_law` answers for the literal code), one closed form of the
    drive; and the contact law of a set with plasticity does compile the plastic law (so the check can fail)."""
    import json
    import os
    import subprocess
    import sys

    child = """
import json
import numpy as np
from numba import njit
from granchain_ros.physics import drive, load_scene, model, simulate
compiled = lambda: {f.py_func.__name__: len(f.signatures) for f in (model.plastic_force, model.contact_forces,
    model.accelerations, model.sampled_contact_terms, drive.drive_times, drive._add_resonant_burst)}
simulate(load_scene("paper-6", {"duration": 2e-6}))
first = compiled()
@njit
def plastic_contact(d, plastic):  # the contact law for a set with plasticity, as a kernel types it
    return model.contact_force(model.PLASTICITY, d, 0.0, 1e10, 0.0, 0.32, plastic, np.int64(0), True)
plastic_contact(1e-9, np.zeros((6, 1)))
print(json.dumps([first, compiled()]))
"""
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    done = subprocess.run([sys.executable, "-c", child], env=env, capture_output=True, text=True, check=True)
    paper, plastic = json.loads(done.stdout.strip().splitlines()[-1])
    assert paper == {"plastic_force": 0, "contact_forces": 0, "accelerations": 0, "sampled_contact_terms": 0,
                     "drive_times": 1, "_add_resonant_burst": 1}  # fmt: skip
    assert plastic["plastic_force"] >= 1

"""The batch kernel: many scenes in one call, bit for bit `simulate` scene by scene, resumable from the states it
returns (the ensemble of a twin advances its members window by window)."""

from __future__ import annotations

import numpy as np
import pytest

from granchain_ros.physics import ChainStepper, load_scene, simulate
from granchain_ros.physics.batch import BatchState, simulate_batch

#: Every kernel effect on, plasticity included (the effect set tests/physics/test_effects.py compiles its batch kernel
#: for: one compile serves both files).
ALL_SET = ["contact_damping", "precompression", "nontensile_damping", "plasticity", "holder_friction"]


def _plastic(duration: float, amplitude: float) -> object:
    """paper-6 with every effect; at these tip amplitudes its contacts yield."""
    return load_scene("paper-6", {"effects": ALL_SET, "horn.q_factor": None, "holder.drag": 0.01, "duration": duration,
                                  "horn.drive.amplitude": amplitude})  # fmt: skip


def test_a_batch_of_scenes_that_end_at_different_times_equals_simulate_and_ends_in_their_last_states():
    scenes = [_plastic(d, a) for d, a in ((30e-6, 3.0e-6), (12e-6, 2.4e-6), (21e-6, 1.2e-6))]
    for scene, out in zip(scenes, simulate_batch(scenes), strict=True):
        r = simulate(scene)
        np.testing.assert_array_equal(out.output, r.output)
        np.testing.assert_array_equal(out.first_v, r.v[:, 0])
        np.testing.assert_array_equal(out.t, r.t)
        np.testing.assert_array_equal(out.state.u, r.u[-1])
        np.testing.assert_array_equal(out.state.v, r.v[-1])
        assert out.finite and out.state.step == scene.time_grid().steps


def test_a_batch_resumed_from_the_states_it_returned_equals_the_whole_run_bit_for_bit():
    """Plastic scenes (their contacts yield: the history is state too), cut at 10 us and resumed to 25 us."""
    whole = [_plastic(25e-6, a) for a in (2.6e-6, 3.0e-6)]
    first = simulate_batch([s.replaced({"duration": 10e-6}) for s in whole])
    assert all((o.state.plastic_history[2] > 0).any() for o in first)  # a residual overlap: the contacts yielded
    rest = simulate_batch(whole, states=[o.state for o in first])
    for scene, a, b, w in zip(whole, first, rest, simulate_batch(whole), strict=True):
        np.testing.assert_array_equal(np.concatenate([a.output, b.output[1:]]), w.output)
        np.testing.assert_array_equal(b.state.plastic_history, w.state.plastic_history)
        assert b.t[0] == a.t[-1] and b.state.step == scene.time_grid().steps


def test_a_state_given_without_accelerations_starts_as_the_stepper_does_and_a_wrong_step_is_refused():
    """Velocities alone (no accelerations): the kernel computes them from the forces, as `ChainStepper` starts."""
    scene = load_scene("paper-3", {"duration": 5e-6})
    n, v0 = scene.spheres, np.array([0.1, -0.05, 0.02])
    (out,) = simulate_batch([scene], states=[BatchState(np.zeros(n), v0, None, None, 0)])
    stepper = ChainStepper(scene, initial_velocity=v0)
    block = stepper.advance_drive(scene.drive_schedule(), scene.time_grid().steps)
    np.testing.assert_array_equal(out.output, block.v[:, -1])
    np.testing.assert_array_equal(out.first_v, block.v[:, 0])
    with pytest.raises(ValueError, match="output sample"):
        simulate_batch([scene], states=[BatchState(np.zeros(n), np.zeros(n), None, None, 3)])


def test_each_contacts_largest_overlap_is_that_of_a_full_simulate_at_the_output_samples():
    """The interior contacts too (a design's elastic check reads them): the per-contact maxima the batch keeps equal
    those taken from `simulate`'s every-sphere displacements at the same output samples, bit for bit."""
    from granchain_ros.physics.contact import chain_constants

    scenes = [_plastic(30e-6, 3.0e-6), load_scene("paper-3", {"duration": 40e-6, "horn.drive.amplitude": 2.0e-6})]
    for scene, out in zip(scenes, simulate_batch(scenes), strict=True):
        r = simulate(scene)
        d0 = chain_constants(scene).static_overlap
        overlaps = np.column_stack([d0[0] + r.horn_u - r.u[:, 0], d0[None, 1:-1] + r.u[:, :-1] - r.u[:, 1:],
                                    d0[-1] + r.u[:, -1]])  # fmt: skip
        assert out.peak_overlap.shape == (scene.spheres + 1,)
        np.testing.assert_array_equal(out.peak_overlap, overlaps.max(axis=0))
        assert (out.peak_overlap[1:-1] > d0[1:-1]).all()  # the interior contacts squeezed past their static overlap


def test_scenes_side_by_side_equal_simulate_lane_by_lane_and_one_that_overflows_leaves_the_others_alone():
    """On one thread the batch is one group of lanes: chains of 10, 3 and 6 spheres (the shorter ones padded with
    massless spheres), three durations, two time steps, two output decimations, every effect on; a fourth lane
    starts from displacements whose contact forces overflow. Each finite lane equals `simulate` bit for bit, ends
    in its own last state and keeps its contacts' largest overlaps; the overflowing lane is reported as not
    finite."""
    import numba

    from granchain_ros.physics.contact import chain_constants

    def scene(name: str, duration: float, **more: float) -> object:
        return load_scene(name, {"effects": ALL_SET, "horn.q_factor": None, "holder.drag": 0.01, "duration": duration,
                                 "horn.drive.amplitude": 2.4e-6, **more})  # fmt: skip

    scenes = [scene("paper-10", 20e-6), scene("paper-3", 8e-6, **{"output.every": 5}),
              scene("paper-6", 14e-6, **{"solver.dt": 2e-9}), scene("paper-6", 20e-6)]  # fmt: skip
    states = [None, None, None, BatchState(np.tile([1e305, -1e305], 3), np.zeros(6), None, None, 0)]
    threads = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        outs = simulate_batch(scenes, states=states)
    finally:
        numba.set_num_threads(threads)
    for scene, out in zip(scenes[:3], outs[:3], strict=True):
        r = simulate(scene)
        assert out.finite and out.state.step == scene.time_grid().steps
        for got, want in ((out.output, r.output), (out.first_v, r.v[:, 0]), (out.horn_v, r.horn_v), (out.t, r.t),
                          (out.state.u, r.u[-1]), (out.state.v, r.v[-1])):  # fmt: skip
            np.testing.assert_array_equal(got, want)
        d0 = chain_constants(scene).static_overlap
        overlaps = np.column_stack([d0[0] + r.horn_u - r.u[:, 0], d0[None, 1:-1] + r.u[:, :-1] - r.u[:, 1:],
                                    d0[-1] + r.u[:, -1]])  # fmt: skip
        np.testing.assert_array_equal(out.peak_overlap, overlaps.max(axis=0))
    assert (outs[0].state.plastic_history[2] > 0).any()  # the 10-sphere chain's contacts yielded: history moved
    assert not outs[3].finite


def test_lane_groups_cut_the_scenes_in_order_of_sphere_count_at_most_lanes_each_and_one_per_thread():
    from granchain_ros.physics.batch import LANES, lane_groups

    order, bounds = lane_groups(np.array([10, 3, 6, 6]), threads=1)
    assert order.tolist() == [1, 2, 3, 0] and bounds.tolist() == [0, 4]  # one group, shortest chains first
    assert lane_groups(np.array([10, 3, 6, 6]), threads=2)[1].tolist() == [0, 2, 4]  # a group per thread
    assert LANES == 16 and lane_groups(np.full(40, 6), threads=1)[1].tolist() == [0, 13, 26, 40]  # <= 16 each
    assert lane_groups(np.array([6]), threads=2)[1].tolist() == [0, 1]  # never an empty group


def test_a_scene_resumed_at_its_last_step_returns_its_started_state_beside_one_that_runs():
    """A state at the scene's last step asks for no steps: the batch still starts it, as `ChainStepper` would (the
    accelerations from the model's `contact_forces` and `accelerations`, called here from Python) and returns it
    with its one output sample and its contacts' overlaps, even when it shares its group with a scene that runs."""
    from granchain_ros.physics.contact import chain_constants
    from granchain_ros.physics.drive import schedule_motion
    from granchain_ros.physics.model import EffectSet, accelerations, contact_forces

    scene = load_scene("paper-3", {"duration": 5e-6})
    (run,) = simulate_batch([scene])
    end = BatchState(run.state.u, run.state.v, None, None, run.state.step)
    outs = simulate_batch([scene, scene], states=[end, None])
    out = outs[0]
    c = chain_constants(scene)
    chain = c.arrays()
    t_end = np.array([end.step * scene.time_grid().dt])
    hu, hv = (float(z[0]) for z in schedule_motion(scene.drive_schedule(), t_end))  # the tip there, same closed form
    force, a = np.zeros(scene.spheres + 1), np.zeros(scene.spheres)
    code = EffectSet.of(scene).code
    contact_forces(code, end.u.copy(), end.v.copy(), a, hu, hv, chain, 0.0, force, True)
    accelerations(code, force, end.v.copy(), chain, a)
    np.testing.assert_array_equal(out.state.a, a)
    np.testing.assert_array_equal(out.state.u, end.u)
    np.testing.assert_array_equal(out.output, [end.v[-1]])
    d0 = c.static_overlap
    u = end.u
    overlaps = np.concatenate([[d0[0] + hu - u[0]], d0[1:-1] + u[:-1] - u[1:], [d0[-1] + u[-1]]])
    np.testing.assert_array_equal(out.peak_overlap, overlaps)
    np.testing.assert_array_equal(outs[1].output, run.output)  # its neighbour ran as alone

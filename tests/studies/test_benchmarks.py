"""The benchmarks' yardsticks are the same physics as what they measure."""

from __future__ import annotations

import numpy as np

from granchain_ros.physics import load_scene, simulate
from granchain_ros.physics.contact import chain_constants
from granchain_ros.studies.benchmarks.common import reference_loop


def test_the_plain_loop_of_bench_throughput_is_the_physics_simulate_integrates():
    """The tightest scalar loop (one fused pass per step, the drive in the loop) against `simulate` over 50 us of
    paper-6: the same scheme, so the states agree to rounding (the loop groups one sum differently)."""
    scene = load_scene("paper-6", {"duration": 50e-6})
    grid, c, n = scene.time_grid(), chain_constants(scene), scene.spheres
    u, v, a = np.zeros(n), np.zeros(n), np.zeros(n)
    reference_loop(u, v, a, np.zeros(n + 1), scene.drive_schedule(), grid.steps, c.stiffness, c.static_overlap,
                   c.damping, 1.0 / c.mass, grid.dt)  # fmt: skip
    r = simulate(scene)
    assert np.abs(r.v).max() > 0.05  # the chain is moving (the burst is building up over the first 50 us)
    assert np.abs(v - r.v[-1]).max() <= 1e-10 * np.abs(r.v).max()
    assert np.abs(u - r.u[-1]).max() <= 1e-10 * np.abs(r.u).max()

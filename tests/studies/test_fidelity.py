"""The paper at its own drive and the honest report's measures: the root finder on sphere 1's peak, the
sustained-periodicity test, lines off the multiples of f/k, the solitary-wave transit, effect sets as data."""

from __future__ import annotations

import math

import numpy as np
import pytest

from granchain_ros.analysis.nesterenko import long_wave_speed, transit
from granchain_ros.analysis.periodicity import (
    SUSTAINED_THRESHOLD,
    multiple_of,
    periodicity_residual,
    sustained_order,
)
from granchain_ros.physics import EFFECTS, load_scene, simulate
from granchain_ros.studies.report import drive_search
from granchain_ros.studies.report.drive_search import PEAK_TOLERANCE, SCAN_POINTS, drive_for_peak
from granchain_ros.studies.report.effect_sets import EFFECT_SETS, PAPER_EFFECTS, EffectSet
from granchain_ros.studies.report.paper import PAPER, paper_peak_velocity
from granchain_ros.studies.report.paper_drive import paper_drive, yield_excess

F = 73e3  # Hz
RATE = 100e6  # Hz, the built-in scenes' output rate


def test_paper_peak_velocities_invert_eq8() -> None:
    scene = load_scene("paper-6")
    m = scene.sphere_material
    c = long_wave_speed(m.youngs_modulus, m.density, m.poisson_ratio)
    # The paper's 568/674/706 m/s imply sphere-1 peaks of 0.29/0.67/0.85 m/s (Eq. 8: V = (16/25)^0.2 c^0.8 v^0.2).
    for n, expected in ((3, 0.29), (6, 0.67), (10, 0.85)):
        v = paper_peak_velocity(n, c)
        assert v == pytest.approx(expected, abs=0.005)
        assert (16 / 25) ** 0.2 * c**0.8 * v**0.2 == pytest.approx(PAPER[n]["eq8"], rel=1e-12)


def test_root_finder_lands_on_the_target_peak() -> None:
    scene = load_scene("paper-3")
    target = 0.287
    search = drive_for_peak(scene, target)
    assert search.converged and search.note == ""
    assert abs(search.error) <= PEAK_TOLERANCE
    assert 0.05e-6 < search.amplitude < 1.4e-6  # below the built-in drive, where sphere 1 peaks at 0.82 m/s
    # Checked independently: simulate (not the batch kernel) at the amplitude found.
    r = simulate(scene.replaced({"horn.drive.amplitude": search.amplitude}))
    assert abs(float(np.max(r.v[:, 0])) - target) <= PEAK_TOLERANCE * target
    assert search.evaluations <= SCAN_POINTS + 30


def test_root_finder_reports_a_jump_and_an_unreachable_target(monkeypatch: pytest.MonkeyPatch) -> None:
    # A peak that rises, then jumps from 0.2 to 0.5 m/s at 1 um: no amplitude gives 0.3 m/s.
    def peaks(scenes):  # noqa: ANN001, ANN202
        return [0.1 + 0.1 * s.drive.amplitude / 1e-6 if s.drive.amplitude < 1e-6 else 0.5 for s in scenes]

    monkeypatch.setattr(drive_search, "first_sphere_peaks", peaks)
    search = drive_for_peak(load_scene("paper-3"), 0.3)
    assert not search.converged and "jumps across the target at 1 um" in search.note
    assert search.amplitude == pytest.approx(1e-6, rel=1e-4) and search.crossings == 1
    unreachable = drive_for_peak(load_scene("paper-3"), 0.9)
    assert not unreachable.converged and "below the target anywhere" in unreachable.note
    assert unreachable.peak == 0.5 and unreachable.amplitude >= 1e-6  # the closest evaluated, flagged


def _train(t: np.ndarray, times: np.ndarray) -> np.ndarray:
    return sum(np.exp(-(((t - t0) / 0.5e-6) ** 2)) for t0 in times)


def test_sustained_periodicity_is_zero_for_a_periodic_train_and_large_for_a_transient_one() -> None:
    end = 60 / F
    t = np.arange(int(end * RATE) + 1) / RATE
    # Exactly periodic, every 3 drive periods (not a whole number of samples: 4109.6).
    periodic = _train(t, np.arange(5e-6, end + 5e-5, 3 / F))
    k, rho = sustained_order(periodic, RATE, F, end)
    assert k == 3 and rho < 1e-3
    assert periodicity_residual(periodic, RATE, F, 1, end) > 0.9  # a 3T train does not repeat every T
    # A transient train: periodic for 20 periods, then impulses at irregular times.
    rng = np.random.default_rng(3)
    irregular = np.concatenate([np.arange(5e-6, 20 / F, 3 / F), 20 / F + np.cumsum(rng.uniform(1.2, 4.8, 40) / F)])
    k, rho = sustained_order(_train(t, irregular), RATE, F, end)
    assert k is None and rho > 0.5
    # The normalisation: two unrelated stretches of white noise give rho = 1 (within the noise of the estimate).
    noise = np.random.default_rng(4).normal(size=len(t))
    assert periodicity_residual(noise, RATE, F, 2, end) == pytest.approx(1.0, abs=0.03)
    assert SUSTAINED_THRESHOLD < 0.1
    # Too short a record: no verdict.
    assert sustained_order(periodic[: int(10 / F * RATE)], RATE, F, end)[0] is None


def test_lines_off_the_multiples_of_f_over_k() -> None:
    resolution = 1 / 600e-6  # Hz, the 600 us record
    assert multiple_of(23.39e3, F / 3, resolution) is None  # paper-6's lowest line: 3.9% below f/3
    assert multiple_of(17.49e3, F / 4, resolution) is None  # paper-10's: 4.2% below f/4
    assert multiple_of(36.56e3, F / 2, resolution) == 1  # paper-3's: at f/2
    assert multiple_of(73.0e3, F / 3, resolution) == 3


def test_transit_follows_the_impulse_on_six_spheres_at_1_5_um() -> None:
    scene = load_scene("paper-6", {"horn.drive.amplitude": 1.5e-6})
    r = simulate(scene)
    d = 2 * scene.radius
    crossing = transit(r.t, r.v, d)
    # Independent: the delay that best aligns sphere 1's largest impulse with sphere 6 (cross-correlation).
    dt = r.t[1] - r.t[0]
    k = int(np.argmax(r.v[:, 0]))
    w = int(3e-6 / dt)
    reference = r.v[k - w : k + w, 0]
    lags = np.arange(1, int(5 * d / 150.0 / dt))
    correlation = [float(np.dot(reference, r.v[k - w + lag : k + w + lag, -1])) for lag in lags]
    independent = 5 * d / (lags[int(np.argmax(correlation))] * dt)
    assert crossing.note == "" and crossing.speed == pytest.approx(independent, rel=0.03)
    assert 400 < crossing.speed < 700  # the old reading took a later impulse at sphere 6: 99 m/s
    assert np.all(np.diff(crossing.arrival) > 0)


def test_transit_says_when_it_loses_the_impulse() -> None:
    t = np.arange(4000) * 1e-8
    v = np.zeros((len(t), 3))
    for i in range(2):  # the impulse reaches spheres 1 and 2, never sphere 3
        v[:, i] = np.exp(-(((t - 5e-6 - i * 2e-6) / 0.5e-6) ** 2))
    crossing = transit(t, v, 1e-3)
    assert math.isnan(crossing.speed) and "lost at sphere 3" in crossing.note


def test_effect_sets_are_data_and_wait_for_their_effects() -> None:
    assert EFFECT_SETS[0].overrides == {}  # the paper's model is the reference
    for s in EFFECT_SETS:
        if not s.awaits():
            for n in PAPER:
                load_scene(f"paper-{n}", dict(s.overrides))  # every runnable set is a valid scene
    waiting = EffectSet("+ a future effect", {"effects": [*PAPER_EFFECTS, "no_such_effect"]})
    study = paper_drive([waiting])
    assert study.results == []
    assert study.skipped == ["+ a future effect: awaits the effect no_such_effect (not in physics.scene.EFFECTS yet)"]
    # The sets for the contact effects are there; each runs once physics.scene.EFFECTS lists its effects.
    named = {e for s in EFFECT_SETS for e in s.effects}
    assert {"nontensile_damping", "plasticity", "holder_friction"} <= named
    assert all(set(s.awaits()) == set(s.effects) - set(EFFECTS) for s in EFFECT_SETS)


def test_builtin_descriptions_state_their_yield_excess() -> None:
    import re

    for name in ("paper-3", "paper-6", "paper-10"):
        scene = load_scene(name)
        found = yield_excess(simulate(scene).warnings)
        description = scene.raw["description"]
        stated = float(re.search(r"([\d.]+)x between spheres", description).group(1))
        p, onset, _ = found["sphere"]
        assert stated == pytest.approx(p / onset, abs=0.006), name
        wall = float(re.search(r"([\d.]+)x at the acrylic wall", description).group(1))
        assert wall == pytest.approx(found["wall"][0] / found["wall"][1], abs=0.006), name
        assert ("horn" in found) == ("x at the horn" in description), name

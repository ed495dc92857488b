"""analysis/peaks.py against scipy.signal.find_peaks itself: the same indices for height, distance and prominence,
alone and together, on random signals full of plateaus, ties and edges, and on a clattering chain's output."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.signal import find_peaks as scipy_find_peaks

from granchain_ros.analysis.peaks import find_peaks, local_maxima, prominences


def signals(seed: int) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    n = int(rng.integers(0, 400))
    return [
        rng.integers(0, 4, n).astype(float),  # plateaus and ties everywhere
        np.repeat(rng.normal(size=n // 3 + 1), rng.integers(1, 4)),  # flat runs of one length
        rng.normal(size=n).cumsum(),
        np.sin(np.linspace(0, 40, n)) + 0.1 * rng.normal(size=n),
    ]


@pytest.mark.parametrize("seed", range(40))
def test_the_same_peaks_as_scipy_for_every_rule_alone_and_together(seed):
    rng = np.random.default_rng(1000 + seed)
    for x in signals(seed):
        assert np.array_equal(local_maxima(x), scipy_find_peaks(x)[0])
        top = float(x.max()) if len(x) else 1.0
        for rules in (
            {"height": float(rng.uniform(-1, 1) * top)},
            {"distance": float(rng.uniform(1, 30))},
            {"prominence": float(rng.uniform(0, 1) * abs(top))},
            {"height": 0.5 * top, "distance": int(rng.integers(1, 20)), "prominence": 0.1 * abs(top)},
            {"height": 0.3 * top, "prominence": 0.2 * abs(top)},
        ):
            mine, theirs = find_peaks(x, **rules), scipy_find_peaks(x, **rules)[0]
            assert np.array_equal(mine, theirs), (rules, mine, theirs)
        peaks = scipy_find_peaks(x)[0]
        expected = scipy_find_peaks(x, prominence=-np.inf)[1]["prominences"] if len(peaks) else np.zeros(0)
        np.testing.assert_allclose(prominences(x, peaks), expected, rtol=0, atol=0)


def test_a_hand_made_signal_and_the_distance_rule():
    x = np.array([0, 2, 2, 2, 1, 5, 0, 3, 3, 0, 4, 4, 4, 4])  # the last run reaches the end: not a peak
    assert list(local_maxima(x)) == [2, 5, 7]
    assert list(find_peaks(x, height=2.5)) == [5, 7]
    assert list(find_peaks(x, distance=3)) == [2, 5]  # 5 is highest; 7 lies 2 from it and goes
    # Prominences: index 2 stands 1 above its right base (the 1 before the 5), 5 stands 5 above 0, 7 stands 3
    # above the zeros on both sides (its left search stops at the higher 5, its right one at the higher 4).
    assert list(find_peaks(x, prominence=2.5)) == [5, 7] and list(find_peaks(x, prominence=3.5)) == [5]
    assert list(prominences(x, np.array([2, 5, 7]))) == [1.0, 5.0, 3.0]
    with pytest.raises(ValueError, match="distance"):
        find_peaks(x, distance=0.5)


def test_the_clattering_output_of_paper_6_gives_scipys_impulses():
    from granchain_ros.physics import load_scene, simulate

    sim = simulate(load_scene("paper-6", {"duration": 300e-6}))
    x = sim.output
    rate = 1.0 / sim.scene.output_interval
    rules = {"height": 0.1 * x.max(), "distance": int(2e-6 * rate)}
    assert len(find_peaks(x, **rules)) >= 5
    assert np.array_equal(find_peaks(x, **rules), scipy_find_peaks(x, **rules)[0])

"""A value beside its sigma, to the sigma's second digit (base/numbers.py), by hand."""

import math

import pytest

from granchain_ros.base.numbers import plus_minus


@pytest.mark.parametrize(
    "value, sigma, text",
    [
        (0.3817750194764017, 0.002, "0.3818 +/- 0.002"),  # the calibrated damping inspect printed as 0.381775
        (0.008507323741565096, 8.9e-05, "0.008507 +/- 8.9e-05"),
        (-0.07104, 0.07, "-0.071 +/- 0.07"),
        (1234.5, 30.0, "1234 +/- 30"),
        (0.0003, 0.07, "0.0003 +/- 0.07"),  # smaller than the sigma: one digit, not none
        (math.nan, 1.0, "nan +/- 1"),
        (1.5, 0.0, "1.5 +/- 0"),
        (None, None, "None +/- None"),  # a hand-edited provenance: shown, not a traceback
    ],
)
def test_plus_minus_by_hand(value, sigma, text):
    assert plus_minus(value, sigma) == text

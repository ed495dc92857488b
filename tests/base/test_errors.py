"""The one line of an InputError: numbers shown as numbers, bounded."""

import numpy as np

from granchain_ros.base.errors import InputError, SceneError, shown


def test_numpy_scalars_are_shown_as_the_numbers_they_are():
    assert str(InputError("damping", np.float64(0.01), "must be > 0.1")) == "damping = 0.01: must be > 0.1"
    assert shown([np.int64(3), np.float32(0.5), np.bool_(True)]) == "[3, 0.5, True]"
    assert "np." not in SceneError("x", {"a": np.float64(2.5)}, "no").line()


def test_a_huge_value_is_cut_short():
    assert len(shown(list(range(10**6)))) < 200

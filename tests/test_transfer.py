import numpy as np
import pytest

from neatcomp.transfer import rescaled, value_range


def test_rescaled_maps_ranges_onto_each_other_and_back():
    seen = {}

    def op(x, y):
        seen["x"], seen["y"] = x, y
        return np.minimum(x, y)

    f = rescaled(op, source=(-228.0, 4.0), target=(-29.4, 2.0))
    out = f(np.array([-29.4, 2.0]), np.array([2.0, 2.0]))
    np.testing.assert_allclose(seen["x"], [-228.0, 4.0])
    np.testing.assert_allclose(out, [-29.4, 2.0])  # min commutes with the affine maps
    with pytest.raises(ValueError, match="low < high"):
        rescaled(op, (1.0, 1.0), (0.0, 1.0))


def test_value_range_comes_from_rewards_alone(vi9):
    model, _ = vi9
    lo, hi = value_range(model)
    assert lo == model.default_rbar_min() and hi == model.desired_reward

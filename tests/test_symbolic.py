import numpy as np

from neatcomp.symbolic import fit_operator, operator_grid


def test_grid_spans_observed_values():
    X, axis = operator_grid(np.array([-30.0, 4.0, 1.0]), 2, points=5)
    assert X.shape == (25, 2) and axis[0] == -30.0 and axis[-1] == 4.0


def test_recovers_a_min_like_operator():
    op = lambda x, y: np.minimum(2.0 * y, 3.0 * x - 0.5 * y)  # noqa: E731  (thesis-like form)
    fit = fit_operator(op, np.linspace(-20, 4, 50), points=15, population=500, generations=10)
    assert fit.r2 > 0.95
    assert "min" in fit.expression
    again = fit_operator(op, np.linspace(-20, 4, 50), points=15, population=500,
                         generations=10)
    assert again.expression == fit.expression  # seeded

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
    assert fit.linear_r2 < 0.95  # a plane cannot follow the kink of a min


def test_linear_fit_of_an_affine_operator_is_exact():
    op = lambda x, y: 4.5 * x + 5.3 * y - 0.8  # noqa: E731  (a weighted sum acting as AND)
    fit = fit_operator(op, np.linspace(-20, 4, 50), points=10, population=200, generations=3)
    assert abs(fit.linear_r2 - 1.0) < 1e-12
    assert np.allclose(fit.linear_coef, (4.5, 5.3, -0.8))


def test_claim_c45_needs_the_min_to_matter():
    from neatcomp.symbolic import min_based
    assert min_based({"r2": 0.99, "expression": "min(X0, X1)", "linear_r2": 0.80})
    assert not min_based({"r2": 1.0, "expression": "add(X0, min(X1, 3.0))", "linear_r2": 0.999})
    assert not min_based({"r2": 0.90, "expression": "min(X0, X1)", "linear_r2": 0.5})

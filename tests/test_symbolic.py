import numpy as np
import pytest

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


def test_the_affine_fit_is_exact_and_agrees_with_lapack():
    """affine_fit solves the least squares in rational arithmetic: an exactly affine target
    gives its coefficients to the bit (LAPACK's need not), a kinked one LAPACK's to rounding."""
    from neatcomp.symbolic import affine_fit

    X, _ = operator_grid(np.arange(-7.0, 5.0), 2, points=12)  # integer grid
    y = 3.25 * X[:, 0] - 1.5 * X[:, 1] + 0.125  # every value exact in binary
    assert affine_fit(X, y) == (3.25, -1.5, 0.125)

    kinked = np.minimum(2.0 * X[:, 1], 3.0 * X[:, 0] - 0.5 * X[:, 1])
    lapack, *_ = np.linalg.lstsq(np.column_stack([X, np.ones(len(X))]), kinked, rcond=None)
    assert np.allclose(affine_fit(X, kinked), lapack, rtol=1e-12, atol=1e-12)
    assert affine_fit(X[:, :1], kinked)[0] == affine_fit(X, kinked)[0]  # orthogonal design

    with pytest.raises(ValueError, match="constant column"):
        affine_fit(np.ones((5, 1)), np.arange(5.0))

import numpy as np
import pytest

from neatcomp.operators.approx import (
    alpha_grid,
    approximation,
    boltzmann,
    logsumexp,
    mellowmax,
    select_alpha,
)

TOL = np.log(2.0) / 20.0  # stated tolerance at |alpha| = 20


@pytest.mark.parametrize("fn", [boltzmann, logsumexp, mellowmax])
def test_limits_and_stability(fn):
    rng = np.random.default_rng(0)
    q1 = np.concatenate([rng.uniform(-50, 4, 5000), [-50.0, 4.0, -228.0, 4.0]])
    q2 = np.concatenate([rng.uniform(-50, 4, 5000), [4.0, -50.0, 4.0, 4.0]])
    with np.errstate(over="raise", invalid="raise", divide="raise"):  # underflow is harmless
        hi = fn(q1, q2, 20.0)
        lo = fn(q1, q2, -20.0)
    assert np.isfinite(hi).all() and np.isfinite(lo).all()
    assert np.abs(hi - np.maximum(q1, q2)).max() <= TOL + 1e-12
    assert np.abs(lo - np.minimum(q1, q2)).max() <= TOL + 1e-12
    # Tending: the error at |alpha| = 20 is below the error at |alpha| = 1.
    assert np.abs(fn(q1, q2, 1.0) - np.maximum(q1, q2)).max() > np.abs(
        hi - np.maximum(q1, q2)).max()


def test_reference_values():
    q1, q2, a = np.array(1.0), np.array(3.0), 0.5
    e1, e2 = np.exp(a * 1.0), np.exp(a * 3.0)
    assert boltzmann(q1, q2, a) == pytest.approx((1 * e1 + 3 * e2) / (e1 + e2))
    assert logsumexp(q1, q2, a) == pytest.approx(np.log(e1 + e2) / a)
    assert mellowmax(q1, q2, a) == pytest.approx(np.log((e1 + e2) / 2) / a)
    assert mellowmax(q1, q1, -3.0) == pytest.approx(1.0)


def test_grid_and_bad_alpha():
    g = alpha_grid()
    assert len(g) == 80 and 0.0 not in g and g[0] == -20.0 and g[-1] == 20.0
    with pytest.raises(ValueError, match="alpha"):
        approximation("boltzmann", 0.0)
    with pytest.raises(ValueError, match="approximation"):
        approximation("softmin", 1.0)


def test_select_alpha_prefers_min_for_and_on_optimal_wvfs(vi9):
    from neatcomp.fitness import OperatorProblem

    model, wvf = vi9
    prob = OperatorProblem(model, wvf.q, wvf.compositions("and"), wvf.bounds, "and",
                           sampling="exact", episodes=25)
    best, scores = select_alpha(prob, "boltzmann")
    assert best < 0  # AND wants the min side
    assert scores.max() == pytest.approx(scores[np.argmax(scores)])


def test_alpha_on_validation_is_the_best_candidate_on_the_validation_episodes(vi9):
    """The testing stage's alpha: each alpha of the grid scored on the run's validation
    episodes as its genomes are (select_on_validation), the best kept, ties to the first."""
    from neatcomp.evaluate import VALIDATION_STREAM, draw_episodes, evaluate_on
    from neatcomp.operators.approx import select_alpha_on_validation

    model, wvf = vi9
    comps = wvf.compositions("and")
    grid = alpha_grid()[::4]
    best, scores = select_alpha_on_validation(model, wvf.q, comps, wvf.bounds, "boltzmann",
                                              200, 4, grid=grid)
    eps, uni = draw_episodes(model, len(comps), 200, 4, VALIDATION_STREAM)
    each = [evaluate_on(model, wvf.q, comps, approximation("boltzmann", a), wvf.bounds, eps,
                        uni).returns.mean() for a in grid]
    np.testing.assert_array_equal(scores, each)
    assert best == grid[int(np.argmax(each))] < 0  # the min side, on optimal WVFs
    success = select_alpha_on_validation(model, wvf.q, comps, wvf.bounds, "boltzmann", 200, 4,
                                         metric="success", grid=grid)[1]
    assert success.max() <= 1.0 and len(success) == len(grid)

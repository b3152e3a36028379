import numpy as np
import pytest

from neatcomp.envs.fourrooms import FourRoomsEnv
from neatcomp.evaluate import (
    Episodes,
    evaluate,
    evaluate_exact,
    optimal_episode_returns,
    sample_episodes,
)
from neatcomp.mdp import evaluate_policy, greedy_actions, optimal_returns, tabular_model
from neatcomp.operators import fixed_operator


@pytest.mark.parametrize("fixture", ["vi9", "vi13"])
@pytest.mark.parametrize("kind", ["and", "or", "not"])
def test_boolean_algebra_theorem(request, fixture, kind):
    """Optimal WVFs + min / max / negation = optimal composed return from every start."""
    model, wvf = request.getfixturevalue(fixture)
    comps = wvf.compositions(kind)
    returns, _ = evaluate_exact(model, wvf.q, comps, fixed_operator(kind), wvf.bounds)
    optimum = optimal_returns(model, comps.target)[:, model.start_states]
    np.testing.assert_allclose(returns, optimum, atol=1e-9)


def test_theorem_needs_the_right_operator(vi9):
    model, wvf = vi9
    comps = wvf.compositions("and")
    wrong, _ = evaluate_exact(model, wvf.q, comps, fixed_operator("or"), wvf.bounds)
    optimum = optimal_returns(model, comps.target)[:, model.start_states]
    assert wrong.mean() < optimum.mean() - 1.0


def test_nonviable_reward_and_fails_success_but_not_return(vi9_nonviable):
    """Thesis §3.1/§4.9: ending in an undesired goal can pay more than reaching the target."""
    model, wvf = vi9_nonviable
    for kind in ("and", "not"):
        comps = wvf.compositions(kind)
        returns, success = evaluate_exact(model, wvf.q, comps, fixed_operator(kind), wvf.bounds)
        optimum = optimal_returns(model, comps.target)[:, model.start_states]
        np.testing.assert_allclose(returns, optimum, atol=1e-9)
        rate = success.mean()
        assert 0.0 < rate < 1.0
    # Independent exact count from move distances: the optimal composed policy heads for the
    # target t (value 0.1 - 0.1 d_t) unless some undesired goal u is worth more
    # (-0.15 - 0.1 d_u), i.e. it succeeds iff d_t <= d_u + 2 for every other goal u.
    from neatcomp.envs.fourrooms import GOAL_CELLS, LAYOUTS
    from tests.test_mdp import bfs_from_layout

    comps = wvf.compositions("and")
    _, success = evaluate_exact(model, wvf.q, comps, fixed_operator("and"), wvf.bounds)
    env = FourRoomsEnv(layout="9x9")
    dist = [bfs_from_layout(LAYOUTS["9x9"], cell) for cell in GOAL_CELLS["9x9"]]
    expected = np.zeros_like(success)
    for c, target in enumerate(comps.target):
        t = int(np.flatnonzero(target)[0])
        for k, s in enumerate(model.start_states):
            cell = env.world.cells[s]
            expected[c, k] = all(dist[t][cell] <= dist[u][cell] + 2 for u in range(4) if u != t)
    np.testing.assert_array_equal(success, expected)
    assert success.mean() < 1.0


def test_sampled_evaluation_agrees_with_exact(vi9):
    model, wvf = vi9
    comps = wvf.compositions("and")
    rng = np.random.default_rng(0)
    eps = sample_episodes(rng, 4000, len(comps), model.start_states)
    res = evaluate(model, wvf.q, comps, fixed_operator("and"), eps, wvf.bounds)
    np.testing.assert_allclose(res.returns, optimal_episode_returns(model, comps, eps))
    assert res.success.all()


def test_evaluator_is_general_over_operators_and_episodes(vi9):
    """Any array callable works; per-episode results match a scalar re-implementation."""
    model, wvf = vi9
    env = FourRoomsEnv(layout="9x9")
    comps = wvf.compositions("and")
    op = lambda a, b: 0.3 * a + 0.7 * b  # noqa: E731
    eps = Episodes(np.array([0, 3, 3, 11, 7]), np.array([0, 5, 39, 20, 12]))
    res = evaluate(model, wvf.q, comps, op, eps, wvf.bounds)
    for k in range(len(eps)):
        c, s0 = eps.composition[k], eps.start[k]
        i, j = comps.operands[c]
        qc = op(wvf.q[i], wvf.q[j])
        task = np.flatnonzero(comps.target[c]).tolist()
        _, info = env.reset(seed=0, options={"start": int(s0), "task": task})
        total, done = 0.0, False
        while not done:
            a = int(qc[info["state"]].max(axis=0).argmax())
            _, r, term, trunc, info = env.step(a)
            total += r
            done = term or trunc
        assert res.returns[k] == pytest.approx(total)
        assert bool(res.success[k]) == info["success"]


def test_stochastic_rollout_matches_exact_in_expectation():
    from neatcomp.mdp import value_iteration_wvf
    from neatcomp.tasks import desired_matrix, pairwise_base_tasks
    from neatcomp.wvf import WVFSet

    model = tabular_model(FourRoomsEnv(layout="9x9", slip=0.15))
    desired = desired_matrix(pairwise_base_tasks(4), 4)
    wvf = WVFSet(value_iteration_wvf(model, desired), desired, model.goals)
    comps = wvf.compositions("or")
    rng = np.random.default_rng(5)
    eps = sample_episodes(rng, 20000, len(comps), model.start_states)
    res = evaluate(model, wvf.q, comps, fixed_operator("or"), eps, wvf.bounds, rng)
    exact, succ = evaluate_exact(model, wvf.q, comps, fixed_operator("or"), wvf.bounds)
    expected = exact[eps.composition, np.searchsorted(model.start_states, eps.start)].mean()
    se = res.returns.std() / np.sqrt(len(eps))
    assert abs(res.returns.mean() - expected) < 4 * se
    with pytest.raises(ValueError, match="rng"):
        evaluate(model, wvf.q, comps, fixed_operator("or"), eps, wvf.bounds, None)


def test_exact_evaluation_is_policy_evaluation(vi9):
    model, wvf = vi9
    comps = wvf.compositions("not")
    v, p = evaluate_exact(model, wvf.q, comps, fixed_operator("not"), wvf.bounds)
    lo, hi = wvf.bounds
    qc = (wvf.q[lo] + wvf.q[hi]) - wvf.q[comps.operands[:, 0]]
    v2, p2 = evaluate_policy(model, greedy_actions(qc), comps.target)
    np.testing.assert_array_equal(v, v2)
    np.testing.assert_array_equal(p, p2)


def test_testing_phase_tidy_rows_share_episodes(vi9):
    import pandas as pd

    from neatcomp.evaluate import TIDY_COLUMNS, run_testing_phase

    model, wvf = vi9
    comps = wvf.compositions("and")
    ops = {"fixed": fixed_operator("and"), "fixed_again": fixed_operator("and"),
           "or_as_and": fixed_operator("or")}
    rows = run_testing_phase(model, wvf.q, comps, wvf.bounds, ops, seed=3, n_episodes=2000,
                             experiment="and_optimality", setting="1.0", run=3)
    df = pd.DataFrame(rows)
    assert tuple(df.columns) == TIDY_COLUMNS
    ret = df[df.metric == "mean_return"].set_index("operator")["value"]
    assert ret["fixed"] == ret["fixed_again"] == pytest.approx(ret["optimal"])  # same episodes
    assert ret["or_as_and"] < ret["fixed"]
    again = run_testing_phase(model, wvf.q, comps, wvf.bounds, ops, seed=3, n_episodes=2000)
    assert [r["value"] for r in again] == df["value"].tolist()  # a seed fixes the test set

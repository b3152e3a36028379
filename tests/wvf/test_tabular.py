import numpy as np
import pytest

from neatcomp.envs.fourrooms import FourRoomsEnv
from neatcomp.mdp import evaluate_policy, greedy_actions, optimal_returns, tabular_model
from neatcomp.tasks import desired_matrix, pairwise_base_tasks
from neatcomp.wvf.defaults import (
    DETERMINISTIC,
    learner_config,
    qlearning_defaults,
    tolerance_default,
)
from neatcomp.wvf.tabular import QLearningConfig, measure_convergence, q_learning, train_wvf_set


def _base(model):
    return desired_matrix(pairwise_base_tasks(model.n_goals), model.n_goals, bounds=False)


@pytest.mark.parametrize("layout,learner,budget,every", [
    ("9x9", DETERMINISTIC, 6000, 50),
    # today's learner needs ~11,500 episodes on 13x13 (minutes); the default's reference
    # scheme ~2,000
    ("13x13", learner_config("reference", 0.0), 4000, 100),
])
def test_trained_to_n_reaches_optimum_from_every_start(layout, learner, budget, every):
    model = tabular_model(FourRoomsEnv(layout=layout))
    base = _base(model)
    conv = measure_convergence(model, base, budget, every, np.random.default_rng(3), learner)
    assert conv.n > 0, "did not converge within the budget"
    assert conv.n < budget
    # Re-running the same stream for exactly N episodes reproduces the N checkpoint.
    q = q_learning(model, base, conv.n, np.random.default_rng(3), learner)
    v, _ = evaluate_policy(model, greedy_actions(q), base)
    np.testing.assert_allclose(v, optimal_returns(model, base), atol=1e-9)
    # ... and it was not optimal one checkpoint earlier, for the slowest task.
    slowest = int(np.argmax(conv.per_task))
    k = int(np.flatnonzero(conv.checkpoints == conv.n)[0])
    assert conv.returns[k - 1, slowest] < conv.optimal[slowest] - 1e-6


def test_slip_converges_within_tolerance():
    model = tabular_model(FourRoomsEnv(layout="9x9", slip=0.15))
    base = _base(model)
    conv = measure_convergence(model, base, 8000, 100, np.random.default_rng(0),
                               qlearning_defaults(0.15), tolerance_default(0.15))
    assert 0 < conv.n < 8000


def test_seed_fixes_result_bit_for_bit():
    model = tabular_model(FourRoomsEnv(layout="9x9", slip=0.1))
    base = _base(model)
    a = train_wvf_set(model, base, 200, seed=4)
    b = train_wvf_set(model, base, 200, seed=4)
    c = train_wvf_set(model, base, 200, seed=5)
    assert np.array_equal(a.q, b.q) and a.meta == b.meta
    assert not np.array_equal(a.q, c.q)


def test_every_goal_is_updated_on_each_transition():
    """One episode from a goal cell that stays: every world goal's entry moves."""
    model = tabular_model(FourRoomsEnv(layout="9x9"))
    desired = np.array([[True, False, False, False]])
    cfg = QLearningConfig(alpha=1.0, epsilon=0.0, q_init=0.0)
    # With q_init 0 and epsilon 0 the first greedy action is random among ties; force the
    # start on G1 and search a seed whose first action is stay.
    for seed in range(200):
        rng = np.random.default_rng(seed)
        q = q_learning(model.__class__(**{**model.__dict__,
                                          "start_states": np.array([model.goals[0]])}),
                       desired, 1, rng, cfg)
        g1 = model.goals[0]
        if q[0, g1, 0, 4] != 0.0:
            break
    assert q[0, g1, 0, 4] == 4.0  # the desired goal itself
    assert (q[0, g1, 1:, 4] == model.default_rbar_min()).all()  # the other world goals


def test_quality_metadata_levels():
    model = tabular_model(FourRoomsEnv(layout="9x9"))
    base = _base(model)
    low = train_wvf_set(model, base, 100, seed=0)
    high = train_wvf_set(model, base, 3000, seed=0)
    ql, qh = (np.mean(w.meta["quality"]["quality"][:6]) for w in (low, high))
    assert ql < qh <= 1.0 + 1e-12
    assert low.meta["quality"]["quality"][6] is None  # Qmin: undefined
    assert low.meta["episodes"] == 100 and low.meta["seed"] == 0


@pytest.mark.parametrize("kwargs", [{"alpha": 0.0}, {"alpha": 1.5}, {"epsilon": -0.1},
                                    {"alpha_decay": -1.0}])
def test_bad_qlearning_config(kwargs):
    with pytest.raises(ValueError, match=next(iter(kwargs))):
        QLearningConfig(**kwargs)

"""The WVF protocol's choices (issue 16): learner schemes and what N counts."""

import numpy as np
import pytest

from neatcomp.envs import make_env
from neatcomp.mdp import TabularModel, tabular_model
from neatcomp.wvf.defaults import LEARNERS, learner_config
from neatcomp.wvf.protocol import (
    FACTS,
    converged_sets,
    convergence_count,
    definition_under,
    exact_set,
    first_lasting,
    fixed_composition_optimal,
    protocol_facts,
    sets_at_levels,
    study_rows,
    train_at_optimality,
)
from neatcomp.wvf.tabular import QLearningConfig, q_learning

LEFT, RIGHT, STAY = 0, 1, 2


def _chain() -> TabularModel:
    """States 0 - 1 - 2; goal g0 at state 0 and g1 at state 2, where STAY ends the episode.
    Step -0.1, desired goal +1, undesired -1: r_min -1, r_max 1, diameter 2, so the
    extended-reward penalty is min(-1, (-1 - 1) * 2) = -4."""
    P = np.zeros((3, 3, 3))
    for s in range(3):
        P[s, LEFT, max(s - 1, 0)] = P[s, RIGHT, min(s + 1, 2)] = P[s, STAY, s] = 1.0
    term = np.full((3, 3), -1)
    term[0, STAY], term[2, STAY] = 0, 1
    return TabularModel(P=P, terminal_goal=term, goals=np.array([0, 2]), step_reward=-0.1,
                        desired_reward=1.0, undesired_reward=-1.0, max_steps=10,
                        start_states=np.array([1]))


class _Scripted:
    """A random stream whose actions are given: every start is state 1 (the only one), every
    exploration draw explores, and the actions come from ``actions`` in order."""

    def __init__(self, actions):
        self.actions = list(actions)

    def integers(self, high, size):
        if high == 1:  # the start state
            return np.zeros(size, dtype=np.int64)
        return np.array([self.actions.pop(0) for _ in range(size)])

    def random(self, size=None):
        return np.zeros(size)


def test_the_reference_scheme_updates_as_worked_out_by_hand():
    """One task (g0 desired), alpha 1, epsilon 1, Q0 0, goals known once reached. Episode 1:
    RIGHT to 2 (no goal known: nothing learned), STAY at g1 (g1 becomes known: Q[2, g1,
    STAY] = -1, the undesired reward). Episode 2: LEFT to 0 (only g1 known: Q[1, g1, LEFT] =
    -0.1 + max Q[0, g1] = -0.1), STAY at g0 (g0 now known: Q[0, g0, STAY] = +1; for g1 the
    episode ended at another goal: the penalty, -4). Episode 3: RIGHT to 2 (both known:
    Q[1, g0, RIGHT] = -0.1 + max Q[2, g0] = -0.1, Q[1, g1, RIGHT] = -0.1 + max(0, 0, -1)
    = -0.1), then STAY at g1: Q[2, g1, STAY] = -1 again, Q[2, g0, STAY] = -4."""
    model = _chain()
    desired = np.array([[True, False]])
    cfg = LEARNERS["reference"][0]
    assert (cfg.alpha, cfg.epsilon, cfg.q_init, cfg.discover_goals) == (1.0, 1.0, 0.0, True)
    q = q_learning(model, desired, 3, _Scripted([RIGHT, STAY, LEFT, STAY, RIGHT, STAY]), cfg)
    want = np.zeros((1, 3, 2, 3))
    want[0, 2, 1, STAY] = -1.0
    want[0, 1, 1, LEFT] = -0.1
    want[0, 0, 0, STAY], want[0, 0, 1, STAY] = 1.0, -4.0
    want[0, 1, 0, RIGHT] = want[0, 1, 1, RIGHT] = -0.1
    want[0, 2, 0, STAY] = -4.0
    np.testing.assert_allclose(q, want, rtol=0, atol=1e-12)
    # with every goal known from the start, the first step already learns for both goals
    eager = QLearningConfig(alpha=1.0, epsilon=1.0, q_init=0.0)
    q = q_learning(model, desired, 1, _Scripted([RIGHT, STAY]), eager)
    assert q[0, 1, 0, RIGHT] == q[0, 1, 1, RIGHT] == -0.1
    assert q[0, 2, 0, STAY] == -4.0 and q[0, 2, 1, STAY] == -1.0


def test_first_lasting_is_the_checkpoint_from_which_it_holds_to_the_end():
    cps = [0, 50, 100, 150, 200]
    assert first_lasting(cps, [False, True, False, True, True]) == 150
    assert first_lasting(cps, [True] * 5) == 0
    assert first_lasting(cps, [True, True, True, True, False]) == -1


@pytest.fixture(scope="module")
def fr9():
    return make_env({"layout": "9x9", "reward": "standard", "slip": 0.0})


@pytest.mark.parametrize("definition", ["composition", "values"])
def test_a_definition_fires_for_the_reference_scheme_and_not_for_todays(fr9, definition):
    """Within 2,500 episodes the reference scheme's whole set converges (fixed AND, OR and
    NOT optimal everywhere; |Q - Q*| below 0.01), today's does not (its avoided goals keep
    their optimistic start values), although both schemes' policies do."""
    ref = convergence_count(fr9, 2500, 50, 0, "reference", definition)
    today = convergence_count(fr9, 2500, 50, 0, "today", definition)
    assert 0 < ref.n <= 2500 and today.n == -1
    if definition == "composition":
        assert ref.criterion[-1] == 1.0 and today.criterion[-1] < 0.95
    else:
        assert ref.criterion[-1] < 0.01 and today.criterion[-1] > 1.0
    assert (ref.per_task >= 0).all() and (today.per_task >= 0).all()


def test_policy_n_is_todays_and_a_set_at_composition_n_composes_optimally(fr9):
    policy = convergence_count(fr9, 10_000, 50, 0)
    assert policy.n == 2350 and policy.definition == "policy"  # as before issue 16
    comp = convergence_count(fr9, 2500, 50, 0, "reference", "composition")
    wvf = train_at_optimality(fr9, 1.0, comp.n, 0, "reference")
    assert fixed_composition_optimal(tabular_model(fr9), wvf.q, wvf.desired, 1e-6) == 1.0
    assert wvf.meta["qlearning"]["discover_goals"] is True


def test_learner_names_and_mappings():
    assert learner_config("today", 0.0) == LEARNERS["today"][0]
    assert learner_config("today", 0.1) == LEARNERS["today"][1]
    mapping = {"alpha": 0.5, "alpha_decay": 0.0, "epsilon": 0.2, "q_init": -1.0,
               "discover_goals": False}
    assert learner_config(mapping, 0.2) == QLearningConfig(**mapping)
    with pytest.raises(ValueError, match="learner: got 'fast'"):
        learner_config("fast", 0.0)
    with pytest.raises(ValueError, match="learner.gamma: unknown key"):
        learner_config({**mapping, "gamma": 0.9}, 0.0)


def test_one_run_gives_every_levels_set_bit_for_bit(fr9):
    """A fresh run per level (the wvf stages) and one run read at each level's episodes
    (the protocol study) are the same sets."""
    for learner in ("today", "reference"):
        sets = sets_at_levels(tabular_model(fr9), 300, [0.15, 0.5, 1.0], 4,
                              learner_config(learner, 0.0))
        for level, q in sets.items():
            assert np.array_equal(q, train_at_optimality(fr9, level, 300, 4, learner).q)


def test_on_exact_wvfs_every_fixed_operator_scores_one(vi9):
    """The Boolean algebra is optimal on optimal WVFs: every base task and every fixed AND,
    OR and NOT composition is optimal from every start."""
    model, wvf = vi9
    rows = study_rows(model, 0.0, {1.0: wvf.q})
    assert {r["task"] for r in rows} == {"base", "and", "or", "not"}
    for r in rows:
        assert r["optimal_fraction"] == 1.0 and r["score"] == pytest.approx(1.0), r


def _rows(scores: dict, fractions: dict):
    """Study rows of one seed: {(task, level): score} and {(task, level): optimal fraction}
    (1 where not given)."""
    return [{"seed": 0, "level": lv, "task": t, "score": v,
             "optimal_fraction": fractions.get((t, lv), 1.0)} for (t, lv), v in scores.items()]


def test_the_thesis_facts_hold_where_they_must_and_not_where_they_must_not():
    levels = [0.15, 0.45, 0.75, 0.9, 1.0]
    base, conj = [0.3, 0.8, 0.99, 1.0, 1.0], [0.2, 0.7, 0.8, 0.9, 1.0]
    scores = {("base", lv): s for lv, s in zip(levels, base, strict=True)}
    scores |= {("and", lv): s for lv, s in zip(levels, conj, strict=True)}
    scores |= {(k, lv): 1.0 for k in ("or", "not") for lv in levels}
    min_loses = {("and", lv): s for lv, s in zip(levels, conj, strict=True)}
    facts = protocol_facts(_rows(scores, min_loses))
    assert set(facts) == set(FACTS) and all(f["holds"] for f in facts.values()), facts
    assert facts["d"]["value"]["and_optimal_fraction_max"] == 0.9
    # a set whose min is optimal on 95% of the pairs at 90% (nothing left for a learned AND
    # there), whose base tasks are good at 15% and still rising at 75%, and whose NOT is not
    # optimal at 100%
    early = dict(scores) | {("base", 0.15): 0.9, ("base", 0.75): 0.9}
    facts = protocol_facts(_rows(early, min_loses | {("and", 0.9): 0.95, ("not", 1.0): 0.8}))
    assert not any(f["holds"] for f in facts.values()), facts
    assert facts["b"]["value"]["worst_optimal_fraction"] == 0.8
    assert facts["a"]["value"]["plateau_spread"] == pytest.approx(0.1)
    # N not reached: nothing to say
    assert all(f["holds"] is None for f in protocol_facts([]).values())


def test_converged_sets_are_trained_to_n_one_per_seed(fr9):
    conv, sets = converged_sets(fr9, [3, 5], "reference", "composition", 2500, 50, 0)
    assert conv.n > 0 and conv.definition == "composition" and len(sets) == 2
    for seed, wvf in zip([3, 5], sets, strict=True):
        assert wvf.meta["seed"] == seed and wvf.meta["episodes"] == conv.n
        assert wvf.meta["optimality"] == 1.0 and wvf.meta["convergence_episodes"] == conv.n
        assert np.array_equal(wvf.desired, exact_set(fr9).desired)
    # not reached: no sets (today's scheme never gets its avoided goals' values right)
    conv, sets = converged_sets(fr9, [0], "today", "values", 500, 50, 0)
    assert conv.n == -1 and sets == []


def test_under_slip_converged_sets_count_policy_convergence():
    assert definition_under("values", 0.1) == "policy"
    assert definition_under("composition", 0.05) == "policy"
    assert definition_under("values", 0.0) == "values"
    assert definition_under("composition", 0.0) == "composition"
    assert definition_under("policy", 0.25) == "policy"

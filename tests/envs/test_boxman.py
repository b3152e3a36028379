import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import neatcomp  # noqa: F401
from neatcomp.envs.boxman import COLLECT, LAYOUT, OBJECTS, BoxmanEnv, base_desired
from neatcomp.mdp import optimal_returns, tabular_model, value_iteration_wvf
from neatcomp.tasks import compositions, desired_matrix


def test_check_env_and_registration():
    env = gym.make("neatcomp/Boxman-v0")
    check_env(env.unwrapped)
    assert env.observation_space.shape == (84, 84, 3)
    assert env.observation_space.dtype == np.uint8


def test_geometry_objects_and_starts():
    env = BoxmanEnv()
    assert env.world.shape == (10, 10) and env.n_states == 58
    assert [env.world.cells[g] for g in env.goals] == [
        (1, 1), (1, 7), (1, 8), (8, 1), (6, 3), (7, 7)]
    assert [o[0] for o in OBJECTS] == ["beige square", "beige circle", "blue circle",
                                       "blue square", "purple square", "purple circle"]
    assert len(env.start_states) == 52 and not set(env.goals) & set(env.start_states.tolist())
    free = [(i, j) for i, r in enumerate(LAYOUT) for j, ch in enumerate(r) if ch != "#"]
    assert env.world.cells == free


def test_rewards_and_collect():
    env = BoxmanEnv()
    beige_square = int(env.goals[0])
    env.reset(seed=0, options={"start": int(env.start_states[0]), "task": [0, 1]})
    env.state = beige_square  # stand on the object
    _, r, term, trunc, info = env.step(COLLECT)
    assert (r, term, trunc, info["success"]) == (2.0, True, False, True)
    env.reset(options={"start": int(env.start_states[0]), "task": [2]})
    env.state = beige_square
    _, r, term, _, info = env.step(COLLECT)
    assert (r, term, info["success"]) == (-0.1, True, False)
    env.reset(options={"start": int(env.start_states[0])})
    _, r, term, _, _ = env.step(COLLECT)  # not on an object: a plain step
    assert (r, term) == (-0.1, False)


def test_step_limit_is_12():
    env = BoxmanEnv()
    env.reset(seed=1)
    for _ in range(12):
        _, _, term, trunc, _ = env.step(COLLECT if env.state not in env.goals else 0)
        assert not term
    assert trunc


def test_distinct_states_render_distinct_images_and_terminal_shows_collection():
    env = BoxmanEnv()
    images = {env.draw(s).tobytes() for s in range(env.n_states)}
    assert len(images) == env.n_states
    for k, g in enumerate(env.goals):
        collected = env.draw(int(g), collected=k)
        assert not np.array_equal(collected, env.draw(int(g)))
    # Colours and shapes are distinguishable: the six object patches differ pairwise.
    img = env.draw(int(env.start_states[0]))
    patches = {img[2 + r * 8:10 + r * 8, 2 + c * 8:10 + c * 8].tobytes()
               for _, _, _, (r, c) in OBJECTS}
    assert len(patches) == 6


def test_task_counts():
    base = base_desired()
    assert [len(compositions(k, base)) for k in ("and", "or", "not")] == [6, 10, 5]
    assert (compositions("and", base).target.sum(axis=1) == 1).all()


@pytest.mark.parametrize("kind", ["and", "or", "not"])
def test_boolean_algebra_theorem_holds_in_boxman(kind):
    """min / max / negation of optimal WVFs are the optimal WVFs of the composed tasks."""
    from neatcomp.evaluate import evaluate_exact
    from neatcomp.operators import fixed_operator
    from neatcomp.wvf import WVFSet

    model = tabular_model(BoxmanEnv())
    desired = np.concatenate([base_desired(), desired_matrix([], 6)])
    wvf = WVFSet(value_iteration_wvf(model, desired), desired, model.goals)
    comps = wvf.compositions(kind)
    composed_q = value_iteration_wvf(model, comps.target)
    from neatcomp.evaluate import compose

    got = compose(wvf.q, comps, fixed_operator(kind), np.arange(len(comps)), wvf.bounds)
    np.testing.assert_allclose(got, composed_q, atol=1e-9)
    # And the composed greedy policies earn exactly what the composed tasks' own optimal
    # WVFs earn, from every start; never more than the step-limited optimum.
    from neatcomp.mdp import evaluate_policy, greedy_actions

    v, _ = evaluate_exact(model, wvf.q, comps, fixed_operator(kind), wvf.bounds)
    own, _ = evaluate_policy(model, greedy_actions(composed_q), comps.target)
    np.testing.assert_allclose(v, own[:, model.start_states], atol=1e-12)
    reachable = optimal_returns(model, comps.target)[:, model.start_states]
    assert np.all(v <= reachable + 1e-9)

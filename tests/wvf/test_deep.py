import numpy as np
import pytest

torch = pytest.importorskip("torch")

from neatcomp.envs.boxman import COLLECT, BoxmanEnv, base_desired  # noqa: E402
from neatcomp.mdp import tabular_model  # noqa: E402
from neatcomp.wvf.deep import (  # noqa: E402
    DQNConfig,
    checkpoint_hash,
    extended_targets,
    greedy_return,
    make_network,
    render_table,
    tabulate,
    train_dqn,
)


@pytest.fixture(scope="module")
def boxman():
    env = BoxmanEnv()
    return env, tabular_model(env), render_table(env)


def test_wvf_target_for_a_wrong_goal_is_rbar_min():
    rewards = torch.tensor([2.0, -0.1, -0.1])
    term = torch.tensor([1, 3, -1])  # terminated at goal 1, at goal 3, not terminated
    next_max = torch.arange(18, dtype=torch.float32).view(3, 6)
    y = extended_targets(rewards, term, next_max, 6, rbar_min=-29.4)
    assert y[0, 1] == 2.0 and torch.all(y[0, [0, 2, 3, 4, 5]] == -29.4)
    assert y[1, 3] == pytest.approx(-0.1) and torch.all(y[1, [0, 1, 2, 4, 5]] == -29.4)
    assert torch.allclose(y[2], -0.1 + next_max[2])


def test_model_dynamics_equal_env_steps(boxman):
    env, model, _ = boxman
    rng = np.random.default_rng(0)
    task = [0, 4]
    desired = np.isin(np.arange(6), task)
    rewards = model.rewards(desired)
    for _ in range(200):
        s = int(rng.choice(model.start_states))
        env.reset(seed=1, options={"start": s, "task": task})
        for _ in range(12):
            a = int(rng.integers(5))
            _, r, term, trunc, info = env.step(a)
            assert r == pytest.approx(rewards[s, a])
            assert term == (model.terminal_goal[s, a] >= 0)
            if term:
                break
            assert info["state"] == model.next_state[s, a]
            s = info["state"]


def test_tabulated_values_equal_the_network(boxman):
    _, model, images = boxman
    net = make_network(6, 5, DQNConfig())
    table = tabulate(net, images, batch=7)
    with torch.no_grad():
        direct = net(torch.from_numpy(images)).double().numpy()
    np.testing.assert_allclose(table, direct, rtol=0, atol=1e-6)
    assert table.shape == (58, 6, 5)


def test_same_seed_same_weights(boxman):
    _, model, images = boxman
    cfg = DQNConfig(learning_starts=50, batch_size=16, target_update=50)
    a, _ = train_dqn(model, images, base_desired()[0], 200, seed=3, config=cfg)
    b, _ = train_dqn(model, images, base_desired()[0], 200, seed=3, config=cfg)
    c, _ = train_dqn(model, images, base_desired()[0], 200, seed=4, config=cfg)
    assert checkpoint_hash(a) == checkpoint_hash(b) != checkpoint_hash(c)


@pytest.mark.slow
def test_short_training_beats_random(boxman):
    _, model, images = boxman
    desired = base_desired()[3]  # circles: three objects
    cfg = DQNConfig(epsilon_decay_steps=2000, learning_starts=300)
    net, history = train_dqn(model, images, desired, 4000, seed=0, config=cfg)
    trained = greedy_return(model, tabulate(net, images), desired)
    untrained = greedy_return(model, tabulate(make_network(6, 5, cfg), images), desired)
    rng = np.random.default_rng(0)
    rand = greedy_return(model, rng.normal(size=(58, 6, 5)), desired)
    assert trained > max(untrained, rand) + 1.0
    assert {"step", "return", "epsilon", "loss"} <= set(history[-1])
    assert COLLECT == 4

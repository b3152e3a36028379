import numpy as np
import pytest

torch = pytest.importorskip("torch")

from neatcomp.envs.boxman import COLLECT, BoxmanEnv, base_desired  # noqa: E402
from neatcomp.mdp import tabular_model  # noqa: E402
from neatcomp.wvf.deep import (  # noqa: E402
    DQNConfig,
    checkpoint_hash,
    checkpoint_networks,
    extended_targets,
    greedy_return,
    load_checkpoint,
    make_network,
    measure_deep_convergence,
    render_table,
    save_checkpoint,
    set_desired,
    tabulate,
    tabulate_checkpoint,
    train_deep_networks,
    train_dqn,
)
from neatcomp.wvf.store import WVFSet  # noqa: E402

SMALL = DQNConfig(learning_starts=50, batch_size=64, target_update=50, n_envs=4)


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


def test_multi_head_targets_use_each_heads_reward():
    rewards = torch.tensor([[2.0, -0.1], [-0.1, -0.1]])  # (B=2, T=2)
    term = torch.tensor([0, -1])
    nv = torch.zeros(2, 2, 6)
    y = extended_targets(rewards, term, nv, 6, rbar_min=-5.0)
    assert y[0, 0, 0] == 2.0 and y[0, 1, 0] == pytest.approx(-0.1)
    assert torch.all(y[0, :, 1:] == -5.0) and torch.allclose(y[1], torch.full((2, 6), -0.1))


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
    net = make_network(6, 5, DQNConfig(), n_heads=3, mean_image=images.mean(axis=0))
    table = tabulate(net, images, batch=7)
    with torch.no_grad():
        direct = net(torch.from_numpy(images)).double().numpy()
    np.testing.assert_allclose(table, direct, rtol=0, atol=1e-6)
    assert table.shape == (58, 3, 6, 5)


def test_inputs_computed_once_give_the_networks_values_bit_for_bit(boxman):
    """Training computes the layers' input of every rendered state once and indexes it (for
    acting and for each gradient step): the values, and so the training, must be the bits
    a forward pass over the pictures gives, for any batch of states."""
    _, model, images = boxman
    net = make_network(6, 5, DQNConfig(), n_heads=3, mean_image=images.mean(axis=0))
    pictures = torch.from_numpy(images)
    x_all = net.inputs(pictures)
    rng = np.random.default_rng(0)
    with torch.no_grad():
        assert torch.equal(net.values(x_all), net(pictures))
        for n in (1, 8, 1024):
            s = torch.from_numpy(rng.integers(len(images), size=n))
            assert torch.equal(net.values(x_all[s]), net(pictures[s]))


def test_tabulated_values_do_not_depend_on_the_callers_thread_count(boxman):
    """Dask workers run stages with OMP_NUM_THREADS=1, a plain `dvc repro` with every core:
    the tabulated WVFs must be the same bits either way."""
    _, model, images = boxman
    net = make_network(6, 5, DQNConfig(), n_heads=3, mean_image=images.mean(axis=0))
    before = torch.get_num_threads()
    tables = []
    try:
        for threads in (1, 2, 4):
            torch.set_num_threads(threads)
            tables.append(tabulate(net, images))
            assert torch.get_num_threads() == threads  # the caller's setting is left alone
    finally:
        torch.set_num_threads(before)
    assert all(np.array_equal(tables[0], t) for t in tables[1:])


@pytest.mark.parametrize("multitask", [True, False])
def test_tabulated_wvf_set_equals_calling_the_networks(boxman, tmp_path, multitask):
    _, model, images = boxman
    desired = set_desired(base_desired())
    cfg = DQNConfig(**{**SMALL.to_dict(), "channels": (4, 8), "hidden": 16,
                       "multitask": multitask})
    ckpt, hist = train_deep_networks(model, images, desired, 120, seed=0, config=cfg)
    assert len(ckpt["networks"]) == (1 if multitask else 7)
    sha = save_checkpoint(ckpt, tmp_path / "c.pt")
    loaded, sha2 = load_checkpoint(tmp_path / "c.pt")
    assert sha == sha2
    wvf = tabulate_checkpoint(model, images, loaded, sha)
    wvf.save(tmp_path / "w.npz")
    back = WVFSet.load(tmp_path / "w.npz")
    assert back.meta["checkpoint_sha256"] == sha and back.q.shape == (7, 58, 6, 5)
    for rows, net in checkpoint_networks(loaded):
        with torch.no_grad():
            direct = net(torch.from_numpy(images)).double().numpy()
        for h, t in enumerate(rows):
            np.testing.assert_allclose(back.q[t], direct[:, h], rtol=0, atol=1e-6)


def test_damaged_checkpoint_is_a_clear_error(tmp_path):
    (tmp_path / "bad.pt").write_bytes(b"not a checkpoint")
    with pytest.raises(ValueError, match="not a readable DQN checkpoint"):
        load_checkpoint(tmp_path / "bad.pt")


def test_same_seed_same_weights(boxman):
    _, model, images = boxman
    d = base_desired()[:1]
    a, _ = train_dqn(model, images, d, 200, seed=3, config=SMALL)
    b, _ = train_dqn(model, images, d, 200, seed=3, config=SMALL)
    c, _ = train_dqn(model, images, d, 200, seed=4, config=SMALL)
    assert checkpoint_hash(a) == checkpoint_hash(b) != checkpoint_hash(c)


def test_steps_are_counted_exactly(boxman):
    _, model, images = boxman
    seen = []
    _, hist = train_dqn(model, images, base_desired()[:2], 203, seed=0, config=SMALL,
                        eval_every=50, callback=lambda step, table, info: seen.append(step))
    assert seen == [52, 100, 152, 200]  # vector steps of 4 environments
    assert all(e["step"] <= 203 for e in hist) and {e["task"] for e in hist} <= {0, 1}


def test_bad_dqn_params_name_the_key():
    with pytest.raises(ValueError, match="dqn.lr"):
        DQNConfig.from_dict({"lr": -1.0})
    with pytest.raises(ValueError, match="unknown keys"):
        DQNConfig.from_dict({"learning_rate": 0.1})
    with pytest.raises(ValueError, match="dqn.multitask"):
        DQNConfig.from_dict({"multitask": "yes"})


@pytest.mark.slow
def test_short_training_beats_random(boxman):
    _, model, images = boxman
    desired = base_desired()[3:4]  # circles: three objects
    net, history = train_dqn(model, images, desired, 4000, seed=0)
    trained = greedy_return(model, tabulate(net, images)[:, 0], desired[0])
    untrained = greedy_return(model, tabulate(make_network(6, 5, DQNConfig()), images)[:, 0],
                              desired[0])
    rng = np.random.default_rng(0)
    rand = greedy_return(model, rng.normal(size=(58, 6, 5)), desired[0])
    assert trained > max(untrained, rand) + 1.0
    assert {"step", "return", "epsilon", "loss"} <= set(history[-1])
    assert COLLECT == 4


def test_convergence_reports_per_task_checkpoints(boxman):
    _, model, images = boxman
    conv = measure_deep_convergence(model, images, base_desired()[:2], 200, 100, 0,
                                    DQNConfig(**{**SMALL.to_dict(), "multitask": True}))
    assert conv.returns.shape == (2, 2) and list(conv.checkpoints) == [100, 200]

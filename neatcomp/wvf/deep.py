"""Deep world value functions: a goal-conditioned DQN from pixels (thesis §2.3 Algorithm 1,
§5.2; spec S9), in torch.

A network maps an 84x84x3 image to Q-bar for every goal and action in one forward pass,
shape (G, A) per task. Every stored transition trains all goals at once, because the
extended reward of each goal is known: terminating at goal g' pays the task reward for
g = g' and r̄_min for every other goal; other transitions bootstrap from the target network.

Two layouts (``DQNConfig.multitask``): one network per task (base tasks and bounds, as in
the thesis), each trained on its own experience; or one network with a head per task, all
heads trained on the same experience (each environment follows one task's head per
episode, in turn).

What makes this fast on a CPU without changing the algorithm:

* Observations are a pure function of the tabular state, so the replay buffer stores state
  indices and the images come from a table rendered once. One forward pass over the
  rendered states per gradient step serves the whole minibatch (the same outputs as a
  batch of images, at a cost that does not grow with the batch size), and the target
  network is read over all states once per target copy. The layers' input of every
  rendered state (pixels scaled, mean picture subtracted) is computed once per training.
* ``n_envs`` environments step in lockstep (vectorised numpy on the exact model, whose
  dynamics the tests check against the environment's ``step``).
* The first convolution (kernel 10, stride 8) lines up with the 8-pixel cells of the
  picture, so its output is one feature vector per grid cell.

Optimality (S3 with steps) is measured by tabulating the network over every state and
evaluating its greedy policy exactly with the tabular model: no Monte Carlo noise.
"""

from __future__ import annotations

import contextlib
import hashlib
import io
import random

import numpy as np

from neatcomp.hyper import DQNConfig
from neatcomp.mdp import TabularModel, evaluate_policy, greedy_actions, optimal_returns


def _torch():
    import torch

    return torch


def make_network(n_goals: int, n_actions: int, config: DQNConfig, n_heads: int = 1,
                 mean_image: np.ndarray | None = None):
    """A small CNN for the 84x84 flat-colour pictures; output (batch, n_heads, G, A).

    ``mean_image`` (84, 84, 3), the mean picture over the states, is subtracted from every
    input (stored with the weights): what is left is mostly the agent, which is what the
    values depend on.
    """
    torch = _torch()
    nn = torch.nn
    c1, c2 = config.channels

    class GoalQNet(nn.Module):
        def __init__(self):
            super().__init__()
            self.features = nn.Sequential(
                nn.Conv2d(3, c1, kernel_size=10, stride=8), nn.ReLU(),          # 84 -> 10
                nn.Conv2d(c1, c2, kernel_size=3, stride=2, padding=1), nn.ReLU(),  # -> 5
                nn.Flatten())
            self.head = nn.Sequential(nn.Linear(c2 * 5 * 5, config.hidden), nn.ReLU(),
                                      nn.Linear(config.hidden, n_heads * n_goals * n_actions))
            self.shape = (n_heads, n_goals, n_actions)
            mean = np.zeros((84, 84, 3)) if mean_image is None else mean_image
            self.register_buffer("mean", torch.tensor(
                np.asarray(mean, np.float32).transpose(2, 0, 1) / 255.0))

        def inputs(self, images):
            """The layers' input of uint8 pictures (B, 84, 84, 3): elementwise, so a
            row of it is the same floats whatever batch it was computed in."""
            return images.permute(0, 3, 1, 2).float().div_(255.0) - self.mean

        def values(self, x):  # x from inputs()
            return self.head(self.features(x)).view(-1, *self.shape)

        def forward(self, images):  # uint8 (B, 84, 84, 3)
            return self.values(self.inputs(images))

    return GoalQNet()


def seed_everything(seed: int) -> None:
    """Seed python, numpy and torch (CPU), and make torch deterministic."""
    torch = _torch()
    random.seed(seed)
    np.random.seed(seed % (2**32))
    torch.manual_seed(seed)
    torch.use_deterministic_algorithms(True)


def render_table(env) -> np.ndarray:
    """(S, 84, 84, 3) uint8: the observation of every state (no object collected)."""
    env = getattr(env, "unwrapped", env)
    return np.stack([env.draw(s) for s in range(env.n_states)])


def extended_targets(rewards, terminal_goal, next_values, n_goals: int, rbar_min: float):
    """Per-goal targets of a batch of transitions (torch tensors), gamma = 1.

    Args:
        rewards: (B,) or (B, T) task reward of each transition (per task).
        terminal_goal: (B,) goal number a transition terminated at, -1 if none.
        next_values: (B, G) or (B, T, G) bootstrap value of s' for each goal.
    Returns:
        (B, G) or (B, T, G): the task reward for the goal terminated at, r̄_min for every
        other goal of a terminating transition, reward + next value otherwise.
    """
    torch = _torch()
    lead = (1,) * (next_values.dim() - 1)
    tg = terminal_goal.view(-1, *lead)
    r = rewards.unsqueeze(-1)
    at_goal = tg == torch.arange(n_goals)
    r_term = torch.where(at_goal, r, torch.full_like(next_values, rbar_min))
    return torch.where(tg >= 0, r_term, r + next_values)


@contextlib.contextmanager
def _one_thread(torch):
    """torch on one intra-op thread: its reductions then add in one order, so results are
    bit for bit the same whatever the core count (or OMP_NUM_THREADS, which Dask workers
    set to 1)."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(threads)


def tabulate(net, images: np.ndarray, batch: int = 256) -> np.ndarray:
    """Q-bar (S, heads, G, A) float64 of a network over every state's image."""
    torch = _torch()
    out = []
    with torch.no_grad(), _one_thread(torch):
        for i in range(0, len(images), batch):
            out.append(net(torch.from_numpy(images[i:i + batch])).double().numpy())
    return np.concatenate(out)


def checkpoint_hash(net) -> str:
    """SHA-256 of a network's parameters (exact bytes, in state-dict order)."""
    h = hashlib.sha256()
    for k, v in net.state_dict().items():
        h.update(k.encode())
        h.update(v.detach().cpu().numpy().tobytes())
    return h.hexdigest()


def _epsilon(config: DQNConfig, step: int) -> float:
    frac = min(1.0, step / config.epsilon_decay_steps)
    return config.epsilon_start + (config.epsilon_end - config.epsilon_start) * frac


def train_dqn(model: TabularModel, images: np.ndarray, desired: np.ndarray, steps: int,
              seed: int, config: DQNConfig = DQNConfig(), eval_every: int = 0,
              callback=None, progress: bool = False):
    """Train one goal-conditioned DQN whose heads are the tasks ``desired`` (T, G).

    With T > 1 every environment follows one head's epsilon-greedy policy per episode, in
    turn, and each transition trains every head with that head's task reward. Episodes
    start uniformly on the model's start states. ``callback(step, table, info)`` runs every
    ``eval_every`` environment steps with the tabulated (S, T, G, A) values.
    Returns (net, history), history a list of per-episode dicts.
    """
    torch = _torch()
    config.validate()
    with _one_thread(torch):
        return _train(torch, model, images, np.atleast_2d(np.asarray(desired, bool)),
                      int(steps), int(seed), config, eval_every, callback, progress)


def _train(torch, model, images, desired, steps, seed, config, eval_every, callback,
           progress):
    seed_everything(seed)
    rng = np.random.default_rng(np.random.SeedSequence([seed, 0xD9]))
    T, G, A = desired.shape[0], model.n_goals, model.n_actions
    rbar_min = model.default_rbar_min() if config.rbar_min is None else config.rbar_min
    r_cap = float(np.max(model.rewards(np.ones(G, bool)))) if config.clip_bootstrap else None
    mean = images.mean(axis=0)
    net = make_network(G, A, config, T, mean)
    target = make_network(G, A, config, T, mean)
    target.load_state_dict(net.state_dict())
    opt = torch.optim.Adam(net.parameters(), lr=config.lr)
    # The pictures never change and the mean is a constant buffer (the same in both
    # networks), so the layers' input is computed once: half of a forward pass's work.
    x_all = net.inputs(torch.from_numpy(images))
    task_r = torch.from_numpy(model.rewards(desired).astype(np.float32))  # (T, S, A)
    nxt, term_goal = model.next_state, model.terminal_goal
    cap, E, B = config.buffer_size, config.n_envs, config.batch_size
    buf = {k: np.zeros(cap, np.int64) for k in ("s", "a", "s2", "tg")}
    size = ptr = 0
    history = []
    bar = None
    if progress:
        import sys

        from tqdm import tqdm

        # In a log (no terminal) a line every 30 s, not a redraw per step.
        bar = tqdm(total=steps, desc=f"DQN x{T}", unit="step", leave=False,
                   mininterval=0.5 if sys.stderr.isatty() else 30.0)
    with torch.no_grad():
        t_next = target.values(x_all)  # (S, T, G, A), refreshed at every target copy
    s = rng.choice(model.start_states, E)
    head = np.arange(E) % T
    t_ep = np.zeros(E, np.int64)
    ret = np.zeros(E)
    episodes = E
    step = updates = 0
    owed = 0.0
    loss_val = float("nan")
    env_idx = np.arange(E)
    while step < steps:
        n = min(E, steps - step)  # the last vector step may use fewer environments
        eps = _epsilon(config, step)
        with torch.no_grad():
            q = net.values(x_all[torch.from_numpy(s[:n])])  # (n, T, G, A)
        greedy = q[torch.arange(n), torch.from_numpy(head[:n])].max(dim=1).values.argmax(1)
        explore = rng.random(n) < eps
        a = np.where(explore, rng.integers(A, size=n), greedy.numpy())
        sn = s[:n]
        tg = term_goal[sn, a]
        s2 = np.where(tg >= 0, sn, nxt[sn, a])
        idx = (ptr + np.arange(n)) % cap
        buf["s"][idx], buf["a"][idx], buf["s2"][idx], buf["tg"][idx] = sn, a, s2, tg
        ptr, size = (ptr + n) % cap, min(size + n, cap)
        ret[:n] += task_r[head[:n], sn, a].numpy()
        t_ep[:n] += 1
        done = (tg >= 0) | (t_ep[:n] >= model.max_steps)
        for i in env_idx[:n][done]:
            history.append({"step": step + int(i) + 1, "task": int(head[i]),
                            "return": float(ret[i]), "length": int(t_ep[i]),
                            "epsilon": eps, "loss": loss_val})
            head[i] = episodes % T
            episodes += 1
        s[:n] = np.where(done, rng.choice(model.start_states, n), s2)
        t_ep[:n][done] = 0
        ret[:n][done] = 0.0
        prev, step = step, step + n
        if step >= config.learning_starts:
            owed += n * config.updates_per_step
            while owed >= 1.0:
                owed -= 1.0
                loss_val = _update(torch, net, opt, x_all, t_next, buf, size, B, rng,
                                   task_r, G, rbar_min, r_cap, config)
                updates += 1
                if updates % config.target_update == 0:
                    target.load_state_dict(net.state_dict())
                    with torch.no_grad():
                        t_next = target.values(x_all)
        if callback is not None and eval_every and step // eval_every != prev // eval_every:
            callback(step, tabulate(net, images), {"epsilon": eps, "loss": loss_val,
                                                   "updates": updates})
        if bar is not None:
            bar.update(n)
    if bar is not None:
        bar.close()
    return net, history


def _update(torch, net, opt, x_all, t_next, buf, size, B, rng, task_r, G, rbar_min, r_cap,
            config) -> float:
    """One gradient step on a minibatch of the replay buffer."""
    i = rng.integers(size, size=B)
    bs, ba, bs2, btg = (torch.from_numpy(buf[k][i]) for k in ("s", "a", "s2", "tg"))
    q_all = net.values(x_all)  # (S, T, G, A): every rendered state once serves the batch
    with torch.no_grad():
        if config.double:
            pick = q_all.detach()[bs2].argmax(dim=3, keepdim=True)
            nv = t_next[bs2].gather(3, pick).squeeze(3)  # (B, T, G)
        else:
            nv = t_next[bs2].max(dim=3).values
        if r_cap is not None:
            nv = nv.clamp(max=r_cap)
        r = task_r[:, bs, ba].T  # (B, T)
        y = extended_targets(r, btg, nv, G, rbar_min)
    q_sa = q_all[bs].gather(3, ba.view(-1, 1, 1, 1).expand(-1, q_all.shape[1], G, 1))
    q_sa = q_sa.squeeze(3)
    f = torch.nn.functional
    loss = f.smooth_l1_loss(q_sa, y) if config.huber else f.mse_loss(q_sa, y)
    opt.zero_grad()
    loss.backward()
    opt.step()
    return float(loss.detach())


def greedy_return(model: TabularModel, q: np.ndarray, desired: np.ndarray) -> float:
    """Exact mean step-limited return over start states of the greedy policy of q (S, G, A)."""
    v, _ = evaluate_policy(model, greedy_actions(q), desired)
    return float(v[model.start_states].mean())


def optimal_return(model: TabularModel, desired: np.ndarray) -> float:
    return float(optimal_returns(model, desired)[model.start_states].mean())


# --- WVF sets: training, checkpoints, tabulation -------------------------------------------

def set_desired(base_desired: np.ndarray) -> np.ndarray:
    """(T+2, G): the base tasks followed by the two bounds (all-False, all-True)."""
    from neatcomp.tasks import desired_matrix

    base_desired = np.asarray(base_desired, dtype=bool)
    return np.concatenate([base_desired, desired_matrix([], base_desired.shape[1], bounds=True)])


def _task_seed(seed: int, task: int) -> int:
    return int(np.random.SeedSequence([int(seed), int(task), 0x7A5]).generate_state(1)[0])


def _jobs(desired: np.ndarray, seed: int, config: DQNConfig):
    """(task rows, seed) of each network: one multi-head network, or one per task."""
    if config.multitask:
        return [(np.arange(len(desired)), int(seed))]
    return [(np.array([t]), _task_seed(seed, t)) for t in range(len(desired))]


def measure_deep_convergence(model: TabularModel, images: np.ndarray, base_desired,
                             max_steps: int, eval_every: int, seed: int,
                             config: DQNConfig = DQNConfig(), tolerance: float = 0.02,
                             progress: bool = False):
    """Convergence count N in environment steps (S3 with steps) of the base tasks.

    Every ``eval_every`` steps each task's network is tabulated and its greedy policy
    evaluated exactly; N per task is the first checkpoint from which that return stays
    within ``tolerance * max(1, |optimum|)`` of the optimum to the end of ``max_steps``.
    With ``config.multitask`` the heads of one network share the steps (and N counts the
    shared steps); otherwise each task's network has its own ``max_steps``.
    """
    from neatcomp.wvf.tabular import convergence_from_checkpoints

    desired = np.atleast_2d(np.asarray(base_desired, dtype=bool))
    returns = np.zeros((max_steps // eval_every, len(desired)))
    for rows, s in _jobs(desired, seed, config):
        k = [0]

        def record(step, table, info, rows=rows, k=k):
            for h, t in enumerate(rows):
                returns[k[0], t] = greedy_return(model, table[:, h], desired[t])
            k[0] += 1

        train_dqn(model, images, desired[rows], max_steps, s, config, eval_every, record,
                  progress)
    cps = eval_every * np.arange(1, len(returns) + 1)
    return convergence_from_checkpoints(model, desired, cps, returns, tolerance)


def train_deep_networks(model: TabularModel, images: np.ndarray, desired: np.ndarray,
                        steps: int, seed: int, config: DQNConfig = DQNConfig(),
                        progress: bool = False):
    """Train the networks of a WVF set (rows of ``desired``) for ``steps`` steps each.

    Returns (checkpoint, histories): the checkpoint is a dict holding every network's
    state dict and the task rows it answers, ready for :func:`save_checkpoint`.
    """
    desired = np.atleast_2d(np.asarray(desired, dtype=bool))
    nets, histories = [], []
    for rows, s in _jobs(desired, seed, config):
        net, hist = train_dqn(model, images, desired[rows], steps, s, config,
                              progress=progress)
        nets.append({"tasks": rows.tolist(), "seed": s, "state_dict": net.state_dict()})
        histories.append(hist)
    ckpt = {"format": "neatcomp-dqn-1", "config": config.to_dict(), "steps": int(steps),
            "seed": int(seed), "desired": desired.tolist(), "goals": model.goals.tolist(),
            "networks": nets}
    return ckpt, histories


def save_checkpoint(ckpt: dict, path) -> str:
    """Write a checkpoint atomically; returns the SHA-256 of the file's bytes."""
    torch = _torch()
    from neatcomp.io import write_atomic

    buf = io.BytesIO()
    torch.save(ckpt, buf)
    data = buf.getvalue()
    write_atomic(path, data)
    return hashlib.sha256(data).hexdigest()


def load_checkpoint(path) -> tuple[dict, str]:
    """(checkpoint, SHA-256 of the file); a file that is not a checkpoint raises ValueError."""
    torch = _torch()
    data = open(path, "rb").read()
    try:
        ckpt = torch.load(io.BytesIO(data), weights_only=True)
    except Exception as err:  # torch raises several types for a damaged file
        raise ValueError(f"{path}: not a readable DQN checkpoint ({err})") from err
    if not isinstance(ckpt, dict) or ckpt.get("format") != "neatcomp-dqn-1":
        raise ValueError(f"{path}: not a neatcomp DQN checkpoint")
    return ckpt, hashlib.sha256(data).hexdigest()


def checkpoint_networks(ckpt: dict):
    """[(task rows, network)] of a checkpoint, weights (and mean picture) loaded."""
    config = DQNConfig.from_dict(ckpt["config"])
    G = len(ckpt["goals"])
    out = []
    for entry in ckpt["networks"]:
        sd = entry["state_dict"]
        last = [k for k in sd if k.endswith(".weight")][-1]
        A = sd[last].shape[0] // (len(entry["tasks"]) * G)
        net = make_network(G, A, config, len(entry["tasks"]))
        net.load_state_dict(sd)
        out.append((entry["tasks"], net))
    return out


def tabulate_checkpoint(model: TabularModel, images: np.ndarray, ckpt: dict, sha256: str,
                        extra_meta: dict | None = None):
    """The S13 WVF set of a checkpoint: every network read over every state in a batch."""
    from neatcomp.wvf.store import WVFSet
    from neatcomp.wvf.tabular import quality

    desired = np.asarray(ckpt["desired"], dtype=bool)
    q = np.zeros((len(desired), model.n_states, model.n_goals, model.n_actions))
    for rows, net in checkpoint_networks(ckpt):
        table = tabulate(net, images)  # (S, heads, G, A)
        q[rows] = table.transpose(1, 0, 2, 3)
    meta = {"source": "dqn", "steps": ckpt["steps"], "seed": ckpt["seed"],
            "dqn": ckpt["config"], "checkpoint_sha256": sha256,
            "network_seeds": [n["seed"] for n in ckpt["networks"]],
            "quality": quality(model, q, desired)}
    meta.update(extra_meta or {})
    return WVFSet(q=q, desired=desired, goals=np.asarray(ckpt["goals"]), meta=meta)

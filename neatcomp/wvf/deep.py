"""Deep world value functions: a goal-conditioned DQN from pixels (thesis §2.3 Algorithm 1,
§5.2; spec S9), in torch.

One network per task (base tasks and bounds, as in the thesis) maps an 84x84x3 image to
Q-bar for every goal and action in one forward pass, shape (G, A). Every stored transition
trains all goals at once, because the extended reward of each goal is known: terminating at
goal g' pays the task reward for g = g' and r̄_min for every other goal; other transitions
bootstrap from the target network. Replay stores tabular state indices and actions (the
environment's observation is a pure function of the state, so images are looked up in a
cached render table), which keeps the buffer tiny and exact.

Optimality (S3 with steps): the greedy policy of a network is read off by tabulating it over
every state and evaluated exactly with the tabular model, so N (steps until the task's
greedy return is optimal within a tolerance) costs no Monte Carlo noise.
"""

from __future__ import annotations

import hashlib
import io
import random
from dataclasses import asdict, dataclass

import numpy as np

from neatcomp.mdp import TabularModel, evaluate_policy, greedy_actions, optimal_returns


@dataclass(frozen=True)
class DQNConfig:
    """Hyperparameters of the goal-conditioned DQN (thesis Algorithm 1)."""

    lr: float = 5e-4
    """Adam learning rate."""
    batch_size: int = 64
    """Minibatch of transitions per gradient step."""
    train_every: int = 1
    """Environment steps between gradient steps."""
    buffer_size: int = 50_000
    """Replay capacity (transitions)."""
    learning_starts: int = 500
    """Steps of pure exploration before learning."""
    target_update: int = 500
    """Steps between target-network copies."""
    epsilon_start: float = 1.0
    epsilon_end: float = 0.1
    epsilon_decay_steps: int = 10_000
    """Linear decay of epsilon from start to end over this many steps."""
    channels: tuple[int, int] = (16, 32)
    """Conv channels: kernel 4 stride 4, then kernel 3 stride 2."""
    hidden: int = 256
    """Width of the fully connected layer."""
    huber: bool = True
    """Smooth-L1 loss (else squared error)."""
    rbar_min: float | None = None
    """Extended-reward penalty; None = the model's default (spec S3)."""

    def to_dict(self) -> dict:
        d = asdict(self)
        d["channels"] = list(self.channels)
        return d


def _torch():
    import torch

    return torch


def make_network(n_goals: int, n_actions: int, config: DQNConfig):
    """A small CNN for 84x84 flat-colour images; output (batch, G, A)."""
    torch = _torch()
    nn = torch.nn
    c1, c2 = config.channels

    class GoalQNet(nn.Module):
        def __init__(self):
            super().__init__()
            self.features = nn.Sequential(
                nn.Conv2d(3, c1, kernel_size=4, stride=4), nn.ReLU(),   # 84 -> 21
                nn.Conv2d(c1, c2, kernel_size=3, stride=2), nn.ReLU(),  # 21 -> 10
                nn.Flatten())
            self.head = nn.Sequential(nn.Linear(c2 * 10 * 10, config.hidden), nn.ReLU(),
                                      nn.Linear(config.hidden, n_goals * n_actions))
            self.n_goals, self.n_actions = n_goals, n_actions

        def forward(self, images):  # uint8 (B, 84, 84, 3)
            x = images.permute(0, 3, 1, 2).float().div_(255.0)
            return self.head(self.features(x)).view(-1, self.n_goals, self.n_actions)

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


def extended_targets(rewards, terminal_goal, next_max, n_goals: int, rbar_min: float):
    """Per-goal targets (B, G) of a batch of transitions (torch tensors).

    Args:
        rewards: (B,) task reward of each transition.
        terminal_goal: (B,) goal number a transition terminated at, -1 if none.
        next_max: (B, G) max_a' Q_target(s', g, a').
    """
    torch = _torch()
    goals = torch.arange(n_goals)
    term = terminal_goal >= 0
    at_goal = terminal_goal[:, None] == goals[None, :]
    r_term = torch.where(at_goal, rewards[:, None], torch.full_like(next_max, rbar_min))
    boot = rewards[:, None] + next_max
    return torch.where(term[:, None], r_term, boot)


def tabulate(net, images: np.ndarray, batch: int = 256) -> np.ndarray:
    """Q-bar (S, G, A) float64 of a network over every state's image."""
    torch = _torch()
    out = []
    with torch.no_grad():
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


def save_network(net, path) -> None:
    torch = _torch()
    from neatcomp.io import write_atomic

    buf = io.BytesIO()
    torch.save(net.state_dict(), buf)
    write_atomic(path, buf.getvalue())


def train_dqn(model: TabularModel, images: np.ndarray, desired: np.ndarray, steps: int,
              seed: int, config: DQNConfig = DQNConfig(), eval_every: int = 0,
              callback=None, progress: bool = False):
    """Train one goal-conditioned DQN for the task ``desired`` (G,) for ``steps`` steps.

    Episodes start uniformly on the model's start states; the dynamics and rewards are the
    model's (the same as the environment's ``step``, which the tests check), observations
    the cached images. ``callback(step, net, info)`` runs every ``eval_every`` steps.
    Returns (net, history) with history a list of per-episode dicts.
    """
    torch = _torch()
    seed_everything(seed)
    rng = np.random.default_rng(np.random.SeedSequence([int(seed), 0xD9]))
    G, A = model.n_goals, model.n_actions
    rbar_min = model.default_rbar_min() if config.rbar_min is None else config.rbar_min
    net = make_network(G, A, config)
    target = make_network(G, A, config)
    target.load_state_dict(net.state_dict())
    opt = torch.optim.Adam(net.parameters(), lr=config.lr)
    imgs = torch.from_numpy(images)
    task_r = model.rewards(desired)  # (S, A)
    nxt = model.next_state
    term_goal = model.terminal_goal
    cap = int(config.buffer_size)
    buf_s = np.zeros(cap, np.int64)
    buf_a = np.zeros(cap, np.int64)
    buf_r = np.zeros(cap, np.float32)
    buf_s2 = np.zeros(cap, np.int64)
    buf_tg = np.zeros(cap, np.int64)
    size = ptr = 0
    history = []
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=steps, desc="DQN", unit="step", leave=False)
    s = int(rng.choice(model.start_states))
    t_ep, ret = 0, 0.0
    loss_val = float("nan")
    for step in range(1, steps + 1):
        eps = max(config.epsilon_end, config.epsilon_start - (config.epsilon_start
                  - config.epsilon_end) * step / max(1, config.epsilon_decay_steps))
        if rng.random() < eps:
            a = int(rng.integers(A))
        else:
            with torch.no_grad():
                q = net(imgs[s:s + 1])[0]
            a = int(q.max(dim=0).values.argmax())
        tg = int(term_goal[s, a])
        r = float(task_r[s, a])
        s2 = s if tg >= 0 else int(nxt[s, a])
        buf_s[ptr], buf_a[ptr], buf_r[ptr], buf_s2[ptr], buf_tg[ptr] = s, a, r, s2, tg
        ptr = (ptr + 1) % cap
        size = min(size + 1, cap)
        ret += r
        t_ep += 1
        if tg >= 0 or t_ep >= model.max_steps:
            history.append({"step": step, "return": ret, "length": t_ep, "epsilon": eps,
                            "loss": loss_val})
            s = int(rng.choice(model.start_states))
            t_ep, ret = 0, 0.0
        else:
            s = s2
        if step >= config.learning_starts and step % config.train_every == 0:
            idx = rng.integers(size, size=config.batch_size)
            bs = torch.from_numpy(buf_s[idx])
            ba = torch.from_numpy(buf_a[idx])
            with torch.no_grad():
                next_max = target(imgs[torch.from_numpy(buf_s2[idx])]).max(dim=2).values
                y = extended_targets(torch.from_numpy(buf_r[idx]), torch.from_numpy(buf_tg[idx]),
                                     next_max, G, rbar_min)
            q_all = net(imgs[bs])  # (B, G, A)
            q_sa = q_all.gather(2, ba.view(-1, 1, 1).expand(-1, G, 1)).squeeze(2)
            loss = (torch.nn.functional.smooth_l1_loss(q_sa, y) if config.huber
                    else torch.nn.functional.mse_loss(q_sa, y))
            opt.zero_grad()
            loss.backward()
            opt.step()
            loss_val = float(loss.detach())
        if step % config.target_update == 0:
            target.load_state_dict(net.state_dict())
        if callback is not None and eval_every and step % eval_every == 0:
            callback(step, net, {"epsilon": eps, "loss": loss_val})
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    return net, history


def greedy_return(model: TabularModel, q: np.ndarray, desired: np.ndarray) -> float:
    """Exact mean step-limited return over start states of the greedy policy of q (S, G, A)."""
    v, _ = evaluate_policy(model, greedy_actions(q), desired)
    return float(v[model.start_states].mean())


def optimal_return(model: TabularModel, desired: np.ndarray) -> float:
    return float(optimal_returns(model, desired)[model.start_states].mean())

"""Tabular world-value-function learning (thesis §2.2, §4.2; spec S3).

Q-learning over the extended reward that updates every goal on every experienced transition,
run for all tasks of a set in lockstep (one episode of each task per outer iteration, one
vectorised update per step). The convergence count N and WVF sets at an optimality level
build on it.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from neatcomp.mdp import TabularModel, evaluate_policy, greedy_actions, optimal_returns


@dataclass(frozen=True)
class QLearningConfig:
    """Hyperparameters of tabular WVF Q-learning."""

    alpha: float = 1.0
    """Learning rate; 1 is exact for deterministic dynamics, use less with slip."""
    epsilon: float = 0.25
    """Probability of a uniformly random action (else greedy on max_g Q)."""
    q_init: float = 0.0
    """Initial Q-bar value (0 is optimistic: every reward here is at most the goal reward)."""
    rbar_min: float | None = None
    """Extended-reward penalty; None = min(r_min, (r_min - r_max) * diameter)."""
    alpha_decay: float = 0.0
    """Learning rate of the n-th update of (s, a) is alpha / (1 + alpha_decay * n); a decay
    lets the estimates settle under slip, where a constant rate keeps them noisy."""
    discover_goals: bool = False
    """A goal enters a task's WVF only once an episode of that task has ended in it, as in
    the public reference code (Nangue Tasse et al.'s goal memory): until then its values are
    neither updated nor used to act, and once known they are updated on every transition.
    False: every goal of the world is known from the start."""

    def __post_init__(self):
        if not 0.0 < self.alpha <= 1.0:
            raise ValueError(f"alpha: must be in (0, 1], got {self.alpha!r}")
        if not 0.0 <= self.epsilon <= 1.0:
            raise ValueError(f"epsilon: must be in [0, 1], got {self.epsilon!r}")
        if self.alpha_decay < 0.0:
            raise ValueError(f"alpha_decay: must be >= 0, got {self.alpha_decay!r}")

    def to_dict(self) -> dict:
        return asdict(self)


def _argmax_random_ties(values: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """argmax over the last axis with ties broken uniformly at random."""
    best = values == values.max(axis=-1, keepdims=True)
    return np.argmax(best * rng.random(values.shape), axis=-1)


def q_learning(model: TabularModel, desired: np.ndarray, episodes: int,
               rng: np.random.Generator, config: QLearningConfig = QLearningConfig(),
               eval_every: int | None = None, callback=None) -> np.ndarray:
    """Learn Q-bar for every task of ``desired`` (T, G) with ``episodes`` episodes each.

    All T tasks train in lockstep, each with its own episode; an episode starts uniformly
    on the model's start states and lasts until termination or ``max_steps``. Truncation
    bootstraps from the next state, termination does not.

    ``callback(episodes_done, q)`` is called every ``eval_every`` episodes (and at 0).
    Returns q: (T, S, G, A).
    """
    desired = np.atleast_2d(np.asarray(desired, dtype=bool))
    T, G = desired.shape
    S, A = model.n_states, model.n_actions
    rbar_min = model.default_rbar_min() if config.rbar_min is None else config.rbar_min
    q = np.full((T, S, G, A), float(config.q_init))
    term_goal = model.terminal_goal
    goal_r = np.where(desired, model.desired_reward, model.undesired_reward)  # (T, G)
    deterministic = model.deterministic
    nxt = model.next_state
    cdf = np.cumsum(model.P, axis=2)
    cdf[..., -1] = 1.0
    visits = np.zeros((T, S, A))
    tasks = np.arange(T)
    goals = np.arange(G)
    starts = model.start_states
    known = np.full((T, G), not config.discover_goals)  # the goals each task's WVF holds
    if callback is not None and eval_every:
        callback(0, q)
    for ep in range(1, episodes + 1):
        s = starts[rng.integers(len(starts), size=T)]
        alive = np.ones(T, dtype=bool)
        for _ in range(model.max_steps):
            t = tasks[alive]
            st = s[t]
            if config.discover_goals:  # act on the known goals; with none, uniformly
                values = np.where(known[t, :, None], q[t, st], -np.inf).max(axis=1)
                values[~known[t].any(axis=1)] = 0.0
                greedy = _argmax_random_ties(values, rng)
            else:
                greedy = _argmax_random_ties(q[t, st].max(axis=1), rng)
            explore = rng.random(len(t)) < config.epsilon
            a = np.where(explore, rng.integers(A, size=len(t)), greedy)
            tg = term_goal[st, a]
            term = tg >= 0
            if deterministic:
                s2 = nxt[st, a]
            else:
                s2 = (cdf[st, a] < rng.random(len(t))[:, None]).sum(axis=1)
            s2 = np.where(term, st, s2)
            # Extended reward of the transition for every world goal: (n, G).
            r_term = np.where(goals[None, :] == tg[:, None],
                              goal_r[t, np.maximum(tg, 0)][:, None], rbar_min)
            boot = model.step_reward + q[t, s2].max(axis=2)
            target = np.where(term[:, None], r_term, boot)
            lr = config.alpha / (1.0 + config.alpha_decay * visits[t, st, a])
            visits[t, st, a] += 1.0
            if config.discover_goals:  # the goal an episode ends in is known from then on
                known[t[term], tg[term]] = True
                step = np.where(known[t], lr[:, None] * (target - q[t, st, :, a]), 0.0)
                q[t, st, :, a] += step
            else:
                q[t, st, :, a] += lr[:, None] * (target - q[t, st, :, a])
            s[t] = s2
            alive[t[term]] = False
            if not alive.any():
                break
        if callback is not None and eval_every and ep % eval_every == 0:
            callback(ep, q)
    return q


def policy_returns(model: TabularModel, q: np.ndarray, desired: np.ndarray) -> np.ndarray:
    """Exact mean step-limited return over start states of each task's greedy policy, (T,)."""
    v, _ = evaluate_policy(model, greedy_actions(q), desired)
    return v[:, model.start_states].mean(axis=1)


def optimal_task_returns(model: TabularModel, desired: np.ndarray) -> np.ndarray:
    """Optimal mean step-limited return over start states of each task, (T,)."""
    return optimal_returns(model, desired)[:, model.start_states].mean(axis=1)


def quality(model: TabularModel, q: np.ndarray, desired: np.ndarray) -> dict:
    """Measured quality of each WVF (spec S3), per task.

    ``return_ratio`` is the literal spec quantity, policy return / optimal return. The
    optimal mean returns here are negative or near zero (e.g. -0.4 on 9x9), so that ratio
    grows as a policy gets worse; ``quality`` therefore normalises against the return of a
    policy that never terminates (``max_steps * step_reward``): 1 = optimal, 0 = reaches
    nothing, below 0 = ends in undesired goals. Entries are None where undefined (the Qmin
    bound, whose step-limited optimum is to wander until truncation).
    """
    ret = policy_returns(model, q, desired)
    opt = optimal_task_returns(model, desired)
    floor = model.max_steps * model.step_reward
    # Undefined where the optimum is the floor itself (Qmin: wandering is optimal) or zero.
    ratio = [float(r / o) if o != 0 else None for r, o in zip(ret, opt, strict=True)]
    norm = [float((r - floor) / (o - floor)) if o != floor else None
            for r, o in zip(ret, opt, strict=True)]
    return {"return": ret.tolist(), "optimal_return": opt.tolist(), "return_ratio": ratio,
            "quality": norm}


@dataclass(frozen=True)
class Convergence:
    """Result of a convergence measurement.

    Attributes:
        n: episodes after which every task's greedy policy reaches the optimum (within
            ``tolerance``) at every later check: the max over tasks of ``per_task``.
        per_task: (T,) the same count per task (-1: never converged within the budget).
        checkpoints: (K,) episode counts at which the policies were evaluated.
        returns: (K, T) exact mean return of each task's greedy policy at each checkpoint.
        optimal: (T,) optimal mean return.
    """

    n: int
    per_task: np.ndarray
    checkpoints: np.ndarray
    returns: np.ndarray
    optimal: np.ndarray

    def to_dict(self) -> dict:
        return {"n": self.n, "per_task": self.per_task.tolist(),
                "checkpoints": self.checkpoints.tolist(), "returns": self.returns.tolist(),
                "optimal": self.optimal.tolist()}


CONVERGENCE_SALT = 0xC0
"""Mixed into a convergence measurement's seed so that its stream never equals the stream of
a WVF set trained with the same seed."""


def convergence_rng(seed: int) -> np.random.Generator:
    """The random stream of the convergence measurement with seed ``seed``."""
    return np.random.default_rng(np.random.SeedSequence([int(seed), CONVERGENCE_SALT]))


def measure_convergence(model: TabularModel, desired: np.ndarray, max_episodes: int,
                        eval_every: int, rng: np.random.Generator,
                        config: QLearningConfig = QLearningConfig(),
                        tolerance: float = 1e-6) -> Convergence:
    """Train base tasks ``desired`` (T, G) and find the convergence count N (spec S3).

    A task counts as optimal at a checkpoint when its greedy policy's exact mean return is
    at least ``optimal - tolerance * max(1, |optimal|)``; its N is the first checkpoint
    from which it stays optimal to the end of the budget.
    """
    desired = np.atleast_2d(np.asarray(desired, dtype=bool))
    checkpoints: list[int] = []
    returns: list[np.ndarray] = []

    def record(ep, q):
        checkpoints.append(ep)
        returns.append(policy_returns(model, q, desired))

    q_learning(model, desired, max_episodes, rng, config, eval_every=eval_every, callback=record)
    return convergence_from_checkpoints(model, desired, checkpoints, returns, tolerance)


def convergence_from_checkpoints(model: TabularModel, desired: np.ndarray, checkpoints,
                                 returns, tolerance: float) -> Convergence:
    """N per task from greedy returns (K, T) at increasing checkpoints (K,): the first
    checkpoint from which a task stays within ``tolerance * max(1, |optimum|)`` of its
    optimum to the end of the budget (-1 where it never does)."""
    opt = optimal_task_returns(model, desired)
    rets = np.array(returns)
    ok = rets >= opt[None, :] - tolerance * np.maximum(1.0, np.abs(opt))[None, :]
    cps = np.array(checkpoints)
    per_task = np.full(desired.shape[0], -1, dtype=np.int64)
    for t in range(desired.shape[0]):
        bad = np.flatnonzero(~ok[:, t])
        if len(bad) == 0:
            per_task[t] = cps[0]
        elif bad[-1] + 1 < len(cps):
            per_task[t] = cps[bad[-1] + 1]
    n = int(per_task.max()) if np.all(per_task >= 0) else -1
    return Convergence(n=n, per_task=per_task, checkpoints=cps, returns=rets, optimal=opt)


WVF_SET_SALT = 0x57F
"""Mixed into a WVF set's seed (see CONVERGENCE_SALT)."""


def wvf_set_rng(seed: int) -> np.random.Generator:
    """The random stream of the WVF set trained with seed ``seed``."""
    return np.random.default_rng(np.random.SeedSequence([int(seed), WVF_SET_SALT]))


def train_wvf_set(model: TabularModel, base_desired: np.ndarray, episodes: int, seed: int,
                  config: QLearningConfig = QLearningConfig(), extra_meta: dict | None = None):
    """A WVF set of base tasks plus bounds, each trained for ``episodes`` episodes.

    The run's randomness comes from ``seed`` alone. Returns a :class:`WVFSet` whose
    metadata holds the episodes, seed, Q-learning config and measured quality per task.
    """
    from neatcomp.tasks import desired_matrix  # local: keeps the module import light
    from neatcomp.wvf.store import WVFSet

    base_desired = np.asarray(base_desired, dtype=bool)
    G = base_desired.shape[1]
    desired = np.concatenate([base_desired, desired_matrix([], G, bounds=True)])
    q = q_learning(model, desired, int(episodes), wvf_set_rng(seed), config)
    meta = {"episodes": int(episodes), "seed": int(seed), "qlearning": config.to_dict(),
            "quality": quality(model, q, desired)}
    meta.update(extra_meta or {})
    return WVFSet(q=q, desired=desired, goals=model.goals, meta=meta)

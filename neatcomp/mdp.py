"""Exact tabular tools: the model of an environment, value iteration, step-limited optima and
exact policy evaluation.

One :class:`TabularModel` serves every environment: it is read off the environment's own
``transition`` / ``terminal_goal`` methods (:func:`tabular_model`), so layouts and dynamics
are never written twice. Shapes: ``S`` states, ``A`` actions, ``G`` goals, ``T`` tasks,
``C`` compositions.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class TabularModel:
    """Exact model of a goal-terminating MDP with task-independent dynamics.

    Attributes:
        P: (S, A, S) next-state probabilities of non-terminating actions (rows of
            terminating actions are unused).
        terminal_goal: (S, A) goal number a terminating action ends at, else -1.
        goals: (G,) state index of each goal.
        step_reward, desired_reward, undesired_reward: the reward of a non-terminating
            step, of terminating at a desired goal and at an undesired goal.
        max_steps: episode step limit (truncation).
        start_states: (S0,) states an episode can start from (uniformly).
        deterministic: every non-terminating (s, a) has a single successor.
    """

    P: np.ndarray
    terminal_goal: np.ndarray
    goals: np.ndarray
    step_reward: float
    desired_reward: float
    undesired_reward: float
    max_steps: int
    start_states: np.ndarray

    @property
    def n_states(self) -> int:
        return self.P.shape[0]

    @property
    def n_actions(self) -> int:
        return self.P.shape[1]

    @property
    def n_goals(self) -> int:
        return len(self.goals)

    @property
    def deterministic(self) -> bool:
        return bool(np.all((self.P == 0) | (self.P == 1)))

    @property
    def next_state(self) -> np.ndarray:
        """(S, A) most likely successor; the successor itself when deterministic."""
        return self.P.argmax(axis=2)

    def rewards(self, desired: np.ndarray) -> np.ndarray:
        """Task reward of each (s, a): (..., S, A) for ``desired`` of shape (..., G)."""
        desired = np.asarray(desired, dtype=bool)
        term = self.terminal_goal
        goal_r = np.where(desired, self.desired_reward, self.undesired_reward)  # (..., G)
        r = np.where(term >= 0, np.take(goal_r, np.maximum(term, 0), axis=-1), self.step_reward)
        return r

    @property
    def r_min(self) -> float:
        return min(self.step_reward, self.desired_reward, self.undesired_reward)

    @property
    def r_max(self) -> float:
        return max(self.step_reward, self.desired_reward, self.undesired_reward)

    def diameter(self) -> int:
        """Largest shortest-path distance (in moves) between two states."""
        return int(shortest_paths(self).max())

    def default_rbar_min(self) -> float:
        """Extended-reward penalty min(r_min, (r_min - r_max) * D) (spec S3)."""
        return float(min(self.r_min, (self.r_min - self.r_max) * self.diameter()))


def tabular_model(env) -> TabularModel:
    """Read the exact model off an environment's ``transition`` and ``terminal_goal``."""
    env = getattr(env, "unwrapped", env)
    S, A = env.n_states, env.n_actions
    P = np.zeros((S, A, S))
    term = np.full((S, A), -1, dtype=np.int64)
    for s in range(S):
        for a in range(A):
            term[s, a] = env.terminal_goal(s, a)
            if term[s, a] < 0:
                for p, s2 in env.transition(s, a):
                    P[s, a, s2] += p
            else:
                P[s, a, s] = 1.0  # unused; keeps every row a distribution
    r = env.reward_spec
    return TabularModel(P=P, terminal_goal=term, goals=np.asarray(env.goals, dtype=np.int64),
                        step_reward=float(r.step), desired_reward=float(r.desired),
                        undesired_reward=float(r.undesired), max_steps=int(env.max_steps),
                        start_states=np.asarray(env.start_states, dtype=np.int64))


def shortest_paths(model: TabularModel) -> np.ndarray:
    """(S, S) breadth-first move distances over transitions of positive probability."""
    S = model.n_states
    succ = [sorted({int(s2) for a in range(model.n_actions) if model.terminal_goal[s, a] < 0
                    for s2 in np.flatnonzero(model.P[s, a] > 0) if s2 != s}) for s in range(S)]
    dist = np.full((S, S), np.iinfo(np.int64).max // 4, dtype=np.int64)
    for src in range(S):
        dist[src, src] = 0
        queue = deque([src])
        while queue:
            u = queue.popleft()
            for v in succ[u]:
                if dist[src, v] > dist[src, u] + 1:
                    dist[src, v] = dist[src, u] + 1
                    queue.append(v)
    return dist


def value_iteration_wvf(model: TabularModel, desired: np.ndarray, rbar_min: float | None = None,
                        tol: float = 1e-10, max_iter: int = 100_000) -> np.ndarray:
    """Optimal world value functions by value iteration (gamma = 1, extended reward).

    Args:
        desired: (T, G) desired goals of each task.
    Returns:
        q: (T, S, G, A) optimal Q-bar; terminating at goal g' pays the task reward when
        g' equals the world goal g, else ``rbar_min``.
    """
    desired = np.atleast_2d(np.asarray(desired, dtype=bool))
    if rbar_min is None:
        rbar_min = model.default_rbar_min()
    T, G = desired.shape
    S, A = model.n_states, model.n_actions
    term = model.terminal_goal
    is_term = term >= 0
    # Terminal part of Q-bar: (T, S, G, A), fixed.
    goal_r = np.where(desired, model.desired_reward, model.undesired_reward)  # (T, G)
    same = term[:, None, :] == np.arange(G)[None, :, None]  # (S, G, A)
    term_q = np.where(same[None], goal_r[:, None, :, None], rbar_min)
    q = np.zeros((T, S, G, A))
    for _ in range(max_iter):
        v = q.max(axis=3)  # (T, S, G)
        cont = model.step_reward + np.einsum("sap,tpg->tsga", model.P, v)
        new = np.where(is_term[None, :, None, :], term_q, cont)
        delta = np.abs(new - q).max()
        q = new
        if delta < tol:
            return q
    raise RuntimeError(f"value iteration did not converge in {max_iter} iterations")


def optimal_returns(model: TabularModel, desired: np.ndarray) -> np.ndarray:
    """Optimal expected step-limited task return from every state.

    Args:
        desired: (..., G) desired goals.
    Returns:
        (..., S) finite-horizon optimum with ``model.max_steps`` actions; truncation ends
        the episode with nothing more.
    """
    r = model.rewards(desired)  # (..., S, A)
    is_term = model.terminal_goal >= 0
    v = np.zeros(r.shape[:-1])
    for _ in range(model.max_steps):
        cont = np.einsum("sap,...p->...sa", model.P, v)
        v = np.where(is_term, r, r + cont).max(axis=-1)
    return v


def greedy_actions(q: np.ndarray) -> np.ndarray:
    """Greedy action argmax_a max_g q[..., g, a] for q (..., G, A).

    Ties break towards the lowest action index (numpy ``argmax``), so a policy is a
    deterministic function of its Q-values.
    """
    return q.max(axis=-2).argmax(axis=-1)


def evaluate_policy(model: TabularModel, policy: np.ndarray, desired: np.ndarray):
    """Exact expected step-limited return and success probability of deterministic policies.

    Args:
        policy: (..., S) action per state.
        desired: (..., G) desired goals, broadcast with ``policy``'s leading dims.
    Returns:
        (returns, success): each (..., S), from every state as the start.
    """
    policy = np.asarray(policy)
    desired = np.asarray(desired, dtype=bool)
    lead = np.broadcast_shapes(policy.shape[:-1], desired.shape[:-1])
    policy = np.broadcast_to(policy, lead + policy.shape[-1:])
    desired = np.broadcast_to(desired, lead + desired.shape[-1:])
    S = model.n_states
    r_all = model.rewards(desired)  # (..., S, A)
    r = np.take_along_axis(r_all, policy[..., None], axis=-1)[..., 0]  # (..., S)
    tg = model.terminal_goal[np.arange(S), policy]  # (..., S)
    is_term = tg >= 0
    hit = np.where(is_term, np.take_along_axis(desired, np.maximum(tg, 0), axis=-1), False)
    P_pi = model.P[np.arange(S), policy]  # (..., S, S)
    v = np.zeros(lead + (S,))
    p_succ = np.zeros(lead + (S,))
    for _ in range(model.max_steps):
        v_next = np.einsum("...sp,...p->...s", P_pi, v)
        s_next = np.einsum("...sp,...p->...s", P_pi, p_succ)
        v = np.where(is_term, r, r + v_next)
        p_succ = np.where(is_term, hit.astype(float), s_next)
    return v, p_succ

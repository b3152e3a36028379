"""The tabular WVF protocol of spec S3 as two jobs, shared by the pipeline's stages and the
command line: measure an env's convergence count N, and train a WVF set at optimality level
p (a fresh run of round(p * N) episodes).

Both take the learner scheme (a name of ``neatcomp.wvf.defaults.LEARNERS`` or a mapping of
Q-learning settings) and N takes one of three definitions
(``neatcomp.wvf.defaults.CONVERGENCE_DEFINITIONS``): the thesis reads N as the point where
learning has converged, and which convergence is meant decides whether "100%" WVFs compose.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from neatcomp.mdp import optimal_returns, tabular_model, value_iteration_wvf
from neatcomp.tasks import base_rows, bound_rows, compositions, desired_matrix, pairwise_base_tasks
from neatcomp.wvf.defaults import (
    CONVERGENCE_DEFINITIONS,
    VALUE_TOLERANCE,
    learner_config,
    tolerance_default,
)
from neatcomp.wvf.store import WVFSet
from neatcomp.wvf.tabular import (
    Convergence,
    convergence_from_checkpoints,
    convergence_rng,
    policy_returns,
    q_learning,
    train_wvf_set,
)


def _base(model):
    return desired_matrix(pairwise_base_tasks(model.n_goals), model.n_goals, bounds=False)


def _with_bounds(base):
    return np.concatenate([base, desired_matrix([], base.shape[1], bounds=True)])


def fixed_composition_optimal(model, q: np.ndarray, desired: np.ndarray,
                              tolerance: float) -> float:
    """The fraction of (composition, start) pairs, over every AND, OR and NOT of the base
    tasks of the set ``q`` (T, S, G, A) with ``desired`` (T, G), on which the fixed operator's
    greedy policy is optimal within ``tolerance * max(1, |optimum|)``."""
    from neatcomp.evaluate import evaluate_exact
    from neatcomp.operators import fixed_operator

    bounds, base = bound_rows(desired), desired[base_rows(desired)]
    good = total = 0
    for kind in ("and", "or", "not"):
        comps = compositions(kind, base)
        ret, _ = evaluate_exact(model, q, comps, fixed_operator(kind), bounds)
        opt = optimal_returns(model, comps.target)[:, model.start_states]
        good += int((ret >= opt - tolerance * np.maximum(1.0, np.abs(opt))).sum())
        total += ret.size
    return good / total


@dataclass(frozen=True)
class Measured(Convergence):
    """A convergence measurement under one definition: ``n`` is that definition's N (-1: not
    reached within the budget); ``per_task``, ``returns`` and ``optimal`` are the base tasks'
    policy convergence as ever; ``criterion`` (K,) is what the definition measured at each
    checkpoint (policy: the fraction of base tasks optimal; composition: the fraction of
    optimal (composition, start) pairs; values: the largest |Q - Q*|)."""

    definition: str = "policy"
    criterion: np.ndarray | None = None

    def to_dict(self) -> dict:
        return {**super().to_dict(), "definition": self.definition,
                "criterion": None if self.criterion is None else self.criterion.tolist()}


def first_lasting(checkpoints, ok) -> int:
    """The first checkpoint from which ``ok`` holds at every later one (-1: not at the
    last)."""
    ok = np.asarray(ok, dtype=bool)
    if len(ok) == 0 or not ok[-1]:
        return -1
    bad = np.flatnonzero(~ok)
    return int(np.asarray(checkpoints)[0 if len(bad) == 0 else bad[-1] + 1])


def measure(model, slip: float, max_episodes: int, eval_every: int,
            rng: np.random.Generator, learner="today", definition: str = "policy",
            value_tolerance: float = VALUE_TOLERANCE) -> Measured:
    """N of ``model`` (an env with slip ``slip``) under ``definition``, learning with
    ``learner``. ``policy`` trains the base tasks alone (as spec S3 counts N); the other
    definitions need the whole set, so they train the base tasks and the bounds together."""
    if definition not in CONVERGENCE_DEFINITIONS:
        raise ValueError(f"convergence: got {definition!r}; allowed: one of "
                         f"{list(CONVERGENCE_DEFINITIONS)}")
    config, tolerance = learner_config(learner, slip), tolerance_default(slip)
    base = _base(model)
    desired = base if definition == "policy" else _with_bounds(base)
    rows = np.arange(len(base))  # the base tasks come first in either set
    checkpoints, returns, criterion = [], [], []
    exact = value_iteration_wvf(model, desired) if definition == "values" else None

    def record(ep, q):
        checkpoints.append(ep)
        returns.append(policy_returns(model, q[rows], base))
        if definition == "composition":
            criterion.append(fixed_composition_optimal(model, q, desired, tolerance))
        elif definition == "values":
            criterion.append(float(np.abs(q - exact).max()))

    q_learning(model, desired, int(max_episodes), rng, config, eval_every=int(eval_every),
               callback=record)
    policy = convergence_from_checkpoints(model, base, checkpoints, returns, tolerance)
    if definition == "policy":
        opt, rets = policy.optimal, policy.returns
        ok = rets >= opt - tolerance * np.maximum(1.0, np.abs(opt))
        return Measured(**vars(policy), definition="policy",
                        criterion=ok.mean(axis=1))
    crit = np.asarray(criterion)
    ok = crit >= 1.0 if definition == "composition" else crit < value_tolerance
    return replace(Measured(**vars(policy), definition=definition, criterion=crit),
                   n=first_lasting(checkpoints, ok))


def convergence_count(env, max_episodes: int, eval_every: int, seed: int, learner="today",
                      definition: str = "policy", value_tolerance: float = VALUE_TOLERANCE):
    """N of a Four Rooms env (a gymnasium env) under ``definition`` (``.n`` is -1 when it
    was not reached within ``max_episodes``)."""
    return measure(tabular_model(env), env.unwrapped.config()["slip"], max_episodes,
                   eval_every, convergence_rng(seed), learner, definition, value_tolerance)


def train_at_optimality(env, optimality: float, n: int, seed: int,
                        learner="today") -> WVFSet:
    """The base tasks' and bounds' WVFs of ``env`` after round(optimality * n) episodes of
    Q-learning with ``learner`` and seed ``seed``; its metadata names the env, level and N."""
    cfg = env.unwrapped.config()
    model = tabular_model(env)
    episodes = max(1, round(float(optimality) * n))
    return train_wvf_set(model, _base(model), episodes, int(seed),
                         learner_config(learner, cfg["slip"]),
                         extra_meta={"env": cfg, "optimality": float(optimality),
                                     "convergence_episodes": int(n), "source": "q-learning"})

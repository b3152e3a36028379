"""The tabular WVF protocol of spec S3 as two jobs, shared by the pipeline's stages and the
command line: measure an env's convergence count N, and train a WVF set at optimality level
p (a fresh run of round(p * N) episodes)."""

from __future__ import annotations

from neatcomp.mdp import tabular_model
from neatcomp.tasks import desired_matrix, pairwise_base_tasks
from neatcomp.wvf.defaults import qlearning_defaults, tolerance_default
from neatcomp.wvf.store import WVFSet
from neatcomp.wvf.tabular import convergence_rng, measure_convergence, train_wvf_set


def _base(model):
    return desired_matrix(pairwise_base_tasks(model.n_goals), model.n_goals, bounds=False)


def convergence_count(env, max_episodes: int, eval_every: int, seed: int):
    """N of a Four Rooms env (a gymnasium env): the measured convergence of its base tasks
    (``.n`` is -1 when some task did not converge within ``max_episodes``)."""
    slip = env.unwrapped.config()["slip"]
    model = tabular_model(env)
    return measure_convergence(model, _base(model), int(max_episodes), int(eval_every),
                               convergence_rng(seed), qlearning_defaults(slip),
                               tolerance_default(slip))


def train_at_optimality(env, optimality: float, n: int, seed: int) -> WVFSet:
    """The base tasks' and bounds' WVFs of ``env`` after round(optimality * n) episodes of
    Q-learning with seed ``seed``; its metadata names the env, level and N."""
    cfg = env.unwrapped.config()
    model = tabular_model(env)
    episodes = max(1, round(float(optimality) * n))
    return train_wvf_set(model, _base(model), episodes, int(seed),
                         qlearning_defaults(cfg["slip"]),
                         extra_meta={"env": cfg, "optimality": float(optimality),
                                     "convergence_episodes": int(n), "source": "q-learning"})

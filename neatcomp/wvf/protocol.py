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

from neatcomp.mdp import (
    evaluate_policy,
    greedy_actions,
    optimal_returns,
    tabular_model,
    value_iteration_wvf,
)
from neatcomp.tasks import (
    base_rows,
    bound_rows,
    compositions,
    desired_matrix,
    pairwise_base_desired,
)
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
    quality,
    train_wvf_set,
    wvf_set_rng,
)


def _base(model):
    return pairwise_base_desired(model.n_goals)


def _with_bounds(base):
    return np.concatenate([base, desired_matrix([], base.shape[1], bounds=True)])


def _fixed_results(model, q: np.ndarray, desired: np.ndarray):
    """Per composition kind (AND, OR, NOT of the base tasks of ``desired``): the fixed
    operator's exact returns on the set ``q`` and the optimum, each (C, S0)."""
    from neatcomp.evaluate import evaluate_exact
    from neatcomp.operators import fixed_operator

    bounds, base = bound_rows(desired), desired[base_rows(desired)]
    for kind in ("and", "or", "not"):
        comps = compositions(kind, base)
        ret, _ = evaluate_exact(model, q, comps, fixed_operator(kind), bounds)
        yield kind, ret, optimal_returns(model, comps.target)[:, model.start_states]


def _optimal(ret: np.ndarray, opt: np.ndarray, tolerance: float) -> np.ndarray:
    return ret >= opt - tolerance * np.maximum(1.0, np.abs(opt))


def fixed_composition_optimal(model, q: np.ndarray, desired: np.ndarray,
                              tolerance: float) -> float:
    """The fraction of (composition, start) pairs, over every AND, OR and NOT of the base
    tasks of the set ``q`` (T, S, G, A) with ``desired`` (T, G), on which the fixed operator's
    greedy policy is optimal within ``tolerance * max(1, |optimum|)``."""
    good = total = 0
    for _, ret, opt in _fixed_results(model, q, desired):
        good += int(_optimal(ret, opt, tolerance).sum())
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
        ok = _optimal(policy.returns, policy.optimal, tolerance)
        return Measured(**vars(policy), definition="policy", criterion=ok.mean(axis=1))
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


def level_episodes(optimality: float, n: int) -> int:
    """Episodes of a WVF set at ``optimality`` of N = ``n`` (spec S3: round(p * N))."""
    return max(1, round(float(optimality) * n))


def train_at_optimality(env, optimality: float, n: int, seed: int,
                        learner="today") -> WVFSet:
    """The base tasks' and bounds' WVFs of ``env`` after round(optimality * n) episodes of
    Q-learning with ``learner`` and seed ``seed``; its metadata names the env, level and N."""
    cfg = env.unwrapped.config()
    model = tabular_model(env)
    return train_wvf_set(model, _base(model), level_episodes(optimality, n), int(seed),
                         learner_config(learner, cfg["slip"]),
                         extra_meta={"env": cfg, "optimality": float(optimality),
                                     "convergence_episodes": int(n), "source": "q-learning"})


def exact_set(env) -> WVFSet:
    """The optimal WVF set of ``env`` (base tasks and bounds) by value iteration."""
    model = tabular_model(env)
    desired = _with_bounds(_base(model))
    q = value_iteration_wvf(model, desired)
    return WVFSet(q, desired, model.goals, {"env": env.unwrapped.config(), "optimality": 1.0,
                                            "source": "value-iteration",
                                            "quality": quality(model, q, desired)})


def definition_under(definition: str, slip: float) -> str:
    """The N definition a converged set uses: ``definition`` without slip; under slip,
    ``policy`` (the base tasks' greedy policies within the return tolerance, and staying
    there). Under noise neither of the others lasts in a usable budget: a decaying-rate
    learner's values approach Q* too slowly for a bound on |Q - Q*|, and the set's fixed
    operators keep leaving and re-entering the tolerance on a pair or two (reference
    learner, composition: slip 15% never lasting within 40,000 episodes, 0.9992 of the pairs
    at the end; slip 25% from 38,000)."""
    return "policy" if slip > 0 else definition


def converged_sets(env, seeds, learner, definition: str, max_episodes: int, eval_every: int,
                   convergence_seed: int, value_tolerance: float = VALUE_TOLERANCE
                   ) -> tuple[Measured, list[WVFSet]]:
    """Q-learned sets of ``env`` trained to convergence (100% of N under ``definition``, see
    :func:`definition_under`), one per seed, where the thesis says "optimal" (issue 16).
    The sets are empty when N was not reached within ``max_episodes``."""
    slip = env.unwrapped.config()["slip"]
    conv = convergence_count(env, max_episodes, eval_every, convergence_seed, learner,
                             definition_under(definition, slip), value_tolerance)
    if conv.n < 0:
        return conv, []
    return conv, [train_at_optimality(env, 1.0, conv.n, seed, learner) for seed in seeds]


def sets_at_levels(model, n: int, levels, seed: int, config) -> dict[float, np.ndarray]:
    """The q (T, S, G, A) that :func:`train_at_optimality` trains at each of ``levels`` of
    N = ``n`` with ``seed`` (a fresh run per level), from one run: Q-learning's draws do
    not depend on its episode budget, so a shorter run is the start of a longer one."""
    base = _base(model)
    wanted: dict[int, list[float]] = {}
    for level in levels:
        wanted.setdefault(level_episodes(level, n), []).append(float(level))
    out: dict[float, np.ndarray] = {}

    def keep(ep, q):
        for level in wanted.get(ep, ()):
            out[level] = q.copy()

    q_learning(model, _with_bounds(base), max(wanted), wvf_set_rng(seed), config,
               eval_every=1, callback=keep)
    return out


# --- the protocol study (issue 16, F14): which (learner, N definition) matches the thesis --
STUDY_TASKS = ("base", "and", "or", "not")
RISE, PLATEAU, POOR, COMPOSES = 0.2, 0.05, 0.5, 0.95
"""The facts' thresholds: (a) and (c) on the base tasks' score (return - floor) / (optimum -
floor), where the floor is the return of a policy that never ends (``max_steps *
step_reward``), 1 being optimal; (b) and (d) on the fraction of (composition, start) pairs
whose fixed operator is optimal: at least COMPOSES at 100% (b), below it at 45-90% (d)."""
FACTS = {
    "a": "the base-task return rises, then plateaus (thesis Fig 4.2)",
    "b": "at 100% the fixed AND, OR and NOT are optimal",
    "c": "at 15% the base-task returns are poor",
    "d": "at 45-90% the fixed AND sits clearly below the optimum",
}


def study_rows(model, slip: float, sets: dict[float, np.ndarray]) -> list[dict]:
    """For each level's set: the base tasks' greedy policies and the fixed AND, OR and NOT
    over every composition: mean exact return over (task, start), mean optimum, the
    fraction of (task, start) pairs optimal within the dynamics' tolerance, and the score."""
    tolerance = tolerance_default(slip)
    base = _base(model)
    desired = _with_bounds(base)
    floor = model.max_steps * model.step_reward
    rows = []
    for level, q in sorted(sets.items()):
        v, _ = evaluate_policy(model, greedy_actions(q[:len(base)]), base)
        results = [("base", v[:, model.start_states],
                    optimal_returns(model, base)[:, model.start_states]),
                   *_fixed_results(model, q, desired)]
        for task, ret, opt in results:
            mean, best = float(ret.mean()), float(opt.mean())
            rows.append({"level": level, "task": task, "mean_return": mean, "optimum": best,
                         "optimal_fraction": float(_optimal(ret, opt, tolerance).mean()),
                         "score": (mean - floor) / (best - floor)})
    return rows


def protocol_study(model, slip: float, learner, definition: str, levels, seeds,
                   max_episodes: int, eval_every: int, convergence_seed: int,
                   value_tolerance: float = VALUE_TOLERANCE) -> tuple[Measured, list[dict]]:
    """N of ``model`` under (``learner``, ``definition``) and, if it was reached, the study
    rows (:func:`study_rows`, with their seed) of the sets at ``levels`` for each seed."""
    conv = measure(model, slip, max_episodes, eval_every, convergence_rng(convergence_seed),
                   learner, definition, value_tolerance)
    rows = []
    if conv.n > 0:
        config = learner_config(learner, slip)
        for seed in seeds:
            sets = sets_at_levels(model, conv.n, levels, int(seed), config)
            rows += [{"seed": int(seed), **r} for r in study_rows(model, slip, sets)]
    return conv, rows


def protocol_facts(rows: list[dict]) -> dict[str, dict]:
    """Whether the study rows of one (learner, definition) show each fact of FACTS, on the
    seeds' mean scores: ``holds`` (None where N was not reached) and the value tested."""
    if not rows:
        return {k: {"holds": None, "value": None, "text": t} for k, t in FACTS.items()}
    mean: dict[tuple[str, float], list[float]] = {}
    frac: dict[tuple[str, float], list[float]] = {}
    for r in rows:
        mean.setdefault((r["task"], r["level"]), []).append(r["score"])
        frac.setdefault((r["task"], r["level"]), []).append(r["optimal_fraction"])

    def score(task, level):
        return float(np.mean(mean[task, level]))

    levels = sorted({r["level"] for r in rows})
    lo, hi = levels[0], levels[-1]
    rise = score("base", hi) - score("base", lo)
    spread = max(abs(score("base", lv) - score("base", hi)) for lv in levels if lv >= 0.75)
    composes = min(float(np.mean(frac[k, hi])) for k in ("and", "or", "not"))
    middle = [float(np.mean(frac["and", lv])) for lv in levels if 0.45 <= lv <= 0.9]
    facts = {
        "a": (rise >= RISE and spread <= PLATEAU, {"rise": rise, "plateau_spread": spread}),
        "b": (composes >= COMPOSES, {"worst_optimal_fraction": composes}),
        "c": (score("base", lo) <= POOR, {"base_score": score("base", lo)}),
        # room for a learned AND: min is not optimal on every twentieth pair or more
        "d": (bool(middle) and max(middle) < COMPOSES,
              {"and_optimal_fraction_max": max(middle) if middle else None}),
    }
    return {k: {"holds": bool(h), "value": v, "text": FACTS[k]} for k, (h, v) in facts.items()}

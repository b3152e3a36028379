"""Default Q-learning settings and convergence tolerances per kind of dynamics.

Chosen on 9x9 (seed 0) so that deterministic Four Rooms converges in a few thousand
episodes and every slip level in 0.05-0.25 converges within 10,000 (spec S3):

* deterministic: alpha 0.1, epsilon 0.3, no decay; a task is converged when its greedy
  return equals the exact optimum (tolerance 1e-6).
* slip > 0: alpha 0.5 decaying as 0.5 / (1 + 0.1 n) with the n-th visit of (s, a), epsilon
  0.3; tolerance 2% of max(1, |optimum|), because under slip even the exact (infinite-
  horizon) WVF's greedy policy falls short of the step-limited optimum by ~0.3%, and a
  constant rate keeps the greedy policy flickering between near-equal actions.
"""

from __future__ import annotations

from neatcomp.wvf.tabular import QLearningConfig

DETERMINISTIC = QLearningConfig(alpha=0.1, epsilon=0.3, alpha_decay=0.0)
STOCHASTIC = QLearningConfig(alpha=0.5, epsilon=0.3, alpha_decay=0.1)
TOLERANCE_DETERMINISTIC = 1e-6
TOLERANCE_STOCHASTIC = 0.02


def qlearning_defaults(slip: float) -> QLearningConfig:
    return DETERMINISTIC if slip == 0 else STOCHASTIC


LEARNERS = {
    "today": (DETERMINISTIC, STOCHASTIC),
    # The public reference code's scheme (geraudnt/boolean_composition, four_rooms/library.py,
    # Goal_Oriented_Q_learning): uniformly random behaviour, exact updates for deterministic
    # dynamics, Q0 = 0, goals known once reached. Under slip alpha 1 cannot settle, so there
    # it decays as today's stochastic scheme does (the reference code has no slip).
    "reference": (QLearningConfig(alpha=1.0, epsilon=1.0, q_init=0.0, discover_goals=True),
                  QLearningConfig(alpha=0.5, epsilon=1.0, q_init=0.0, alpha_decay=0.1,
                                  discover_goals=True)),
}
"""Named WVF learner schemes: (deterministic dynamics, slip > 0)."""

LEARNER_KEYS = ("alpha", "alpha_decay", "epsilon", "q_init", "discover_goals")


def learner_config(learner, slip: float) -> QLearningConfig:
    """The Q-learning config of ``learner`` (a name of LEARNERS, or a mapping of
    LEARNER_KEYS used for every kind of dynamics) for an env with slip ``slip``."""
    if isinstance(learner, str):
        if learner not in LEARNERS:
            raise ValueError(f"learner: got {learner!r}; allowed: one of {sorted(LEARNERS)} "
                             f"or a mapping of {list(LEARNER_KEYS)}")
        return LEARNERS[learner][0 if slip == 0 else 1]
    unknown = set(learner) - set(LEARNER_KEYS)
    if unknown:
        raise ValueError(f"learner.{sorted(unknown)[0]}: unknown key; allowed: "
                         f"{list(LEARNER_KEYS)}")
    return QLearningConfig(**dict(learner))


CONVERGENCE_DEFINITIONS = ("policy", "composition", "values")
"""What N counts (spec S3 and issue 16): ``policy``, the first checkpoint after which every
base task's greedy policy is optimal; ``composition``, after which the set's fixed AND, OR
and NOT are optimal over every composition and start; ``values``, after which the largest
|Q - Q*| over every task, bounds included, is below a tolerance. Each must hold to the end
of the budget. Optimality is within the return tolerance of the dynamics."""

DEFAULT_LEARNER, DEFAULT_CONVERGENCE = "reference", "composition"
"""The default WVF protocol (``wvf.learner``, ``wvf.convergence`` in conf/base.yaml, and the
command line's): chosen by the protocol study, F14 (docs/choices.md)."""

VALUE_TOLERANCE = 0.01
"""The ``values`` definition's default bound on |Q - Q*| (in reward units)."""


def tolerance_default(slip: float) -> float:
    return TOLERANCE_DETERMINISTIC if slip == 0 else TOLERANCE_STOCHASTIC


CONVERGENCE_BUDGETS = {"9x9": (10_000, 50), "13x13": (40_000, 500)}
"""(episode budget, episodes between checkpoints) of a convergence measurement per layout:
the command line's defaults (the pipeline takes its own from params, `convergence`)."""

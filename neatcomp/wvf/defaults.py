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


def tolerance_default(slip: float) -> float:
    return TOLERANCE_DETERMINISTIC if slip == 0 else TOLERANCE_STOCHASTIC


CONVERGENCE_BUDGETS = {"9x9": (10_000, 50), "13x13": (40_000, 500)}
"""(episode budget, episodes between checkpoints) of a convergence measurement per layout:
the command line's defaults (the pipeline takes its own from params, `convergence`)."""

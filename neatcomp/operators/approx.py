"""Smooth approximations of max / min (thesis §3.6, spec S4), numerically stable.

Each takes a parameter alpha != 0: alpha -> +inf tends to max, alpha -> -inf to min. All
are computed relative to m = max(alpha q1, alpha q2), so exponents are never positive and
nothing overflows for any alpha and Q-values (|alpha q| up to ~1e300).
"""

from __future__ import annotations

import numpy as np

from neatcomp.evaluate import select_on_validation

APPROXIMATIONS = ("boltzmann", "logsumexp", "mellowmax")


def _check_alpha(alpha: float) -> float:
    alpha = float(alpha)
    if alpha == 0.0 or not np.isfinite(alpha):
        raise ValueError(f"alpha: must be finite and non-zero, got {alpha!r}")
    return alpha


def boltzmann(q1, q2, alpha: float):
    """(q1 e^{a q1} + q2 e^{a q2}) / (e^{a q1} + e^{a q2})."""
    alpha = _check_alpha(alpha)
    a1, a2 = alpha * np.asarray(q1, float), alpha * np.asarray(q2, float)
    m = np.maximum(a1, a2)
    w1, w2 = np.exp(a1 - m), np.exp(a2 - m)
    return (q1 * w1 + q2 * w2) / (w1 + w2)


def logsumexp(q1, q2, alpha: float):
    """(1/a) log(e^{a q1} + e^{a q2}); lies above max for a > 0 (by at most log 2 / a)."""
    alpha = _check_alpha(alpha)
    a1, a2 = alpha * np.asarray(q1, float), alpha * np.asarray(q2, float)
    m = np.maximum(a1, a2)
    return (m + np.log1p(np.exp(-np.abs(a1 - a2)))) / alpha


def mellowmax(q1, q2, alpha: float):
    """(1/a) log((e^{a q1} + e^{a q2}) / 2): between min and max."""
    alpha = _check_alpha(alpha)
    return logsumexp(q1, q2, alpha) - np.log(2.0) / alpha


FUNCTIONS = {"boltzmann": boltzmann, "logsumexp": logsumexp, "mellowmax": mellowmax}


def approximation(name: str, alpha: float):
    """A two-argument operator ``op(q1, q2)`` for approximation ``name`` at ``alpha``."""
    if name not in FUNCTIONS:
        raise ValueError(f"approximation: unknown {name!r}; allowed: {list(APPROXIMATIONS)}")
    fn = FUNCTIONS[name]
    alpha = _check_alpha(alpha)

    def op(q1, q2):
        return fn(q1, q2, alpha)

    op.__name__ = f"{name}:{alpha:g}"
    return op


def alpha_grid(lo: float = -20.0, hi: float = 20.0, step: float = 0.5) -> np.ndarray:
    """[lo, hi] in ``step`` increments without 0 (spec S4)."""
    n = int(round((hi - lo) / step))
    grid = lo + step * np.arange(n + 1)
    return grid[np.abs(grid) > 1e-12]


def select_alpha(problem, name: str, grid: np.ndarray | None = None):
    """Best alpha on ``grid`` by the training fitness of ``problem`` (an OperatorProblem).

    Every alpha is scored on the same episodes (those of generation 0, key 0 under the
    problem's sampling mode), so the comparison between alphas is paired.
    Returns (best alpha, fitness per alpha).
    """
    grid = alpha_grid() if grid is None else np.asarray(grid, float)
    scores = np.array([problem.fitness_of_callable(approximation(name, a), 0, 0) for a in grid])
    best = int(np.argmax(scores))  # ties: the first (most negative) alpha
    return float(grid[best]), scores


def select_alpha_on_validation(model, q, comps, bounds, name: str, n_episodes: int, seed: int,
                               metric: str = "return", grid: np.ndarray | None = None):
    """Best alpha on ``grid`` by the mean ``metric`` on run ``seed``'s validation episodes,
    the episodes its genomes are chosen on (neatcomp.evaluate.select_on_validation), so that
    the approximations and the learned operator are chosen alike. Ties: the first (most
    negative) alpha. Returns (best alpha, score per alpha)."""
    grid = alpha_grid() if grid is None else np.asarray(grid, float)
    best, scores = select_on_validation(
        model, q, comps, bounds, [(str(i), approximation(name, a)) for i, a in enumerate(grid)],
        n_episodes, seed, metric)
    return float(grid[int(best)]), np.array(list(scores.values()))

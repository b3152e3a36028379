"""Symbolic regression of a learned operator with gplearn (thesis §4.5, spec S8)."""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np

FUNCTION_SET = ("add", "sub", "mul", "min", "max")
ACCURATE_R2 = 0.95
"""A fit explains the operator when R^2 >= this (the expression's, or a plane's)."""


@dataclass(frozen=True)
class SymbolicFit:
    """A fitted expression in the operator's inputs X0, X1 (, X2) and its R^2 on the grid,
    beside the R^2 of the best affine function (how much a min or max adds to a plane)."""

    expression: str
    r2: float
    grid: tuple[np.ndarray, ...]
    target: np.ndarray
    prediction: np.ndarray
    linear_r2: float
    linear_coef: tuple[float, ...]


def operator_grid(q_values: np.ndarray, n_inputs: int, points: int = 30):
    """A regular grid over [min, max] of the observed Q-values, one axis per input.

    Returns the (points**n_inputs, n_inputs) inputs and the axes.
    """
    q = np.asarray(q_values, dtype=float)
    axis = np.linspace(float(q.min()), float(q.max()), points)
    mesh = np.meshgrid(*([axis] * n_inputs), indexing="ij")
    return np.stack([m.ravel() for m in mesh], axis=1), axis


def fit_operator(operator, q_values: np.ndarray, n_inputs: int = 2, points: int = 30,
                 seed: int = 0, population: int = 1000, generations: int = 20,
                 parsimony: float = 0.001) -> SymbolicFit:
    """Fit ``operator`` (an array callable) on a grid spanning ``q_values``.

    gplearn's SymbolicRegressor with the function set add, sub, mul, min, max.
    """
    from gplearn.genetic import SymbolicRegressor

    X, axis = operator_grid(q_values, n_inputs, points)
    y = np.asarray(operator(*X.T), dtype=float)
    reg = SymbolicRegressor(population_size=population, generations=generations,
                            function_set=FUNCTION_SET, parsimony_coefficient=parsimony,
                            random_state=seed, n_jobs=1, verbose=0)
    reg.fit(X, y)
    pred = reg.predict(X)
    r2 = r_squared(y, pred)
    coef = affine_fit(X, y)
    plane = (X * np.array(coef[:-1])).sum(axis=1) + coef[-1]
    return SymbolicFit(str(reg._program), r2, (axis,) * n_inputs, y, pred,
                       r_squared(y, plane), coef)


def affine_fit(X: np.ndarray, y: np.ndarray) -> tuple[float, ...]:
    """The least-squares coefficients (w_1 .. w_k, b) of ``y ~ X @ w + b``.

    Solved in exact rational arithmetic on the float inputs and rounded once at the end, so
    the result is the same on every machine: LAPACK's least squares (``np.linalg.lstsq``)
    differs in the last bits between OpenBLAS's CPU kernels, which made the stored symbolic
    fits of one machine unreproducible on another.
    """
    rows = [[Fraction(v) for v in row] + [Fraction(1)] for row in np.asarray(X).tolist()]
    target = [Fraction(v) for v in np.asarray(y, dtype=float).tolist()]
    k = len(rows[0])
    # the normal equations [A | b], then Gauss-Jordan elimination with exact pivots
    system = [[sum(r[i] * r[j] for r in rows) for j in range(k)]
              + [sum(r[i] * t for r, t in zip(rows, target, strict=True))] for i in range(k)]
    for col in range(k):
        pivot = next((i for i in range(col, k) if system[i][col] != 0), None)
        if pivot is None:
            raise ValueError("affine_fit: the inputs do not span an affine function "
                             "(a constant column)")
        system[col], system[pivot] = system[pivot], system[col]
        head = system[col]
        for i in range(k):
            if i != col and system[i][col] != 0:
                factor = system[i][col] / head[col]
                system[i] = [a - factor * h for a, h in zip(system[i], head, strict=True)]
    return tuple(float(system[i][k] / system[i][i]) for i in range(k))


def min_based(fit: dict) -> bool:
    """Whether a fit summary (``r2``, ``expression``, ``linear_r2``) shows a min-based operator:
    the expression is accurate, uses a min, and the min matters (a plane is not accurate)."""
    return (fit["r2"] >= ACCURATE_R2 and "min" in fit["expression"]
            and fit["linear_r2"] < ACCURATE_R2)


def r_squared(y: np.ndarray, prediction: np.ndarray) -> float:
    """Coefficient of determination; 1 for an exact fit of a constant target."""
    ss_res = float(np.sum((y - prediction) ** 2))
    ss_tot = float(np.sum((y - y.mean()) ** 2))
    return 1.0 - ss_res / ss_tot if ss_tot > 0 else (1.0 if ss_res == 0 else 0.0)

"""Goals, base tasks, bounds and Boolean compositions (spec S2).

A task is a set of desired goals, stored as a boolean row over the goals. A WVF set holds
the base tasks first, then the two bounds ``Qmin`` (nothing desired) and ``Qmax``
(everything desired). A composition refers to base tasks by their index in that set.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations

import numpy as np

COMPOSITION_TYPES = ("and", "or", "not")


def check_composition(kind: str) -> str:
    if kind not in COMPOSITION_TYPES:
        raise ValueError(f"composition: unknown type {kind!r}; allowed: {list(COMPOSITION_TYPES)}")
    return kind


def pairwise_base_tasks(n_goals: int) -> list[tuple[int, ...]]:
    """Four Rooms base tasks: every disjunction {Gi, Gj}, i < j, in lexicographic order."""
    return list(combinations(range(n_goals), 2))


def desired_matrix(tasks: list[tuple[int, ...]], n_goals: int, bounds: bool = True) -> np.ndarray:
    """(T, G) desired goals of ``tasks``; with ``bounds`` the Qmin and Qmax rows follow."""
    rows = [np.isin(np.arange(n_goals), list(t)) for t in tasks]
    if bounds:
        rows += [np.zeros(n_goals, bool), np.ones(n_goals, bool)]
    return np.array(rows, dtype=bool)


def pairwise_base_desired(n_goals: int) -> np.ndarray:
    """The desired goals of the pairwise base tasks of ``n_goals`` goals, without the bound
    rows: the base set whose compositions (:func:`compositions`) the operators learn on."""
    return desired_matrix(pairwise_base_tasks(n_goals), n_goals, bounds=False)


@dataclass(frozen=True)
class Compositions:
    """All compositions of one type over a set of base tasks.

    Attributes:
        kind: "and", "or" or "not".
        operands: (C, k) base-task indices per composition (k = 2 for and/or, 1 for not).
        target: (C, G) desired goals of the composed task.
    """

    kind: str
    operands: np.ndarray
    target: np.ndarray

    def __len__(self) -> int:
        return len(self.operands)


def compositions(kind: str, base_desired: np.ndarray) -> Compositions:
    """Compositions of type ``kind`` over base tasks ``base_desired`` (B, G), spec S2.

    AND: unordered pairs of distinct base tasks that share a goal, target the intersection.
    OR: all unordered pairs of distinct base tasks, target the union.
    NOT: each base task, target the complement.
    """
    check_composition(kind)
    base = np.asarray(base_desired, dtype=bool)
    B = len(base)
    if kind == "not":
        ops = np.arange(B)[:, None]
        return Compositions(kind, ops, ~base)
    pairs = [(i, j) for i, j in combinations(range(B), 2)
             if kind == "or" or np.any(base[i] & base[j])]
    ops = np.array(pairs, dtype=np.int64).reshape(-1, 2)
    if kind == "and":
        target = base[ops[:, 0]] & base[ops[:, 1]]
    else:
        target = base[ops[:, 0]] | base[ops[:, 1]]
    return Compositions(kind, ops, target)


def base_rows(desired: np.ndarray) -> np.ndarray:
    """Indices of the base tasks in a WVF set's ``desired`` (T, G): all rows but the bounds."""
    desired = np.asarray(desired, dtype=bool)
    lo, hi = bound_rows(desired)
    return np.array([t for t in range(len(desired)) if t not in (lo, hi)], dtype=np.int64)


def bound_rows(desired: np.ndarray) -> tuple[int, int]:
    """Row indices of Qmin (all False) and Qmax (all True) in a WVF set's ``desired``."""
    desired = np.asarray(desired, dtype=bool)
    lo = np.flatnonzero(~desired.any(axis=1))
    hi = np.flatnonzero(desired.all(axis=1))
    if len(lo) != 1 or len(hi) != 1:
        raise ValueError("desired: a WVF set needs exactly one all-False (Qmin) and one "
                         "all-True (Qmax) row")
    return int(lo[0]), int(hi[0])

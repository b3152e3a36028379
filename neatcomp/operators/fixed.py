"""The Boolean task algebra's operators (thesis §2.5, spec S4), pointwise on Q-values."""

from __future__ import annotations

import numpy as np

from neatcomp.tasks import check_composition


def fixed_or(q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
    """Disjunction: max."""
    return np.maximum(q1, q2)


def fixed_and(q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
    """Conjunction: min."""
    return np.minimum(q1, q2)


def fixed_not(q: np.ndarray, qmin: np.ndarray, qmax: np.ndarray) -> np.ndarray:
    """Negation: (Qmin + Qmax) - Q."""
    return (qmin + qmax) - q


FIXED = {"and": fixed_and, "or": fixed_or, "not": fixed_not}


def fixed_operator(kind: str):
    """The fixed operator for composition type ``kind``."""
    return FIXED[check_composition(kind)]

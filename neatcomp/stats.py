"""Statistics of results (spec S7): confidence intervals and significance tests."""

from __future__ import annotations

import numpy as np
from scipy import stats as sps


def mean_ci(x, confidence: float = 0.95) -> tuple[float, float, float]:
    """Mean and t-based confidence interval (lo, hi) of the mean of ``x``.

    A sample of one value, or of equal values, has a zero-width interval.
    """
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        raise ValueError("mean_ci: empty sample")
    m = float(x.mean())
    if x.size < 2 or np.all(x == x[0]):
        return m, m, m
    half = float(sps.t.ppf(0.5 + confidence / 2, x.size - 1) * x.std(ddof=1) / np.sqrt(x.size))
    return m, m - half, m + half

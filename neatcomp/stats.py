"""Statistics of results (spec S7): the thesis' tests and, beside them, sturdier ones.

Thesis procedure (§4.4), per comparison of an alternative operator against the fixed one:
Shapiro-Wilk on each sample (normal when p > 0.05); both normal -> two-sample t-test, else
Mann-Whitney U; one-sided, the alternative being "better than fixed"; markers
ns > 0.05 >= * > 0.01 >= ** > 0.001 >= *** > 0.0001 >= ****; error bars are t-based 95% CIs.

Beside it: the paired Wilcoxon signed-rank test by seed, Holm-Bonferroni across the
comparisons of one figure, a bootstrap CI of the difference of means, and the probability
of improvement P(alt > fixed) + P(alt = fixed) / 2.

Degenerate samples get defined answers instead of NaN: a constant or tiny sample (n < 3) is
treated as not normal; if neither sample varies and they are equal, p = 1.
"""

from __future__ import annotations

import warnings
from dataclasses import asdict, dataclass

import numpy as np
from scipy import stats as sps

ALPHA_NORMAL = 0.05
ALPHA = 0.05
"""Significance level of the thesis test: a comparison is significant when p <= ALPHA."""


METRIC_BOUNDS = {"success_rate": (0.0, 1.0)}
"""The range a metric's mean cannot leave; its intervals are cut to it."""


def mean_ci(x, confidence: float = 0.95, bounds: tuple[float, float] | None = None
            ) -> tuple[float, float, float]:
    """Mean and t-based confidence interval (lo, hi) of the mean of ``x``, cut to
    ``bounds`` where given (a success rate's interval ends at 1: the mean cannot pass it,
    so the cut interval covers it as often as the uncut one).

    A sample of one value, or of equal values, has a zero-width interval.
    """
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        raise ValueError("mean_ci: empty sample")
    m = float(x.mean())
    if x.size < 2 or np.all(x == x[0]):
        return m, m, m
    half = float(sps.t.ppf(0.5 + confidence / 2, x.size - 1) * x.std(ddof=1) / np.sqrt(x.size))
    if bounds is None:
        return m, m - half, m + half
    return m, max(bounds[0], m - half), min(bounds[1], m + half)


def marker(p: float) -> str:
    """Significance marker of a p-value (spec S7)."""
    if p <= 0.0001:
        return "****"
    if p <= 0.001:
        return "***"
    if p <= 0.01:
        return "**"
    if p <= ALPHA:
        return "*"
    return "ns"


def is_normal(x) -> tuple[bool, float]:
    """Shapiro-Wilk: (normal?, p). n < 3 or a constant sample counts as not normal, p = nan
    is never returned (0.0 stands for "not testable")."""
    x = np.asarray(x, dtype=float)
    if x.size < 3 or np.all(x == x[0]):
        return False, 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        p = float(sps.shapiro(x).pvalue)
    return p > ALPHA_NORMAL, p


@dataclass(frozen=True)
class Comparison:
    """One alternative-vs-fixed comparison."""

    test: str
    """"t-test", "mann-whitney" or "degenerate" (both samples constant and equal)."""
    statistic: float
    p: float
    marker: str
    shapiro_p_alt: float
    shapiro_p_fixed: float
    n_alt: int
    n_fixed: int

    def to_dict(self) -> dict:
        return asdict(self)


def thesis_test(alt, fixed) -> Comparison:
    """The thesis' one-sided test that ``alt`` is better (larger) than ``fixed``."""
    a = np.asarray(alt, dtype=float)
    f = np.asarray(fixed, dtype=float)
    if a.size == 0 or f.size == 0:
        raise ValueError("thesis_test: empty sample")
    na, pa = is_normal(a)
    nf, pf = is_normal(f)
    if np.all(a == a[0]) and np.all(f == f[0]) and a[0] == f[0]:
        return Comparison("degenerate", 0.0, 1.0, "ns", pa, pf, a.size, f.size)
    if na and nf:
        res = sps.ttest_ind(a, f, alternative="greater")
        name = "t-test"
    else:
        res = sps.mannwhitneyu(a, f, alternative="greater")
        name = "mann-whitney"
    p = float(res.pvalue)
    if not np.isfinite(p):  # pragma: no cover - guarded above; keep the promise of no NaN
        p = 1.0
    return Comparison(name, float(res.statistic), p, marker(p), pa, pf, a.size, f.size)


def wilcoxon_paired(alt, fixed) -> tuple[float, float]:
    """One-sided Wilcoxon signed-rank test on paired samples (by seed): (statistic, p).

    All differences zero -> (0, 1).
    """
    a = np.asarray(alt, dtype=float)
    f = np.asarray(fixed, dtype=float)
    if a.shape != f.shape:
        raise ValueError("wilcoxon_paired: samples must be paired (same length)")
    d = a - f
    if np.all(d == 0):
        return 0.0, 1.0
    res = sps.wilcoxon(a, f, alternative="greater", zero_method="wilcox")
    return float(res.statistic), float(res.pvalue)


def holm(pvalues) -> np.ndarray:
    """Holm-Bonferroni adjusted p-values (step-down, monotone, capped at 1)."""
    p = np.asarray(pvalues, dtype=float)
    m = p.size
    order = np.argsort(p, kind="stable")
    adj = np.empty(m)
    running = 0.0
    for rank, i in enumerate(order):
        running = max(running, (m - rank) * p[i])
        adj[i] = min(1.0, running)
    return adj


def bootstrap_diff_ci(alt, fixed, confidence: float = 0.95, n_resamples: int = 10_000,
                      seed: int = 0) -> tuple[float, float, float]:
    """Difference of means alt - fixed and its percentile bootstrap CI (independent
    resampling of each sample). Constant samples give a zero-width interval."""
    a = np.asarray(alt, dtype=float)
    f = np.asarray(fixed, dtype=float)
    diff = float(a.mean() - f.mean())
    if (np.all(a == a[0]) and np.all(f == f[0])) or min(a.size, f.size) < 2:
        return diff, diff, diff
    res = sps.bootstrap((a, f), lambda x, y, axis=-1: x.mean(axis=axis) - y.mean(axis=axis),
                        confidence_level=confidence, n_resamples=n_resamples, method="percentile",
                        vectorized=True, rng=np.random.default_rng(seed))
    return diff, float(res.confidence_interval.low), float(res.confidence_interval.high)


def probability_of_improvement(alt, fixed) -> float:
    """P(X > Y) + P(X = Y) / 2 for X from ``alt``, Y from ``fixed`` (all pairs)."""
    a = np.asarray(alt, dtype=float)[:, None]
    f = np.asarray(fixed, dtype=float)[None, :]
    return float(np.mean((a > f) + 0.5 * (a == f)))


def compare(alt, fixed, paired: bool = True, seed: int = 0, bootstrap: bool = True,
            bounds: tuple[float, float] | None = None) -> dict:
    """Every statistic of one comparison, for a results table; the difference of means with
    its percentile bootstrap CI only with ``bootstrap`` (a caller with its own interval,
    e.g. over paired units, skips its 10,000 resamples); each mean's interval cut to the
    metric's ``bounds``."""
    out = thesis_test(alt, fixed).to_dict()
    m_a, lo_a, hi_a = mean_ci(alt, bounds=bounds)
    m_f, lo_f, hi_f = mean_ci(fixed, bounds=bounds)
    out.update({"mean_alt": m_a, "ci_alt": [lo_a, hi_a], "mean_fixed": m_f,
                "ci_fixed": [lo_f, hi_f]})
    if paired and len(alt) == len(fixed):
        out["wilcoxon_statistic"], out["wilcoxon_p"] = wilcoxon_paired(alt, fixed)
    if bootstrap:
        diff, lo, hi = bootstrap_diff_ci(alt, fixed, seed=seed)
        out.update({"diff": diff, "diff_ci": [lo, hi]})
    out["prob_improvement"] = probability_of_improvement(alt, fixed)
    return out

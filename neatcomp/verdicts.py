"""Verdicts of claims: four outcomes, each with its reason, from run-paired samples (spec S7).

A claim compares an alternative operator with a reference (the fixed operator, or another
alternative) on the same runs: run r's operators all meet run r's WVF set and test episodes,
so the unit of evidence is the run's difference d_r = alt_r - ref_r. The decision uses

- the exact one-sided sign-flip permutation test of the mean difference (H1: alt better),
  pre-specified (over more than 16 units, as in the synthesis, 100,000 flips from a fixed
  seed); its smallest attainable p at n runs is 2^-n (0.125 at n = 3, 0.03125 at
  n = 5), the same floor as the exact Wilcoxon signed-rank test;
- the t-based 95% confidence interval of the mean difference (not a bootstrap: n is 3-10);
- a margin m fixed in advance (a return or a success rate), below which a difference does not
  count, and the fixed operator's regret R (optimum - fixed), its headroom.

Outcomes, by the claim's kind:

- ``better`` ("alt beats ref"): untestable when R <= m (nothing can beat an operator that is
  already within the margin of the optimum); inconclusive when the test's floor at this n is
  above alpha; reproduced when p <= alpha; contradicted when the CI's upper bound is below m
  (a gain of m is excluded); otherwise inconclusive (the CI straddles 0 and m).
- ``no_better`` ("no advantage", and the rows the thesis marks ns): untestable when R <= m
  (it holds by construction); reproduced when the CI's upper bound is below m (non-
  superiority); contradicted when its lower bound is above m (an advantage of more than m is
  shown); otherwise inconclusive.
- ``equal`` ("matches"): equivalence, two one-sided tests at the CI: reproduced when the CI
  lies inside (-m, m); contradicted when it lies outside it; otherwise inconclusive.
- ``level`` ("reaches the ceiling"): alt alone against a ceiling c: reproduced when the CI's
  lower bound is at least c - m, contradicted when its upper bound is below c - m.

Knows no paths and no params.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
from scipy import stats as sps

from neatcomp.stats import ALPHA

OUTCOMES = ("reproduced", "contradicted", "inconclusive", "untestable")
KINDS = ("better", "no_better", "equal", "level")
CONFIDENCE = 0.95


def paired_floor(n: int) -> float:
    """Smallest one-sided p of the exact sign-flip (or Wilcoxon signed-rank) test at n pairs."""
    return 0.5 ** int(n) if n > 0 else 1.0


def mann_whitney_floor(n1: int, n2: int) -> float:
    """Smallest one-sided p of the exact Mann-Whitney U test at n1 vs n2 samples."""
    return 1.0 / math.comb(int(n1) + int(n2), int(n1)) if n1 > 0 and n2 > 0 else 1.0


EXACT_UP_TO = 16
"""Pairs up to which the sign-flip test enumerates all 2^n patterns; above, it draws
MONTE_CARLO of them from a fixed seed (still the same p for the same data)."""
MONTE_CARLO = 100_000


def paired_test(alt, ref) -> float:
    """One-sided p of the sign-flip permutation test that mean(alt - ref) > 0.

    Exact (every sign pattern of the differences) up to EXACT_UP_TO pairs, as every run
    count here is; all differences zero gives p = 1.
    """
    d = np.asarray(alt, float) - np.asarray(ref, float)
    if d.ndim != 1 or d.size == 0:
        raise ValueError("paired_test: alt and ref must be paired samples of one or more runs")
    if np.all(d == 0):
        return 1.0
    if d.size == 1:  # two sign patterns; scipy needs two observations
        return 0.5 if d[0] > 0 else 1.0
    exact = d.size <= EXACT_UP_TO
    res = sps.permutation_test((d,), lambda x, axis=-1: np.mean(x, axis=axis),
                               permutation_type="samples", alternative="greater",
                               n_resamples=np.inf if exact else MONTE_CARLO,
                               rng=None if exact else np.random.default_rng(0))
    return float(res.pvalue)


def t_interval(x, confidence: float = CONFIDENCE) -> tuple[float, float, float]:
    """Mean of ``x`` and its t-based two-sided interval; zero width for a constant sample.

    One value has no spread to estimate: its interval is unbounded.
    """
    x = np.asarray(x, float)
    m = float(x.mean())
    if x.size < 2:
        return m, -math.inf, math.inf
    sd = float(x.std(ddof=1))
    if sd == 0:
        return m, m, m
    half = float(sps.t.ppf(0.5 + confidence / 2, x.size - 1)) * sd / math.sqrt(x.size)
    return m, m - half, m + half


@dataclass(frozen=True)
class Verdict:
    """One claim row's decision and the evidence behind it."""

    outcome: str
    reason: str
    n: int
    diff: float
    diff_ci_lo: float
    diff_ci_hi: float
    p: float
    p_floor: float
    regret: float
    regret_closed: float

    def to_dict(self) -> dict:
        return asdict(self)


def _g(x: float) -> str:
    return f"{x:.3g}"


def judge(kind: str, alt, ref=None, *, margin: float, regret: float | None = None,
          ceiling: float | None = None, alpha: float = ALPHA) -> Verdict:
    """The verdict of one claim row (see the module text for the rules).

    ``alt`` and ``ref`` are paired per independent unit (a run, or a cluster of runs);
    ``regret`` is the reference's mean distance below the optimum (None: unknown, so
    headroom is not judged); ``ceiling`` is the target of a ``level`` claim.
    """
    if kind not in KINDS:
        raise ValueError(f"kind: unknown {kind!r}; allowed: {list(KINDS)}")
    if margin < 0:
        raise ValueError(f"margin: must be >= 0, got {margin!r}")
    alt = np.asarray(alt, float)
    if kind == "level":
        if ceiling is None:
            raise ValueError("a level claim needs its ceiling")
        d = alt - ceiling
    else:
        d = alt - np.asarray(ref, float)
    n = int(d.size)
    diff, lo, hi = t_interval(d)
    p = paired_test(alt, ref) if kind != "level" else float("nan")
    floor = paired_floor(n)
    closed = diff / regret if regret is not None and regret > margin else float("nan")
    reg = float("nan") if regret is None else float(regret)

    def verdict(outcome: str, reason: str) -> Verdict:
        return Verdict(outcome, reason, n, diff, lo, hi, p, floor, reg, closed)

    ci = f"CI [{_g(lo)}, {_g(hi)}]"
    headroom = regret is not None and regret <= margin
    if kind == "better":
        if headroom:
            return verdict("untestable", f"no headroom: the reference is {_g(regret)} below "
                                         f"the optimum, within the margin {_g(margin)}")
        if floor > alpha:
            return verdict("inconclusive", f"n = {n} cannot reach alpha: the paired test's "
                                           f"floor is {_g(floor)}")
        if p <= alpha:
            return verdict("reproduced", f"paired p = {_g(p)} <= {alpha}")
        if hi < margin:
            return verdict("contradicted", f"{ci} excludes a gain of the margin {_g(margin)}")
        return verdict("inconclusive", f"p = {_g(p)}; {ci} spans 0 and the margin "
                                       f"{_g(margin)}")
    if kind == "no_better":
        if headroom:
            return verdict("untestable", f"holds by construction: the reference is "
                                         f"{_g(regret)} below the optimum, within the margin")
        if hi < margin:
            return verdict("reproduced", f"{ci}: no gain of the margin {_g(margin)}")
        if lo > margin:
            return verdict("contradicted", f"{ci}: a gain above the margin {_g(margin)}")
        return verdict("inconclusive", f"{ci} spans the margin {_g(margin)}")
    if kind == "equal":
        if -margin < lo and hi < margin:
            return verdict("reproduced", f"{ci} inside +-{_g(margin)}")
        if lo >= margin or hi <= -margin:
            return verdict("contradicted", f"{ci} outside +-{_g(margin)}")
        return verdict("inconclusive", f"{ci} crosses the margin +-{_g(margin)}")
    line = f"{ci} of the distance to {_g(ceiling)}"
    if lo >= -margin:
        return verdict("reproduced", f"{line}: within the margin {_g(margin)}")
    if hi < -margin:
        return verdict("contradicted", f"{line}: more than the margin {_g(margin)} below")
    return verdict("inconclusive", f"{line} spans -{_g(margin)}, the margin below it")


def by_construction(reason: str, n: int, diff: float) -> Verdict:
    """A claim that holds by the design (the run sizes), not by a result: untestable."""
    nan = float("nan")
    return Verdict("untestable", f"holds by construction: {reason}", n, diff, nan, nan, nan,
                   nan, nan, nan)


def majority(k: int, n: int, what: str) -> Verdict:
    """A claim about most runs (k of n show it): reproduced above half, contradicted below."""
    frac = k / n if n else float("nan")
    nan = float("nan")
    outcome = ("reproduced" if 2 * k > n else "contradicted" if 2 * k < n else "inconclusive")
    return Verdict(outcome, f"{k} of {n} runs {what}", n, frac, nan, nan, nan, nan, nan, nan)

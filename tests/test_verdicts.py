"""The verdict rules (neatcomp.verdicts) on hand-computed fixtures: the p floors, the paired
test against scipy and by enumeration, and each of the four outcomes for each claim kind."""

import itertools
import math

import numpy as np
import pytest
from scipy import stats as sps

from neatcomp.evaluate import evaluate_exact
from neatcomp.operators.approx import approximation, logsumexp, mellowmax
from neatcomp.verdicts import (
    OUTCOMES,
    by_construction,
    judge,
    majority,
    mann_whitney_floor,
    paired_floor,
    paired_test,
    t_interval,
)


def test_p_floors_are_those_of_the_exact_tests():
    assert mann_whitney_floor(3, 3) == pytest.approx(0.05)
    assert paired_floor(3) == 0.125
    assert paired_floor(5) == 0.03125
    # scipy's exact tests reach them on perfectly separated samples, and go no lower
    assert sps.mannwhitneyu([4, 5, 6], [1, 2, 3], alternative="greater",
                            method="exact").pvalue == pytest.approx(0.05)
    assert sps.wilcoxon([1, 2, 3], alternative="greater").pvalue == pytest.approx(0.125)
    assert sps.wilcoxon([1, 2, 3, 4, 5], alternative="greater").pvalue == pytest.approx(0.03125)
    assert paired_test([1, 2, 3], [0, 0, 0]) == pytest.approx(0.125)
    assert paired_test([1, 2, 3, 4, 5], [0] * 5) == pytest.approx(0.03125)


def test_the_paired_test_is_scipys_and_the_enumeration_of_every_sign():
    alt = np.array([1.3, 0.2, 2.1, -0.4, 0.9, 1.1])
    ref = np.array([1.0, 0.5, 1.0, 0.0, 0.1, 0.2])
    d = alt - ref
    expected = sps.permutation_test((d,), np.mean, permutation_type="samples",
                                    alternative="greater", n_resamples=np.inf).pvalue
    assert paired_test(alt, ref) == pytest.approx(expected, abs=0, rel=1e-12)
    # by hand: the share of the 2^6 sign patterns whose mean is at least the observed one
    means = [np.mean(np.array(s) * np.abs(d)) for s in itertools.product([1, -1], repeat=6)]
    by_hand = np.mean(np.array(means) >= d.mean() - 1e-12)
    assert paired_test(alt, ref) == pytest.approx(by_hand)
    # |d| = .3 .3 1.1 .4 .8 .9 (sum 3.8), observed sum 2.4: a pattern reaches it when the
    # magnitudes it makes negative add up to at most 0.7: {}, {.3}, {.3}, {.4}, {.3 .3},
    # {.3 .4}, {.3 .4}, so 7 of 64
    assert by_hand == pytest.approx(7 / 64)


def test_zero_differences_give_p_one_and_ties_are_kept():
    assert paired_test([1, 2], [1, 2]) == 1.0
    assert paired_test([3.0], [1.0]) == 0.5 and paired_test([1.0], [3.0]) == 1.0  # one unit
    # two zeros and one positive: flipping a zero changes nothing, so p = 1/2, not 1/8
    assert paired_test([1, 1, 2], [1, 1, 1]) == pytest.approx(0.5)


def test_the_interval_is_the_t_interval():
    x = np.array([0.3, -0.1, 0.4, 0.2, 0.05])
    m, lo, hi = t_interval(x)
    elo, ehi = sps.t.interval(0.95, len(x) - 1, loc=x.mean(), scale=sps.sem(x))
    assert (m, lo, hi) == pytest.approx((x.mean(), elo, ehi))
    assert t_interval([2.0, 2.0, 2.0]) == (2.0, 2.0, 2.0)
    assert t_interval([1.0])[1:] == (-math.inf, math.inf)


M = 0.05
GAIN = [0.4, 0.5, 0.3, 0.45, 0.35]  # every run gains: p = 1/32
ZERO = [0.0] * 5


@pytest.mark.parametrize("alt,regret,outcome,why", [
    (GAIN, 1.0, "reproduced", "paired p"),
    ([-0.4, -0.5, -0.3, -0.45, -0.35], 1.0, "contradicted", "excludes a gain"),
    (GAIN[:3], 1.0, "inconclusive", "floor is 0.125"),
    ([0.4, -0.3, 0.2, -0.1, 0.05], 1.0, "inconclusive", "spans 0 and the margin"),
    (GAIN, 0.04, "untestable", "no headroom"),
])
def test_better(alt, regret, outcome, why):
    v = judge("better", alt, [0.0] * len(alt), margin=M, regret=regret)
    assert v.outcome == outcome and why in v.reason
    assert v.n == len(alt) and v.p_floor == 0.5 ** len(alt)


def test_better_reports_the_regret_closed():
    v = judge("better", GAIN, ZERO, margin=M, regret=0.8)
    assert v.diff == pytest.approx(0.4) and v.regret_closed == pytest.approx(0.5)
    assert math.isnan(judge("better", GAIN, ZERO, margin=M).regret_closed)


@pytest.mark.parametrize("alt,regret,outcome", [
    ([0.01, -0.01, 0.0, 0.02, -0.02], 1.0, "reproduced"),   # CI inside (-inf, 0.05)
    ([0.3, 0.32, 0.28, 0.31, 0.29], 1.0, "contradicted"),   # CI above the margin
    ([0.3, -0.2, 0.1, 0.25, -0.1], 1.0, "inconclusive"),    # CI spans the margin
    ([0.3, 0.32, 0.28, 0.31, 0.29], 0.0, "untestable"),     # the reference is optimal
])
def test_no_better(alt, regret, outcome):
    assert judge("no_better", alt, ZERO, margin=M, regret=regret).outcome == outcome


@pytest.mark.parametrize("alt,outcome", [
    ([0.01, -0.01, 0.0, 0.02, -0.02], "reproduced"),
    ([-0.2, -0.21, -0.19, -0.2, -0.22], "contradicted"),
    ([0.01, -0.1, 0.05, 0.02, -0.07], "inconclusive"),
])
def test_equal_is_an_equivalence_test(alt, outcome):
    # headroom does not matter: a learned operator can fall short of an optimal fixed one
    assert judge("equal", alt, ZERO, margin=M, regret=0.0).outcome == outcome


@pytest.mark.parametrize("alt,outcome", [
    ([1.0, 0.999, 1.0, 0.998, 1.0], "reproduced"),
    ([0.88, 0.87, 0.89, 0.88, 0.88], "contradicted"),
    ([1.0, 0.9, 1.0, 0.95, 1.0], "inconclusive"),
])
def test_level_against_a_ceiling(alt, outcome):
    assert judge("level", alt, margin=0.01, ceiling=1.0).outcome == outcome


def test_designs_and_majorities():
    v = by_construction("the run sizes set it", 10, 0.25)
    assert v.outcome == "untestable" and "by construction" in v.reason
    assert majority(7, 10, "min-based").outcome == "reproduced"
    assert majority(3, 10, "min-based").outcome == "contradicted"
    assert majority(5, 10, "min-based").outcome == "inconclusive"
    assert set(OUTCOMES) == {"reproduced", "contradicted", "inconclusive", "untestable"}


def test_bad_kinds_and_margins_are_refused():
    with pytest.raises(ValueError, match="kind"):
        judge("beats", GAIN, ZERO, margin=M)
    with pytest.raises(ValueError, match="margin"):
        judge("better", GAIN, ZERO, margin=-1)


def test_mellowmax_is_logsumexp_less_a_constant_so_their_policies_agree(vi9):
    """Why the claims show LogSumExp once: same greedy policy, same returns, at every alpha."""
    model, wvf = vi9
    rng = np.random.default_rng(3)
    q = wvf.q + rng.normal(0, 0.5, wvf.q.shape)  # suboptimal WVFs, where alpha matters
    q1, q2 = q[0].ravel(), q[1].ravel()
    comps = wvf.compositions("and")
    for alpha in (-8.0, -1.5, -0.5, 2.0):
        diff = mellowmax(q1, q2, alpha) - logsumexp(q1, q2, alpha)
        np.testing.assert_allclose(diff, -np.log(2) / alpha, rtol=1e-12)
        r_lse, s_lse = evaluate_exact(model, q, comps, approximation("logsumexp", alpha),
                                      wvf.bounds)
        r_mm, s_mm = evaluate_exact(model, q, comps, approximation("mellowmax", alpha),
                                    wvf.bounds)
        np.testing.assert_array_equal(r_lse, r_mm)
        np.testing.assert_array_equal(s_lse, s_mm)

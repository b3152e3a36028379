import numpy as np
import pytest
from scipy import stats as sps

from neatcomp.stats import (
    bootstrap_diff_ci,
    compare,
    holm,
    is_normal,
    marker,
    mean_ci,
    probability_of_improvement,
    thesis_test,
    wilcoxon_paired,
)


def test_mean_ci_by_hand():
    # x = 1..5: mean 3, s = sqrt(2.5), t_{0.975,4} = 2.7764451
    m, lo, hi = mean_ci([1, 2, 3, 4, 5])
    half = 2.7764451051977987 * np.sqrt(2.5) / np.sqrt(5)
    assert m == 3 and lo == pytest.approx(3 - half) and hi == pytest.approx(3 + half)
    assert mean_ci([2.0, 2.0, 2.0]) == (2.0, 2.0, 2.0)
    assert mean_ci([7.0]) == (7.0, 7.0, 7.0)


@pytest.mark.parametrize("p,m", [(0.2, "ns"), (0.05, "*"), (0.0500001, "ns"), (0.01, "**"),
                                 (0.005, "**"), (0.001, "***"), (0.0001, "****"), (0.0, "****")])
def test_markers(p, m):
    assert marker(p) == m


def test_thesis_test_uses_t_for_normal_samples():
    rng = np.random.default_rng(0)
    a, f = rng.normal(1.0, 1.0, 10), rng.normal(0.0, 1.0, 10)
    res = thesis_test(a, f)
    assert res.test == "t-test"
    assert res.p == pytest.approx(sps.ttest_ind(a, f, alternative="greater").pvalue)
    assert thesis_test(f, a).p == pytest.approx(1 - res.p)  # one-sided


def test_thesis_test_uses_mann_whitney_otherwise():
    a = np.array([10.0, 10.1, 10.2, 50.0, 60.0, 100.0, 10.0, 10.05, 10.0, 300.0])
    f = np.arange(10, dtype=float)
    assert not is_normal(a)[0]
    res = thesis_test(a, f)
    assert res.test == "mann-whitney"
    assert res.p == pytest.approx(sps.mannwhitneyu(a, f, alternative="greater").pvalue)


def test_hand_computed_mann_whitney():
    # A skewed sample (Shapiro rejects) entirely above the other: U = 18 of 18 pairs and the
    # exact one-sided p is 1 / C(9, 3) = 1 / 84.
    alt = [10.0, 11.0, 12.0, 13.0, 100.0, 1000.0]
    assert not is_normal(alt)[0]
    res = thesis_test(alt, [1.0, 2.0, 3.0])
    assert res.test == "mann-whitney" and res.statistic == 18.0
    assert res.p == pytest.approx(1 / 84)
    assert res.marker == "*"


def test_degenerate_samples_have_defined_answers():
    res = thesis_test([1.0, 1.0, 1.0], [1.0, 1.0, 1.0])
    assert (res.test, res.p, res.marker) == ("degenerate", 1.0, "ns")
    res = thesis_test([2.0, 2.0], [1.0, 1.0])
    assert res.test == "mann-whitney" and np.isfinite(res.p)
    assert wilcoxon_paired([1.0, 2.0], [1.0, 2.0]) == (0.0, 1.0)
    assert bootstrap_diff_ci([3.0, 3.0], [1.0, 1.0]) == (2.0, 2.0, 2.0)
    out = compare([1.0], [1.0])
    assert all(np.isfinite(v) for v in (out["p"], out["diff"], out["prob_improvement"]))
    assert "diff" not in compare([1.0, 2.0], [0.5, 1.0], bootstrap=False)


def test_wilcoxon_against_scipy():
    a = np.array([5.1, 4.9, 6.2, 5.8, 6.0, 5.5, 6.3, 5.9])
    f = np.array([5.0, 5.0, 5.1, 5.2, 5.9, 5.0, 5.4, 6.1])
    stat, p = wilcoxon_paired(a, f)
    ref = sps.wilcoxon(a, f, alternative="greater")
    assert (stat, p) == (pytest.approx(ref.statistic), pytest.approx(ref.pvalue))


def test_holm_by_hand():
    # p = [0.01, 0.04, 0.03, 0.005], m = 4: sorted 0.005*4=0.02, 0.01*3=0.03, 0.03*2=0.06,
    # 0.04*1=0.04 -> monotone 0.06
    np.testing.assert_allclose(holm([0.01, 0.04, 0.03, 0.005]), [0.03, 0.06, 0.06, 0.02])
    assert holm([0.9, 0.8]).tolist() == [1.0, 1.0]


def test_probability_of_improvement_by_hand():
    # pairs: (2>1), (2=2), (3>1), (3>2) -> (1 + 0.5 + 1 + 1) / 4
    assert probability_of_improvement([2.0, 3.0], [1.0, 2.0]) == pytest.approx(0.875)


def test_bootstrap_ci_covers_difference():
    rng = np.random.default_rng(3)
    a, f = rng.normal(2, 1, 30), rng.normal(0, 1, 30)
    diff, lo, hi = bootstrap_diff_ci(a, f)
    assert lo < diff < hi and lo > 0.5
    assert bootstrap_diff_ci(a, f) == (diff, lo, hi)  # seeded


def test_a_success_rates_interval_ends_at_its_bounds():
    from neatcomp.stats import METRIC_BOUNDS, mean_ci

    x = [1.0, 1.0, 1.0, 0.9, 1.0]
    m, lo, hi = mean_ci(x)
    assert hi > 1.0  # the t interval passes the largest possible rate
    mb, lob, hib = mean_ci(x, bounds=METRIC_BOUNDS["success_rate"])
    assert (mb, lob, hib) == (m, lo, 1.0)
    assert mean_ci([0.0, 0.1, 0.0], bounds=(0.0, 1.0))[1] == 0.0

"""The LaTeX writers of the paper: numbers, directions and sentences follow the results."""

import pytest

from neatcomp.report import (
    Macros,
    comparison,
    direction,
    flatten,
    integer,
    num,
    percent,
    pvalue,
    seconds,
    summary,
    table,
    tex_escape,
    value_text,
)


def test_direction_follows_the_test_and_the_interval():
    assert direction(0.01, 0.5) == "better"
    assert direction(0.05, -1.0) == "better"  # the thesis test decides first
    assert direction(0.9, -0.1) == "worse"
    assert direction(0.9, 0.1) == "none"
    assert direction(None, float("nan")) == "none"
    assert comparison("worse", "min") == "is worse than min"
    assert comparison("none", "max", plural=True) == "do not differ significantly from max"


def test_numbers_and_pvalues():
    assert num(-6.98516) == r"\ensuremath{-6.985}"
    assert num(float("nan")) == "--"
    assert num(-0.0004) == num(0.0) == r"\ensuremath{0.000}"
    assert integer(22000) == r"\ensuremath{22{,}000}" and integer(999) == r"\ensuremath{999}"
    assert percent(0.15) == r"\ensuremath{15}\%" and seconds(7200) == r"\ensuremath{2.0}\,h"
    assert pvalue(0.0004) == r"\ensuremath{<0.001}"
    assert pvalue(0.0081) == r"\ensuremath{0.0081}"
    assert pvalue(0.399) == r"\ensuremath{0.40}"
    assert pvalue(None) == "--"


def test_summary_sentences():
    levels = [("15\\%", "worse"), ("30\\%", "none"), ("60\\%", "better")]
    assert summary("The learned AND", "min", levels, "level") == (
        "The learned AND beats min at 60\\%; is worse than min at 15\\%; does not differ "
        "significantly from min at 30\\%.")
    assert summary("The learned AND", "min", [("a", "worse"), ("b", "worse")], "level") == (
        "The learned AND is worse than min at every level.")
    assert summary("The two ANDs", "min", [("a", "none"), ("b", "none")], "level",
                   plural=True) == "The two ANDs do not differ significantly from min at any level."
    assert summary("The learned AND", "min", [("a", "none"), ("b", "worse")], "level") == (
        "The learned AND beats min at no level; is worse than min at b; does not differ "
        "significantly from min at a.")


def test_macros_refuse_duplicates_and_tex_in_keys():
    m = Macros()
    m["and/0.6/mean"] = num(1.5)
    with pytest.raises(KeyError):
        m["and/0.6/mean"] = "2"
    with pytest.raises(KeyError):
        m["bad{key}"] = "1"
    assert r"\resdef{and/0.6/mean}{\ensuremath{1.500}}" in m.render()


def test_escape_flatten_and_tables():
    assert tex_escape("fr9_slip05 50% #1") == r"fr9\_slip05 50\% \#1"
    assert flatten({"a": {"b": 1, "c": {"d": [1, 2]}}, "e": {}}) == [
        ("a.b", 1), ("a.c.d", [1, 2]), ("e", {})]
    assert value_text([0.5, None, True]) == "[0.5, null, true]"
    tex = table(["x", "y"], [["1", "2"]], "lr", "cap", "tab:x")
    assert r"\toprule" in tex and r"1 & 2 \\" in tex and r"\label{tab:x}" in tex
    long = table(["x"], [["1"]], "l", "cap", "tab:y", long=True)
    assert r"\begin{longtable}{l}" in long and r"\endhead" in long


def test_an_interval_above_zero_that_too_few_runs_cannot_test_is_said_to_lead():
    """F15's 3 runs: the paired test's smallest p is 0.125, so an interval above zero is
    neither "better" nor "no difference"."""
    from neatcomp.report import direction, summary

    assert direction(0.125, 1.5, diff_ci_lo=0.02, p_floor=0.125) == "ahead"
    assert direction(0.125, 1.5, diff_ci_lo=-0.1, p_floor=0.125) == "none"
    assert direction(0.03, 1.5, diff_ci_lo=0.02, p_floor=0.001) == "better"
    assert direction(0.2, 1.5, diff_ci_lo=0.02, p_floor=0.001) == "none"
    assert direction(0.2, 1.5) == "none"  # without the floor, as before
    text = summary("The learned AND", "min", [("a", "ahead"), ("b", "none")], "mode", "with")
    assert text == ("The learned AND leads min (its interval above zero; too few runs for a "
                    "significant test) with a; does not differ significantly from min with b.")


def test_the_headline_gives_a_comparison_the_verdict_the_paper_gives_it(tmp_path, monkeypatch):
    """results/headline.json and the paper read a statistics row alike: an interval above
    zero that too few runs cannot test is "ahead" in both, not "none" in one of them."""
    import pandas as pd

    from neatcomp.paper import with_directions
    from stages import headline, paths

    fig = next(f for f in headline.FIGURES if f.headline is not None)
    monkeypatch.setattr(headline, "FIGURES", [fig])
    h = fig.headline
    rows = [dict(setting=h.setting, composition=h.composition, operator=h.operator,
                 metric="return", diff=0.3, paired_p=p, diff_ci_lo=lo, diff_ci_hi=0.5,
                 paired_p_floor=0.125) for p, lo in ((0.125, 0.02), (0.125, -0.1))]
    csv = paths.stats_csv(fig.tables[0].name, tmp_path)
    csv.parent.mkdir(parents=True)
    for row, expected in zip(rows, ("ahead", "none"), strict=True):
        pd.DataFrame([row]).to_csv(csv, index=False)
        _, verdicts, _ = headline.figure_comparisons(tmp_path)
        paper = with_directions(pd.read_csv(csv, dtype={"setting": str})).direction.iloc[0]
        assert verdicts[fig.id] == paper == expected

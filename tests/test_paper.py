"""The paper's claims at two scales (neatcomp.paper.scales_table), its cost section and its
setting labels."""

import json
from pathlib import Path

from neatcomp.paper import cost, scales_table, setting_label
from neatcomp.report import Macros

REPO = Path(__file__).resolve().parents[1]


def _claim(claim, setting, diff, p, verdict, **extra):
    return {"claim": claim, "section": claim[1:4], "figure": "F4", "experiment": "and_optimality",
            "setting": setting, "composition": "and", "operator": "learned", "kind": "better",
            "diff": diff, "p": p, "verdict": verdict, **extra}


PARAMS = {"profile_name": "paper", "experiments": {"and_optimality": {"axis": "optimality"}}}


def test_each_row_sits_beside_the_same_comparison_at_the_other_scale():
    ours = [_claim("C4.6a", "0.45", 0.5, 0.001, "reproduced"),
            _claim("C4.6a", "0.6", -0.1, 0.7, "not reproduced")]
    ref = {"profile": "default",
           "claims": [_claim("C4.6a", "0.6", -0.3, 0.9, "not reproduced"),
                      _claim("C4.6a", "0.45", -0.2, 0.8, "not reproduced")]}
    tex = scales_table(PARAMS, ours, ref)
    rows = [line for line in tex.splitlines() if "45" in line and "&" in line]
    assert len(rows) == 1
    cells = [c.strip() for c in rows[0].rstrip("\\ ").split("&")]
    # default's effect, p, verdict, then this run's: matched by claim and setting, not order
    assert cells[3] == r"\ensuremath{-0.200}" and cells[5] == "not reproduced"
    assert cells[6] == r"\ensuremath{0.500}" and cells[8] == r"\textbf{reproduced}"
    assert r"\multicolumn{3}{c}{\texttt{default}}" in tex and r"\label{tab:scales}" in tex
    assert r"\multicolumn{3}{c}{\texttt{paper}}" in tex


def test_a_row_the_other_scale_did_not_measure_says_so():
    ours = [_claim("C4.6a", "0.45", 0.5, 0.001, "reproduced")]
    tex = scales_table(PARAMS, ours, {"profile": "default", "claims": []})
    assert "not run" in tex


def test_the_reference_profile_itself_shows_no_table():
    ours = [_claim("C4.6a", "0.45", 0.5, 0.001, "reproduced")]
    tex = scales_table({**PARAMS, "profile_name": "default"}, ours,
                       {"profile": "default", "claims": ours})
    assert r"\begin{longtable}" not in tex and "tab:scales" not in tex


def test_the_stored_default_claims_are_the_default_profiles():
    stored = json.loads((REPO / "store" / "claims" / "default.json").read_text())
    assert stored["profile"] == "default" and len(stored["claims"]) > 40


def _stored_claims(profile):
    return json.loads((REPO / "store" / "claims" / f"{profile}.json").read_text())["claims"]


def test_the_stored_paper_claims_leave_unwinnable_rows_untestable():
    """Where the fixed operator is already optimal (min at 45-90%, NOT at 100%) nothing can
    beat it, and C5.4f's sample ratio follows from the run sizes: none of them can be
    reproduced or contradicted. Under the thesis' protocol (base tasks trained to their
    plateau) the same settings leave the fixed operator room, so they are testable."""
    rows = _stored_claims("paper")
    outcome = {(r["claim"], r["setting"], r["protocol"]): r["verdict"] for r in rows}
    for setting in ("0.45", "0.6", "0.75", "0.9"):
        assert outcome[("C4.6a", setting, "ours")] == "untestable", setting
        assert outcome[("C4.6a", setting, "thesis")] != "untestable", setting
    assert outcome[("C4.6f", "1.0", "ours")] == "untestable"
    assert outcome[("C4.6f", "1.0", "thesis")] != "untestable"
    assert {r["verdict"] for r in rows if r["claim"] == "C5.4f"} == {"untestable"}


def test_no_stored_claim_is_contradicted_by_a_test_that_cannot_reach_alpha():
    """A row whose paired test floors above alpha at its n (Boxman's 3 runs: 0.125) is
    inconclusive or, when judged by its interval, reproduced; never contradicted, at either
    stored scale."""
    from neatcomp.stats import ALPHA

    for profile in ("default", "paper"):
        rows = _stored_claims(profile)
        assert any(r["n"] == 3 for r in rows), profile
        unreachable = [r for r in rows if r["p_floor"] is not None and r["p_floor"] > ALPHA]
        assert unreachable, profile
        assert not [(r["claim"], r["setting"]) for r in unreachable
                    if r["verdict"] == "contradicted"], profile


def test_the_cost_section_gives_the_batches_wall_clock_beside_the_stage_sums():
    timings = [{"stage": "operator_and_optimality@0.3-and-0", "seconds": 400.0,
                "cpu_seconds": 1200.0},
               {"stage": "operator_and_optimality@0.3-and-1", "seconds": 400.0,
                "cpu_seconds": 1200.0}]
    batches = [{"started": "2026-12-17T02:00:00Z", "wall_s": 3600.0, "workers": 2},
               {"started": "2026-12-18T09:00:00Z", "wall_s": 5400.0, "workers": 2}]
    m = Macros()
    text = cost(m, timings, batches, "paper")
    assert text.startswith(r"These results were computed in \ensuremath{2} batches")
    one = cost(Macros(), timings, batches[:1], "paper")
    assert one.startswith(r"These results were computed in \ensuremath{1} batch ")
    assert r"\ensuremath{2.5}\,h elapsed in all (the batches' wall clock" in text  # 3600 + 5400 s
    assert "on 2 workers, from 2026-12-17 to 2026-12-18" in text
    assert r"\texttt{store/\allowbreak{}paper/\allowbreak{}batches.\allowbreak{}json}" in text
    # a paragraph break before the table, not the two characters "\n" (LaTeX stops there)
    assert "json}).\n\n\\begin{table}" in text and r"\n" not in text
    assert r"\resdef{cost/batches}{2}" in m.render()
    assert r"\resdef{cost/cpu/hours}{0.67}" in m.render()  # 2400 CPU-seconds
    # a run that was not made in batches says nothing of them
    plain = Macros()
    assert cost(plain, timings).startswith("\\begin") and "cost/batches" not in plain.render()


def test_a_table_names_a_setting_in_fewer_words_than_the_text():
    params = {"neat": {"generations": 3000, "population": 300},
              "experiments": {"budget": {"axis": "sampling"},
                              "and_optimality": {"axis": "optimality"}}}
    assert setting_label(params, "budget", "exact") == \
        r"exact sampling, NEAT \ensuremath{3{,}000} $\times$ \ensuremath{300}"
    assert setting_label(params, "budget", "exact", short=True) == \
        r"exact, \ensuremath{3{,}000}{$\times$}\ensuremath{300}"
    assert setting_label(params, "and_optimality", "0.15") == r"\ensuremath{15}\%"


MARGINS = {"mean_return": 0.05, "success_rate": 0.01}


def _judged(claim, setting, verdict, **extra):
    row = _claim(claim, setting, 0.5, 0.01, verdict)
    row.update(ours=False, statement=f"statement {claim}", n=10, diff_ci_lo=0.3,
               diff_ci_hi=0.7, p_floor=0.5 ** 10, regret=1.0, regret_closed=0.5,
               thesis_verdict="not reproduced", reason="why")
    row.update(extra)
    return row


def test_the_claims_table_shows_the_effect_its_share_of_regret_and_both_verdicts():
    from neatcomp.paper import claims_table

    rows = [_judged("C4.6a", "0.45", "reproduced"),
            _judged("C6.1a", "0.45", "inconclusive", ours=True)]
    tex = claims_table(PARAMS, rows, MARGINS)
    line = next(t for t in tex.splitlines() if t.startswith("C4.6a"))
    cells = [c.strip() for c in line.rstrip("\\ ").split("&")]
    assert cells[4:] == ["10", r"\ensuremath{0.500} [\ensuremath{0.300}, \ensuremath{0.700}]",
                         r"\ensuremath{50}\%", r"\ensuremath{0.010} (\ensuremath{<0.001})",
                         r"\textbf{reproduced}", "not reproduced"]
    assert "statement C6.1a (ours)" in tex  # ours after the thesis', marked
    assert tex.index("C4.6a") < tex.index("C6.1a")
    assert r"\ensuremath{0.05} return and \ensuremath{0.01} success rate" in tex


def test_the_counts_are_of_the_thesis_claims_apart_from_ours():
    from neatcomp.paper import claim_macros

    rows = [_judged("C4.6a", "0.45", "reproduced"), _judged("C4.6a", "0.6", "untestable"),
            _judged("C5.3a", "0.5", "inconclusive"), _judged("C4.6b", "1.0", "contradicted")]
    ours = _judged("C6.1a", "all", "reproduced", ours=True)
    m = Macros()
    claim_macros(m, rows + [ours], MARGINS)
    text = m.render()
    for key, value in (("thesis/rows", 4), ("thesis/ids", 3), ("thesis/reproduced", 1),
                       ("thesis/contradicted", 1), ("thesis/inconclusive", 1),
                       ("thesis/untestable", 1)):
        assert rf"\resdef{{claims/{key}}}{{{value}}}" in text, key
    assert (r"\resdef{claims/ours/text}{ Of the rows of our own claims, \ensuremath{1} of "
            r"\ensuremath{1} is reproduced under our protocol.}") in text
    # only what the paper reads: no count of ours or of the thesis-protocol rows on its own
    assert "claims/ours/rows" not in text and "claims/plateau/rows" not in text
    # no clause for what does not exist; the right number agreement where it does
    assert r"\resdef{claims/thesis/not_measured/text}{}" in text
    for count, clause in ((1, "; 1 comparison is not measured at this scale"),
                          (2, "; 2 comparisons are not measured at this scale")):
        m = Macros()
        claim_macros(m, rows + [_judged("C4.7a", str(i), "not measured")
                                for i in range(count)], MARGINS)
        assert rf"\resdef{{claims/thesis/not_measured/text}}{{{clause}}}" in m.render()


def test_why_claims_fail_groups_the_rows_by_reason():
    from neatcomp.paper import why_claims_fail

    params = {**PARAMS, "transfer": {"source": {"experiment": "and_optimality",
                                                "setting": 0.6}}}
    rows = [_judged("C4.6a", "0.6", "untestable", diff=-0.22, composition="and"),
            _judged("C4.6b", "1.0", "contradicted", diff=-0.12),
            _judged("C5.3a", "0.5", "inconclusive", experiment="boxman"),
            _judged("C5.4a", "0.5", "inconclusive", experiment="transfer")]
    rows[2]["p_floor"] = rows[3]["p_floor"] = 0.125
    rows[2]["n"] = rows[3]["n"] = 3
    rows[2]["regret"], rows[3]["regret"] = 0.21, 0.2
    synthesis = [{"experiment": "budget_large", "setting": "independent", "diff": -0.15},
                 {"experiment": "budget_large", "setting": "exact", "diff": 0.0}]
    fits = {"runs": [{"linear_r2": 0.99}, {"linear_r2": 0.97}, {"linear_r2": 0.5}]}
    text = why_claims_fail(params, rows, synthesis, fits)
    assert r"\emph{No headroom} (1 rows: C4.6a)" in text
    assert r"\emph{Too few independent units} (2 rows: C5.3a, C5.4a)" in text
    assert "$p = 0.125$" in text
    assert "a plane fits 2 of the 3 learned ANDs" in text and "(C4.6b)" in text
    assert r"\ensuremath{-0.150} with independent sampling" in text
    assert r"\ensuremath{0.200} to \ensuremath{0.210} below the optimum" in text
    assert r"which is \ensuremath{-0.220} against min there" in text
    everything = [_judged("C4.6a", "0.45", "reproduced")]
    assert why_claims_fail(params, everything, [], {"runs": []}).startswith("Every claim row")


def test_the_thesis_protocol_rows_are_counted_apart_and_named_in_the_table():
    """Issue 38: the rows judged again under the thesis' WVF protocol do not change the
    counts of the thesis' claims; they have counts of their own and are marked."""
    from neatcomp.paper import claim_macros, claims_table

    params = {**PARAMS, "experiments": {**PARAMS["experiments"],
                                        "and_plateau": {"axis": "optimality"}}}
    rows = [_judged("C4.6a", "0.45", "untestable"),
            _judged("C4.6a", "0.45", "reproduced", protocol="thesis",
                    experiment="and_plateau")]
    m = Macros()
    claim_macros(m, rows, MARGINS)
    text = m.render()
    for key, value in (("thesis/rows", 1), ("thesis/untestable", 1), ("thesis/reproduced", 0)):
        assert rf"\resdef{{claims/{key}}}{{{value}}}" in text, key
    assert (r"\resdef{claims/plateau/text}{ Judged again on WVF sets made under the thesis' "
            r"protocol, \ensuremath{1} further comparison gives \ensuremath{1} reproduced.}"
            ) in text
    tex = claims_table(params, rows, MARGINS)
    assert tex.count("statement C4.6a [thesis protocol]") == 1
    assert tex.index("statement C4.6a &") < tex.index("[thesis protocol]")


def test_the_headline_sentence_gives_each_protocols_verdicts_and_room():
    from neatcomp.paper import headline_dependence

    rows = [_judged("C4.6a", s, "untestable", regret=r) for s, r in (("0.45", 0.002),
                                                                     ("0.6", 0.0))]
    rows += [_judged("C4.6a", s, v, protocol="thesis", regret=r)
             for s, v, r in (("0.45", "reproduced", 4.3), ("0.6", "inconclusive", 2.6))]
    conv = {"fr9": {"n": 1500}, "fr9_plateau": {"n": 400}}
    text = headline_dependence(rows, conv)
    ours, thesis = text.split("; with")
    assert "$N = \\ensuremath{1{,}500}$ episodes" in ours
    assert "untestable at 2 settings" in ours and "0.000} to \\ensuremath{0.002" in ours
    assert "return plateau" in thesis and "400" in thesis
    assert "reproduced at 1 setting and inconclusive at 1 setting" in thesis
    assert headline_dependence(rows[:2], conv).count("; with") == 0  # one protocol measured
    assert headline_dependence([], conv) == ""


def test_the_protocol_table_adds_each_learners_thesis_protocol_with_its_anchor():
    """F14's rows for the thesis protocol: facts (a), (c), (d) of the policy N, (b) of the
    composition-converged anchor; a learner that never reaches composition N has none."""
    from neatcomp.paper import anchored, protocol_table

    def fact(holds):
        return {"holds": holds, "value": {"rise": 0.5, "plateau_spread": 0.0,
                                          "worst_optimal_fraction": 0.5, "base_score": 0.4,
                                          "and_optimal_fraction_max": 0.8}, "text": "t"}

    def summary(learner, definition, n, holds):
        return {"learner": learner, "definition": definition, "n": n,
                "facts": {k: fact(h) for k, h in zip("abcd", holds, strict=True)}}

    study = [summary("today", "policy", 2350, (True, False, False, True)),
             summary("today", "composition", -1, (None, None, None, None)),
             summary("reference", "policy", 400, (True, False, True, True)),
             summary("reference", "composition", 1500, (False, True, False, False))]
    rows = anchored(study)
    assert [(r["learner"], r["n"], r["anchor_n"]) for r in rows] == [
        ("today", 2350, -1), ("reference", 400, 1500)]
    assert [r["facts"]["b"]["holds"] for r in rows] == [False, True]
    assert [sum(bool(f["holds"]) for f in r["facts"].values()) for r in rows] == [2, 4]
    tex = protocol_table(study)
    assert "no anchor" in tex and r"\ensuremath{400} / \ensuremath{1{,}500}" in tex
    assert "not reached / " not in tex.split(r"\midrule")[0]

"""The paper's claims at two scales (neatcomp.paper.scales_table)."""

import json
from pathlib import Path

from neatcomp.paper import scales_table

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
    assert cells[3] == r"\num{-0.200}" and cells[5] == "not reproduced"
    assert cells[6] == r"\num{0.500}" and cells[8] == r"\textbf{reproduced}"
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

"""`neatcomp claims`: the claims table in a 100-column terminal, alone and side by side."""

import pandas as pd
import pytest

from neatcomp.cli import main
from neatcomp.terminal import WIDTH, claims_lines, compare_lines

NAN = float("nan")


def _row(claim, setting, verdict, kind="better", diff=0.5, p=0.01, **extra):
    row = {"claim": claim, "ours": False, "section": "4.6", "figure": "F4",
           "experiment": "and_optimality", "statement": f"statement of {claim}",
           "setting": setting, "composition": "and", "operator": "learned", "versus": "fixed",
           "kind": kind, "metric": "mean_return", "mean_alt": -5.0 + diff, "mean_ref": -5.0,
           "diff": diff, "diff_ci_lo": diff - 0.2, "diff_ci_hi": diff + 0.2, "p": p,
           "p_floor": 0.001, "n": 10, "verdict": verdict, "reason": f"why {claim} {setting}",
           "thesis_verdict": "reproduced" if verdict == "reproduced" else "not reproduced"}
    row.update(extra)
    return row


@pytest.fixture
def claims():
    return pd.DataFrame([
        _row("C4.6a", "0.45", "reproduced"),
        _row("C4.6a", "0.6", "contradicted", diff=-1.25, p=0.99),
        _row("C4.6b", "1.0", "inconclusive", kind="equal", diff=0.01, p=0.4),
        _row("C4.7a", "0.5", "not measured", diff=NAN, p=NAN, mean_alt=NAN, mean_ref=NAN),
        _row("C4.5", "1.0", "untestable", kind="fit", diff=0.3, p=NAN, mean_alt=0.3,
             mean_ref=NAN, statement="a very long statement " * 8),
        _row("C6.1a", "all", "reproduced", ours=True, diff=0.4),
    ])


def test_two_lines_per_claim_and_setting_within_100_columns(claims):
    lines = claims_lines(claims)
    assert max(map(len, lines)) <= WIDTH
    text = "\n".join(lines)
    for claim in claims.claim.unique():
        assert sum(line.startswith(claim + " ") for line in lines) == 1, claim
    i = next(i for i, line in enumerate(lines) if line.strip().startswith("0.6 "))
    row = lines[i]
    assert "-6.250   -5.000  -1.250 [-1.450, -1.050]" in row and " 0.990 " in row
    assert row.split()[-2:] == ["contradicted", "no"]  # our verdict, then the thesis test's
    assert lines[i + 1].strip() == "why C4.6a 0.6"  # the reason under it
    assert "inconclusive" in text and "untestable" in text and "not measured" in text
    assert lines[-4:] == [
        "thesis: 4 claims at 5 settings; its own test alone: 1 reproduced",
        "  1 reproduced, 1 contradicted, 1 inconclusive, 1 untestable, 1 not measured",
        "ours: 1 claims at 1 settings",
        "  1 reproduced, 0 contradicted, 0 inconclusive, 0 untestable, 0 not measured"]


def test_a_claim_under_the_thesis_protocol_is_a_block_of_its_own(claims):
    """Issue 38: C4.6a judged again under the thesis' WVF protocol gets its own header and
    counts, and the comparison keys each protocol's row apart."""
    again = claims[claims.claim == "C4.6a"].assign(protocol="thesis", verdict="reproduced")
    both = pd.concat([claims.assign(protocol="ours"), again], ignore_index=True)
    lines = claims_lines(both)
    heads = [line for line in lines if line.startswith("C4.6a ")]
    assert len(heads) == 2 and heads[1].endswith("[thesis protocol: N = the return plateau]")
    assert lines[-6:-4] == ["thesis: 4 claims at 5 settings; its own test alone: 1 reproduced",
                            "  1 reproduced, 1 contradicted, 1 inconclusive, 1 untestable, "
                            "1 not measured"]
    assert lines[-2:] == ["under the thesis protocol: 1 claims at 2 settings",
                          "  2 reproduced, 0 contradicted, 0 inconclusive, 0 untestable, "
                          "0 not measured"]
    compared = compare_lines(both, claims, ("two protocols", "one"))
    assert sum(line.startswith("C4.6a ") for line in compared) == 2
    absent = [line for line in compared if line.startswith("*") and "absent" in line]
    assert len(absent) == 2  # the thesis protocol's two settings, absent on the right


def test_compare_marks_what_changed_and_what_is_absent(claims):
    other = claims.copy()
    other.loc[1, ["verdict", "diff", "p"]] = ["reproduced", 0.4, 0.02]
    other = other[other.claim != "C6.1a"]
    lines = compare_lines(claims, other, ("results", "paper-results"))
    assert max(map(len, lines)) <= WIDTH
    assert "results" in lines[0] and "paper-results" in lines[0]
    marked = [line for line in lines if line.startswith("*    ")]
    assert len(marked) == 2
    assert "-1.250 p 0.990" in marked[0] and "no" in marked[0]
    assert "+0.400 p 0.020" in marked[0] and "yes" in marked[0]
    assert marked[1].rstrip().endswith("absent")
    unchanged = next(line for line in lines if line.strip().startswith("0.45"))
    assert not unchanged.startswith("*") and unchanged.count("+0.500 p 0.010") == 2
    assert lines[-8].startswith("left:  thesis: 4 claims")
    assert lines[-4].startswith("right: thesis: 4 claims")
    assert lines[-2] == "       ours: 0 claims at 0 settings"


def test_the_command_reads_a_results_folder(claims, tmp_path, capsys):
    (tmp_path / "a").mkdir()
    claims.to_csv(tmp_path / "a" / "claims.csv", index=False)
    assert main(["claims", "--results", str(tmp_path / "a")]) == 0
    out = capsys.readouterr().out
    assert "C4.6a  F4   statement of C4.6a" in out
    assert main(["claims", "--results", str(tmp_path / "a"), "--compare",
                 str(tmp_path / "a")]) == 0
    out = capsys.readouterr().out
    assert "\n*    " not in out  # a result set against itself: nothing differs


@pytest.mark.parametrize("setup,needle", [
    (lambda d: None, "no claims.csv there"),
    (lambda d: (d / "claims.csv").write_text("a,b\n1,2\n"), "not a claims table (no column"),
    (lambda d: (d / "claims.csv").write_text("claim,verdict,mean_fixed\nC4.5,reproduced,1\n"),
     "written before the four outcomes"),
])
def test_a_missing_or_wrong_table_is_one_line_and_exit_2(tmp_path, capsys, setup, needle):
    setup(tmp_path)
    assert main(["claims", "--results", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and len(err.splitlines()) == 1

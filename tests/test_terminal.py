"""`neatcomp claims`: the claims table in a 100-column terminal, alone and side by side."""

import pandas as pd
import pytest

from neatcomp.cli import main
from neatcomp.terminal import WIDTH, claims_lines, compare_lines

NAN = float("nan")


def _row(claim, setting, verdict, kind="better", diff=0.5, p=0.01, **extra):
    row = {"claim": claim, "section": "4.6", "figure": "F4", "experiment": "and_optimality",
           "statement": f"statement of {claim}", "setting": setting, "composition": "and",
           "operator": "learned", "kind": kind, "metric": "mean_return", "mean_alt": -5.0 + diff,
           "mean_fixed": -5.0, "diff": diff, "diff_ci_lo": diff - 0.2, "diff_ci_hi": diff + 0.2,
           "test": "t", "p": p, "verdict": verdict}
    row.update(extra)
    return row


@pytest.fixture
def claims():
    return pd.DataFrame([
        _row("C4.6a", "0.45", "reproduced"),
        _row("C4.6a", "0.6", "not reproduced", diff=-1.25, p=0.99),
        _row("C4.6b", "1.0", "reproduced", kind="equal", diff=0.01, p=NAN),
        _row("C4.7a", "0.5", "not measured", diff=NAN, p=NAN, mean_alt=NAN, mean_fixed=NAN),
        _row("C4.5", NAN, "not reproduced", kind="fit", diff=NAN, p=NAN, mean_alt=0.9998,
             mean_fixed=1.0, statement="a very long statement " * 8),
        _row("C5.4f", "0.5", "reproduced", kind="ratio", diff=0.274, p=NAN,
             mean_alt=805486.5, mean_fixed=2943238.0),
    ])


def test_one_line_per_claim_and_setting_within_100_columns(claims):
    lines = claims_lines(claims)
    assert max(map(len, lines)) <= WIDTH
    text = "\n".join(lines)
    for claim in claims.claim.unique():
        assert sum(line.startswith(claim + " ") for line in lines) == 1, claim
    row = next(line for line in lines if line.strip().startswith("0.6 "))
    assert "-6.250 vs" in row and "-1.250" in row and "p 0.990" in row
    assert row.endswith("not reproduced")
    assert "CI [-0.190, +0.210]" in text  # an "equal" claim is decided by its CI
    assert "R² 0.9998 (plane 1.0000)" in text
    assert "805,486 vs 2,943,238" in text and "ratio 0.274" in text
    assert "not measured" in text
    assert lines[-1] == ("5 claims at 6 settings: 3 reproduced, 2 not reproduced, "
                         "1 not measured")


def test_compare_marks_what_changed_and_what_is_absent(claims):
    other = claims.copy()
    other.loc[1, ["verdict", "diff", "p"]] = ["reproduced", 0.4, 0.02]
    other = other[other.claim != "C5.4f"]
    lines = compare_lines(claims, other, ("results", "paper-results"))
    assert max(map(len, lines)) <= WIDTH
    assert "results" in lines[0] and "paper-results" in lines[0]
    marked = [line for line in lines if line.startswith("*    ")]
    assert len(marked) == 2
    assert "-1.250 p 0.990" in marked[0] and "+0.400 p 0.020" in marked[0]
    assert marked[1].rstrip().endswith("absent")
    unchanged = next(line for line in lines if line.strip().startswith("0.45"))
    assert not unchanged.startswith("*") and unchanged.count("+0.500 p 0.010") == 2
    assert lines[-2].startswith("left:  5 claims") and lines[-1].startswith("right: 4 claims")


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
])
def test_a_missing_or_wrong_table_is_one_line_and_exit_2(tmp_path, capsys, setup, needle):
    setup(tmp_path)
    assert main(["claims", "--results", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and len(err.splitlines()) == 1

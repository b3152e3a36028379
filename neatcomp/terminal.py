"""The claims table for a terminal (``neatcomp claims``): one block per thesis claim, one line
per setting, at most 100 columns; or two result sets side by side. Knows no paths: it takes
the claims tables (pandas DataFrames with the columns the claims stage writes)."""

from __future__ import annotations

import math

import pandas as pd

WIDTH = 100
SHORT = {"reproduced": "yes", "not reproduced": "no", "not measured": "n/a"}


def _num(x, digits: int = 3, sign: bool = False) -> str:
    """``digits`` decimals, or a whole number with thousands grouped from 10,000 up."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    if abs(float(x)) >= 1e4:
        return f"{float(x):+,.0f}" if sign else f"{float(x):,.0f}"
    return f"{float(x):+.{digits}f}" if sign else f"{float(x):.{digits}f}"


def _p(p) -> str:
    if p is None or (isinstance(p, float) and math.isnan(p)):
        return "-"
    return "<0.001" if float(p) < 1e-3 else f"{float(p):.3f}"


def _clip(text: str, width: int) -> str:
    return text if len(text) <= width else text[: width - 3] + "..."


def _evidence(row) -> str:
    """What decided the verdict: p for "better"/"no better" claims, the CI of the difference
    for "equal" ones, R² against the best plane's for the symbolic fit."""
    if row.kind == "fit":
        return f"R² {_num(row.mean_alt, 4)} (plane {_num(row.mean_fixed, 4)})"
    if row.kind == "equal":
        return f"CI [{_num(row.diff_ci_lo, 3, True)}, {_num(row.diff_ci_hi, 3, True)}]"
    if row.kind == "ratio":
        return f"ratio {_num(row.diff)}"
    return f"p {_p(row.p)}"


def _line(row) -> str:
    """One setting of a claim: the alternative's mean against the fixed operator's, their
    difference, the evidence and the verdict."""
    setting = "" if pd.isna(row.setting) else str(row.setting)
    if row.verdict == "not measured":
        return f"    {setting:<14} not measured"
    if row.kind == "fit":
        return f"    {setting:<14} {_evidence(row):<55} {row.verdict}"
    diff = "" if row.kind == "ratio" else _num(row.diff, 3, True)
    return (f"    {setting:<14} {_num(row.mean_alt):>9} vs {_num(row.mean_fixed):>9}  "
            f"{diff:>7}  {_evidence(row):<22} {row.verdict}")


HEAD = ("claim  fig  statement\n"
        f"    {'setting':<14} {'alt':>9} vs {'fixed':>9}  {'diff':>7}  {'evidence':<22} verdict")


def _header(row) -> str:
    return _clip(f"{row.claim:<6} {row.figure:<4} {row.statement}", WIDTH)


def summary(df: pd.DataFrame) -> str:
    counts = df.verdict.value_counts()
    parts = [f"{int(counts.get(v, 0))} {v}" for v in SHORT]
    return f"{df.claim.nunique()} claims at {len(df)} settings: " + ", ".join(parts)


def claims_lines(df: pd.DataFrame) -> list[str]:
    """The claims of one result set."""
    lines = HEAD.splitlines() + [""]
    for _, rows in df.groupby("claim", sort=False):
        lines.append(_header(rows.iloc[0]))
        lines += [_line(r) for r in rows.itertuples()]
    return [_clip(line.rstrip(), WIDTH) for line in [*lines, "", summary(df)]]


def _cell(row) -> str:
    """One side of a comparison: the difference (R² for the fit, the ratio for a ratio),
    the evidence in brief, the verdict in a word."""
    if row is None:
        return f"{'absent':>8}{'':19}"
    if row.verdict == "not measured":
        return f"{'not measured':>12}{'':15}"
    if row.kind == "fit":
        value, evidence = _num(row.mean_alt, 4), f"plane {_num(row.mean_fixed, 4)}"
    elif row.kind == "ratio":
        value, evidence = _num(row.diff), "ratio"
    elif row.kind == "equal":
        value = _num(row.diff, 3, True)
        evidence = f"[{_num(row.diff_ci_lo, 2, True)},{_num(row.diff_ci_hi, 2, True)}]"
    else:
        value, evidence = _num(row.diff, 3, True), f"p {_p(row.p)}"
    return f"{value:>8} {evidence:<14.14} {SHORT[row.verdict]:<3}"


def compare_lines(a: pd.DataFrame, b: pd.DataFrame, labels: tuple[str, str]) -> list[str]:
    """Two result sets side by side, claim by claim and setting by setting: the difference
    (or R²), the evidence and the verdict of each; ``*`` marks a verdict that differs."""
    def key(r):
        return (r.claim, "" if pd.isna(r.setting) else str(r.setting))

    rows_b = {key(r): r for r in b.itertuples()}
    head = f"{'':<4} {'setting':<14} {_clip(labels[0], 27):>27}  {_clip(labels[1], 27):>27}"
    sub = f"{'':<4} {'':<14} {'diff evidence       ok':>27}  {'diff evidence       ok':>27}"
    lines = [head, sub]
    order = list(dict.fromkeys([r.claim for r in a.itertuples()] +
                               [r.claim for r in b.itertuples()]))
    rows_a = {key(r): r for r in a.itertuples()}
    for claim in order:
        keys = [k for k in {**rows_a, **rows_b} if k[0] == claim]
        first = rows_a.get(keys[0]) or rows_b.get(keys[0])
        lines.append(_header(first))
        for k in keys:
            ra, rb = rows_a.get(k), rows_b.get(k)
            differs = (ra is None) != (rb is None) or (ra is not None and rb is not None
                                                       and ra.verdict != rb.verdict)
            lines.append(f"{'*' if differs else '':<4} {k[1]:<14} {_cell(ra)}  {_cell(rb)}")
    lines += ["", "* the verdicts differ", f"left:  {summary(a)}", f"right: {summary(b)}"]
    return [_clip(line.rstrip(), WIDTH) for line in lines]

"""The claims table for a terminal (``neatcomp claims``): one block per claim, two lines per
setting (the numbers and the verdict, then its reason), at most 100 columns; or two result
sets side by side. Knows no paths: it takes
the claims tables (pandas DataFrames with the columns the claims stage writes)."""

from __future__ import annotations

import math

import pandas as pd

WIDTH = 100
SHORT = {"reproduced": "yes", "contradicted": "no", "inconclusive": "?", "untestable": "n/t",
         "not measured": "n/a"}
"""The four outcomes (and "not measured") in a word, for side-by-side tables."""


def _num(x, digits: int = 3, sign: bool = False) -> str:
    """``digits`` decimals, or a whole number with thousands grouped from 10,000 up."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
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


def _ci(row, digits: int = 3) -> str:
    return f"[{_num(row.diff_ci_lo, digits, True)}, {_num(row.diff_ci_hi, digits, True)}]"


def _line(row) -> list[str]:
    """One setting of a claim: the alternative's mean against its reference's, their
    difference and its CI, the paired p, the verdict, the thesis test's verdict; then why."""
    setting = "" if pd.isna(row.setting) else str(row.setting)
    if row.verdict == "not measured":
        return [f"    {setting:<13} not measured"]
    thesis = {"reproduced": "yes", "not reproduced": "no"}.get(row.thesis_verdict, "-")
    head = (f"    {setting:<13} {_num(row.mean_alt):>8} {_num(row.mean_ref):>8} "
            f"{_num(row.diff, 3, True):>7} {_ci(row):<18} {_p(row.p):>6} "
            f"{row.verdict:<12} {thesis}")
    return [head, f"      {row.reason}"]


HEAD = ("claim  fig  statement\n"
        f"    {'setting':<13} {'alt':>8} {'vs':>8} {'diff':>7} {'95% CI':<18} {'p':>6} "
        f"{'verdict':<12} thesis test")


THESIS_PROTOCOL = "[thesis protocol: N = the return plateau]"


def _header(row) -> str:
    protocol = f" {THESIS_PROTOCOL}" if getattr(row, "protocol", "ours") == "thesis" else ""
    return _clip(f"{row.claim:<6} {row.figure:<4} {row.statement}{protocol}", WIDTH)


def summary(df: pd.DataFrame) -> list[str]:
    """The four outcomes counted, the thesis' claims apart from ours, and those judged
    again under the thesis' WVF protocol apart from both: two lines each."""
    df = _with_protocol(df)
    ours, again = df.ours.astype(bool), df.protocol == "thesis"
    lines = []
    parts = [("thesis", df[~ours & ~again]), ("ours", df[ours & ~again])]
    if again.any():
        parts.append(("under the thesis protocol", df[again]))
    for name, part in parts:
        counts = part.verdict.value_counts()
        head = f"{name}: {part.claim.nunique()} claims at {len(part)} settings"
        if name == "thesis":
            head += (f"; its own test alone: {int((part.thesis_verdict == 'reproduced').sum())}"
                     " reproduced")
        lines += [head, "  " + ", ".join(f"{int(counts.get(v, 0))} {v}" for v in SHORT)]
    return lines


def _with_protocol(df: pd.DataFrame) -> pd.DataFrame:
    """The claims with their WVF protocol ("ours", or "thesis": N at the base tasks' return
    plateau); a table written before there were two reads "ours" throughout."""
    if "protocol" in df.columns:
        return df.assign(protocol=df["protocol"].fillna("ours"))
    return df.assign(protocol="ours")


def claims_lines(df: pd.DataFrame) -> list[str]:
    """The claims of one result set, each claim under each WVF protocol it is judged on."""
    df = _with_protocol(df)
    lines = HEAD.splitlines() + [""]
    for _, rows in df.groupby(["claim", "protocol"], sort=False):
        lines.append(_header(rows.iloc[0]))
        lines += [text for r in rows.itertuples() for text in _line(r)]
    return [_clip(line.rstrip(), WIDTH) for line in [*lines, "", *summary(df)]]


def _cell(row) -> str:
    """One side of a comparison: the difference (the fraction for a fit, the ratio for a
    design), the paired p, the verdict in a word."""
    if row is None:
        return f"{'absent':>8}{'':19}"
    if row.verdict == "not measured":
        return f"{'not measured':>12}{'':15}"
    return f"{_num(row.diff, 3, True):>8} {'p ' + _p(row.p):<14.14} {SHORT[row.verdict]:<3}"


def compare_lines(a: pd.DataFrame, b: pd.DataFrame, labels: tuple[str, str]) -> list[str]:
    """Two result sets side by side, claim by claim and setting by setting: the difference
    (or R²), the evidence and the verdict of each; ``*`` marks a verdict that differs."""
    def key(r):
        return (r.claim, r.protocol, "" if pd.isna(r.setting) else str(r.setting))

    a, b = _with_protocol(a), _with_protocol(b)
    rows_b = {key(r): r for r in b.itertuples()}
    head = f"{'':<4} {'setting':<14} {_clip(labels[0], 27):>27}  {_clip(labels[1], 27):>27}"
    sub = f"{'':<4} {'':<14} {'diff paired p       ok':>27}  {'diff paired p       ok':>27}"
    lines = [head, sub]
    order = list(dict.fromkeys([key(r)[:2] for r in a.itertuples()] +
                               [key(r)[:2] for r in b.itertuples()]))
    rows_a = {key(r): r for r in a.itertuples()}
    for claim in order:
        keys = [k for k in {**rows_a, **rows_b} if k[:2] == claim]
        first = rows_a.get(keys[0]) or rows_b.get(keys[0])
        lines.append(_header(first))
        for k in keys:
            ra, rb = rows_a.get(k), rows_b.get(k)
            differs = (ra is None) != (rb is None) or (ra is not None and rb is not None
                                                       and ra.verdict != rb.verdict)
            lines.append(f"{'*' if differs else '':<4} {k[2]:<14} {_cell(ra)}  {_cell(rb)}")
    lines += ["", "* the verdicts differ"]
    for side, df in (("left:  ", a), ("right: ", b)):
        lines += [(side if k == 0 else " " * len(side)) + text
                  for k, text in enumerate(summary(df))]
    return [_clip(line.rstrip(), WIDTH) for line in lines]

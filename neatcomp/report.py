"""LaTeX for the paper: numbers, p-values, comparison sentences and booktabs tables.

Everything the paper states about a result is written by these functions from the result
itself: a number becomes a macro, and a direction ("beats min", "is worse than min") comes
from the test it summarises, so text and numbers cannot disagree. Knows no paths.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

from neatcomp.stats import ALPHA

FIXED_NAMES = {"and": "min", "or": "max", "not": "the fixed negation"}
OPERATOR_NAMES = {
    "fixed": "fixed", "learned": "learned", "boltzmann": "Boltzmann",
    "logsumexp": "LogSumExp", "mellowmax": "MellowMax", "optimal": "optimal",
    "zero_shot": "zero-shot", "zero_shot_scaled": "zero-shot rescaled",
    "boxman": "Boxman-only", "finetune": "fine-tuned",
}

_TEX_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#",
                "_": r"\_", "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}",
                "^": r"\textasciicircum{}"}


def tex_escape(text) -> str:
    """Plain text made safe for LaTeX."""
    return "".join(_TEX_SPECIAL.get(c, c) for c in str(text))


def missing(x) -> bool:
    return x is None or (isinstance(x, float) and math.isnan(x))


def _math(text: str) -> str:
    """``text`` typeset as math wherever it lands (a minus sign, not a hyphen)."""
    return rf"\ensuremath{{{text}}}"


def num(x, digits: int = 3) -> str:
    """A number fixed to ``digits`` decimals (one that rounds to zero unsigned); a dash when
    missing."""
    if missing(x):
        return "--"
    text = f"{float(x):.{digits}f}"
    return _math(text.lstrip("-") if float(text) == 0 else text)


def integer(x) -> str:
    """An integer with its thousands grouped (22000 -> 22,000)."""
    return _math(f"{int(round(float(x))):,}".replace(",", "{,}"))


def pvalue(p) -> str:
    """A p-value: two significant digits, or a bound below 0.001."""
    if missing(p):
        return "--"
    p = float(p)
    if p < 1e-3:
        return _math("<0.001")
    return _math(f"{p:#.2g}")


def percent(x, digits: int = 0) -> str:
    return _math(f"{100 * float(x):.{digits}f}") + r"\%"


def seconds(s) -> str:
    """A duration in the unit a reader expects (s, min or h)."""
    s = float(s)
    if s < 120:
        return _math(f"{s:.1f}") + r"\,s"
    if s < 7200:
        return _math(f"{s / 60:.1f}") + r"\,min"
    return _math(f"{s / 3600:.1f}") + r"\,h"


def direction(p, diff_ci_hi, alpha: float = ALPHA, diff_ci_lo=None, p_floor=None) -> str:
    """``better`` when the paired one-sided test is significant (``p``), ``worse`` when the
    95% CI of the paired difference (alternative minus fixed) lies below 0; given the CI's
    low end and the smallest p the run count allows, ``ahead`` when the CI lies above 0 but
    that floor is above ``alpha`` (too few runs for the test); ``none`` otherwise."""
    if not missing(p) and float(p) <= alpha:
        return "better"
    if not missing(diff_ci_hi) and float(diff_ci_hi) < 0:
        return "worse"
    if not missing(diff_ci_lo) and not missing(p_floor) and float(diff_ci_lo) > 0 \
            and float(p_floor) > alpha:
        return "ahead"
    return "none"


def row_direction(row, alpha: float = ALPHA) -> str:
    """:func:`direction` of one row of a statistics table: its paired p, the interval of the
    paired difference and the smallest p its run count allows."""
    return direction(row.paired_p, row.diff_ci_hi, alpha, diff_ci_lo=row.diff_ci_lo,
                     p_floor=row.paired_p_floor)


_AHEAD = " ({} interval above zero; too few runs for a significant test)"
_PHRASES = {"better": "beats {}", "worse": "is worse than {}",
            "ahead": "leads {}" + _AHEAD.format("its"),
            "none": "does not differ significantly from {}", "never": "beats {} at no {}"}
_PLURAL = {"better": "beat {}", "worse": "are worse than {}",
           "ahead": "lead {}" + _AHEAD.format("their"),
           "none": "do not differ significantly from {}", "never": "beat {} at no {}"}


def comparison(direction_: str, fixed: str, plural: bool = False, unit: str = "") -> str:
    """"beats min", "is worse than min" or "does not differ significantly from min"
    (``plural``: "beat min", ...)."""
    return (_PLURAL if plural else _PHRASES)[direction_].format(fixed, unit)


def env_words(cfg) -> str:
    """A Four Rooms env config in words: "9x9 Four Rooms", "9x9 Four Rooms, slip 10%",
    "9x9 Four Rooms, non-viable reward"."""
    words = f"{cfg['layout']} Four Rooms"
    if float(cfg.get("slip", 0)):
        words += f", slip {round(100 * float(cfg['slip']))}%"
    if cfg.get("reward", "standard") != "standard":
        words += f", {str(cfg['reward']).replace('nonviable', 'non-viable')} reward"
    return words


def counted(n: int, noun: str) -> str:
    """"1 node", "0 nodes", "2 batches": a count with its noun in the right number."""
    if n == 1:
        return f"{integer(n)} {noun}"
    return f"{integer(n)} {noun}" + ("es" if noun.endswith(("ch", "sh", "s", "x")) else "s")


def join_words(items: Sequence[str]) -> str:
    items = list(items)
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


def summary(subject: str, fixed: str, results: Iterable[tuple[str, str]],
            unit: str = "setting", prep: str = "at", plural: bool = False) -> str:
    """One sentence over settings from (setting label, direction) pairs, e.g. "The learned
    AND beats min at no level; is worse than min at 60% and 90%; does not differ
    significantly from min at 30%."."""
    results = list(results)
    n = len(results)
    kinds = {d for _, d in results}
    if n > 1 and len(kinds) == 1:
        d = kinds.pop()
        where = f"at any {unit}" if d == "none" else f"at every {unit}"
        return f"{subject} {comparison(d, fixed, plural)} {where}."
    parts = []
    if n > 1 and not kinds & {"better", "ahead"}:
        parts.append(comparison("never", fixed, plural, unit))
    for d in ("better", "ahead", "worse", "none"):
        labels = [label for label, dd in results if dd == d]
        if labels:
            parts.append(f"{comparison(d, fixed, plural)} {prep} {join_words(labels)}")
    return f"{subject} " + "; ".join(parts) + "."


class Macros:
    r"""Named values for ``\res{key}``; the paper fails to build on an unknown key."""

    def __init__(self):
        self.values: dict[str, str] = {}

    def __setitem__(self, key: str, value) -> None:
        if key in self.values:
            raise KeyError(f"macro {key!r} defined twice")
        if any(c in key for c in "\\{}%#"):
            raise KeyError(f"macro key {key!r} contains a TeX special character")
        self.values[key] = str(value)

    def __contains__(self, key: str) -> bool:
        return key in self.values

    def __getitem__(self, key: str) -> str:
        return self.values[key]

    def render(self) -> str:
        lines = ["% Written by the paper stage from the pipeline's results; do not edit."]
        lines += [rf"\resdef{{{k}}}{{{v}}}" for k, v in sorted(self.values.items())]
        return "\n".join(lines) + "\n"


def table(columns: Sequence[str], rows: Sequence[Sequence[str]], align: str, caption: str,
          label: str, long: bool = False, size: str = r"\small",
          notes: str | None = None, colsep: str = "4pt", joined: Sequence[bool] = ()) -> str:
    """A booktabs table (``long``: a longtable that breaks across pages). Cells are LaTeX;
    a longtable never breaks after row i where ``joined[i]``."""
    head = " & ".join(columns) + r" \\"
    ends = [r" \\*" if long and i < len(joined) and joined[i] else r" \\"
            for i in range(len(rows))]
    body = "\n".join(" & ".join(r) + end for r, end in zip(rows, ends, strict=True))
    if long:
        return "\n".join([
            r"\keepspace{8}",  # not the caption and header alone at a page's foot
            "{" + size, rf"\setlength{{\tabcolsep}}{{{colsep}}}",
            rf"\begin{{longtable}}{{{align}}}",
            rf"\caption{{{caption}}}\label{{{label}}}\\", r"\toprule", head, r"\midrule",
            r"\endfirsthead", r"\toprule", head, r"\midrule", r"\endhead",
            r"\bottomrule", r"\endlastfoot", body,
            r"\end{longtable}", "}",
            *([rf"{{\footnotesize {notes}\par}}"] if notes else []), ""])
    return "\n".join([
        r"\begin{table}[htbp]", r"\centering", size, rf"\setlength{{\tabcolsep}}{{{colsep}}}",
        rf"\caption{{{caption}}}\label{{{label}}}",
        rf"\begin{{tabular}}{{{align}}}", r"\toprule", head, r"\midrule", body, r"\bottomrule",
        r"\end{tabular}", *([rf"\par\smallskip{{\footnotesize {notes}\par}}"] if notes else []),
        r"\end{table}", ""])


def flatten(tree, prefix: str = "") -> list[tuple[str, object]]:
    """Dotted keys and leaf values of nested dicts, in order (lists stay leaves)."""
    out = []
    for key, value in tree.items():
        name = f"{prefix}.{key}" if prefix else str(key)
        if isinstance(value, dict) and value:
            out += flatten(value, name)
        else:
            out.append((name, value))
    return out


def value_text(value) -> str:
    """A param value as a reader would type it (lists in brackets, None as null)."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(value_text(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {value_text(v)}" for k, v in value.items()) + "}"
    return str(value)

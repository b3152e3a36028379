"""What a reader of the built paper would trip on, found in its text, its LaTeX log and its
generated tables (issue 39): overfull boxes, tables with no rows, TeX printed as text, a
count whose noun disagrees with it ("1 nodes"), values that never came ("nan"), and a
sentence naming another profile as this document's. Each check returns the problems it
found, one line each; none means the paper reads clean. Strings in, strings out: the
caller extracts the PDF's text (pdftotext) and reads the files."""

from __future__ import annotations

import re

NOUNS = ("node", "state", "connection", "run", "seed", "level", "setting", "comparison",
         "character", "genome", "claim", "row", "stage", "episode", "panel", "batch")
"""The nouns the paper counts; "1 states" or "3 state" among them is an agreement error."""

_SINGULAR_WITH_PLURAL = re.compile(
    r"(?<![\d.,])\b1 (" + "|".join(n + ("es" if n.endswith("ch") else "s") for n in NOUNS)
    + r")\b(?! [\d\[-])")
_PLURAL_WITH_SINGULAR = re.compile(
    r"(?<![\d.,])\b(0|[2-9]|[1-9][\d,]+) (" + "|".join(NOUNS) + r")\b(?![-'’]| [\d\[-])")
_TEX = re.compile(r"\\[A-Za-z]{2,}|\\n(?![A-Za-z])|\$\\|\{\\")
_MISSING = re.compile(r"\b(nan|NaN|None|inf)\b")
_NAMED_PROFILE = re.compile(r"(?:This document's profile,|results of the) (\w+)(?: profile)?")


def overfull(log: str) -> list[str]:
    """The LaTeX log's overfull boxes (a table or formula wider than the page)."""
    return [line.strip() for line in log.splitlines() if line.startswith("Overfull")]


def empty_tables(tex: str) -> list[str]:
    """The labels of generated tables (neatcomp.report.table) that have no rows."""
    found = []
    for m in re.finditer(r"\\label\{([^}]*)\}(.*?)\\end\{(tabular|longtable)\}", tex, re.S):
        label, body, kind = m.groups()
        rows = body.split(r"\endlastfoot", 1)[1] if kind == "longtable" else \
            body.split(r"\midrule", 1)[-1].rsplit(r"\bottomrule", 1)[0]
        if not rows.strip():
            found.append(label)
    return found


def text_problems(text: str, profile: str | None) -> list[str]:
    """Problems in the PDF's text (its words, whitespace collapsed): TeX printed literally,
    counts that disagree with their noun, missing values, another profile named as this
    document's (``profile``; None: not checked)."""
    text = text.replace("\u2019", "'")
    problems = [f"TeX printed as text: {_context(text, m)}" for m in _TEX.finditer(text)]
    problems += [f"a count disagrees with its noun: {_context(text, m)}"
                 for pattern in (_SINGULAR_WITH_PLURAL, _PLURAL_WITH_SINGULAR)
                 for m in pattern.finditer(text)]
    problems += [f"a value is missing: {_context(text, m)}" for m in _MISSING.finditer(text)]
    problems += [f"names the {m.group(1)} profile as this document's: {_context(text, m)}"
                 for m in _NAMED_PROFILE.finditer(text)
                 if profile is not None and m.group(1) != profile]
    return problems


def _context(text: str, m: re.Match, width: int = 40) -> str:
    return "..." + text[max(0, m.start() - width):m.end() + width] + "..."

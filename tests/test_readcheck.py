"""The reader's checks of the built paper (neatcomp.readcheck) find what they name and pass
clean text."""

from neatcomp.readcheck import empty_tables, overfull, text_problems
from neatcomp.report import table

CLEAN = ("At 60% of the thesis' N, the greedy policy never ends its episode from 1 state and "
         "min's from 12. The genome has 1 node and 2 enabled connections; 10 runs, 3 seeds. "
         "We choose α on [-20, 20] \\ {0}. neat episodes 15 seed 0 points 30 seed 0. "
         "Built by the pipeline from the results of the paper profile. This document's "
         "profile, paper, uses the thesis' sizes.")


def test_clean_text_has_no_problems():
    assert text_problems(CLEAN, "paper") == []


def test_each_kind_of_problem_is_found_and_named():
    cases = {"the genome has 1 nodes besides": "disagrees",
             "computed in 1 batches on": "disagrees",
             "from 3 state and": "disagrees",
             "a mean of \\ensuremath{0.5} here": "TeX printed",
             "the line\\n and the next": "TeX printed",
             "a p of nan at": "missing",
             "Built by the pipeline from the results of the default profile.": "default profile"}
    for text, needle in cases.items():
        problems = text_problems(text, "paper")
        assert len(problems) == 1 and needle in problems[0], (text, problems)


def test_overfull_boxes_and_empty_tables_are_found():
    log = "x\nOverfull \\hbox (2.4pt too wide) in paragraph at lines 3--4\nUnderfull \\vbox\n"
    assert overfull(log) == ["Overfull \\hbox (2.4pt too wide) in paragraph at lines 3--4"]
    assert overfull("Underfull \\hbox\n") == []
    for long in (False, True):
        full = table(["a", "b"], [["1", "2"]], "ll", "A table.", "tab:full", long=long)
        empty = table(["a", "b"], [], "ll", "No rows.", "tab:empty", long=long)
        assert empty_tables(full + empty) == ["tab:empty"]

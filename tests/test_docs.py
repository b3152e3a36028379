"""The numbers docs/choices.md quotes from the default profile's results agree with those
results, as stored (store/default; read from the store's objects, nothing restored): the N
of each learner and definition in the protocol study's table, and the measured N of each
grid; and the composition counts it quotes are those of neatcomp.tasks (issue 39)."""

import json
import re
from pathlib import Path

from stages.store import stored_output

REPO = Path(__file__).resolve().parents[1]
CHOICES = (REPO / "docs" / "choices.md").read_text()


def _stored_json(path: str) -> dict:
    data = stored_output(REPO, "default", path)
    assert data is not None, f"store/default holds no {path}"
    return json.loads(data)


def _number(text: str) -> int:
    return int(text.replace(",", ""))


def test_the_protocol_studys_table_quotes_the_stored_ns():
    rows = re.findall(r"^\s*\| (today|reference) / (policy|composition|values) \| ([^|]+) \|",
                      CHOICES, flags=re.M)
    assert len(rows) == 6, rows
    for learner, definition, quoted in rows:
        n = _stored_json(f"results/protocol/{learner}-{definition}/summary.json")["n"]
        assert (quoted.strip() == "not reached") == (n < 0), (learner, definition, quoted, n)
        if n >= 0:
            assert _number(quoted) == n, (learner, definition, quoted, n)


def test_the_measured_ns_of_the_grids_are_the_stored_ones():
    line = re.search(r"Measured N with the default .*?: fr9 ([\d,]+); fr13 ([\d,]+)",
                     CHOICES, flags=re.S)
    assert line, "docs/choices.md: the line of measured Ns moved"
    for env, quoted in zip(("fr9", "fr13"), line.groups(), strict=True):
        assert _number(quoted) == _stored_json(f"results/convergence/{env}.json")["n"], env
    plateau = re.search(r"`reference` reaches them at ([\d,]+)\s+\(policy\), ([\d,]+) "
                        r"\(composition\)", CHOICES)
    assert plateau, "docs/choices.md: the sentence of the reference learner's Ns moved"
    assert _number(plateau.group(1)) == \
        _stored_json("results/convergence/fr9_plateau.json")["n"]
    assert _number(plateau.group(2)) == _stored_json("results/convergence/fr9.json")["n"]


def test_the_composition_counts_quoted_are_the_tasks_modules():
    from neatcomp.envs.fourrooms import GOAL_CELLS
    from neatcomp.tasks import compositions, pairwise_base_desired

    quoted = re.findall(r"\((9x9|13x13): ([\d,]+) AND and ([\d,]+) OR compositions\)", CHOICES)
    assert quoted, "docs/choices.md: the composition counts moved"
    for layout, n_and, n_or in quoted:
        base = pairwise_base_desired(len(GOAL_CELLS[layout]))
        assert _number(n_and) == len(compositions("and", base)), layout
        assert _number(n_or) == len(compositions("or", base)), layout

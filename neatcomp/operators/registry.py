"""Operators by name: ``fixed``, ``boltzmann:ALPHA``, ``logsumexp:ALPHA``,
``mellowmax:ALPHA``, or a NEAT run folder."""

from __future__ import annotations

from pathlib import Path

from neatcomp.operators.approx import APPROXIMATIONS, approximation
from neatcomp.operators.fixed import fixed_operator
from neatcomp.operators.genome import compile_genome
from neatcomp.runfolder import load_run_genomes

OPERATOR_FORMS = "fixed, boltzmann:ALPHA, logsumexp:ALPHA, mellowmax:ALPHA or a NEAT run folder"


def learned_candidates(run_dir, summary: dict | None = None) -> list[tuple[str, object]]:
    """The stored genomes of a NEAT run folder, compiled: [(name, operator)]."""
    config, genomes = load_run_genomes(run_dir, summary)
    return [(name, compile_genome(g, config)) for name, g in genomes]


def parse_operator(spec: str, kind: str):
    """An operator callable from its textual form (see :data:`OPERATOR_FORMS`).

    A NEAT run folder yields the genome recorded in its ``selection.json`` (validation
    choice, written by the testing phase) or, failing that, its highest-fitness genome.
    """
    if spec == "fixed":
        return fixed_operator(kind)
    name, sep, arg = spec.partition(":")
    if sep and name in APPROXIMATIONS:
        if kind == "not":
            raise ValueError(f"--operator: approximations replace max/min only (and, or), "
                             f"not {kind}")
        try:
            alpha = float(arg)
        except ValueError as err:
            raise ValueError(f"--operator: {spec!r}: ALPHA must be a number") from err
        return approximation(name, alpha)
    path = Path(spec)
    if path.is_dir():
        import json

        candidates = dict(learned_candidates(path))
        sel = path / "selection.json"
        chosen = json.loads(sel.read_text())["selected"] if sel.exists() else "best_00"
        return candidates[chosen]
    raise ValueError(f"--operator: unknown operator {spec!r}; allowed: {OPERATOR_FORMS}")

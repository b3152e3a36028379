"""Operators by name: ``fixed``, ``boltzmann:ALPHA``, ``logsumexp:ALPHA``,
``mellowmax:ALPHA``, or a NEAT run folder."""

from __future__ import annotations

from pathlib import Path

from neatcomp.operators.approx import APPROXIMATIONS, approximation
from neatcomp.operators.fixed import fixed_operator
from neatcomp.operators.genome import compile_genome
from neatcomp.runfolder import RunFolderError, load_run_genomes, run_selection, run_summary

OPERATOR_FORMS = "fixed, boltzmann:ALPHA, logsumexp:ALPHA, mellowmax:ALPHA or a NEAT run folder"


def learned_candidates(run_dir, summary: dict | None = None) -> list[tuple[str, object]]:
    """The stored genomes of a NEAT run folder, compiled: [(name, operator)]."""
    config, genomes = load_run_genomes(run_dir, summary)
    return [(name, compile_genome(g, config)) for name, g in genomes]


def selected_operator(run_dir, kind: str):
    """(name, operator) of the genome a run folder's validation chose (its selection.json,
    written by the testing phase), refused unless the run learned a ``kind`` operator."""
    summary = run_summary(run_dir)
    learned_for = summary.get("composition")
    if learned_for != kind:
        raise RunFolderError(f"{run_dir}: holds an operator learned for {learned_for!r} "
                             f"(its summary.json), not for {kind!r}")
    candidates = dict(learned_candidates(run_dir, summary))
    chosen = run_selection(run_dir, list(candidates))["selected"]
    return chosen, candidates[chosen]


def parse_operator(spec: str, kind: str):
    """An operator callable from its textual form (see :data:`OPERATOR_FORMS`); a NEAT run
    folder yields its validation choice (:func:`selected_operator`)."""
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
        return selected_operator(path, kind)[1]
    raise ValueError(f"--operator: unknown operator {spec!r}; allowed: {OPERATOR_FORMS}")

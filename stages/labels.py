"""How the figures name experiments and WVF levels in their titles and legends.

Apart from the drawing (no plotting here), so that stages.dvcgen can declare exactly the
params these names read (:func:`label_params`): it calls them on a recording view of the
params, as the figure stages will, and cannot drift from them.
"""

from __future__ import annotations

from neatcomp.config import Params
from stages.common import RecordingMapping
from stages.pipeline import TABLES, figure_of

N_OWNER = {"composition": "our", "policy": "the thesis'", "values": "the value-tolerance"}
"""Whose N a level counts from, by what N counts (F5's panels: "60% of the thesis' N")."""


def level_name(params, experiment: str, setting) -> str:
    """A setting as a reader names it: "60% of the thesis' N" (an optimality level, by whose
    N it counts from), else the setting itself."""
    exp = params.experiments[experiment]
    if exp.axis != "optimality":
        return str(setting)
    return f"{round(100 * float(setting))}% of {N_OWNER[params.grid_convergence(exp.env)[0]]} N"


def experiment_words(params, name: str) -> str:
    """How F16's legend names an experiment: the figure that draws it, and what sets it apart
    from the others of that figure ("F4 (thesis' N)", "F15 (NEAT 300x150)")."""
    fid = figure_of(name) if name in {t.name for t, _ in TABLES} else name
    if name not in params.experiments:
        return fid
    exp = params.experiments[name]
    parts = []
    if exp.axis == "sampling":
        generations, population, _ = params.sizes_for(name)
        parts.append(f"NEAT {generations}x{population}")
    elif params.sampling_for(name) == "exact" != params.neat_sampling:
        parts.append("exact sampling")
    if exp.env != "boxman" and params.grid_convergence(exp.env)[0] == "policy":
        parts.append("thesis' N")
    return fid + (f" ({', '.join(parts)})" if parts else "")


def label_params(raw: dict, figure: str) -> list[str]:
    """The params keys that figure ``figure``'s names of experiments and levels read (F5's
    panels, F12's title, F16's legend; none for the others)."""
    read: set = set()
    params = Params(RecordingMapping(raw, read))
    if figure == "F5":
        for name in params.policies.experiments:
            level_name(params, name, params.policies.setting)
    elif figure == "F12":
        source = params.transfer.source
        level_name(params, source.experiment, source.setting)
    elif figure == "F16":
        for name in params.experiments:
            experiment_words(params, name)
    return sorted(read)

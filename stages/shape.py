"""The shape of the pipeline: what dvc.yaml is generated from, beyond what its templating
expands. A profile or ``-S`` override may change settings, runs, sizes and values, but not
the shape; every stage checks the params against the shape recorded in dvc.yaml's header.
"""

from __future__ import annotations

import json

from neatcomp.config import learned_envs

SHAPE_TAG = "# shape: "


def shape(params: dict) -> dict:
    """What dvc.yaml is generated from: the experiments with their axis, env, own NEAT
    sizes (and sampling) and approximations; the learned WVF grids and which define N their
    own way; the NEAT keys; F5's experiments."""
    return {
        "experiments": {name: {"axis": e["axis"], "env": e["env"], "own_neat": "neat" in e,
                               "own_sampling": "sampling" in e.get("neat", {}),
                               "approximations": e["approximations"]}
                        for name, e in params["experiments"].items()},
        "learned": sorted(learned_envs(params)),
        # the grids whose N has a definition of its own (which key convergence@ENV reads)
        "own_convergence": sorted(e for e in learned_envs(params)
                                  if "convergence" in params["wvf"][e]),
        "neat": sorted(params["neat"]),
        "policies": list(params["policies"]["experiments"]),
    }


def recorded_shape(text: str) -> dict | None:
    for line in text.splitlines():
        if line.startswith(SHAPE_TAG):
            return json.loads(line[len(SHAPE_TAG):])
    return None



def shape_changes(params: dict, dvc_yaml_text: str) -> list[str]:
    """The parts of the shape in which ``params`` differ from what dvc.yaml was written for
    (empty when they agree or dvc.yaml records none)."""
    recorded = recorded_shape(dvc_yaml_text)
    if recorded is None:
        return []
    now = json.loads(json.dumps(shape(params)))
    changed = []
    for part in sorted(set(now) | set(recorded)):
        a, b = now.get(part), recorded.get(part)
        if isinstance(a, dict) and isinstance(b, dict):
            changed += [f"{part}.{k}" for k in sorted(set(a) | set(b)) if a.get(k) != b.get(k)]
        elif a != b:
            changed.append(part)
    return changed

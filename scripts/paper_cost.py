"""The paper profile's NEAT cost in CPU-hours, from whole runs measured by the benchmarks.

``python -m benchmarks --only runs`` measures complete runs at the paper profile's sizes and
NEAT params on one core: 9x9 AND (3000 x 300 x 25), 13x13 AND (the same) and Boxman AND
(800 x 80 x 15). This script counts the paper profile's NEAT runs per experiment and prices
each with the measured run of its environment. Where an experiment's runs differ from the
measured one (OR, NOT, slip or the non-viable reward instead of AND; the fitness curve's and
the fine-tuning's smaller sizes), the price is the measured run's, scaled by generations x
population x episodes for a size change; the table says which.

    python scripts/paper_cost.py [benchmarks/results.json]
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from neatcomp.config import Params  # noqa: E402
from stages.compose import compose  # noqa: E402


def measured(results: dict) -> dict[str, dict]:
    """Per environment: one measured run's seconds (evaluation plus neat-python) and sizes."""
    out = {}
    for run in results["whole_runs"]:
        out[run["env"]] = {"seconds": run["eval_s"] + run["neat_s"],
                           "sizes": (run["generations"], run["population"], run["episodes"])}
    return out


def priced_by(raw: dict, env: str, cost: dict) -> str | None:
    """The measured run's environment a run in ``env`` is priced by: its own, else one of
    the same grid and reward (the thesis protocol's fr9_plateau is fr9's Four Rooms); None
    where there is none."""
    if env in cost:
        return env
    config = raw["envs"].get(env)
    return next((k for k in cost if k in raw["envs"] and raw["envs"][k] == config), None)


def runs_of(params: Params, raw: dict):
    """(label, environment, count, (generations, population, episodes), composition note)."""
    for name, exp in raw["experiments"].items():
        count = len(exp["settings"]) * len(exp["runs"]) * len(exp["compositions"])
        note = "+".join(exp["compositions"])
        if name in ("slip", "nonviable"):
            note += f" ({name})"
        yield name, exp["env"], count, params.sizes_for(name), note
    fc = raw["fitness_curve"]
    yield "fitness_curve", fc["env"], 1, (fc["generations"], fc["population"], fc["episodes"]), \
        "exact WVFs"
    tr = raw["transfer"]
    for key in ("boxman_neat", "finetune_neat"):
        n = tr[key]
        yield f"transfer {key}", "boxman", len(tr["runs"]), \
            (n["generations"], n["population"], n["episodes"]), "and"


def main(argv=None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    path = Path(argv[0]) if argv else Path(__file__).resolve().parents[1] / "benchmarks" / \
        "results.json"
    results = json.loads(path.read_text())
    if "whole_runs" not in results:
        raise SystemExit(f"{path}: no whole_runs; run `python -m benchmarks --only runs`")
    cost = measured(results)
    raw = compose(["profile=paper"])
    params = Params(raw)
    total = 0.0
    print("| experiment | runs | sizes | priced from | CPU-hours |")
    print("|---|---|---|---|---|")
    for label, env, count, sizes, note in runs_of(params, raw):
        env_key = priced_by(raw, env, cost)
        if env_key is None:
            raise SystemExit(f"{path}: no measured run for {env} or its grid")
        base = cost[env_key]
        g, p, e = sizes
        bg, bp, be = base["sizes"]
        scale = (g * p * e) / (bg * bp * be)
        hours = count * base["seconds"] * scale / 3600
        total += hours
        how = f"measured {env_key} AND run" + ("" if scale == 1 else f", scaled x{scale:.3g}")
        if note != "and":
            how += f"; runs are {note}"
        print(f"| {label} | {count} | {g} x {p} x {e} | {how} | {hours:.1f} |")
    print(f"| **total** | | | | **{total:.1f}** |")
    print(f"\nmachine of the measured runs: {results.get('machine_runs', results.get('machine'))}")


if __name__ == "__main__":
    main()

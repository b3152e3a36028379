"""Numbers for the Boxman WVF report: per level and seed, the measured quality of each
network's greedy policy and the fixed operators' test returns against the exact optimum.

Run from the repository root after `dvc repro tabulate_boxman`:
    python scripts/measure_boxman.py [--episodes 10000]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from neatcomp.evaluate import run_testing_phase
from neatcomp.operators import fixed_operator
from neatcomp.wvf.store import load_with_model


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--episodes", type=int, default=10_000)
    parser.add_argument("--root", default="results/wvf/boxman")
    a = parser.parse_args()
    out = {}
    for level_dir in sorted(Path(a.root).glob("p*")):
        for path in sorted(level_dir.glob("s*.npz")):
            wvf, model = load_with_model(path)
            q = wvf.meta["quality"]["quality"]
            row = {"quality_base": q[:5], "quality_bounds": q[5:],
                   "mean_base_quality": float(np.mean(q[:5])), "steps": wvf.meta["steps"]}
            for comp in ("and", "or", "not"):
                rows = run_testing_phase(model, wvf.q, wvf.compositions(comp), wvf.bounds,
                                         {"fixed": fixed_operator(comp)}, seed=1,
                                         n_episodes=a.episodes)
                get = {(r["operator"], r["metric"]): r["value"] for r in rows}
                row[comp] = {"fixed": get[("fixed", "mean_return")],
                             "optimal": get[("optimal", "mean_return")],
                             "success": get[("fixed", "success_rate")]}
            out[f"{level_dir.name}/{path.stem}"] = row
            print(path, json.dumps(row))
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()

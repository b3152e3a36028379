"""Extrapolate the paper profile's NEAT cost from a finished default-profile run.

For every NEAT run folder under results/operators and results/fitness_curve, the measured
evaluation and neat-python seconds per generation are scaled to the paper profile's
population and generations (per-generation cost taken as proportional to the population).
Prints a table per experiment. Run from the repository root after `dvc repro`.
"""

import json
import sys
from collections import defaultdict
from pathlib import Path

import yaml

sys.path.insert(0, ".")
from stages.compose import compose  # noqa: E402

paper = compose(["profile=paper"])
root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(".")
groups = defaultdict(lambda: [0, 0.0, 0.0])
for summary in sorted(root.glob("results/operators/*/*/*/run*/summary.json")) + \
        sorted(root.glob("results/fitness_curve/summary.json")):
    s = {**json.loads(summary.read_text()),
         **json.loads(summary.with_name("timing.json").read_text())}
    neat = s["neat"]
    exp = summary.parts[-5] if "operators" in summary.parts else "fitness_curve"
    if exp == "fitness_curve":
        pop, gens = paper["fitness_curve"]["population"], paper["fitness_curve"]["generations"]
    else:
        pop, gens = paper["neat"]["population"], paper["neat"]["generations"]
    scale = pop / neat["population"]
    per_gen = (s["eval_seconds_per_generation"] + s["neat_seconds_per_generation"]) * scale
    g = groups[exp]
    g[0] += 1
    g[1] += s["wall_seconds"]
    g[2] += per_gen * gens
total = sum(v[2] for v in groups.values())
print(f"{'experiment':18s} {'runs':>5s} {'default s':>10s} {'paper s (extrapolated)':>24s}")
for k, (n, wall, proj) in sorted(groups.items()):
    print(f"{k:18s} {n:5d} {wall:10.0f} {proj:16.0f} ({proj / 3600:6.1f} h)")
print(f"total paper NEAT: {total:.0f} s = {total / 3600:.1f} h on one core "
      f"({total / 7200:.1f} h with both cores busy)")
print("profile sizes:", yaml.safe_dump({"neat": paper["neat"],
                                        "fitness_curve": paper["fitness_curve"]}))

"""The best parallel/serial wall-time ratio a profile can reach on this machine, from a serial
run's measured stage costs and the measured two-at-a-time ratio of one-core work (``python -m
benchmarks --only pair``).

A serial ``dvc repro`` spends its wall time in three parts: NEAT stages (operator, transfer
and fitness-curve stages, whose fitness already runs in ``execution.n_jobs`` processes), the
other stages (one core each: WVFs, tests, statistics, figures) and DVC's own work between
stages (the serial wall less the stages' recorded wall). Two stages at a time on two cores
can at best run a NEAT stage in half its CPU seconds (one core each, fitness in the stage's
own process, which the pair benchmark measured to cost no more CPU than two worker
processes), one-core work in ``ratio_one_core`` of its wall, and DVC's own work in half. So,
with perfect packing (a partner always ready),

    floor = (NEAT CPU / 2 + other x ratio_one_core + DVC x 0.5) / serial wall

and, with the DVC cost per stage that a parallel run measured instead (each stage its own
``dvc repro`` process, the workers sharing the repository's lock),

    floor_measured_dvc = (NEAT CPU / 2 + other x ratio_one_core + DVC_parallel / 2)
                         / serial wall.

    python scripts/parallel_bound.py SERIAL_WORKSPACE SERIAL_WALL_S
        [--pair benchmarks/results.json] [--parallel-dvc-s S]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from scripts.parallel_projection import timing_records  # noqa: E402
from stages.store import NEAT_KINDS  # noqa: E402


def split(workspace: Path) -> dict[str, float]:
    """A run's recorded stage seconds: NEAT stages' wall and CPU, the others' wall."""
    parts = {"neat": 0.0, "neat_cpu": 0.0, "other": 0.0}
    for stage, record in timing_records(workspace).items():
        if stage.startswith(NEAT_KINDS):
            parts["neat"] += float(record["seconds"])
            parts["neat_cpu"] += float(record["cpu_seconds"])
        else:
            parts["other"] += float(record["seconds"])
    return parts


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="scripts/parallel_bound.py")
    parser.add_argument("workspace", type=Path, help="a workspace a serial `dvc repro` ran")
    parser.add_argument("wall", type=float, help="that run's wall seconds")
    parser.add_argument("--pair", type=Path, default=ROOT / "benchmarks" / "results.json")
    parser.add_argument("--parallel-dvc-s", type=float, default=None,
                        help="DVC's own seconds summed over the stages of a parallel run")
    args = parser.parse_args(argv)
    pair = json.loads(args.pair.read_text())["pair"]
    parts = split(args.workspace)
    dvc = args.wall - parts["neat"] - parts["other"]
    best = {"neat": parts["neat_cpu"] / 2, "other": parts["other"] * pair["ratio_one_core"],
            "dvc": dvc * 0.5}
    print(f"serial run: {args.wall:.0f} s = NEAT stages {parts['neat']:.0f} s (CPU "
          f"{parts['neat_cpu']:.0f} s) + other stages {parts['other']:.0f} s + DVC {dvc:.0f} s")
    print(f"measured two-at-a-time ratio of one-core work ({pair['cores']} cores): "
          f"{pair['ratio_one_core']:.2f}")
    print(f"best parallel: NEAT {best['neat']:.0f} s + other {best['other']:.0f} s + DVC "
          f"{best['dvc']:.0f} s = {sum(best.values()):.0f} s; floor "
          f"{sum(best.values()) / args.wall:.2f}")
    if args.parallel_dvc_s is not None:
        total = best["neat"] + best["other"] + args.parallel_dvc_s / 2
        print(f"with the parallel run's DVC cost ({args.parallel_dvc_s:.0f} s over two "
              f"workers): {total:.0f} s; floor {total / args.wall:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

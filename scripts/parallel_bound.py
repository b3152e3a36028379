"""The best parallel/serial wall-time ratio a profile can reach on this machine, from a serial
run's measured stage costs and the measured two-at-a-time ratios of ``python -m benchmarks
--only pair``.

A serial ``dvc repro`` spends its wall time in three parts: NEAT stages (operator, transfer
and fitness-curve stages, whose fitness already runs in ``execution.n_jobs`` processes), the
other stages (one core each: WVFs, tests, statistics, figures) and DVC's own work between
stages (the serial wall less the stages' recorded wall). Running two stages at a time can at
best shrink each part by the ratio measured for its kind of work, pair / (2 x alone), and
DVC's own work by half. So, with perfect packing (a partner always ready) and no DVC cost
beyond the serial run's,

    bound = (NEAT x ratio_neat + other x ratio_one_core + DVC x 0.5) / serial wall

and, with the DVC cost per stage that the parallel run measured instead (each stage its own
``dvc repro`` process, two of them sharing the repository's lock),

    bound_measured_dvc = (NEAT x ratio_neat + other x ratio_one_core + DVC_parallel / 2)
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

from stages.store import NEAT_KINDS  # noqa: E402


def split(workspace: Path) -> dict[str, float]:
    """A run's recorded stage wall seconds: NEAT stages and the others."""
    parts = {"neat": 0.0, "other": 0.0}
    for path in (workspace / "results" / "timings").glob("*.json"):
        record = json.loads(path.read_text())
        parts["neat" if record["stage"].startswith(NEAT_KINDS) else "other"] += \
            float(record["seconds"])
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
    best = {"neat": parts["neat"] * pair["ratio_neat"],
            "other": parts["other"] * pair["ratio_one_core"], "dvc": dvc * 0.5}
    print(f"serial run: {args.wall:.0f} s = NEAT stages {parts['neat']:.0f} s + other stages "
          f"{parts['other']:.0f} s + DVC {dvc:.0f} s")
    print(f"measured two-at-a-time ratios ({pair['cores']} cores): NEAT "
          f"{pair['ratio_neat']:.2f}, one-core work {pair['ratio_one_core']:.2f}")
    print(f"best parallel: NEAT {best['neat']:.0f} s + other {best['other']:.0f} s + DVC "
          f"{best['dvc']:.0f} s = {sum(best.values()):.0f} s; bound "
          f"{sum(best.values()) / args.wall:.2f}")
    if args.parallel_dvc_s is not None:
        total = best["neat"] + best["other"] + args.parallel_dvc_s / 2
        print(f"with the parallel run's DVC cost ({args.parallel_dvc_s:.0f} s over two "
              f"workers): {total:.0f} s; bound {total / args.wall:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Does pruning dead nodes find operators that test as well as stock neat-python?

For each WVF set given (one NEAT run per set, the set's seed as the run's seed, as the
pipeline does), learn an AND operator twice with the same seed, without and with
``prune_dead_nodes``, at GENERATIONS x POPULATION, select it on the validation episodes,
and test both on the same test episodes (the testing phase of spec S6). Prints a Markdown
table and writes the numbers as JSON.

    python scripts/pruning_study.py --out docs/pruning_study.json \\
        results/wvf/fr9/p0.6/s{0,1,2}.npz results/wvf/fr13/p0.5/s{0,1,2}.npz
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

from neatcomp.evaluate import testing_results  # noqa: E402
from neatcomp.evolve import learn_operator  # noqa: E402
from neatcomp.hyper import NEATParams  # noqa: E402
from neatcomp.operators.genome import compile_genome  # noqa: E402
from neatcomp.operators.registry import parse_operator  # noqa: E402
from neatcomp.runfolder import load_neat_config, load_pickle  # noqa: E402
from neatcomp.wvf.store import load_with_model  # noqa: E402


def _selected_nodes(folder: Path) -> int:
    chosen = json.loads((folder / "selection.json").read_text())["selected"]
    genome = load_pickle(folder / "genomes" / f"{chosen}.pkl", "genome")
    return compile_genome(genome, load_neat_config(folder / "config.ini")).n_nodes


def study(paths, generations: int, population: int, episodes: int, tests: int) -> list[dict]:
    rows = []
    for path in paths:
        wvf, model = load_with_model(path)
        seed = int(wvf.meta.get("seed", 0))
        comps = wvf.compositions("and")
        for prune in (False, True):
            params = NEATParams(population=population, generations=generations,
                                prune_dead_nodes=prune)
            with tempfile.TemporaryDirectory() as tmp:
                out = Path(tmp) / "run"
                t = time.perf_counter()
                summary = learn_operator(wvf, model, "and", params, seed, out, episodes=episodes)
                wall = time.perf_counter() - t
                results, _ = testing_results(model, wvf.q, comps, wvf.bounds,
                                             {"learned": parse_operator(str(out), "and")}, seed,
                                             tests)
                res = results["learned"]
                rows.append({"wvf": str(path), "seed": seed, "prune_dead_nodes": prune,
                             "test_mean_return": float(res.returns.mean()),
                             "test_success_rate": float(res.success.mean()),
                             "selected_nodes": _selected_nodes(out),
                             "wall_s": wall, "eval_s": summary["eval_seconds"],
                             "neat_s": summary["neat_seconds"]})
            print(json.dumps(rows[-1]), flush=True)
    return rows


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(prog="python scripts/pruning_study.py")
    parser.add_argument("wvfs", nargs="+", type=Path)
    parser.add_argument("--generations", type=int, default=300)
    parser.add_argument("--population", type=int, default=150)
    parser.add_argument("--episodes", type=int, default=25)
    parser.add_argument("--tests", type=int, default=10_000)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    rows = study(args.wvfs, args.generations, args.population, args.episodes, args.tests)
    args.out.write_text(json.dumps({"generations": args.generations,
                                    "population": args.population, "episodes": args.episodes,
                                    "test_episodes": args.tests, "machine": platform.platform(),
                                    "runs": rows}, indent=1) + "\n")
    print("\n| WVF set | seed | test return, stock | pruned | nodes, stock | pruned "
          "| neat-python s, stock | pruned |")
    print("|---|---|---|---|---|---|---|---|")
    for stock, pruned in zip(rows[::2], rows[1::2], strict=True):
        print(f"| {Path(stock['wvf']).parent.parent.name}/{Path(stock['wvf']).parent.name} "
              f"| {stock['seed']} | {stock['test_mean_return']:.3f} "
              f"| {pruned['test_mean_return']:.3f} | {stock['selected_nodes']} "
              f"| {pruned['selected_nodes']} | {stock['neat_s']:.1f} | {pruned['neat_s']:.1f} |")
    diff = np.array([p["test_mean_return"] - s["test_mean_return"]
                     for s, p in zip(rows[::2], rows[1::2], strict=True)])
    print(f"\npruned minus stock, test return: mean {diff.mean():+.3f}, "
          f"min {diff.min():+.3f}, max {diff.max():+.3f}")


if __name__ == "__main__":
    main()

"""The paper profile's wall time under ``neatcomp repro`` on W cores, projected from measured
stage costs and the measured parallel efficiency.

Inputs, all measured: a default-profile run by ``neatcomp repro`` (its workspace: the stages'
timing records under results/timings and the command's log, whose "ran in T s" lines are
each stage's whole ``dvc repro``, DVC's own work included), its wall time, and the whole
paper-size NEAT runs of ``python -m benchmarks --only runs`` (as scripts/paper_cost.py prices
them). The paper profile's stage graph comes from DVC itself, on the composed paper params.

A stage's cost: a NEAT run (operator, transfer and fitness-curve stages) is priced like
paper_cost.py does; any other stage costs what the same stage cost in the default run (by
name, else the mean of its kind), plus DVC's measured per-stage overhead. The schedule is
Dask's in effect: stages start in dependency order as workers free up, one stage per worker
and core. The efficiency is the default run's measured wall over the same simulation of the
default profile on its own costs; the projection is the simulation times that efficiency.

    python scripts/parallel_projection.py DEFAULT_WORKSPACE PARALLEL_LOG WALL_S [CORES...]
"""

from __future__ import annotations

import heapq
import json
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from statistics import mean

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from neatcomp.config import Params  # noqa: E402
from scripts.paper_cost import measured, priced_by, runs_of  # noqa: E402
from stages.compose import compose  # noqa: E402
from stages.store import NEAT_KINDS, kind  # noqa: E402


def stage_graph(params: dict) -> tuple[list[str], dict[str, list[str]]]:
    """The stages of the pipeline under ``params`` in dependency order, with the stages each
    needs, from DVC's graph of the repository's dvc.yaml files."""
    import networkx as nx
    import yaml
    from dvc.repo import Repo

    with tempfile.TemporaryDirectory() as tmp:
        for dvc_yaml in [ROOT / "dvc.yaml", *ROOT.glob("pipelines/*/dvc.yaml")]:
            dst = Path(tmp) / dvc_yaml.relative_to(ROOT)
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(dvc_yaml, dst)
        (Path(tmp) / "params.yaml").write_text(yaml.safe_dump(params))
        subprocess.run([sys.executable, "-m", "dvc", "init", "--no-scm", "-q"], cwd=tmp,
                       check=True)
        with Repo(tmp) as repo:
            graph = repo.index.graph  # a -> b: a needs b
            order = list(reversed(list(nx.topological_sort(graph))))
            return ([s.name for s in order],
                    {s.name: [d.name for d in graph.successors(s)] for s in order})


def timing_records(workspace: Path) -> dict[str, dict]:
    """Each stage's timing record in ``workspace`` (its seconds, CPU seconds, ...)."""
    from stages.paths import timings_dir

    records = (json.loads(p.read_text())
               for p in sorted((workspace / timings_dir()).glob("*.json")))
    return {rec["stage"]: rec for rec in records}


def recorded_seconds(workspace: Path) -> dict[str, float]:
    """Each stage's seconds as its timing record in ``workspace`` holds them."""
    return {stage: float(rec["seconds"]) for stage, rec in timing_records(workspace).items()}


def measured_stage_costs(workspace: Path, log: Path) -> tuple[dict[str, float], float]:
    """Each stage's seconds in the default run, and DVC's mean overhead per stage (the
    log's "ran in" minus the stage's own timing record)."""
    own = recorded_seconds(workspace)
    whole = {m[1]: float(m[2]) for m in re.finditer(r"\] (\S+): ran in ([\d.]+) s",
                                                    log.read_text())}
    overhead = mean(whole[s] - own[s] for s in own if s in whole)
    for s, t in whole.items():  # the paper stage is not timed by itself
        own.setdefault(s, t - overhead)
    return own, overhead


def neat_run_seconds(params: dict) -> dict[str, float]:
    """Seconds of one NEAT run per experiment label of paper_cost.runs_of."""
    cost = measured(json.loads((ROOT / "benchmarks" / "results.json").read_text()))
    out = {}
    for label, env, _, (g, p, e), _ in runs_of(Params(params), params):
        base = cost[priced_by(params, env, cost)]
        bg, bp, be = base["sizes"]
        out[label] = base["seconds"] * (g * p * e) / (bg * bp * be)
    return out


def price(stage: str, default_costs: dict[str, float], neat: dict[str, float] | None) -> float:
    """A stage's seconds: its NEAT run's (``neat`` given) or its default-run cost."""
    if neat is not None and kind(stage).startswith(NEAT_KINDS):
        k = kind(stage)
        if k == "fitness_curve":
            return neat["fitness_curve"]
        if k.startswith("transfer_operator_"):
            return neat[f"transfer {k.removeprefix('transfer_operator_')}_neat"]
        return neat[k.removeprefix("operator_")]
    if stage in default_costs:
        return default_costs[stage]
    same = [t for s, t in default_costs.items() if kind(s) == kind(stage)]
    return mean(same) if same else 0.0


def simulate(order: list[str], needs: dict[str, list[str]], cost: dict[str, float],
             workers: int) -> float:
    """Wall time of running ``order`` on ``workers`` single-stage workers: each free worker
    takes the first stage (in dependency order) whose needs have finished."""
    done_at: dict[str, float] = {}
    free = [0.0] * workers
    pending = list(order)
    clock = 0.0
    running: list[tuple[float, str]] = []
    while pending or running:
        ready = [s for s in pending if all(d in done_at for d in needs[s])]
        while ready and free:
            s = ready.pop(0)
            pending.remove(s)
            free.pop()
            heapq.heappush(running, (clock + cost[s], s))
        end, s = heapq.heappop(running)
        clock = end
        done_at[s] = end
        free.append(end)
    return clock


def main(argv=None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    workspace, log, wall = Path(argv[0]), Path(argv[1]), float(argv[2])
    cores = [int(c) for c in argv[3:]] or [2, 16, 64]
    default_costs, overhead = measured_stage_costs(workspace, log)
    d_order, d_needs = stage_graph(compose([]))
    d_cost = {s: price(s, default_costs, None) + overhead for s in d_order}
    simulated = simulate(d_order, d_needs, d_cost, 2)
    efficiency = wall / simulated
    print(f"default profile: {len(d_order)} stages, DVC overhead {overhead:.2f} s per stage; "
          f"simulated on 2 workers {simulated / 60:.1f} min, measured {wall / 60:.1f} min: "
          f"factor {efficiency:.3f}")
    paper = compose(["profile=paper"])
    p_order, p_needs = stage_graph(paper)
    neat = neat_run_seconds(paper)
    p_cost = {s: price(s, default_costs, neat) + overhead for s in p_order}
    serial = sum(p_cost.values())
    print(f"paper profile: {len(p_order)} stages, {serial / 3600:.1f} h of stage time "
          "(one core each)")
    print("| cores | projected wall | speed-up over 1 core |")
    print("|---|---|---|")
    for w in cores:
        t = simulate(p_order, p_needs, p_cost, w) * efficiency
        print(f"| {w} | {t / 3600:.1f} h | {serial / t:.1f}x |")


if __name__ == "__main__":
    main()

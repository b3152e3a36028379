"""Two stages at once against one at a time: what running the pipeline's stages in parallel
can gain on this machine (``python -m benchmarks --only pair``).

``dvc repro`` runs one stage at a time, and a NEAT stage there evaluates fitness in
``execution.n_jobs`` worker processes (two on a 2-core machine) while neat-python's
reproduction and speciation run in the stage's own process. ``neatcomp repro --workers 2``
runs two stages at a time with one core each (``n_jobs`` 1). For two kinds of work, each a
separate process as a stage is, this times one job alone as ``dvc repro`` runs it and two
identical jobs started together as ``neatcomp repro`` runs them, and reports

    ratio = (wall of the pair) / (2 x wall of one alone)

the share of one-at-a-time wall time that two at a time needs: 0.5 is perfect use of two
cores, 1.0 no gain. The kinds:

- a NEAT run (population 300 on Q-learned 60% 9x9 AND WVFs, 25 episodes, as the pipeline's
  operator stages): alone at ``n_jobs`` = cores, the pair at ``n_jobs`` 1 (and, for
  comparison, the pair at ``n_jobs`` = cores each);
- one-core numpy work (value iteration of 9x9 WVFs, repeated), the WVF and test stages' kind.

A pipeline's best parallel/serial ratio on this machine follows from these and the serial
run's split of its time between the kinds (see the README's parallel section).
"""

from __future__ import annotations

import json
import os
import pickle
import subprocess
import sys
import tempfile
import time
from pathlib import Path

NEAT_POPULATION, NEAT_GENERATIONS, NEAT_EPISODES = 300, 150, 25
VI_SECONDS = 10.0  # a value-iteration job's length alone, calibrated in the parent


def _job(kind: str, n_jobs: int, data: Path, reps: int) -> dict:
    """One job in this process; its wall and CPU seconds (its worker processes' included)."""
    import resource

    with open(data, "rb") as f:
        model, wvf = pickle.load(f)
    t, c = time.perf_counter(), time.process_time()
    if kind == "neat":
        from neatcomp.evolve import NEATParams, run_neat
        from neatcomp.fitness import OperatorProblem

        problem = OperatorProblem(model, wvf.q, wvf.compositions("and"), wvf.bounds, "and",
                                  episodes=NEAT_EPISODES, seed=0)
        with tempfile.TemporaryDirectory() as tmp:
            run_neat(problem, NEATParams(population=NEAT_POPULATION,
                                         generations=NEAT_GENERATIONS),
                     seed=0, config_path=Path(tmp) / "pair.ini", n_jobs=n_jobs)
    else:
        from neatcomp.mdp import value_iteration_wvf

        for _ in range(reps):
            value_iteration_wvf(model, wvf.desired)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return {"wall_s": time.perf_counter() - t,
            "cpu_s": time.process_time() - c + children.ru_utime + children.ru_stime}


def _run(kind: str, n_jobs: int, data: Path, reps: int, together: int) -> dict:
    """``together`` identical jobs started at once, each its own process: the wall from
    their start to the last one's end, and their CPU seconds summed."""
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1")
    cmd = [sys.executable, "-m", "benchmarks.pair", kind, str(n_jobs), str(data), str(reps)]
    t = time.perf_counter()
    procs = [subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True, env=env)
             for _ in range(together)]
    outs = [p.communicate()[0] for p in procs]
    wall = time.perf_counter() - t
    if any(p.returncode for p in procs):
        raise RuntimeError(f"benchmarks.pair {kind} n_jobs={n_jobs} failed")
    jobs = [json.loads(o) for o in outs]
    return {"wall_s": wall, "cpu_s": sum(j["cpu_s"] for j in jobs),
            "job_wall_s": [j["wall_s"] for j in jobs]}


def bench_pair(repeat: int = 2) -> dict:
    """Alone and in pairs, each measured ``repeat`` times, interleaved (so that a machine
    whose speed drifts affects both alike); the best of each."""
    from benchmarks.__main__ import _learned9, _vi9

    cores = os.cpu_count() or 1
    with tempfile.TemporaryDirectory() as tmp:
        neat_data, vi_data = Path(tmp) / "neat.pkl", Path(tmp) / "vi.pkl"
        neat_data.write_bytes(pickle.dumps(_learned9()))
        vi = _vi9()
        vi_data.write_bytes(pickle.dumps(vi))
        from neatcomp.mdp import value_iteration_wvf

        t = time.perf_counter()
        value_iteration_wvf(vi[0], vi[1].desired)
        reps = max(1, round(VI_SECONDS / (time.perf_counter() - t)))
        cases = {f"neat alone, n_jobs={cores}": ("neat", cores, neat_data, 1),
                 "neat pair, n_jobs=1": ("neat", 1, neat_data, 2),
                 f"neat pair, n_jobs={cores}": ("neat", cores, neat_data, 2),
                 "neat alone, n_jobs=1": ("neat", 1, neat_data, 1),
                 "value iteration alone": ("vi", 1, vi_data, 1),
                 "value iteration pair": ("vi", 1, vi_data, 2)}
        runs: dict[str, list[dict]] = {name: [] for name in cases}
        for _ in range(repeat):
            for name, (kind, n_jobs, data, together) in cases.items():
                runs[name].append(_run(kind, n_jobs, data, reps, together))
    best = {name: min(rs, key=lambda r: r["wall_s"]) for name, rs in runs.items()}
    alone = best[f"neat alone, n_jobs={cores}"]["wall_s"]
    return {
        "cores": cores, "repeat": repeat,
        "neat": f"population {NEAT_POPULATION}, {NEAT_GENERATIONS} generations, "
                f"{NEAT_EPISODES} episodes, Q-learned 60% 9x9 AND",
        "value_iteration_reps": reps,
        "runs": runs,
        "ratio_neat": best["neat pair, n_jobs=1"]["wall_s"] / (2 * alone),
        "ratio_neat_pair_at_cores": best[f"neat pair, n_jobs={cores}"]["wall_s"] / (2 * alone),
        "neat_speedup_alone": best["neat alone, n_jobs=1"]["wall_s"] / alone,
        "ratio_one_core": best["value iteration pair"]["wall_s"]
        / (2 * best["value iteration alone"]["wall_s"]),
    }


def print_pair(r: dict) -> None:
    cores = r["cores"]
    print(f"\ntwo jobs at once vs one at a time ({cores} cores; best of {r['repeat']}, "
          "interleaved)")
    for name, rs in r["runs"].items():
        b = min(rs, key=lambda x: x["wall_s"])
        print(f"  {name:<28} wall {b['wall_s']:7.1f} s  CPU {b['cpu_s']:7.1f} s")
    print(f"  NEAT ({r['neat']}): pair at n_jobs=1 / (2 x alone at n_jobs={cores}) = "
          f"{r['ratio_neat']:.2f}; pair at n_jobs={cores}: {r['ratio_neat_pair_at_cores']:.2f}; "
          f"n_jobs={cores} alone is {r['neat_speedup_alone']:.2f}x n_jobs=1 alone")
    print(f"  one-core work (value iteration x {r['value_iteration_reps']}): pair / (2 x alone) "
          f"= {r['ratio_one_core']:.2f}")


if __name__ == "__main__":
    kind, n_jobs, data, reps = sys.argv[1], int(sys.argv[2]), Path(sys.argv[3]), int(sys.argv[4])
    print(json.dumps(_job(kind, n_jobs, data, reps)))

"""``neatcomp repro``: the pipeline's stale stages in parallel on Dask distributed.

DVC owns what is cached and what is stale; Dask owns where and when a stage runs. The plan
comes from DVC itself: the stages ``dvc status`` reports changed, with every stage that
depends on one of them, in DVC's own graph. Each becomes one Dask task that runs
``dvc --wait-for-lock repro --single-item STAGE`` in the workspace once the tasks of the
stages it depends on have finished (several ``dvc repro`` processes in one workspace are safe
only so: without the lock wait they fail to acquire the lock, without ``--single-item`` two
stages sharing an up-to-date dependency find it busy). Every worker holds one ``stage``
resource, and the scheduler's worker saturation is 1.0, so a worker runs one stage at a time
and no stage queues behind another while a worker is idle. A final ``dvc repro`` must run
nothing; it records nothing new and proves the workspace is complete.

A stage that fails stops only the stages that depend on it; the others run on, and the
summary names the failure with its output. Ctrl-C cancels what has not started and ends the
running stages (their ``dvc repro`` processes die with the worker threads that started
them); DVC records a stage only once it completed, so a rerun does the rest.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from neatcomp.io import die_with_parent
from stages.common import N_JOBS_ENV


@dataclass
class Plan:
    """Stages to run, each after the stages it depends on (``after``), in an order DVC would
    also take (dependencies first)."""

    stages: list[str]
    after: dict[str, list[str]] = field(default_factory=dict)

    @property
    def levels(self) -> list[int]:
        """How many stages each dependency level holds (level 0 needs nothing of the plan)."""
        level: dict[str, int] = {}
        for s in self.stages:
            level[s] = 1 + max((level[d] for d in self.after[s]), default=-1)
        counts = [0] * (1 + max(level.values(), default=-1))
        for v in level.values():
            counts[v] += 1
        return counts


def plan(root: Path, targets: list[str] | None = None) -> Plan:
    """The stale stages of the workspace ``root`` (for ``targets``: those they need) and
    everything downstream of them, from DVC's graph and status."""
    import networkx as nx
    from dvc.repo import Repo

    with Repo(str(root)) as repo:
        graph = repo.index.graph  # an edge a -> b: stage a depends on stage b
        # names as in the workspace's dvc.yaml (DVC's addressing is relative to the cwd)
        by_name = {stage.name: stage for stage in graph}
        wanted = set(graph)
        if targets:
            unknown = [t for t in targets if t not in by_name]
            if unknown:
                raise ValueError(f"unknown stage {unknown[0]!r}; `dvc stage list` names "
                                 "them")
            wanted = set()
            for t in targets:
                wanted |= {by_name[t]} | nx.descendants(graph, by_name[t])
        changed = {name.rsplit(":", 1)[-1] for name in repo.status(
            targets=[s.addressing for s in wanted] if targets else None)}
        stale = {by_name[n] for n in changed if n in by_name}
        run = set(stale)
        for stage in stale:
            run |= nx.ancestors(graph, stage)
        run &= wanted
        order = [s for s in reversed(list(nx.topological_sort(graph))) if s in run]
        return Plan([s.name for s in order],
                    {s.name: sorted(d.name for d in graph.successors(s) if d in run)
                     for s in order})


class StageFailed(RuntimeError):
    """A stage's ``dvc repro`` failed; carries the end of its output."""

    def __init__(self, stage: str, output: str):
        super().__init__(f"{stage} failed:\n{output}")
        self.stage, self.output = stage, output


def run_stage(root: str, stage: str, n_jobs: int, *upstream) -> dict:
    """Run one stage in the workspace ``root`` (a Dask task; ``upstream`` are the results of
    the stages it waits for). Returns when it started and ended, and whether DVC ran it or
    found it up to date (restored from its run-cache included)."""
    env = dict(os.environ, **{N_JOBS_ENV: str(n_jobs)})
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    start = time.time()
    proc = subprocess.run([sys.executable, "-m", "dvc", "--wait-for-lock", "repro",
                           "--single-item", stage], cwd=root, env=env, capture_output=True,
                          text=True, preexec_fn=die_with_parent)
    end = time.time()
    if proc.returncode != 0:
        raise StageFailed(stage, (proc.stdout + proc.stderr)[-3000:])
    return {"stage": stage, "start": start, "end": end,
            "ran": "Running stage" in proc.stdout}


@dataclass
class Summary:
    finished: list[dict] = field(default_factory=list)
    failed: dict[str, str] = field(default_factory=dict)
    skipped: list[str] = field(default_factory=list)
    wall_s: float = 0.0


def execute(root: Path, the_plan: Plan, client, n_jobs: int = 1, out=sys.stdout) -> Summary:
    """Submit ``the_plan`` to the Dask ``client`` and report each stage as it finishes."""
    from distributed import as_completed

    futures, by_key = {}, {}
    for stage in the_plan.stages:
        fut = client.submit(run_stage, str(root), stage, n_jobs,
                            *(futures[d] for d in the_plan.after[stage]),
                            key=f"stage-{stage}", pure=False, resources={"stage": 1})
        futures[stage] = fut
        by_key[fut.key] = stage
    summary, start = Summary(), time.time()
    total = len(futures)
    pending = set(futures)
    try:
        for fut in as_completed(list(futures.values())):
            stage = by_key[fut.key]
            pending.discard(stage)
            if fut.status == "finished":
                res = fut.result()
                summary.finished.append(res)
                what = "ran" if res["ran"] else "up to date"
                line = f"{stage}: {what} in {res['end'] - res['start']:.1f} s"
            else:
                exc = fut.exception()
                if isinstance(exc, StageFailed) and exc.stage != stage:
                    summary.skipped.append(stage)
                    line = f"{stage}: not run ({exc.stage}, which it needs, failed)"
                else:  # its own dvc repro failed, or the task could not run at all
                    summary.failed[stage] = exc.output if isinstance(exc, StageFailed) \
                        else f"{type(exc).__name__}: {exc}"
                    line = f"{stage}: FAILED"
            done = len(summary.finished) + len(summary.failed) + len(summary.skipped)
            running = sum(len(keys) for keys in client.processing().values())
            print(f"[{done}/{total} done, {running} running, {len(pending) - running} "
                  f"waiting] {line}", file=out, flush=True)
    except KeyboardInterrupt:
        client.cancel(list(futures.values()), force=True)
        raise
    summary.wall_s = time.time() - start
    return summary


def _final_check(root: Path, targets: list[str]) -> str | None:
    """``dvc repro`` after the parallel run: None if it ran nothing, else its output."""
    proc = subprocess.run([sys.executable, "-m", "dvc", "repro", *targets], cwd=root,
                          capture_output=True, text=True)
    if proc.returncode != 0 or "Running stage" in proc.stdout:
        return (proc.stdout + proc.stderr)[-3000:]
    return None


def local_cluster(workers: int):
    """A local Dask cluster of ``workers`` single-threaded worker processes, one stage each."""
    import dask
    from distributed import Client, LocalCluster

    dask.config.set({"distributed.scheduler.worker-saturation": 1.0})
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           resources={"stage": 1}, dashboard_address=None)
    return cluster, Client(cluster)


def repro(root: Path, targets: list[str], workers: int | None = None,
          scheduler: str | None = None, out=sys.stdout) -> int:
    """Run the workspace's stale stages in parallel; the exit status (0: all done and a
    final ``dvc repro`` ran nothing; 1: a stage failed or the check ran something)."""
    cores = os.cpu_count() or 1
    the_plan = plan(root, targets)
    print(f"neatcomp repro: {len(the_plan.stages)} stages to run, by dependency level "
          f"{the_plan.levels}", file=out, flush=True)
    if the_plan.stages:
        if scheduler:
            from distributed import Client

            cluster, client = None, Client(scheduler)
            n_jobs = int(os.environ.get(N_JOBS_ENV, "1"))
        else:
            workers = workers or cores
            cluster, client = local_cluster(workers)
            n_jobs = max(1, cores // workers)  # stages x NEAT workers fit the cores
        try:
            summary = execute(root, the_plan, client, n_jobs, out)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
        ran = sum(r["ran"] for r in summary.finished)
        print(f"neatcomp repro: {len(summary.finished)} stages done ({ran} ran, "
              f"{len(summary.finished) - ran} up to date), {len(summary.failed)} failed, "
              f"{len(summary.skipped)} not run, in {summary.wall_s:.1f} s", file=out)
        for stage, output in summary.failed.items():
            print(f"\n--- {stage} failed; its output ends:\n{output}", file=out)
        if summary.failed or summary.skipped:
            return 1
    leftover = _final_check(root, targets)
    if leftover is not None:
        print(f"neatcomp repro: the final `dvc repro` did not find everything done:\n"
              f"{leftover}", file=out)
        return 1
    return 0

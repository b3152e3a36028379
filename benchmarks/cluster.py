"""What ``neatcomp repro``'s local Dask cluster costs while its stages run
(``python -m benchmarks --only cluster``).

A stage runs as a subprocess of a Dask worker, so everything the cluster does meanwhile (the
scheduler's and the workers' event loops, their monitors) takes CPU from the NEAT runs
beside it. This starts ``stages.parallel.local_cluster`` with two single-threaded workers,
once with Dask's default monitoring and once with the project's ``CLUSTER_CONFIG``, each in
a fresh process, leaves it idle, and reports the CPU the process
and its workers used per second of wall:

    ratio = (CPU share with CLUSTER_CONFIG) / (CPU share with Dask's defaults)
"""

from __future__ import annotations

import json
import subprocess
import sys
import time

IDLE_S = 20.0


def _measure(defaults: bool, seconds: float) -> float:
    """In this process: the share of one core that an idle local cluster takes."""
    import psutil

    from stages.parallel import CLUSTER_CONFIG, local_cluster

    key = "distributed.scheduler.worker-saturation"
    cluster, client = local_cluster(2, {key: CLUSTER_CONFIG[key]} if defaults else None)

    def cpu() -> float:
        me = psutil.Process()
        return sum(sum(p.cpu_times()[:2]) for p in [me, *me.children(recursive=True)])

    try:
        time.sleep(3.0)  # past the start-up
        before, start = cpu(), time.perf_counter()
        time.sleep(seconds)
        return (cpu() - before) / (time.perf_counter() - start)
    finally:
        client.close()
        cluster.close()


def bench_cluster(seconds: float = IDLE_S) -> dict:
    """The idle cluster's CPU share under Dask's defaults and under ours, each in its own
    process (a config set once stays set), and their ratio."""
    shares = {}
    for label, defaults in (("dask_defaults", True), ("ours", False)):
        proc = subprocess.run(
            [sys.executable, "-c", "import json, sys; from benchmarks.cluster import _measure; "
             f"print(json.dumps(_measure({defaults}, {seconds})))"],
            capture_output=True, text=True, check=True)
        shares[label] = json.loads(proc.stdout.strip().splitlines()[-1])
    return {"benchmark": "idle local cluster, 2 workers (share of one core)",
            "seconds": seconds, **shares, "ratio": shares["ours"] / shares["dask_defaults"]}


def print_cluster(row: dict) -> None:
    print(f"{row['benchmark']}: Dask's defaults {row['dask_defaults']:.1%}, ours "
          f"{row['ours']:.1%} over {row['seconds']:.0f} s; ratio {row['ratio']:.2f}")

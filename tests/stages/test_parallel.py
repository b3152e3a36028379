"""neatcomp repro on toy DVC graphs: stages overlap, DVC's records stay whole, failures stay
local."""

import io
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from stages.parallel import plan, repro

SLEEPER = ("python -c \"import json, sys, time; t = time.time(); time.sleep({s}); "
           "json.dump([t, time.time()], open(sys.argv[1], 'w'))\" {out}")


def _dvc(repo, *args):
    return subprocess.run([sys.executable, "-m", "dvc", *args], cwd=repo, capture_output=True,
                          text=True, env=dict(os.environ, DVC_NO_ANALYTICS="1"))


def _toy(tmp_path: Path, stages: dict) -> Path:
    repo = tmp_path / "toy"
    (repo / "out").mkdir(parents=True)
    subprocess.run(["git", "init", "-q"], cwd=repo, check=True)
    assert _dvc(repo, "init", "-q").returncode == 0
    (repo / "dvc.yaml").write_text(yaml.safe_dump({"stages": stages}))
    return repo


def _sleeper(name, seconds, deps=()):
    return {"cmd": SLEEPER.format(s=seconds, out=f"out/{name}.json"),
            "deps": [f"out/{d}.json" for d in deps], "outs": [f"out/{name}.json"]}


def _run(repo, workers=2, targets=()):
    out = io.StringIO()
    status = repro(repo, list(targets), workers=workers, out=out)
    return status, out.getvalue()


def _clean(repo):
    status = _dvc(repo, "status")
    return status.returncode == 0 and "changed" not in status.stdout \
        and "new" not in status.stdout


def test_independent_stages_overlap_and_dvc_records_every_stage(tmp_path):
    stages = {f"a{i}": _sleeper(f"a{i}", 2) for i in range(4)}
    stages["join"] = _sleeper("join", 0, deps=[f"a{i}" for i in range(4)])
    repo = _toy(tmp_path, stages)
    p = plan(repo)
    assert p.stages[-1] == "join" and p.levels == [4, 1]
    status, log = _run(repo)
    assert status == 0, log
    spans = {n: json.loads((repo / "out" / f"{n}.json").read_text()) for n in stages}
    a = sorted(spans[f"a{i}"] for i in range(4))
    overlaps = sum(1 for x, y in zip(a, a[1:], strict=False) if y[0] < x[1])
    assert overlaps >= 1, spans  # two workers: pairs of the four run at once
    assert spans["join"][0] >= max(end for _, end in a)  # after all it needs
    lock = yaml.safe_load((repo / "dvc.lock").read_text())["stages"]
    assert set(lock) == set(stages)
    assert _clean(repo)
    again = _dvc(repo, "repro")
    assert again.returncode == 0 and "Running stage" not in again.stdout
    assert "[5/5 done" in log and "5 stages done (5 ran" in log


def test_a_failing_stage_spares_its_independent_siblings(tmp_path):
    stages = {"good": _sleeper("good", 0.5), "bad": {"cmd": "python -c 'raise SystemExit(3)'",
                                                     "outs": ["out/bad.json"]},
              "after_bad": _sleeper("after_bad", 0, deps=["bad"]),
              "after_good": _sleeper("after_good", 0, deps=["good"])}
    repo = _toy(tmp_path, stages)
    status, log = _run(repo)
    assert status == 1
    assert "bad: FAILED" in log and "after_bad: not run (bad, which it needs, failed)" in log
    assert "--- bad failed" in log
    lock = yaml.safe_load((repo / "dvc.lock").read_text())["stages"]
    assert set(lock) == {"good", "after_good"}


def test_sixteen_concurrent_stages_keep_dvc_lock_whole(tmp_path):
    stages = {f"s{i:02d}": _sleeper(f"s{i:02d}", 0.2) for i in range(16)}
    repo = _toy(tmp_path, stages)
    status, log = _run(repo, workers=4)
    assert status == 0, log
    assert set(yaml.safe_load((repo / "dvc.lock").read_text())["stages"]) == set(stages)
    assert _clean(repo)


def test_only_stale_stages_and_what_follows_them_are_planned(tmp_path):
    stages = {"a": _sleeper("a", 0), "b": _sleeper("b", 0, deps=["a"]),
              "c": _sleeper("c", 0), "d": _sleeper("d", 0, deps=["b", "c"])}
    repo = _toy(tmp_path, stages)
    assert _run(repo)[0] == 0
    assert plan(repo).stages == []
    stages["a"]["cmd"] += " "  # a changed command: a, then b and d again; c is up to date
    (repo / "dvc.yaml").write_text(yaml.safe_dump({"stages": stages}))
    p = plan(repo)
    assert p.stages == ["a", "b", "d"] and p.after["d"] == ["b"]
    assert plan(repo, ["b"]).stages == ["a", "b"]
    with pytest.raises(ValueError, match="unknown stage 'nope'"):
        plan(repo, ["nope"])


def _wait_for_workers(address, n, timeout=60):
    from distributed import Client

    with Client(address, timeout=timeout) as client:
        client.wait_for_workers(n, timeout=timeout)


def test_a_scheduler_with_two_workers_on_this_machine_runs_the_graph(tmp_path):
    """``--scheduler``: a `dask scheduler` and two `dask worker` processes (stage resource 1
    each), as on a cluster whose workers share the workspace."""
    import socket

    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    address = f"tcp://127.0.0.1:{port}"
    bin_dir = Path(sys.executable).parent
    # as the README's recipe: scheduler and workers import the workspace's stages package
    env = dict(os.environ, DASK_DISTRIBUTED__SCHEDULER__WORKER_SATURATION="1.0",
               PYTHONPATH=str(Path(__file__).resolve().parents[2]))
    procs = [subprocess.Popen([str(bin_dir / "dask"), "scheduler", "--host", "127.0.0.1",
                               "--port", str(port), "--no-dashboard"], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        for _ in range(2):
            procs.append(subprocess.Popen(
                [str(bin_dir / "dask"), "worker", address, "--nthreads", "1",
                 "--resources", "stage=1", "--no-dashboard"], env=env,
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        _wait_for_workers(address, 2)
        stages = {f"a{i}": _sleeper(f"a{i}", 1.5) for i in range(2)}
        stages["join"] = _sleeper("join", 0, deps=["a0", "a1"])
        repo = _toy(tmp_path, stages)
        out = io.StringIO()
        assert repro(repo, [], scheduler=address, out=out) == 0, out.getvalue()
        a0, a1 = (json.loads((repo / "out" / f"a{i}.json").read_text()) for i in range(2))
        assert a1[0] < a0[1] and a0[0] < a1[1]  # the two ran at once
        assert _clean(repo)
    finally:
        for proc in reversed(procs):
            proc.terminate()
        for proc in procs:
            proc.wait(timeout=30)

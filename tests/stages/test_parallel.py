"""neatcomp repro on toy DVC graphs: stages overlap, DVC's records stay whole, failures stay
local."""

import io
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from stages.parallel import plan, repro

SLEEPER = ("python -c \"import json, os, sys, time; t = time.time(); time.sleep({s}); "
           "json.dump([t, time.time(), os.getcwd()], open(sys.argv[1], 'w'))\" {out}")


def _dvc(repo, *args):
    return subprocess.run([sys.executable, "-m", "dvc", *args], cwd=repo, capture_output=True,
                          text=True, env=dict(os.environ, DVC_NO_ANALYTICS="1"))


def _toy(tmp_path: Path, stages: dict) -> Path:
    repo = tmp_path / "toy"
    (repo / "out").mkdir(parents=True)
    subprocess.run(["git", "init", "-q"], cwd=repo, check=True)
    assert _dvc(repo, "init", "-q").returncode == 0
    (repo / "out" / ".gitkeep").touch()  # so that clones have the folder too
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
    a = sorted(spans[f"a{i}"][:2] for i in range(4))
    overlaps = sum(1 for x, y in zip(a, a[1:], strict=False) if y[0] < x[1])
    assert overlaps >= 1, spans  # two workers: pairs of the four run at once
    assert spans["join"][0] >= max(end for _, end in a)  # after all it needs
    lock = yaml.safe_load((repo / "dvc.lock").read_text())["stages"]
    assert set(lock) == set(stages)
    assert _clean(repo)
    again = _dvc(repo, "repro")
    assert again.returncode == 0 and "Running stage" not in again.stdout
    assert "[5/5 done" in log and "5 stages done (5 ran" in log
    import re

    running = [int(n) for n in re.findall(r"done, (\d+) running", log)]
    assert len(running) == 5 and max(running) <= 2  # what executes, not what is queued


def test_stages_of_a_dvc_yaml_below_the_root_run_and_are_named_as_dvc_names_them(tmp_path):
    """The pipeline's layout: stages in pipelines/X/dvc.yaml, run in the root (wdir), each
    file with its own dvc.lock; targets by name or by DVC's address."""
    repo = _toy(tmp_path, {"join": _sleeper("join", 0, deps=["b0", "b1"])})
    shard = repo / "pipelines" / "x"
    shard.mkdir(parents=True)
    (shard / "dvc.yaml").write_text(yaml.safe_dump({"stages": {
        f"b{i}": {"wdir": "../..", **_sleeper(f"b{i}", 1)} for i in range(2)}}))
    p = plan(repo, ["join"])
    assert sorted(p.stages[:2]) == ["pipelines/x/dvc.yaml:b0", "pipelines/x/dvc.yaml:b1"]
    assert p.stages[2] == "join" and sorted(p.after["join"]) == sorted(p.stages[:2])
    assert p.targets == ["join"] and plan(repo, ["b1"]).targets == ["pipelines/x/dvc.yaml:b1"]
    status, log = _run(repo)
    assert status == 0, log
    assert "b0: ran" in log and "join: ran" in log and "3 stages done (3 ran" in log
    assert set(yaml.safe_load((shard / "dvc.lock").read_text())["stages"]) == {"b0", "b1"}
    assert set(yaml.safe_load((repo / "dvc.lock").read_text())["stages"]) == {"join"}
    assert _clean(repo)
    with pytest.raises(ValueError, match="unknown stage 'nope'"):
        plan(repo, ["nope"])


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


def _gitignores(repo: Path) -> dict:
    return {str(f.relative_to(repo)): sorted(f.read_text().split())
            for f in repo.rglob(".gitignore") if ".dvc" not in f.parts}


def test_outputs_are_gitignored_as_dvc_repro_leaves_them_though_stages_run_without_git(
        tmp_path):
    """Stages run with DVC's no_scm (STAGE_DVC_CONFIG); the .gitignore entries DVC would
    have written with git are written at the end: the same files as a plain `dvc repro`'s,
    and git sees no output as untracked. A stage whose output git tracks is refused."""
    stages = {"a": _sleeper("a", 0), "b": _sleeper("b", 0, deps=["a"]),
              "sub": {**_sleeper("sub", 0), "outs": ["out/sub"],
                      "cmd": "mkdir -p out/sub && echo x > out/sub/f"}}
    ours = _toy(tmp_path / "ours", stages)
    theirs = _toy(tmp_path / "theirs", stages)
    status, log = _run(ours)
    assert status == 0, log
    assert _dvc(theirs, "repro").returncode == 0
    assert _gitignores(ours) == _gitignores(theirs) != {}
    untracked = subprocess.run(["git", "status", "--porcelain", "--untracked-files=all"],
                               cwd=ours, capture_output=True, text=True).stdout
    assert "out/a.json" not in untracked and "out/sub" not in untracked, untracked
    tracked = _toy(tmp_path / "tracked", {"a": _sleeper("a", 0)})
    (tracked / "out" / "a.json").write_text("{}")
    subprocess.run(["git", "add", "out/a.json"], cwd=tracked, check=True)
    status, log = _run(tracked)
    assert status == 1 and "already tracked by SCM" in log, log


def test_the_per_stage_process_loads_dvc_and_nothing_of_neatcomp():
    """A run starts one process per stage (stages.dvc_step); what it imports it pays for at
    every stage, and neatcomp (numpy, gymnasium) is none of its business."""
    code = ("import sys, stages.dvc_step; from dvc.repo import Repo; "
            "print(sorted(m for m in sys.modules if m.split('.')[0] in "
            "('neatcomp', 'numpy', 'gymnasium', 'distributed')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, cwd=Path(__file__).resolve().parents[2])
    assert out.stdout.strip() == "[]"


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


def test_a_code_change_is_planned_by_what_the_code_stage_rewrites(tmp_path):
    """The code stage (stages.code's role): every stage depends on one fingerprint it
    writes. A change to a source file makes only it stale in DVC's status; the plan runs it
    first and then holds only the stages whose fingerprint changed (once any stage has a
    record)."""
    fingerprint = ("python -c \"import hashlib, sys; [open(f'out/fp_{n}.json', 'w').write("
                   "hashlib.md5(open(f'src/{n}.py', 'rb').read()).hexdigest()) "
                   "for n in sys.argv[1:]]\" x y")
    stages = {"code": {"cmd": fingerprint, "deps": ["src/x.py", "src/y.py"],
                       "outs": ["out/fp_x.json", "out/fp_y.json"]},
              "a": _sleeper("a", 0, deps=["fp_x"]), "b": _sleeper("b", 0, deps=["fp_y"]),
              "c": _sleeper("c", 0, deps=["a", "b"])}
    repo = _toy(tmp_path, stages)
    (repo / "src").mkdir()
    for n in ("x", "y"):
        (repo / "src" / f"{n}.py").write_text(f"{n} = 1\n")
    # a fresh clone (no lockfile): every stage runs whatever the code stage writes, so the
    # plan does not run it first to find out
    fresh = plan(repo)
    assert fresh.stages[0] == "code" and set(fresh.stages) == set(stages), fresh.stages
    assert not (repo / "out" / "fp_x.json").exists()
    assert _run(repo)[0] == 0 and plan(repo).stages == []
    (repo / "src" / "y.py").write_text("y = 2\n")
    p = plan(repo)
    assert p.stages == ["b", "c"], p.stages  # code ran first; a's fingerprint is the same
    status, log = _run(repo)
    assert status == 0 and _clean(repo), log


def _wait_for_workers(address, n, timeout=60):
    from distributed import Client

    with Client(address, timeout=timeout) as client:
        client.wait_for_workers(n, timeout=timeout)


class _Cluster:
    """A `dask scheduler` and `dask worker` processes on 127.0.0.1 (stage resource 1 each),
    started as the README's recipe says; ``workspaces``: one directory per worker to start it
    in (its own clone, for the remote mode), or None to share this process's cwd."""

    def __init__(self, workspaces):
        import socket

        with socket.socket() as sock:
            sock.bind(("127.0.0.1", 0))
            port = sock.getsockname()[1]
        self.address = f"tcp://127.0.0.1:{port}"
        dask = str(Path(sys.executable).parent / "dask")
        # scheduler and workers import the project's stages package
        env = dict(os.environ, DASK_DISTRIBUTED__SCHEDULER__WORKER_SATURATION="1.0",
                   PYTHONPATH=str(Path(__file__).resolve().parents[2]))
        self.procs = [subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port",
                                        str(port), "--no-dashboard"], env=env,
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
        for ws in workspaces:
            wenv = env if ws is None else dict(env, NEATCOMP_WORKSPACE=str(ws))
            self.procs.append(subprocess.Popen(
                [dask, "worker", self.address, "--nthreads", "1", "--resources", "stage=1",
                 "--no-dashboard"], env=wenv, cwd=ws, stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL))
        _wait_for_workers(self.address, len(workspaces))

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        for proc in reversed(self.procs):
            proc.terminate()
        for proc in self.procs:
            proc.wait(timeout=30)


def test_a_scheduler_with_two_workers_on_this_machine_runs_the_graph(tmp_path):
    """``--scheduler``: workers that share the workspace."""
    with _Cluster([None, None]) as cluster:
        stages = {f"a{i}": _sleeper(f"a{i}", 1.5) for i in range(2)}
        stages["join"] = _sleeper("join", 0, deps=["a0", "a1"])
        repo = _toy(tmp_path, stages)
        out = io.StringIO()
        assert repro(repo, [], scheduler=cluster.address, out=out) == 0, out.getvalue()
        a0, a1 = (json.loads((repo / "out" / f"a{i}.json").read_text()) for i in range(2))
        assert a1[0] < a0[1] and a0[0] < a1[1]  # the two ran at once
        assert _clean(repo)


def test_remote_mode_runs_in_two_clones_and_restores_the_main_workspace(tmp_path):
    """``--remote``: two workers with clones of their own and a local-directory DVC remote;
    a stage with a ``cache: false`` output, and what follows it, run in the main workspace."""
    # (DVC's run-cache keeps only stages with dependencies)
    stages = {f"a{i}": dict(_sleeper(f"a{i}", 1.5), deps=["in.txt"]) for i in range(2)}
    stages["join"] = _sleeper("join", 0, deps=["a0", "a1"])
    stages["note"] = dict(_sleeper("note", 0, deps=["join"]),
                          outs=[{"out/note.json": {"cache": False}}])
    stages["after_note"] = _sleeper("after_note", 0, deps=["note"])
    repo = _toy(tmp_path, stages)
    (repo / "in.txt").write_text("input")
    assert _dvc(repo, "remote", "add", "store", str(tmp_path / "store")).returncode == 0
    subprocess.run(["git", "add", "-A"], cwd=repo, check=True)
    subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "toy"],
                   cwd=repo, check=True)
    p = plan(repo)
    assert p.travels == {"a0": True, "a1": True, "join": True, "note": False,
                         "after_note": False}
    clones = [tmp_path / f"clone{i}" for i in range(2)]
    for clone in clones:
        subprocess.run(["git", "clone", "-q", str(repo), str(clone)], check=True)
    with _Cluster(clones) as cluster:
        out = io.StringIO()
        status = repro(repo, [], scheduler=cluster.address, remote="store", out=out)
        assert status == 0, out.getvalue()
    where = {n: json.loads((repo / "out" / f"{n}.json").read_text())[2] for n in stages}
    assert {where["a0"], where["a1"]} == {str(c) for c in clones}  # one in each clone
    assert where["join"] in {str(c) for c in clones}
    assert where["note"] == where["after_note"] == str(repo)
    a0, a1 = (json.loads((repo / "out" / f"a{i}.json").read_text()) for i in range(2))
    assert a1[0] < a0[1] and a0[0] < a1[1]  # the two ran at once
    assert set(yaml.safe_load((repo / "dvc.lock").read_text())["stages"]) == set(stages)
    assert _clean(repo)
    again = _dvc(repo, "repro")
    assert again.returncode == 0 and "Running stage" not in again.stdout


def test_remote_mode_needs_a_scheduler_and_committed_code(tmp_path):
    repo = _toy(tmp_path, {"a": _sleeper("a", 0)})
    with pytest.raises(ValueError, match="--remote: needs --scheduler"):
        repro(repo, [], remote="store", out=io.StringIO())
    from stages.parallel import workspace_state

    (repo / "tracked.txt").write_text("v1")
    subprocess.run(["git", "add", "-A"], cwd=repo, check=True)
    subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "toy"],
                   cwd=repo, check=True)
    (repo / "tracked.txt").write_text("v2")
    with pytest.raises(ValueError, match="tracked.txt has uncommitted changes"):
        workspace_state(repo)
    (repo / "tracked.txt").write_text("v1")
    (repo / "dvc.yaml").write_text((repo / "dvc.yaml").read_text() + "\n")  # shipped as is
    commit, files = workspace_state(repo)
    assert len(commit) == 40 and set(files) == {"dvc.yaml"}


# a stage as the project's are: exec'd by DVC's shell, it dies with its parent (stages.timed)
MARKED = ("exec python -c \"import json, os, sys, time; from neatcomp.io import die_with_parent; "
          "die_with_parent(); open(sys.argv[2], 'w').write(str(os.getpid())); "
          "time.sleep({s}); json.dump([os.getpid()], open(sys.argv[1], 'w'))\" "
          "out/{name}.json started/{name}.pid")


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return Path(f"/proc/{pid}").exists() and "zombie" not in \
        Path(f"/proc/{pid}/status").read_text().lower()


def test_ctrl_c_leaves_no_stage_half_recorded_and_a_rerun_finishes(tmp_path):
    """Ctrl-C as a terminal sends it (SIGINT to the whole foreground process group) while two
    stages run: the command ends, no stage process outlives it, DVC recorded only stages
    that completed, and a rerun does the rest."""
    import signal
    import time

    stages = {f"a{i}": {"cmd": MARKED.format(s=30 if i < 2 else 0, name=f"a{i}"),
                        "outs": [f"out/a{i}.json"]} for i in range(4)}
    repo = _toy(tmp_path, stages)
    (repo / "started").mkdir()
    code = ("import sys; from pathlib import Path; from stages.parallel import repro; "
            "sys.exit(repro(Path.cwd(), [], workers=2))")
    env = dict(os.environ, DVC_NO_ANALYTICS="1",
               PYTHONPATH=str(Path(__file__).resolve().parents[2]))
    # as a shell starts a foreground job: its own process group, Ctrl-C not ignored (a test
    # runner may hand its children an ignored SIGINT, which Python would keep)
    proc = subprocess.Popen([sys.executable, "-c", code], cwd=repo, env=env,
                            start_new_session=True, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    pids = repo / "started"
    deadline = time.time() + 120
    while not ((pids / "a0.pid").exists() and (pids / "a1.pid").exists()):
        assert time.time() < deadline and proc.poll() is None, proc.stdout.read()
        time.sleep(0.1)
    time.sleep(1.0)
    os.killpg(proc.pid, signal.SIGINT)
    try:
        proc.wait(timeout=90)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode != 0, proc.stdout.read()
    time.sleep(1.0)
    stage_pids = [int((pids / f).read_text()) for f in ("a0.pid", "a1.pid")]
    assert not [p for p in stage_pids if _alive(p)], "a stage outlived Ctrl-C"
    assert not (repo / "out" / "a0.json").exists() and not (repo / "out" / "a1.json").exists()
    lock = repo / "dvc.lock"
    recorded = set(yaml.safe_load(lock.read_text())["stages"]) if lock.exists() else set()
    assert not recorded & {"a0", "a1"}  # the interrupted stages are not recorded
    for name in recorded:  # what is recorded is whole
        assert (repo / "out" / f"{name}.json").exists()
    for name in ("a0", "a1"):
        stages[name]["cmd"] = MARKED.format(s=0, name=name)
    (repo / "dvc.yaml").write_text(yaml.safe_dump({"stages": stages}))
    status, log = _run(repo)
    assert status == 0, log
    assert set(yaml.safe_load(lock.read_text())["stages"]) == set(stages)
    assert _clean(repo)


def test_losing_a_worker_reruns_its_stage_elsewhere_and_leaves_nothing_behind(tmp_path):
    """A worker killed mid-stage: its DVC and stage die with it, Dask runs the stage again on
    a worker that lives, and DVC records the second run's output."""
    import signal
    import threading
    import time

    stages = {f"a{i}": {"cmd": MARKED.format(s=4, name=f"a{i}"), "outs": [f"out/a{i}.json"]}
              for i in range(2)}
    repo = _toy(tmp_path, stages)
    (repo / "started").mkdir()
    killed = {}

    def kill_a0_worker():
        pid_file = repo / "started" / "a0.pid"
        deadline = time.time() + 60
        while not pid_file.exists() and time.time() < deadline:
            time.sleep(0.05)
        time.sleep(0.5)
        stage = int(pid_file.read_text())
        dvc = _parent_of(stage)
        worker = _parent_of(dvc)
        killed.update(stage=stage, dvc=dvc, worker=worker)
        os.kill(worker, signal.SIGKILL)

    killer = threading.Thread(target=kill_a0_worker)
    old = dict(os.environ)
    os.environ["PYTHONPATH"] = str(Path(__file__).resolve().parents[2])  # for the workers
    try:
        killer.start()
        status, log = _run(repo)
        killer.join()
    finally:
        os.environ.clear()
        os.environ.update(old)
    assert status == 0, log
    assert not _alive(killed["stage"]) and not _alive(killed["dvc"])
    second = json.loads((repo / "out" / "a0.json").read_text())[0]
    assert second != killed["stage"]  # the output is the rerun's
    assert set(yaml.safe_load((repo / "dvc.lock").read_text())["stages"]) == set(stages)
    assert _clean(repo)


def _parent_of(pid: int) -> int:
    return int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])


def test_stages_with_the_longest_chain_behind_them_start_first(tmp_path):
    """A stage's rank: its last measured cost (timing record, else 1 s) plus the longest
    chain of the stages that need it; Dask starts the ready stage of highest rank first."""
    from stages.parallel import _ranks
    from stages.paths import timing_path

    order = ["a", "b", "c", "d"]  # a <- b <- c, d alone
    after = {"a": [], "b": ["a"], "c": ["b"], "d": []}
    assert _ranks(order, after, tmp_path) == {"a": 3.0, "b": 2.0, "c": 1.0, "d": 1.0}
    record = tmp_path / timing_path("d")
    record.parent.mkdir(parents=True)
    record.write_text(json.dumps({"stage": "d", "seconds": 120.0, "cpu_seconds": 119.0}))
    assert _ranks(order, after, tmp_path)["d"] == 120.0


def test_without_a_record_a_stage_is_ranked_by_its_kinds_measured_cost(tmp_path):
    """In a fresh clone (no timing records) the DQN training of wvf_boxman ranks above a
    chain of short stages, from stages/stage_costs.json."""
    from stages.parallel import _prior, _ranks

    prior = _prior()
    assert prior["wvf_boxman"] > 60 and prior["stats"] < 10
    order = ["pipelines/boxman_wvf/dvc.yaml:wvf_boxman@1.0", "stats@slip", "figure_F9",
             "paper"]
    after = {order[0]: [], "stats@slip": [], "figure_F9": ["stats@slip"],
             "paper": ["figure_F9", order[0]]}
    rank = _ranks(order, after, tmp_path)
    assert rank[order[0]] == prior["wvf_boxman"] + 1.0  # the paper has no measured kind
    assert rank["stats@slip"] == pytest.approx(prior["stats"] + prior["figure_F9"] + 1.0)
    assert rank[order[0]] > rank["stats@slip"]


def test_a_stage_waits_only_for_blockers_that_are_dead_or_zombies():
    """DVC counts a zombie as alive, so a DVC killed with its worker blocks the stage's
    outputs until the system reaps it; the rerun waits for that, not for a live DVC."""
    import time

    from stages.parallel import _dead_blockers

    zombie = subprocess.Popen([sys.executable, "-c", "pass"])
    while Path(f"/proc/{zombie.pid}").exists() and \
            "Z" not in Path(f"/proc/{zombie.pid}/stat").read_text().split(")")[1].split()[0]:
        time.sleep(0.05)  # exited, not yet waited for: a zombie
    busy = ("ERROR: failed to reproduce 'a0': 'out/a0.json' is busy, it is being blocked by:\n"
            "  (PID {}): dvc --wait-for-lock repro --single-item a0\n")
    try:
        assert _dead_blockers(busy.format(zombie.pid))
        assert _dead_blockers(busy.format(2 ** 22 + 17))  # no such process
        assert not _dead_blockers(busy.format(os.getpid()))  # alive: a real conflict
        assert not _dead_blockers("ERROR: failed to reproduce 'a0': exited with 1")
    finally:
        zombie.wait()


def test_a_failing_stage_is_reported_once_not_also_by_dask(tmp_path, capfd):
    stages = {"bad": {"cmd": "python -c 'raise SystemExit(3)'", "outs": ["out/bad.json"]}}
    repo = _toy(tmp_path, stages)
    status, log = _run(repo)
    assert status == 1 and "bad: FAILED" in log
    captured = capfd.readouterr()
    assert "Compute Failed" not in captured.err + captured.out


def test_a_scheduler_that_does_not_answer_is_named_before_any_planning(tmp_path,
                                                                       monkeypatch):
    from stages import parallel

    monkeypatch.setattr(parallel, "SCHEDULER_TIMEOUT_S", 2)  # (10 s in use)
    repo = _toy(tmp_path, {"a": _sleeper("a", 0)})
    start = time.monotonic()
    with pytest.raises(ValueError, match=r"^--scheduler tcp://127.0.0.1:1: no Dask scheduler "
                                         r"answered within 2 s$"):
        repro(repo, [], scheduler="tcp://127.0.0.1:1", out=io.StringIO())
    assert time.monotonic() - start < parallel.SCHEDULER_TIMEOUT_S + 15
    with pytest.raises(ValueError, match="not a scheduler address"):
        repro(repo, [], scheduler="nonsense", out=io.StringIO())


def test_a_plain_dvc_repro_holding_the_workspace_makes_it_busy(tmp_path):
    """Between its stages' commands a plain `dvc repro` holds only DVC's repository lock;
    while one runs a stage it holds the stage locks. Either way the workspace is busy."""
    import zc.lockfile

    from stages.parallel import busy

    repo = _toy(tmp_path, {"slow": _sleeper("slow", 30)})
    assert busy(repo) == []
    lock = zc.lockfile.LockFile(str(repo / ".dvc" / "tmp" / "lock"))
    try:
        holders = busy(repo)
    finally:
        lock.close()
    assert len(holders) == 1 and holders[0].startswith(f"{os.getpid()}: ")
    assert busy(repo) == []
    plain = subprocess.Popen([sys.executable, "-m", "dvc", "repro"], cwd=repo,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 60
        while not busy(repo) and time.monotonic() < deadline:
            time.sleep(0.2)
        holders = busy(repo)
        assert holders and all(h.startswith(f"{plain.pid}: ") for h in holders), holders
        (repo / "stages").symlink_to(Path(__file__).parents[2] / "stages")  # a neatcomp one
        cli = subprocess.run([sys.executable, "-m", "neatcomp.cli", "repro"], cwd=repo,
                             capture_output=True, text=True,
                             env=dict(os.environ, PYTHONPATH=str(Path(__file__).parents[2])))
        assert cli.returncode == 2
        assert cli.stderr.strip().startswith(f"neatcomp repro: error: {repo} is busy: ")
    finally:
        plain.kill()
        plain.wait()


def test_the_local_clusters_workers_run_without_dasks_profiler_and_with_slow_monitors():
    """CLUSTER_CONFIG reaches the worker processes (a config set in the parent is passed
    on by their nannies), so their idle monitoring takes no CPU from the stages beside them:
    no statistical profiler, the tick and memory monitors at their slowed intervals."""
    import dask

    from stages.parallel import local_cluster

    cluster, client = local_cluster(2)
    try:
        callbacks = client.run(lambda dask_worker: sorted(dask_worker.periodic_callbacks))
        intervals = client.run(lambda dask_worker: {
            name: dask_worker.periodic_callbacks[name].callback_time
            for name in ("tick", "memory_monitor")})
        config = client.run(lambda: dask.config.get("distributed.worker.profile.enabled"))
    finally:
        client.close()
        cluster.close()
    assert len(callbacks) == 2
    for worker, names in callbacks.items():
        assert "profile" not in names and "profile-cycle" not in names, names
        assert config[worker] is False
        assert intervals[worker] == {"tick": 1000, "memory_monitor": 2000}, intervals

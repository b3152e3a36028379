"""``neatcomp repro``: the pipeline's stale stages in parallel on Dask distributed.

DVC owns what is cached and what is stale; Dask owns where and when a stage runs. The plan
comes from DVC itself: the stages ``dvc status`` reports changed, with every stage that
depends on one of them, in DVC's own graph. Each becomes one Dask task that runs ``dvc
--wait-for-lock repro --single-item STAGE`` in the workspace once the tasks of the stages
it depends on have finished (several ``dvc repro`` processes in one workspace are safe only
so: without the lock wait they fail to acquire the lock, without ``--single-item`` two
stages sharing an up-to-date dependency find it busy), through DVC's API with git left out,
in a process that imports DVC alone (stages.dvc_step); the .gitignore entries of the
outputs, which DVC writes only with git, are written once at the end. Every worker holds
one ``stage`` resource, and the scheduler's worker saturation is 1.0, so a worker runs one
stage at a time and no stage queues behind another while a worker is idle. A final ``dvc
status`` must find nothing stale (when the plan was not empty): it proves the workspace
complete. With a profile (or from ``neatcomp exp run``) the finished workspace is saved as
a DVC experiment (stages.experiment).

With ``--remote NAME`` the workers have clones of their own (one worker, one stage slot, per
clone; the clone is the worker's ``NEATCOMP_WORKSPACE``, else its working directory) and share
nothing but the DVC remote NAME. A stage's task pulls the run-cache, reproduces the stage there
(what it needs is restored from the run-cache, pulling its outputs from NAME) and pushes the
run-cache back. A stage whose outputs the run-cache cannot carry (DVC's own rule: no deps, no
outs, ``always_changed``, persistent outputs, or ``cache: false`` outputs, whose files the
run-cache does not push), and everything downstream of one, runs in the main workspace instead,
on a worker that ``neatcomp repro`` starts there. At the end the main workspace restores every
stage from the run-cache and must run none.

A stage that fails stops only the stages that depend on it; the others run on, and the
summary names the failure with its output. Ctrl-C cancels what has not started and ends the
running stages (their ``dvc repro`` processes die with the worker threads that started
them); DVC records a stage only once it completed, so a rerun does the rest.
"""

from __future__ import annotations

import json
import logging
import os
import re
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from neatcomp.io import die_with_parent
from stages.code import STAGE as CODE_STAGE
from stages.common import N_JOBS_ENV


@dataclass
class Plan:
    """Stages to run (as ``dvc repro`` in the workspace addresses them), each after the
    stages it depends on (``after``), in an order DVC would also take (dependencies
    first)."""

    stages: list[str]
    after: dict[str, list[str]] = field(default_factory=dict)
    travels: dict[str, bool] = field(default_factory=dict)  # can run in another clone
    rank: dict[str, float] = field(default_factory=dict)
    """The longest chain of estimated stage seconds from a stage to the end of the plan, the
    stage's own included: stages with more behind them start first."""
    targets: list[str] = field(default_factory=list)  # as dvc repro addresses them
    #: a stage for ``dvc exp save`` to name (the root dvc.yaml's last plain stage)
    record_target: str | None = None
    force: bool = False  # run each stage even if DVC finds it up to date (a re-record)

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


def address(stage, root: Path) -> str:
    """How ``dvc repro`` run in ``root`` names ``stage``: NAME for the root's dvc.yaml,
    else PATH/dvc.yaml:NAME (DVC's own ``addressing`` is relative to the current folder)."""
    path = Path(os.path.relpath(stage.dvcfile.path, root))
    return stage.name if str(path) == "dvc.yaml" else f"{path}:{stage.name}"


def stage_name(addr: str) -> str:
    """The stage's name in its dvc.yaml (unique over the pipeline's files)."""
    return addr.rsplit(":", 1)[-1]


def plan(root: Path, targets: list[str] | None = None, refresh: bool = True) -> Plan:
    """The stale stages of the workspace ``root`` (for ``targets``, given by name or as
    ``dvc repro`` addresses them: those they need) and everything downstream of them, from
    DVC's graph and status. With ``refresh``, a stale code stage runs first (its new
    fingerprints decide what else is stale)."""
    import networkx as nx
    from dvc.repo import Repo

    with Repo(str(root)) as repo:
        if not targets:  # status first: with nothing stale, no graph is needed (DVC's
            changed = repo.status()  # locked calls drop the index they built)
            if refresh and _code_changed(changed) and _recorded(root):
                return _refreshed(root, targets)
            if not changed:
                return Plan([], record_target=_record_target(root))
        graph, addr, topological = stage_order(repo, root)
        by_addr = {a: s for s, a in addr.items()}
        by_addr.update({s.name: s for s in graph if s.name not in by_addr})
        wanted = set(graph)
        if targets:
            unknown = [t for t in targets if t not in by_addr]
            if unknown:
                raise ValueError(f"unknown stage {unknown[0]!r}; `dvc stage list --all` "
                                 "names them")
            wanted = set()
            for t in targets:
                wanted |= {by_addr[t]} | nx.descendants(graph, by_addr[t])
        by_status = {s.addressing: s for s in graph}  # how repo.status names them
        if targets:
            changed = repo.status(targets=[s.addressing for s in wanted])
            if refresh and _code_changed(changed):
                return _refreshed(root, targets)
        stale = {by_status[n] for n in changed if n in by_status}
        run = set(stale)
        for stage in stale:
            run |= nx.ancestors(graph, stage)
        run &= wanted
        order = [s for s in topological if s in run]
        after = {addr[s]: sorted(addr[d] for d in graph.successors(s) if d in run)
                 for s in order}
        names = [addr[s] for s in order]
        return Plan(names, after,
                    {addr[s]: _travels(s) and all(map(_travels, nx.descendants(graph, s)))
                     for s in order},
                    _ranks(names, after, root),
                    [addr[by_addr[t]] for t in targets or []],
                    _record_target(root))


def run_dvc(root: Path, *args: str) -> subprocess.CompletedProcess:
    """``dvc ARGS`` in ``root`` in its own process (the stages' environment), output kept."""
    return subprocess.run([sys.executable, "-m", "dvc", *args], cwd=root, env=_env(),
                          capture_output=True, text=True)


def stage_order(repo, root: Path) -> tuple:
    """DVC's stage graph of ``repo`` (an edge a -> b: stage a depends on stage b), each
    stage's address, and the stages in an order that runs each after what it needs."""
    import networkx as nx

    graph = repo.index.graph
    addr = {stage: address(stage, root) for stage in graph}
    return graph, addr, list(reversed(list(nx.topological_sort(graph))))


def _code_changed(changed: dict) -> bool:
    """Whether DVC's status (stages by their address from the current folder) holds the
    code stage."""
    return any(name.rsplit(":", 1)[-1] == CODE_STAGE for name in changed)


def _recorded(root: Path) -> bool:
    """Whether a lockfile of ``root`` records a stage other than the code stage. Without
    one (a fresh clone) every stage is stale whatever the code stage writes, so the plan
    after running it first would be the same."""
    import yaml

    from stages.store import lockfiles

    for rel in lockfiles(root):
        entries = (yaml.safe_load((root / rel).read_text()) or {}).get("stages") or {}
        if set(entries) - {CODE_STAGE}:
            return True
    return False


def _refreshed(root: Path, targets: list[str] | None) -> Plan:
    """The plan after running the code stage. A change to the code shows in that stage
    alone (the others depend on its fingerprints, which it has not rewritten yet), and every
    stage depends on it; run first, it shows which stages the change reaches."""
    proc = run_dvc(root, "repro", "--single-item", CODE_STAGE)
    if proc.returncode != 0:
        raise StageFailed(CODE_STAGE, (proc.stdout + proc.stderr)[-4000:])
    return plan(root, targets, refresh=False)


def _record_target(root: Path) -> str | None:
    """The last stage of the root dvc.yaml that is not a ``foreach``/``matrix`` one, read
    without DVC (None if it has none)."""
    import yaml

    path = Path(root) / "dvc.yaml"
    stages = (yaml.safe_load(path.read_text()) or {}).get("stages") or {} \
        if path.exists() else {}
    plain = [n for n, d in stages.items() if not {"foreach", "matrix"} & set(d or {})]
    return plain[-1] if plain else None


#: each stage kind's median seconds in a measured default run (scripts/stage_costs.py)
STAGE_COSTS = Path(__file__).with_name("stage_costs.json")


def _prior() -> dict[str, float]:
    try:
        return dict(json.loads(STAGE_COSTS.read_text())["seconds"])
    except (OSError, ValueError, KeyError):
        return {}


def _ranks(order: list[str], after: dict[str, list[str]], root: Path) -> dict[str, float]:
    """Each stage's longest chain of estimated seconds to the end of the plan: a stage's
    estimate is what its last run cost (its timing record), else what its kind cost in
    the measured run of STAGE_COSTS (a fresh clone has no records), else 1 s. Dask starts
    the ready stage of highest rank first, so long chains (Boxman's DQN training, say)
    start early instead of holding up the end of a run."""
    from stages.paths import timing_path

    prior = _prior()

    def seconds(stage):
        name = stage_name(stage)
        try:
            return float(json.loads((root / timing_path(name)).read_text())["seconds"])
        except (OSError, ValueError, KeyError, TypeError):
            return float(prior.get(name.split("@")[0], 1.0))

    rank: dict[str, float] = {}
    needed_by: dict[str, list[str]] = {s: [] for s in order}
    for s in order:
        for d in after[s]:
            needed_by[d].append(s)
    for s in reversed(order):  # every stage after those that need it
        rank[s] = seconds(s) + max((rank[n] for n in needed_by[s]), default=0.0)
    return rank


def _travels(stage) -> bool:
    """Whether DVC's run-cache carries this stage's results to another clone: DVC saves it
    to the run-cache at all (its rule in ``dvc.stage.cache._can_hash``, less the dependency
    hashes that exist only once upstream stages ran), and every output's file is pushed with
    it (not so for ``cache: false``)."""
    return bool(stage.cmd and stage.deps and stage.outs) and not stage.always_changed \
        and all(d.protocol == "local" and d.def_path for d in stage.deps) \
        and all(o.protocol == "local" and o.def_path and not o.persist and o.is_in_repo
                and o.use_cache for o in stage.outs)


def _env(**extra: str) -> dict:
    """The environment for the ``dvc`` and ``stages`` processes started here: this Python's
    scripts first on PATH, and this ``stages`` package importable."""
    env = dict(os.environ, **extra)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    here = str(Path(__file__).resolve().parents[1])
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [here, env.get("PYTHONPATH")]))
    return env


class StageFailed(RuntimeError):
    """A stage's ``dvc repro`` failed; carries the end of its output."""

    def __init__(self, stage: str, output: str):
        super().__init__(f"{stage} failed:\n{output}")
        self.stage, self.output = stage, output


#: how long a stage waits for the DVC processes of a killed attempt to be reaped
REAP_WAIT_S = 120.0


def lock_holder_alive(pid: int, args: list[str] | None = None) -> bool:
    """Whether the process ``pid`` that holds a DVC lock still runs: it exists, is not a
    zombie (DVC counts one as alive until it is reaped), and, when ``args`` are given, its
    command line ends with them (so a later process given the same PID does not count). A
    process this user may not inspect counts as alive: it exists, and waiting is the safe
    side."""
    import psutil

    try:
        proc = psutil.Process(pid)
        if proc.status() == psutil.STATUS_ZOMBIE:
            return False
        return not args or proc.cmdline()[-len(args):] == args
    except psutil.NoSuchProcess:  # ended, or became a zombie while we looked
        return False
    except psutil.AccessDenied:
        return True


def busy(root: Path) -> list[str]:
    """DVC commands still at work in the workspace ``root`` ("PID: command"), from its stage
    locks (.dvc/tmp/rwlock) and its repository lock (.dvc/tmp/lock). Stage-lock entries of
    processes that ended stay there; an entry counts while its PID runs the same arguments
    (not a later process given the same PID); the command's first word, DVC's own path, is
    left out of the match: the process spells it ``-m dvc``."""
    path = Path(root) / ".dvc" / "tmp" / "rwlock"
    locks = json.loads(path.read_text()) if path.exists() else {}
    holders = [info for infos in locks.get("read", {}).values() for info in infos]
    holders += list(locks.get("write", {}).values())
    found = {f"{h['pid']}: {h['cmd']}" for h in holders
             if lock_holder_alive(h["pid"], h["cmd"].split()[1:])}
    return sorted(found | set(filter(None, [repo_lock_holder(root)])))


def repo_lock_holder(root: Path) -> str | None:
    """"PID: command" of the process holding the DVC repository lock of ``root`` (what any
    ``dvc repro`` holds between its stages' commands), or None. DVC takes it with
    zc.lockfile, an exclusive flock on .dvc/tmp/lock with the holder's PID in the file;
    probing takes a shared flock for an instant, which a DVC waiting for the lock outlasts."""
    import fcntl

    import psutil

    try:
        f = open(Path(root) / ".dvc" / "tmp" / "lock", "rb")
    except OSError:
        return None
    with f:
        try:
            fcntl.flock(f.fileno(), fcntl.LOCK_SH | fcntl.LOCK_NB)
        except BlockingIOError:
            text = f.read().decode(errors="replace").strip()
            try:
                cmd = " ".join(psutil.Process(int(text)).cmdline())
            except (ValueError, psutil.Error):
                cmd = "(a DVC command)"
            return f"{text or '?'}: {cmd}"
        fcntl.flock(f.fileno(), fcntl.LOCK_UN)
    return None


def _dead_blockers(output: str) -> bool:
    """Whether DVC refused the stage only because of processes that are dead or zombies:
    those of an earlier attempt killed with its worker, whose entries in DVC's rwlock stand
    until the system reaps them."""
    if "is busy, it is being blocked by" not in output:
        return False
    pids = map(int, re.findall(r"\(PID (\d+)\)", output))
    return not any(lock_holder_alive(pid) for pid in pids)


def _run(stage: str, cmd: list[str], root, n_jobs: int) -> dict:
    """Run ``python -m CMD`` for ``stage`` in ``root``; when it started and ended and whether
    DVC ran the stage (rather than finding it up to date or restoring it from the
    run-cache). StageFailed with the end of its output if it fails. A stage whose outputs
    are still locked by the dead DVC of a lost attempt waits until that one is reaped."""
    start = time.time()
    while True:
        proc = subprocess.run([sys.executable, "-m", *cmd], cwd=root,
                              env=_env(**{N_JOBS_ENV: str(n_jobs)}), capture_output=True,
                              text=True, preexec_fn=die_with_parent)
        output = proc.stdout + proc.stderr
        if proc.returncode == 0 or not _dead_blockers(output) or \
                time.time() - start > REAP_WAIT_S:
            break
        time.sleep(1.0)
    end = time.time()
    if proc.returncode != 0:
        raise StageFailed(stage, output[-3000:])
    return {"stage": stage, "start": start, "end": end,
            "ran": f"Running stage '{stage}'" in proc.stdout}


def run_stage(root: str, stage: str, n_jobs: int, *upstream, force: bool = False) -> dict:
    """Run one stage in the workspace ``root`` (a Dask task; ``upstream`` are the results of
    the stages it waits for); with ``force`` even if it is up to date."""
    return _run(stage, ["stages.dvc_step", "--stage", stage, *(["--force"] if force else [])],
                root, n_jobs)


#: the environment variable naming a remote-mode worker's own clone (default: its cwd)
WORKSPACE_ENV = "NEATCOMP_WORKSPACE"
def pipeline_files(root: Path) -> list[str]:
    """The files that make a clone's pipeline the main workspace's, shipped with every task:
    params.yaml and every dvc.yaml (the generator writes them from params.yaml)."""
    return ["params.yaml", "dvc.yaml"] + sorted(
        str(p.relative_to(root)) for p in root.glob("pipelines/*/dvc.yaml"))


def _git(root, *args) -> str:
    return subprocess.run(["git", *args], cwd=root, capture_output=True, text=True,
                          check=True).stdout.strip()


def workspace_state(root: Path) -> tuple[str, dict[str, str]]:
    """The commit a remote-mode clone must have checked out and the pipeline files it is
    given; ValueError if the main workspace has code changes that no commit holds."""
    shipped = pipeline_files(root)
    dirty = [f for f in _git(root, "diff", "--name-only", "HEAD").splitlines()
             if f not in shipped and Path(f).name != "dvc.lock"]
    if dirty:
        raise ValueError(f"--remote: {dirty[0]} has uncommitted changes; commit them and "
                         "check the commit out in every worker's clone")
    return _git(root, "rev-parse", "HEAD"), {
        name: (root / name).read_text() for name in shipped if (root / name).exists()}


def run_stage_remote(stage: str, n_jobs: int, remote: str, commit: str,
                     files: dict[str, str], *upstream) -> dict:
    """Run one stage in this worker's own clone (a remote-mode Dask task): same commit, the
    main workspace's pipeline files, what it needs restored from the run-cache of the DVC
    remote ``remote``, its own results pushed there."""
    root = Path(os.environ.get(WORKSPACE_ENV) or os.getcwd())
    try:
        head = _git(root, "rev-parse", "HEAD")
    except (OSError, subprocess.CalledProcessError):
        raise StageFailed(stage, f"{root} is not a git clone of the workspace (set "
                                 f"{WORKSPACE_ENV} to the worker's clone)") from None
    if head != commit:
        raise StageFailed(stage, f"the worker's clone {root} is at commit {head[:12]}, the "
                                 f"main workspace at {commit[:12]}; check it out there")
    for name, text in files.items():
        path = root / name
        if not path.exists() or path.read_text() != text:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
    return _run(stage, ["stages.dvc_step", "--remote", remote, "--push", stage], root, n_jobs)


@dataclass
class Summary:
    finished: list[dict] = field(default_factory=list)
    failed: dict[str, str] = field(default_factory=dict)
    skipped: list[str] = field(default_factory=list)
    wall_s: float = 0.0


def _count_executing(dask_worker) -> int:
    return sum(ts.state == "executing" for ts in dask_worker.state.tasks.values())


def _executing(client) -> int:
    """How many stages run right now: the tasks the workers execute (the scheduler's
    "processing" also counts those queued on a worker for its stage slot)."""
    return sum(client.run(_count_executing).values())


def execute(root: Path, the_plan: Plan, client, n_jobs: int = 1, out=sys.stdout,
            remote: str | None = None) -> Summary:
    """Submit ``the_plan`` to the Dask ``client`` and report each stage as it finishes. With
    ``remote`` (a DVC remote's name), stages that travel run in the workers' own clones and
    the others on the worker with the ``main`` resource, in ``root``; without, the
    finished stages' outputs get their .gitignore entries at the end
    (stages.dvc_step.STAGE_DVC_CONFIG)."""
    from distributed import as_completed

    if remote is not None:
        commit, files = workspace_state(root)
    futures, by_key = {}, {}
    for stage in the_plan.stages:
        upstream = [futures[d] for d in the_plan.after[stage]]
        if remote is None:
            fut = client.submit(run_stage, str(root), stage, n_jobs, *upstream,
                                force=the_plan.force, key=f"stage-{stage}", pure=False,
                                resources={"stage": 1},
                                priority=the_plan.rank.get(stage, 0.0))
        else:
            fut = client.submit(run_stage_remote, stage, n_jobs, remote, commit, files,
                                *upstream, key=f"stage-{stage}", pure=False,
                                resources={"stage" if the_plan.travels[stage] else "main": 1},
                                priority=the_plan.rank.get(stage, 0.0))
        futures[stage] = fut
        by_key[fut.key] = stage
    summary, start = Summary(), time.time()
    total = len(futures)
    pending = set(futures)
    try:
        for fut in as_completed(list(futures.values())):
            stage = by_key[fut.key]
            pending.discard(stage)
            name = stage_name(stage)
            if fut.status == "finished":
                res = fut.result()
                summary.finished.append(res)
                what = "ran" if res["ran"] else "up to date"
                line = f"{name}: {what} in {res['end'] - res['start']:.1f} s"
            else:
                exc = fut.exception()
                if isinstance(exc, StageFailed) and exc.stage != stage:
                    summary.skipped.append(stage)
                    line = f"{name}: not run ({stage_name(exc.stage)}, which it needs, failed)"
                else:  # its own dvc repro failed, or the task could not run at all
                    summary.failed[stage] = exc.output if isinstance(exc, StageFailed) \
                        else f"{type(exc).__name__}: {exc}"
                    line = f"{name}: FAILED"
            done = len(summary.finished) + len(summary.failed) + len(summary.skipped)
            running = _executing(client)
            print(f"[{done}/{total} done, {running} running, {len(pending) - running} "
                  f"waiting] {line}", file=out, flush=True)
    except KeyboardInterrupt:
        client.cancel(list(futures.values()), force=True)
        raise
    if remote is None:  # what DVC, run without git, left to write (dvc_step.STAGE_DVC_CONFIG)
        from dvc.exceptions import DvcException

        from stages.store import ignore_outputs

        try:
            ignore_outputs(root, {r["stage"] for r in summary.finished})
        except DvcException as err:
            summary.failed["(.gitignore)"] = str(err)
    summary.wall_s = time.time() - start
    return summary


def _final_check(root: Path, targets: list[str], remote: str | None) -> str | None:
    """After the parallel run: None if DVC finds ``targets`` (all stages if none) and what
    they need done, else the end of what it said. ``dvc status --with-deps`` in the
    workspace (what ``dvc repro`` would run, without its second walk of the pipeline: 27 s
    against 34 s for the default profile); in remote mode a ``dvc repro --pull`` from
    ``remote``, which restores every stage there and must run none."""
    def done(stdout: str) -> bool:
        if remote is not None:
            return "Running stage" not in stdout
        try:
            return json.loads(stdout or "null") == {}
        except ValueError:
            return False

    cmd = ["dvc", "status", "--json", "--with-deps", *targets] if remote is None else \
        ["stages.dvc_step", "--remote", remote, *targets]
    proc = subprocess.run([sys.executable, "-m", *cmd], cwd=root, env=_env(),
                          capture_output=True, text=True)
    if proc.returncode != 0 or not done(proc.stdout):
        return (proc.stdout + proc.stderr)[-3000:]
    return None


#: Dask settings of the local cluster: a worker saturation of 1.0 (no stage queues behind
#: another while a worker idles), and Dask's own monitoring slowed or off. An idle cluster of
#: two workers with Dask's defaults took 12-13% of a core on this machine (the workers'
#: statistical profiler sampling every 10 ms, the event loops' 20 ms tick monitor, the
#: system and memory monitors), all of it taken from the NEAT runs beside it; with these
#: 1.5% (``python -m benchmarks --only cluster``). The profiler and the tick monitor feed
#: only the dashboard and its warnings, which a local cluster here does not start; the
#: memory monitor still checks each worker, every 2 s.
CLUSTER_CONFIG = {
    "distributed.scheduler.worker-saturation": 1.0,
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.worker.memory.monitor-interval": "2s",
}


def local_cluster(workers: int, config: dict | None = None):
    """A local Dask cluster of ``workers`` single-threaded worker processes, one stage each,
    with Dask ``config`` (default CLUSTER_CONFIG; it stays set in this process)."""
    import dask
    from distributed import Client, LocalCluster

    dask.config.set(CLUSTER_CONFIG if config is None else config)
    # silence_logs: a stage that fails is reported once, by execute's summary, not also by
    # each worker's "Compute Failed" log with the traceback's newlines escaped
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           resources={"stage": 1}, dashboard_address=None,
                           silence_logs=logging.CRITICAL)
    return cluster, Client(cluster)


def main_worker(root: Path, client) -> subprocess.Popen:
    """Start a ``dask worker`` in the main workspace with the ``main`` resource (the stages
    that cannot travel run on it) and wait until the scheduler has it."""
    address = client.scheduler_info()["address"]
    env = _env(**{WORKSPACE_ENV: str(root)})
    log = root / ".dvc" / "tmp" / "neatcomp-main-worker.log"
    log.parent.mkdir(parents=True, exist_ok=True)
    with open(log, "w") as sink:
        proc = subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", address,
                                 "--nthreads", "1", "--resources", "main=1", "--no-dashboard",
                                 "--name", "neatcomp-main"], cwd=root, env=env, stdout=sink,
                                stderr=subprocess.STDOUT, preexec_fn=die_with_parent)
    deadline = time.time() + 120
    while time.time() < deadline:
        if any(w.get("resources", {}).get("main") for w in
               client.scheduler_info()["workers"].values()):
            return proc
        if proc.poll() is not None:
            break
        time.sleep(0.2)
    proc.kill()
    raise RuntimeError(f"neatcomp repro: the main workspace's Dask worker did not start; its "
                       f"log: {log}")


SCHEDULER_TIMEOUT_S = 10


def connect(address: str):
    """A Dask client of the scheduler at ``address``; ValueError naming it if none answers
    within SCHEDULER_TIMEOUT_S seconds."""
    from distributed import Client

    try:
        return Client(address, timeout=SCHEDULER_TIMEOUT_S)
    except (OSError, TimeoutError) as err:
        raise ValueError(f"--scheduler {address}: no Dask scheduler answered within "
                         f"{SCHEDULER_TIMEOUT_S} s") from err
    except ValueError as err:
        raise ValueError(f"--scheduler {address}: not a scheduler address (tcp://HOST:PORT)"
                         ) from err


def repro(root: Path, targets: list[str], workers: int | None = None,
          scheduler: str | None = None, out=sys.stdout, remote: str | None = None,
          record: bool = False, name: str | None = None, label: str = "") -> int:
    """Run the workspace's stale stages in parallel; the exit status (0: all done and a
    final ``dvc status`` found nothing stale; 1: a stage failed or the check found
    something). With ``record``, the finished workspace is then saved as an experiment
    (``dvc exp save``, named ``name`` or by DVC; ``label`` says in the message what it was
    run with)."""
    from stages.experiment import save

    if remote is not None and scheduler is None:
        raise ValueError("--remote: needs --scheduler ADDRESS, whose workers run in clones "
                         "of their own")
    cores = os.cpu_count() or 1
    client = connect(scheduler) if scheduler else None  # before any planning
    try:
        the_plan = plan(root, targets)
    except StageFailed as err:  # the code stage, run before the plan
        if client is not None:
            client.close()
        print(f"neatcomp repro: stage {err}", file=out)
        return 1
    print(f"neatcomp repro: {len(the_plan.stages)} stages to run, by dependency level "
          f"{the_plan.levels}", file=out, flush=True)
    if not the_plan.stages and client is not None:
        client.close()
    if the_plan.stages:
        home = None
        if scheduler:
            cluster = None
            n_jobs = int(os.environ.get(N_JOBS_ENV, "1"))
        else:
            workers = workers or cores
            cluster, client = local_cluster(workers)
            n_jobs = max(1, cores // workers)  # stages x NEAT workers fit the cores
        try:
            if remote is not None and not all(the_plan.travels.values()):
                home = main_worker(root, client)
            summary = execute(root, the_plan, client, n_jobs, out, remote)
        finally:
            client.close()
            if home is not None:
                home.terminate()
                home.wait(timeout=60)
            if cluster is not None:
                cluster.close()
        ran = sum(r["ran"] for r in summary.finished)
        print(f"neatcomp repro: {len(summary.finished)} stages done ({ran} ran, "
              f"{len(summary.finished) - ran} up to date), {len(summary.failed)} failed, "
              f"{len(summary.skipped)} not run, in {summary.wall_s:.1f} s", file=out)
        for stage, output in summary.failed.items():
            print(f"\n--- {stage_name(stage)} failed; its output ends:\n{output}", file=out)
        if summary.failed or summary.skipped:
            return 1
    # With nothing to run the plan's own status was the check; after a run, DVC must find
    # nothing left to do.
    leftover = _final_check(root, the_plan.targets, remote) if the_plan.stages or remote \
        else None
    if leftover is not None:
        print(f"neatcomp repro: the final check did not find everything done:\n"
              f"{leftover}", file=out)
        return 1
    if record:
        saved, text = save(root, name, the_plan.record_target)
        if saved is None:
            print(f"neatcomp repro: `dvc exp save` failed:\n{text}", file=out)
            return 1
        print(f"neatcomp repro: recorded as experiment {saved}"
              + (f" ({label})" if label else "") + " by `dvc exp save` (see `dvc exp show`)",
              file=out)
    return 0

"""Hostile but fair probes of the command line and the stage scripts, as a user would hit
them (issues 13 and 43): ``python scripts/probes.py [REPO [NAME ...]]`` runs each probe (or
those whose names contain a NAME) against the code at REPO (default: this checkout) and
prints one table row per probe with what happened.

Outcomes: ``clear`` (one line naming the key or file, exit 2, nothing written), ``crash``
(a traceback), ``silent`` (bad input accepted), ``misleading`` (an error that does not name
what is wrong), ``partial`` (output left behind by a failure), ``lost`` (a rerun or resume
lost or changed data), ``hang`` (still running long after it should have ended), ``ok`` (a
probe of expected behaviour that behaved). docs/probes.md holds the table of the last run.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

import yaml

REPO = Path(sys.argv[1]).resolve() if len(sys.argv) > 1 else Path(".").resolve()
ONLY = sys.argv[2:]  # run only the probes whose names contain one of these
WORK = Path(tempfile.mkdtemp(prefix="neatcomp-probes-"))


def sh(args, cwd=WORK, timeout=120):
    """The finished process; one still running after ``timeout`` seconds is killed and
    counts as having accepted its input (returncode 0)."""
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    try:
        return subprocess.run([sys.executable, *args], cwd=cwd, env=env, capture_output=True,
                              text=True, timeout=timeout)
    except subprocess.TimeoutExpired as err:
        return subprocess.CompletedProcess(args, 0, err.stdout or "", err.stderr or "")


def cli(*args, cwd=WORK):
    return sh(["-m", "neatcomp.cli", *args], cwd=cwd)


def classify(proc, needle, leftover=None) -> str:
    err = (proc.stderr if isinstance(proc.stderr, str) else proc.stderr.decode()).strip()
    if leftover is not None and leftover.exists():
        return "partial"
    if "Traceback" in err:
        return "crash"
    if proc.returncode == 0:
        return "silent"
    # one line, or argparse's usage line then its one-line error
    last = err.splitlines()[-1] if err else ""
    if proc.returncode == 2 and needle in last and (len(err.splitlines()) == 1
                                                    or last.startswith("neatcomp")):
        return "clear"
    return "misleading"


# --- fixtures: a small WVF set, a run folder, the smoke params -------------------------------
WVF = WORK / "w.npz"
cli("train-wvf", "--layout", "9x9", "--optimality", "0.5", "--seed", "0",
    "--convergence-episodes", "300", "--out", str(WVF))
LEARN = ["learn-operator", "--wvf", str(WVF), "--composition", "and", "--generations", "6",
         "--population", "10", "--episodes", "5", "--no-progress"]
cli(*LEARN, "--out", str(WORK / "run"))
(WORK / "compose").mkdir()
(WORK / "compose" / "conf").symlink_to(REPO / "conf")
sh(["-m", "stages.compose", "profile=smoke"], cwd=WORK / "compose")
SMOKE = yaml.safe_load((WORK / "compose" / "params.yaml").read_text())


def damaged_run(name, damage):
    folder = WORK / name
    shutil.copytree(WORK / "run", folder)
    damage(folder)
    return folder


def param_probe(name, change, needle, dvc_yaml=False):
    folder = WORK / f"params-{name}"
    folder.mkdir()
    params = json.loads(json.dumps(SMOKE))
    change(params)
    (folder / "params.yaml").write_text(yaml.safe_dump(params))
    if dvc_yaml:
        shutil.copy(REPO / "dvc.yaml", folder / "dvc.yaml")
    # validation only: what a stage does first (an accepted value exits 0)
    proc = sh(["-c", "from stages.common import load_params; load_params()"], cwd=folder)
    return classify(proc, needle, folder / "results")


def kill_after_checkpoint(out: Path, delay: float = 0.5):
    proc = subprocess.Popen([sys.executable, "-m", "neatcomp.cli", *LONG, "--out", str(out)],
                            cwd=WORK, env={**os.environ, "PYTHONPATH": str(REPO)},
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    ckpt = out / "checkpoints" / "checkpoint.pkl"
    deadline = time.time() + 120
    while not ckpt.exists() and time.time() < deadline:
        time.sleep(0.05)
    time.sleep(delay)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()


LONG = ["learn-operator", "--wvf", str(WVF), "--composition", "and", "--generations", "150",
        "--population", "50", "--episodes", "10", "--seed", "5", "--checkpoint-every", "5",
        "--no-progress"]


def files(folder: Path) -> dict:
    """A run folder's files but its cost (timing.json; the seconds of summary.json in older
    folders) and its checkpoints."""
    out = {}
    for f in sorted(folder.rglob("*")):
        if not f.is_file() or f.name == "timing.json" or "checkpoints" in f.parts:
            continue
        data = f.read_bytes()
        if f.name == "summary.json":
            data = {k: v for k, v in json.loads(data).items() if "seconds" not in k}
        out[str(f.relative_to(folder))] = data
    return out


def resume_probe() -> str:
    full, part = WORK / "full", WORK / "part"
    cli(*LONG, "--out", str(full))
    kill_after_checkpoint(part)
    cli(*LONG, "--out", str(part))
    return "ok" if files(part) == files(full) else "lost"


def rerun_finished_probe() -> str:
    full = WORK / "full"
    before = {str(f): f.read_bytes() for f in full.rglob("*") if f.is_file()}
    proc = cli(*LONG, "--out", str(full))
    after = {str(f): f.read_bytes() for f in full.rglob("*") if f.is_file()}
    return "ok" if proc.returncode == 0 and before == after else "lost"


def nan(p, *keys):
    node = p
    for k in keys[:-1]:
        node = node[k]
    node[keys[-1]] = float("nan")


PROBES = [
    ("params: neat.population -3", "names neat.population",
     lambda: param_probe("pop", lambda p: p["neat"].update(population=-3), "neat.population")),
    ("params: misspelt key neat.populaton", "names the unknown key",
     lambda: param_probe("typo", lambda p: p["neat"].update(populaton=3), "populaton")),
    ("params: envs.fr9_slip05.slip NaN", "names the key, finite numbers only",
     lambda: param_probe("slip", lambda p: nan(p, "envs", "fr9_slip05", "slip"),
                         "envs.fr9_slip05.slip")),
    ("params: wvf.fr9.levels [0.3, 1.0, NaN]", "names levels[2]",
     lambda: param_probe("lvl", lambda p: p["wvf"]["fr9"].update(levels=[0.3, 1.0, float("nan")]),
                         "wvf.fr9.levels[2]")),
    ("params: wvf.fr9.levels [NaN]", "names levels[0]",
     lambda: param_probe("lvl0", lambda p: p["wvf"]["fr9"].update(levels=[float("nan")]),
                         "wvf.fr9.levels[0]")),
    ("params: experiments.and_optimality.runs [0, 0, 1]", "no repeated runs",
     lambda: param_probe("dup", lambda p: p["experiments"]["and_optimality"].update(
         runs=[0, 0, 1]), "experiments.and_optimality.runs")),
    ("params: wvf.fr9.seeds [0, 1, 1]", "no repeated seeds",
     lambda: param_probe("dupseed", lambda p: p["wvf"]["fr9"].update(seeds=[0, 1, 1]),
                         "wvf.fr9.seeds")),
    ("params: neat.population 1e9", "refused, names the memory limit",
     lambda: param_probe("huge", lambda p: p["neat"].update(population=1_000_000_000),
                         "neat.population")),
    ("params: neat.conn_add_prob 1.5", "names the key and [0, 1]",
     lambda: param_probe("prob", lambda p: p["neat"].update(conn_add_prob=1.5),
                         "conn_add_prob")),
    ("params: boxman.dqn.lr NaN", "names boxman.dqn.lr",
     lambda: param_probe("lr", lambda p: nan(p, "boxman", "dqn", "lr"), "boxman.dqn.lr")),
    ("params: experiments.boxman.approximations true (changes dvc.yaml's shape)",
     "refused until dvc.yaml is regenerated",
     lambda: param_probe("shape", lambda p: p["experiments"]["boxman"].update(
         approximations=True), "stages.dvcgen", dvc_yaml=True)),
    ("params.yaml missing", "names the file",
     lambda: classify(sh(["-m", "stages.claims"], cwd=_empty("noparams")), "params.yaml")),
    ("params.yaml not YAML", "names the file",
     lambda: classify(sh(["-m", "stages.claims"], cwd=_badyaml()), "params.yaml")),
    ("compose: neat.population=abc", "refused before params.yaml is written",
     lambda: _compose_probe("neat.population=abc", "neat.population")),
    ("compose: profile=nope", "lists the profiles",
     lambda: _compose_probe("profile=nope", "smoke")),
    ("stage: --figure F99", "names the allowed ids",
     lambda: classify(sh(["-m", "stages.figures", "--figure", "F99"], cwd=_smoke_dir("fig")),
                      "F99")),
    ("stage: --setting abc on the optimality axis", "names the setting",
     lambda: classify(sh(["-m", "stages.operator", "--experiment", "and_optimality",
                          "--setting", "abc", "--composition", "and", "--run", "0"],
                         cwd=_smoke_dir("set")), "abc")),
    ("stage: operator without its WVF input", "names the missing file",
     lambda: classify(sh(["-m", "stages.operator", "--experiment", "and_optimality",
                          "--setting", "0.3", "--composition", "and", "--run", "0"],
                         cwd=_smoke_dir("nowvf")), "s0.npz")),
    ("cli: learn-operator --population 1000000000", "refused before any work, no folder",
     lambda: classify(cli(*_with(LEARN, "--population", "1000000000"), "--out",
                          str(WORK / "huge")), "population", WORK / "huge")),
    ("cli: learn-operator --checkpoint-every -1", "refused",
     lambda: classify(cli(*LEARN, "--checkpoint-every", "-1", "--out", str(WORK / "ck")),
                      "checkpoint-every", WORK / "ck")),
    ("cli: learn-operator --n-jobs 1000", "capped at the cores with a note",
     lambda: "ok" if "capped" in cli(*LEARN, "--n-jobs", "1000", "--out",
                                     str(WORK / "jobs")).stderr else "silent"),
    ("cli: learn-operator --neat-params with bad JSON", "names the file",
     lambda: classify(cli(*LEARN, "--neat-params", str(_write("bad.json", "{")), "--out",
                          str(WORK / "bj")), "bad.json", WORK / "bj")),
    ("cli: learn-operator --neat-params {conn_add_prob: NaN}", "names the key",
     lambda: classify(cli(*LEARN, "--neat-params", str(_write("nan.json",
                                                              '{"conn_add_prob": NaN}')),
                          "--out", str(WORK / "nj")), "conn_add_prob", WORK / "nj")),
    ("cli: evaluate --wvf random bytes", "names the file, not numpy's pickle text",
     lambda: classify(cli("evaluate", "--wvf", str(_write("rand.npz", os.urandom(4096))),
                          "--composition", "and"), "not a WVF set")),
    ("cli: evaluate --wvf missing file", "names the file",
     lambda: classify(cli("evaluate", "--wvf", str(WORK / "none.npz"), "--composition", "and"),
                      "none.npz")),
    ("cli: evaluate --operator with a garbage genome pickle", "names the genome file",
     lambda: classify(cli("evaluate", "--wvf", str(WVF), "--composition", "and", "--operator",
                          str(damaged_run("g1", lambda d: (d / "genomes/best_03.pkl")
                                          .write_bytes(b"garbage")))), "best_03.pkl")),
    ("cli: evaluate --operator with a deleted genome", "names the genome file",
     lambda: classify(cli("evaluate", "--wvf", str(WVF), "--composition", "and", "--operator",
                          str(damaged_run("g2", lambda d: (d / "genomes/best_01.pkl")
                                          .unlink()))), "best_01.pkl")),
    ("cli: evaluate --operator with a broken summary.json", "names the file",
     lambda: classify(cli("evaluate", "--wvf", str(WVF), "--composition", "and", "--operator",
                          str(damaged_run("g3", lambda d: (d / "summary.json")
                                          .write_text("{")))), "summary.json")),
    ("cli: evaluate --operator boltzmann:abc", "names the operator form",
     lambda: classify(cli("evaluate", "--wvf", str(WVF), "--composition", "and",
                          "--operator", "boltzmann:abc"), "ALPHA")),
    ("cli: learn-operator on a truncated checkpoint", "names the checkpoint",
     lambda: classify(cli(*LEARN, "--checkpoint-every", "2", "--out", str(_truncated_ckpt())),
                      "checkpoint.pkl")),
    ("cli: learn-operator killed (SIGKILL) and run again", "every file as an uninterrupted run",
     resume_probe),
    ("cli: learn-operator rerun on its finished folder", "says complete, changes nothing",
     rerun_finished_probe),
    ("files: permissions of written outputs", "follow the umask (0644), not 0600",
     lambda: "ok" if oct((WORK / "run" / "summary.json").stat().st_mode & 0o777) == "0o644"
     else "silent"),
    # --- issue 43 -------------------------------------------------------------------------
    ("cli: learn-operator, one fitness worker SIGKILLed", "ends within 60 s naming the worker",
     lambda: _worker_kill_probe()),
    ("cli: learn-operator --seed -1", "refused before any work, no folder",
     lambda: classify(cli(*LEARN, "--seed", "-1", "--out", str(WORK / "neg")), "--seed",
                      WORK / "neg")),
    ("cli: evaluate --operator, selection.json deleted", "names the file, no best_00",
     lambda: _evaluate_damaged("s1", lambda d: (d / "selection.json").unlink(),
                               "selection.json")),
    ("cli: evaluate --operator, selection.json garbage", "names the file",
     lambda: _evaluate_damaged("s2", lambda d: (d / "selection.json").write_text("{"),
                               "selection.json")),
    ("cli: evaluate --operator, selection.json names best_99", "names the file and genome",
     lambda: _evaluate_damaged("s3", lambda d: (d / "selection.json").write_text(
         '{"selected": "best_99"}'), "best_99")),
    ("cli: evaluate --composition or with an AND run folder", "names both compositions",
     lambda: classify(cli("evaluate", "--wvf", str(WVF), "--composition", "or", "--operator",
                          str(WORK / "run"), "--episodes", "10"), "not for 'or'")),
    ("cli: evaluate --composition or with a NOT run folder", "names both compositions",
     lambda: classify(cli("evaluate", "--wvf", str(WVF), "--composition", "or", "--operator",
                          str(_not_run()), "--episodes", "10"), "not for 'or'")),
    ("stage: test with selection.json naming best_99", "one line naming the file, exit 2",
     lambda: _test_stage_probe()),
    ("cli: train-wvf --env boxman --slip 0.2", "refused: Boxman has no slip",
     lambda: classify(cli("train-wvf", "--env", "boxman", "--slip", "0.2", "--out",
                          str(WORK / "b.npz")), "--slip", WORK / "b.npz")),
    ("cli: train-wvf (Four Rooms) --convergence-steps 400", "refused: Boxman only",
     lambda: classify(cli("train-wvf", "--convergence-steps", "400", "--out",
                          str(WORK / "c.npz")), "--convergence-steps", WORK / "c.npz")),
    ("cli: learn-operator --neat-params {population: 50}", "refused: --population sets it",
     lambda: classify(cli(*LEARN, "--neat-params", str(_write("pop.json", '{"population": 50}')),
                          "--out", str(WORK / "np")), "population", WORK / "np")),
    ("cli: learn-operator on a finished run of other arguments", "refused, the run unchanged",
     lambda: _other_arguments_probe()),
    ("cli: train-wvf --value-tolerance -1", "refused by the parser",
     lambda: classify(cli("train-wvf", "--convergence", "values", "--value-tolerance", "-1",
                          "--out", str(WORK / "vt.npz")), "--value-tolerance",
                      WORK / "vt.npz")),
    ("cli: train-wvf --out an existing folder", "names --out",
     lambda: classify(cli("train-wvf", "--convergence-episodes", "300", "--out",
                          str(_empty("outdir"))), "--out")),
    ("cli: learn-operator --out an existing file", "names --out",
     lambda: classify(cli(*LEARN, "--out", str(_write("outfile", ""))), "--out")),
    ("cli: train-wvf --out into a read-only folder", "names --out before training",
     lambda: classify(_unprivileged(["-m", "neatcomp.cli", "train-wvf", "--out",
                                     str(_read_only("ro1") / "w.npz")]), "--out")),
    ("stage: claims into a read-only results folder", "names results/, exit 2",
     lambda: _read_only_stage_probe()),
    ("cli: repro --scheduler tcp://127.0.0.1:1", "one line naming the scheduler",
     lambda: classify(sh(["-m", "neatcomp.cli", "repro", "--scheduler", "tcp://127.0.0.1:1"],
                         cwd=_toy_workspace("sched")), "--scheduler")),
    ("repro: neatcomp repro while a plain dvc repro runs", "refused: the workspace is busy",
     lambda: _busy_probe()),
    ("repro: a failing stage's output", "reported once, no Dask 'Compute Failed' log",
     lambda: _dask_noise_probe()),
    ("paper: build SIGKILLed during latexmk", "no private .build folder left in paper/",
     lambda: _killed_paper_probe()),
    ("cli: learn-operator killed and resumed: printed times", "evaluation time <= wall time",
     lambda: _resumed_times_probe()),
    ("params: neat.population 1e9 as YAML reads it (text)", "says why YAML read it as text",
     lambda: _yaml_text_probe()),
    ("params: wvf.value_tolerance -1", "names a one-sided bound without None",
     lambda: _bound_probe()),
    ("store: restore with one stored byte flipped", "names the file, exit != 0, store intact",
     lambda: _corrupt_store_probe()),
]


def _with(args, key, value):
    args = list(args)
    args[args.index(key) + 1] = value
    return args


def _write(name, data) -> Path:
    path = WORK / name
    (path.write_bytes if isinstance(data, bytes) else path.write_text)(data)
    return path


def _empty(name) -> Path:
    folder = WORK / name
    folder.mkdir()
    return folder


def _badyaml() -> Path:
    folder = _empty("badyaml")
    (folder / "params.yaml").write_text("neat: [\n")
    return folder


def _smoke_dir(name) -> Path:
    folder = _empty(f"smoke-{name}")
    (folder / "params.yaml").write_text(yaml.safe_dump(SMOKE))
    return folder


def _compose_probe(override, needle) -> str:
    folder = _empty(f"compose-{override.replace('=', '_')}")
    (folder / "conf").symlink_to(REPO / "conf")
    return classify(sh(["-m", "stages.compose", override], cwd=folder), needle,
                    folder / "params.yaml")


def _truncated_ckpt() -> Path:
    out = WORK / "trunc"
    ckpt = out / "checkpoints" / "checkpoint.pkl"
    ckpt.parent.mkdir(parents=True)
    ckpt.write_bytes(b"\x80\x05garbage")
    return out


def _evaluate_damaged(name, damage, needle) -> str:
    return classify(cli("evaluate", "--wvf", str(WVF), "--composition", "and", "--operator",
                        str(damaged_run(name, damage)), "--episodes", "10"), needle)


def _not_run() -> Path:
    out = WORK / "notrun"
    if not out.exists():
        cli(*_with(LEARN, "--composition", "not"), "--out", str(out))
    return out


def _worker_kill_probe() -> str:
    """A worker of learn-operator --n-jobs 2 killed mid-run: ``ok`` if the command ends
    within 60 s with one line naming the worker (exit 1), ``hang`` if it is still running."""
    import psutil

    proc = subprocess.Popen([sys.executable, "-m", "neatcomp.cli",
                             *_with(LEARN, "--generations", "100000"), "--n-jobs", "2",
                             "--out", str(WORK / "killed")], cwd=WORK,
                            env={**os.environ, "PYTHONPATH": str(REPO)},
                            stderr=subprocess.PIPE, text=True)
    me = psutil.Process(proc.pid)
    deadline = time.time() + 60
    workers = []
    while len(workers) < 2 and time.time() < deadline:
        workers = [c for c in me.children() if c.cmdline() == me.cmdline()]
        time.sleep(0.1)
    time.sleep(1.0)
    os.kill(workers[0].pid, signal.SIGKILL)
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        return "hang"
    lines = err.strip().splitlines()
    ok = proc.returncode == 1 and len(lines) == 1 and str(workers[0].pid) in lines[0]
    return "ok" if ok else "misleading"


def _paths(code: str, cwd: Path) -> dict:
    proc = sh(["-c", f"import json; from stages.common import *; from stages.paths import *; "
                     f"p = load_params(); print(json.dumps({code}))"], cwd=cwd)
    return json.loads(proc.stdout)


def _test_stage_probe() -> str:
    folder = _smoke_dir("teststage")
    where = _paths("[str(experiment_wvf_path(p, 'and_optimality', 0.3, 0)), "
                   "str(operator_dir('and_optimality', 0.3, 'and', 0))]", folder)
    (folder / where[0]).parent.mkdir(parents=True)
    shutil.copy(WVF, folder / where[0])
    shutil.copytree(WORK / "run", folder / where[1])
    (folder / where[1] / "selection.json").write_text('{"selected": "best_99"}')
    return classify(sh(["-m", "stages.test", "--experiment", "and_optimality", "--setting",
                        "0.3"], cwd=folder), "best_99")


def _other_arguments_probe() -> str:
    run = damaged_run("other", lambda d: None)
    before = {str(f): f.read_bytes() for f in run.rglob("*") if f.is_file()}
    proc = cli(*LEARN, "--seed", "7", "--out", str(run))
    after = {str(f): f.read_bytes() for f in run.rglob("*") if f.is_file()}
    if before != after:
        return "silent" if proc.returncode == 0 else "lost"
    return classify(proc, "other arguments")


def _drop_root_override():
    import ctypes

    ctypes.CDLL(None, use_errno=True).prctl(24, 1, 0, 0, 0)  # PR_CAPBSET_DROP DAC_OVERRIDE


def _unprivileged(args, cwd=WORK):
    """``sh`` as a process that obeys file modes even as root."""
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    return subprocess.run([sys.executable, *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=120,
                          preexec_fn=_drop_root_override if os.geteuid() == 0 else None)


def _read_only(name) -> Path:
    folder = _empty(name)
    folder.chmod(0o555)
    return folder


def _read_only_stage_probe() -> str:
    folder = _smoke_dir("rostage")
    (folder / "results").mkdir()
    (folder / "results").chmod(0o555)
    proc = _unprivileged(["-m", "stages.claims"], cwd=folder)
    (folder / "results").chmod(0o755)
    return classify(proc, "results")


def _toy_workspace(name) -> Path:
    """A DVC project the CLI takes for a neatcomp workspace (dvc.yaml, stages/)."""
    folder = _empty(name)
    subprocess.run(["git", "init", "-q"], cwd=folder, check=True)
    sh(["-m", "dvc", "init", "-q"], cwd=folder)
    (folder / "stages").symlink_to(REPO / "stages")
    (folder / "dvc.yaml").write_text(yaml.safe_dump({"stages": {
        "slow": {"cmd": "sleep 30 && echo done > slow.txt", "outs": ["slow.txt"]},
        "bad": {"cmd": "python -c 'raise SystemExit(3)'", "outs": ["bad.txt"]}}}))
    return folder


def _busy_probe() -> str:
    folder = _toy_workspace("busy")
    plain = subprocess.Popen([sys.executable, "-m", "dvc", "repro", "slow"], cwd=folder,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        time.sleep(5)  # past its start: it holds the workspace
        proc = sh(["-m", "neatcomp.cli", "repro", "bad"], cwd=folder)
    finally:
        plain.kill()
        plain.wait()
    return classify(proc, "busy")


def _dask_noise_probe() -> str:
    proc = sh(["-m", "neatcomp.cli", "repro", "bad", "--workers", "1"],
              cwd=_toy_workspace("noise"))
    return "misleading" if "Compute Failed" in proc.stdout + proc.stderr else "ok"


def _killed_paper_probe() -> str:
    bin_dir = _empty("fakebin")
    (bin_dir / "latexmk").write_text("#!/bin/sh\ntouch \"$(dirname \"$0\")/started\"\n"
                                     "exec sleep 60\n")
    (bin_dir / "latexmk").chmod(0o755)
    out, src = WORK / "paperout", _empty("papersrc")
    script = ("from pathlib import Path; from stages.paper import build\n"
              f"build({{'a.tex': 'x'}}, Path({str(src)!r}), Path({str(src)!r}), "
              f"Path({str(out)!r}))")
    proc = subprocess.Popen([sys.executable, "-c", script], cwd=REPO,
                            env={**os.environ, "PYTHONPATH": str(REPO),
                                 "PATH": f"{bin_dir}:{os.environ['PATH']}"})
    deadline = time.time() + 60
    while not (bin_dir / "started").exists() and time.time() < deadline:
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    return "partial" if list(out.glob(".build-*")) else "ok"


def _resumed_times_probe() -> str:
    """Killed late (at 80% of an uninterrupted run's time), then resumed: the printed
    evaluation seconds (of both attempts) against the printed wall seconds."""
    out = WORK / "times"
    if not (WORK / "full" / "timing.json").exists():  # (resume_probe runs it otherwise)
        cli(*LONG, "--out", str(WORK / "full"))
    full = json.loads((WORK / "full" / "timing.json").read_text())["wall_seconds"]
    kill_after_checkpoint(out, delay=0.8 * full)
    proc = cli(*LONG, "--out", str(out))
    import re

    m = re.search(r"; ([\d.]+)s \(evaluation ([\d.]+)s", proc.stdout)
    if not m:
        return "crash" if "Traceback" in proc.stderr else "misleading"
    return "ok" if float(m.group(2)) <= float(m.group(1)) else "misleading"


def _yaml_text_probe() -> str:
    folder = _empty("params-1e9")
    text = yaml.safe_dump(SMOKE).replace("population: 10", "population: 1e9", 1)
    (folder / "params.yaml").write_text(text)
    proc = sh(["-c", "from stages.common import load_params; load_params()"], cwd=folder)
    return classify(proc, "YAML read it as text")


def _bound_probe() -> str:
    folder = _empty("params-bound")
    params = json.loads(json.dumps(SMOKE))
    params["wvf"]["value_tolerance"] = -1.0
    (folder / "params.yaml").write_text(yaml.safe_dump(params))
    proc = sh(["-c", "from stages.common import load_params; load_params()"], cwd=folder)
    outcome = classify(proc, "wvf.value_tolerance")
    return "misleading" if outcome == "clear" and "None" in proc.stderr else outcome


def _corrupt_store_probe() -> str:
    """A fresh clone of REPO with one stored object's byte flipped: ``clear`` if restore
    names the file and exits non-zero, ``lost`` if git then finds the store changed."""
    clone = WORK / "clone"
    subprocess.run(["git", "clone", "-q", "--no-local", str(REPO), str(clone)], check=True)
    for ext in (REPO / "neatcomp" / "operators").glob("_libm*.so"):  # built, not tracked
        shutil.copy(ext, clone / "neatcomp" / "operators")
    lock = yaml.safe_load((clone / "store" / "paper" / "locks" / "pipelines" / "stats" /
                           "dvc.lock").read_text())
    md5 = next(o["md5"] for e in lock["stages"].values() for o in e.get("outs", [])
               if o["path"] == "results/stats/and_optimality.csv")  # the issue's own case
    obj = clone / "store" / "dvc" / "files" / "md5" / md5[:2] / md5[2:]
    data = bytearray(obj.read_bytes())
    data[len(data) // 2] ^= 0xFF
    obj.write_bytes(bytes(data))
    subprocess.run(["git", "update-index", "--refresh", "-q"], cwd=clone, capture_output=True)
    proc = subprocess.run([sys.executable, "-m", "neatcomp.cli", "store", "restore", "paper"],
                          cwd=clone, env={**os.environ, "PYTHONPATH": str(clone)},
                          capture_output=True, text=True, timeout=1800)
    changed = subprocess.run(["git", "status", "--porcelain", "store"], cwd=clone,
                             capture_output=True, text=True).stdout.splitlines()
    rel = str(obj.relative_to(clone))
    if any(not line.endswith(rel) for line in changed) or not obj.exists():
        return "lost"
    named = rel in proc.stdout + proc.stderr and "corrupt" in proc.stdout + proc.stderr
    return "clear" if named and proc.returncode != 0 else "misleading"


def main():
    rows, counts = [], Counter()
    for name, expected, probe in PROBES:
        if ONLY and not any(part in name for part in ONLY):
            continue
        try:
            outcome = probe()
        except Exception as err:  # the probe itself broke: count it as a crash
            outcome = f"crash ({type(err).__name__})"
        counts[outcome.split()[0]] += 1
        rows.append(f"| {name} | {expected} | {outcome} |")
    print(f"Probes of {REPO} ({len(rows)}):\n")
    print("| probe | expected | outcome |\n|---|---|---|")
    print("\n".join(rows))
    print("\n" + ", ".join(f"{k}: {v}" for k, v in sorted(counts.items())))
    shutil.rmtree(WORK, ignore_errors=True)


if __name__ == "__main__":
    main()

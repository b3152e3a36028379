"""Hostile but fair probes of the command line and the stage scripts, as a user would hit
them (issue 13): ``python scripts/probes.py [REPO]`` runs each against the code at REPO
(default: this checkout) and prints one table row per probe with what happened.

Outcomes: ``clear`` (one line naming the key or file, exit 2, nothing written), ``crash``
(a traceback), ``silent`` (bad input accepted), ``misleading`` (an error that does not name
what is wrong), ``partial`` (output left behind by a failure), ``lost`` (a rerun or resume
lost or changed data), ``ok`` (a probe of expected behaviour that behaved).
docs/probes.md holds the table of the last run.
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


def kill_after_checkpoint(out: Path):
    proc = subprocess.Popen([sys.executable, "-m", "neatcomp.cli", *LONG, "--out", str(out)],
                            cwd=WORK, env={**os.environ, "PYTHONPATH": str(REPO)},
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    ckpt = out / "checkpoints" / "checkpoint.pkl"
    deadline = time.time() + 120
    while not ckpt.exists() and time.time() < deadline:
        time.sleep(0.05)
    time.sleep(0.5)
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


def main():
    rows, counts = [], Counter()
    for name, expected, probe in PROBES:
        try:
            outcome = probe()
        except Exception as err:  # the probe itself broke: count it as a crash
            outcome = f"crash ({type(err).__name__})"
        counts[outcome.split()[0]] += 1
        rows.append(f"| {name} | {expected} | {outcome} |")
    print(f"Probes of {REPO} ({len(PROBES)}):\n")
    print("| probe | expected | outcome |\n|---|---|---|")
    print("\n".join(rows))
    print("\n" + ", ".join(f"{k}: {v}" for k, v in sorted(counts.items())))
    shutil.rmtree(WORK, ignore_errors=True)


if __name__ == "__main__":
    main()

"""The smoke profile end to end, shared by the pipeline's test files: built once per test
session (one xdist worker builds it under a file lock, the others wait and copy it), and
the helpers that run commands in a copy of the repository."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[2]
READS = "reads"  # where each stage of the smoke run records the params keys it read
BUILT = ("repo", READS, "repro.out")
"""What a smoke build leaves in its folder: the workspace, its params reads, its output."""


def _env(**extra):
    env = dict(os.environ, **extra)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    env["DVC_NO_ANALYTICS"] = "1"
    env["GIT_AUTHOR_NAME"] = env["GIT_COMMITTER_NAME"] = "neatcomp-test"
    env["GIT_AUTHOR_EMAIL"] = env["GIT_COMMITTER_EMAIL"] = "test@example.invalid"
    return env


def _sh(args, cwd, check=True, timeout=900, **env):
    proc = subprocess.run(args, cwd=cwd, env=_env(**env), capture_output=True, text=True,
                          timeout=timeout)
    if check and proc.returncode != 0:
        raise AssertionError(f"{args} failed ({proc.returncode}):\n{proc.stdout[-4000:]}\n"
                             f"{proc.stderr[-4000:]}")
    return proc


def _copy_repo(dst: Path) -> Path:
    """The tracked files of the working tree (no results, no caches, not the stored results
    of store/ but the stored claims the paper reads), composed as the smoke profile, in a
    fresh git repo with one commit."""
    from stages.store import tracked_copy

    tracked_copy(REPO, dst)
    for so in (REPO / "neatcomp" / "operators").glob("_libm*.so"):
        shutil.copy2(so, dst / "neatcomp" / "operators" / so.name)
    _sh([sys.executable, "-m", "stages.compose", "profile=smoke"], dst)
    _sh(["git", "add", "-A"], dst)
    _sh(["git", "commit", "-qm", "copy"], dst)
    return dst


def _dvc(*args):
    return [sys.executable, "-m", "dvc", *args]


def _ran(out: str) -> list[str]:
    """The stages a `dvc repro` / `dvc exp run` output says it ran, by name (no file)."""
    return [line.split("'")[1].rsplit(":", 1)[-1] for line in out.splitlines()
            if line.startswith("Running stage")]


def _kinds(out: str) -> set[str]:
    return {name.split("@")[0] for name in _ran(out)}


def build_smoke(folder: Path) -> Path:
    """The smoke profile as `make repro` runs the default: `neatcomp repro --workers 2
    --profile smoke` in a fresh copy, folder/repo (its output in folder/repro.out, the
    params each stage read in folder/reads)."""
    repo = _copy_repo(folder / "repo")
    # the profile takes about 5 minutes; the limit is for a hang, not for a busy machine
    proc = _sh([sys.executable, "-m", "neatcomp.cli", "repro", "--workers", "2", "--profile",
                "smoke"], repo, timeout=1800, NEATCOMP_PARAMS_READS=str(folder / READS))
    (folder / "repro.out").write_text(proc.stdout)
    return repo


def copy_built(built: Path, folder: Path) -> Path:
    """A private copy of a smoke build (tests change their workspace)."""
    for name in BUILT:
        src = built / name
        if src.is_dir():
            shutil.copytree(src, folder / name, symlinks=True)
        elif src.exists():
            shutil.copy2(src, folder / name)
    return folder / "repo"


def _outputs(repo: Path) -> dict[str, bytes]:
    """Every result file but what records cost (timings; the paper, whose cost table reads
    them; the headline's CPU-hours) and DVC's .gitignore files (their lines follow the order
    stages finished in)."""
    files = {}
    for top in ("results", "figures"):
        for f in sorted((repo / top).rglob("*")):
            rel = str(f.relative_to(repo))
            if f.is_file() and not rel.startswith("results/timings/") \
                    and f.name not in ("timing.json", ".gitignore"):
                files[rel] = f.read_bytes()
    if "results/headline.json" in files:
        headline = json.loads(files.pop("results/headline.json"))
        files["results/headline.json (without cpu_h)"] = json.dumps(
            {k: v for k, v in headline.items() if k != "cpu_h"}).encode()
    return files


def _leaves(value, prefix: str) -> set[str]:
    """Dotted keys of the values under ``prefix`` (a list is one value)."""
    if isinstance(value, dict):
        return set().union(*(_leaves(v, f"{prefix}.{k}") for k, v in value.items())) \
            if value else set()
    return {prefix}


def _tracked(repo: Path) -> dict[str, set[str]]:
    """Per stage of the dvc.lock files, the params leaves DVC hashes for it."""
    lock = {}
    for path in [repo / "dvc.lock", *sorted(repo.glob("pipelines/*/dvc.lock"))]:
        lock.update(yaml.safe_load(path.read_text())["stages"])
    return {name: set().union(set(), *(_leaves(v, k) for k, v in
                                       spec.get("params", {}).get("params.yaml", {}).items()))
            for name, spec in lock.items()}


def _target(repo: Path, stage: str) -> str:
    """How ``dvc repro`` names the stage ``stage``: PATH/dvc.yaml:NAME below the root."""
    from stages.dvcgen import shard

    path = shard(stage.split("@")[0], yaml.safe_load((repo / "params.yaml").read_text())
                 ["experiments"])
    return stage if path.parent == Path(".") else f"{path}:{stage}"


def _stale(repo: Path, files: list[str] | None = None) -> set[str]:
    """The stages ``dvc status`` lists (in this process: DVC's own API, as the command), of
    the dvc.yaml ``files`` (relative to ``repo``) or of all."""
    from dvc.repo import Repo

    with Repo(str(repo)) as dvc_repo:
        # the API names a stage PATH/dvc.yaml:NAME relative to the current folder
        targets = [str(repo / f) for f in files] if files else None
        return {name.rsplit(":", 1)[-1] for name in dvc_repo.status(targets=targets)}



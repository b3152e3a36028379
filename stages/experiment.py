"""``neatcomp exp run``: what ``dvc exp run -S KEY=VALUE`` does, at ``neatcomp repro``'s speed.

``dvc exp run`` does three things: it composes params.yaml from conf/ with Hydra and the
``-S`` overrides, reproduces the pipeline in the workspace, and commits the result to an
experiment ref. Its executor, after every stage, collects that stage's files anew
(``dvc.stage.utils._get_stage_files``), which asks ``DVCFileSystem.isdvc`` of each dependency
and rebuilds the repository's index for it: the cost per stage grows with the number of
stages, and a run's with its square (treeverse/dvc#8809; ``python -m benchmarks --only
exp`` measures it; docs/dvc-exp-run.md).

Here the same three things are done with DVC's own parts, once each:

1. params.yaml is written by DVC's Hydra composition (``dvc.utils.hydra.compose_and_dump``
   with the repository's ``hydra`` config), byte for byte what ``dvc exp run -S`` writes;
2. the stale stages run with ``neatcomp repro`` (DVC decides what is stale; Dask runs it);
3. the workspace is recorded by ``dvc exp save``: one git commit on an experiment ref (the
   stages are committed already, each by its own ``dvc repro``), which ``dvc exp show``,
   ``dvc exp diff``, ``dvc plots diff`` and ``dvc exp apply`` read like any other.

A plain ``dvc exp run`` of the same params afterwards finds every stage done.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

from neatcomp.io import write_atomic


def hydra_settings(root: Path) -> dict:
    """The repository's ``hydra`` section of .dvc/config; refused unless it is enabled."""
    from dvc.repo import Repo

    with Repo(str(root)) as repo:
        hydra = dict(repo.config.get("hydra", {}))
    if not hydra.get("enabled", False):
        raise ValueError(f"{root}/.dvc/config: hydra is not enabled; `dvc exp run -S` "
                         "would not compose params.yaml from conf/ either")
    return hydra


def write_params(root: Path, overrides: list[str]) -> None:
    """Compose params.yaml from the Hydra config and ``overrides`` as ``dvc exp run -S``
    does (the same function, the same bytes), and replace the file in one step."""
    import tempfile

    from dvc.utils.hydra import compose_and_dump

    root = Path(root).resolve()  # Hydra takes only an absolute config folder
    hydra = hydra_settings(root)
    module = hydra.get("config_module")
    config_dir = None if module else str(root / hydra.get("config_dir", "conf"))
    fd, tmp = tempfile.mkstemp(prefix=".params-", suffix=".yaml", dir=root)
    os.close(fd)
    try:
        compose_and_dump(tmp, config_dir, module, hydra.get("config_name", "config"),
                         str(root / hydra.get("plugins_path", "")), list(overrides))
        write_atomic(root / "params.yaml", Path(tmp).read_bytes())
    finally:
        Path(tmp).unlink(missing_ok=True)


def untracked_lockfiles(root: Path) -> list[str]:
    """The ``dvc.lock`` files in ``root`` that git neither tracks nor ignores, relative to it.

    ``dvc exp save`` commits the root dvc.lock and what git tracks; a fresh clone tracks no
    lockfile, so without these the experiment would hold none of the pipelines' below the
    root (``dvc exp apply`` would leave their stages as the workspace had them), where
    ``dvc exp run``'s executor adds the lockfile of each stage it runs."""
    proc = subprocess.run(["git", "ls-files", "--others", "--exclude-standard", "-z", "--",
                           ":(glob)**/dvc.lock"], cwd=root, capture_output=True, check=True)
    return sorted(p for p in proc.stdout.decode().split("\0") if p)


def save(root: Path, name: str | None = None, stage: str | None = None
         ) -> tuple[str | None, str]:
    """``dvc exp save [--name NAME] STAGE`` in ``root``: (the experiment's name, or None if
    it failed; DVC's output).

    ``dvc exp save`` commits its targets (all stages when none is given) before it commits
    the workspace to the experiment ref. Every stage here was committed by its own ``dvc
    repro`` and the workspace found current, so that first step has nothing to add, and over
    all stages it costs a git-index lookup per output (minutes for the paper profile): one
    stage is named (``stage``: the root dvc.yaml's last), whose commit rewrites its lock
    entry unchanged.

    DVC's git library (dulwich) writes every tracked file it stages as a loose object, even
    one a pack holds already (docs/dvc-exp-run.md, "Recording"): 40,000 files here, store/dvc's,
    and its automatic gc after each of the save's commits repacks all of them (about two
    thirds of the save). So the save runs with dulwich's gc off (``GIT_AUTO_GC=0``), and git's
    own ``git prune-packed`` then deletes the loose copies of what the packs hold: the
    repository's objects are the same, the new ones stay loose as C git leaves them."""
    from stages.parallel import _env

    include = [arg for path in untracked_lockfiles(root) for arg in ("-I", path)]
    cmd = [sys.executable, "-m", "dvc", "exp", "save"] + (["--name", name] if name else []) \
        + include + ([stage] if stage else [])
    proc = subprocess.run(cmd, cwd=root, env=_env(GIT_AUTO_GC="0"), capture_output=True,
                          text=True)
    text = (proc.stdout + proc.stderr).strip()
    subprocess.run(["git", "prune-packed", "--quiet"], cwd=root, check=True)
    if proc.returncode != 0:
        return None, text[-3000:]
    saved = re.search(r"Experiment has been saved as: (\S+)", text)
    return (saved.group(1) if saved else name or ""), text


def check_name(root: Path, name: str) -> None:
    """Refuse, before anything runs, an experiment name that git cannot hold or that an
    experiment of the same baseline (HEAD) already has (what ``dvc exp save`` would refuse
    at the end)."""
    from dvc.repo.experiments.refs import ExpRefInfo

    ok = subprocess.run(["git", "check-ref-format", "--branch", name], cwd=root,
                        capture_output=True)
    if ok.returncode != 0 or "/" in name:
        raise ValueError(f"{name!r} is not a valid experiment name (a git branch name "
                         "without '/')")
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True,
                          text=True, check=True).stdout.strip()
    ref = str(ExpRefInfo(head, name))
    if subprocess.run(["git", "show-ref", "--verify", "--quiet", ref], cwd=root).returncode == 0:
        raise ValueError(f"an experiment named {name!r} exists already on this commit "
                         f"(`dvc exp remove {name}` removes it)")


def exp_run(root: Path, overrides: list[str], name: str | None = None,
            workers: int | None = None, out=sys.stdout) -> int:
    """params.yaml composed with ``overrides``, the stale stages run in parallel, the
    workspace saved as an experiment (a bad ``name`` refused first, ValueError). Exit
    status as ``neatcomp repro``'s."""
    from stages.parallel import repro

    if name is not None:
        check_name(root, name)
    write_params(root, overrides)
    return repro(root, [], workers=workers, out=out, record=True, name=name,
                 label=" ".join(f"-S {o}" for o in overrides))

"""One DVC step of ``neatcomp repro``, in a process of its own: ``python -m stages.dvc_step
--stage STAGE [--force]`` runs one stage of a local run in this workspace; ``python -m
stages.dvc_step --remote NAME [--push] [STAGE ...]`` one remote-mode step in this clone.

A run starts one such process per stage, so this module imports DVC and nothing of
neatcomp: importing stages.parallel would load neatcomp, numpy and gymnasium (about 0.3 s a
stage) for a process that only drives DVC's API.
"""

from __future__ import annotations

import sys
from pathlib import Path

#: DVC's settings for a stage that ``neatcomp repro`` runs: no git. With git, DVC asks it,
#: output by output, whether the output is tracked before writing its .gitignore entry, and
#: its git library (dulwich) reads the whole index each time, store/dvc's 40,000 files
#: included (a default-profile slip test stage: 5.6-6.2 s with git, 5.0-5.6 s without, 3.2 s
#: of it the command). stages.store.ignore_outputs writes those entries for every stage of
#: the run at the end, from one listing of the index.
STAGE_DVC_CONFIG = {"core": {"no_scm": True}}


def dvc_errors(step) -> int:
    """Exit status of ``step()`` (a DVC API call) as the ``dvc`` command gives it: 0, or 1
    with DVC's error and its causes on one line of stderr, as ``dvc`` prints them."""
    from dvc.exceptions import DvcException
    from dvc.logger import setup

    setup()
    try:
        step()
    except DvcException as err:
        causes, cause = [str(err)], err.__cause__
        while cause is not None:
            causes.append(str(cause))
            cause = cause.__cause__
        print("ERROR: " + ": ".join(causes), file=sys.stderr)
        return 1
    return 0


def reproduce_stage(root: Path, stage: str, force: bool = False) -> int:
    """``dvc --wait-for-lock repro --single-item [--force] STAGE`` in ``root`` with
    STAGE_DVC_CONFIG; the exit status, and DVC's output as the command prints it."""
    from dvc.repo import Repo

    def step():
        with Repo(str(root), config=STAGE_DVC_CONFIG, _wait_for_lock=True) as repo:
            repo.reproduce(stage, single_item=True, force=force)

    return dvc_errors(step)


def reproduce_from_remote(root: Path, remote: str, targets: list[str], push: bool) -> int:
    """``dvc repro`` of ``targets`` (all if none) in ``root`` with the run-cache and outputs
    pulled from the DVC remote ``remote`` (what ``dvc repro --pull`` does with the default
    remote), then, if ``push``, ``dvc push --run-cache`` to it."""
    from dvc.repo import Repo

    def step():
        with Repo(str(root), remote=remote, _wait_for_lock=True) as repo:
            repo.reproduce(targets or None, pull=True)
            if push:
                repo.push(remote=remote, run_cache=True)

    return dvc_errors(step)


def main(argv=None) -> int:
    import argparse

    ap = argparse.ArgumentParser(prog="python -m stages.dvc_step")
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--stage")
    mode.add_argument("--remote")
    ap.add_argument("--force", action="store_true")
    ap.add_argument("--push", action="store_true")
    ap.add_argument("targets", nargs="*")
    args = ap.parse_args(argv)
    if args.stage is not None:
        if args.targets or args.push:
            ap.error("--stage runs one stage: no targets, no --push")
        return reproduce_stage(Path.cwd(), args.stage, args.force)
    return reproduce_from_remote(Path.cwd(), args.remote, args.targets, args.push)


if __name__ == "__main__":
    sys.exit(main())

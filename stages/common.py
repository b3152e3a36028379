"""What the stage scripts share: validated params (recording what each stage reads), the
params-dependent parts of the layout, atomic writes. Paths themselves live in stages.paths.
"""

from __future__ import annotations

import argparse
import atexit
import json
import os
import shutil
import sys
from collections.abc import Mapping
from pathlib import Path

import yaml

from neatcomp.config import Params, ParamsError, validate_params
from neatcomp.hyper import SAMPLING_MODES
from neatcomp.io import RunFolderError, WorkerLost, write_atomic
from neatcomp.wvf.store import WVFFormatError
from stages import paths
from stages.shape import shape_changes

# When set, each stage process writes the params keys it read to $READS_DIR/<stage>.json
# (the stage named by $STAGE_ENV, which stages.timed sets): the pipeline's tracking test
# compares them with what dvc.yaml declares for the stage.
READS_DIR = "NEATCOMP_PARAMS_READS"
STAGE_ENV = "NEATCOMP_STAGE"
N_JOBS_ENV = "NEATCOMP_N_JOBS"  # overrides execution.n_jobs (set by neatcomp repro)


class RecordingMapping(Mapping):
    """A read-only view of nested params that notes the dotted key of every value read
    (a list counts as one value). Listing keys or testing membership reads nothing."""

    def __init__(self, data: Mapping, log: set, prefix: str = ""):
        self._data, self._log, self._prefix = data, log, prefix

    def __getitem__(self, key):
        value = self._data[key]
        name = f"{self._prefix}{key}"
        if isinstance(value, Mapping):
            return RecordingMapping(value, self._log, name + ".")
        self._log.add(name)
        return value

    def __iter__(self):
        return iter(self._data)

    def __len__(self):
        return len(self._data)

    def __contains__(self, key):
        return key in self._data


def load_params(path=paths.PARAMS) -> Params:
    """Validated params; a bad key ends the stage with its message and exit status 2."""
    try:
        with open(path) as f:
            raw = yaml.safe_load(f)
        validate_params(raw)
    except OSError as err:
        print(f"params error: {path}: cannot read it ({err.strerror}); write it with "
              "`python -m stages.compose`", file=sys.stderr)
        raise SystemExit(2) from err
    except yaml.YAMLError as err:
        where = getattr(err, "problem_mark", None)
        line = f" (line {where.line + 1})" if where else ""
        print(f"params error: {path}: not valid YAML{line}", file=sys.stderr)
        raise SystemExit(2) from err
    except ParamsError as err:
        print(f"params error: {err}", file=sys.stderr)
        raise SystemExit(2) from err
    n_jobs = os.environ.get(N_JOBS_ENV)
    if n_jobs:  # set by neatcomp repro so that stages x NEAT workers fit the cores
        raw["execution"]["n_jobs"] = int(n_jobs)
    dvc_yaml = Path(path).with_name("dvc.yaml")
    changed = shape_changes(raw, dvc_yaml.read_text()) if dvc_yaml.exists() else []
    if changed:
        print(f"params error: {', '.join(changed)}: these change the pipeline's shape, which "
              "dvc.yaml was written for; run `python -m stages.dvcgen` first", file=sys.stderr)
        raise SystemExit(2)
    reads_dir = os.environ.get(READS_DIR)
    if not reads_dir:
        return Params(raw)
    log: set[str] = set()
    stage = os.environ.get(STAGE_ENV, Path(sys.argv[0]).stem)
    atexit.register(lambda: write_json(Path(reads_dir) / f"{stage}.json", sorted(log)))
    return Params(RecordingMapping(raw, log))


def main(stage, **options) -> None:
    """The entry point of every stage script: ``main(stage, env=str, level=float)`` parses
    ``--env E --level L`` (all required), loads and validates params.yaml and calls
    ``stage(params, env=E, level=L)``."""
    parser = argparse.ArgumentParser()
    for name, kind in options.items():
        parser.add_argument(f"--{name}", type=kind, required=True)
    args = vars(parser.parse_args())
    params = load_params()
    for folder in (paths.RESULTS, paths.FIGURES, paths.PAPER):  # before any long computation
        if folder.is_dir() and not os.access(folder, os.W_OK | os.X_OK):
            print(f"error: {folder}/: not writable; the stages write their outputs there",
                  file=sys.stderr)
            raise SystemExit(2)
    try:
        stage(params, **args)
    except (WVFFormatError, RunFolderError) as err:  # a bad input file: one line, exit 2
        print(f"error: {err}", file=sys.stderr)
        raise SystemExit(2) from err
    except PermissionError as err:  # a read-only folder below those
        print(f"error: {err.filename}: cannot write it ({err.strerror})", file=sys.stderr)
        raise SystemExit(2) from err
    except WorkerLost as err:  # not the input's fault: exit status 1
        print(f"error: stage {os.environ.get(STAGE_ENV, Path(sys.argv[0]).stem)}: {err}",
              file=sys.stderr)
        raise SystemExit(1) from err


def fresh_dir(path: Path) -> Path:
    """Empty ``path`` before a stage writes its folder output there, so that what a killed
    earlier attempt left (one seed's network, half a run folder) never mixes with the new
    output, whoever starts the stage (DVC empties outputs itself)."""
    shutil.rmtree(path, ignore_errors=True)
    return path


def write_text(path, text: str) -> None:
    write_atomic(path, text.encode())


def write_json(path, obj) -> None:
    write_text(path, json.dumps(obj, indent=2))


def parse_setting(params: Params, experiment: str, text: str):
    """A setting from the command line: a WVF level (a number) on the optimality axis, an
    env key on the env axis, a sampling mode on the sampling axis. Whether it is one of the
    experiment's settings is for dvc.yaml to say: a stage reads only its own setting."""
    axis = params.experiments[experiment].axis
    if axis == "sampling" and text not in SAMPLING_MODES:
        print(f"--setting: got {text!r}; allowed: a sampling mode, one of {list(SAMPLING_MODES)}",
              file=sys.stderr)
        raise SystemExit(2)
    if axis != "optimality":
        return text
    try:
        return float(text)
    except ValueError as err:
        print(f"--setting: got {text!r}; allowed: an optimality level (a number)",
              file=sys.stderr)
        raise SystemExit(2) from err


def experiment_wvf_path(params: Params, experiment: str, setting, run: int) -> Path:
    exp = params.experiments[experiment]
    level = exp.level if exp.axis == "sampling" else None
    return paths.experiment_wvf(exp.axis, exp.env, setting, run, level)


def fitness_curve_wvf_path(params: Params) -> Path:
    """The optimal set the fitness-curve run (F2, F3, F13) evolves on: its env's first."""
    return paths.optimal_wvf_path(params.fitness_curve.env, params.wvf_optimal_seeds[0])


def transfer_wvf_path(params: Params, run: int) -> Path:
    """The Boxman WVF set transfer run ``run`` works on."""
    seeds = params.boxman.seeds
    return paths.wvf_path("boxman", params.transfer.level, seeds[run % len(seeds)])


def transfer_source_dir(params: Params, run: int) -> Path:
    """The Four Rooms AND run folder transfer run ``run`` takes its operators from."""
    src = params.transfer.source
    return paths.operator_dir(src.experiment, src.setting, "and", run)

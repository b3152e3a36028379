"""What the stage scripts share: validated params, the file layout of results, atomic writes.

The library knows no paths; this module is the only place that does.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import yaml

from neatcomp.config import Params, ParamsError, validate_params
from neatcomp.io import write_atomic

RESULTS = Path("results")
FIGURES = Path("figures")


def load_params(path="params.yaml") -> Params:
    """Validated params; a bad key ends the stage with its message and exit status 2."""
    with open(path) as f:
        raw = yaml.safe_load(f)
    try:
        return validate_params(raw)
    except ParamsError as err:
        print(f"params error: {err}", file=sys.stderr)
        raise SystemExit(2) from err


def setting_name(setting) -> str:
    return str(setting)


def convergence_path(env: str) -> Path:
    return RESULTS / "convergence" / f"{env}.json"


def wvf_level_dir(env: str, level) -> Path:
    return RESULTS / "wvf" / env / f"p{level}"


def wvf_path(env: str, level, seed: int) -> Path:
    return wvf_level_dir(env, level) / f"s{seed}.npz"


def exact_wvf_path(env: str) -> Path:
    return RESULTS / "wvf_exact" / f"{env}.npz"


def experiment_wvf_path(params: Params, experiment: str, setting, run: int) -> Path:
    exp = params.experiments[experiment]
    if exp.axis == "optimality":
        return wvf_path(exp.env, setting, run)
    return exact_wvf_path(setting)


def operator_dir(experiment: str, setting, composition: str, run: int) -> Path:
    return RESULTS / "operators" / experiment / setting_name(setting) / composition / f"run{run}"


def test_dir(experiment: str, setting) -> Path:
    return RESULTS / "tests" / experiment / setting_name(setting)


def test_csv(experiment: str, setting, run: int) -> Path:
    return test_dir(experiment, setting) / f"run{run}.csv"


def timing_path(stage: str) -> Path:
    """Where ``stages.timed`` records the cost of one stage (its name as in dvc.lock)."""
    return RESULTS / "timings" / f"{stage}.json"


def write_text(path, text: str) -> None:
    write_atomic(path, text.encode())


def write_json(path, obj) -> None:
    write_text(path, json.dumps(obj, indent=2))


def boxman_convergence_path() -> Path:
    return RESULTS / "convergence" / "boxman.json"


def boxman_nets_dir(level) -> Path:
    return RESULTS / "boxman" / "nets" / f"p{level}"


def boxman_checkpoint(level, seed: int) -> Path:
    return boxman_nets_dir(level) / f"s{seed}.pt"


def transfer_wvf_path(params: Params, run: int) -> Path:
    """The Boxman WVF set transfer run ``run`` works on."""
    seeds = params.boxman["seeds"]
    return wvf_path("boxman", params.transfer["level"], seeds[run % len(seeds)])


def transfer_source_dir(params: Params, run: int) -> Path:
    """The Four Rooms AND run folder transfer run ``run`` takes its operators from."""
    src = params.transfer["source"]
    return operator_dir(src["experiment"], src["setting"], "and", run)


def transfer_dir(kind: str, run: int) -> Path:
    return RESULTS / "transfer" / kind / f"run{run}"

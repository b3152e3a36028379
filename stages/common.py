"""Helpers shared by the stage scripts: reading params.yaml and writing JSON atomically."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

import yaml


def load_params(path="params.yaml") -> dict:
    with open(path) as f:
        return yaml.safe_load(f)


def write_json(path, obj) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w") as f:
            json.dump(obj, f, indent=2)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def env_config(params: dict, env: str) -> dict:
    if env not in params["envs"]:
        raise SystemExit(f"envs: unknown env key {env!r}; allowed: {sorted(params['envs'])}")
    return {"env": "fourrooms", **params["envs"][env]}

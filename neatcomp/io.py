"""File output: atomic writes (a temporary file in the same folder, then a rename, so an
interrupted writer never leaves a half-written file behind) and dvclive loggers."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def write_atomic(path, data: bytes) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def dvclive_logger(path):
    """A dvclive logger under ``path`` without git or DVC-experiment side effects."""
    from dvclive import Live

    return Live(dir=str(path), save_dvc_exp=False, dvcyaml=None, report=None)

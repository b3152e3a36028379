"""The stored form of a world-value-function set (spec S13) and its validation.

An ``.npz`` holds ``q`` float (T, S, G, A), ``desired`` bool (T, G) with the Qmin and Qmax
rows included, ``goals`` int (G,), and ``meta``: a JSON string with the environment config,
training episodes, seed and per-task quality.
"""

from __future__ import annotations

import io
import json
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from neatcomp.io import write_atomic
from neatcomp.provenance import versions
from neatcomp.tasks import Compositions, base_rows, bound_rows, compositions


class WVFFormatError(ValueError):
    """A stored WVF set is corrupt or does not match what it is used with."""


@dataclass
class WVFSet:
    """World value functions of a set of tasks.

    Attributes:
        q: (T, S, G, A) Q-bar values.
        desired: (T, G) desired goals of each task; one all-False and one all-True row.
        goals: (G,) state index of each goal.
        meta: free-form metadata (env config, episodes, seed, quality, ...).
    """

    q: np.ndarray
    desired: np.ndarray
    goals: np.ndarray
    meta: dict = field(default_factory=dict)

    def __post_init__(self):
        self.q = np.asarray(self.q, dtype=np.float64)
        self.desired = np.asarray(self.desired, dtype=bool)
        self.goals = np.asarray(self.goals, dtype=np.int64)
        validate_arrays(self.q, self.desired, self.goals)

    @property
    def base(self) -> np.ndarray:
        """Row indices of the base tasks."""
        return base_rows(self.desired)

    @property
    def bounds(self) -> tuple[int, int]:
        """Row indices of Qmin and Qmax."""
        return bound_rows(self.desired)

    def compositions(self, kind: str) -> Compositions:
        """Compositions of ``kind`` with operands as row indices into :attr:`q`."""
        base = self.base
        comps = compositions(kind, self.desired[base])
        return Compositions(kind, base[comps.operands], comps.target)

    def save(self, path) -> None:
        """Write atomically (a temporary file, then a rename) and byte for byte
        reproducibly: numpy's own ``savez`` stamps the current time into the zip. The
        metadata gains the package versions that computed the set, unless it has them."""
        meta = {"versions": versions(), **self.meta}
        arrays = {"q": self.q, "desired": self.desired, "goals": self.goals,
                  "meta": np.array(json.dumps(meta, sort_keys=True))}
        buf = io.BytesIO()
        with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
            for name, arr in arrays.items():
                info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
                info.compress_type = zipfile.ZIP_DEFLATED
                with zf.open(info, "w", force_zip64=True) as member:
                    np.lib.format.write_array(member, np.asanyarray(arr), allow_pickle=False)
        write_atomic(path, buf.getvalue())

    @classmethod
    def load(cls, path) -> WVFSet:
        path = Path(path)
        if not path.is_file():
            raise WVFFormatError(f"{path}: no such WVF file")
        with open(path, "rb") as f:
            if f.read(4) != b"PK\x03\x04":
                raise WVFFormatError(f"{path}: not a WVF set (not an .npz archive of arrays)")
        try:
            with np.load(path, allow_pickle=False) as data:
                missing = {"q", "desired", "goals"} - set(data.files)
                if missing:
                    raise WVFFormatError(f"{path}: not a WVF set, missing arrays {sorted(missing)}")
                q, desired, goals = data["q"], data["desired"], data["goals"]
                meta = json.loads(str(data["meta"])) if "meta" in data.files else {}
        except WVFFormatError:
            raise
        except (OSError, ValueError, zipfile.BadZipFile, json.JSONDecodeError, EOFError) as err:
            raise WVFFormatError(f"{path}: corrupt or unreadable WVF file ({err})") from err
        try:
            return cls(q=q, desired=desired, goals=goals, meta=meta)
        except WVFFormatError as err:
            raise WVFFormatError(f"{path}: {err}") from err

    def check_matches(self, model) -> None:
        """Raise :class:`WVFFormatError` unless this set fits ``model`` (a TabularModel)."""
        T, S, G, A = self.q.shape
        if (S, A) != (model.n_states, model.n_actions):
            raise WVFFormatError(f"WVF set has {S} states and {A} actions, the environment "
                                 f"{model.n_states} and {model.n_actions}")
        if not np.array_equal(self.goals, model.goals):
            raise WVFFormatError(f"WVF goals {self.goals.tolist()} differ from the environment's "
                                 f"{model.goals.tolist()}")


def validate_arrays(q: np.ndarray, desired: np.ndarray, goals: np.ndarray) -> None:
    if q.ndim != 4:
        raise WVFFormatError(f"q must have shape (T, S, G, A), got {q.shape}")
    T, S, G, A = q.shape
    if desired.shape != (T, G):
        raise WVFFormatError(f"desired must have shape (T, G) = {(T, G)}, got {desired.shape}")
    if goals.shape != (G,):
        raise WVFFormatError(f"goals must have shape (G,) = {(G,)}, got {goals.shape}")
    if not np.all(np.isfinite(q)):
        raise WVFFormatError("q contains NaN or infinite values")
    if np.any((goals < 0) | (goals >= S)) or len(set(goals.tolist())) != G:
        raise WVFFormatError("goals must be distinct state indices in [0, S)")
    try:
        bound_rows(desired)
    except ValueError as err:
        raise WVFFormatError(str(err)) from err


def load_with_model(path):
    """A stored WVF set and the exact model of the environment its metadata names.

    Raises :class:`WVFFormatError` when the metadata has no env config or the set does not
    fit the rebuilt environment.
    """
    from neatcomp.envs import make_env
    from neatcomp.mdp import tabular_model

    wvf = WVFSet.load(path)
    if "env" not in wvf.meta:
        raise WVFFormatError(f"{path}: metadata has no 'env' config; cannot rebuild the "
                             "environment")
    model = tabular_model(make_env(wvf.meta["env"]))
    wvf.check_matches(model)
    return wvf, model

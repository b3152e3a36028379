"""The environment is the locked one: every installed distribution matches constraints.txt."""

import re
from importlib.metadata import distributions
from pathlib import Path

import numpy as np

from neatcomp.provenance import versions
from neatcomp.wvf.store import WVFSet

REPO = Path(__file__).resolve().parents[1]
# Installer tooling and the project itself are not part of the lock.
UNLOCKED = {"pip", "setuptools", "wheel", "neatcomp"}


def _norm(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def _lock() -> dict[str, str]:
    pins = {}
    for line in (REPO / "constraints.txt").read_text().splitlines():
        line = line.split("#")[0].strip()
        if line:
            name, sep, ver = line.partition("==")
            assert sep, f"constraints.txt: {line!r} is not an exact pin (name==version)"
            pins[_norm(name)] = ver
    return pins


def test_every_installed_distribution_is_pinned_at_its_version():
    pins = _lock()
    installed = {_norm(d.metadata["Name"]): d.version for d in distributions()}
    unpinned = sorted(set(installed) - set(pins) - UNLOCKED)
    assert not unpinned, f"installed but not in constraints.txt (run make lock): {unpinned}"
    # torch's CPU wheel carries a local label (2.13.0+cpu); the pin names the release.
    differ = {n: (installed[n], v) for n, v in pins.items()
              if n in installed and installed[n].split("+")[0] != v}
    assert not differ, f"installed vs locked versions differ: {differ}"
    assert {"numpy", "scipy", "neat-python", "dvc", "torch"} <= set(pins)


def test_stored_wvf_sets_record_the_versions_that_computed_them(tmp_path):
    q = np.zeros((2, 3, 1, 2))
    WVFSet(q, [[False], [True]], [0], meta={"env": {}}).save(tmp_path / "w.npz")
    meta = WVFSet.load(tmp_path / "w.npz").meta
    assert meta["versions"] == versions()
    assert meta["versions"]["neat-python"].startswith("2.0")

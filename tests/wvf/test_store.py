import json

import numpy as np
import pytest

from neatcomp.envs.fourrooms import FourRoomsEnv
from neatcomp.mdp import tabular_model
from neatcomp.provenance import versions
from neatcomp.wvf import WVFFormatError, WVFSet


def test_roundtrip_s13_format(vi9, tmp_path):
    _, wvf = vi9
    path = tmp_path / "w.npz"
    wvf.save(path)
    with np.load(path) as raw:
        assert raw["q"].dtype.kind == "f" and raw["q"].shape == (8, 40, 4, 5)
        assert raw["desired"].dtype == bool and raw["desired"].shape == (8, 4)
        assert raw["goals"].dtype.kind == "i" and raw["goals"].tolist() == [0, 34, 5, 39]
        assert json.loads(str(raw["meta"]))["env"]["layout"] == "9x9"
    back = WVFSet.load(path)
    assert np.array_equal(back.q, wvf.q) and back.meta == {"versions": versions(), **wvf.meta}
    assert back.bounds == (6, 7)
    assert list(tmp_path.iterdir()) == [path]  # no temporary left behind


def test_corrupt_file(tmp_path):
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"this is not a zip file")
    with pytest.raises(WVFFormatError, match="corrupt"):
        WVFSet.load(bad)


def test_missing_arrays(tmp_path):
    path = tmp_path / "partial.npz"
    np.savez(path, q=np.zeros((2, 3, 1, 5)))
    with pytest.raises(WVFFormatError, match="missing arrays"):
        WVFSet.load(path)


@pytest.mark.parametrize("change,match", [
    (lambda d: d.update(desired=d["desired"][:, :3]), "desired must have shape"),
    (lambda d: d.update(desired=np.ones_like(d["desired"])), "all-False"),
    (lambda d: d.update(goals=np.array([0, 0, 5, 39])), "distinct"),
    (lambda d: d["q"].__setitem__((0, 0, 0, 0), np.nan), "NaN"),
])
def test_invalid_contents(vi9, tmp_path, change, match):
    _, wvf = vi9
    arrays = {"q": wvf.q.copy(), "desired": wvf.desired.copy(), "goals": wvf.goals.copy()}
    change(arrays)
    path = tmp_path / "x.npz"
    np.savez(path, **arrays)
    with pytest.raises(WVFFormatError, match=match):
        WVFSet.load(path)


def test_mismatched_environment(vi9):
    _, wvf = vi9
    with pytest.raises(WVFFormatError, match="states"):
        wvf.check_matches(tabular_model(FourRoomsEnv(layout="13x13")))


def test_save_is_byte_for_byte_reproducible(vi9, tmp_path):
    import time

    _, wvf = vi9
    wvf.save(tmp_path / "a.npz")
    time.sleep(1.1)  # a zip that stamped the time would differ now
    wvf.save(tmp_path / "b.npz")
    assert (tmp_path / "a.npz").read_bytes() == (tmp_path / "b.npz").read_bytes()
    back = WVFSet.load(tmp_path / "b.npz")
    assert np.array_equal(back.q, wvf.q)

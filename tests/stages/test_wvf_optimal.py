"""Stage wvf_optimal: the sets the experiments on the env axis and F2/F3 call optimal."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import yaml

from neatcomp.envs import make_env
from neatcomp.wvf import WVFSet
from neatcomp.wvf.protocol import exact_set
from stages.compose import compose

ROOT = Path(__file__).resolve().parents[2]


def _stage(tmp_path, env="fr9_nonviable", **wvf):
    params = compose(["profile=smoke"], ROOT / "conf")
    params["wvf"].update(wvf)
    (tmp_path / "params.yaml").write_text(yaml.safe_dump(params))
    return subprocess.run([sys.executable, "-m", "stages.wvf_optimal", "--env", env],
                          cwd=tmp_path, env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"},
                          capture_output=True, text=True), params


def test_exact_sets_are_value_iteration_for_every_seed(tmp_path):
    proc, params = _stage(tmp_path, optimal_wvfs="exact")
    assert proc.returncode == 0, proc.stderr
    exact = exact_set(make_env(params["envs"]["fr9_nonviable"]))
    out = tmp_path / "results" / "wvf_optimal" / "fr9_nonviable"
    assert sorted(p.name for p in out.iterdir()) == ["s0.npz", "s1.npz"]
    for seed in (0, 1):
        wvf = WVFSet.load(out / f"s{seed}.npz")
        assert np.array_equal(wvf.q, exact.q) and wvf.meta["seed"] == seed


def test_learned_sets_are_trained_to_the_measured_n(tmp_path):
    proc, _ = _stage(tmp_path, optimal_wvfs="learned", learner="reference")
    assert proc.returncode == 0, proc.stderr
    out = tmp_path / "results" / "wvf_optimal" / "fr9_nonviable"
    conv = json.loads((out / "convergence.json").read_text())
    assert conv["n"] > 0 and conv["learner"] == "reference"
    sets = [WVFSet.load(out / f"s{seed}.npz") for seed in (0, 1)]
    assert all(w.meta["episodes"] == conv["n"] and w.meta["source"] == "q-learning"
               for w in sets)
    assert not np.array_equal(sets[0].q, sets[1].q)  # each seed its own run


def test_a_budget_that_does_not_reach_n_fails_naming_it_and_writes_nothing(tmp_path):
    # today's scheme never gets the values of the goals it avoids right
    proc, _ = _stage(tmp_path, optimal_wvfs="learned", learner="today", convergence="values")
    assert proc.returncode != 0
    assert "convergence.max_episodes.fr9_nonviable" in proc.stderr
    assert not (tmp_path / "results").exists()


def test_under_slip_the_sets_are_trained_to_policy_n(tmp_path):
    # composition does not last under noise (docs/choices.md): the record says what N counted
    proc, _ = _stage(tmp_path, env="fr9_slip05", optimal_wvfs="learned", learner="reference",
                     convergence="composition")
    assert proc.returncode == 0, proc.stderr
    out = tmp_path / "results" / "wvf_optimal" / "fr9_slip05"
    conv = json.loads((out / "convergence.json").read_text())
    assert conv["definition"] == "policy" and conv["n"] > 0 and conv["env"]["slip"] == 0.05
    assert WVFSet.load(out / "s1.npz").meta["episodes"] == conv["n"]

"""Params validation of the Boxman section (the tabular sections are covered end to end in
tests/stages/test_pipeline.py)."""

from pathlib import Path

import pytest
import yaml

from neatcomp.config import ParamsError, validate_params

PROFILES = Path(__file__).resolve().parents[1] / "conf" / "profile"


@pytest.mark.parametrize("profile", ["smoke", "default", "paper"])
def test_profiles_validate(profile):
    p = validate_params(yaml.safe_load((PROFILES / f"{profile}.yaml").read_text()))
    assert p.boxman["levels"] and p.boxman["dqn"].batch_size >= 1


@pytest.mark.parametrize("change,needle", [
    (lambda b: b["dqn"].update(lr=-1.0), "boxman.dqn.lr"),
    (lambda b: b["dqn"].update(batchsize=3), "batchsize"),
    (lambda b: b["dqn"].update(lr="3e-4"), "boxman.dqn.lr"),
    (lambda b: b["convergence"].update(tolerance=2), "boxman.convergence.tolerance"),
    (lambda b: b["convergence"].update(if_not_converged="ignore"),
     "boxman.convergence.if_not_converged"),
    (lambda b: b.update(levels=[0.0]), "boxman.levels[0]"),
    (lambda b: b.update(seeds=[]), "boxman.seeds"),
])
def test_bad_boxman_params_name_the_key(change, needle):
    p = yaml.safe_load((PROFILES / "smoke.yaml").read_text())
    change(p["boxman"])
    with pytest.raises(ParamsError, match=needle.replace("[", r"\[").replace("]", r"\]")):
        validate_params(p)

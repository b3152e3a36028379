"""Every stage's cost is recorded by stages.timed, and dvc.yaml is what its generator writes."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _timed(tmp_path, *args):
    env = {"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"}
    return subprocess.run([sys.executable, "-m", "stages.timed", *args], cwd=tmp_path, env=env,
                          capture_output=True, text=True)


def test_success_writes_the_record(tmp_path):
    # stages.compose with an override list is a real stage-side module that needs no results.
    (tmp_path / "conf").symlink_to(ROOT / "conf")
    proc = _timed(tmp_path, "compose_check", "stages.compose", "profile=smoke")
    assert proc.returncode == 0, proc.stderr
    record = json.loads((tmp_path / "results/timings/compose_check.json").read_text())
    assert record["stage"] == "compose_check"
    assert record["seconds"] > 0 and record["cpu_seconds"] > 0
    assert "profile_name: smoke" in (tmp_path / "params.yaml").read_text()


def test_failure_passes_the_status_and_writes_nothing(tmp_path):
    (tmp_path / "params.yaml").symlink_to(ROOT / "params.yaml")
    proc = _timed(tmp_path, "figure_F99", "stages.figures", "--figure", "F99")
    assert proc.returncode == 2
    assert "unknown id 'F99'" in proc.stderr
    assert not (tmp_path / "results").exists()


def test_bad_usage(tmp_path):
    assert _timed(tmp_path, "only_a_name").returncode == 2
    assert _timed(tmp_path, "name", "os.system", "true").returncode == 2


def test_every_stage_is_timed():
    dvc_repo = pytest.importorskip("dvc.repo")
    stages = dvc_repo.Repo(str(ROOT)).index.stages
    assert len(stages) > 50
    assert len({stage.name for stage in stages}) == len(stages)  # unique over the files
    for stage in stages:
        assert Path(stage.wdir) == ROOT  # every dvc.yaml's stages run in the root
        if stage.name in ("paper", "code"):  # the paper cannot report its own cost (it
            continue  # prints its time); the code fingerprints cost nothing
        assert stage.cmd.startswith(f"exec python -m stages.timed {stage.name} stages."), \
            stage.cmd
        outs = [str(out.def_path) for out in stage.outs]
        assert f"results/timings/{stage.name}.json" in outs


def test_paper_stage_tracks_every_param_section():
    import yaml

    dvc = yaml.safe_load((ROOT / "dvc.yaml").read_text())
    params = yaml.safe_load((ROOT / "params.yaml").read_text())
    assert set(dvc["stages"]["paper"]["params"]) == set(params) - {"execution"}


def test_a_stage_starts_from_an_empty_output_folder(vi9, tmp_path):
    """What a killed attempt left in a stage's output folder is gone after the stage ran."""
    import yaml

    from stages.compose import compose

    params = compose(["profile=smoke"], ROOT / "conf")
    (tmp_path / "params.yaml").write_text(yaml.safe_dump(params))
    _, wvf = vi9
    wvf.save(tmp_path / "results/wvf/fr9/p0.3/s0.npz")
    out = tmp_path / "results/operators/and_optimality/0.3/and/run0"
    out.mkdir(parents=True)
    (out / "left_by_a_kill.pkl").write_bytes(b"half")
    proc = _timed(tmp_path, "operator_x", "stages.operator", "--experiment", "and_optimality",
                  "--setting", "0.3", "--composition", "and", "--run", "0")
    assert proc.returncode == 0, proc.stderr
    assert not (out / "left_by_a_kill.pkl").exists()
    assert (out / "summary.json").exists()

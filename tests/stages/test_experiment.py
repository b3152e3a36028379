"""neatcomp exp run on a toy Hydra project: the experiment `dvc exp run -S` would record."""

import io
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from stages.experiment import check_name, exp_run, write_params
from tests.stages.exps import experiments


def _sh(repo, *args, check=True):
    proc = subprocess.run(list(args), cwd=repo, capture_output=True, text=True,
                          env=dict(os.environ, DVC_NO_ANALYTICS="1"))
    if check:
        assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc


def _dvc(repo, *args, check=True):
    return _sh(repo, sys.executable, "-m", "dvc", *args, check=check)


WRITE = ("python -c \"import json, yaml; p = yaml.safe_load(open('params.yaml')); "
         "json.dump({{'{key}': p['{param}'] * 10}}, open('{out}', 'w'))\"")


def _toy(tmp_path: Path) -> Path:
    """A committed DVC project whose params.yaml Hydra composes from conf/ (x, y, and a
    group ``size`` as the pipeline's profiles are), two stages and a metrics file."""
    repo = tmp_path / "toy"
    (repo / "conf" / "size").mkdir(parents=True)
    (repo / "out").mkdir()
    (repo / "out" / ".gitkeep").touch()
    (repo / "conf" / "config.yaml").write_text("defaults:\n  - size: small\n  - _self_\nx: 1\n"
                                               "y: 2\n")
    (repo / "conf" / "size" / "small.yaml").write_text("# @package _global_\nz: 3\n")
    (repo / "conf" / "size" / "large.yaml").write_text("# @package _global_\nz: 30\n")
    _sh(repo, "git", "init", "-q")
    _sh(repo, "git", "config", "user.email", "t@localhost")
    _sh(repo, "git", "config", "user.name", "t")
    _dvc(repo, "init", "-q")
    _dvc(repo, "config", "hydra.enabled", "true")
    stages = {
        "a": {"cmd": WRITE.format(key="a", param="x", out="out/a.json"), "params": ["x"],
              "outs": ["out/a.json"]},
        "b": {"cmd": WRITE.format(key="b", param="z", out="out/m.json"), "params": ["z"],
              "deps": ["out/a.json"], "metrics": [{"out/m.json": {"cache": False}}]},
    }
    (repo / "dvc.yaml").write_text(yaml.safe_dump({"stages": stages}))
    write_params(repo, [])
    _dvc(repo, "repro", "-q")
    _sh(repo, "git", "add", "-A")
    _sh(repo, "git", "commit", "-qm", "toy")
    return repo


def _experiments(repo) -> dict:
    return experiments(_dvc(repo, "exp", "show", "--json").stdout)


def _clean(repo) -> bool:
    out = _dvc(repo, "status").stdout
    return "changed" not in out and "new" not in out and "modified" not in out


def test_exp_run_records_what_dvc_exp_run_records_and_applies_cleanly(tmp_path):
    repo = _toy(tmp_path)
    twin = tmp_path / "twin"
    shutil.copytree(repo, twin, symlinks=True)
    # dvc's own composition, in a copy: the same params.yaml bytes as ours
    _dvc(twin, "exp", "run", "-S", "x=4", "-S", "size=large", "--name", "plain")
    out = io.StringIO()
    assert exp_run(repo, ["x=4", "size=large"], name="fast", workers=2, out=out) == 0, \
        out.getvalue()
    assert "2 stages to run" in out.getvalue() and "recorded as experiment fast" \
        in out.getvalue(), out.getvalue()
    assert (repo / "params.yaml").read_bytes() == (twin / "params.yaml").read_bytes()
    # a plain `dvc exp run` of the same params after it runs nothing and records the same
    plain = _dvc(repo, "exp", "run", "-S", "x=4", "-S", "size=large", "--name", "plain")
    assert "Running stage" not in plain.stdout, plain.stdout
    exps = _experiments(repo)
    assert exps["fast"] == exps["plain"] == _experiments(twin)["plain"], exps
    assert exps["fast"]["metrics"]["out/m.json"] == {"b": 300}
    assert exps["fast"]["params"]["params.yaml"]["x"] == 4
    # applied on a workspace moved elsewhere, it restores its params and results exactly
    _sh(repo, "git", "checkout", "-q", "--", ".")
    _dvc(repo, "checkout", "-q", "--force")
    assert yaml.safe_load((repo / "params.yaml").read_text())["x"] == 1
    _dvc(repo, "exp", "apply", "fast")
    assert yaml.safe_load((repo / "params.yaml").read_text())["z"] == 30
    assert json.loads((repo / "out" / "m.json").read_text()) == {"b": 300}
    assert _clean(repo), _dvc(repo, "status").stdout
    # nothing stale: recorded again without running anything
    out = io.StringIO()
    assert exp_run(repo, ["x=4", "size=large"], name="again", out=out) == 0, out.getvalue()
    assert "0 stages to run" in out.getvalue()
    assert _experiments(repo)["again"] == exps["fast"]


def test_a_taken_or_invalid_name_is_refused_before_anything_runs(tmp_path):
    repo = _toy(tmp_path)
    assert exp_run(repo, ["x=2"], name="one", out=io.StringIO()) == 0
    before = (repo / "params.yaml").read_bytes()
    with pytest.raises(ValueError, match="exists already"):
        exp_run(repo, ["x=3"], name="one", out=io.StringIO())
    with pytest.raises(ValueError, match="not a valid experiment name"):
        check_name(repo, "a b")
    assert (repo / "params.yaml").read_bytes() == before  # refused before params changed


def _fresh_clone_toy(tmp_path: Path) -> Path:
    """A committed Hydra project as a fresh clone of this repository is: a second pipeline in
    a subfolder (as pipelines/*/dvc.yaml), reached through the root stage that reads its
    output, and no lockfile or output committed (git tracks none of them here); every output
    cached, as the project's are."""
    repo = tmp_path / "clone"
    (repo / "conf").mkdir(parents=True)
    (repo / "sub").mkdir()
    (repo / "conf" / "config.yaml").write_text("x: 1\nz: 2\n")
    _sh(repo, "git", "init", "-q")
    _sh(repo, "git", "config", "user.email", "t@localhost")
    _sh(repo, "git", "config", "user.name", "t")
    _dvc(repo, "init", "-q")
    _dvc(repo, "config", "hydra.enabled", "true")
    sub = {"b": {"cmd": WRITE.format(key="b", param="x", out="b.json").replace(
        "'params.yaml'", "'../params.yaml'"), "params": [{"../params.yaml": ["x"]}],
        "outs": ["b.json"]}}
    (repo / "sub" / "dvc.yaml").write_text(yaml.safe_dump({"stages": sub}))
    root = {"m": {"cmd": WRITE.format(key="m", param="z", out="m.json"), "params": ["z"],
                  "deps": ["sub/b.json"], "metrics": ["m.json"]}}  # cached, as ours are
    (repo / "dvc.yaml").write_text(yaml.safe_dump({"stages": root}))
    write_params(repo, [])
    _sh(repo, "git", "add", "-A")
    _sh(repo, "git", "commit", "-qm", "clone")
    return repo


def _tree(repo, name) -> dict[str, str]:
    """The experiment's files and their blobs, bar DVC's own argument file for it."""
    ref = _sh(repo, "git", "for-each-ref", "--format=%(refname)",
              f"refs/exps/*/*/{name}").stdout.split()
    assert len(ref) == 1, ref
    rows = _sh(repo, "git", "ls-tree", "-r", ref[0]).stdout.splitlines()
    return {row.split("\t")[1]: row.split()[2] for row in rows
            if row.split("\t")[1] != ".dvc/tmp/repro.dat"}


def test_an_experiment_of_a_fresh_clone_holds_every_pipelines_lockfile(tmp_path):
    repo = _fresh_clone_toy(tmp_path)
    twin = tmp_path / "twin"
    shutil.copytree(repo, twin, symlinks=True)
    _dvc(twin, "exp", "run", "-S", "x=4", "--name", "plain")
    out = io.StringIO()
    assert exp_run(repo, ["x=4"], name="fast", workers=1, out=out) == 0, out.getvalue()
    fast = _tree(repo, "fast")
    assert "sub/dvc.lock" in fast and "dvc.lock" in fast, sorted(fast)
    assert fast == _tree(twin, "plain")  # the files dvc exp run records, byte for byte
    # applied after another experiment, both pipelines are back at its state
    assert exp_run(repo, ["x=5"], name="other", workers=1, out=io.StringIO()) == 0
    assert json.loads((repo / "sub" / "b.json").read_text()) == {"b": 50}
    _dvc(repo, "exp", "apply", "fast")
    assert json.loads((repo / "sub" / "b.json").read_text()) == {"b": 40}
    assert (repo / "sub" / "dvc.lock").read_bytes() == (twin / "sub" / "dvc.lock").read_bytes()
    assert _clean(repo), _dvc(repo, "status").stdout


def _loose_objects(repo) -> dict:
    rows = _sh(repo, "git", "count-objects", "-v").stdout.splitlines()
    return {k: int(v) for k, v in (row.split(": ") for row in rows)}


def test_recording_leaves_no_loose_copy_of_a_packed_object(tmp_path):
    """dulwich writes every tracked file it stages as a loose object, packed or not; the
    save deletes those copies (git prune-packed), so a repository of many tracked files
    (store/dvc) is not left with one loose object per file, nor repacked whole."""
    repo = _toy(tmp_path)
    (repo / "many").mkdir()
    for i in range(300):
        (repo / "many" / f"f{i}").write_text(f"{i}\n")
    _sh(repo, "git", "add", "many")
    _sh(repo, "git", "commit", "-qm", "many")
    _sh(repo, "git", "gc", "-q")
    assert _loose_objects(repo)["count"] == 0
    assert exp_run(repo, ["x=3"], name="packed", out=io.StringIO()) == 0
    after = _loose_objects(repo)
    assert after["prune-packable"] == 0 and after["count"] < 50, after
    assert after["packs"] == 1
    assert _experiments(repo)["packed"]["params"]["params.yaml"]["x"] == 3

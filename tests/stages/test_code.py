"""Code fingerprints (stages.code): one code dependency per stage, with the staleness of
one dependency per file."""

import hashlib
import json
import shutil
from pathlib import Path

import yaml

from stages import code, dvcgen, paths
from stages.store import fingerprinted

REPO = Path(__file__).resolve().parents[2]


def _tree(tmp_path) -> Path:
    root = tmp_path / "repo"
    for package in code.PACKAGES:
        shutil.copytree(REPO / package, root / package,
                        ignore=shutil.ignore_patterns("__pycache__", "*.so"))
    return root


def test_a_fingerprint_names_every_file_its_script_runs_with_its_md5():
    fp = json.loads(code.fingerprint("stages.stats"))
    assert fp["module"] == "stages.stats"
    assert list(fp["files"]) == code.code_deps("stages.stats")
    assert {"stages/stats.py", "neatcomp/stats.py", "neatcomp/config.py",
            "stages/__init__.py", "neatcomp/__init__.py"} <= set(fp["files"])
    for f, md5 in fp["files"].items():
        assert md5 == hashlib.md5((REPO / f).read_bytes()).hexdigest()
    # lazily imported modules count; a C helper by its source
    assert "neatcomp/operators/_libm.c" in code.code_deps("stages.operator")


def test_a_change_to_a_file_changes_exactly_the_fingerprints_of_the_scripts_that_run_it(
        tmp_path):
    root = _tree(tmp_path)
    modules = sorted({m for m in (f"stages.{p.stem}" for p in (REPO / "stages").glob("*.py"))
                      if m in _dvc_modules()})
    before = {m: code.fingerprint(m, root) for m in modules}

    def changed():
        return [m for m in modules if code.fingerprint(m, root) != before[m]]

    assert changed() == []
    for path in ("neatcomp/verdicts.py", "neatcomp/operators/approx.py", "stages/stats.py"):
        target = root / path
        text = target.read_text()
        target.write_text(text + "\n# a change\n")
        runs_it = sorted(m for m in modules if path in code.code_deps(m, root))
        assert runs_it and changed() == runs_it, path
        for m in runs_it:
            assert code.changed_files(before[m], code.fingerprint(m, root)) == [path]
        target.write_text(text)
        assert changed() == []


def _dvc_modules() -> set[str]:
    spec = yaml.safe_load((REPO / "dvc.yaml").read_text())["stages"][code.STAGE]
    return set(spec["cmd"].split()[4:])


def test_each_stage_depends_on_its_scripts_fingerprint_and_the_code_stage_on_each_file():
    texts = dvcgen.render(yaml.safe_load((REPO / "params.yaml").read_text()))
    docs = {p: yaml.safe_load(t)["stages"] for p, t in texts.items()}
    stages = {name: spec.get("do", spec) for doc in docs.values() for name, spec in doc.items()}
    code_stage = stages.pop(code.STAGE)
    assert code.STAGE in docs[dvcgen.DVC_YAML]
    modules = code_stage["cmd"].split()[4:]
    assert code_stage["outs"] == [str(paths.code_fingerprint(m)) for m in modules]
    used = set()
    for name, spec in stages.items():
        script = next(w for w in spec["cmd"].split() if w.startswith("stages.")
                      and w != "stages.timed")
        used.add(script)
        fps = [d for d in spec["deps"] if fingerprinted(d)]
        assert fps == [str(paths.code_fingerprint(script))], name
        assert not [d for d in spec["deps"] if d.endswith(".py")], name
    assert sorted(used) == modules
    files = sorted({f for m in [*modules, "stages.code"] for f in code.code_deps(m)})
    assert code_stage["deps"] == files


def test_the_code_stage_refuses_what_is_not_a_stage_script(capsys):
    assert code.main([]) == 2
    assert code.main(["neatcomp.config"]) == 2
    assert code.main(["stages.nothing_here"]) == 2
    assert "usage: python -m stages.code" in capsys.readouterr().err


def test_fingerprinted_paths():
    assert fingerprinted("results/code/stages.stats.json") == "stages.stats"
    assert fingerprinted("results/stats/and.csv") is None
    assert fingerprinted("results/code/stages.stats.csv") is None

"""The store end to end on the smoke profile: save, restore in a fresh clone, a partial
and a corrupt store, the check and the re-record (stages/store.py)."""

import io
import json
import shutil
import sys
from pathlib import Path

import pytest
import yaml

from stages.pipeline import FIGURE_IDS
from tests.stages.smoke import _copy_repo, _dvc, _outputs, _sh, _stale


@pytest.fixture(autouse=True)
def _dvc_logs_to_live_streams():
    """These tests run DVC in this process. Its log handlers keep the stream they were set up
    with; in a worker that ran other files first that can be a finished test's captured
    stream, closed (behind colorama's wrapper), and DVC raises when it logs a warning to it.
    Point every handler at the process's own stderr (pytest still captures it by fd)."""
    import logging

    from dvc.logger import LoggerHandler

    loggers = [lg for lg in logging.root.manager.loggerDict.values()
               if isinstance(lg, logging.Logger)]
    for lg in loggers:
        for handler in lg.handlers:
            if isinstance(handler, LoggerHandler):  # DVC's, not pytest's own capture
                handler.stream = sys.__stderr__  # not setStream: it flushes the closed one


@pytest.fixture(scope="module")
def stored(smoke_repo, tmp_path_factory):
    """The smoke run stored as the paper profile is (`neatcomp store save smoke`) in a store
    of its own: (a copy of the run's workspace, the store's folder, save's report)."""
    from stages import store

    base = tmp_path_factory.mktemp("stored")
    ws = base / "run"
    shutil.copytree(smoke_repo, ws, symlinks=True)
    _point_store(ws, base / "store")
    report = store.save(ws, "smoke", base / "store")
    return ws, base / "store", report


def _point_store(repo: Path, folder: Path) -> None:
    _sh(_dvc("remote", "modify", "--local", "store", "url", str(folder / "dvc")), repo)


@pytest.mark.slow
def test_a_stored_run_restores_in_a_fresh_clone_with_nothing_to_run(stored, tmp_path):
    from stages import store

    ws, folder, report = stored
    assert report.counts() == {"stored": len(report.state)}, report.why
    assert report.complete() == [*FIGURE_IDS, "paper"]
    records = folder / "smoke"
    assert json.loads((records / "figures.json").read_text())["incomplete"] == []
    # its claims are stored for papers to set beside their own, byte for byte
    assert (folder / "claims" / "smoke.json").read_bytes() == \
        (ws / "results" / "claims.json").read_bytes()
    costs = json.loads((records / "costs.json").read_text())
    assert costs and all(k.endswith("/timing.json") for k in costs)
    fresh = _copy_repo(tmp_path)
    _point_store(fresh, folder)
    again = store.restore(fresh, "smoke", folder)
    assert again.counts() == report.counts()
    assert _outputs(fresh) == _outputs(ws)
    assert (fresh / "paper" / "main.pdf").read_bytes() == (ws / "paper" / "main.pdf").read_bytes()
    for rel in costs:  # what the NEAT runs cost is back (DVC does not store it)
        assert (fresh / rel).read_text() == costs[rel] == (ws / rel).read_text()
    assert sorted((fresh / "results" / "timings").glob("*.json")) != []
    assert _stale(fresh) == set()
    out = _sh(_dvc("exp", "run", "-S", "profile=smoke"), fresh).stdout
    assert "Running stage" not in out
    # git ignores the restored outputs as it does those of a run (DVC's .gitignore files)
    untracked = [line for line in _sh(["git", "status", "--porcelain", "--untracked-files=all",
                                       "results", "figures", "paper"], fresh).stdout.splitlines()
                 if not line.endswith("/.gitignore")]
    assert untracked == [], untracked[:10]


@pytest.mark.slow
def test_a_partial_store_restores_what_it_holds_and_names_the_rest(stored, tmp_path):
    """As after a batch of a profile's run: some stages have no stored lock entry, so DVC
    has no hash for their outputs; restore pulls the rest and names what is missing."""
    from stages import store

    ws, folder, _ = stored
    part = tmp_path / "store"
    shutil.copytree(folder, part)
    locks = store.records_dir("smoke", part) / "locks"
    for lockfile, name in [(locks / "pipelines" / "figures" / "dvc.lock", "figure_F1"),
                           (locks / "dvc.lock", "paper")]:
        lock = yaml.safe_load(lockfile.read_text())
        del lock["stages"][name]
        lockfile.write_text(yaml.safe_dump(lock, sort_keys=False))
    fresh = _copy_repo(tmp_path / "fresh")
    _point_store(fresh, part)
    report = store.restore(fresh, "smoke", part)
    missing = {s.rsplit(":", 1)[-1] for s, st in report.state.items() if st != "stored"}
    # the headline sums every stage's timing record, so it reads the figures too
    assert missing == {"figure_F1", "headline", "paper"}, missing
    assert report.incomplete() == ["F1", "paper"]
    assert not (fresh / "figures" / "F1.png").exists()
    assert (fresh / "figures" / "F2.png").read_bytes() == (ws / "figures" / "F2.png").read_bytes()
    assert _stale(fresh) == {"figure_F1", "headline", "paper"}


@pytest.mark.slow
def test_a_corrupt_stored_file_is_named_and_the_store_left_as_it_is(stored, tmp_path):
    """One byte flipped in a stored figure and in a file of a stored folder: restore names
    both with their outputs, restores neither, exits 1, and deletes nothing in the store."""
    from stages import store

    ws, folder, _ = stored
    part = tmp_path / "store"
    shutil.copytree(folder, part)
    locks = store._load_locks(store.records_dir("smoke", part))
    f1 = next(o for o in locks["pipelines/figures/dvc.lock"]["figure_F1"]["outs"]
              if o["path"].endswith(".png"))
    objects = part / "dvc" / "files" / "md5"
    fc = next(o for o in locks["dvc.lock"]["fitness_curve"]["outs"]
              if o["md5"].endswith(".dir"))
    manifest = json.loads((objects / fc["md5"][:2] / fc["md5"][2:]).read_text())
    inner = next(e for e in manifest if e["relpath"] == "history.csv")
    flipped = {}
    for md5, output in [(f1["md5"], "figures/F1.png"),
                        (inner["md5"], f"{fc['path']}/history.csv")]:
        obj = objects / md5[:2] / md5[2:]
        data = bytearray(obj.read_bytes())
        data[len(data) // 2] ^= 0xFF
        obj.write_bytes(bytes(data))
        flipped[str(obj)] = output
    before = {p: p.read_bytes() for p in part.rglob("*") if p.is_file()}
    fresh = _copy_repo(tmp_path / "fresh")
    _point_store(fresh, part)
    report = store.restore(fresh, "smoke", part)
    assert report.corrupt == flipped
    assert {p: p.read_bytes() for p in part.rglob("*") if p.is_file()} == before
    assert not (fresh / "figures" / "F1.png").exists()
    assert {"F1", "F2", "paper"} <= set(report.incomplete())
    addr = {a.rsplit(":", 1)[-1]: a for a in report.state}
    assert report.why[addr["figure_F1"]] == "a stored file of figures/F1.png is corrupt"
    assert report.why[addr["fitness_curve"]] == f"a stored file of {fc['path']} is corrupt"
    text = store.summary(report, "smoke")
    for obj, output in flipped.items():
        assert f"corrupt: {obj} (its bytes do not hash to its name), which holds {output}; " \
            "not restored, the store left as it is" in text
    proc = _sh([sys.executable, "-m", "neatcomp.cli", "store", "restore", "smoke", "--store",
                str(part)], fresh, check=False)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert {p: p.read_bytes() for p in part.rglob("*") if p.is_file()} == before
    assert not list((fresh / ".dvc" / "tmp").glob("store-*"))  # its sound copy is gone
    # With only the figure's object corrupt, --build recomputes what it held, and says so
    inner_obj = next(o for o, out in flipped.items() if out.endswith("history.csv"))
    shutil.copy2(folder / Path(inner_obj).relative_to(part), inner_obj)
    before = {p: p.read_bytes() for p in part.rglob("*") if p.is_file()}
    proc = _sh([sys.executable, "-m", "neatcomp.cli", "store", "restore", "smoke", "--store",
                str(part), "--build"], fresh, check=False)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "recomputed what 1 corrupt stored file held; the store is as it was" in proc.stdout
    assert (fresh / "figures" / "F1.png").read_bytes() == (ws / "figures" / "F1.png").read_bytes()
    assert {p: p.read_bytes() for p in part.rglob("*") if p.is_file()} == before


@pytest.mark.slow
def test_the_store_check_names_what_a_change_makes_stale(stored, tmp_path):
    from stages import store

    ws, folder, _ = stored
    work = tmp_path / "w"
    shutil.copytree(ws, work, symlinks=True)
    odb = store.remote_odb(work)
    records = store.records_dir("smoke", folder)
    stats = work / "stages" / "stats.py"
    stats.write_text(stats.read_text() + "\n# a change\n")
    report = store.check(work, records, odb)
    stale = {s.rsplit(":", 1)[-1] for s, st in report.state.items() if st == "stale"}
    # the claims stage counts units as the statistics do (stages.stats.units); the code
    # stage reads every file, and the others' fingerprints name the file that changed
    assert {s.split("@")[0] for s in stale} == {"code", "stats", "stats_boxman_pool",
                                                 "stats_transfer", "claims"}, stale
    why = {report.why[s] for s in report.state if report.state[s] == "stale"}
    assert why == {"stages/stats.py differs from what it ran with"}
    assert "F4" in report.incomplete() and "F1" in report.complete()
    stats.write_text(stats.read_text().removesuffix("\n# a change\n"))
    params = yaml.safe_load((work / "params.yaml").read_text())
    params["testing"]["episodes"] += 1
    (work / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    report = store.check(work, records, odb)
    stale = {s.rsplit(":", 1)[-1].split("@")[0] for s, st in report.state.items()
             if st == "stale"}
    assert {"test_and_optimality", "test_nonviable"} <= stale, stale  # and all that read it
    whys = {report.why[s] for s in report.state if report.state[s] == "stale"}
    assert "param testing.episodes differs from what it ran with" in whys
    assert all(w.startswith("param testing") for w in whys), whys  # or the whole "testing"
    shutil.copy2(ws / "params.yaml", work / "params.yaml")
    lock = store._load_locks(records)["pipelines/figures/dvc.lock"]
    md5 = next(o["md5"] for o in lock["figure_F1"]["outs"] if not o["md5"].endswith(".dir"))
    remote = Path(odb.path)
    shelf = tmp_path / "shelf"
    shutil.move(remote / md5[:2] / md5[2:], shelf)
    try:
        report = store.check(work, records, odb)
    finally:
        shutil.move(shelf, remote / md5[:2] / md5[2:])
    f1 = next(a for a in report.state if a.rsplit(":", 1)[-1] == "figure_F1")
    assert report.state[f1] == "stale"
    assert report.why[f1].startswith("the remote lacks files of figures/F1")
    assert report.incomplete() == ["F1", "paper"]


@pytest.mark.slow
def test_rerecord_keeps_results_only_when_a_sample_rerun_gives_the_same_bytes(stored,
                                                                           tmp_path):
    """A change that computes the same is re-recorded from a sample of each stale kind,
    while a new experiment's stages are not stored yet (here or_plateau's, taken out of the
    records): the stages that read them cannot rerun without them and wait, as stored. A
    change that computes something else is refused until it is named as meant to change."""
    from stages import store

    ws, folder, _ = stored
    shutil.copytree(folder, tmp_path / "store")
    folder = tmp_path / "store"
    work = _copy_repo(tmp_path / "w")
    _point_store(work, folder)
    records = store.records_dir("smoke", folder)
    or_lock = records / "locks" / "pipelines" / "or_plateau" / "dvc.lock"
    or_lock_bytes = or_lock.read_bytes()
    or_lock.unlink()
    figures = work / "stages" / "figures.py"
    figures.write_text(figures.read_text() + "\n# a change that computes the same\n")
    _sh(["git", "commit", "-qam", "same"], work)
    out = io.StringIO()
    assert store.rerecord(work, "smoke", per_kind=1, store=folder, out=out) == 0, out.getvalue()
    assert "read stages not stored yet and wait for them" in out.getvalue()
    report = store.check_profile(work, "smoke", folder)
    missing = [s for s, st in report.state.items() if st == "missing"]
    stale = {s.rsplit(":", 1)[-1] for s, st in report.state.items() if st == "stale"}
    assert missing and all(s.startswith("pipelines/or_plateau/") for s in missing), missing
    # what reads or_plateau's runs waits: its statistics, F7 (OR under the thesis protocol)
    # and F16 (every experiment); every other figure was proven the same and re-recorded
    assert stale == {"stats@or_plateau", "figure_F7", "figure_F16"}, stale
    assert report.state[next(s for s in report.state if s.endswith("figure_F1"))] == "stored"
    # the new experiment stored (its records back; the store kept its files): the figures
    # that waited are stale for their code; or_plateau's statistics, whose code did not
    # change, waited only for their inputs and are current again
    or_lock.parent.mkdir(parents=True, exist_ok=True)
    or_lock.write_bytes(or_lock_bytes)
    report = store.check_profile(work, "smoke", folder)
    stale = {s.rsplit(":", 1)[-1] for s, st in report.state.items() if st != "stored"}
    assert stale == {"figure_F7", "figure_F16"}, report.why
    # a change that computes something else: the sample shows it, nothing is re-recorded
    before = {p: p.read_bytes() for p in sorted(records.rglob("*")) if p.is_file()}
    head = work / "stages" / "headline.py"
    text = head.read_text()
    assert text.count("Each figure's headline number") == 1
    head.write_text(text.replace("Each figure's headline number", "Each headline number"))
    _sh(["git", "commit", "-qam", "different"], work)
    assert store.rerecord(work, "smoke", per_kind=1, store=folder) == 1
    after = {p: p.read_bytes() for p in sorted(records.rglob("*")) if p.is_file()}
    assert after == before
    # named as meant to change, the headline and what follows it (the paper) are rebuilt
    # and stored anew once the sample of the rest (the stages that waited among it) is
    # proven the same
    out = io.StringIO()
    assert store.rerecord(work, "smoke", per_kind=1, store=folder, rebuild=("headline",),
                          out=out) == 0, out.getvalue()
    # (the paper reads the headline's numbers: it reruns, stale or not)
    assert "rebuilt 2 stages with their new outputs: headline, paper" in out.getvalue()
    report = store.check_profile(work, "smoke", folder)
    assert report.counts() == {"stored": len(report.state)}, report.why
    assert "Each headline number" in (work / "results" / "headline.txt").read_text()
    with pytest.raises(store.StoreError, match="no stale stage of that kind"):
        store.rerecord(work, "smoke", per_kind=1, store=folder, rebuild=("claims",))


@pytest.mark.slow
def test_rerecord_reruns_a_sampled_stage_after_those_it_depends_on(stored, monkeypatch):
    """A sample holds stages of several kinds, some upstream of others: run side by side,
    DVC's locks refused one (the paper profile's re-record lost test_large beside
    operator_large). The rerun waits for what it needs in DVC's graph."""
    from dvc.repo import Repo

    from stages import parallel, store

    ws, _, _ = stored
    with Repo(str(ws)) as repo:
        addr = {st.name: parallel.address(st, ws) for st in repo.index.graph}
    wvf, op, test = (addr["wvf_fr9@0.3"], addr["operator_and_optimality@0.3-and-0"],
                     addr["test_and_optimality@0.3"])
    seen = {}

    def execute(root, the_plan, client, n_jobs=1, out=None, remote=None):
        seen["plan"] = the_plan
        return parallel.Summary()

    monkeypatch.setattr(parallel, "execute", execute)
    store._rerun(ws, [test, wvf, op], 2, io.StringIO())
    the_plan = seen["plan"]
    assert the_plan.stages == [wvf, op, test] and the_plan.force
    assert the_plan.after == {wvf: [], op: [wvf], test: sorted([op, wvf])}


def test_a_restore_ignores_outputs_as_dvc_does_and_refuses_a_tracked_one(tmp_path):
    """The restore's .gitignore entries (one listing of git's index) are those DVC's own
    ``Stage.ignore_outs`` writes, and an output git tracks is refused as DVC refuses it."""
    import subprocess

    from dvc.output import OutputAlreadyTrackedError
    from dvc.repo import Repo

    from stages import store

    def toy(where: Path) -> Path:
        where.mkdir()
        _sh(["git", "init", "-q"], where)
        _sh(_dvc("init", "-q"), where)
        (where / "dvc.yaml").write_text(yaml.safe_dump({"stages": {
            "a": {"cmd": "true", "outs": ["results/a/x.json", "results/a/folder"]},
            "b": {"cmd": "true", "outs": ["results/b.csv", {"plain.txt": {"cache": False}}]},
        }}))
        (where / "results" / "a").mkdir(parents=True)
        return where

    ours, dvcs = toy(tmp_path / "ours"), toy(tmp_path / "dvc")
    store.ignore_outputs(ours)
    with Repo(str(dvcs)) as repo, repo.scm_context(quiet=True):
        for stage in repo.index.stages:
            stage.ignore_outs()

    def ignores(repo: Path) -> dict:
        return {str(p.relative_to(repo)): p.read_text() for p in sorted(repo.rglob(".gitignore"))
                if ".dvc" not in p.parts}

    assert ignores(ours) == ignores(dvcs)
    assert set(ignores(ours)) == {"results/.gitignore", "results/a/.gitignore"}
    assert "plain.txt" not in "".join(ignores(ours).values())  # uncached: git keeps it
    (ours / "results" / "b.csv").write_text("tracked\n")
    subprocess.run(["git", "add", "-f", "results/b.csv"], cwd=ours, check=True)
    with pytest.raises(OutputAlreadyTrackedError):
        store.ignore_outputs(ours)

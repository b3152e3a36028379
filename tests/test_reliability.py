"""Issue 43's cases in the library and the stage scripts: a lost worker, a run folder's
choice and composition, a finished run under other arguments, the messages of bad params,
read-only outputs and a killed paper build. (The command line's cases are in test_cli.py,
the store's in tests/stages/test_store.py.)"""

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import psutil
import pytest
import yaml

from neatcomp.evolve import NEATParams, learn_and_save, run_neat
from neatcomp.fitness import OperatorProblem
from neatcomp.hyper import ParamsError, check_float, check_int
from neatcomp.io import WorkerLost
from neatcomp.operators.registry import parse_operator, selected_operator
from neatcomp.runfolder import RunFolderError

REPO = Path(__file__).resolve().parents[1]


def problem(vi, kind="and", **kw):
    model, wvf = vi
    return OperatorProblem(model, wvf.q, wvf.compositions(kind), wvf.bounds, kind,
                           episodes=5, seed=3, **kw)


@pytest.fixture(scope="module")
def runs(vi9, tmp_path_factory):
    """Finished run folders of an AND and a NOT operator."""
    root = tmp_path_factory.mktemp("runs")
    for kind in ("and", "not"):
        learn_and_save(problem(vi9, kind), NEATParams(population=10, generations=2), 3,
                       root / kind, validation_episodes=20)
    return root


def _copy(runs, tmp_path, kind="and"):
    shutil.copytree(runs / kind, tmp_path / kind)
    return tmp_path / kind


# --- a fitness worker killed mid-run ---------------------------------------------------------
class _KillAWorker:
    """A listener that SIGKILLs one fitness worker after the first generation."""

    def __init__(self):
        self.killed = None

    def __call__(self, row):
        if self.killed is None:
            me = psutil.Process()
            worker = [c for c in me.children() if c.cmdline() == me.cmdline()][0]
            self.killed = worker.pid
            os.kill(worker.pid, signal.SIGKILL)


def test_a_killed_fitness_worker_ends_the_run_at_once_naming_it(vi9, tmp_path):
    killer = _KillAWorker()
    start = time.monotonic()
    with pytest.raises(WorkerLost) as err:
        run_neat(problem(vi9), NEATParams(population=20, generations=30), 3,
                 config_path=tmp_path / "c.ini", n_jobs=2, listeners=[killer])
    assert time.monotonic() - start < 60
    # the pool notices the death on its own thread: on a busy machine a generation or two
    # may pass on the surviving worker first, never the run's 30
    found = re.match(rf"generation (\d+): fitness worker pid {killer.killed} \(killed by "
                     r"SIGKILL\) died", str(err.value))
    assert found and 1 <= int(found.group(1)) < 10, str(err.value)
    assert not psutil.Process().children()  # the other worker ended with the pool


def test_a_killed_fitness_worker_ends_the_cli_with_one_line(vi9, tmp_path):
    model, wvf = vi9
    wvf.save(tmp_path / "w.npz")
    proc = subprocess.Popen(
        [sys.executable, "-m", "neatcomp.cli", "learn-operator", "--wvf", str(tmp_path / "w.npz"),
         "--composition", "and", "--generations", "100000", "--population", "40",
         "--episodes", "5", "--n-jobs", "2", "--no-progress", "--out", str(tmp_path / "run")],
        cwd=REPO, stderr=subprocess.PIPE, text=True)
    me = psutil.Process(proc.pid)

    def workers():  # forks of the CLI (not multiprocessing's resource tracker)
        return [c for c in me.children() if c.cmdline() == me.cmdline()]

    deadline = time.monotonic() + 60
    while len(workers()) < 2 and time.monotonic() < deadline:
        time.sleep(0.1)
    time.sleep(1.0)  # well into the generations
    victim = workers()[0].pid
    os.kill(victim, signal.SIGKILL)
    try:
        _, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 1
    assert err.strip().count("\n") == 0, err
    assert f"fitness worker pid {victim} (killed by SIGKILL)" in err


def test_a_killed_fitness_worker_ends_the_operator_stage_within_60_s(vi9, tmp_path):
    """The acceptance case: stages.operator with two fitness workers, one SIGKILLed
    mid-run; the stage ends with the one-line error naming itself and the worker."""
    from stages.compose import compose
    from stages.paths import wvf_path

    params = compose(["profile=smoke", "neat.generations=100000", "neat.population=40",
                      "execution.n_jobs=2"])
    (tmp_path / "params.yaml").write_text(yaml.safe_dump(params))
    wvf = tmp_path / wvf_path("fr9", 0.3, 0)
    wvf.parent.mkdir(parents=True)
    vi9[1].save(wvf)
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    proc = subprocess.Popen([sys.executable, "-m", "stages.timed", "op", "stages.operator",
                             "--experiment", "and_optimality", "--setting", "0.3",
                             "--composition", "and", "--run", "0"], cwd=tmp_path, env=env,
                            stderr=subprocess.PIPE, text=True)
    me = psutil.Process(proc.pid)
    deadline = time.monotonic() + 60
    workers = []
    while len(workers) < 2 and time.monotonic() < deadline:
        workers = [c for c in me.children() if c.cmdline() == me.cmdline()]
        time.sleep(0.1)
    time.sleep(1.0)
    os.kill(workers[0].pid, signal.SIGKILL)
    start = time.monotonic()
    try:
        _, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert time.monotonic() - start < 60
    assert proc.returncode == 1
    assert err.strip().startswith("error: stage op: generation ") and \
        f"fitness worker pid {workers[0].pid} (killed by SIGKILL) died" in err, err
    assert len(err.strip().splitlines()) == 1, err
    assert not (tmp_path / "results" / "timings" / "op.json").exists()  # not recorded


# --- the run folder's choice and composition ------------------------------------------------
def test_a_missing_selection_is_an_error_not_best_00(runs, tmp_path):
    run = _copy(runs, tmp_path)
    (run / "selection.json").unlink()
    with pytest.raises(RunFolderError, match=r"selection.json: missing"):
        parse_operator(str(run), "and")


def test_a_garbage_selection_names_its_file(runs, tmp_path):
    run = _copy(runs, tmp_path)
    (run / "selection.json").write_text("{not json")
    with pytest.raises(RunFolderError, match=rf"{run / 'selection.json'}: not a validation "):
        parse_operator(str(run), "and")


def test_a_selection_of_an_unknown_genome_names_it(runs, tmp_path):
    run = _copy(runs, tmp_path)
    (run / "selection.json").write_text(json.dumps({"selected": "best_99"}))
    with pytest.raises(RunFolderError, match=r"selects 'best_99', which is not one of"):
        parse_operator(str(run), "and")


def test_the_selected_genome_is_the_one_evaluated(runs):
    chosen = json.loads((runs / "and" / "selection.json").read_text())["selected"]
    name, op = selected_operator(runs / "and", "and")
    assert name == chosen and op is not None


@pytest.mark.parametrize(("kind", "other"), [("and", "or"), ("not", "or"), ("and", "not")])
def test_an_operator_is_refused_for_another_composition(runs, kind, other):
    with pytest.raises(RunFolderError, match=rf"learned for '{kind}'.*not for '{other}'"):
        parse_operator(str(runs / kind), other)


@pytest.mark.parametrize(("damage", "needle"), [
    (lambda sel: sel.unlink(), "missing; it names the genome the run's validation chose"),
    (lambda sel: sel.write_text('{"selected": "best_99"}'), "selects 'best_99', which is not"),
])
def test_the_test_stage_refuses_a_run_folder_without_its_choice(vi9, runs, tmp_path, damage,
                                                                needle):
    """The test stage itself: one line naming selection.json, exit 2 (it tested best_00
    without a word, or raised KeyError)."""
    from stages.common import experiment_wvf_path
    from stages.paths import operator_dir

    _smoke_params(tmp_path)
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        from stages.common import load_params

        wvf_path = experiment_wvf_path(load_params(), "and_optimality", 0.3, 0)
    finally:
        os.chdir(cwd)
    (tmp_path / wvf_path).parent.mkdir(parents=True)
    vi9[1].save(tmp_path / wvf_path)
    run = tmp_path / operator_dir("and_optimality", 0.3, "and", 0)
    shutil.copytree(runs / "and", run)
    damage(run / "selection.json")
    proc = subprocess.run([sys.executable, "-m", "stages.test", "--experiment",
                           "and_optimality", "--setting", "0.3"], cwd=tmp_path,
                          capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": str(REPO)})
    assert proc.returncode == 2, proc.stderr
    rel = operator_dir("and_optimality", 0.3, "and", 0) / "selection.json"
    assert proc.stderr.strip().startswith(f"error: {rel}: {needle}"), proc.stderr


# --- a finished run under other arguments ---------------------------------------------------
def test_a_finished_run_is_not_replaced_by_one_of_other_arguments(vi9, runs, tmp_path):
    run = _copy(runs, tmp_path)
    before = {p: p.read_bytes() for p in run.rglob("*") if p.is_file()}
    start = time.monotonic()
    with pytest.raises(RunFolderError, match=r"finished run with other arguments \(differing: "
                                             r"neat.generations, seed\)"):
        learn_and_save(problem(vi9), NEATParams(population=10, generations=3), 4, run,
                       validation_episodes=20)
    assert time.monotonic() - start < 5  # refused before any work
    assert before == {p: p.read_bytes() for p in run.rglob("*") if p.is_file()}
    again = learn_and_save(problem(vi9), NEATParams(population=10, generations=2), 3, run,
                           validation_episodes=20)
    assert again["already_complete"]


def test_a_resumed_run_counts_the_wall_time_of_every_attempt(vi9, tmp_path):
    params, prob = NEATParams(population=20, generations=8), problem(vi9)
    part = tmp_path / "part"
    run_neat(prob, params, 3, config_path=part / "config.ini",
             checkpoint_dir=part / "checkpoints", checkpoint_every=2, stop_after=5)
    learn_and_save(prob, params, 3, part, checkpoint_every=2, validation_episodes=20)
    timing = json.loads((part / "timing.json").read_text())
    assert timing["wall_seconds"] >= timing["eval_seconds"] + timing["neat_seconds"]


# --- the messages of bad params -------------------------------------------------------------
def test_a_number_yaml_read_as_text_says_why():
    value = yaml.safe_load("population: 1e9")["population"]
    assert value == "1e9"  # PyYAML's YAML 1.1
    with pytest.raises(ParamsError, match=r"neat.population: got '1e9' \(YAML read it as "
                                          r"text: .* 1.0e\+9"):
        check_int(value, "neat.population", 2)
    with pytest.raises(ParamsError) as err:
        check_int("abc", "neat.population", 2)
    assert "YAML read it as text" not in str(err.value)


@pytest.mark.parametrize(("bounds", "allowed"), [
    ({"lo": 0.0, "lo_open": True}, "a number > 0"),
    ({"lo": 0.0}, "a number >= 0"),
    ({"hi": 5.0}, "a number <= 5"),
    ({"lo": 0.0, "hi": 1.0, "hi_open": True}, "a number in [0, 1)"),
    ({"lo": 0.5, "hi": 1.0, "lo_open": True}, "a number in (0.5, 1]"),
])
def test_bounds_print_without_a_missing_side(bounds, allowed):
    with pytest.raises(ParamsError) as err:
        check_float(-7.0 if "lo" in bounds else 9.0, "k", **bounds)
    assert str(err.value).endswith(f"allowed: {allowed}")
    assert "None" not in str(err.value)


# --- read-only outputs -------------------------------------------------------------------------
def _smoke_params(folder: Path) -> None:
    from stages.compose import compose

    (folder / "params.yaml").write_text(yaml.safe_dump(compose(["profile=smoke"])))


def _without_root_overrides():
    """Run as root, a process writes into read-only folders: its child drops the capability
    that allows it (CAP_DAC_OVERRIDE, from the bounding set, before it execs)."""
    import ctypes

    PR_CAPBSET_DROP, CAP_DAC_OVERRIDE = 24, 1
    if ctypes.CDLL(None, use_errno=True).prctl(PR_CAPBSET_DROP, CAP_DAC_OVERRIDE, 0, 0, 0):
        raise OSError(ctypes.get_errno(), "prctl(PR_CAPBSET_DROP)")


@pytest.mark.skipif(sys.platform != "linux", reason="drops a Linux capability")
def test_a_stage_into_a_read_only_results_folder_says_so_before_work(tmp_path):
    _smoke_params(tmp_path)
    (tmp_path / "results").mkdir()
    os.chmod(tmp_path / "results", 0o555)
    proc = subprocess.run([sys.executable, "-m", "stages.claims"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=120,
                          preexec_fn=_without_root_overrides if os.geteuid() == 0 else None,
                          env={**os.environ, "PYTHONPATH": str(REPO)})
    os.chmod(tmp_path / "results", 0o755)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.strip() == ("error: results/: not writable; the stages write their "
                                   "outputs there")


# --- a killed paper build ----------------------------------------------------------------------
def test_a_killed_paper_build_leaves_nothing_in_the_workspace(tmp_path):
    """latexmk that never ends, its build SIGKILLed: no private build folder in paper/."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    fake = bin_dir / "latexmk"
    fake.write_text("#!/bin/sh\ntouch \"$(dirname \"$0\")/started\"\nexec sleep 60\n")
    fake.chmod(0o755)
    out, source = tmp_path / "paper", tmp_path / "src"
    source.mkdir()
    script = ("from pathlib import Path; from stages.paper import build\n"
              f"build({{'a.tex': 'x'}}, Path({str(source)!r}), Path({str(source)!r}), "
              f"Path({str(out)!r}))")
    (tmp_path / "tmp").mkdir()
    proc = subprocess.Popen([sys.executable, "-c", script], cwd=REPO,
                            env={**os.environ, "PATH": f"{bin_dir}:{os.environ['PATH']}",
                                 "TMPDIR": str(tmp_path / "tmp")})
    deadline = time.monotonic() + 60
    while not (bin_dir / "started").exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert (bin_dir / "started").exists()
    assert sorted(p.name for p in out.iterdir()) == []  # the staging folder was elsewhere


def test_a_failed_paper_build_removes_its_staging_folder(tmp_path, monkeypatch):
    import stages.paper as paper

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "tmp"))
    (tmp_path / "tmp").mkdir()

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(paper.subprocess, "run", interrupted)
    with pytest.raises(KeyboardInterrupt):
        paper.build({"a.tex": "x"}, tmp_path, tmp_path, tmp_path / "paper")
    assert list((tmp_path / "tmp").iterdir()) == []
    assert list((tmp_path / "paper").iterdir()) == []


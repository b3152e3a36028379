"""The planning helpers of scripts/: the batch planner's choice of stages and the
projection's pricing and schedule, on small made-up graphs whose answers are known."""

import json

import pytest

from scripts import paper_batch
from scripts.parallel_projection import price, recorded_seconds, simulate
from stages.parallel import Plan, busy
from tests.locks import child, ended_pid, until, write_locks

P = "pipelines/x/dvc.yaml:"  # how a stage outside the root dvc.yaml is addressed


def test_simulate_runs_stages_as_workers_free_up_in_dependency_order():
    needs = {"a": [], "b": [], "c": ["a", "b"], "d": []}
    cost = {"a": 3.0, "b": 2.0, "c": 1.0, "d": 4.0}
    order = ["a", "b", "c", "d"]
    assert simulate(order, needs, cost, 1) == 10.0  # one after another
    # two workers: a and b at 0; d at 2 (b ends); c at 3 (a ends) to 4; d ends at 6
    assert simulate(order, needs, cost, 2) == 6.0
    assert simulate(order, needs, cost, 8) == 4.0  # the longest chain, a then c


def test_a_run_without_a_measured_environment_is_priced_by_its_grid():
    """The thesis protocol's fr9_plateau is fr9's Four Rooms: its runs cost what fr9's do
    (the batch planner raised KeyError on them); a grid nothing measured has no price."""
    from scripts.paper_cost import priced_by
    from scripts.parallel_projection import neat_run_seconds
    from stages.compose import compose

    raw = compose(["profile=paper"])
    cost = {"fr9": {}, "fr13": {}, "boxman": {}}
    assert priced_by(raw, "fr9_plateau", cost) == "fr9"
    assert priced_by(raw, "fr13", cost) == "fr13" and priced_by(raw, "boxman", cost) == "boxman"
    assert priced_by(raw, "fr9_plateau", {"fr13": {}}) is None
    seconds = neat_run_seconds(raw)
    assert seconds["and_plateau"] == seconds["and_optimality"] > 0


def test_price_takes_neat_runs_from_the_benchmarks_and_the_rest_from_the_default_run():
    neat = {"and_optimality": 400.0, "transfer or_neat": 90.0, "fitness_curve": 700.0}
    default = {"wvf_exact@fr9": 2.0, "stats@and": 3.0, "stats@not": 5.0}
    assert price("operator_and_optimality@0.3-and-1", default, neat) == 400.0
    assert price("pipelines/t/dvc.yaml:transfer_operator_or@x", default, neat) == 90.0
    assert price("fitness_curve@and", default, neat) == 700.0
    assert price("wvf_exact@fr9", default, neat) == 2.0  # by name
    assert price("stats@or", default, neat) == 4.0  # the mean of its kind ...
    assert price("figure_F7", default, neat) == 0.0  # ... and nothing known: free
    # without the benchmarks' runs (the default profile) a NEAT stage is priced like any
    assert price("operator_and_optimality@0.3-and-1",
                 {"operator_and_optimality@0.3-and-0": 12.0}, None) == 12.0


def test_recorded_seconds_reads_each_stage_timing_record(tmp_path):
    from stages.paths import timings_dir

    folder = tmp_path / timings_dir()
    folder.mkdir(parents=True)
    for stage, s in [("figure_F4", 1.5), ("operator_x@a", 400.25)]:
        (folder / f"{stage}.json").write_text(json.dumps({"stage": stage, "seconds": s}))
    assert recorded_seconds(tmp_path) == {"figure_F4": 1.5, "operator_x@a": 400.25}


@pytest.fixture
def planner(monkeypatch):
    """paper_batch.choose on a made-up workspace: F6's two NEAT runs, F4's one (shared with
    F10), a figure stage for each, and the paper; AND runs cost 100 s by the benchmarks,
    NOT runs 300 s on average in earlier batches, figure_F4 2 s in the default run."""
    todo = [P + "operator_not@0", P + "operator_not@1", P + "operator_and@0", "figure_F6",
            "figure_F4", "figure_F10", "paper"]
    groups = {"F6": {P + "operator_not@0", P + "operator_not@1", "figure_F6"},
              "F4": {P + "operator_and@0", "figure_F4"},
              "F10": {P + "operator_and@0", "figure_F10"},
              "F15": set(), "paper": set(todo)}
    for fid in paper_batch.ORDER:
        groups.setdefault(fid, set())
    monkeypatch.setattr(paper_batch, "plan", lambda ws: Plan(todo))
    monkeypatch.setattr(paper_batch, "closures", lambda ws: groups)
    monkeypatch.setattr(paper_batch, "compose", lambda overrides, root: {"experiments": {}})
    monkeypatch.setattr(paper_batch, "neat_run_seconds", lambda params: {"and": 100.0})
    monkeypatch.setattr(paper_batch, "_prior", lambda: {"figure_F4": 2.0})
    monkeypatch.setattr(paper_batch, "measured",
                        lambda ws: {"operator_not": [250.0, 350.0]})
    return lambda seconds, workers=1: paper_batch.choose(None, "paper", seconds, workers)


def test_a_batch_takes_figures_in_the_issue_order_each_with_what_it_needs(planner):
    stages, total, wall = planner(10_000.0)
    assert stages == [P + "operator_and@0", "figure_F4", P + "operator_not@0",
                      P + "operator_not@1", "figure_F6", "figure_F10", "paper"]
    # a kind run before costs its measured mean, a NEAT run not yet run the benchmarks'
    # price, any other stage its kind's default-run cost (none known here for F6, F10, paper)
    assert total == wall == pytest.approx(100 + 2 + 300 + 300)  # on one worker


def test_a_batch_stops_before_the_first_stage_that_would_overfill_it(planner):
    stages, total, _ = planner(450.0)
    assert [s.rsplit(":", 1)[-1] for s in stages] == ["operator_and@0", "figure_F4",
                                                      "operator_not@0"]
    assert total == pytest.approx(402.0)
    # a batch too short for anything still takes the first stage, so every batch moves on
    assert planner(1.0) == ([P + "operator_and@0"], 100.0, 100.0)


def test_a_batch_fits_its_schedule_on_the_workers_not_the_sum_of_its_stages(planner):
    # two workers: and@0 0-100, figure_F4 0-2, not@0 2-302, not@1 100-400; the rest free
    stages, total, wall = planner(450.0, workers=2)
    assert len(stages) == 7 and total == pytest.approx(702.0) and wall == pytest.approx(400.0)
    # 350 s holds and@0 and one NOT run beside it, not the second (it would end at 400)
    stages, _, wall = planner(350.0, workers=2)
    assert stages[-1] == P + "operator_not@0" and wall == pytest.approx(302.0)


def test_measured_seconds_are_grouped_by_the_runs_of_a_setting_and_by_kind(tmp_path):
    from stages.paths import timings_dir

    folder = tmp_path / timings_dir()
    folder.mkdir(parents=True)
    for stage, s in [("operator_x@0.5-or-9", 1300.0), ("operator_x@0.5-not-1", 800.0),
                     ("operator_x@0.5-not-2", 900.0), ("figure_F4", 2.0)]:
        (folder / f"{stage}.json").write_text(json.dumps({"stage": stage, "seconds": s}))
    assert paper_batch.measured(tmp_path) == {
        "operator_x@0.5-or": [1300.0], "operator_x@0.5-not": [800.0, 900.0],
        "operator_x": [800.0, 900.0, 1300.0], "figure_F4": [2.0]}
    assert paper_batch.variant(P + "operator_x@0.5-or-18") == "operator_x@0.5-or"
    assert paper_batch.variant("figure_F4") == "figure_F4"


def test_a_stage_is_priced_by_the_runs_of_its_setting_before_those_of_its_kind(
        planner, monkeypatch):
    todo = [P + "operator_x@0.5-or-8", P + "operator_x@0.5-and-0"]
    monkeypatch.setattr(paper_batch, "plan", lambda ws: Plan(todo))
    groups = {fid: set() for fid in paper_batch.ORDER} | {"F6": set(todo), "paper": set()}
    monkeypatch.setattr(paper_batch, "closures", lambda ws: groups)
    monkeypatch.setattr(paper_batch, "measured", lambda ws: {
        "operator_x@0.5-or": [1300.0], "operator_x": [1300.0, 800.0, 900.0]})
    # the OR run at its setting's 1300 s, the AND run (no run of its setting yet) at its
    # kind's mean, 1000 s
    assert planner(10_000.0)[1] == pytest.approx(2300.0)


def test_a_setting_new_to_its_experiment_is_priced_by_its_runs_in_other_experiments(
        planner, monkeypatch):
    todo = [P + "operator_big@exact-and-0", P + "operator_big@indep-and-0",
            P + "operator_big@other-and-0"]
    monkeypatch.setattr(paper_batch, "plan", lambda ws: Plan(todo))
    groups = {fid: set() for fid in paper_batch.ORDER} | {"F15": set(todo), "paper": set()}
    monkeypatch.setattr(paper_batch, "closures", lambda ws: groups)
    experiments = {"big": {"env": "fr9"}, "small": {"env": "fr9"}, "medium": {"env": "fr9"},
                   "far": {"env": "fr13"}}
    monkeypatch.setattr(paper_batch, "compose",
                        lambda overrides, root: {"experiments": experiments})
    neat = {"big": 300.0, "small": 10.0, "medium": 50.0, "far": 10.0}
    monkeypatch.setattr(paper_batch, "neat_run_seconds", lambda params: neat)
    ran = {"operator_small@exact-and": [40.0, 50.0], "operator_medium@exact-and": [250.0],
           "operator_small@indep-and": [15.0], "operator_small": [40.0, 50.0, 15.0],
           "operator_medium": [250.0], "operator_far@other-and": [90.0]}
    monkeypatch.setattr(paper_batch, "measured", lambda ws: ran)
    envs = {f"operator_{e}": x["env"] for e, x in experiments.items()}
    # exact: the benchmarks' 300 s times the mean of 45/10 and 250/50; indep: x 15/10; a
    # setting run only in another environment (far's 9x): the benchmarks' price as it is
    assert paper_batch.calibrated("operator_big@exact-and-0", ran, {}, neat, envs) == \
        pytest.approx(300 * 4.75)
    assert paper_batch.calibrated("operator_big@other-and-0", ran, {}, neat, envs) is None
    assert planner(10_000.0)[1] == pytest.approx(300 * 4.75 + 300 * 1.5 + 300)
    # once a run of its kind is measured (an exact one, 1400 s), an indep run is still priced
    # from its own setting elsewhere, the setting run nowhere at its kind's mean
    ran["operator_big"] = [1400.0]
    assert planner(10_000.0)[1] == pytest.approx(300 * 4.75 + 300 * 1.5 + 1400)
    # a stage that is no NEAT run of an experiment is not calibrated
    assert paper_batch.calibrated("figure_F4", ran, {"figure_F4": 2.0}, neat, envs) is None


def test_a_stopped_batch_finishes_only_what_needs_no_neat_run_or_training(monkeypatch):
    left = Plan([P + "operator_or@1", P + "wvf_optimal@slip", P + "test_or@a", "stats@or",
                 "figure_F7", P + "test_or@b", "figure_F9", "figure_F10"],
                {P + "operator_or@1": [], P + "wvf_optimal@slip": [], P + "test_or@a": [],
                 "stats@or": [P + "test_or@a"], "figure_F7": ["stats@or"],
                 P + "test_or@b": [P + "operator_or@1"], "figure_F9": [P + "wvf_optimal@slip"],
                 "figure_F10": []})
    monkeypatch.setattr(paper_batch, "plan", lambda ws: left)
    planned = [s for s in left.stages if s != "figure_F10"]
    # test_or@b waits for an OR run, figure_F9 for a WVF's training; figure_F10 was not planned
    assert paper_batch.finishable(None, planned) == [P + "test_or@a", "stats@or", "figure_F7"]


def test_a_lock_holder_counts_while_its_pid_runs_the_same_command(tmp_path):
    import psutil

    from stages.parallel import lock_holder_alive

    proc, cmd = child(tmp_path, 60)
    try:
        assert lock_holder_alive(proc.pid)
        assert lock_holder_alive(proc.pid, cmd.split()[1:])
        assert not lock_holder_alive(proc.pid, ["repro", "other"])  # a reused PID
    finally:
        proc.kill()
    until(lambda: psutil.Process(proc.pid).status() == psutil.STATUS_ZOMBIE,
           lambda: psutil.Process(proc.pid).status())  # killed, not yet reaped
    assert not lock_holder_alive(proc.pid)
    proc.wait()
    assert not lock_holder_alive(proc.pid)
    assert not lock_holder_alive(ended_pid())


def test_a_lock_holder_that_cannot_be_inspected_counts_as_alive(monkeypatch):
    import psutil

    from stages.parallel import lock_holder_alive

    def denied(pid):
        raise psutil.AccessDenied(pid)

    monkeypatch.setattr(psutil, "Process", denied)
    assert lock_holder_alive(12345, ["repro", "a"])


def test_a_busy_workspace_is_refused_before_anything_in_it_changes(tmp_path, capsys):
    ended = ended_pid()
    ws = tmp_path / "ws"
    waiting, cmd = child(tmp_path, 60)
    try:
        write_locks(ws, {"pid": ended, "cmd": "/x/dvc repro a"},
                    {"pid": waiting.pid, "cmd": "/x/dvc repro other"})  # ended; a reused PID
        assert busy(ws) == []
        write_locks(ws, {"pid": waiting.pid, "cmd": cmd})
        assert busy(ws) == [f"{waiting.pid}: {cmd}"]
        before = sorted(p.relative_to(ws) for p in ws.rglob("*"))
        assert paper_batch.main([str(ws), "--store", str(ws / "store"), "--dry-run"]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "is busy" in err[0] and str(waiting.pid) in err[0]
        assert sorted(p.relative_to(ws) for p in ws.rglob("*")) == before
    finally:
        waiting.kill()
        waiting.wait()


def test_a_batch_started_with_sigint_ignored_can_still_stop_its_run():
    """paper_batch started in the background of a non-interactive shell ignores SIGINT, and
    so would the ``neatcomp repro`` it starts: the run it stops with SIGINT must get it."""
    import signal
    import subprocess
    import sys
    import time
    from pathlib import Path

    code = ("import signal, sys, time; from pathlib import Path; "
            "from scripts.paper_batch import interruptible; "
            "child = interruptible([sys.executable, '-c', 'import time; time.sleep(60)'], "
            "Path.cwd()); time.sleep(1.0); child.send_signal(signal.SIGINT); "
            "sys.exit(0 if child.wait(timeout=20) != 0 else 3)")
    start = time.time()
    proc = subprocess.run([sys.executable, "-c", code], cwd=Path(__file__).resolve().parents[1],
                          capture_output=True, text=True, timeout=60,
                          preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert time.time() - start < 15

import json

import numpy as np
import pytest

from neatcomp.cli import main
from neatcomp.wvf.store import load_with_model
from stages import parallel  # noqa: F401  (the repository's, not a test workspace's)
from tests.locks import child, write_locks


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_train_and_evaluate(tmp_path, capsys):
    out = tmp_path / "w.npz"
    code, text, _ = run(capsys, "train-wvf", "--layout", "9x9", "--optimality", "0.5",
                        "--seed", "0", "--convergence-episodes", "2000", "--out", str(out))
    assert code == 0 and "trained 1000 episodes" in text
    code, text, _ = run(capsys, "evaluate", "--wvf", str(out), "--composition", "and",
                        "--episodes", "500", "--seed", "3", "--json")
    assert code == 0
    res = json.loads(text)
    assert res["episodes"] == 500 and res["ci95"][0] <= res["mean_return"] <= res["ci95"][1]
    assert 0.0 <= res["success_rate"] <= 1.0
    assert res["mean_return"] <= res["optimal_mean_return"] + 1e-9
    code, text, _ = run(capsys, "evaluate", "--wvf", str(out), "--composition", "not",
                        "--episodes", "200")
    assert code == 0 and "95% CI" in text and "success rate" in text


def test_default_protocol_composes_at_100_percent(tmp_path, capsys):
    """Issue 16: with the default protocol a 100% set composes (fixed AND, OR and NOT
    optimal against value iteration) on at least 95% of (composition, start) pairs, and the
    command line's default is the pipeline's."""
    import yaml

    from neatcomp.wvf.defaults import DEFAULT_CONVERGENCE, DEFAULT_LEARNER
    from neatcomp.wvf.protocol import fixed_composition_optimal

    base = yaml.safe_load(open("conf/base.yaml"))["wvf"]
    assert (base["learner"], base["convergence"]) == (DEFAULT_LEARNER, DEFAULT_CONVERGENCE)
    out = tmp_path / "w.npz"
    code, _, _ = run(capsys, "train-wvf", "--layout", "9x9", "--optimality", "1.0",
                     "--seed", "0", "--out", str(out))
    assert code == 0
    wvf, model = load_with_model(out)
    # trained to the N it measured (1,500 with the reference learner: the thesis protocol's
    # converged anchor), and every base task's return optimal there
    assert wvf.meta["episodes"] == wvf.meta["convergence_episodes"] == 1500
    assert np.allclose(wvf.meta["quality"]["quality"][:6], 1.0, atol=0.05)
    assert fixed_composition_optimal(model, wvf.q, wvf.desired, 1e-6) >= 0.95


def test_thesis_protocol_counts_levels_from_the_return_plateau(tmp_path, capsys):
    """Issue 38: the thesis protocol's sets (wvf.fr9_plateau) are levels of the policy N (the
    base tasks' return plateau) of the same Four Rooms and learner as fr9's, N is the
    plateau's (400 with the reference learner, against composition's 1,500), and its 100%
    set, unlike its converged anchor (fr9's 100% set), does not compose."""
    import yaml

    from neatcomp.config import validate_params
    from neatcomp.wvf.protocol import fixed_composition_optimal

    params = validate_params(yaml.safe_load(open("params.yaml")))
    raw = yaml.safe_load(open("conf/base.yaml"))
    assert raw["envs"]["fr9_plateau"] == raw["envs"]["fr9"]
    assert params.grid_convergence("fr9_plateau")[0] == "policy"
    assert params.grid_convergence("fr9")[0] == raw["wvf"]["convergence"] == "composition"
    assert raw["wvf"]["fr9_plateau"]["levels"] == raw["wvf"]["fr9"]["levels"]
    sets = {}
    # N measured once, at 60%; the 100% set is trained to that N, given
    flags = {"plateau": ("0.6",), "plateau_full": ("1.0", "--convergence-episodes", "400")}
    for name, (level, *n) in flags.items():
        out = tmp_path / f"{name}.npz"
        code, _, _ = run(capsys, "train-wvf", "--layout", "9x9", "--optimality", level,
                         "--seed", "0", "--convergence", "policy", *n, "--out", str(out))
        assert code == 0
        sets[name] = load_with_model(out)
    n_plateau = sets["plateau"][0].meta["convergence_episodes"]
    assert n_plateau == 400
    assert sets["plateau"][0].meta["episodes"] == round(0.6 * n_plateau)
    assert sets["plateau_full"][0].meta["episodes"] == n_plateau
    # the plateau's 100% set does not compose (NOT's bounds lag); its anchor, the default
    # protocol's 100% set (N = 1,500), does (test_default_protocol_composes_at_100_percent)
    wvf, model = sets["plateau_full"]
    assert fixed_composition_optimal(model, wvf.q, wvf.desired, 1e-6) < 0.95


@pytest.mark.parametrize("argv,needle", [
    (["train-wvf", "--layout", "7x7", "--out", "x.npz"], "--layout"),
    (["train-wvf", "--slip", "1.2", "--out", "x.npz"], "slip"),
    (["train-wvf", "--optimality", "0", "--out", "x.npz"], "--optimality"),
    (["evaluate", "--wvf", "x.npz", "--composition", "xor"], "--composition"),
    (["evaluate", "--wvf", "x.npz", "--composition", "and", "--episodes", "-4"], "--episodes"),
])
def test_bad_arguments_exit_nonzero(capsys, argv, needle):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code != 0
    assert needle in capsys.readouterr().err


def test_missing_or_corrupt_wvf(tmp_path, capsys):
    code, _, err = run(capsys, "evaluate", "--wvf", str(tmp_path / "none.npz"),
                       "--composition", "and")
    assert code == 2 and "no such WVF file" in err
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"garbage")
    code, _, err = run(capsys, "evaluate", "--wvf", str(bad), "--composition", "and")
    assert code == 2 and "corrupt" in err


def test_unknown_operator(vi9, tmp_path, capsys):
    _, wvf = vi9
    path = tmp_path / "vi.npz"
    wvf.save(path)
    code, _, err = run(capsys, "evaluate", "--wvf", str(path), "--composition", "and",
                       "--operator", "median")
    assert code == 2 and "--operator" in err and "fixed" in err


def test_console_script_is_installed():
    import subprocess
    import sys
    from pathlib import Path

    exe = Path(sys.executable).parent / "neatcomp"
    assert exe.exists(), "console script not installed beside the interpreter"
    proc = subprocess.run([exe, "evaluate", "--help"], capture_output=True, text=True)
    assert proc.returncode == 0 and "--composition" in proc.stdout


def test_select_alpha(vi9, tmp_path, capsys):
    _, wvf = vi9
    wvf.save(tmp_path / "vi.npz")
    code, text, _ = run(capsys, "select-alpha", "--wvf", str(tmp_path / "vi.npz"),
                        "--composition", "or", "--approximation", "mellowmax",
                        "--sampling", "exact", "--json")
    assert code == 0
    res = json.loads(text)
    assert len(res["scores"]) == 80 and res["alpha"] > 0  # OR wants the max side
    code, text, _ = run(capsys, "evaluate", "--wvf", str(tmp_path / "vi.npz"), "--composition",
                        "or", "--operator", res["operator"], "--episodes", "100", "--json")
    assert code == 0


def test_select_alpha_on_validation_episodes_as_the_pipeline(vi9, tmp_path, capsys):
    from neatcomp.operators.approx import select_alpha_on_validation

    model, wvf = vi9
    wvf.save(tmp_path / "vi.npz")
    args = ["select-alpha", "--wvf", str(tmp_path / "vi.npz"), "--composition", "and",
            "--approximation", "boltzmann", "--seed", "3"]
    code, text, _ = run(capsys, *args, "--validation-episodes", "150", "--json")
    assert code == 0
    res = json.loads(text)
    best, scores = select_alpha_on_validation(model, wvf.q, wvf.compositions("and"),
                                              wvf.bounds, "boltzmann", 150, 3)
    assert res["alpha"] == best < 0 and res["scores"] == scores.tolist()
    code, _, err = run(capsys, *args, "--validation-episodes", "150", "--episodes", "25")
    assert code == 2 and "--validation-episodes" in err.strip().splitlines()[-1]


def test_train_boxman_and_evaluate(tmp_path, capsys):
    pytest.importorskip("torch")
    out = tmp_path / "boxman.npz"
    ckpts = tmp_path / "nets"
    code, text, _ = run(capsys, "train-wvf", "--env", "boxman", "--optimality", "0.5",
                        "--seed", "0", "--convergence-steps", "400", "--checkpoint-dir",
                        str(ckpts), "--no-progress", "--out", str(out))
    assert code == 0 and "trained 200 steps" in text
    assert (ckpts / "boxman.pt").exists()
    from neatcomp.wvf.store import WVFSet

    wvf = WVFSet.load(out)
    assert wvf.q.shape == (7, 58, 6, 5) and len(wvf.meta["checkpoint_sha256"]) == 64
    code, text, _ = run(capsys, "evaluate", "--wvf", str(out), "--composition", "and",
                        "--episodes", "300", "--seed", "1", "--json")
    res = json.loads(text)
    assert code == 0 and res["mean_return"] <= res["optimal_mean_return"] + 1e-9


def _files(folder):
    """Every file of a run folder but its cost (timing.json), as bytes."""
    return {str(f.relative_to(folder)): f.read_bytes() for f in sorted(folder.rglob("*"))
            if f.is_file() and f.name != "timing.json"}


def test_a_killed_learn_operator_resumes_to_the_same_folder(vi9, tmp_path, capsys):
    """Killed (SIGKILL, a real process) after a checkpoint and run again with the same
    arguments: every file as in a run never stopped; run once more, nothing changes."""
    import os
    import signal
    import subprocess
    import sys
    import time

    _, wvf = vi9
    wvf.save(tmp_path / "w.npz")
    args = ["learn-operator", "--wvf", str(tmp_path / "w.npz"), "--composition", "and",
            "--generations", "150", "--population", "50", "--episodes", "10", "--seed", "5",
            "--checkpoint-every", "5", "--no-progress"]
    assert main(args + ["--out", str(tmp_path / "full")]) == 0
    part = tmp_path / "part"
    proc = subprocess.Popen([sys.executable, "-m", "neatcomp.cli", *args, "--out", str(part)])
    ckpt = part / "checkpoints" / "checkpoint.pkl"
    deadline = time.time() + 60
    while not ckpt.exists() and time.time() < deadline:
        time.sleep(0.05)
    time.sleep(0.5)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert not (part / "summary.json").exists(), "the run finished before it was killed"
    assert main(args + ["--out", str(part)]) == 0
    assert _files(part) == _files(tmp_path / "full")
    before = _files(part)
    capsys.readouterr()
    assert main(args + ["--out", str(part)]) == 0
    assert "is complete" in capsys.readouterr().out
    assert _files(part) == before


@pytest.fixture
def run_folder(vi9, tmp_path):
    _, wvf = vi9
    wvf.save(tmp_path / "w.npz")
    assert main(["learn-operator", "--wvf", str(tmp_path / "w.npz"), "--composition", "and",
                 "--generations", "6", "--population", "10", "--episodes", "5",
                 "--checkpoint-every", "2", "--no-progress", "--out",
                 str(tmp_path / "run")]) == 0
    return tmp_path


@pytest.mark.parametrize("damage,needle", [
    (lambda d: (d / "run/genomes/best_03.pkl").write_bytes(b"garbage"),
     "run/genomes/best_03.pkl: not a readable genome"),
    (lambda d: (d / "run/genomes/best_01.pkl").unlink(), "run/genomes/best_01.pkl: no such"),
    (lambda d: (d / "run/genomes/best_02.pkl").write_bytes(
        (d / "run/genomes/best_02.pkl").read_bytes()[:40]), "best_02.pkl: not a readable"),
    (lambda d: (d / "run/summary.json").write_text("{"), "run/summary.json: not a run summary"),
    (lambda d: (d / "w.npz").write_bytes(bytes(range(256)) * 8), "w.npz: not a WVF set"),
])
def test_a_damaged_file_gives_one_line_naming_it(run_folder, capsys, damage, needle):
    damage(run_folder)
    capsys.readouterr()
    code = main(["evaluate", "--wvf", str(run_folder / "w.npz"), "--composition", "and",
                 "--operator", str(run_folder / "run"), "--episodes", "10"])
    err = capsys.readouterr().err
    assert code == 2 and needle in err and len(err.strip().splitlines()) == 1, err


@pytest.mark.parametrize("damage,needle", [
    (lambda d: (d / "run/selection.json").unlink(), "run/selection.json: missing"),
    (lambda d: (d / "run/selection.json").write_text("[1"),
     "run/selection.json: not a validation choice"),
    (lambda d: (d / "run/selection.json").write_text('{"selected": "best_99"}'),
     "run/selection.json: selects 'best_99', which is not one of the run's genomes"),
])
def test_a_damaged_selection_gives_one_line_naming_it(run_folder, capsys, damage, needle):
    """Issue 43: no silent fallback to best_00, no KeyError, no bare JSON message."""
    damage(run_folder)
    capsys.readouterr()
    code = main(["evaluate", "--wvf", str(run_folder / "w.npz"), "--composition", "and",
                 "--operator", str(run_folder / "run"), "--episodes", "10"])
    err = capsys.readouterr().err
    assert code == 2 and needle in err and len(err.strip().splitlines()) == 1, err


@pytest.mark.parametrize("composition", ["or", "not"])
def test_an_and_operator_is_refused_for_another_composition(run_folder, capsys, composition):
    capsys.readouterr()
    code = main(["evaluate", "--wvf", str(run_folder / "w.npz"), "--composition", composition,
                 "--operator", str(run_folder / "run"), "--episodes", "10"])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert err == (f"neatcomp evaluate: error: {run_folder / 'run'}: holds an operator learned "
                   f"for 'and' (its summary.json), not for {composition!r}")


def test_a_finished_run_folder_is_not_replaced_by_other_arguments(run_folder, capsys):
    before = _files(run_folder / "run")
    capsys.readouterr()
    code = main(["learn-operator", "--wvf", str(run_folder / "w.npz"), "--composition", "and",
                 "--generations", "6", "--population", "10", "--episodes", "5", "--seed", "1",
                 "--no-progress", "--out", str(run_folder / "run")])
    err = capsys.readouterr().err.strip()
    assert code == 2 and err.endswith("holds a finished run with other arguments (differing: "
                                      "seed); give another --out, or delete this folder to "
                                      "replace it"), err
    assert _files(run_folder / "run") == before


def _wvf_file(vi9, tmp_path):
    _, wvf = vi9
    wvf.save(tmp_path / "w.npz")
    return str(tmp_path / "w.npz")


LEARN = ["--composition", "and", "--generations", "2", "--population", "10", "--episodes",
         "5", "--no-progress"]


@pytest.mark.parametrize("argv,needle", [
    (["train-wvf", "--env", "boxman", "--slip", "0.2"],
     "--slip: Four Rooms only, not for --env boxman"),
    (["train-wvf", "--env", "boxman", "--layout", "13x13", "--value-tolerance", "0.1"],
     "--layout, --value-tolerance: Four Rooms only, not for --env boxman"),
    (["train-wvf", "--convergence-steps", "400"],
     "--convergence-steps: Boxman only, not for --env fourrooms"),
    (["train-wvf", "--dqn-params", "d.json"],
     "--dqn-params: Boxman only, not for --env fourrooms"),
    (["train-wvf", "--value-tolerance", "0.1"],
     "--value-tolerance: bounds |Q - Q*| for --convergence values only, not composition"),
])
def test_train_wvf_refuses_flags_that_would_do_nothing(tmp_path, capsys, argv, needle):
    code = main([*argv, "--out", str(tmp_path / "x.npz")])
    err = capsys.readouterr().err.strip()
    assert code == 2 and err == f"neatcomp train-wvf: error: {needle}", err
    assert not (tmp_path / "x.npz").exists()


@pytest.mark.parametrize("argv,needle", [
    (["train-wvf", "--seed", "-1", "--out", "x.npz"], "--seed: expected a seed, an integer"),
    (["train-wvf", "--convergence-seed", "-2", "--out", "x.npz"], "--convergence-seed"),
    (["train-wvf", "--value-tolerance", "-1", "--convergence", "values", "--out", "x.npz"],
     "--value-tolerance: expected a number > 0, got '-1'"),
    (["train-wvf", "--value-tolerance", "nan", "--convergence", "values", "--out", "x.npz"],
     "--value-tolerance: expected a number > 0"),
    (["learn-operator", "--wvf", "w.npz", *LEARN, "--seed", "-1", "--out", "r"], "--seed"),
    (["evaluate", "--wvf", "w.npz", "--composition", "and", "--seed", "-3"], "--seed"),
    (["select-alpha", "--wvf", "w.npz", "--composition", "and", "--approximation",
      "boltzmann", "--seed", "-3"], "--seed"),
])
def test_negative_seeds_and_tolerances_are_refused_by_the_parser(capsys, argv, needle):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    assert needle in capsys.readouterr().err.strip().splitlines()[-1]


def test_out_paths_are_checked_before_any_work(vi9, tmp_path, capsys):
    import os

    wvf = _wvf_file(vi9, tmp_path)
    (tmp_path / "folder").mkdir()
    (tmp_path / "file").write_text("")
    cases = [
        (["train-wvf", "--convergence-episodes", "300", "--out", str(tmp_path / "folder")],
         f"--out {tmp_path / 'folder'}: is a folder; give the path of a file"),
        (["learn-operator", "--wvf", wvf, *LEARN, "--out", str(tmp_path / "file")],
         f"--out {tmp_path / 'file'}: is a file; give a folder"),
        (["learn-operator", "--wvf", wvf, *LEARN, "--out", str(tmp_path / "file" / "run")],
         f"--out {tmp_path / 'file' / 'run'}: {tmp_path / 'file'} is not a writable folder"),
    ]
    for argv, needle in cases:
        code = main(argv)
        err = capsys.readouterr().err.strip()
        assert code == 2 and err.endswith(needle), err
    if os.geteuid() != 0:  # root writes anywhere (tested in test_reliability with a stage)
        (tmp_path / "ro").mkdir(mode=0o555)
        code = main(["train-wvf", "--convergence-episodes", "300", "--out",
                     str(tmp_path / "ro" / "w.npz")])
        assert code == 2 and "is not a writable folder" in capsys.readouterr().err


def test_out_into_a_read_only_folder_is_refused_before_training(tmp_path):
    """As a process without root's override: one line, before any training."""
    import os
    import subprocess
    import sys
    import time

    from tests.test_reliability import REPO, _without_root_overrides

    (tmp_path / "ro").mkdir()
    os.chmod(tmp_path / "ro", 0o555)
    start = time.monotonic()
    proc = subprocess.run([sys.executable, "-m", "neatcomp.cli", "train-wvf", "--out",
                           str(tmp_path / "ro" / "w.npz")], cwd=REPO, capture_output=True,
                          text=True,
                          preexec_fn=_without_root_overrides if os.geteuid() == 0 else None)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.strip() == (f"neatcomp train-wvf: error: --out {tmp_path / 'ro' / 'w.npz'}"
                                   f": {tmp_path / 'ro'} is not a writable folder")
    assert time.monotonic() - start < 20  # the default N (convergence measured) not begun


def test_neat_params_may_not_set_what_flags_set(vi9, tmp_path, capsys):
    wvf = _wvf_file(vi9, tmp_path)
    extra = tmp_path / "n.json"
    extra.write_text('{"population": 50, "conn_add_prob": 0.3}')
    code = main(["learn-operator", "--wvf", wvf, *LEARN, "--neat-params", str(extra), "--out",
                 str(tmp_path / "r")])
    err = capsys.readouterr().err.strip()
    assert code == 2 and err == (f"neatcomp learn-operator: error: --neat-params: {extra} sets "
                                 "population; --population sets it on the command line: "
                                 "leave it out of the file"), err
    extra.write_text("[1, 2]")
    assert main(["learn-operator", "--wvf", wvf, *LEARN, "--neat-params", str(extra), "--out",
                 str(tmp_path / "r")]) == 2
    assert "not a JSON object" in capsys.readouterr().err
    assert not (tmp_path / "r").exists()


def test_a_truncated_checkpoint_gives_one_line_naming_it(run_folder, capsys):
    ckpt = run_folder / "part" / "checkpoints" / "checkpoint.pkl"
    ckpt.parent.mkdir(parents=True)
    ckpt.write_bytes(b"\x80\x05garbage")
    capsys.readouterr()
    code = main(["learn-operator", "--wvf", str(run_folder / "w.npz"), "--composition", "and",
                 "--generations", "6", "--population", "10", "--episodes", "5",
                 "--checkpoint-every", "2", "--no-progress", "--out", str(run_folder / "part")])
    err = capsys.readouterr().err
    assert code == 2 and "checkpoint.pkl: not a readable checkpoint" in err, err


@pytest.mark.parametrize("argv,needle", [
    (["--population", "1000000000"], "neat.population: got 1000000000; allowed: at most"),
    (["--checkpoint-every", "-1"], "--checkpoint-every"),
])
def test_learn_operator_refuses_impossible_sizes_before_any_work(vi9, tmp_path, capsys, argv,
                                                                  needle):
    _, wvf = vi9
    wvf.save(tmp_path / "w.npz")
    args = {"--population": "10", "--checkpoint-every": "0"}
    args.update(dict(zip(argv[::2], argv[1::2], strict=True)))
    flat = [x for kv in args.items() for x in kv]
    try:
        code = main(["learn-operator", "--wvf", str(tmp_path / "w.npz"), "--composition",
                     "and", "--generations", "2", "--episodes", "5", "--no-progress",
                     "--out", str(tmp_path / "run"), *flat])
    except SystemExit as exit_:  # argparse
        code = exit_.code
    assert code == 2 and needle in capsys.readouterr().err
    assert not (tmp_path / "run").exists()


def test_n_jobs_beyond_the_cores_is_capped_with_a_note(vi9, tmp_path, capsys):
    _, wvf = vi9
    wvf.save(tmp_path / "w.npz")
    assert main(["learn-operator", "--wvf", str(tmp_path / "w.npz"), "--composition", "and",
                 "--generations", "2", "--population", "10", "--episodes", "5", "--n-jobs",
                 "1000", "--no-progress", "--out", str(tmp_path / "run")]) == 0
    assert "--n-jobs 1000 capped at this machine's" in capsys.readouterr().err


def test_evaluate_gives_the_testing_phase_numbers_of_the_same_seed(vi9, tmp_path, capsys):
    """One job, one function: `neatcomp evaluate --seed r` tests on the episodes the
    pipeline's testing phase gives run r."""
    from neatcomp.evaluate import run_testing_phase
    from neatcomp.operators import fixed_operator

    model, wvf = vi9
    wvf.save(tmp_path / "w.npz")
    code, text, _ = run(capsys, "evaluate", "--wvf", str(tmp_path / "w.npz"), "--composition",
                        "or", "--episodes", "300", "--seed", "4", "--json")
    assert code == 0
    out = json.loads(text)
    rows = run_testing_phase(model, wvf.q, wvf.compositions("or"), wvf.bounds,
                             {"fixed": fixed_operator("or")}, seed=4, n_episodes=300)
    means = {(r["operator"], r["metric"]): r["value"] for r in rows}
    assert out["mean_return"] == means[("fixed", "mean_return")]
    assert out["success_rate"] == means[("fixed", "success_rate")]
    assert out["optimal_mean_return"] == means[("optimal", "mean_return")]


@pytest.mark.parametrize("argv", [["repro", "--profile", "paper"], ["repro", "figure_F7"],
                                  ["exp", "run", "-S", "profile=paper"],
                                  ["store", "restore", "paper"],
                                  ["store", "rerecord", "paper"]])
def test_a_busy_workspace_is_refused_in_one_line_before_anything_changes(
        argv, tmp_path, capsys, monkeypatch):
    ws = tmp_path / "ws"
    (ws / "stages").mkdir(parents=True)
    (ws / "dvc.yaml").write_text("stages: {}\n")
    (ws / "stages" / "parallel.py").write_text("")
    holder, cmd = child(tmp_path, 60)
    try:
        write_locks(ws, {"pid": holder.pid, "cmd": cmd})
        before = {p: p.read_bytes() for p in ws.rglob("*") if p.is_file()}
        monkeypatch.chdir(ws)
        code, _, err = run(capsys, *argv)
        assert code == 2
        assert len(err.strip().splitlines()) == 1
        assert "is busy" in err and f"PID {holder.pid}: {cmd}" in err
        assert {p: p.read_bytes() for p in ws.rglob("*") if p.is_file()} == before
    finally:
        holder.kill()
        holder.wait()


@pytest.mark.parametrize("argv,needle", [
    (["-S", "profile=nope"], "allowed: one of ['default', 'paper', 'smoke']"),
    (["-S", "neat.population=-3"], "neat.population"),
    (["-S", "neat.populaton=10"], "populaton"),
    (["-S", "population"], "expected KEY=VALUE"),
    (["-S", "params.yaml:neat.population=10"], "expected KEY=VALUE"),
    (["-S", "neat.population=10", "--name", "a b"], "'a b' is not a valid experiment name"),
])
def test_exp_run_refuses_bad_overrides_in_one_line_before_params_change(
        argv, needle, tmp_path, capsys, monkeypatch):
    import shutil
    from pathlib import Path

    repo = Path(__file__).resolve().parents[1]
    ws = tmp_path / "ws"
    (ws / "stages").mkdir(parents=True)
    shutil.copytree(repo / "conf", ws / "conf")
    (ws / "dvc.yaml").write_text("stages: {}\n")
    (ws / "stages" / "parallel.py").write_text("")
    (ws / "params.yaml").write_text("untouched: true\n")
    monkeypatch.chdir(ws)
    code, _, err = run(capsys, "exp", "run", *argv)
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and needle in err, err
    assert (ws / "params.yaml").read_text() == "untouched: true\n"


@pytest.mark.parametrize("argv, needle", [
    (["store", "rerecord", "paper", "--rebuild", "operator_large"],
     "--rebuild operator_large: a re-record proves the costly stages"),
    (["store", "rerecord", "paper", "--rebuild", "wvf_fr9"], "--rebuild wvf_fr9"),
    (["store", "rerecord", "paper", "--rebuild", "code"], "--rebuild code"),
    (["store", "check", "paper", "--rebuild", "paper"],
     "--rebuild: only for `store rerecord`, not `store check`"),
])
def test_rerecord_never_rebuilds_a_costly_stage_and_says_so_before_any_work(
        argv, needle, tmp_path, capsys, monkeypatch):
    ws = tmp_path / "ws"
    (ws / "stages").mkdir(parents=True)
    (ws / "dvc.yaml").write_text("stages: {}\n")
    (ws / "stages" / "parallel.py").write_text("")
    before = {p: p.read_bytes() for p in ws.rglob("*") if p.is_file()}
    monkeypatch.chdir(ws)
    code, _, err = run(capsys, *argv)
    assert code == 2 and needle in err.strip().splitlines()[-1], err
    assert {p: p.read_bytes() for p in ws.rglob("*") if p.is_file()} == before

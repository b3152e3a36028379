import json
from pathlib import Path

import numpy as np
import pytest

from neatcomp.evaluate import (
    Episodes,
    draw_episodes,
    evaluate_on,
    optimal_episode_returns,
    rollout,
    select_on_validation,
)
from neatcomp.evolve import NEATParams, load_neat_config, run_neat
from neatcomp.fitness import OperatorProblem
from neatcomp.mdp import greedy_actions
from neatcomp.operators import fixed_operator
from neatcomp.operators.genome import compile_genome
from tests.operators.test_genome import grown_genomes, make_config

REPO = Path(__file__).resolve().parents[1]


def problem(vi, kind="and", **kw):
    model, wvf = vi
    return OperatorProblem(model, wvf.q, wvf.compositions(kind), wvf.bounds, kind, **kw)


def _genomes(tmp_path, n_inputs=2, n=12):
    config = make_config(tmp_path, n_inputs, aggregations=("sum",))
    return [compile_genome(g, config) for g in grown_genomes(config, n, 5, max_mutations=8)]


def test_exact_fitness_is_mean_of_independent_over_all_pairs(vi9, tmp_path):
    model, wvf = vi9
    exact = problem(vi9, sampling="exact", episodes=25)
    comps = exact.comps
    compiled = _genomes(tmp_path)
    f_exact = exact.fitness_of(compiled, list(range(len(compiled))), generation=0)
    # Every (composition, start) pair as one episode, rolled out independently.
    C, S0 = len(comps), len(model.start_states)
    pairs = Episodes(np.repeat(np.arange(C), S0), np.tile(model.start_states, C))
    from neatcomp.evaluate import operator_inputs

    args = operator_inputs(wvf.q, comps, np.arange(C), wvf.bounds)
    for c, fe in zip(compiled, f_exact, strict=True):
        policy = greedy_actions(c(*args))
        res = rollout(model, policy, comps.target, pairs)
        assert fe == pytest.approx(25 * res.returns.mean(), abs=1e-9)


def test_exact_fitness_under_slip_is_expected_independent_fitness(tmp_path):
    from tests.conftest import _vi_set

    vi = _vi_set("9x9", slip=0.2)
    compiled = _genomes(tmp_path, n=3)
    exact = problem(vi, sampling="exact", episodes=25).fitness_of(compiled, [0, 1, 2], 0)
    ind = problem(vi, sampling="independent", episodes=25)
    draws = np.array([ind.fitness_of(compiled, [k, k, k], 0) for k in range(400)])
    se = draws.std(axis=0) / np.sqrt(len(draws))
    assert np.all(np.abs(draws.mean(axis=0) - exact) < 4 * se + 1e-9)


def test_fixed_operator_fitness_matches_evaluator(vi9):
    prob = problem(vi9, sampling="independent", episodes=25, seed=3)
    eps, _ = prob.draw(generation=4, key=9)
    model, wvf = vi9
    from neatcomp.evaluate import evaluate

    res = evaluate(model, wvf.q, prob.comps, fixed_operator("and"), eps, wvf.bounds)
    assert prob.fitness_of_callable(fixed_operator("and"), 4, 9) == pytest.approx(
        res.returns.sum())


def test_sampling_modes_draws(vi9, tmp_path):
    compiled = _genomes(tmp_path, n=2)
    shared = problem(vi9, sampling="shared", episodes=10)
    same = [compiled[0], compiled[0]]
    f = shared.fitness_of(same, [1, 2], 0)
    assert f[0] == f[1]  # shared draws: same genome, same fitness
    ind = problem(vi9, sampling="independent", episodes=10)
    g = ind.fitness_of(same, [1, 2], 0)
    assert ind.fitness_of(same, [1, 2], 0).tolist() == g.tolist()  # keyed draws repeat
    e1, _ = ind.draw(0, 1)
    e2, _ = ind.draw(0, 2)
    assert not np.array_equal(e1.start, e2.start)


def _run(vi, tmp_path, name, **kw):
    params = NEATParams(population=kw.pop("population", 30), generations=kw.pop("generations", 8))
    prob = problem(vi, sampling=kw.pop("sampling", "independent"), episodes=10, seed=11)
    return run_neat(prob, params, seed=11, config_path=tmp_path / f"{name}.ini", **kw)


def _fingerprint(result):
    return [(k, f, g, sorted((ck, c.weight, c.enabled) for ck, c in gen.connections.items()),
             sorted((nk, n.bias, n.activation) for nk, n in gen.nodes.items()))
            for k, f, g, gen in result.hall_of_fame + [result.final_best]]


def test_same_seed_same_genomes_for_one_or_two_workers(vi9, tmp_path):
    a = _run(vi9, tmp_path, "a", n_jobs=1)
    b = _run(vi9, tmp_path, "b", n_jobs=2)
    assert _fingerprint(a) == _fingerprint(b)
    assert a.history == b.history
    c = _run(vi9, tmp_path, "c", n_jobs=1)
    assert _fingerprint(a) == _fingerprint(c)


def test_killed_and_resumed_run_equals_uninterrupted(vi9, tmp_path):
    full = _run(vi9, tmp_path, "full", generations=12)
    ck = tmp_path / "ck"
    assert _run(vi9, tmp_path, "part", generations=12, checkpoint_dir=ck, checkpoint_every=3,
                stop_after=7) is None  # "killed" after the checkpoint at generation 6
    assert (ck / "checkpoint.pkl").exists()
    resumed = _run(vi9, tmp_path, "part", generations=12, checkpoint_dir=ck, checkpoint_every=3)
    assert _fingerprint(resumed) == _fingerprint(full)
    assert resumed.history == full.history


def test_a_run_sets_the_garbage_collector_only_while_it_runs(vi9, tmp_path):
    """During the generations objects from before the run are frozen and collections are
    rarer; after it (finished, stopped early or failed) the collector is as it was."""
    import gc

    before, seen = gc.get_threshold(), []

    def watch(row):
        seen.append((gc.get_threshold()[0], gc.get_freeze_count() > 0))
        if row["generation"] == 2 and len(seen) == 3 and fail:
            raise RuntimeError("stop")

    fail = False
    _run(vi9, tmp_path, "a", generations=3, listeners=[watch])
    assert seen == [(50_000, True)] * 3
    assert gc.get_threshold() == before and gc.get_freeze_count() == 0
    _run(vi9, tmp_path, "b", generations=5, stop_after=2)
    assert gc.get_threshold() == before and gc.get_freeze_count() == 0
    seen.clear()
    fail = True
    with pytest.raises(RuntimeError, match="stop"):
        _run(vi9, tmp_path, "c", generations=5, listeners=[watch])
    assert gc.get_threshold() == before and gc.get_freeze_count() == 0


def test_checkpoint_of_another_run_is_refused(vi9, tmp_path):
    ck = tmp_path / "ck"
    _run(vi9, tmp_path, "x", generations=6, checkpoint_dir=ck, checkpoint_every=2, stop_after=3)
    with pytest.raises(ValueError, match="another run"):
        _run(vi9, tmp_path, "x", generations=6, population=31, checkpoint_dir=ck,
             checkpoint_every=2)


def test_neat_finds_near_optimal_and_on_optimal_wvfs(vi9, tmp_path):
    """min is expressible (relu + identity), so a modest run gets within 2% of optimum."""
    model, wvf = vi9
    prob = problem(vi9, sampling="exact", episodes=25, seed=0)
    result = run_neat(prob, NEATParams(population=50, generations=30), seed=0,
                      config_path=tmp_path / "c.ini")
    cands = [(f"best_{i:02d}", compile_genome(g, result.config))
             for i, (_, _, _, g) in enumerate(result.hall_of_fame)]
    cands.append(("final_best", compile_genome(result.final_best[3], result.config)))
    chosen, _ = select_on_validation(model, wvf.q, prob.comps, wvf.bounds, cands, 1000, 0)
    eps, uni = draw_episodes(model, len(prob.comps), 10_000, 0, stream=2)
    learned = evaluate_on(model, wvf.q, prob.comps, dict(cands)[chosen], wvf.bounds, eps, uni)
    optimum = optimal_episode_returns(model, prob.comps, eps).mean()
    assert learned.returns.mean() >= optimum - 0.02 * abs(optimum)


@pytest.mark.parametrize("kwargs,match", [
    ({"population": 1}, "neat.population"),
    ({"population": -3}, "neat.population"),
    ({"generations": 0}, "neat.generations"),
    ({"activations": ("relu", "cube")}, "neat.activations"),
    ({"survival_threshold": 1.5}, "neat.survival_threshold"),
])
def test_invalid_neat_params(kwargs, match):
    with pytest.raises(ValueError, match=match):
        NEATParams(**kwargs)


def test_unknown_neat_key():
    with pytest.raises(ValueError, match="unknown keys"):
        NEATParams.from_dict({"populaton": 10})


def test_config_ini_is_saved_and_loadable(vi9, tmp_path):
    _run(vi9, tmp_path, "cfg", generations=2)
    cfg = load_neat_config(tmp_path / "cfg.ini")
    assert cfg.pop_size == 30 and cfg.genome_config.num_inputs == 2


def test_cli_learn_operator_folder(vi9, tmp_path, capsys):
    from neatcomp.cli import main

    _, wvf = vi9
    wvf.save(tmp_path / "vi.npz")
    out = tmp_path / "run"
    code = main(["learn-operator", "--wvf", str(tmp_path / "vi.npz"), "--composition", "not",
                 "--generations", "4", "--population", "20", "--episodes", "10", "--seed", "2",
                 "--out", str(out), "--no-progress", "--validation-episodes", "100"])
    assert code == 0
    summary = json.loads((out / "summary.json").read_text())
    assert len(summary["genomes"]) == 11 and summary["selected"]
    assert not any("seconds" in k for k in summary)  # the cost is apart from the results
    timing = json.loads((out / "timing.json").read_text())
    assert timing["eval_seconds"] > 0 and timing["neat_seconds"] > 0
    for name in ("best_00", "best_09", "final_best"):
        assert (out / "genomes" / f"{name}.pkl").exists()
        assert json.loads((out / "genomes" / f"{name}.json").read_text())["metadata"]
    assert (out / "config.ini").exists() and (out / "history.csv").exists()
    assert (out / "dvclive" / "metrics.json").exists()
    capsys.readouterr()
    code = main(["evaluate", "--wvf", str(tmp_path / "vi.npz"), "--composition", "not",
                 "--operator", str(out), "--episodes", "300", "--json"])
    assert code == 0 and json.loads(capsys.readouterr().out)["episodes"] == 300


def test_cli_invalid_neat_param_fails_before_work(vi9, tmp_path, capsys):
    from neatcomp.cli import main

    _, wvf = vi9
    wvf.save(tmp_path / "vi.npz")
    code = main(["learn-operator", "--wvf", str(tmp_path / "vi.npz"), "--composition", "and",
                 "--generations", "4", "--population", "1", "--episodes", "10",
                 "--out", str(tmp_path / "run")])
    assert code == 2 and "neat.population" in capsys.readouterr().err
    assert not (tmp_path / "run").exists()


def test_counter_uniforms_are_uniform_and_batch_independent():
    from scipy import stats

    from neatcomp.fitness import counter_uniforms

    keys = np.arange(2000, dtype=np.uint64)
    u = counter_uniforms((7, 0, 3), keys, 50)
    assert u.min() >= 0.0 and u.max() < 1.0
    assert stats.kstest(u.ravel(), "uniform").pvalue > 1e-3
    assert abs(np.corrcoef(u[:, 0], u[:, 1])[0, 1]) < 0.1
    alone = counter_uniforms((7, 0, 3), keys[[5]], 50)
    np.testing.assert_array_equal(alone[0], u[5])
    assert not np.array_equal(counter_uniforms((7, 0, 4), keys[[5]], 50), alone)


def test_draws_cover_compositions_and_starts(vi9):
    prob = problem(vi9, sampling="independent", episodes=25, seed=1)
    draws = prob.draw_many(0, list(range(400)))
    comps = np.concatenate([d[0].composition for d in draws])
    starts = np.concatenate([d[0].start for d in draws])
    counts = np.bincount(comps, minlength=len(prob.comps))
    assert counts.min() > 0.7 * counts.mean()
    assert set(starts.tolist()) == set(vi9[0].start_states.tolist())


def test_undeduplicated_path_gives_the_same_fitness(vi9, tmp_path, monkeypatch):
    """Large problems skip the input deduplication; results must not change."""
    import neatcomp.fitness as fit

    compiled = _genomes(tmp_path, n=6)
    keys = list(range(6))
    for sampling in ("independent", "exact"):
        a = problem(vi9, sampling=sampling, episodes=20, seed=4).fitness_of(compiled, keys, 3)
        monkeypatch.setattr(fit, "_DEDUPE_VALUES", 0)
        monkeypatch.setattr(fit, "_FULL_TABLE_VALUES", 0)
        b = problem(vi9, sampling=sampling, episodes=20, seed=4).fitness_of(compiled, keys, 3)
        monkeypatch.undo()
        np.testing.assert_array_equal(a, b)


@pytest.fixture(scope="module")
def boxman_vi():
    from neatcomp.envs.boxman import BoxmanEnv, base_desired
    from neatcomp.mdp import tabular_model, value_iteration_wvf
    from neatcomp.wvf.deep import set_desired
    from neatcomp.wvf.store import WVFSet

    env = BoxmanEnv()
    model = tabular_model(env)
    desired = set_desired(base_desired())
    wvf = WVFSet(q=value_iteration_wvf(model, desired), desired=desired, goals=model.goals)
    return env, model, wvf


def test_env_steps_equal_an_independent_count_in_the_environment(boxman_vi, tmp_path):
    """The steps a generation's rollouts report equal stepping the gymnasium env itself."""
    env, model, wvf = boxman_vi
    comps = wvf.compositions("and")
    prob = OperatorProblem(model, wvf.q, comps, wvf.bounds, "and", episodes=15, seed=3)
    compiled = _genomes(tmp_path, n=6)
    keys = [11, 12, 13, 14, 15, 16]
    prob.fitness_of(compiled, keys, generation=2)
    total = 0
    for c, key in zip(compiled, keys, strict=True):
        episodes, _ = prob.draw(2, key)
        policy = prob.policies(c.structure, c.params[None], np.arange(len(comps)))[0]
        for comp, start in zip(episodes.composition, episodes.start, strict=True):
            task = [int(g) for g in np.flatnonzero(comps.target[comp])]
            _, info = env.reset(options={"start": int(start), "task": task})
            while True:
                _, _, term, trunc, info = env.step(int(policy[comp, info["state"]]))
                total += 1
                if term or trunc:
                    break
    assert prob.last_steps == total > 0


def test_run_counts_training_steps_and_fine_tuning_starts_from_given_genomes(boxman_vi,
                                                                            tmp_path):
    _, model, wvf = boxman_vi
    prob = OperatorProblem(model, wvf.q, wvf.compositions("and"), wvf.bounds, "and",
                           episodes=5, seed=0)
    first = run_neat(prob, NEATParams(population=12, generations=4), seed=0,
                     config_path=tmp_path / "a.ini")
    steps = [row["env_steps"] for row in first.history]
    assert steps == sorted(steps) and steps[0] > 0
    seeds = [g for _, _, _, g in first.hall_of_fame[:3]]
    tuned = run_neat(prob, NEATParams(population=12, generations=1), seed=5,
                     config_path=tmp_path / "b.ini", initial_genomes=seeds)
    transplanted = {(compile_genome(g, first.config).structure,
                     compile_genome(g, first.config).params.tobytes()) for g in seeds}
    gen0 = {(compile_genome(g, tuned.config).structure,
             compile_genome(g, tuned.config).params.tobytes())
            for _, _, gen, g in tuned.hall_of_fame if gen == 0}
    assert transplanted <= gen0


def test_a_resumed_run_folder_equals_an_uninterrupted_one(vi9, tmp_path):
    """learn_and_save killed after a checkpoint and started again: the same genomes, history,
    selection and dvclive curves as a run that was never stopped."""
    from neatcomp.evolve import learn_and_save
    from neatcomp.io import dvclive_logger
    from neatcomp.reporters import DvcliveReporter

    params = NEATParams(population=20, generations=9)
    prob = problem(vi9, sampling="shared", episodes=5, seed=4)
    learn_and_save(prob, params, 4, tmp_path / "full", validation_episodes=50)
    part = tmp_path / "part"
    live = dvclive_logger(part / "dvclive")
    assert run_neat(prob, params, 4, config_path=part / "config.ini",
                    checkpoint_dir=part / "checkpoints", checkpoint_every=2,
                    listeners=[DvcliveReporter(live)], stop_after=5) is None
    learn_and_save(prob, params, 4, part, checkpoint_every=2, validation_episodes=50)

    def curves(run):
        tsv = sorted((run / "dvclive" / "plots" / "metrics").glob("*.tsv"))
        return {p.name: p.read_text().splitlines() for p in tsv}

    full, resumed = curves(tmp_path / "full"), curves(part)
    assert full == resumed and len(full["max_fitness.tsv"]) == 1 + 9
    for name in ("history.csv", "selection.json", "genomes/best_00.json",
                 "genomes/final_best.json", "config.ini"):
        assert (part / name).read_bytes() == (tmp_path / "full" / name).read_bytes(), name


def test_the_dvclive_logger_writes_dvclives_files_without_reading_them_back(tmp_path,
                                                                           monkeypatch):
    """The same files as a plain dvclive Live, inside a DVC pipeline and with a Studio token
    set, and yet no step reads a metric's history back (dvclive does so for Studio, on every
    step: quadratic in a run's generations) or writes a file, no DVC repository is opened
    and nothing is sent to Studio or VS Code."""
    import dvclive.live
    import dvclive.studio
    import dvclive.vscode
    from dvclive import Live

    from neatcomp.io import dvclive_logger

    monkeypatch.setenv("DVC_ROOT", str(REPO))
    monkeypatch.setenv("DVC_STUDIO_TOKEN", "not-a-token")
    monkeypatch.setenv("DVC_STUDIO_OFFLINE", "true")  # the plain Live must not reach out

    def log(live, before_end=lambda: None):
        for step in range(30):
            live.log_metric("max_fitness", -30.0 + step)
            live.log_metric("species", 3 + step % 4)
            live.next_step()
        before_end()
        live.end()

    log(Live(dir=str(tmp_path / "plain"), save_dvc_exp=False, dvcyaml=None, report=None))

    def never(what):
        def called(*args, **kwargs):
            raise AssertionError(f"the logger {what}")
        return called

    monkeypatch.setattr(dvclive.live, "parse_metrics", never("read the metrics back"))
    monkeypatch.setattr(dvclive.live, "get_dvc_repo", never("opened the DVC repository"))
    monkeypatch.setattr(dvclive.studio, "post_live_metrics", never("posted to Studio"))
    monkeypatch.setattr(dvclive.vscode, "_write_file", never("signalled VS Code"))
    monkeypatch.delenv("DVC_STUDIO_OFFLINE")

    def nothing_written_per_step():  # each file is written once, when the logger ends
        assert not (tmp_path / "ours" / "plots").exists()
        assert not (tmp_path / "ours" / "metrics.json").exists()

    log(dvclive_logger(tmp_path / "ours"), nothing_written_per_step)
    files = sorted(p.relative_to(tmp_path / "ours") for p in (tmp_path / "ours").rglob("*")
                   if p.is_file())
    assert files and files == sorted(p.relative_to(tmp_path / "plain")
                                     for p in (tmp_path / "plain").rglob("*") if p.is_file())
    for f in files:
        assert (tmp_path / "ours" / f).read_bytes() == (tmp_path / "plain" / f).read_bytes(), f

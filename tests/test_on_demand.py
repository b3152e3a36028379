"""Greedy actions computed only where episodes go give the fitness of the full tables."""

from pathlib import Path

import numpy as np
import pytest

from neatcomp.envs.fourrooms import FourRoomsEnv
from neatcomp.fitness import OperatorProblem
from neatcomp.operators.genome import compile_genome
from tests.neat_trace import _q_learned
from tests.operators.test_genome import grown_genomes, make_config


@pytest.fixture(scope="module")
def q13():
    return _q_learned(FourRoomsEnv(layout="13x13"), 1500)


@pytest.fixture(scope="module")
def q9_slip():
    return _q_learned(FourRoomsEnv(layout="9x9", slip=0.1), 400)


@pytest.fixture(scope="module")
def boxman_q():
    from neatcomp.envs.boxman import BoxmanEnv

    return _q_learned(BoxmanEnv(), 400)


def _compiled(tmp_path, n_inputs, n, seed=5):
    """n sum-aggregated genomes (one C call evaluates them all) and 4 of any aggregation
    (most evaluated structure by structure in numpy)."""
    config = make_config(tmp_path, n_inputs, aggregations=("sum",))
    out = [compile_genome(g, config) for g in grown_genomes(config, n, seed, max_mutations=12)]
    (tmp_path / "any").mkdir(exist_ok=True)
    mixed = make_config(tmp_path / "any", n_inputs)
    return out + [compile_genome(g, mixed)
                  for g in grown_genomes(mixed, 4, seed, max_mutations=12)]


def _problem(case, kind, **kw):
    model, wvf = case
    return OperatorProblem(model, wvf.q, wvf.compositions(kind), wvf.bounds, kind, seed=7, **kw)


@pytest.mark.parametrize("case", ["q13", "q9_slip", "boxman_q", "vi9"])
@pytest.mark.parametrize("kind, sampling, fitness", [
    ("and", "independent", "return"), ("or", "shared", "success"),
    ("not", "independent", "return")])
def test_on_demand_and_table_give_identical_fitness(case, kind, sampling, fitness, tmp_path,
                                                     request):
    wvfs = request.getfixturevalue(case)
    compiled = _compiled(tmp_path, 3 if kind == "not" else 2, 14)
    compiled += compiled[:2]  # clones: the same genome twice in a generation
    keys = list(range(40, 40 + len(compiled)))
    out = {}
    for evaluation in ("table", "on_demand"):
        prob = _problem(wvfs, kind, sampling=sampling, fitness=fitness, episodes=20,
                        evaluation=evaluation)
        out[evaluation] = (prob.fitness_of(compiled, keys, generation=5), prob.last_steps)
    np.testing.assert_array_equal(out["table"][0], out["on_demand"][0])
    assert out["table"][1] == out["on_demand"][1] > 0


def test_auto_computes_13x13_on_demand_and_times_both_paths_elsewhere(q13, vi9, tmp_path):
    """Where the table is feasible, "auto" times one call of each path and takes the faster;
    every call gives the table's fitness."""
    assert _problem(q13, "and")._path() == ("on_demand", False)
    compiled = _compiled(tmp_path, 2, 10)
    keys = list(range(len(compiled)))
    table = _problem(vi9, "and", evaluation="table")
    auto = _problem(vi9, "and")
    paths = []
    for generation in range(4):
        paths.append(auto._path())
        auto._calls -= 1  # _path counts a call; let fitness_of count it again
        np.testing.assert_array_equal(auto.fitness_of(compiled, keys, generation),
                                      table.fitness_of(compiled, keys, generation))
    assert paths[:2] == [("table", True), ("on_demand", True)]
    faster = min(auto._seconds, key=auto._seconds.get)
    assert paths[2:] == [(faster, False)] * 2
    with pytest.raises(ValueError, match="evaluation"):
        _problem(vi9, "and", evaluation="lazy")


def test_13x13_fitness_equals_stepping_the_env_with_each_composed_policy(q13, tmp_path):
    """24 genomes (20 sum-aggregated): the fitness of NEAT equals rolling out, in the
    gymnasium env itself, the greedy policy of the genome's composed WVF (every state
    tabulated)."""
    model, wvf = q13
    env = FourRoomsEnv(layout="13x13")
    prob = _problem(q13, "and", episodes=10)  # auto: on demand in 13x13
    compiled = _compiled(tmp_path, 2, 20, seed=8)
    keys = list(range(100, 100 + len(compiled)))
    fit = prob.fitness_of(compiled, keys, generation=3)
    comps = prob.comps
    for c, key, f in zip(compiled, keys, fit, strict=True):
        episodes, _ = prob.draw(3, key)
        total = 0.0
        for comp, start in zip(episodes.composition, episodes.start, strict=True):
            i, j = comps.operands[comp]
            policy = c(wvf.q[i], wvf.q[j]).max(axis=-2).argmax(axis=-1)  # (S,)
            task = [int(g) for g in np.flatnonzero(comps.target[comp])]
            _, info = env.reset(options={"start": int(start), "task": task})
            while True:
                _, reward, term, trunc, info = env.step(int(policy[info["state"]]))
                total += reward
                if term or trunc:
                    break
        assert f == pytest.approx(total, abs=1e-9)


@pytest.mark.parametrize("case", ["q13", "q9_slip", "vi9"])
@pytest.mark.parametrize("kind", ["and", "or", "not"])
def test_many_operators_in_one_rollout_equal_each_alone(case, kind, tmp_path, request):
    """neatcomp.evaluate.evaluate_many (every candidate in one lockstep rollout, composed
    only where episodes go) gives each candidate's evaluate_on results bit for bit, and so
    the same validation choice and scores as candidate after candidate."""
    from neatcomp.evaluate import VALIDATION_STREAM, draw_episodes, evaluate_many, evaluate_on
    from neatcomp.operators import fixed_operator
    from neatcomp.operators.approx import alpha_grid, approximation

    model, wvf = request.getfixturevalue(case)
    comps = wvf.compositions(kind)
    ops = [fixed_operator(kind)] + _compiled(tmp_path, 3 if kind == "not" else 2, 4)
    if kind != "not":
        ops += [approximation(name, a) for name in ("boltzmann", "mellowmax")
                for a in alpha_grid()[::9]]
    eps, uni = draw_episodes(model, len(comps), 300, 3, VALIDATION_STREAM)
    many = evaluate_many(model, wvf.q, comps, ops, wvf.bounds, eps, uni)
    assert len(many) == len(ops)
    for op, got in zip(ops, many, strict=True):
        alone = evaluate_on(model, wvf.q, comps, op, wvf.bounds, eps, uni)
        for field in ("returns", "success", "lengths"):
            np.testing.assert_array_equal(getattr(got, field), getattr(alone, field))
            assert getattr(got, field).mean() == getattr(alone, field).mean()


@pytest.mark.parametrize("case", ["q13", "q9_slip", "boxman_q", "vi9"])
@pytest.mark.parametrize("kind, fitness", [("and", "return"), ("or", "success"),
                                           ("not", "return")])
def test_the_rollout_in_c_equals_the_lockstep_rollout_in_numpy(case, kind, fitness, tmp_path,
                                                               request, monkeypatch):
    """Sum-aggregated networks (and one whose output no input reaches) roll out in one C
    call (neatcomp.evaluate.rollout_networks): the same fitness and steps as the numpy
    lockstep, and as the full tables."""
    import neatcomp.fitness as fitness_module
    from neatcomp.operators.genome import CompiledGenome

    wvfs = request.getfixturevalue(case)
    n_in = 3 if kind == "not" else 2
    compiled = _compiled(tmp_path, n_in, 14)[:14]  # the sum-aggregated ones
    compiled += [compiled[0], CompiledGenome((tuple(range(-1, -n_in - 1, -1)), 0, ()),
                                             np.zeros(0))]
    keys = list(range(7, 7 + len(compiled)))

    def fitness_of(evaluation):
        prob = _problem(wvfs, kind, fitness=fitness, episodes=20, evaluation=evaluation)
        return prob.fitness_of(compiled, keys, generation=2), prob.last_steps

    def numpy_lockstep_only(*args, **kwargs):
        raise AssertionError("the numpy lockstep ran where the C rollout should")

    with monkeypatch.context() as m:
        m.setattr(fitness_module, "rollout_on_demand", numpy_lockstep_only)
        in_c = fitness_of("on_demand")
    with monkeypatch.context() as m:
        m.setattr(fitness_module, "rollout_networks", lambda *args, **kwargs: None)
        in_numpy = fitness_of("on_demand")
    table = fitness_of("table")
    for other in (in_numpy, table):
        np.testing.assert_array_equal(in_c[0], other[0])
        assert in_c[1] == other[1] > 0


def test_the_rollout_in_c_refuses_arrays_that_disagree(vi9, tmp_path):
    from neatcomp.evaluate import Episodes, rollout_networks
    from neatcomp.operators.genome import network_table

    model, wvf = vi9
    c = _compiled(tmp_path, 2, 2)[0]
    table = network_table([(c.structure, c.params)])
    comps = wvf.compositions("and")
    good = dict(row_genome=np.array([0]), row_inputs=comps.operands[:1],
                target=comps.target[:1])
    episodes = Episodes(np.array([0, 0]), model.start_states[:2])
    assert len(rollout_networks(model, wvf.q, table, episodes=episodes, **good).returns) == 2
    bad = [{**good, "row_genome": np.array([1])},  # no such network
           {**good, "row_inputs": np.array([[0, len(wvf.q)]])},  # no such WVF row
           {**good, "target": comps.target[:1, :-1]}]  # too few goals
    for args in bad:
        with pytest.raises(ValueError, match="rollout_networks"):
            rollout_networks(model, wvf.q, table, episodes=episodes, **args)
    with pytest.raises(ValueError, match="rollout_networks"):
        rollout_networks(model, wvf.q, table, episodes=Episodes(np.array([1]),
                                                                model.start_states[:1]), **good)


@pytest.mark.parametrize("case, kind", [("q9_slip", "and"), ("vi9", "not")])
def test_a_production_run_is_the_same_on_the_fast_paths_and_the_old_ones(case, kind, tmp_path,
                                                                         request, monkeypatch):
    """A run folder at the paper profile's NEAT settings (population 300, 25 independent
    episodes, lean genomes), a few generations: the C rollout and the offline dvclive logger
    give the files of the numpy lockstep and dvclive's own Live, byte for byte."""
    import dvclive

    import neatcomp.evolve as evolve_module
    import neatcomp.fitness as fitness_module
    from neatcomp.evolve import NEATParams, learn_and_save

    params = NEATParams(population=300, generations=4, prune_dead_nodes=True)

    def run(out):
        prob = _problem(request.getfixturevalue(case), kind, episodes=25)
        learn_and_save(prob, params, 3, out, validation_episodes=200)
        return {p.relative_to(out): p.read_bytes() for p in sorted(out.rglob("*"))
                if p.is_file() and p.name != "timing.json"}

    fast = run(tmp_path / "fast")
    with monkeypatch.context() as m:
        m.setattr(fitness_module, "rollout_networks", lambda *args, **kwargs: None)
        m.setattr(evolve_module, "dvclive_logger", lambda path: dvclive.Live(
            dir=str(path), save_dvc_exp=False, dvcyaml=None, report=None))
        old = run(tmp_path / "old")
    assert Path("history.csv") in fast and Path("genomes/final_best.json") in fast
    assert fast.keys() == old.keys()
    assert [f for f in fast if fast[f] != old[f]] == []

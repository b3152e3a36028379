"""Performance benchmarks (``make bench``): ratios against a baseline measured in the same run.

1. compiled genome vs ``FeedForwardNetwork.activate`` on 10^4 and 10^6 values, genomes of
   growing size;
2. fitness of one genome (25 episodes, 9x9 AND): ours vs a literal Algorithm 2 that calls
   ``activate`` for every (goal, action) value at each step;
3. NEAT generations at population 300 on 9x9 AND: evaluation vs neat-python bookkeeping;
4. whole NEAT runs at the paper profile's sizes and hyperparameters (3000 x 300 x 25, one
   core) on 9x9 AND at 60% and 13x13 AND at 50% optimality (WVFs by the pipeline's protocol):
   wall time, evaluation and neat-python bookkeeping per generation at generations 1, 1000
   and 3000 with the genome sizes there, and the evaluation against a literal Algorithm 2
   timed on genomes of the same run (``--only runs``; ``--generations`` shortens them);
5. two jobs at once against one at a time, NEAT runs and one-core work: what running stages
   in parallel can gain on this machine (``--only pair``; benchmarks/pair.py);
6. ``dvc exp run`` against ``dvc repro`` on generated projects of N trivial stages, with the
   recordings ``dvc exp save`` and ``dvc exp run`` once all is done, and a profile of where
   ``dvc exp run``'s time goes (``--only exp``; benchmarks/exp_run.py; ``--exp-sizes``);
7. the CPU an idle local Dask cluster of ``neatcomp repro`` takes from the stages beside it,
   ours against Dask's default monitoring (``--only cluster``; benchmarks/cluster.py).

Prints a table and writes ``benchmarks/results.json`` (or ``--out``).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import platform
import random
import time
from pathlib import Path

import numpy as np
from neat.reporting import BaseReporter

from benchmarks.cluster import bench_cluster, print_cluster
from benchmarks.exp_run import HEADER, SIZES, bench_exp_run, print_exp_run
from benchmarks.pair import bench_pair, print_pair


def _timeit(fn, repeat=3):
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


def _vi9():
    from neatcomp.envs.fourrooms import FourRoomsEnv
    from neatcomp.mdp import tabular_model, value_iteration_wvf
    from neatcomp.tasks import desired_matrix, pairwise_base_tasks
    from neatcomp.wvf import WVFSet

    model = tabular_model(FourRoomsEnv(layout="9x9"))
    desired = desired_matrix(pairwise_base_tasks(4), 4)
    return model, WVFSet(value_iteration_wvf(model, desired), desired, model.goals)


def _learned9(optimality=0.6, seed=0):
    """A Q-learned 9x9 WVF set at ``optimality`` by the pipeline's protocol (the F4 setting)."""
    model, wvf, _ = _protocol_wvf("fr9", optimality, seed)
    return model, wvf


def _config(tmp: Path):
    from neatcomp.evolve import NEATParams, load_neat_config, neat_config_text

    params = NEATParams(population=10, generations=1, node_add_prob=0.5, conn_add_prob=0.6)
    path = tmp / "bench.ini"
    path.write_text(neat_config_text(params, 2, seed=0))
    return load_neat_config(path)


def _genomes_by_size(config, sizes=(2, 4, 10)):
    """One mutated genome per target node count whose output depends on its inputs.

    Size 2 is the initial topology (one hidden node, fully connected); the activations
    are whatever mutation produced, so transcendental ones (sigmoid, tanh, sin, softplus)
    appear as in real runs.
    """
    from neat.innovation import InnovationTracker

    from neatcomp.operators.genome import compile_genome

    random.seed(0)
    config.genome_config.innovation_tracker = InnovationTracker()
    found = {}
    for key in range(20000):
        g = config.genome_type(key)
        g.configure_new(config.genome_config)
        for _ in range(random.randint(0, 60) if key else 0):
            g.mutate(config.genome_config)
        c = compile_genome(g, config)
        if c.n_links < c.n_nodes + 1:  # outputs that ignore an input or are constant
            continue
        for s in sizes:
            if c.n_nodes == s and s not in found:
                found[s] = g
        if len(found) == len(sizes):
            break
    return [found[s] for s in sizes if s in found]


def _activations(c) -> str:
    return ",".join(sorted({node[1] for node in c.structure[2]}))


def bench_compiler(config, n_values=(10_000, 1_000_000)):
    import neat

    from neatcomp.operators.genome import compile_genome

    rows = []
    rng = np.random.default_rng(0)
    for g in _genomes_by_size(config):
        comp = compile_genome(g, config)
        net = neat.nn.FeedForwardNetwork.create(g, config)
        for n in n_values:
            x = rng.normal(-5, 8, size=(n, 2))
            xs = x.tolist()
            t_ref = _timeit(lambda: [net.activate(r) for r in xs], repeat=1)
            t_ours = _timeit(lambda: comp(x[:, 0], x[:, 1]), repeat=3)
            same = bool(np.array_equal(comp(x[:1000, 0], x[:1000, 1]),
                                       np.array([net.activate(r)[0] for r in xs[:1000]])))
            rows.append({"benchmark": "compiled vs activate", "nodes": comp.n_nodes,
                         "links": comp.n_links, "activations": _activations(comp),
                         "values": n, "activate_s": t_ref,
                         "compiled_s": t_ours, "ratio": t_ref / t_ours, "checked": same})
    return rows


def bench_libm(n=1_000_000):
    """Cost of the exact activations alone (the C helper), ns per value: the floor of any
    bit-exact evaluation, since each such node needs one libm call per value."""
    from neatcomp.operators.genome import ACTIVATIONS

    x = np.random.default_rng(1).normal(-5, 8, n)
    return {name: _timeit(lambda name=name: ACTIVATIONS[name](x)) / n * 1e9
            for name in ("sigmoid", "tanh", "sin", "softplus", "relu", "identity")}


def _literal_fitness(net, problem, eps):
    """Thesis Algorithm 2 taken literally: activate() per (goal, action) value per step."""
    model, comps, q = problem.model, problem.comps, problem.q
    G, A = q.shape[2], q.shape[3]
    goal_r = np.where(comps.target, model.desired_reward, model.undesired_reward)
    total = 0.0
    for c, s in zip(eps.composition.tolist(), eps.start.tolist(), strict=True):
        i, j = comps.operands[c]
        for _ in range(model.max_steps):
            vals = [[net.activate([q[i, s, g, a], q[j, s, g, a]])[0] for a in range(A)]
                    for g in range(G)]
            a = int(np.argmax(np.max(np.array(vals), axis=0)))
            goal = model.terminal_goal[s, a]
            if goal >= 0:
                total += goal_r[c, goal]
                break
            total += model.step_reward
            s = int(model.next_state[s, a])
    return total


def bench_fitness(config, wvfs):
    import neat

    from neatcomp.fitness import OperatorProblem
    from neatcomp.operators.genome import compile_genome

    model, wvf = wvfs
    prob = OperatorProblem(model, wvf.q, wvf.compositions("and"), wvf.bounds, "and",
                           episodes=25, seed=0)
    rows = []
    for g in _genomes_by_size(config):
        net = neat.nn.FeedForwardNetwork.create(g, config)
        eps, _ = prob.draw(0, 1)
        t_ref = _timeit(lambda: _literal_fitness(net, prob, eps), repeat=3)
        ref = _literal_fitness(net, prob, eps)

        def ours():
            prob._policy_cache.clear()  # no help from earlier repeats
            c = compile_genome(g, config)
            return prob.fitness_of([c], [1], 0)[0]

        t_ours = _timeit(ours, repeat=5)
        rows.append({"benchmark": "fitness of one genome (25 episodes, 9x9 AND)",
                     "nodes": compile_genome(g, config).n_nodes, "literal_s": t_ref,
                     "ours_s": t_ours, "ratio": t_ref / t_ours,
                     "same_fitness": bool(np.isclose(ref, ours()))})
    return rows


def bench_generations(tmp: Path, wvfs, label, generations=100):
    import neat

    from neatcomp.evolve import NEATParams, run_neat
    from neatcomp.fitness import OperatorProblem
    from neatcomp.operators.genome import compile_genome

    model, wvf = wvfs
    prob = OperatorProblem(model, wvf.q, wvf.compositions("and"), wvf.bounds, "and",
                           episodes=25, seed=0)
    t = time.perf_counter()
    res = run_neat(prob, NEATParams(population=300, generations=generations), seed=0,
                   config_path=tmp / "gen.ini")
    wall = time.perf_counter() - t
    ev, nb = res.eval_seconds / generations, res.neat_seconds / generations
    # Literal baseline on ten genomes of the last generation, scaled to the population.
    sample = [g for _, _, _, g in res.hall_of_fame[:10]]
    eps, _ = prob.draw(0, 1)
    t_lit = np.mean([_timeit(lambda g=g: _literal_fitness(
        neat.nn.FeedForwardNetwork.create(g, res.config), prob, eps), repeat=1) for g in sample])
    sizes = [compile_genome(g, res.config).n_nodes for g in sample]
    return [{"benchmark": f"NEAT generation, population 300 (mean of {generations}), {label}",
             "eval_s_per_gen": ev, "neat_s_per_gen": nb, "wall_s": wall,
             "literal_eval_s_per_gen_projected": 300 * t_lit,
             "ratio_eval": 300 * t_lit / ev, "mean_nodes_sampled": float(np.mean(sizes))}]


class _GenerationClock(BaseReporter):
    """A neat-python reporter timing each generation: evaluation (start to post_evaluate)
    and bookkeeping (post_evaluate to end_generation: reproduction and speciation)."""

    def __init__(self):
        self.rows: list[dict] = []

    def start_generation(self, generation):
        self._start, self._generation = time.perf_counter(), generation

    def post_evaluate(self, config, population, species, best_genome):
        self._evaluated = time.perf_counter()
        self.genomes = list(population.values())  # the last evaluated generation
        nodes = [len(g.nodes) for g in population.values()]
        enabled = [sum(c.enabled for c in g.connections.values()) for g in population.values()]
        self.rows.append({"generation": self._generation, "eval_s": self._evaluated - self._start,
                          "mean_nodes": float(np.mean(nodes)),
                          "mean_enabled_connections": float(np.mean(enabled)),
                          "species": len(species.species)})

    def end_generation(self, config, population, species_set):
        self.rows[-1]["neat_s"] = time.perf_counter() - self._evaluated


def _protocol_wvf(env_key: str, level: float, seed: int = 0):
    """A WVF set as the pipeline makes it: N measured by the base profile's convergence
    settings under its WVF protocol (learner and N definition), then round(level * N)
    episodes of Q-learning with that learner (neatcomp.wvf.protocol)."""
    from neatcomp.config import Params
    from neatcomp.envs import make_env
    from neatcomp.mdp import tabular_model
    from neatcomp.wvf.protocol import convergence_count, train_at_optimality
    from stages.compose import compose

    params = Params(compose([]))
    env_config = params.env_config(env_key)
    conv = params.convergence
    definition, value_tolerance = params.wvf_convergence
    n = convergence_count(make_env(env_config), conv.max_episodes[env_key],
                          conv.eval_every[env_key], conv.seed, params.wvf_learner, definition,
                          value_tolerance).n
    wvf = train_at_optimality(make_env(env_config), level, n, seed, params.wvf_learner)
    return tabular_model(make_env(env_config)), wvf, n


def _boxman_trained():
    """Boxman with a multi-head DQN of 2000 steps and its tabulated WVF set:
    (env, model, images, checkpoint, wvf)."""
    from neatcomp.envs.boxman import BoxmanEnv, base_desired
    from neatcomp.mdp import tabular_model
    from neatcomp.wvf.deep import (
        DQNConfig,
        render_table,
        set_desired,
        tabulate_checkpoint,
        train_deep_networks,
    )

    env = BoxmanEnv()
    model = tabular_model(env)
    images = render_table(env)
    ckpt, _ = train_deep_networks(model, images, set_desired(base_desired()), 2000, 0,
                                  DQNConfig(multitask=True))
    return env, model, images, ckpt, tabulate_checkpoint(model, images, ckpt, "benchmark")


def _boxman_wvf():
    """Tabulated multi-head DQN WVFs of Boxman (2000 steps, as the Boxman benchmark)."""
    _, model, _, _, wvf = _boxman_trained()
    return model, wvf


@contextlib.contextmanager
def _old_paths():
    """The evaluation and logging of a NEAT stage before issue 42: the numpy lockstep
    rollout, and dvclive's own Live (which reads every metric's history back on each step).
    Results are the same on both (tests/test_on_demand.py)."""
    import dvclive

    import neatcomp.evolve as evolve_module
    import neatcomp.fitness as fitness_module

    saved = fitness_module.rollout_networks, evolve_module.dvclive_logger
    fitness_module.rollout_networks = lambda *args, **kwargs: None
    evolve_module.dvclive_logger = lambda path: dvclive.Live(
        dir=str(path), save_dvc_exp=False, dvcyaml=None, report=None)
    try:
        yield
    finally:
        fitness_module.rollout_networks, evolve_module.dvclive_logger = saved


def _busy(stop, run):
    """Keep one core busy with NEAT runs (another stage beside the measured one) until
    ``stop`` is set."""
    while not stop.is_set():
        run()


@contextlib.contextmanager
def _beside(run):
    """Another job on the second core while the body runs, as the batches run stages two at
    a time (a forked process, ended by its PID when the body is done)."""
    import multiprocessing

    ctx = multiprocessing.get_context("fork")
    stop = ctx.Event()
    other = ctx.Process(target=_busy, args=(stop, run), daemon=True)
    other.start()
    try:
        yield
    finally:
        stop.set()
        other.terminate()
        other.join()


def bench_whole_run(label: str, env_key: str, model, wvf, experiment: str,
                    generations: int | None = None, literal_sample: int = 10,
                    extra: dict | None = None, baseline: bool = True,
                    beside: bool = False) -> dict:
    """One AND run as the paper profile's stage runs it (neatcomp.evolve.learn_and_save:
    the stage's NEAT params, dvclive curves, validation), on one core, measured
    throughout; with ``baseline``, the same run on the paths before issue 42 too (the same
    files but timing.json), and with ``beside``, both beside another such run."""
    import neat

    from neatcomp.config import Params
    from neatcomp.evolve import learn_and_save
    from neatcomp.fitness import OperatorProblem
    from neatcomp.runfolder import load_run_genomes
    from stages.compose import compose

    paper = Params(compose(["profile=paper"]))
    params, episodes = paper.neat_for(experiment)
    if generations:
        params = type(params).from_dict({**params.to_dict(), "generations": generations})

    def problem():
        return OperatorProblem(model, wvf.q, wvf.compositions("and"), wvf.bounds, "and",
                               episodes=episodes, seed=0,
                               sampling=paper.sampling_for(experiment, None))

    def one(folder: Path, clock=None):
        t = time.perf_counter()
        summary = learn_and_save(problem(), params, 0, folder,
                                 validation_episodes=paper.testing.validation_episodes,
                                 reporters=[clock] if clock else [])
        return time.perf_counter() - t, summary

    import tempfile

    with tempfile.TemporaryDirectory() as tmp, \
            (_beside(lambda: one(Path(tempfile.mkdtemp(dir=tmp))))
             if beside else contextlib.nullcontext()):
        tmp = Path(tmp)
        clock = _GenerationClock()
        wall, summary = one(tmp / "now", clock)
        config, named = load_run_genomes(tmp / "now", summary)
        best = [g for name, g in named if name != "final_best"][:literal_sample]
        if baseline:
            with _old_paths():
                wall_before, before = one(tmp / "before")
            same = _folder_bytes(tmp / "now") == _folder_bytes(tmp / "before")
    rows = clock.rows
    G = len(rows)

    def window(g):
        part = [r for r in rows if abs(r["generation"] - g) <= 10 and "neat_s" in r]
        return {"generation": g, "neat_ms": 1e3 * float(np.mean([r["neat_s"] for r in part])),
                "eval_ms": 1e3 * float(np.mean([r["eval_s"] for r in part])),
                "mean_nodes": float(np.mean([r["mean_nodes"] for r in part])),
                "mean_enabled_connections": float(np.mean(
                    [r["mean_enabled_connections"] for r in part])),
                "species": float(np.mean([r["species"] for r in part]))}

    marks = sorted({min(m, G - 2) for m in (1, 1000, 3000) if m <= G or m == 3000})
    out = {"benchmark": f"whole run, {label}", "env": env_key, **(extra or {}),
           "generations": G, "population": params.population, "episodes": episodes,
           "prune_dead_nodes": params.prune_dead_nodes, "beside_another_run": beside,
           "wall_s": wall, "eval_s": summary["eval_seconds"],
           "neat_s": summary["neat_seconds"], "at": [window(m) for m in marks],
           "final_best_fitness": summary["genomes"][-1]["fitness"]}
    if baseline:
        out.update({"before_wall_s": wall_before, "before_eval_s": before["eval_seconds"],
                    "before_neat_s": before["neat_seconds"], "speedup": wall_before / wall,
                    "same_files": same})
    if literal_sample:
        # Literal Algorithm 2 on genomes of the last generation (a seeded sample), each on its
        # own training episodes of that generation, against ours per genome over the run's
        # last 100 generations: both sides price a late generation. The run's best genomes
        # on one draw are timed too, for comparison with earlier results (they usually end
        # their episodes sooner than the average genome of a generation).
        prob = problem()

        def literal_s(genomes, draw_key):
            return float(np.mean([_timeit(lambda g=g: _literal_fitness(
                neat.nn.FeedForwardNetwork.create(g, config), prob,
                prob.draw(G - 1, draw_key(g))[0]), repeat=1) for g in genomes]))

        last = clock.genomes
        pick = np.random.default_rng(0).choice(len(last), min(literal_sample, len(last)),
                                               replace=False)
        t_lit = literal_s([last[i] for i in pick], lambda g: g.key)
        late = rows[-min(100, G):]
        ours = float(np.mean([r["eval_s"] for r in late])) / params.population
        out.update({"literal_s_per_genome": t_lit, "ours_s_per_genome_late": ours,
                    "ratio_eval_late": t_lit / ours,
                    "literal_s_per_genome_hall_of_fame": literal_s(best, lambda g: 1)})
    return out


def _folder_bytes(folder: Path) -> dict:
    """Every file of a run folder but its timings, by path."""
    return {p.relative_to(folder): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file() and p.name != "timing.json"}


def bench_evaluation_paths(generations: int = 30, repeat: int = 3) -> list[dict]:
    """The two ways of computing sampled fitness, on the same population (that of a short run
    at population 300): every state of the drawn compositions ("table") vs the states the
    episodes reach ("on_demand"); "auto" should pick the faster."""
    import tempfile

    from neatcomp.evolve import NEATParams, run_neat
    from neatcomp.fitness import OperatorProblem
    from neatcomp.operators.genome import compile_genome

    cases = [("9x9, Q-learned 60%", *_learned9()), ("Boxman, tabulated DQN", *_boxman_wvf())]
    model, wvf, _ = _protocol_wvf("fr13", 0.5)
    cases.append(("13x13, Q-learned 50%", model, wvf))
    rows = []
    for label, model, wvf in cases:
        def problem(evaluation):
            return OperatorProblem(model, wvf.q, wvf.compositions("and"), wvf.bounds, "and",
                                   episodes=25, seed=0, evaluation=evaluation)
        last = _GenerationClock()
        with tempfile.TemporaryDirectory() as tmp:
            res = run_neat(problem("auto"), NEATParams(population=300, generations=generations,
                                                       prune_dead_nodes=True),
                           seed=0, config_path=Path(tmp) / "p.ini", reporters=[last])
        specs = [(c.structure, c.params) for c in (compile_genome(g, res.config)
                                                   for g in last.genomes)]
        keys = list(range(len(specs)))
        auto = problem("auto")
        for generation in (7, 8):  # "auto" times both paths on its first two calls
            auto.fitness_of_operators(specs, keys, generation)
        row = {"benchmark": f"sampled fitness of a generation (population 300), {label}",
               "structures": len({st for st, _ in specs}),
               "auto": auto._path()[0]}
        for evaluation in ("table", "on_demand"):
            prob = problem(evaluation)

            def one(prob=prob):
                prob._policy_cache.clear()
                return prob.fitness_of_operators(specs, keys, 7)
            row[f"{evaluation}_s"] = _timeit(one, repeat)
        rows.append(row)
    return rows


def bench_whole_runs(generations: int | None = None, beside: bool = False) -> list[dict]:
    """The whole runs, each as its stage runs it and on the paths before issue 42 (the
    baseline, timed in the same call); with ``beside``, each beside another run."""
    runs = []
    for label, env_key, level, experiment in (("9x9 AND, 60% optimality", "fr9", 0.6,
                                               "and_optimality"),
                                              ("13x13 AND, 50% optimality", "fr13", 0.5,
                                               "large")):
        model, wvf, n = _protocol_wvf(env_key, level)
        runs.append(bench_whole_run(label, env_key, model, wvf, experiment, generations,
                                    extra={"optimality": level, "convergence_n": n},
                                    beside=beside))
    model, wvf = _boxman_wvf()
    runs.append(bench_whole_run("Boxman AND, tabulated 2000-step DQN WVFs", "boxman", model,
                                wvf, "boxman", generations, literal_sample=0, beside=beside))
    return runs


def _print_runs(results) -> None:
    for r in results.get("evaluation_paths", []):
        print(f"\n{r['benchmark']}, {r['structures']} structures: table "
              f"{r['table_s'] * 1e3:.1f} ms, on demand {r['on_demand_s'] * 1e3:.1f} ms; "
              f"auto takes {r['auto']}")
    for r in results.get("whole_runs", []):
        where = "beside another run" if r.get("beside_another_run") else "one core"
        print(f"\n{r['benchmark']}: {r['generations']} x {r['population']} x {r['episodes']}, "
              f"{where}, prune_dead_nodes {r['prune_dead_nodes']}: {r['wall_s']:.0f} s "
              f"(evaluation {r['eval_s']:.0f} s, neat-python {r['neat_s']:.0f} s); "
              f"final best {r['final_best_fitness']:.1f}")
        if "before_wall_s" in r:
            print(f"  before issue 42 (numpy lockstep, dvclive's Live), same call: "
                  f"{r['before_wall_s']:.0f} s (evaluation {r['before_eval_s']:.0f} s, "
                  f"neat-python {r['before_neat_s']:.0f} s): {r['speedup']:.2f}x; "
                  f"same files: {r['same_files']}")
        for w in r["at"]:
            print(f"  generation {w['generation']:>4}: bookkeeping {w['neat_ms']:.1f} ms, "
                  f"evaluation {w['eval_ms']:.1f} ms; mean nodes {w['mean_nodes']:.1f}, "
                  f"enabled connections {w['mean_enabled_connections']:.1f}, "
                  f"species {w['species']:.1f}")
        if "literal_s_per_genome" not in r:
            continue
        print(f"  literal Algorithm 2 {r['literal_s_per_genome'] * 1e3:.1f} ms per genome of "
              f"the last generation vs ours {r['ours_s_per_genome_late'] * 1e3:.3f} ms (last "
              f"100 generations): {r['ratio_eval_late']:.0f}x; on the run's best genomes "
              f"literal {r['literal_s_per_genome_hall_of_fame'] * 1e3:.1f} ms")


def _reference_dqn_steps_per_s(config, steps: int, warmup: int) -> float:
    """A plain single-environment DQN loop: the gymnasium env renders every observation,
    the replay stores uint8 frames, every update forwards the online and target networks
    on the minibatch's images. Same network, batch size and update ratio as ours."""
    import torch

    from neatcomp.envs.boxman import BoxmanEnv, base_desired
    from neatcomp.wvf.deep import extended_targets, make_network

    torch.set_num_threads(1)
    env = BoxmanEnv()
    task = list(np.flatnonzero(base_desired()[0]))
    G, A = 6, 5
    mean = np.stack([env.draw(s) for s in range(env.n_states)]).mean(axis=0)
    net, target = (make_network(G, A, config, 1, mean) for _ in range(2))
    target.load_state_dict(net.state_dict())
    opt = torch.optim.Adam(net.parameters(), lr=config.lr)
    rng = np.random.default_rng(0)
    obs_buf, next_buf = [], []
    r_buf, a_buf, tg_buf = [], [], []
    obs, _ = env.reset(seed=0, options={"task": task})
    owed, t0 = 0.0, None
    for step in range(warmup + steps):
        if step == warmup:
            t0 = time.perf_counter()
        with torch.no_grad():
            q = net(torch.from_numpy(obs[None]))[0, 0]
        a = int(rng.integers(A)) if rng.random() < 0.1 else int(q.max(0).values.argmax())
        state = env.unwrapped.state
        goal = env.unwrapped.terminal_goal(state, a)
        obs2, r, term, trunc, _ = env.step(a)
        obs_buf.append(obs)
        next_buf.append(obs2)
        r_buf.append(r)
        a_buf.append(a)
        tg_buf.append(goal)
        obs = env.reset(options={"task": task})[0] if term or trunc else obs2
        owed += config.updates_per_step
        while owed >= 1.0 and len(obs_buf) >= config.learning_starts:
            owed -= 1.0
            i = rng.integers(len(obs_buf), size=config.batch_size)
            bo = torch.from_numpy(np.stack([obs_buf[k] for k in i]))
            bn = torch.from_numpy(np.stack([next_buf[k] for k in i]))
            with torch.no_grad():
                nv = target(bn)[:, 0].max(2).values
                y = extended_targets(torch.tensor([r_buf[k] for k in i], dtype=torch.float32),
                                     torch.tensor([tg_buf[k] for k in i]), nv, G, -29.4)
            ba = torch.tensor([a_buf[k] for k in i])
            qa = net(bo)[:, 0].gather(2, ba.view(-1, 1, 1).expand(-1, G, 1)).squeeze(2)
            loss = torch.nn.functional.smooth_l1_loss(qa, y)
            opt.zero_grad()
            loss.backward()
            opt.step()
    return steps / (time.perf_counter() - t0)


def bench_dqn(ours_steps: int = 6000, ref_steps: int = 300) -> dict:
    """Boxman DQN throughput (environment steps per second, learning included), ours vs a
    plain loop; and the time to tabulate a checkpoint into a WVF set."""
    from neatcomp.envs.boxman import BoxmanEnv, base_desired
    from neatcomp.mdp import tabular_model
    from neatcomp.wvf.deep import (
        DQNConfig,
        render_table,
        save_checkpoint,
        set_desired,
        tabulate_checkpoint,
        train_deep_networks,
        train_dqn,
    )

    env = BoxmanEnv()
    model = tabular_model(env)
    images = render_table(env)
    config = DQNConfig()
    warm = config.learning_starts
    t = time.perf_counter()
    train_dqn(model, images, base_desired()[:1], warm, seed=0, config=config)
    t_warm = time.perf_counter() - t
    t = time.perf_counter()
    train_dqn(model, images, base_desired()[:1], warm + ours_steps, seed=0, config=config)
    ours = ours_steps / (time.perf_counter() - t - t_warm)
    ref = _reference_dqn_steps_per_s(config, ref_steps, warm)
    multi = DQNConfig(multitask=True)
    t = time.perf_counter()
    train_dqn(model, images, set_desired(base_desired()), warm + ours_steps, seed=0,
              config=multi)
    ours_multi = ours_steps / (time.perf_counter() - t - t_warm)
    tab = {}
    with __import__("tempfile").TemporaryDirectory() as tmp:
        for name, cfg in (("one network per task", DQNConfig(learning_starts=10)),
                          ("multi-head", DQNConfig(learning_starts=10, multitask=True))):
            ckpt, _ = train_deep_networks(model, images, set_desired(base_desired()), 20, 0, cfg)
            sha = save_checkpoint(ckpt, Path(tmp) / "c.pt")
            tab[name] = _timeit(lambda ckpt=ckpt, sha=sha: tabulate_checkpoint(
                model, images, ckpt, sha))
    return {"ours_steps_per_s": ours, "reference_steps_per_s": ref, "ratio": ours / ref,
            "ours_multihead_7_tasks_steps_per_s": ours_multi,
            "batch_size": config.batch_size, "updates_per_step": config.updates_per_step,
            "tabulate_s": tab}


def _literal_boxman_fitness(net, problem, eps, dqn, env, images):
    """Algorithm 2 with the DQNs in the loop: every step renders the observation, runs the
    networks on it and activates the operator per (goal, action) value."""
    import torch

    comps = problem.comps
    total = 0.0
    for c, s in zip(eps.composition.tolist(), eps.start.tolist(), strict=True):
        i, j = comps.operands[c]
        task = [int(g) for g in np.flatnonzero(comps.target[c])]
        obs, info = env.reset(options={"start": s, "task": task})
        while True:
            with torch.no_grad():
                q = dqn(torch.from_numpy(obs[None]))[0].double().numpy()  # (heads, G, A)
            G, A = q.shape[1], q.shape[2]
            vals = [[net.activate([q[i, g, a], q[j, g, a]])[0] for a in range(A)]
                    for g in range(G)]
            a = int(np.argmax(np.max(np.array(vals), axis=0)))
            obs, r, term, trunc, info = env.step(a)
            total += r
            if term or trunc:
                break
    return total


def bench_boxman_generation(tmp: Path, generations: int = 20) -> dict:
    """One Boxman NEAT generation (population 80, 15 episodes) on the tabulated WVFs vs the
    literal loop that calls the DQNs at every step, on the same genomes and episodes; and
    the projected paper-scale Boxman run (800 x 80 x 15)."""
    import neat

    from neatcomp.evolve import NEATParams, run_neat
    from neatcomp.fitness import OperatorProblem
    from neatcomp.wvf.deep import checkpoint_networks

    env, model, images, ckpt, wvf = _boxman_trained()
    [(rows, dqn)] = checkpoint_networks(ckpt)
    prob = OperatorProblem(model, wvf.q, wvf.compositions("and"), wvf.bounds, "and",
                           episodes=15, seed=0)
    res = run_neat(prob, NEATParams(population=80, generations=generations), seed=0,
                   config_path=tmp / "box.ini")
    ev, nb = res.eval_seconds / generations, res.neat_seconds / generations
    sample = [g for _, _, _, g in res.hall_of_fame[:5]]
    eps, _ = prob.draw(0, 1)
    lit, ours, same = [], [], []
    from neatcomp.operators.genome import compile_genome

    for g in sample:
        net = neat.nn.FeedForwardNetwork.create(g, res.config)
        t = time.perf_counter()
        f_lit = _literal_boxman_fitness(net, prob, eps, dqn, env, images)
        lit.append(time.perf_counter() - t)
        c = compile_genome(g, res.config)
        t = time.perf_counter()
        f_ours = prob.fitness_of_operators([(c.structure, c.params)], [1], 0)[0]
        ours.append(time.perf_counter() - t)
        same.append(bool(abs(f_lit - f_ours) < 1e-6))
    return {"population": 80, "episodes": 15, "eval_s_per_gen": ev, "neat_s_per_gen": nb,
            "literal_eval_s_per_gen_projected": 80 * float(np.mean(lit)),
            "ratio_eval": 80 * float(np.mean(lit)) / ev,
            "same_fitness_literal_vs_table": same,
            "paper_scale_projection_s": 800 * (ev + nb),
            "literal_paper_scale_projection_s": 800 * (80 * float(np.mean(lit)) + nb)}


def main(argv=None):
    import tempfile

    parser = argparse.ArgumentParser(prog="python -m benchmarks")
    parser.add_argument("--out", default=str(Path(__file__).parent / "results.json"))
    parser.add_argument("--generations", type=int, default=100)
    parser.add_argument("--quick", action="store_true", help="10^4 values only, 20 generations")
    parser.add_argument("--only", choices=["dqn", "boxman", "runs", "pair", "exp", "cluster"],
                        default=None,
                        help="run one benchmark group and update its entry in --out")
    parser.add_argument("--run-generations", type=int, default=None,
                        help="whole runs: this many generations instead of the paper's")
    parser.add_argument("--beside", action="store_true",
                        help="whole runs: each beside another run (as the batches run stages)")
    parser.add_argument("--exp-sizes", type=int, nargs="+", default=list(SIZES),
                        help="exp: the stage counts of the generated projects")
    args = parser.parse_args(argv)
    if args.only == "exp":
        print(HEADER, flush=True)
        return _one_group(args.out, "machine_exp",
                          lambda: {"exp_run": bench_exp_run(args.exp_sizes)},
                          lambda r: print_exp_run(r["exp_run"]))
    if args.only == "runs":
        return _one_group(args.out, "machine_runs",
                          lambda: {"evaluation_paths": bench_evaluation_paths(),
                                   "whole_runs": bench_whole_runs(args.run_generations,
                                                                  args.beside)},
                          _print_runs)
    if args.only == "cluster":
        return _one_group(args.out, "machine_cluster", lambda: {"cluster": bench_cluster()},
                          lambda r: print_cluster(r["cluster"]))
    if args.only == "pair":
        return _one_group(args.out, "machine_pair", lambda: {"pair": bench_pair()},
                          lambda r: print_pair(r["pair"]))
    if args.only == "dqn":
        return _one_group(args.out, "machine_dqn", lambda: {"dqn": bench_dqn()}, _print_dqn)
    if args.only == "boxman":
        def boxman():
            with tempfile.TemporaryDirectory() as tmp:
                return {"boxman_generation": bench_boxman_generation(Path(tmp))}
        return _one_group(args.out, "machine_boxman", boxman, _print_dqn)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        config = _config(tmp)
        n_values = (10_000,) if args.quick else (10_000, 1_000_000)
        results = {"libm_ns_per_value": bench_libm(),
                   "machine": _machine(),
                   "compiler": bench_compiler(config, n_values),
                   }
        learned = _learned9()
        gens = 20 if args.quick else args.generations
        results["fitness"] = bench_fitness(config, learned)
        results["generation"] = (bench_generations(tmp, learned, "Q-learned 60% WVFs", gens)
                                 + bench_generations(tmp, _vi9(), "exact WVFs", gens))
    results["dqn"] = bench_dqn()
    with tempfile.TemporaryDirectory() as tmp:
        results["boxman_generation"] = bench_boxman_generation(Path(tmp))
    results["evaluation_paths"] = bench_evaluation_paths()
    results["whole_runs"] = bench_whole_runs(20 if args.quick else args.run_generations)
    results["pair"] = bench_pair()
    results["exp_run"] = bench_exp_run(args.exp_sizes)
    results["cluster"] = bench_cluster()
    Path(args.out).write_text(json.dumps(results, indent=2))
    print(f"machine: {results['machine']}")
    print("\ncompiled genome vs activate")
    print(f"{'nodes':>5} {'links':>5} {'values':>9} {'activate s':>11} {'compiled s':>11} "
          f"{'ratio':>8}  activations")
    for r in results["compiler"]:
        print(f"{r['nodes']:>5} {r['links']:>5} {r['values']:>9} {r['activate_s']:>11.4f} "
              f"{r['compiled_s']:>11.5f} {r['ratio']:>8.0f}  {r['activations']}")
    print("libm floor (ns per value and node): " + ", ".join(
        f"{k} {v:.1f}" for k, v in results["libm_ns_per_value"].items()))
    print("\nfitness of one genome, 25 episodes, 9x9 AND, Q-learned 60% WVFs")
    print(f"{'nodes':>5} {'literal s':>10} {'ours s':>10} {'ratio':>8} same")
    for r in results["fitness"]:
        print(f"{r['nodes']:>5} {r['literal_s']:>10.4f} {r['ours_s']:>10.5f} {r['ratio']:>8.0f} "
              f"{r['same_fitness']}")
    for r in results["generation"]:
        print(f"\n{r['benchmark']}: evaluation {r['eval_s_per_gen'] * 1e3:.1f} ms/gen, "
              f"neat-python bookkeeping {r['neat_s_per_gen'] * 1e3:.1f} ms/gen; literal "
              f"evaluation (projected from 10 genomes) "
              f"{r['literal_eval_s_per_gen_projected']:.1f} s/gen, ratio {r['ratio_eval']:.0f}")
    _print_dqn(results)
    _print_runs(results)
    print_pair(results["pair"])
    print_exp_run(results["exp_run"])
    print_cluster(results["cluster"])
    print(f"\nwrote {args.out}")


def _one_group(out_path, machine_key: str, compute, show) -> None:
    """``--only GROUP``: ``compute()``'s entries and the machine (under ``machine_key``)
    replace theirs in the results file ``out_path``, the rest kept; then ``show`` them."""
    out = Path(out_path)
    results = json.loads(out.read_text()) if out.exists() else {}
    results.update({**compute(), machine_key: _machine()})
    out.write_text(json.dumps(results, indent=2))
    show(results)


def _machine() -> dict:
    return {"platform": platform.platform(), "processor": platform.processor(),
            "python": platform.python_version(), "cpus": __import__("os").cpu_count()}


def _print_dqn(results) -> None:
    b = results.get("boxman_generation")
    if b:
        print(f"\nBoxman NEAT generation (population 80, 15 episodes) on tabulated WVFs: "
              f"evaluation {b['eval_s_per_gen'] * 1e3:.1f} ms + neat-python "
              f"{b['neat_s_per_gen'] * 1e3:.1f} ms; literal loop calling the DQNs "
              f"{b['literal_eval_s_per_gen_projected']:.1f} s (projected), ratio "
              f"{b['ratio_eval']:.0f}; same fitness {b['same_fitness_literal_vs_table']}")
        print(f"  paper-scale Boxman run 800 x 80 x 15, projected: "
              f"{b['paper_scale_projection_s']:.0f} s (literal "
              f"{b['literal_paper_scale_projection_s'] / 3600:.1f} h)")
    if "dqn" not in results:
        return
    d = results["dqn"]
    print(f"\nBoxman DQN, batch {d['batch_size']}, {d['updates_per_step']} updates per step: "
          f"ours {d['ours_steps_per_s']:.0f} steps/s, plain loop "
          f"{d['reference_steps_per_s']:.1f} steps/s, ratio {d['ratio']:.0f}; multi-head "
          f"(7 tasks) {d['ours_multihead_7_tasks_steps_per_s']:.0f} steps/s")
    print("tabulate a WVF set: " + ", ".join(f"{k} {v * 1e3:.1f} ms"
                                             for k, v in d["tabulate_s"].items()))


if __name__ == "__main__":
    main()

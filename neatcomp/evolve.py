"""Learning composition operators with NEAT (thesis Algorithm 2, spec S5).

neat-python 2.0 does the evolution. Its INI config is generated from :class:`NEATParams`
and saved with the run. The generation loop is neat-python's ``Population.run`` written
out, so that fitness can be computed for a whole generation at once (batched per network
structure, optionally across worker processes) and so that checkpoints restore exactly:

* neat-python keeps its counters (node ids, genome ids, species ids) in ``itertools.count``
  objects whose ``__getstate__`` *advances* them, so merely pickling a live config or species
  set during a run changes every later id. Checkpoints here peek the counters first and
  restore them after pickling (:func:`_pickle_preserving_counters`).
* neat-python's ``fitness_criterion = min`` is mishandled in 2.0; we always maximise and run
  a fixed number of generations (``no_fitness_termination``).
"""

from __future__ import annotations

import copy
import gc
import itertools
import json
import os
import pickle
import random
import shutil
import signal
import time
from pathlib import Path

import numpy as np

from neatcomp.evaluate import select_on_validation
from neatcomp.fitness import OperatorProblem
from neatcomp.hyper import NEATParams
from neatcomp.io import WorkerLost, die_with_parent, dvclive_logger, write_atomic
from neatcomp.operators.genome import compile_genome
from neatcomp.operators.registry import learned_candidates
from neatcomp.provenance import versions
from neatcomp.reporters import (
    DvcliveReporter,
    HallOfFame,
    HallOfFameReporter,
    HistoryReporter,
    ProgressReporter,
)
from neatcomp.runfolder import (
    TIMING,
    RunFolderError,
    RunResult,
    load_neat_config,
    load_pickle,
    neat_config_text,
    save_run,
)


# --- counters that pickling would advance -------------------------------------------------------
def _peek(counter) -> int:
    """Next value of an ``itertools.count`` without consuming it."""
    text = repr(counter)
    return int(text[text.index("(") + 1:text.rindex(")")])


def _pickle_preserving_counters(obj, pop) -> bytes:
    """Pickle ``obj`` (which references ``pop``'s state) leaving every counter as it was."""
    holders = [(pop.config.genome_config, "node_indexer"), (pop.species, "indexer"),
               (pop.reproduction, "genome_indexer")]
    saved = [(h, a, getattr(h, a)) for h, a in holders]
    peeks = [(h, a, None if c is None else _peek(c)) for h, a, c in saved]
    try:
        return pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)
    finally:
        for h, a, n in peeks:
            setattr(h, a, None if n is None else itertools.count(n))


# --- the run -------------------------------------------------------------------------------------
class _WorkerPool:
    """Fitness of genome chunks in worker processes; each worker holds its own problem. A
    worker that dies (killed, out of memory) fails the generation at once with
    :class:`WorkerLost` naming it: its share would never come back."""

    def __init__(self, problem: OperatorProblem, n_jobs: int):
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor

        ctx = mp.get_context("fork") if hasattr(os, "fork") else mp.get_context("spawn")
        self.pool = ProcessPoolExecutor(n_jobs, mp_context=ctx, initializer=_worker_init,
                                        initargs=(problem, os.getpid()))
        self.n_jobs = n_jobs
        self.workers: dict = {}

    def fitness(self, specs, keys, generation):
        from concurrent.futures.process import BrokenProcessPool

        chunks = np.array_split(np.arange(len(specs)), self.n_jobs)
        try:
            futures = [self.pool.submit(_worker_fitness, [specs[i] for i in c],
                                        [keys[i] for i in c], generation)
                       for c in chunks if len(c)]
            self.workers.update(getattr(self.pool, "_processes", None) or {})  # pid: Process
            parts = [f.result() for f in futures]
        except BrokenProcessPool as err:
            self.close()  # every worker joined: their exit codes are known
            dead = [f"pid {pid} ({_exit_text(p.exitcode)})" for pid, p in self.workers.items()
                    if p.exitcode not in (None, 0, -signal.SIGTERM)]
            raise WorkerLost(f"generation {generation}: fitness worker "
                             f"{', '.join(dead) or 'process'} died before returning its "
                             "genomes' fitness; the run stops (a rerun resumes from its last "
                             "checkpoint)") from err
        return np.concatenate([f for f, _ in parts]), sum(n for _, n in parts)

    def close(self):
        self.pool.shutdown(wait=True, cancel_futures=True)


def _exit_text(code: int | None) -> str:
    if code is not None and code < 0:
        return f"killed by {signal.Signals(-code).name}"
    return f"exit status {code}"


_WORKER_PROBLEM: OperatorProblem | None = None


def _worker_init(problem, parent_pid):
    global _WORKER_PROBLEM
    die_with_parent(parent_pid)
    _WORKER_PROBLEM = problem


def _worker_fitness(specs, keys, generation):
    fit = _WORKER_PROBLEM.fitness_of_operators(specs, keys, generation)
    return fit, _WORKER_PROBLEM.last_steps


def run_neat(problem: OperatorProblem, params: NEATParams, seed: int, *, config_path: Path,
             n_jobs: int = 1, checkpoint_dir: Path | None = None, checkpoint_every: int = 0,
             resume: bool = True, listeners=(), reporters=(), progress: bool = False,
             initial_genomes: list | None = None, stop_after: int | None = None) -> RunResult:
    """Evolve an operator for ``problem`` (thesis Algorithm 2).

    Args:
        config_path: where the generated neat-python INI is written (and read back from).
        n_jobs: worker processes for fitness; results are identical for any value.
        checkpoint_dir / checkpoint_every: write ``checkpoint.pkl`` there every k
            generations; with ``resume`` an existing checkpoint is continued from.
        listeners: called with each generation's statistics row; on a resume, those with a
            ``replay`` method first get the rows of the generations before it.
        reporters: neat-python reporters added to the population (they see every genome).
        initial_genomes: genomes to seed the first population with (fine-tuning); they
            replace the first members of the random initial population.
        stop_after: end after this many generations of this call (simulates a kill;
            tests only).
    """
    import neat

    if not isinstance(n_jobs, int) or n_jobs < 1:
        raise ValueError(f"n_jobs: must be an integer >= 1, got {n_jobs!r}")
    config_path = Path(config_path)
    write_atomic(config_path, neat_config_text(params, problem.n_inputs, seed).encode())
    config = load_neat_config(config_path)
    ckpt = Path(checkpoint_dir) / "checkpoint.pkl" if checkpoint_dir else None

    state = None
    if ckpt is not None and resume and ckpt.exists():
        state = load_pickle(ckpt, "checkpoint")
        if not isinstance(state, dict) or not {"seed", "params", "population"} <= set(state):
            raise RunFolderError(f"{ckpt}: not a checkpoint of neatcomp.evolve")
        if state["seed"] != seed or state["params"] != params.to_dict():
            raise ValueError(f"{ckpt}: checkpoint belongs to another run (seed or params differ)")
    if state is None:
        pop = neat.Population(config, seed=seed)
        if initial_genomes:
            _seed_population(pop, config, initial_genomes)
        hall, rows = HallOfFame(), []
        eval_s = neat_s = wall_before = 0.0
    else:
        pop = neat.Population(config, initial_state=(state["population"], state["species"],
                                                     state["generation"]))
        pop.reproduction = state["reproduction"]
        pop.reproduction.reporters = pop.reporters
        pop.reproduction.stagnation.reporters = pop.reporters
        node_next = state["node_next"]
        config.genome_config.node_indexer = (None if node_next is None
                                              else itertools.count(node_next))
        random.setstate(state["random"])
        hall, rows = state["hall_of_fame"], state["history"]
        eval_s, neat_s = state["eval_seconds"], state["neat_seconds"]
        # the seconds of the calls before this one (older checkpoints kept only these two)
        wall_before = state.get("wall_seconds", eval_s + neat_s)
        for listener in listeners:
            if hasattr(listener, "replay"):
                listener.replay(rows)

    history = HistoryReporter(rows, listeners)
    pop.add_reporter(HallOfFameReporter(hall))
    pop.add_reporter(history)
    for reporter in reporters:
        pop.add_reporter(reporter)
    bar = ProgressReporter(params.generations, pop.generation, history) if progress else None
    if bar is not None:
        pop.add_reporter(bar)
    pool = _WorkerPool(problem, n_jobs) if n_jobs > 1 else None
    t_start = time.perf_counter()
    done_here = 0
    final_best = None
    restore_collector = _collector_for_a_run()
    try:
        while pop.generation < params.generations:
            gen = pop.generation
            pop.reporters.start_generation(gen)
            t0 = time.perf_counter()
            items = list(pop.population.items())
            specs = []
            for _, g in items:
                c = compile_genome(g, config)
                specs.append((c.structure, c.params))
            keys = [k for k, _ in items]
            if pool is None:
                fit = problem.fitness_of_operators(specs, keys, gen)
                steps = problem.last_steps
            else:
                fit, steps = pool.fitness(specs, keys, gen)
            history.env_steps += steps
            for (_, g), f in zip(items, fit, strict=True):
                g.fitness = float(f)
            t1 = time.perf_counter()
            eval_s += t1 - t0
            best_key, best = max(items, key=lambda kv: (kv[1].fitness, -kv[0]))
            pop.reporters.post_evaluate(config, pop.population, pop.species, best)
            if gen == params.generations - 1:
                final_best = (best_key, best.fitness, gen, copy.deepcopy(best))
                pop.generation += 1
                break
            # Reproduction and speciation: neat-python's bookkeeping.
            if pop.best_genome is None or best.fitness > pop.best_genome.fitness:
                pop.best_genome = best
            pop.population = pop.reproduction.reproduce(config, pop.species, config.pop_size,
                                                        pop.generation)
            if not pop.species.species:
                pop.population = pop.reproduction.create_new(config.genome_type,
                                                             config.genome_config,
                                                             config.pop_size)
            pop.species.speciate(config, pop.population, pop.generation)
            pop.reporters.end_generation(config, pop.population, pop.species)
            pop.generation += 1
            neat_s += time.perf_counter() - t1
            done_here += 1
            if ckpt is not None and checkpoint_every and pop.generation % checkpoint_every == 0:
                _write_checkpoint(ckpt, pop, seed, params, hall, history.rows, eval_s, neat_s,
                                  wall_before + time.perf_counter() - t_start)
            if stop_after is not None and done_here >= stop_after:
                return None
    finally:
        restore_collector()
        if pool is not None:
            pool.close()
        if bar is not None:
            bar.close()
    wall = wall_before + time.perf_counter() - t_start
    return RunResult(history=history.rows, hall_of_fame=hall.ranked(), final_best=final_best,
                     config=config, eval_seconds=eval_s, neat_seconds=neat_s, wall_seconds=wall)


def _collector_for_a_run():
    """Python's cyclic garbage collector set for a NEAT run; returns what restores it.

    A generation makes and drops some 10^4 small objects (genomes, genes, their dicts), none
    in a reference cycle, so reference counting frees them; the collector still runs every
    700 allocations and, every so often, over every object alive (the run's history, the
    imported libraries): a quarter to a third of the bookkeeping over 1000 generations
    of a 9x9 run at population 300 (46 vs 30-35 ms per generation). Objects
    from before the run are frozen out of its passes and the passes made rarer; nothing
    computed changes."""
    threshold = gc.get_threshold()
    gc.freeze()
    gc.set_threshold(50_000, *threshold[1:])

    def restore():
        gc.set_threshold(*threshold)
        gc.unfreeze()

    return restore


def _seed_population(pop, config, genomes) -> None:
    """Replace the first members of a fresh population by copies of ``genomes``, re-keyed,
    and re-speciate."""
    keys = list(pop.population)[:len(genomes)]
    max_node = max(config.genome_config.num_outputs - 1,
                   *(max(g.nodes) for g in genomes if g.nodes))
    for key, g in zip(keys, genomes, strict=False):
        clone = copy.deepcopy(g)
        clone.key = key
        clone.fitness = None
        pop.population[key] = clone
    # New node ids must not collide with the transplanted genomes' hidden nodes.
    nxt = config.genome_config.node_indexer
    start = max(max_node + 1, _peek(nxt) if nxt is not None else 0)
    config.genome_config.node_indexer = itertools.count(start)
    pop.species = config.species_set_type(config.species_set_config, pop.reporters)
    pop.species.speciate(config, pop.population, pop.generation)


def _write_checkpoint(path, pop, seed, params, hof, history, eval_s, neat_s, wall_s) -> None:
    gc = pop.config.genome_config
    state = {"seed": seed, "params": params.to_dict(), "population": pop.population,
             "species": pop.species, "generation": pop.generation,
             "reproduction": pop.reproduction, "random": random.getstate(),
             "node_next": None if gc.node_indexer is None else _peek(gc.node_indexer),
             "hall_of_fame": hof, "history": history, "eval_seconds": eval_s,
             "neat_seconds": neat_s, "wall_seconds": wall_s}
    reporters = pop.reproduction.reporters
    pop.reproduction.reporters = None
    pop.reproduction.stagnation.reporters = None
    species_reporters = pop.species.reporters
    pop.species.reporters = None
    try:
        data = _pickle_preserving_counters(state, pop)
    finally:
        pop.reproduction.reporters = reporters
        pop.reproduction.stagnation.reporters = reporters
        pop.species.reporters = species_reporters
    write_atomic(path, data)


def learn_and_save(problem: OperatorProblem, params: NEATParams, seed: int, out: Path, *,
                   n_jobs: int = 1, checkpoint_every: int = 0, validation_episodes: int = 1000,
                   progress: bool = False, meta: dict | None = None,
                   initial_genomes: list | None = None, reporters=()) -> dict:
    """Run NEAT and write a complete run folder ``out`` (spec S5, S6).

    ``out`` gets config.ini, run.json, genomes/ (best_00..09, final_best; pickle and
    neat-python JSON), history.csv, dvclive/ (per-generation curves), selection.json (the
    genome chosen on ``validation_episodes`` validation episodes, never test episodes) and,
    last, summary.json: a folder is complete once summary.json exists. A checkpoint in
    ``out/checkpoints`` is resumed from (and removed once the run is complete). A complete
    folder of the same run (the same run.json) is left as it is, and its summary returned
    with ``already_complete``; one of another run is refused (RunFolderError), before any
    work. ``reporters``: neat-python reporters added to the run (see :func:`run_neat`).
    """
    out = Path(out)
    meta = {**(meta or {}), "composition": problem.kind, "fitness": problem.fitness,
            "sampling": problem.sampling, "episodes": int(problem.episodes), "seed": int(seed),
            "neat": params.to_dict(), "versions": versions()}
    run_json = json.dumps(meta, indent=2)
    done = out / "summary.json"
    if done.exists():
        recorded = (out / "run.json").read_text() if (out / "run.json").exists() else "{}"
        if recorded == run_json:  # the same run, finished: nothing to do, nothing rewritten
            return {**json.loads(done.read_text()), **json.loads((out / TIMING).read_text()),
                    "already_complete": True}
        try:
            differing = ", ".join(_differing(json.loads(recorded), json.loads(run_json)))
        except ValueError:
            differing = "its run.json is unreadable"
        raise RunFolderError(f"{out}: holds a finished run with other arguments (differing: "
                             f"{differing}); give another --out, or delete this folder to "
                             "replace it")
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "run.json", run_json.encode())
    live = dvclive_logger(out / "dvclive")
    result = run_neat(problem, params, seed, config_path=out / "config.ini", n_jobs=n_jobs,
                      checkpoint_dir=out / "checkpoints", checkpoint_every=checkpoint_every,
                      listeners=[DvcliveReporter(live)], progress=progress,
                      initial_genomes=initial_genomes, reporters=reporters)
    live.end()
    summary = save_run(out, result, meta)
    (out / "summary.json").unlink(missing_ok=True)
    val_steps: list[int] = []
    chosen, scores = select_on_validation(problem.model, problem.q, problem.comps,
                                          problem.bounds, learned_candidates(out, summary),
                                          validation_episodes, seed, problem.fitness,
                                          steps=val_steps)
    write_atomic(out / "selection.json", json.dumps(
        {"selected": chosen, "validation_episodes": validation_episodes,
         "metric": problem.fitness, "scores": scores}, indent=2).encode())
    summary["selected"] = chosen
    # Samples of the environment the operator consumed: every step of the training
    # rollouts and of the validation episodes (exact sampling draws none in training).
    summary["validation_env_steps"] = int(val_steps[0])
    summary["env_steps"] = summary["training_env_steps"] + int(val_steps[0])
    write_atomic(out / "summary.json", json.dumps(summary, indent=2).encode())
    shutil.rmtree(out / "checkpoints", ignore_errors=True)  # a finished run resumes nothing
    return {**summary, **json.loads((out / TIMING).read_text())}



def _differing(a: dict, b: dict, prefix: str = "") -> list[str]:
    """The dotted keys whose values differ between two run.json mappings."""
    out = []
    for k in sorted(set(a) | set(b)):
        x, y = a.get(k), b.get(k)
        if isinstance(x, dict) and isinstance(y, dict):
            out += _differing(x, y, f"{prefix}{k}.")
        elif x != y:
            out.append(f"{prefix}{k}")
    return out


def learn_operator(wvf, model, composition: str, params: NEATParams, seed: int, out: Path, *,
                   episodes: int, fitness: str = "return", sampling: str = "independent",
                   **options) -> dict:
    """Learn a ``composition`` operator on the WVF set ``wvf`` of ``model`` with NEAT seed
    ``seed`` and write its run folder ``out``: the one job behind the operator stages and
    ``neatcomp learn-operator``. ``options`` are those of :func:`learn_and_save`."""
    problem = OperatorProblem(model, wvf.q, wvf.compositions(composition), wvf.bounds,
                              composition, fitness=fitness, sampling=sampling,
                              episodes=episodes, seed=seed)
    return learn_and_save(problem, params, seed, out, **options)

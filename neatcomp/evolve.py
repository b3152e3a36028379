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
import itertools
import json
import os
import pickle
import random
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

import numpy as np

from neatcomp.fitness import OperatorProblem
from neatcomp.io import dvclive_logger, write_atomic
from neatcomp.provenance import versions
from neatcomp.operators.genome import SUPPORTED_AGGREGATIONS, compile_genome

S4_ACTIVATIONS = ("sigmoid", "relu", "tanh", "sin", "softplus", "identity", "abs")


@dataclass(frozen=True)
class NEATParams:
    """NEAT hyperparameters; each maps to one neat-python config item (thesis §3.3)."""

    population: int = 150
    """pop_size: genomes per generation."""
    generations: int = 100
    """Generations to run."""
    activations: tuple[str, ...] = S4_ACTIVATIONS
    """activation_options (spec S4)."""
    activation_default: str = "random"
    activation_mutate_rate: float = 0.1
    aggregations: tuple[str, ...] = ("sum",)
    aggregation_mutate_rate: float = 0.0
    initial_connection: str = "full_direct"
    num_hidden: int = 1
    conn_add_prob: float = 0.3
    conn_delete_prob: float = 0.2
    node_add_prob: float = 0.2
    node_delete_prob: float = 0.1
    bias_init_stdev: float = 1.0
    bias_mutate_rate: float = 0.7
    bias_mutate_power: float = 0.5
    bias_replace_rate: float = 0.1
    response_mutate_rate: float = 0.1
    response_mutate_power: float = 0.1
    weight_init_stdev: float = 1.0
    weight_mutate_rate: float = 0.8
    weight_mutate_power: float = 0.5
    weight_replace_rate: float = 0.1
    value_limit: float = 30.0
    """min/max of biases, responses and weights."""
    enabled_mutate_rate: float = 0.01
    compatibility_threshold: float = 3.0
    compatibility_disjoint_coefficient: float = 1.0
    compatibility_weight_coefficient: float = 0.5
    max_stagnation: int = 20
    species_elitism: int = 2
    elitism: int = 2
    survival_threshold: float = 0.2
    min_species_size: int = 2

    def __post_init__(self):
        validate_neat_params(self)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["activations"] = list(self.activations)
        d["aggregations"] = list(self.aggregations)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> NEATParams:
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(d) - known)
        if unknown:
            raise ValueError(f"neat: unknown keys {unknown}; allowed: {sorted(known)}")
        d = dict(d)
        for k in ("activations", "aggregations"):
            if k in d:
                d[k] = tuple(d[k])
        return cls(**d)


def validate_neat_params(p: NEATParams) -> None:
    """Raise ValueError naming the offending key and what it allows."""
    def need(cond, key, allowed):
        if not cond:
            raise ValueError(f"neat.{key}: got {getattr(p, key)!r}; allowed: {allowed}")

    need(isinstance(p.population, int) and p.population >= 2, "population", "an integer >= 2")
    need(isinstance(p.generations, int) and p.generations >= 1, "generations", "an integer >= 1")
    need(len(p.activations) >= 1 and set(p.activations) <= set(S4_ACTIVATIONS), "activations",
         f"a non-empty subset of {list(S4_ACTIVATIONS)}")
    need(p.activation_default in p.activations or p.activation_default == "random",
         "activation_default", "one of the activations or 'random'")
    need(len(p.aggregations) >= 1 and set(p.aggregations) <= set(SUPPORTED_AGGREGATIONS),
         "aggregations", f"a non-empty subset of {list(SUPPORTED_AGGREGATIONS)}")
    need(p.initial_connection in ("unconnected", "full_direct", "full_nodirect", "full",
                                  "fs_neat_nohidden", "fs_neat_hidden"),
         "initial_connection", "unconnected, full_direct, full_nodirect, fs_neat_nohidden, "
         "fs_neat_hidden")
    for key in ("activation_mutate_rate", "aggregation_mutate_rate", "conn_add_prob",
                "conn_delete_prob", "node_add_prob", "node_delete_prob", "bias_mutate_rate",
                "bias_replace_rate", "response_mutate_rate", "weight_mutate_rate",
                "weight_replace_rate", "enabled_mutate_rate", "survival_threshold"):
        v = getattr(p, key)
        need(isinstance(v, (int, float)) and 0.0 <= v <= 1.0, key, "a number in [0, 1]")
    for key in ("bias_init_stdev", "bias_mutate_power", "response_mutate_power",
                "weight_init_stdev", "weight_mutate_power", "compatibility_disjoint_coefficient",
                "compatibility_weight_coefficient"):
        v = getattr(p, key)
        need(isinstance(v, (int, float)) and v >= 0.0, key, "a number >= 0")
    need(p.value_limit > 0, "value_limit", "a number > 0")
    need(p.compatibility_threshold > 0, "compatibility_threshold", "a number > 0")
    for key in ("num_hidden", "max_stagnation", "species_elitism", "elitism"):
        v = getattr(p, key)
        need(isinstance(v, int) and v >= 0, key, "an integer >= 0")
    need(isinstance(p.min_species_size, int) and p.min_species_size >= 1, "min_species_size",
         "an integer >= 1")


def neat_config_text(p: NEATParams, n_inputs: int, seed: int) -> str:
    """The neat-python INI config of ``p`` for an operator with ``n_inputs`` inputs."""
    lim = p.value_limit
    return f"""# Generated by neatcomp from its params; neat-python {_neat_version()}.
[NEAT]
fitness_criterion     = max
fitness_threshold     = 1e300
no_fitness_termination = True
pop_size              = {p.population}
reset_on_extinction   = True
seed                  = {seed}

[DefaultGenome]
num_inputs            = {n_inputs}
num_outputs           = 1
num_hidden            = {p.num_hidden}
feed_forward          = True
initial_connection    = {p.initial_connection}
activation_default    = {p.activation_default}
activation_mutate_rate = {p.activation_mutate_rate}
activation_options    = {" ".join(p.activations)}
aggregation_default   = {p.aggregations[0]}
aggregation_mutate_rate = {p.aggregation_mutate_rate}
aggregation_options   = {" ".join(p.aggregations)}
bias_init_mean        = 0.0
bias_init_stdev       = {p.bias_init_stdev}
bias_init_type        = gaussian
bias_max_value        = {lim}
bias_min_value        = {-lim}
bias_mutate_power     = {p.bias_mutate_power}
bias_mutate_rate      = {p.bias_mutate_rate}
bias_replace_rate     = {p.bias_replace_rate}
response_init_mean    = 1.0
response_init_stdev   = 0.0
response_init_type    = gaussian
response_max_value    = {lim}
response_min_value    = {-lim}
response_mutate_power = {p.response_mutate_power}
response_mutate_rate  = {p.response_mutate_rate}
response_replace_rate = 0.0
weight_init_mean      = 0.0
weight_init_stdev     = {p.weight_init_stdev}
weight_init_type      = gaussian
weight_max_value      = {lim}
weight_min_value      = {-lim}
weight_mutate_power   = {p.weight_mutate_power}
weight_mutate_rate    = {p.weight_mutate_rate}
weight_replace_rate   = {p.weight_replace_rate}
enabled_default       = True
enabled_mutate_rate   = {p.enabled_mutate_rate}
enabled_rate_to_true_add = 0.0
enabled_rate_to_false_add = 0.0
conn_add_prob         = {p.conn_add_prob}
conn_delete_prob      = {p.conn_delete_prob}
node_add_prob         = {p.node_add_prob}
node_delete_prob      = {p.node_delete_prob}
single_structural_mutation = False
structural_mutation_surer = default
compatibility_disjoint_coefficient = {p.compatibility_disjoint_coefficient}
compatibility_weight_coefficient   = {p.compatibility_weight_coefficient}

[DefaultSpeciesSet]
compatibility_threshold = {p.compatibility_threshold}

[DefaultStagnation]
species_fitness_func = max
max_stagnation       = {p.max_stagnation}
species_elitism      = {p.species_elitism}

[DefaultReproduction]
elitism            = {p.elitism}
survival_threshold = {p.survival_threshold}
min_species_size   = {p.min_species_size}
"""


def _neat_version() -> str:
    from importlib.metadata import version

    return version("neat-python")


def load_neat_config(path):
    """A ``neat.Config`` from an INI file written by :func:`neat_config_text`."""
    import neat

    return neat.Config(neat.DefaultGenome, neat.DefaultReproduction, neat.DefaultSpeciesSet,
                       neat.DefaultStagnation, str(path))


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
@dataclass
class HallOfFame:
    """The ``size`` highest-fitness genomes seen in a run (one entry per genome key)."""

    size: int = 10
    entries: dict = field(default_factory=dict)  # key -> (fitness, generation, genome)

    def offer(self, key: int, fitness: float, generation: int, genome) -> None:
        old = self.entries.get(key)
        if old is not None and old[0] >= fitness:
            return
        if old is None and len(self.entries) >= self.size:
            worst = min(self.entries, key=lambda k: self._rank(k))
            if self._rank_of(fitness, generation, key) <= self._rank(worst):
                return
            del self.entries[worst]
        self.entries[key] = (float(fitness), int(generation), copy.deepcopy(genome))

    def _rank(self, key):
        f, g, _ = self.entries[key]
        return self._rank_of(f, g, key)

    @staticmethod
    def _rank_of(fitness, generation, key):
        # Higher fitness first; ties go to the earlier generation, then the smaller key.
        return (fitness, -generation, -key)

    def ranked(self) -> list[tuple[int, float, int, object]]:
        keys = sorted(self.entries, key=self._rank, reverse=True)
        return [(k,) + self.entries[k] for k in keys]


@dataclass
class RunResult:
    """What a NEAT run leaves: its history, hall of fame and final best."""

    history: list[dict]
    hall_of_fame: list  # [(key, fitness, generation, genome)] best first
    final_best: tuple  # (key, fitness, generation, genome)
    config: object
    eval_seconds: float
    neat_seconds: float
    wall_seconds: float


def _genome_size(genome) -> tuple[int, int]:
    enabled = sum(1 for c in genome.connections.values() if c.enabled)
    return len(genome.nodes), enabled


class _WorkerPool:
    """Fitness of genome chunks in worker processes; each worker holds its own problem."""

    def __init__(self, problem: OperatorProblem, n_jobs: int):
        import multiprocessing as mp

        ctx = mp.get_context("fork") if hasattr(os, "fork") else mp.get_context("spawn")
        self.pool = ctx.Pool(n_jobs, initializer=_worker_init, initargs=(problem,))
        self.n_jobs = n_jobs

    def fitness(self, specs, keys, generation):
        chunks = np.array_split(np.arange(len(specs)), self.n_jobs)
        jobs = [([specs[i] for i in c], [keys[i] for i in c], generation) for c in chunks
                if len(c)]
        parts = self.pool.starmap(_worker_fitness, jobs)
        return np.concatenate([f for f, _ in parts]), sum(n for _, n in parts)

    def close(self):
        self.pool.close()
        self.pool.join()


_WORKER_PROBLEM: OperatorProblem | None = None


def _worker_init(problem):
    global _WORKER_PROBLEM
    _WORKER_PROBLEM = problem


def _worker_fitness(specs, keys, generation):
    fit = _WORKER_PROBLEM.fitness_of_operators(specs, keys, generation)
    return fit, _WORKER_PROBLEM.last_steps


def run_neat(problem: OperatorProblem, params: NEATParams, seed: int, *, config_path: Path,
             n_jobs: int = 1, checkpoint_dir: Path | None = None, checkpoint_every: int = 0,
             resume: bool = True, on_generation: Callable[[dict], None] | None = None,
             progress: bool = False, initial_genomes: list | None = None,
             stop_after: int | None = None) -> RunResult:
    """Evolve an operator for ``problem`` (thesis Algorithm 2).

    Args:
        config_path: where the generated neat-python INI is written (and read back from).
        n_jobs: worker processes for fitness; results are identical for any value.
        checkpoint_dir / checkpoint_every: write ``checkpoint.pkl`` there every k
            generations; with ``resume`` an existing checkpoint is continued from.
        on_generation: called with each generation's statistics row.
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
        with open(ckpt, "rb") as f:
            state = pickle.load(f)
        if state["seed"] != seed or state["params"] != params.to_dict():
            raise ValueError(f"{ckpt}: checkpoint belongs to another run (seed or params differ)")
    if state is None:
        pop = neat.Population(config, seed=seed)
        if initial_genomes:
            _seed_population(pop, config, initial_genomes)
        hof = HallOfFame()
        history: list[dict] = []
        eval_s = neat_s = 0.0
        env_steps = 0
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
        hof, history = state["hall_of_fame"], state["history"]
        eval_s, neat_s = state["eval_seconds"], state["neat_seconds"]
        env_steps = history[-1]["env_steps"] if history else 0

    pool = _WorkerPool(problem, n_jobs) if n_jobs > 1 else None
    bar = _progress_bar(params.generations, pop.generation) if progress else None
    t_start = time.perf_counter()
    done_here = 0
    final_best = None
    try:
        while pop.generation < params.generations:
            gen = pop.generation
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
            env_steps += steps
            for (_, g), f in zip(items, fit, strict=True):
                g.fitness = float(f)
            t1 = time.perf_counter()
            eval_s += t1 - t0
            best_key, best = max(items, key=lambda kv: (kv[1].fitness, -kv[0]))
            for k, g in items:
                hof.offer(k, g.fitness, gen, g)
            sizes = np.array([_genome_size(g) for _, g in items])
            row = {"generation": gen, "env_steps": int(env_steps),
                   "mean_fitness": float(np.mean(fit)),
                   "max_fitness": float(np.max(fit)), "std_fitness": float(np.std(fit)),
                   "species": len(pop.species.species), "mean_nodes": float(sizes[:, 0].mean()),
                   "mean_connections": float(sizes[:, 1].mean()),
                   "best_nodes": int(_genome_size(best)[0]),
                   "best_connections": int(_genome_size(best)[1])}
            if gen == params.generations - 1:
                final_best = (best_key, best.fitness, gen, copy.deepcopy(best))
                history.append(row)
                if on_generation:
                    on_generation(row)
                pop.generation += 1
                break
            # Reproduction and speciation: neat-python's bookkeeping.
            pop.reporters.post_evaluate(config, pop.population, pop.species, best)
            if pop.best_genome is None or best.fitness > pop.best_genome.fitness:
                pop.best_genome = best
            pop.population = pop.reproduction.reproduce(config, pop.species, config.pop_size,
                                                        pop.generation)
            if not pop.species.species:
                pop.population = pop.reproduction.create_new(config.genome_type,
                                                             config.genome_config,
                                                             config.pop_size)
            pop.species.speciate(config, pop.population, pop.generation)
            pop.generation += 1
            neat_s += time.perf_counter() - t1
            history.append(row)
            if on_generation:
                on_generation(row)
            if bar is not None:
                bar.update(1)
                bar.set_postfix(max=f"{row['max_fitness']:.1f}", mean=f"{row['mean_fitness']:.1f}")
            done_here += 1
            if ckpt is not None and checkpoint_every and pop.generation % checkpoint_every == 0:
                _write_checkpoint(ckpt, pop, seed, params, hof, history, eval_s, neat_s)
            if stop_after is not None and done_here >= stop_after:
                return None
    finally:
        if pool is not None:
            pool.close()
        if bar is not None:
            bar.close()
    wall = time.perf_counter() - t_start
    return RunResult(history=history, hall_of_fame=hof.ranked(), final_best=final_best,
                     config=config, eval_seconds=eval_s, neat_seconds=neat_s, wall_seconds=wall)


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


def _write_checkpoint(path, pop, seed, params, hof, history, eval_s, neat_s) -> None:
    gc = pop.config.genome_config
    state = {"seed": seed, "params": params.to_dict(), "population": pop.population,
             "species": pop.species, "generation": pop.generation,
             "reproduction": pop.reproduction, "random": random.getstate(),
             "node_next": None if gc.node_indexer is None else _peek(gc.node_indexer),
             "hall_of_fame": hof, "history": history, "eval_seconds": eval_s,
             "neat_seconds": neat_s}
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


def _progress_bar(total, initial):
    from tqdm import tqdm

    return tqdm(total=total - 1, initial=initial, desc="NEAT", unit="gen", leave=False)


# --- the run folder ------------------------------------------------------------------------------
def save_run(run_dir: Path, result: RunResult, meta: dict) -> dict:
    """Write the genomes (pickle + neat-python JSON), history CSV and summary JSON."""
    from neat.export import export_network_json
    from neat.nn import FeedForwardNetwork

    run_dir = Path(run_dir)
    gdir = run_dir / "genomes"
    gdir.mkdir(parents=True, exist_ok=True)
    stored = []
    named = [(f"best_{i:02d}", e) for i, e in enumerate(result.hall_of_fame)]
    named.append(("final_best", result.final_best))
    for name, (key, fitness, gen, genome) in named:
        write_atomic(gdir / f"{name}.pkl", pickle.dumps(genome, protocol=pickle.HIGHEST_PROTOCOL))
        net = FeedForwardNetwork.create(genome, result.config)
        # A fixed timestamp keeps the export (and the run folder) reproducible byte for byte.
        text = export_network_json(net, metadata={"fitness": fitness, "generation": gen,
                                                  "genome_id": key,
                                                  "created_timestamp": "1970-01-01T00:00:00Z"})
        write_atomic(gdir / f"{name}.json", text.encode())
        stored.append({"name": name, "key": int(key), "fitness": float(fitness),
                       "generation": int(gen)})
    import pandas as pd

    hist = pd.DataFrame(result.history)
    write_atomic(run_dir / "history.csv", hist.to_csv(index=False).encode())
    gens = max(1, len(result.history))
    summary = dict(meta)
    summary.update({
        "genomes": stored,
        "best_fitness": float(result.hall_of_fame[0][1]),
        "wall_seconds": result.wall_seconds,
        "eval_seconds": result.eval_seconds,
        "neat_seconds": result.neat_seconds,
        "eval_seconds_per_generation": result.eval_seconds / gens,
        "neat_seconds_per_generation": result.neat_seconds / gens,
        "training_env_steps": int(result.history[-1]["env_steps"]) if result.history else 0,
    })
    write_atomic(run_dir / "summary.json", json.dumps(summary, indent=2).encode())
    return summary


def load_run_genomes(run_dir: Path, summary: dict | None = None):
    """(config, [(name, genome)]) of a run folder, best_00..best_09 then final_best."""
    run_dir = Path(run_dir)
    if summary is None:
        if not (run_dir / "config.ini").exists() or not (run_dir / "summary.json").exists():
            raise ValueError(f"{run_dir}: not a complete NEAT run folder (needs config.ini "
                             "and summary.json)")
        summary = json.loads((run_dir / "summary.json").read_text())
    config = load_neat_config(run_dir / "config.ini")
    out = []
    for entry in summary["genomes"]:
        with open(run_dir / "genomes" / f"{entry['name']}.pkl", "rb") as f:
            out.append((entry["name"], pickle.load(f)))
    return config, out



def learn_and_save(problem: OperatorProblem, params: NEATParams, seed: int, out: Path, *,
                   n_jobs: int = 1, checkpoint_every: int = 0, validation_episodes: int = 1000,
                   progress: bool = False, meta: dict | None = None,
                   initial_genomes: list | None = None) -> dict:
    """Run NEAT and write a complete run folder ``out`` (spec S5, S6).

    ``out`` gets config.ini, run.json, genomes/ (best_00..09, final_best; pickle and
    neat-python JSON), history.csv, dvclive/ (per-generation curves), selection.json (the
    genome chosen on ``validation_episodes`` validation episodes, never test episodes) and,
    last, summary.json: a folder is complete once summary.json exists. A checkpoint in
    ``out/checkpoints`` is resumed from.
    """
    from neatcomp.evaluate import select_on_validation
    from neatcomp.operators.registry import learned_candidates

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "summary.json").unlink(missing_ok=True)
    meta = {**(meta or {}), "composition": problem.kind, "fitness": problem.fitness,
            "sampling": problem.sampling, "episodes": int(problem.episodes), "seed": int(seed),
            "n_jobs": int(n_jobs), "neat": params.to_dict(), "versions": versions()}
    write_atomic(out / "run.json", json.dumps(meta, indent=2).encode())
    live = dvclive_logger(out / "dvclive")

    def log(row):
        for k, v in row.items():
            if k != "generation":
                live.log_metric(k, v)
        live.next_step()

    result = run_neat(problem, params, seed, config_path=out / "config.ini", n_jobs=n_jobs,
                      checkpoint_dir=out / "checkpoints", checkpoint_every=checkpoint_every,
                      on_generation=log, progress=progress, initial_genomes=initial_genomes)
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
    return summary


"""Profile neat-python's bookkeeping (reproduction and speciation) on a late population.

Loads a run's checkpoint (``run_neat(..., checkpoint_dir=D, checkpoint_every=K)``), then
runs GENERATIONS generations from it with three sets of classes: neat-python's stock
genome and species set, neatcomp's FastGenome with the stock species set, and FastGenome
with neatcomp's BatchSpeciesSet (the reproduction class is the run's own), evaluating
fitness on WVF as the run did (AND, 25 episodes, seed 0) outside the timed part. Prints
the milliseconds per generation of each, whether all gave the same genomes and species,
and the top of a cProfile of the bookkeeping (a second, profiled pass).

    python scripts/profile_late_generation.py CHECKPOINT_DIR WVF.npz [GENERATIONS]
"""

from __future__ import annotations

import cProfile
import io
import itertools
import pickle
import pstats
import random
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import neat  # noqa: E402

from neatcomp.fitness import OperatorProblem  # noqa: E402
from neatcomp.neat_classes import BatchSpeciesSet, FastGenome  # noqa: E402
from neatcomp.operators.genome import compile_genome  # noqa: E402
from neatcomp.runfolder import load_neat_config  # noqa: E402
from neatcomp.wvf.store import load_with_model  # noqa: E402
from tests.neat_trace import genome_fingerprint  # noqa: E402

VARIANTS = {"DefaultGenome + DefaultSpeciesSet": (False, False),
            "FastGenome + DefaultSpeciesSet": (True, False),
            "FastGenome + BatchSpeciesSet": (True, True)}


def _population(folder: Path, fast: bool, batch: bool):
    state = pickle.loads((folder / "checkpoint.pkl").read_bytes())
    config = load_neat_config(folder / "config.ini")
    config.genome_type = FastGenome if fast else neat.DefaultGenome
    species = state["species"]
    kind = BatchSpeciesSet if batch else neat.DefaultSpeciesSet
    if type(species) is not kind:
        ours = kind.__new__(kind)
        ours.__dict__.update(species.__dict__)
        species = ours
    pop = neat.Population(config, initial_state=(state["population"], species,
                                                 state["generation"]))
    pop.reproduction = state["reproduction"]
    pop.reproduction.reporters = pop.reporters
    pop.reproduction.stagnation.reporters = pop.reporters
    nxt = state["node_next"]
    config.genome_config.node_indexer = None if nxt is None else itertools.count(nxt)
    random.setstate(state["random"])
    return pop, config


def run(folder: Path, problem: OperatorProblem, generations: int, fast: bool, batch: bool,
        profile: cProfile.Profile | None = None):
    """Time (or, with ``profile``, profile) the bookkeeping of ``generations`` generations."""
    pop, config = _population(folder, fast, batch)
    reproduce = speciate = 0.0
    trace = []
    for _ in range(generations):
        items = list(pop.population.items())
        specs = [(c.structure, c.params) for c in (compile_genome(g, config) for _, g in items)]
        fit = problem.fitness_of_operators(specs, [k for k, _ in items], pop.generation)
        for (_, g), f in zip(items, fit, strict=True):
            g.fitness = float(f)
        if profile is not None:
            profile.enable()
        t0 = time.perf_counter()
        pop.population = pop.reproduction.reproduce(config, pop.species, config.pop_size,
                                                    pop.generation)
        t1 = time.perf_counter()
        pop.species.speciate(config, pop.population, pop.generation)
        t2 = time.perf_counter()
        if profile is not None:
            profile.disable()
        reproduce, speciate = reproduce + t1 - t0, speciate + t2 - t1
        trace.append((sorted((k, genome_fingerprint(g)) for k, g in pop.population.items()),
                      sorted((sid, s.representative.key, tuple(sorted(s.members)))
                             for sid, s in pop.species.species.items())))
        pop.generation += 1
    nodes = sum(len(g.nodes) for g in pop.population.values()) / len(pop.population)
    return reproduce / generations, speciate / generations, nodes, trace


def main(argv=None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    folder, wvf_path = Path(argv[0]), argv[1]
    generations = int(argv[2]) if len(argv) > 2 else 20
    wvf, model = load_with_model(wvf_path)
    problem = OperatorProblem(model, wvf.q, wvf.compositions("and"), wvf.bounds, "and",
                              episodes=25, seed=0)
    traces = {}
    for name, (fast, batch) in VARIANTS.items():
        rep, spc, nodes, traces[name] = run(folder, problem, generations, fast, batch)
        profile = cProfile.Profile()
        run(folder, problem, generations, fast, batch, profile)
        print(f"{name}: reproduction {rep * 1e3:.1f} ms + speciation {spc * 1e3:.1f} ms per "
              f"generation (mean nodes per genome {nodes:.1f}); profile of the same:")
        out = io.StringIO()
        pstats.Stats(profile, stream=out).sort_stats("tottime").print_stats(14)
        print("\n".join(line for line in out.getvalue().splitlines()[6:] if line.strip()))
    first = next(iter(traces.values()))
    print("same genomes and species:", all(trace == first for trace in traces.values()))


if __name__ == "__main__":
    main()

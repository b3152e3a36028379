"""Fingerprints of NEAT runs, generation by generation, for the bit-identity tests.

A trace records, for every generation of a run, a digest of each genome's fitness (as the
exact float) and of the next population and its species (every gene attribute, exactly).
``tests/data/neat_traces.json`` holds the traces of a few small runs as computed by the code
of commit a112266 (before the speed-ups of issue 14); a change that keeps the evolution the
same must reproduce them. Regenerate them (``python -m tests.neat_trace``) only when a
change is meant to alter the results, and say so in its commit.
"""

from __future__ import annotations

import hashlib
import json
import tempfile
from pathlib import Path

import numpy as np
from neat.reporting import BaseReporter

TRACES = Path(__file__).parent / "data" / "neat_traces.json"


def _digest(items) -> str:
    return hashlib.sha256(repr(items).encode()).hexdigest()[:16]


def genome_fingerprint(g) -> tuple:
    nodes = tuple((k, n.bias.hex(), n.response.hex(), n.activation, n.aggregation)
                  for k, n in sorted(g.nodes.items()))
    conns = tuple((k, c.weight.hex(), c.enabled, c.innovation)
                  for k, c in sorted(g.connections.items()))
    return nodes, conns


class TraceReporter(BaseReporter):
    """A neat-python reporter collecting one fingerprint per generation."""

    def __init__(self):
        self.rows: list[dict] = []
        self.species_counts: list[dict] = []

    def post_evaluate(self, config, population, species, best_genome):
        self.rows.append({"fitness": _digest(sorted((k, float(g.fitness).hex())
                                                    for k, g in population.items()))})

    def end_generation(self, config, population, species_set):
        self.rows[-1]["genomes"] = _digest(sorted((k, genome_fingerprint(g))
                                                  for k, g in population.items()))
        self.rows[-1]["species"] = _digest(sorted(
            (sid, s.representative.key, tuple(sorted(s.members)))
            for sid, s in species_set.species.items()))
        self.species_counts.append({sid: len(s.members)
                                    for sid, s in species_set.species.items()})


def _q_learned(env, episodes: int, seed: int = 0):
    from neatcomp.mdp import tabular_model
    from neatcomp.tasks import desired_matrix, pairwise_base_tasks
    from neatcomp.wvf.defaults import qlearning_defaults
    from neatcomp.wvf.tabular import train_wvf_set

    model = tabular_model(env)
    if hasattr(env.unwrapped, "config") and "layout" in env.unwrapped.config():
        base = desired_matrix(pairwise_base_tasks(model.n_goals), model.n_goals, bounds=False)
        slip = env.unwrapped.config()["slip"]
    else:
        from neatcomp.envs.boxman import base_desired

        base, slip = base_desired(), 0.0
    return model, train_wvf_set(model, base, episodes, seed, qlearning_defaults(slip))


def problems():
    """The traced cases: name -> (problem factory, NEAT sizes)."""
    from neatcomp.envs.boxman import BoxmanEnv
    from neatcomp.envs.fourrooms import FourRoomsEnv
    from neatcomp.fitness import OperatorProblem

    def make(env, q_episodes, kind, **kw):
        def build():
            model, wvf = _q_learned(env(), q_episodes)
            return OperatorProblem(model, wvf.q, wvf.compositions(kind), wvf.bounds, kind,
                                   seed=3, **kw)
        return build

    return {
        "fr9_and": (make(lambda: FourRoomsEnv(layout="9x9"), 400, "and"), 40, 25),
        "fr9_not_shared": (make(lambda: FourRoomsEnv(layout="9x9"), 400, "not",
                                sampling="shared"), 30, 15),
        "fr9_and_exact": (make(lambda: FourRoomsEnv(layout="9x9"), 400, "and",
                               sampling="exact"), 40, 15),
        "fr9_slip05_or": (make(lambda: FourRoomsEnv(layout="9x9", slip=0.05), 400, "or"),
                          30, 15),
        "fr13_and": (make(lambda: FourRoomsEnv(layout="13x13"), 1500, "and"), 30, 12),
        "fr13_or_success": (make(lambda: FourRoomsEnv(layout="13x13"), 1500, "or",
                                 fitness="success"), 20, 8),
        "fr13_slip10_and": (make(lambda: FourRoomsEnv(layout="13x13", slip=0.1), 1500, "and"),
                            16, 6),
        "boxman_and": (make(BoxmanEnv, 400, "and", episodes=15), 30, 15),
    }


def trace(name: str, n_jobs: int = 1, params: dict | None = None) -> dict:
    """Run case ``name`` and return its per-generation fingerprints."""
    from neatcomp.evolve import run_neat
    from neatcomp.hyper import NEATParams

    build, population, generations = problems()[name]
    problem = build()
    neat_params = NEATParams(**params) if params else NEATParams(
        population=population, generations=generations)
    reporter = TraceReporter()
    with tempfile.TemporaryDirectory() as tmp:
        result = run_neat(problem, neat_params, seed=11, n_jobs=n_jobs,
                          config_path=Path(tmp) / "config.ini", reporters=[reporter])
    key, fitness, _, genome = result.final_best
    return {"params": neat_params.to_dict(), "generations": reporter.rows,
            "final_best": [int(key), float(fitness).hex(),
                           _digest(genome_fingerprint(genome))],
            "q_digest": hashlib.sha256(np.ascontiguousarray(problem.q).tobytes()).hexdigest()[:16]}


def main() -> None:
    TRACES.parent.mkdir(exist_ok=True)
    out = {name: trace(name) for name in problems()}
    TRACES.write_text(json.dumps(out, indent=1) + "\n")
    print(f"wrote {TRACES}")


if __name__ == "__main__":
    main()

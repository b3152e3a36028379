"""What a NEAT run records, as neat-python reporters (``neat.reporting.BaseReporter``):
the hall of fame, the per-generation statistics (history.csv, dvclive) and a progress bar.

neatcomp's generation loop (neatcomp.evolve) calls them as ``Population.run`` does:
``start_generation``, then ``post_evaluate`` once the generation's fitness is known, then
``end_generation``. None of them draws a random number, so they do not change the evolution.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field

import numpy as np
from neat.reporting import BaseReporter


@dataclass
class HallOfFame:
    """The ``size`` highest-fitness genomes seen in a run (one entry per genome key)."""

    size: int = 10
    entries: dict = field(default_factory=dict)  # key -> (fitness, generation, genome)
    # the key of the lowest-ranked entry, kept until the entries change (a generation
    # offers 300 genomes, nearly all below it)
    _worst: int | None = field(default=None, repr=False, compare=False)

    def offer(self, key: int, fitness: float, generation: int, genome) -> None:
        old = self.entries.get(key)
        if old is not None and old[0] >= fitness:
            return
        if old is None and len(self.entries) >= self.size:
            worst = self._worst
            if worst is None:
                worst = self._worst = min(self.entries, key=self._rank)
            if self._rank_of(fitness, generation, key) <= self._rank(worst):
                return
            del self.entries[worst]
        self.entries[key] = (float(fitness), int(generation), copy.deepcopy(genome))
        self._worst = None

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


class HallOfFameReporter(BaseReporter):
    """Offers every evaluated genome to a :class:`HallOfFame`."""

    def __init__(self, hall: HallOfFame):
        self.hall = hall
        self.generation = 0

    def start_generation(self, generation):
        self.generation = generation

    def post_evaluate(self, config, population, species, best_genome):
        for key, genome in population.items():
            self.hall.offer(key, genome.fitness, self.generation, genome)


def _genome_size(genome) -> tuple[int, int]:
    enabled = sum(1 for c in genome.connections.values() if c.enabled)
    return len(genome.nodes), enabled


class HistoryReporter(BaseReporter):
    """One row of statistics per generation: fitness (mean, max, std), species, network
    sizes and the environment steps used so far (``env_steps``, which the generation loop
    sets after each evaluation). Rows go to ``rows`` and to each function of ``listeners``."""

    def __init__(self, rows: list[dict] | None = None, listeners=()):
        self.rows = [] if rows is None else rows
        self.listeners = list(listeners)
        self.generation = 0
        self.env_steps = self.rows[-1]["env_steps"] if self.rows else 0

    def start_generation(self, generation):
        self.generation = generation

    def post_evaluate(self, config, population, species, best_genome):
        genomes = list(population.values())
        fit = np.array([g.fitness for g in genomes])
        sizes = np.array([_genome_size(g) for g in genomes])
        best_nodes, best_connections = _genome_size(best_genome)
        row = {"generation": self.generation, "env_steps": int(self.env_steps),
               "mean_fitness": float(np.mean(fit)), "max_fitness": float(np.max(fit)),
               "std_fitness": float(np.std(fit)), "species": len(species.species),
               "mean_nodes": float(sizes[:, 0].mean()),
               "mean_connections": float(sizes[:, 1].mean()),
               "best_nodes": int(best_nodes), "best_connections": int(best_connections)}
        self.rows.append(row)
        for listener in self.listeners:
            listener(row)


class DvcliveReporter:
    """A listener of :class:`HistoryReporter` that logs each row to dvclive (one step per
    generation); ``replay`` logs rows recorded before a resume, so that a resumed run's
    curves equal an uninterrupted one's."""

    def __init__(self, live):
        self.live = live

    def __call__(self, row: dict) -> None:
        for k, v in row.items():
            if k != "generation":
                self.live.log_metric(k, v)
        self.live.next_step()

    def replay(self, rows: list[dict]) -> None:
        for row in rows:
            self(row)


class ProgressReporter(BaseReporter):
    """A tqdm bar over the generations, showing the best and mean fitness."""

    def __init__(self, generations: int, start: int, history: HistoryReporter):
        from tqdm import tqdm

        self.history = history
        # the last generation is evaluated but not reproduced, so it never ends here
        self.bar = tqdm(total=generations - 1, initial=start, desc="NEAT", unit="gen",
                        leave=False)

    def end_generation(self, config, population, species_set):
        row = self.history.rows[-1]
        self.bar.update(1)
        self.bar.set_postfix(max=f"{row['max_fitness']:.1f}", mean=f"{row['mean_fitness']:.1f}")

    def close(self):
        self.bar.close()

"""Lean genomes: neat-python's reproduction with the nodes that feed nothing removed.

Under the thesis' structural mutation rates (node add 0.2, delete 0.1; connection add 0.3,
delete 0.2) genomes keep the nodes whose connections were deleted: at 1000 generations a
genome carries about 70 nodes of which only a few reach the output, and neat-python copies,
mutates and compares every one of them in every generation. With ``prune_dead_nodes`` the
reproduction class below drops, from every genome it returns, each hidden node without an
enabled path to the output, with the connections that touch it. Such a node never changes
the network's output (neat-python's own ``FeedForwardNetwork`` skips it too), so only the
course of evolution changes: the genes that later mutations and crossovers can pick, and
the genetic distances. It is a protocol choice (docs/choices.md), off unless asked for.

The class extends neat-python through its config (the reproduction type), as its
documentation intends; with pruning off it is ``DefaultReproduction`` exactly.
"""

from __future__ import annotations

from neat.config import ConfigParameter, DefaultClassConfig
from neat.reproduction import DefaultReproduction


def dead_nodes(genome, output_keys) -> set[int]:
    """Hidden nodes of ``genome`` with no enabled path to an output."""
    feeds: dict[int, list[int]] = {}
    for (src, dst), conn in genome.connections.items():
        if conn.enabled:
            feeds.setdefault(dst, []).append(src)
    alive, todo = set(output_keys), list(output_keys)
    while todo:
        for src in feeds.get(todo.pop(), ()):
            if src not in alive:
                alive.add(src)
                todo.append(src)
    return {k for k in genome.nodes if k not in alive}


def prune_dead_nodes(genome, output_keys) -> int:
    """Remove the dead hidden nodes of ``genome`` and every connection touching one; how
    many nodes went."""
    dead = dead_nodes(genome, output_keys)
    if dead:
        for key in [k for k in genome.connections if k[0] in dead or k[1] in dead]:
            del genome.connections[key]
        for key in dead:
            del genome.nodes[key]
    return len(dead)


class LeanReproduction(DefaultReproduction):
    """``DefaultReproduction`` whose offspring lose their dead nodes when
    ``prune_dead_nodes`` is true (INI section ``[LeanReproduction]``)."""

    @classmethod
    def parse_config(cls, param_dict):
        return DefaultClassConfig(param_dict,
                                  [ConfigParameter('elitism', int, 0),
                                   ConfigParameter('survival_threshold', float, 0.2),
                                   ConfigParameter('min_species_size', int, 1),
                                   ConfigParameter('prune_dead_nodes', bool, False)],
                                  'LeanReproduction')

    def reproduce(self, config, species, pop_size, generation):
        population = super().reproduce(config, species, pop_size, generation)
        if self.reproduction_config.prune_dead_nodes:
            outputs = config.genome_config.output_keys
            for genome in population.values():
                prune_dead_nodes(genome, outputs)
        return population

"""neat-python's config classes as neatcomp runs them: lean genomes, fast speciation.

**Lean genomes.** Under the thesis' structural mutation rates (node add 0.2, delete 0.1; connection add 0.3,
delete 0.2) genomes keep the nodes whose connections were deleted: at 1000 generations a
genome carries about 70 nodes of which only a few reach the output, and neat-python copies,
mutates and compares every one of them in every generation. With ``prune_dead_nodes`` the
reproduction class below drops, from every genome it returns, each hidden node without an
enabled path to the output, with the connections that touch it. Such a node never changes
the network's output (neat-python's own ``FeedForwardNetwork`` skips it too), so only the
course of evolution changes: the genes that later mutations and crossovers can pick, and
the genetic distances. It is a protocol choice (docs/choices.md), off unless asked for.

**Fast speciation.** ``DefaultSpeciesSet`` compares genomes one pair at a time in Python
(``DefaultGenome.distance``), about 5000 pairs per generation at population 300: most of
neat-python's time once genomes are lean. :class:`BatchSpeciesSet` places genomes by the
same rules and computes the same distances, float for float (the same operations in the
same order), for one representative against the whole population at once with numpy.

Both classes extend neat-python through its config (the reproduction and species-set
types), as its documentation intends; tests check that they evolve exactly the genomes and
species of the stock classes.
"""

from __future__ import annotations

import numpy as np
from neat.config import ConfigParameter, DefaultClassConfig
from neat.math_util import mean, stdev
from neat.reproduction import DefaultReproduction
from neat.species import DefaultSpeciesSet, Species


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


class _GeneTables:
    """The population's genes by key, as arrays over the genomes that carry each gene."""

    def __init__(self, genomes: list):
        self.index = {g.key: i for i, g in enumerate(genomes)}
        self.n_nodes = np.array([len(g.nodes) for g in genomes])
        self.n_conns = np.array([len(g.connections) for g in genomes])
        self.names: dict[str, int] = {}
        nodes: dict[int, list] = {}
        conns: dict[tuple, list] = {}
        for i, g in enumerate(genomes):
            for k, n in g.nodes.items():
                nodes.setdefault(k, []).append((i, n.bias, n.response, n.time_constant,
                                                self.code(n.activation),
                                                self.code(n.aggregation)))
            for k, c in g.connections.items():
                conns.setdefault(k, []).append((i, c.weight, c.enabled))
        self.nodes = {k: tuple(np.array(col) for col in zip(*rows)) for k, rows in nodes.items()}
        self.conns = {k: tuple(np.array(col) for col in zip(*rows)) for k, rows in conns.items()}

    def code(self, name: str) -> int:
        return self.names.setdefault(name, len(self.names))

    def distances(self, rep, rows: np.ndarray, weight: float, disjoint: float) -> np.ndarray:
        """``rep.distance(g)`` (DefaultGenome.distance) for the genomes ``rows``: homologous
        genes' distances summed in ``rep``'s gene order, from 0.0, as it does."""
        n = self.n_nodes.size
        where = np.full(n, -1)
        where[rows] = np.arange(len(rows))
        acc = np.zeros(len(rows))
        shared = np.zeros(len(rows), dtype=np.int64)
        for k, gene in rep.nodes.items():
            table = self.nodes.get(k)
            if table is None:
                continue
            idx, bias, response, tau, act, agg = table
            at = where[idx]
            keep = at >= 0
            at = at[keep]
            d = np.abs(gene.bias - bias[keep]) + np.abs(gene.response - response[keep])
            d = d + np.abs(gene.time_constant - tau[keep])
            d = d + (act[keep] != self.code(gene.activation)) * 1.0
            d = d + (agg[keep] != self.code(gene.aggregation)) * 1.0
            column = np.zeros(len(rows))
            column[at] = d * weight
            acc = acc + column  # + 0.0 where the gene is not shared: exact
            shared[at] += 1
        nodes = self.n_nodes[rows]
        node_distance = (acc + disjoint * (len(rep.nodes) + nodes - 2 * shared)) \
            / np.maximum(len(rep.nodes), nodes)
        conns = self.n_conns[rows]
        acc = np.zeros(len(rows))
        shared = np.zeros(len(rows), dtype=np.int64)
        for k, gene in rep.connections.items():
            table = self.conns.get(k)
            if table is None:
                continue
            idx, w, enabled = table
            at = where[idx]
            keep = at >= 0
            at = at[keep]
            d = np.abs(gene.weight - w[keep]) + (enabled[keep] != gene.enabled) * 1.0
            column = np.zeros(len(rows))
            column[at] = d * weight
            acc = acc + column
            shared[at] += 1
        most = np.maximum(len(rep.connections), conns)
        with np.errstate(invalid="ignore", divide="ignore"):
            conn_distance = np.where(most > 0, (acc + disjoint * (len(rep.connections) + conns
                                                                  - 2 * shared)) / most, 0.0)
        return node_distance + conn_distance


class BatchSpeciesSet(DefaultSpeciesSet):
    """``DefaultSpeciesSet.speciate`` with each representative's distances to the
    population computed in one batch (INI section ``[BatchSpeciesSet]``)."""

    @classmethod
    def parse_config(cls, param_dict):
        return DefaultClassConfig(param_dict,
                                  [ConfigParameter('compatibility_threshold', float)],
                                  'BatchSpeciesSet')

    def speciate(self, config, population, generation):
        """The placement rules of ``DefaultSpeciesSet.speciate``: each species' new
        representative is the unplaced genome closest to its old one; then, in key order,
        each genome joins the species of its closest representative within the threshold,
        or founds a new species. Distances are memoised by genome keys, in both orders, as
        neat-python's cache does, so a pair's first computation decides its value."""
        assert isinstance(population, dict)
        gc = config.genome_config
        weight, disjoint = gc.compatibility_weight_coefficient, \
            gc.compatibility_disjoint_coefficient
        threshold = self.species_set_config.compatibility_threshold
        keys = sorted(population)
        genomes = [population[k] for k in keys]
        tables = _GeneTables(genomes)
        cache: dict[tuple[int, int], float] = {}

        def from_rep(rep, rows: np.ndarray) -> np.ndarray:
            """Distances (rep, genome) for genomes ``rows``, memoised."""
            out = np.empty(len(rows))
            todo = []
            for j, r in enumerate(rows.tolist()):
                d = cache.get((rep.key, keys[r]))
                if d is None:
                    todo.append(j)
                else:
                    out[j] = d
            if todo:
                todo = np.array(todo)
                fresh = tables.distances(rep, rows[todo], weight, disjoint)
                out[todo] = fresh
                for j, d in zip(todo.tolist(), fresh.tolist(), strict=True):
                    cache[rep.key, keys[rows[j]]] = d
                    cache[keys[rows[j]], rep.key] = d
            return out

        unplaced = np.ones(len(keys), dtype=bool)
        reps: dict[int, int] = {}  # species id -> row of its new representative
        members: dict[int, list[int]] = {}
        for sid in sorted(self.species):
            rows = np.flatnonzero(unplaced)
            d = from_rep(self.species[sid].representative, rows)
            rep_row = int(rows[int(np.argmin(d))])  # the first closest, as min() takes
            reps[sid], members[sid] = rep_row, [keys[rep_row]]
            unplaced[rep_row] = False
        # distances of every later genome to each representative, filled as reps appear
        order = np.flatnonzero(unplaced)
        rank = np.full(len(keys), -1)
        rank[order] = np.arange(len(order))
        columns = {sid: from_rep(genomes[row], order) for sid, row in reps.items()}
        for pos, row in enumerate(order.tolist()):
            best_sid, best_d = None, None
            for sid in reps:
                d = columns[sid][pos]
                if d < threshold and (best_d is None or d < best_d):
                    best_sid, best_d = sid, d
            if best_sid is not None:
                members[best_sid].append(keys[row])
            else:
                sid = next(self.indexer)
                reps[sid], members[sid] = row, [keys[row]]
                later = order[pos:]
                column = np.full(len(order), np.inf)
                column[pos:] = from_rep(genomes[row], later)
                columns[sid] = column
        self.genome_to_species = {}
        for sid in sorted(reps):
            s = self.species.get(sid)
            if s is None:
                s = Species(sid, generation)
                self.species[sid] = s
            for gid in members[sid]:
                self.genome_to_species[gid] = sid
            s.update(population[keys[reps[sid]]], {gid: population[gid] for gid in members[sid]})
        if len(population) > 1:
            self.reporters.info(f'Mean genetic distance {mean(cache.values()):.3f}, '
                                f'standard deviation {stdev(cache.values()):.3f}')

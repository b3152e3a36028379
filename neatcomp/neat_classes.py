"""neat-python's config classes as neatcomp runs them: lean genomes, fast speciation.

**Lean genomes.** Under the thesis' structural mutation rates (node add 0.2, delete 0.1;
connection add 0.3, delete 0.2) genomes keep the nodes whose connections were deleted: at
1000 generations a genome carries about 70 nodes of which only a few reach the output, and
neat-python copies, mutates and compares every one of them in every generation. With
``prune_dead_nodes`` the reproduction class below drops, from every genome it returns,
each hidden node without an enabled path to the output, with the connections that touch
it. Such a node never changes the network's output (neat-python's own
``FeedForwardNetwork`` skips it too), so only the course of evolution changes: the genes
that later mutations and crossovers can pick, and the genetic distances. It is a protocol
choice (docs/choices.md), off unless asked for.

**Fast speciation.** ``DefaultSpeciesSet`` compares genomes one pair at a time in Python
(``DefaultGenome.distance``), about 5000 pairs per generation at population 300: most of
neat-python's time once genomes are lean. :class:`BatchSpeciesSet` places genomes by the
same rules and computes the same distances, float for float (the same operations in the
same order), for all representatives against the whole population in one numpy batch.

**Fast genes.** Once genomes are lean, the rest of neat-python's time goes to the genes
themselves: each crossover, copy, mutation and distance of a gene is a few method calls and
a ``getattr`` per attribute and config value. :class:`FastGenome` does that work inline for
neat-python's default genes: the same random draws in the same order, the same float
operations, so the same genomes.

All of them extend neat-python through its config (the genome, reproduction and
species-set types), as its documentation intends; tests check that they evolve exactly the
genomes and species of the stock classes.
"""

from __future__ import annotations

import warnings
import weakref
from random import choice, gauss, random, uniform

import numpy as np
from neat.config import ConfigParameter, DefaultClassConfig
from neat.genes import DefaultConnectionGene, DefaultNodeGene
from neat.genome import DefaultGenome
from neat.graphs import creates_cycle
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


class _FloatRule:
    """A ``FloatAttribute``'s config values, read once: ``mutate`` and ``init`` do what its
    ``mutate_value`` and ``init_value`` do, draw for draw."""

    def __init__(self, config, name: str):
        def get(item):
            return getattr(config, f"{name}_{item}")

        self.name = f"{name}_init_type"
        self.rate, self.power = get("mutate_rate"), get("mutate_power")
        self.replace = get("replace_rate") + self.rate  # the sum mutate_value compares with
        self.low, self.high = get("min_value"), get("max_value")
        self.mean, self.stdev, self.kind = get("init_mean"), get("init_stdev"), \
            get("init_type")

    def init(self):
        kind = self.kind.lower()
        if "gauss" in kind or "normal" in kind:
            return max(min(gauss(self.mean, self.stdev), self.high), self.low)
        if "uniform" in kind:
            return uniform(max(self.low, self.mean - 2 * self.stdev),
                           min(self.high, self.mean + 2 * self.stdev))
        raise RuntimeError(f"Unknown init_type {self.kind!r} for {self.name!s}")

    def mutate(self, value):
        r = random()
        if r < self.rate:
            return max(min(value + gauss(0.0, self.power), self.high), self.low)
        if r < self.replace:
            return self.init()
        return value


class _GeneRules:
    """The mutation rules of the default genes' attributes under one genome config (read
    once per config: neat-python keeps a run's config fixed)."""

    _cache: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()

    @classmethod
    def of(cls, config) -> _GeneRules:
        rules = cls._cache.get(config)
        if rules is None:
            rules = cls._cache[config] = cls(config)
        return rules

    def __init__(self, config):
        self.weight, self.bias, self.response, self.time_constant = (
            _FloatRule(config, name) for name in ("weight", "bias", "response",
                                                  "time_constant"))
        self.enabled_rate = config.enabled_mutate_rate
        self.to_false, self.to_true = config.enabled_rate_to_false_add, \
            config.enabled_rate_to_true_add
        self.activation = config.activation_mutate_rate, config.activation_options
        self.aggregation = config.aggregation_mutate_rate, config.aggregation_options


def _choose(value, rule):
    """``StringAttribute.mutate_value``: ``rule`` is (mutate rate, options)."""
    rate, options = rule
    if rate > 0 and random() < rate:
        return choice(options)
    return value


def _new_connection(key, innovation, weight, enabled):
    gene = DefaultConnectionGene.__new__(DefaultConnectionGene)
    gene.key, gene.innovation, gene.weight, gene.enabled = key, innovation, weight, enabled
    return gene


def _new_node(key, bias, response, activation, aggregation, time_constant):
    gene = DefaultNodeGene.__new__(DefaultNodeGene)
    gene.key, gene.bias, gene.response = key, bias, response
    gene.activation, gene.aggregation, gene.time_constant = activation, aggregation, \
        time_constant
    return gene


def _cross_connections(a, b):
    """``a.crossover(b)`` for connection genes: each attribute from ``a`` when a draw is
    above 0.5, then NEAT's rule that a gene disabled in either parent stays disabled with
    probability 0.75."""
    gene = _new_connection(a.key, a.innovation, a.weight if random() > 0.5 else b.weight,
                           a.enabled if random() > 0.5 else b.enabled)
    if (not a.enabled or not b.enabled) and random() < 0.75:
        gene.enabled = False
    return gene


def _cross_nodes(a, b):
    """``a.crossover(b)`` for node genes, attribute by attribute in the gene's order."""
    return _new_node(a.key,
                     a.bias if random() > 0.5 else b.bias,
                     a.response if random() > 0.5 else b.response,
                     a.activation if random() > 0.5 else b.activation,
                     a.aggregation if random() > 0.5 else b.aggregation,
                     a.time_constant if random() > 0.5 else b.time_constant)


def _per_gene(homologous: float, disjoint: float, shared: int, size1: int, size2: int):
    """One gene set's part of ``DefaultGenome.distance``: the homologous genes' distances
    plus ``disjoint`` per gene in only one genome, over the larger gene count."""
    return (homologous + disjoint * (size1 + size2 - 2 * shared)) / max(size1, size2)


class FastGenome(DefaultGenome):
    """``DefaultGenome`` with the per-gene work of crossover, mutation and distance done
    inline (INI section ``[FastGenome]``, the same keys as ``[DefaultGenome]``). Its genes
    are neat-python's ``DefaultNodeGene`` and ``DefaultConnectionGene``; structural
    mutations are the stock ones."""

    def configure_crossover(self, genome1, genome2, config):
        """``DefaultGenome.configure_crossover``: connections lined up by innovation number
        (in the same set order), homologous ones crossed, the fitter parent's others copied,
        a feed-forward cycle skipped; then the nodes. A connection can close a cycle only
        if one already ends where it starts and one already starts where it ends (else
        nothing is reachable from its end), so ``creates_cycle`` runs only then."""
        if genome1.fitness > genome2.fitness:
            parent1, parent2 = genome1, genome2
        else:
            parent1, parent2 = genome2, genome1
        by_innovation1 = {cg.innovation: cg for cg in parent1.connections.values()}
        by_innovation2 = {cg.innovation: cg for cg in parent2.connections.values()}
        feed_forward = config.feed_forward
        connections, starts, ends = self.connections, set(), set()
        for innovation in set(by_innovation1.keys()) | set(by_innovation2.keys()):
            cg1 = by_innovation1.get(innovation)
            if cg1 is None:
                continue  # only in the less fit parent
            cg2 = by_innovation2.get(innovation)
            if cg2 is None or cg1.key != cg2.key:
                if cg2 is not None:
                    warnings.warn(f"Innovation number collision: innovation {innovation} "
                                  f"assigned to both {cg1.key} and {cg2.key}. Treating as "
                                  "disjoint genes.", RuntimeWarning, stacklevel=2)
                gene = _new_connection(cg1.key, cg1.innovation, cg1.weight, cg1.enabled)
            else:
                gene = _cross_connections(cg1, cg2)
            start, end = gene.key
            if feed_forward and (start == end or start in ends and end in starts
                                 and creates_cycle(list(connections), gene.key)):
                continue
            connections[gene.key] = gene
            starts.add(start)
            ends.add(end)
        nodes2 = parent2.nodes
        for key, ng1 in parent1.nodes.items():
            ng2 = nodes2.get(key)
            self.nodes[key] = (_new_node(key, ng1.bias, ng1.response, ng1.activation,
                                         ng1.aggregation, ng1.time_constant)
                               if ng2 is None else _cross_nodes(ng1, ng2))

    def mutate(self, config):
        """``DefaultGenome.mutate``: the structural mutations (stock), then every
        connection's weight and enabled flag, then every node's bias, response, activation,
        aggregation and time constant, as the genes' ``mutate`` does."""
        rules = _GeneRules.of(config)
        self._mutate_structure(config)
        # the weights' rule (_FloatRule.mutate) written out: a call less per connection
        weight = rules.weight
        w_rate, w_replace, w_power, w_low, w_high = weight.rate, weight.replace, weight.power, \
            weight.low, weight.high
        rate = rules.enabled_rate
        to_false, to_true = rate + rules.to_false, rate + rules.to_true
        for cg in self.connections.values():
            r = random()
            if r < w_rate:
                cg.weight = max(min(cg.weight + gauss(0.0, w_power), w_high), w_low)
            elif r < w_replace:
                cg.weight = weight.init()
            flip = to_false if cg.enabled else to_true
            if flip > 0 and random() < flip:
                cg.enabled = random() < 0.5
        bias, response, tau = rules.bias.mutate, rules.response.mutate, \
            rules.time_constant.mutate
        activation, aggregation = rules.activation, rules.aggregation
        for ng in self.nodes.values():
            ng.bias = bias(ng.bias)
            ng.response = response(ng.response)
            ng.activation = _choose(ng.activation, activation)
            ng.aggregation = _choose(ng.aggregation, aggregation)
            ng.time_constant = tau(ng.time_constant)

    def _mutate_structure(self, config):
        """The structural part of ``DefaultGenome.mutate``, draw for draw."""
        add_node, delete_node = config.node_add_prob, config.node_delete_prob
        add_conn, delete_conn = config.conn_add_prob, config.conn_delete_prob
        if config.single_structural_mutation:
            div = max(1, add_node + delete_node + add_conn + delete_conn)
            r = random()
            if r < add_node / div:
                self.mutate_add_node(config)
            elif r < (add_node + delete_node) / div:
                self.mutate_delete_node(config)
            elif r < (add_node + delete_node + add_conn) / div:
                self.mutate_add_connection(config)
            elif r < (add_node + delete_node + add_conn + delete_conn) / div:
                self.mutate_delete_connection()
            return
        if random() < add_node:
            self.mutate_add_node(config)
        if random() < delete_node:
            self.mutate_delete_node(config)
        if random() < add_conn:
            self.mutate_add_connection(config)
        if random() < delete_conn:
            self.mutate_delete_connection()

    def distance(self, other, config):
        """``DefaultGenome.distance``: the homologous genes' distances added in this
        genome's gene order, the disjoint ones counted (as both sets' sizes less twice the
        shared genes)."""
        weight = config.compatibility_weight_coefficient
        disjoint = config.compatibility_disjoint_coefficient
        node_distance = 0.0
        nodes1, nodes2 = self.nodes, other.nodes
        if nodes1 or nodes2:
            shared, find = 0, nodes2.get
            for key, n1 in nodes1.items():
                n2 = find(key)
                if n2 is not None:
                    shared += 1
                    d = abs(n1.bias - n2.bias) + abs(n1.response - n2.response)
                    d += abs(n1.time_constant - n2.time_constant)
                    if n1.activation != n2.activation:
                        d += 1.0
                    if n1.aggregation != n2.aggregation:
                        d += 1.0
                    node_distance += d * weight
            node_distance = _per_gene(node_distance, disjoint, shared, len(nodes1), len(nodes2))
        connection_distance = 0.0
        conns1, conns2 = self.connections, other.connections
        if conns1 or conns2:
            shared, find = 0, conns2.get
            for key, c1 in conns1.items():
                c2 = find(key)
                if c2 is not None:
                    shared += 1
                    d = abs(c1.weight - c2.weight)
                    if c1.enabled != c2.enabled:
                        d += 1.0
                    connection_distance += d * weight
            connection_distance = _per_gene(connection_distance, disjoint, shared, len(conns1),
                                            len(conns2))
        return node_distance + connection_distance


def _conn_codes(keys: list[tuple[int, int]]) -> np.ndarray:
    """One integer per connection key (node ids stay far below 2**31)."""
    ends = np.array(keys, dtype=np.int64).reshape(-1, 2)
    return ends[:, 0] * (1 << 32) + ends[:, 1]


class _GeneTables:
    """Every gene of the population in flat arrays, grouped by gene key: ``slices[key]`` is
    the range of rows holding that gene, one row per genome that carries it."""

    def __init__(self, genomes: list):
        self.n_nodes = np.array([len(g.nodes) for g in genomes])
        self.n_conns = np.array([len(g.connections) for g in genomes])
        nodes = [n for g in genomes for n in g.nodes.values()]
        conns = [c for g in genomes for c in g.connections.values()]
        self.nodes, self.node_slices = self._group(
            np.array([k for g in genomes for k in g.nodes], dtype=np.int64),
            np.repeat(np.arange(len(genomes)), self.n_nodes),
            [[n.bias for n in nodes], [n.response for n in nodes],
             [n.time_constant for n in nodes], [n.activation for n in nodes],
             [n.aggregation for n in nodes]])
        self.conns, self.conn_slices = self._group(
            _conn_codes([k for g in genomes for k in g.connections]),
            np.repeat(np.arange(len(genomes)), self.n_conns),
            [[c.weight for c in conns], [c.enabled for c in conns]])

    @staticmethod
    def _group(keys: np.ndarray, genome: np.ndarray, attributes: list[list]):
        """Columns (genome, attributes...) sorted by gene key (stably: genomes in order
        within a gene), and each key's row range."""
        if not keys.size:
            return (np.zeros(0, dtype=np.int64),) * (1 + len(attributes)), {}
        order = np.argsort(keys, kind="stable")
        keys = keys[order]
        unique, starts = np.unique(keys, return_index=True)
        stops = np.append(starts[1:], len(keys))
        slices = dict(zip(unique.tolist(), zip(starts.tolist(), stops.tolist(), strict=True),
                          strict=True))
        return (genome[order], *(np.array(column)[order] for column in attributes)), slices

    @staticmethod
    def _matches(keys, slices):
        """Rows of the population's genes whose keys are ``keys`` (one list per
        representative, concatenated), in that order, and for each row the position of its
        key in the concatenation."""
        starts, lengths, owner = [], [], []
        for j, key in enumerate(keys):
            span = slices.get(key)
            if span is not None:
                starts.append(span[0])
                lengths.append(span[1] - span[0])
                owner.append(j)
        if not starts:
            return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
        lengths = np.array(lengths)
        first = np.cumsum(lengths) - lengths  # where each key's rows begin in the result
        within = np.arange(int(lengths.sum())) - np.repeat(first, lengths)
        return np.repeat(starts, lengths) + within, np.repeat(owner, lengths)

    def distances(self, reps: list, rows: np.ndarray, weight: float,
                  disjoint: float) -> np.ndarray:
        """``rep.distance(g)`` (neat-python's DefaultGenome.distance) for each of ``reps``
        and each of the genomes ``rows``, a row per representative: the homologous genes'
        distances added, from 0.0, in the representative's gene order (np.add.at adds in
        index order, and a representative's genes come in its order), then the disjoint
        genes as it counts them. A pair's value does not depend on the other pairs."""
        where = np.full(self.n_nodes.size, -1)
        where[rows] = np.arange(len(rows))
        n, shape = len(rows), (len(reps), len(rows))

        def homologous(genes, keys, slices, columns, gene_distance):
            """(the homologous genes' distances added, how many are shared) per pair."""
            owner_rep = np.repeat(np.arange(len(reps)), [len(g) for g in genes])
            genes = [gene for group in genes for gene in group]
            match, j = self._matches(keys, slices)
            if not match.size:
                return np.zeros(shape), np.zeros(shape, dtype=np.int64)
            at = where[columns[0][match]]
            keep = at >= 0
            match, j, at = match[keep], j[keep], at[keep]
            cell = owner_rep[j] * n + at
            acc = np.zeros(len(reps) * n)
            np.add.at(acc, cell, gene_distance(genes, j, match) * weight)
            return acc.reshape(shape), np.bincount(cell, minlength=acc.size).reshape(shape)

        def node_distance(genes, j, match):
            _, bias, response, tau, act, agg = self.nodes
            d = np.abs(np.array([g.bias for g in genes])[j] - bias[match])
            d = d + np.abs(np.array([g.response for g in genes])[j] - response[match])
            d = d + np.abs(np.array([g.time_constant for g in genes])[j] - tau[match])
            d = d + (np.array([g.activation for g in genes])[j] != act[match]) * 1.0
            return d + (np.array([g.aggregation for g in genes])[j] != agg[match]) * 1.0

        def conn_distance(genes, j, match):
            _, w, enabled = self.conns
            d = np.abs(np.array([g.weight for g in genes])[j] - w[match])
            return d + (np.array([g.enabled for g in genes])[j] != enabled[match]) * 1.0

        size = np.array([[len(r.nodes)] for r in reps])
        acc, shared = homologous([list(r.nodes.values()) for r in reps],
                                 [k for r in reps for k in r.nodes], self.node_slices,
                                 self.nodes, node_distance)
        nodes = self.n_nodes[rows]
        node_part = (acc + disjoint * (size + nodes - 2 * shared)) / np.maximum(size, nodes)
        size = np.array([[len(r.connections)] for r in reps])
        acc, shared = homologous([list(r.connections.values()) for r in reps],
                                 _conn_codes([k for r in reps for k in r.connections]).tolist(),
                                 self.conn_slices, self.conns, conn_distance)
        conns = self.n_conns[rows]
        most = np.maximum(size, conns)
        with np.errstate(invalid="ignore", divide="ignore"):
            conn_part = np.where(most > 0, (acc + disjoint * (size + conns - 2 * shared))
                                 / most, 0.0)
        return node_part + conn_part


# With fewer species than this the stock pairwise loop is used (same result): the gene
# tables cost about as much as one representative's pairwise distances. Measured on a
# production population (9x9 OR, generation 1800, 300 genomes of ~7 nodes and ~11
# connections): 1 species stock 3.5 ms, batched 3.9; 2 species 6.0 and 4.3; 3 species 9.7
# and 4.5.
_BATCH_FROM_SPECIES = 2


class BatchSpeciesSet(DefaultSpeciesSet):
    """``DefaultSpeciesSet.speciate`` with the representatives' distances to the
    population computed in batches (INI section ``[BatchSpeciesSet]``)."""

    @classmethod
    def parse_config(cls, param_dict):
        return DefaultClassConfig(param_dict,
                                  [ConfigParameter('compatibility_threshold', float)],
                                  'BatchSpeciesSet')

    def speciate(self, config, population, generation):
        """The placement rules of ``DefaultSpeciesSet.speciate``: each species' new
        representative is the unplaced genome closest to its old one; then, in key order,
        each genome joins the species of its closest representative within the threshold,
        or founds a new species. Distances are memoised by genome key in both orders, as
        neat-python's cache does, so a pair's first computation decides its value (the
        logged mean distance may differ from neat-python's in its last bits: it sums the
        same values in another order)."""
        assert isinstance(population, dict)
        if len(self.species) < _BATCH_FROM_SPECIES:
            # few representatives: neat-python's pairwise loop costs less than the tables
            return super().speciate(config, population, generation)
        gc = config.genome_config
        weight, disjoint = gc.compatibility_weight_coefficient, \
            gc.compatibility_disjoint_coefficient
        threshold = self.species_set_config.compatibility_threshold
        keys = sorted(population)
        genomes = [population[k] for k in keys]
        tables = _GeneTables(genomes)
        # a slot per genome key: the population's, then old representatives not in it
        slot = {k: i for i, k in enumerate(keys)}
        for s in self.species.values():
            slot.setdefault(s.representative.key, len(slot))
        memo = np.full((len(slot), len(slot)), np.nan)

        def from_rep(rep, rows: np.ndarray, fresh: np.ndarray | None = None) -> np.ndarray:
            """``rep``'s distances to the genomes ``rows``, memoised; ``fresh``: the same
            distances computed already (in a batch), used where the memo has none."""
            r = slot[rep.key]
            out = memo[r, rows]
            todo = np.isnan(out)
            if todo.any():
                new = fresh[todo] if fresh is not None else \
                    tables.distances([rep], rows[todo], weight, disjoint)[0]
                out[todo] = new
                memo[r, rows[todo]] = new
                memo[rows[todo], r] = new
            return out

        unplaced = np.ones(len(keys), dtype=bool)
        reps: dict[int, int] = {}  # species id -> row of its new representative
        members: dict[int, list[int]] = {}
        old = [self.species[sid].representative for sid in sorted(self.species)]
        batch = tables.distances(old, np.arange(len(keys)), weight, disjoint)
        for sid, rep, fresh in zip(sorted(self.species), old, batch, strict=True):
            rows = np.flatnonzero(unplaced)
            d = from_rep(rep, rows, fresh[rows])
            rep_row = int(rows[int(np.argmin(d))])  # the first closest, as min() takes
            reps[sid], members[sid] = rep_row, [keys[rep_row]]
            unplaced[rep_row] = False
        # each later genome's distance to every representative, a row per species
        order = np.flatnonzero(unplaced)
        batch = tables.distances([genomes[row] for row in reps.values()], order, weight,
                                 disjoint)
        table = np.array([from_rep(genomes[row], order, fresh)
                          for row, fresh in zip(reps.values(), batch, strict=True)])
        sids = list(reps)
        pos, order_keys = 0, np.array(keys)[order]
        while pos < len(order):
            # each genome joins its closest species (the first of equals) within the
            # threshold, until one fits none and founds a species of its own
            near = np.where(table[:, pos:] < threshold, table[:, pos:], np.inf)
            best = near.argmin(axis=0)
            fits = np.isfinite(near.min(axis=0))
            stop = pos + (int(np.argmin(fits)) if not fits.all() else best.size)
            for species, key in zip(best[:stop - pos].tolist(), order_keys[pos:stop].tolist(),
                                    strict=True):
                members[sids[species]].append(key)
            if stop == len(order):
                break
            row = int(order[stop])
            sid = next(self.indexer)
            reps[sid], members[sid] = row, [keys[row]]
            column = np.full(len(order), np.inf)
            column[stop:] = from_rep(genomes[row], order[stop:])
            sids.append(sid)
            table = np.vstack([table, column])
            pos = stop + 1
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
            values = memo[~np.isnan(memo)]
            self.reporters.info(f'Mean genetic distance {values.mean():.3f}, '
                                f'standard deviation {values.std():.3f}')

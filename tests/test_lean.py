"""Pruning the nodes that feed nothing: outputs unchanged, genomes lean, stock otherwise."""

import itertools
import random
import warnings

import neat
import numpy as np
import pytest

from neatcomp.evolve import NEATParams, run_neat
from neatcomp.fitness import OperatorProblem
from neatcomp.neat_classes import (
    BatchSpeciesSet,
    FastGenome,
    LeanReproduction,
    dead_nodes,
    prune_dead_nodes,
)
from neatcomp.operators.genome import compile_genome
from neatcomp.runfolder import load_neat_config, neat_config_text
from tests.neat_trace import TraceReporter
from tests.operators.test_genome import grown_genomes, make_config, reference


def test_pruning_keeps_every_output_and_leaves_no_dead_node(tmp_path):
    config = make_config(tmp_path, 2, aggregations=("sum",))
    outputs = config.genome_config.output_keys
    rows = np.random.default_rng(0).normal(-5, 8, size=(300, 2))
    pruned_some = 0
    for g in grown_genomes(config, 60, seed=3, max_mutations=40):
        before, compiled = reference(g, config, rows), compile_genome(g, config)
        n_nodes = len(g.nodes)
        pruned_some += prune_dead_nodes(g, outputs) > 0
        assert not dead_nodes(g, outputs)
        assert len(g.nodes) <= n_nodes and set(outputs) <= set(g.nodes)
        assert all(a in g.nodes or a in config.genome_config.input_keys and b in g.nodes
                   for a, b in g.connections)
        np.testing.assert_array_equal(reference(g, config, rows), before)
        after = compile_genome(g, config)
        assert after.structure == compiled.structure
        np.testing.assert_array_equal(after.params, compiled.params)
    assert pruned_some >= 10  # the grown genomes do carry dead nodes


STOCK = {"LeanReproduction": neat.DefaultReproduction, "BatchSpeciesSet": neat.DefaultSpeciesSet,
         "FastGenome": neat.DefaultGenome}


def _trace(tmp_path, stock: bool, threshold: float, generations=60):
    """Trace of a neat-python run (``Population.run``) with neatcomp's classes or stock ones,
    and a cheap deterministic fitness: how close a network comes to min(x, y)."""
    params = NEATParams(population=60, generations=generations,
                        compatibility_threshold=threshold)
    text = neat_config_text(params, 2, seed=4)
    if stock:
        text = text.replace("prune_dead_nodes   = False\n", "")
        for ours, theirs in STOCK.items():
            text = text.replace(f"[{ours}]", f"[{theirs.__name__}]")
    path = tmp_path / f"{stock}{threshold}.ini"
    path.write_text(text)
    config = load_neat_config(path)
    assert (config.species_set_type is neat.DefaultSpeciesSet) == stock
    assert (config.reproduction_type is neat.DefaultReproduction) == stock
    assert (config.genome_type is neat.DefaultGenome) == stock
    x = np.random.default_rng(1).normal(0, 3, size=(64, 2))
    target = x.min(axis=1)

    def fitness(genomes, config):
        for _, g in genomes:
            c = compile_genome(g, config)
            g.fitness = -float(np.abs(c(x[:, 0], x[:, 1]) - target).sum())

    random.seed(0)
    pop = neat.Population(config, seed=4)
    trace = TraceReporter()
    pop.add_reporter(trace)
    pop.run(fitness, generations)
    species = [len(s) for s in trace.species_counts]
    return trace.rows, species


@pytest.mark.parametrize("threshold", [3.0, 2.8])
def test_neatcomp_classes_without_pruning_evolve_as_stock_neat_python(tmp_path, threshold):
    """Same genomes, fitness and species in every generation; the lower threshold makes
    twice as many species."""
    stock, n_stock = _trace(tmp_path, True, threshold)
    ours, n_ours = _trace(tmp_path, False, threshold)
    assert len(stock) == 60 and stock == ours and n_stock == n_ours
    assert max(n_stock) >= (4 if threshold == 3.0 else 10)


def test_the_config_names_neatcomps_classes_and_reads_older_ones(tmp_path):
    for prune in (False, True):
        text = neat_config_text(NEATParams(prune_dead_nodes=prune), 2, seed=0)
        assert f"prune_dead_nodes   = {prune}" in text
        path = tmp_path / f"{prune}.ini"
        path.write_text(text)
        config = load_neat_config(path)
        assert config.reproduction_type is LeanReproduction
        assert config.species_set_type is BatchSpeciesSet
        assert config.genome_type is FastGenome
        assert config.reproduction_config.prune_dead_nodes == prune


class _DeadCounter(TraceReporter):
    def __init__(self, outputs):
        super().__init__()
        self.outputs, self.dead = outputs, []

    def post_evaluate(self, config, population, species, best_genome):
        self.dead.append(sum(len(dead_nodes(g, self.outputs)) for g in population.values()))
        super().post_evaluate(config, population, species, best_genome)


def test_a_pruned_run_has_no_dead_node_after_its_first_generation(vi9, tmp_path):
    model, wvf = vi9
    prob = OperatorProblem(model, wvf.q, wvf.compositions("and"), wvf.bounds, "and",
                           episodes=10, seed=1)
    counter = _DeadCounter([0])
    run_neat(prob, NEATParams(population=40, generations=40, prune_dead_nodes=True), seed=2,
             config_path=tmp_path / "c.ini", reporters=[counter])
    stock = _DeadCounter([0])
    run_neat(prob, NEATParams(population=40, generations=40), seed=2,
             config_path=tmp_path / "d.ini", reporters=[stock])
    assert counter.dead[1:] == [0] * 39
    assert sum(stock.dead) > 0


def _genes_in_order(g) -> tuple:
    """Every gene attribute, time constants and innovation numbers included, in the genome's
    dict order (later mutations draw from that order)."""
    return (tuple((k, type(n), n.bias.hex(), n.response.hex(), n.activation, n.aggregation,
                   n.time_constant.hex()) for k, n in g.nodes.items()),
            tuple((k, type(c), c.innovation, c.weight.hex(), c.enabled)
                  for k, c in g.connections.items()))


@pytest.mark.parametrize("edits", [
    {},
    {"single_structural_mutation = False": "single_structural_mutation = True",
     "weight_init_type      = gaussian": "weight_init_type      = uniform",
     "enabled_rate_to_true_add = 0.0": "enabled_rate_to_true_add = 0.4\n"
                                       "time_constant_mutate_rate = 0.5\n"
                                       "time_constant_mutate_power = 0.3"},
])
def test_fast_genome_crosses_mutates_and_measures_as_the_default_genome(tmp_path, edits):
    """For grown parents with disabled genes, FastGenome's crossover then mutation makes the
    child neat-python's DefaultGenome makes from the same random state (and leaves the same
    state); its distance is DefaultGenome.distance, float for float."""
    import copy

    config = make_config(tmp_path, 2, aggregations=("sum", "product", "max"))
    if edits:
        text = (tmp_path / "cfg2.ini").read_text()
        for old, new in edits.items():
            assert old in text
            text = text.replace(old, new)
        (tmp_path / "cfg2.ini").write_text(text)
        config = load_neat_config(tmp_path / "cfg2.ini")
    gc = config.genome_config
    assert config.genome_type is FastGenome
    parents = grown_genomes(config, 40, seed=5, max_mutations=25)
    rng = random.Random(9)
    for g in parents:
        g.fitness = rng.choice([rng.random(), 0.5])  # ties too: the second parent leads
    assert sum(not c.enabled for g in parents for c in g.connections.values()) > 20
    # an initial connection's innovation number reused on another key: crossing with a
    # genome that has the connection warns and copies the fitter parent's gene
    odd = copy.deepcopy(parents[7])
    key = next(k for k, c in odd.connections.items() if c.innovation == 4)
    conn = odd.connections.pop(key)
    conn.key = (key[0], 10**6)
    odd.connections[conn.key] = conn
    odd.key, odd.fitness = 99, 2.0
    pairs = [(rng.choice(parents), rng.choice(parents)) for _ in range(150)]
    pairs += [pair for g in parents[:6] for pair in ((odd, g), (g, odd))]
    tracker, next_node = gc.innovation_tracker, max(k for g in parents for k in g.nodes) + 1
    warned = 0
    for k, (a, b) in enumerate(pairs):
        children, states = [], []
        for kind in (neat.DefaultGenome, FastGenome):
            random.seed(k)
            gc.innovation_tracker = copy.deepcopy(tracker)
            gc.node_indexer = itertools.count(next_node)
            child = kind(1000 + k)
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                child.configure_crossover(a, b, gc)
                child.mutate(gc)
            children.append(child)
            states.append((random.getstate(), gc.innovation_tracker.global_counter,
                           next(gc.node_indexer),
                           [str(w.message) for w in caught]))
        assert _genes_in_order(children[0]) == _genes_in_order(children[1]), k
        assert states[0] == states[1], k
        warned += bool(states[0][-1])
    assert warned >= 4
    parents.append(odd)
    fast = [FastGenome.distance, neat.DefaultGenome.distance]
    for a in parents:
        for b in parents[::3]:
            got, want = (f(a, b, gc) for f in fast)
            assert got.hex() == want.hex()

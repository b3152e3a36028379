"""Pruning the nodes that feed nothing: outputs unchanged, genomes lean, stock otherwise."""

import random

import neat
import numpy as np

from neatcomp.evolve import NEATParams, run_neat
from neatcomp.fitness import OperatorProblem
from neatcomp.lean import LeanReproduction, dead_nodes, prune_dead_nodes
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


def _stock_or_lean_trace(tmp_path, reproduction, generations=60):
    """Trace of a neat-python run with a cheap deterministic fitness (how close a network
    comes to min(x, y) on fixed points)."""
    params = NEATParams(population=50, generations=generations)
    path = tmp_path / f"{reproduction.__name__}.ini"
    text = neat_config_text(params, 2, seed=4)
    path.write_text(text.replace("[DefaultReproduction]", f"[{reproduction.__name__}]"))
    config = neat.Config(neat.DefaultGenome, reproduction, neat.DefaultSpeciesSet,
                         neat.DefaultStagnation, str(path))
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
    return trace.rows


def test_lean_reproduction_without_pruning_evolves_as_stock_neat_python(tmp_path):
    stock = _stock_or_lean_trace(tmp_path, neat.DefaultReproduction)
    lean = _stock_or_lean_trace(tmp_path, LeanReproduction)
    assert len(stock) == 60 and stock == lean


def test_the_config_names_the_lean_class_only_when_pruning(tmp_path):
    for prune, cls in ((False, neat.DefaultReproduction), (True, LeanReproduction)):
        text = neat_config_text(NEATParams(prune_dead_nodes=prune), 2, seed=0)
        assert (f"[{cls.__name__}]" in text) and ("prune_dead_nodes" in text) == prune
        path = tmp_path / f"{prune}.ini"
        path.write_text(text)
        config = load_neat_config(path)
        assert config.reproduction_type is cls
        assert getattr(config.reproduction_config, "prune_dead_nodes", False) == prune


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

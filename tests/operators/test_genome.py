import random
import sys

import neat
import numpy as np
import pytest

from neatcomp.evolve import NEATParams, load_neat_config, neat_config_text
from neatcomp.operators.genome import (
    SUPPORTED_AGGREGATIONS,
    GenomeCompileError,
    compile_genome,
    evaluate_many,
)

ALL_ACTS = ("sigmoid", "relu", "tanh", "sin", "softplus", "identity", "abs")


def make_config(tmp_path, n_inputs, aggregations=SUPPORTED_AGGREGATIONS, **kw):
    params = NEATParams(population=10, generations=1, activations=ALL_ACTS,
                        activation_default="random", activation_mutate_rate=0.5,
                        aggregations=tuple(aggregations), aggregation_mutate_rate=0.3,
                        node_add_prob=0.5, conn_add_prob=0.6, node_delete_prob=0.1,
                        conn_delete_prob=0.1, enabled_mutate_rate=0.2, response_mutate_rate=0.5,
                        response_mutate_power=0.5, bias_init_stdev=2.0, **kw)
    path = tmp_path / f"cfg{n_inputs}.ini"
    path.write_text(neat_config_text(params, n_inputs, seed=0))
    return load_neat_config(path)


def grown_genomes(config, n, seed, max_mutations=30):
    """Genomes grown by neat-python's own mutation operators, of increasing size."""
    from neat.innovation import InnovationTracker

    random.seed(seed)
    config.genome_config.innovation_tracker = InnovationTracker()
    out = []
    for key in range(n):
        g = config.genome_type(key)
        g.configure_new(config.genome_config)
        for _ in range(random.randint(0, max_mutations)):
            g.mutate(config.genome_config)
        out.append(g)
    return out


def reference(genome, config, rows):
    net = neat.nn.FeedForwardNetwork.create(genome, config)
    return np.array([net.activate(list(r))[0] for r in rows.tolist()])


def inputs_for(n_inputs, rng, n=200):
    ordinary = rng.normal(-5.0, 8.0, size=(n, n_inputs))
    extreme = rng.choice([-1e3, -250.0, -1.0, -0.0, 0.0, 1e-3, 1.0, 250.0, 1e3],
                         size=(n // 2, n_inputs))
    wide = rng.uniform(-1e3, 1e3, size=(n // 2, n_inputs))
    return np.concatenate([ordinary, extreme, wide])


@pytest.mark.parametrize("n_inputs,seed", [(2, 0), (3, 1)])
def test_compiled_equals_activate_bit_for_bit(tmp_path, n_inputs, seed):
    config = make_config(tmp_path, n_inputs)
    genomes = grown_genomes(config, 260, seed)
    rng = np.random.default_rng(seed)
    rows = inputs_for(n_inputs, rng)
    hidden = acts = 0
    seen_acts, seen_aggs = set(), set()
    for g in genomes:
        compiled = compile_genome(g, config)
        got = compiled(*rows.T)
        want = reference(g, config, rows)
        np.testing.assert_array_equal(got.view(np.int64), want.view(np.int64),
                                      err_msg=f"genome {g.key}")
        hidden += compiled.n_nodes > 1
        for _, act, agg, _ in compiled.structure[2]:
            seen_acts.add(act)
            seen_aggs.add(agg)
        acts += 1
    assert hidden > 100  # most grown genomes have hidden nodes
    assert seen_acts == set(ALL_ACTS)
    assert seen_aggs == set(SUPPORTED_AGGREGATIONS)


def test_disabled_connections_and_pruned_nodes(tmp_path):
    config = make_config(tmp_path, 2, aggregations=("sum",))
    grown_genomes(config, 0, 0)  # sets up the innovation tracker
    g = config.genome_type(0)
    g.configure_new(config.genome_config)
    # Add a hidden node, then disable every connection into the output except from it.
    g.mutate_add_node(config.genome_config)
    for key, cg in g.connections.items():
        if key[1] == 0 and key[0] < 0:
            cg.enabled = False
    # An orphan hidden node with no connections at all.
    orphan = config.genome_config.get_new_node_key(g.nodes)
    g.nodes[orphan] = g.create_node(config.genome_config, orphan)
    rows = inputs_for(2, np.random.default_rng(0))
    np.testing.assert_array_equal(compile_genome(g, config)(*rows.T), reference(g, config, rows))
    # Everything disabled: the output node is a bias neuron.
    for cg in g.connections.values():
        cg.enabled = False
    c = compile_genome(g, config)
    np.testing.assert_array_equal(c(*rows.T), reference(g, config, rows))
    assert c.n_links == 0


def test_batched_generation_equals_single(tmp_path):
    config = make_config(tmp_path, 2)
    genomes = grown_genomes(config, 80, 7, max_mutations=0)
    compiled = [compile_genome(g, config) for g in genomes]
    rows = inputs_for(2, np.random.default_rng(1))
    many = evaluate_many(compiled, [rows[:, 0], rows[:, 1]])
    for c, out in zip(compiled, many, strict=True):
        np.testing.assert_array_equal(out, c(rows[:, 0], rows[:, 1]))
    assert len({c.structure for c in compiled}) < len(compiled)  # real sharing happened


def test_broadcasting_shapes(tmp_path):
    config = make_config(tmp_path, 3)
    g = grown_genomes(config, 1, 3, max_mutations=10)[0]
    c = compile_genome(g, config)
    q = np.random.default_rng(0).normal(size=(4, 6, 5))
    out = c(q, q[0], 1.5)
    assert out.shape == (4, 6, 5)
    np.testing.assert_array_equal(out[2, 3], c(q[2, 3], q[0, 3], np.full(5, 1.5)))


def test_unsupported_activation(tmp_path):
    config = make_config(tmp_path, 2)
    g = grown_genomes(config, 1, 0, max_mutations=0)[0]
    g.nodes[0].activation = "cube"
    with pytest.raises(GenomeCompileError, match="cube"):
        compile_genome(g, config)


@pytest.mark.skipif(sys.version_info < (3, 12), reason="compensated sum() is Python 3.12+")
def test_compensated_sum_matches_builtin():
    from neatcomp.operators.genome import _sum

    rng = np.random.default_rng(0)
    terms = [rng.normal(scale=10.0 ** rng.integers(-8, 8), size=500) for _ in range(7)]
    want = np.array([sum(col) for col in np.stack(terms).T.tolist()])
    np.testing.assert_array_equal(_sum(terms), want)


def test_numpy_fallback_activations_are_exact_too(tmp_path, monkeypatch):
    """Where the C helper is not built, the numpy + libm-per-value path must agree."""
    from neatcomp.operators import genome as mod

    monkeypatch.setattr(mod, "ACTIVATIONS", dict(mod.NUMPY_ACTIVATIONS))
    monkeypatch.setattr(mod, "_libm", None)
    config = make_config(tmp_path, 2, aggregations=("sum", "product"))
    rows = inputs_for(2, np.random.default_rng(4), n=60)
    for g in grown_genomes(config, 40, 9, max_mutations=12):
        got = compile_genome(g, config)(*rows.T)
        np.testing.assert_array_equal(got, reference(g, config, rows))


def test_large_inputs_are_evaluated_in_pieces_exactly(tmp_path):
    from neatcomp.operators.genome import _CHUNK, evaluate_structure

    config = make_config(tmp_path, 2)
    g = grown_genomes(config, 1, 11, max_mutations=15)[0]
    c = compile_genome(g, config)
    x = np.random.default_rng(2).normal(-5, 8, size=(2, 3 * _CHUNK + 17))
    whole = evaluate_structure(c.structure, c.params, [x[0], x[1]])
    np.testing.assert_array_equal(c(x[0], x[1]), np.broadcast_to(whole, x[0].shape))
    sub = slice(_CHUNK - 50, _CHUNK + 50)  # across a piece boundary
    np.testing.assert_array_equal(c(x[0], x[1])[sub], reference(g, config, x[:, sub].T))

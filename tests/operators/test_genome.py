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


def _sum_only_genomes(tmp_path, n_inputs, n, seed, acts=ALL_ACTS):
    config = make_config(tmp_path, n_inputs, aggregations=("sum",))
    config.genome_config.activation_options = list(acts)
    return config, grown_genomes(config, n, seed, max_mutations=25)


@pytest.mark.filterwarnings("ignore::RuntimeWarning")  # inf - inf in the numpy path
@pytest.mark.parametrize("n_inputs", [2, 3])
def test_the_fused_c_network_equals_neat_python_and_the_numpy_path(tmp_path, n_inputs):
    """One C call per network (sum aggregation) gives neat-python's floats, in the three
    layouts the evaluators use; non-finite inputs included."""
    from neatcomp.operators import genome as mod

    if not hasattr(mod._libm, "network"):
        pytest.skip("the C helper is not built")
    acts = ALL_ACTS + ("clamped", "hat", "lelu")
    config, genomes = _sum_only_genomes(tmp_path, n_inputs, 40, 3 + n_inputs, acts)
    rows = np.concatenate([inputs_for(n_inputs, np.random.default_rng(n_inputs), n=80),
                           np.array([[np.inf] * n_inputs, [-np.inf] * n_inputs,
                                     [np.nan] * n_inputs])])
    compiled = [compile_genome(g, config) for g in genomes]
    fused = [c for c in compiled if mod.fused_spec(c.structure) is not None]
    assert len(fused) >= 30  # most: only genomes whose output is cut off are not
    for g, c in zip(genomes, compiled, strict=True):
        want = reference(g, config, rows)
        np.testing.assert_array_equal(c(*rows.T), want)  # one network, (N,) inputs
    # many networks on shared inputs, and each on its own rows
    groups: dict = {}
    for c in fused:
        groups.setdefault(c.structure, []).append(c)
    for structure, members in groups.items():
        cols = np.stack([c.params for c in members]).T[:, :, None]
        shared = mod.network_outputs(structure, cols, list(rows.T))
        numpy_shared = mod._numpy_outputs(structure, cols, list(rows.T))
        np.testing.assert_array_equal(shared, np.broadcast_to(numpy_shared, shared.shape))
        own = [np.stack([rows[:, i]] * len(members)) + np.arange(len(members))[:, None]
               for i in range(n_inputs)]
        got = mod.network_outputs(structure, cols, own)
        np.testing.assert_array_equal(
            got, np.broadcast_to(mod._numpy_outputs(structure, cols, own), got.shape))


def test_the_fused_c_network_compensates_as_python_312_sums(tmp_path, monkeypatch):
    """Python 3.12's compensated sum() in C equals the numpy version of it."""
    from neatcomp.operators import genome as mod

    if not hasattr(mod._libm, "network"):
        pytest.skip("the C helper is not built")
    monkeypatch.setattr(mod, "_NEUMAIER_SUM", True)
    monkeypatch.setattr(mod, "_specs", {})
    config, genomes = _sum_only_genomes(tmp_path, 2, 40, 17)
    rows = np.random.default_rng(5).normal(scale=1e6, size=(300, 2))
    for g in genomes:
        c = compile_genome(g, config)
        if mod.fused_spec(c.structure) is None:
            continue
        assert mod.fused_spec(c.structure)[3] == 1
        np.testing.assert_array_equal(
            mod.network_outputs(c.structure, c.params, list(rows.T)),
            np.broadcast_to(mod._numpy_outputs(c.structure, c.params, list(rows.T)), 300))


def test_a_malformed_spec_is_refused_by_the_c_helper():
    from neatcomp.operators import genome as mod

    if not hasattr(mod._libm, "network"):
        pytest.skip("the C helper is not built")
    out = np.empty((1, 3))
    bad = np.array([2, 1, 2, 0, 0, 1, 5], dtype=np.intc)  # a source after its node
    with pytest.raises(ValueError, match="disagree"):
        mod._libm.network(bad, np.zeros((1, 3)), np.zeros((2, 1, 3)), out, 1, 3, 1, 3)


@pytest.mark.filterwarnings("ignore::RuntimeWarning")  # inf - inf in the numpy path
@pytest.mark.parametrize("n_inputs", [2, 3])
def test_one_c_call_runs_a_different_network_on_each_row_as_network_outputs(tmp_path,
                                                                              n_inputs):
    """table_outputs (one C call, networks of many structures, each on its own row of
    inputs) gives, row for row, the floats of network_outputs; a network whose structure
    has no fused spec is marked, not run."""
    from neatcomp.operators import genome as mod

    if not hasattr(mod._libm, "networks"):
        pytest.skip("the C helper is not built")
    config, genomes = _sum_only_genomes(tmp_path, n_inputs, 40, 11 + n_inputs)
    compiled = [compile_genome(g, config) for g in genomes]
    (tmp_path / "mixed").mkdir()
    mixed = make_config(tmp_path / "mixed", n_inputs)  # every aggregation: most not fused
    compiled += [compile_genome(g, mixed)
                 for g in grown_genomes(mixed, 20, 11 + n_inputs, max_mutations=14)]
    specs = [(c.structure, c.params) for c in compiled]
    table = mod.network_table(specs)
    fusable = np.array([mod.fused_spec(c.structure) is not None for c in compiled])
    np.testing.assert_array_equal(table.spec_at >= 0, fusable)
    assert 20 <= fusable.sum() < len(compiled)
    rng = np.random.default_rng(n_inputs)
    which = rng.choice(np.flatnonzero(fusable), 200)  # repeats: a network on several rows
    inputs = rng.normal(scale=3.0, size=(n_inputs, len(which), 7))
    inputs[:, :3] = [[np.inf], [-np.inf], [np.nan]]
    got = mod.table_outputs(table, which, inputs)
    for r, p in enumerate(which.tolist()):
        want = mod.network_outputs(compiled[p].structure, compiled[p].params,
                                   list(inputs[:, r]))
        np.testing.assert_array_equal(got[r], np.broadcast_to(want, 7))


def test_the_many_network_c_call_refuses_rows_it_cannot_run():
    from neatcomp.operators import genome as mod

    if not hasattr(mod._libm, "networks"):
        pytest.skip("the C helper is not built")
    spec = np.array([2, 1, 2, 0, 5, 2, 0, 1], dtype=np.intc)  # identity(w0*x0 + w1*x1)
    params = np.array([0.0, 1.0, 2.0, 3.0])
    x, out = np.ones((2, 1, 3)), np.empty((1, 3))
    at = np.zeros(1, dtype=np.int64)
    mod._libm.networks(spec, at, params, at, x, out, 1, 3, 2)
    np.testing.assert_array_equal(out, [[5.0, 5.0, 5.0]])
    for spec_at, param_at, n_in in ([-1], [0], 2), ([0], [1], 2), ([0], [0], 3), ([3], [0], 2):
        with pytest.raises(ValueError, match="disagree"):
            mod._libm.networks(spec, np.array(spec_at, dtype=np.int64), params,
                               np.array(param_at, dtype=np.int64), x, out, 1, 3, n_in)

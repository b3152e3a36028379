"""NEAT genomes compiled to array code (spec S4), equal bit for bit to neat-python.

:func:`compile_genome` reads the network exactly as ``neat.nn.FeedForwardNetwork.create``
builds it (same node order, same link order, same pruning of nodes that cannot reach the
output) and evaluates it over numpy arrays, reproducing each Python float operation of
``FeedForwardNetwork.activate``: the clamps written with ``min``/``max`` (NaN included),
summation order (and Python 3.12's compensated ``sum``), and the C library's ``exp``,
``tanh``, ``sin`` and ``log`` (numpy's SIMD versions differ from it by an ulp).

A compiled genome splits into a hashable :attr:`CompiledGenome.structure` and a parameter
vector, so that all genomes of a generation that share a structure are evaluated together,
one row of parameters each (:func:`evaluate_many`).
"""

from __future__ import annotations

import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from neatcomp.hyper import SUPPORTED_AGGREGATIONS

try:  # the C helper built with the package; the fallback is exact but slower
    from neatcomp.operators import _libm
except ImportError:  # pragma: no cover - exercised only where no compiler was available
    _libm = None

_NEUMAIER_SUM = sys.version_info >= (3, 12)  # builtin sum() of floats is compensated there
_CHUNK = 16384  # values per piece when one genome is called on a large array

SUPPORTED_ACTIVATIONS = ("sigmoid", "tanh", "sin", "relu", "softplus", "identity", "abs",
                         "clamped", "hat", "lelu")


# --- exact element-wise libm -----------------------------------------------------------------
def _libm_apply(name: str, x: np.ndarray) -> np.ndarray:
    x = np.ascontiguousarray(x, dtype=np.float64)
    out = np.empty_like(x)
    if _libm is not None:
        getattr(_libm, name)(x, out)
        return out
    fn = getattr(math, name)
    out.reshape(-1)[:] = np.fromiter(map(fn, x.reshape(-1).tolist()), dtype=np.float64,
                                     count=x.size)
    return out


def _clamp(z: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """Python's ``max(lo, min(hi, z))``: min keeps ``hi`` unless z < hi, so NaN -> hi, which
    is what ``fmin`` does (it drops NaN); the result is then never NaN."""
    return np.fmax(np.fmin(z, hi), lo)


def _c_activation(name: str):
    """The C helper's one-pass version of activation ``name``, or None."""
    fn = getattr(_libm, f"{name}_activation", None) if _libm is not None else None
    if fn is None:
        return None

    def act(z):
        z = np.ascontiguousarray(z, dtype=np.float64)
        out = np.empty_like(z)
        fn(z, out)
        return out

    return act


def _sigmoid(z):
    z = _clamp(5.0 * z, -60.0, 60.0)
    return 1.0 / (1.0 + _libm_apply("exp", -z))


def _tanh(z):
    return _libm_apply("tanh", _clamp(2.5 * z, -60.0, 60.0))


def _sin(z):
    return _libm_apply("sin", _clamp(5.0 * z, -60.0, 60.0))


def _softplus(z):
    z = _clamp(5.0 * z, -60.0, 60.0)
    return 0.2 * _libm_apply("log", 1.0 + _libm_apply("exp", z))


def _relu(z):
    return np.where(z > 0.0, z, 0.0)


def _softplus(z):
    z = _clamp(5.0 * z, -60.0, 60.0)
    return 0.2 * _libm_apply("log", 1.0 + _libm_apply("exp", z))


def _identity(z):
    return z


def _abs(z):
    return np.abs(z)


def _clamped(z):
    return _clamp(z, -1.0, 1.0)


def _hat(z):
    v = 1.0 - np.abs(z)
    return np.where(v > 0.0, v, 0.0)  # max(0.0, v) keeps 0.0 unless v > 0


def _lelu(z):
    return np.where(z > 0.0, z, 0.005 * z)


NUMPY_ACTIVATIONS = {"sigmoid": _sigmoid, "tanh": _tanh, "sin": _sin, "relu": _relu,
                     "softplus": _softplus, "identity": _identity, "abs": _abs,
                     "clamped": _clamped, "hat": _hat, "lelu": _lelu}
# The C helper fuses scaling, clamping and the libm call into one pass where it is built;
# both forms are exact (tests compare each with neat-python).
ACTIVATIONS = dict(NUMPY_ACTIVATIONS)
for _name in ("sigmoid", "tanh", "sin", "softplus"):
    ACTIVATIONS[_name] = _c_activation(_name) or NUMPY_ACTIVATIONS[_name]


# --- aggregations, in the order Python's builtins visit the terms ------------------------------
def _sum(terms: list[np.ndarray]) -> np.ndarray | float:
    if not terms:
        return 0.0
    acc = 0.0 + terms[0]  # sum() starts from the int 0: 0 + (-0.0) is 0.0
    if not _NEUMAIER_SUM:
        for t in terms[1:]:
            acc = acc + t
        return acc
    comp = np.zeros_like(acc)
    for t in terms[1:]:
        total = acc + t
        comp = comp + np.where(np.abs(acc) >= np.abs(t), (acc - total) + t, (t - total) + acc)
        acc = total
    return np.where((comp != 0) & np.isfinite(comp), acc + comp, acc)


def _product(terms):
    acc = 1.0
    for t in terms:
        acc = acc * t
    return acc


def _max(terms):
    if not terms:
        return 0.0
    acc = terms[0]
    for t in terms[1:]:
        acc = np.where(t > acc, t, acc)
    return acc


def _min(terms):
    if not terms:
        return 0.0
    acc = terms[0]
    for t in terms[1:]:
        acc = np.where(t < acc, t, acc)
    return acc


def _maxabs(terms):
    if not terms:
        return 0.0
    acc = terms[0]
    for t in terms[1:]:
        acc = np.where(np.abs(t) > np.abs(acc), t, acc)
    return acc


def _mean(terms):
    if not terms:
        return 0.0
    return _sum(terms) / len(terms)


def _median(terms):
    if not terms:
        return 0.0
    if len(terms) <= 2:
        return _mean(terms)
    stacked = np.sort(np.stack(np.broadcast_arrays(*terms)), axis=0)
    n = len(terms)
    if n % 2 == 1:
        return stacked[n // 2]
    return (stacked[n // 2 - 1] + stacked[n // 2]) / 2.0


AGGREGATIONS = {"sum": _sum, "product": _product, "max": _max, "min": _min, "maxabs": _maxabs,
                "median": _median, "mean": _mean}


# --- compilation ---------------------------------------------------------------------------------
class GenomeCompileError(ValueError):
    """A genome uses an activation or aggregation the compiler does not reproduce."""


@dataclass(frozen=True)
class CompiledGenome:
    """A feed-forward NEAT network as array code.

    Attributes:
        structure: hashable description without parameters: (input keys, output node,
            nodes), each node (position, activation, aggregation, sources of its links);
            hidden and output nodes are named by their position in evaluation order,
            inputs by their (negative) neat-python keys.
        params: (K,) float64: for each node in order its bias, response, link weights.
    """

    structure: tuple
    params: np.ndarray

    @property
    def n_inputs(self) -> int:
        return len(self.structure[0])

    @property
    def n_nodes(self) -> int:
        return len(self.structure[2])

    @property
    def n_links(self) -> int:
        return sum(len(node[3]) for node in self.structure[2])

    def __call__(self, *inputs) -> np.ndarray:
        """Network output for inputs broadcast together; returns their common shape."""
        if len(inputs) != self.n_inputs:
            raise ValueError(f"expected {self.n_inputs} inputs, got {len(inputs)}")
        arrays = np.broadcast_arrays(*[np.asarray(x, dtype=np.float64) for x in inputs])
        shape = arrays[0].shape
        flat = [a.reshape(-1) for a in arrays]
        n = flat[0].size
        if n <= _CHUNK:
            out = evaluate_structure(self.structure, self.params, flat)
            return np.broadcast_to(out, (n,)).reshape(shape)
        # Large inputs in cache-sized pieces: the temporaries stay in cache.
        out = np.empty(n)
        for i in range(0, n, _CHUNK):
            piece = [a[i:i + _CHUNK] for a in flat]
            out[i:i + _CHUNK] = evaluate_structure(self.structure, self.params, piece)
        return out.reshape(shape)


def compile_genome(genome, config) -> CompiledGenome:
    """Compile a ``neat.DefaultGenome`` to a :class:`CompiledGenome`.

    The network is the one ``neat.nn.FeedForwardNetwork.create(genome, config)`` builds:
    the same expressed (enabled) connections, the same nodes (those neat-python's
    ``required_for_output`` keeps), and each node's links in the genome's connection order,
    which fixes the order of summation. Nodes are listed in a topological order; within
    that, any order gives the same values. The order and links follow from the enabled
    connections' keys alone, so they are worked out once per distinct list of them (most
    genomes of a generation share theirs with others).
    """
    gc = config.genome_config
    inputs = tuple(gc.input_keys)
    outputs = tuple(gc.output_keys)
    if len(outputs) != 1:
        raise GenomeCompileError("operators have exactly one output")
    keys, weights = [], []
    for key, cg in genome.connections.items():
        if cg.enabled:
            keys.append(key)
            weights.append(cg.weight)
    topology_key = (inputs, outputs, tuple(keys))
    topology = _topologies.get(topology_key)
    if topology is None:
        topology = _topology(inputs, outputs, topology_key[2])
        if len(_topologies) >= 65536:
            _topologies.clear()
        _topologies[topology_key] = topology
    order, links, sources, output_name = topology
    nodes = []
    params: list[float] = []
    for pos, (key, at, names) in enumerate(zip(order, links, sources, strict=True)):
        ng = genome.nodes[key]
        activation, aggregation = ng.activation, ng.aggregation
        if activation not in ACTIVATIONS:
            raise GenomeCompileError(f"activation {activation!r} of node {key} is not "
                                     f"supported; supported: {list(SUPPORTED_ACTIVATIONS)}")
        if aggregation not in AGGREGATIONS:
            raise GenomeCompileError(f"aggregation {aggregation!r} of node {key} is not "
                                     f"supported; supported: {list(SUPPORTED_AGGREGATIONS)}")
        nodes.append((pos, activation, aggregation, names))
        params.append(ng.bias)
        params.append(ng.response)
        params.extend([weights[j] for j in at])
    structure = (tuple(int(k) for k in inputs), output_name, tuple(nodes))
    # float64 of each value, as float() gives it
    return CompiledGenome(structure, np.array(params, dtype=np.float64))


_topologies: dict[tuple, tuple] = {}


def _topology(inputs: tuple, outputs: tuple, enabled: tuple) -> tuple:
    """What :func:`compile_genome` needs of a network's enabled connection keys (in the
    genome's order): the required nodes in topological order (Kahn, ties by node key), for
    each the positions in ``enabled`` of its links and its sources' canonical names, and
    the output's name. A node is named by its position in the order, an input by its key,
    so genomes that differ only in hidden-node ids share a structure (and are evaluated in
    one batch)."""
    from neat.graphs import required_for_output

    required = required_for_output(list(inputs), list(outputs), list(enabled))
    usable = required | set(inputs)
    incoming: dict[int, list[int]] = {n: [] for n in required}
    for j, (i, o) in enumerate(enabled):
        if o in required and i in usable:
            incoming[o].append(j)
    pending = {n: sum(1 for j in incoming[n] if enabled[j][0] in required) for n in required}
    succ: dict[int, list[int]] = {n: [] for n in required}
    for n in required:
        for j in incoming[n]:
            if enabled[j][0] in required:
                succ[enabled[j][0]].append(n)
    ready = sorted(n for n, k in pending.items() if k == 0)
    order = []
    while ready:
        n = ready.pop(0)
        order.append(n)
        for m in succ[n]:
            pending[m] -= 1
            if pending[m] == 0:
                ready.append(m)
        ready.sort()
    name = {k: pos for pos, k in enumerate(order)}
    name.update({k: k for k in inputs})
    links = tuple(tuple(incoming[key]) for key in order)
    sources = tuple(tuple(name[enabled[j][0]] for j in at) for at in links)
    return tuple(order), links, sources, name[outputs[0]]


# --- whole networks in one C call --------------------------------------------------------------
_FUSED_CODES = {name: code for code, name in enumerate(
    ("sigmoid", "tanh", "sin", "relu", "softplus", "identity", "abs", "clamped", "hat", "lelu"))}
_specs: dict[tuple, np.ndarray | None] = {}


def output_evaluated(structure: tuple) -> bool:
    """Whether the output node is one of the network's nodes: else no input reaches it and
    it keeps neat-python's initial 0.0."""
    _, output_key, nodes = structure
    return any(key == output_key for key, *_ in nodes)


def fused_spec(structure: tuple) -> np.ndarray | None:
    """The C helper's description of ``structure`` (see ``network`` in _libm.c), or None
    where it cannot evaluate it: an aggregation other than ``sum``, or an output node that
    is never evaluated."""
    if structure in _specs:
        return _specs[structure]
    spec = None
    input_keys, output_key, nodes = structure
    if (all(agg == "sum" and act in _FUSED_CODES for _, act, agg, _ in nodes)
            and output_evaluated(structure)):
        n_in = len(input_keys)
        slot = {k: i for i, k in enumerate(input_keys)}
        slot.update({key: n_in + pos for pos, (key, *_) in enumerate(nodes)})
        words = [n_in, len(nodes), slot[output_key], int(_NEUMAIER_SUM)]
        for _, act, _, sources in nodes:
            words += [_FUSED_CODES[act], len(sources), *(slot[src] for src in sources)]
        spec = np.array(words, dtype=np.intc)
    if len(_specs) >= 65536:
        _specs.clear()
    _specs[structure] = spec
    return spec


def _fused_outputs(spec: np.ndarray, params: np.ndarray, inputs: Sequence[np.ndarray]):
    """Outputs by the C helper for the three layouts the evaluators use: one network on
    (N,) inputs (params (K,)), R networks on shared (N,) inputs (params (K, R, 1)), and R
    networks on their own rows of (R, M) inputs (params (K, R, 1)); None for others."""
    params = np.asarray(params, dtype=np.float64)
    shapes = {np.shape(x) for x in inputs}
    if len(shapes) != 1:
        return None
    (shape,) = shapes
    K = params.shape[0]
    if params.ndim == 1 and len(shape) == 1:
        R, Rin, M = 1, 1, shape[0]
    elif params.ndim == 3 and params.shape[2] == 1 and len(shape) == 1:
        R, Rin, M = params.shape[1], 1, shape[0]
    elif params.ndim == 3 and params.shape[2] == 1 and len(shape) == 2 \
            and shape[0] == params.shape[1]:
        R, Rin, M = params.shape[1], shape[0], shape[1]
    else:
        return None
    rows = np.ascontiguousarray(params.reshape(K, R).T)
    x = np.ascontiguousarray(np.stack([np.asarray(v, dtype=np.float64) for v in inputs]))
    out = np.empty((R, M))
    _libm.network(spec, rows, x, out, R, K, Rin, M)
    return out[0] if params.ndim == 1 else out


@dataclass(frozen=True)
class NetworkTable:
    """Networks of any structures laid out for one C call that runs a different network on
    each row of its inputs (``networks`` in _libm.c): the fused specs of their structures
    end to end, and every network's parameters end to end.

    Attributes:
        specs: int32, the distinct structures' specs.
        spec_at: (P,) int64, where network p's spec starts in ``specs``; -1 where its
            structure has no fused spec (see :func:`fused_spec`).
        params: float64, every network's parameters.
        param_at: (P,) int64, where network p's parameters start in ``params``.
    """

    specs: np.ndarray
    spec_at: np.ndarray
    params: np.ndarray
    param_at: np.ndarray


def network_table(specs: Sequence[tuple[tuple, np.ndarray]]) -> NetworkTable | None:
    """The :class:`NetworkTable` of (structure, params) pairs; None without the C helper."""
    if not hasattr(_libm, "networks"):
        return None
    words: list[np.ndarray] = []
    offset: dict[tuple, int] = {}
    spec_at = np.full(len(specs), -1, dtype=np.int64)
    size = 0
    for p, (structure, _) in enumerate(specs):
        if structure not in offset:
            spec = fused_spec(structure)
            offset[structure] = -1 if spec is None else size
            if spec is not None:
                words.append(spec)
                size += len(spec)
        spec_at[p] = offset[structure]
    param_at = np.zeros(len(specs), dtype=np.int64)
    param_at[1:] = np.cumsum([len(params) for _, params in specs])[:-1]
    return NetworkTable(np.concatenate(words or [np.zeros(0)]).astype(np.intc), spec_at,
                        np.concatenate([np.asarray(pr, dtype=np.float64) for _, pr in specs]
                                       or [np.zeros(0)]), param_at)


def table_outputs(table: NetworkTable, which: np.ndarray, inputs: np.ndarray) -> np.ndarray:
    """Outputs (n, M) of networks ``which`` (n,), all with a fused spec, each on its own row
    of ``inputs`` (n_in, n, M): the values :func:`network_outputs` gives for each network
    on its row, float for float."""
    x = np.ascontiguousarray(inputs, dtype=np.float64)
    n_in, n, M = x.shape
    out = np.empty((n, M))
    _libm.networks(table.specs, np.ascontiguousarray(table.spec_at[which]), table.params,
                   np.ascontiguousarray(table.param_at[which]), x, out, n, M, n_in)
    return out


def network_outputs(structure: tuple, params: np.ndarray, inputs: Sequence[np.ndarray]):
    """The output node's values of networks sharing ``structure`` (see
    :func:`evaluate_structure` for the shapes), unbroadcast: of the shape its operations
    gave, or None where the output node is never evaluated. Sum-aggregated networks go
    through the C helper in one call where it is built (same floats, same order)."""
    spec = fused_spec(structure) if hasattr(_libm, "network") else None
    if spec is not None and len(inputs):
        out = _fused_outputs(spec, params, inputs)
        if out is not None:
            return out
    return _numpy_outputs(structure, params, inputs)


def _numpy_outputs(structure: tuple, params: np.ndarray, inputs: Sequence[np.ndarray]):
    """:func:`network_outputs` node by node in numpy."""
    input_keys, output_key, nodes = structure
    values: dict[int, np.ndarray] = {k: x for k, x in zip(input_keys, inputs, strict=True)}
    col = 0
    for key, act, agg, sources in nodes:
        bias, response = params[col], params[col + 1]
        terms = [values[src] * params[col + 2 + k] for k, src in enumerate(sources)]
        col += 2 + len(sources)
        s = AGGREGATIONS[agg](terms)
        values[key] = ACTIVATIONS[act](bias + response * s)
    return values.get(output_key)


def evaluate_structure(structure: tuple, params: np.ndarray,
                       inputs: Sequence[np.ndarray]) -> np.ndarray:
    """Outputs of networks sharing ``structure``.

    Args:
        params: (K, ...) parameters; ``params[j]`` broadcasts against the inputs, e.g.
            (K,) for one genome, (K, P, 1) for P genomes on shared (N,) inputs.
        inputs: one array per network input, all of one shape.
    Returns:
        outputs, of the broadcast shape of inputs and parameters.
    """
    out = network_outputs(structure, params, inputs)
    shape = np.broadcast_shapes(*(np.shape(x) for x in inputs), np.shape(params[0])) \
        if len(params) else np.broadcast_shapes(*(np.shape(x) for x in inputs))
    if out is None:  # output never evaluated: activate() reports its initial 0.0
        return np.zeros(shape)
    return np.broadcast_to(out, np.broadcast_shapes(np.shape(out), shape))


def evaluate_many(compiled: Sequence[CompiledGenome], inputs: Sequence[np.ndarray]) -> np.ndarray:
    """Outputs (len(compiled), N) of many genomes on (N,) inputs, one batched pass per
    shared structure."""
    N = len(inputs[0])
    out = np.empty((len(compiled), N))
    groups: dict[tuple, list[int]] = {}
    for i, c in enumerate(compiled):
        groups.setdefault(c.structure, []).append(i)
    for structure, idx in groups.items():
        params = np.stack([compiled[i].params for i in idx]).T[:, :, None]
        out[idx] = evaluate_structure(structure, params, inputs)
    return out

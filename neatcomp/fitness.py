"""Operator fitness for NEAT and the approximations (thesis Algorithm 2, spec S5).

A :class:`OperatorProblem` is one composition type on one WVF set. Fitness of an operator is
its total return (or number of successes) over ``episodes`` evaluation episodes, each a
uniform composition of the type and a uniform start state, acting greedily on the composed
WVF. Sampling modes:

* ``independent`` - each genome draws its own episodes (the thesis);
* ``shared`` - all genomes of a generation share one draw;
* ``exact`` - the expectation over every (composition, start) pair, scaled to ``episodes``
  (policy evaluation, exact under slip too).

Training draws are a counter-based hash of (seed, stream 0, generation, genome key, draw
index) (:func:`counter_uniforms`; shared draws use one reserved key), so a genome's fitness
does not depend on which worker or batch computes it: a run gives the same result for any
number of workers. Validation and test episodes come from numpy generators seeded with
streams 1 and 2 of the same seed (:mod:`neatcomp.evaluate`).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from neatcomp.evaluate import (
    Episodes,
    operator_inputs,
    rollout,
    rollout_networks,
    rollout_on_demand,
)
from neatcomp.hyper import FITNESS_KINDS, SAMPLING_MODES
from neatcomp.mdp import TabularModel, evaluate_policy, greedy_actions
from neatcomp.operators.genome import (
    CompiledGenome,
    evaluate_structure,
    fused_spec,
    network_outputs,
    network_table,
    output_evaluated,
    table_outputs,
)
from neatcomp.tasks import Compositions, check_composition

TRAINING_STREAM = 0
_SHARED_KEY = 1 << 63  # the "genome key" of draws shared by a whole generation

_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)


def _splitmix64(x: np.ndarray) -> np.ndarray:
    """SplitMix64 finaliser (Steele, Lea & Flood 2014) on uint64 arrays, wrapping mod 2^64."""
    z = x + _GOLDEN
    z = (z ^ (z >> np.uint64(30))) * _M1
    z = (z ^ (z >> np.uint64(27))) * _M2
    return z ^ (z >> np.uint64(31))


def counter_uniforms(prefix: tuple[int, ...], keys: np.ndarray, width: int) -> np.ndarray:
    """(len(keys), width) uniforms in [0, 1), a pure function of (prefix, key, column).

    A counter-based generator: each value hashes its coordinates, so one genome's draws
    never depend on which other genomes are drawn with it (workers, batches).
    """
    with np.errstate(over="ignore"):
        h = np.zeros(1, dtype=np.uint64)
        for part in prefix:
            h = _splitmix64(h ^ np.uint64(int(part) & 0xFFFFFFFFFFFFFFFF))
        h = _splitmix64(h ^ keys.astype(np.uint64))  # (K,)
        cols = np.arange(width, dtype=np.uint64)
        v = _splitmix64(_splitmix64(h[:, None] ^ cols[None, :]))
    return (v >> np.uint64(11)).astype(np.float64) * (1.0 / (1 << 53))

# Genomes are evaluated in chunks of at most this many operator values at once (memory).
_CHUNK_VALUES = 1 << 22
# Up to this many values per genome, every composition is evaluated (and cached per genome).
_FULL_TABLE_VALUES = 1 << 16
# Up to this many (composition, state, goal, action) values, inputs are deduplicated once.
_DEDUPE_VALUES = 1 << 20
EVALUATIONS = ("auto", "table", "on_demand")
#: exact sampling's remembered policy-row values (OperatorProblem._exact_values): at most this
#: many rows (~1 KB each in 13x13), all forgotten when full
_VALUE_CACHE_ROWS = 1 << 17
_RETRY_EVERY = 100  # "auto": calls between two timed trials of both evaluation paths


@dataclass
class OperatorProblem:
    """What an operator is learned for: one composition type on one WVF set and model.

    Attributes:
        model: exact model of the environment.
        q: (T, S, G, A) WVF set.
        comps: compositions of ``kind`` with operands as rows of ``q``.
        bounds: (Qmin row, Qmax row).
        kind: "and", "or" or "not".
        fitness: "return" or "success".
        sampling: one of :data:`SAMPLING_MODES`.
        episodes: evaluation episodes per fitness evaluation.
        seed: the run's seed (draws of episodes and slip noise).
        evaluation: how sampled episodes get their greedy actions: "table" computes each
            genome's policy over every state of the compositions it draws, "on_demand" only
            at the states its episodes reach, stepping all of a generation's episodes in
            lockstep. Results are identical; "auto" takes "on_demand" where the inputs are
            not deduplicated up front (13x13: the table costs ~20x more), and elsewhere (9x9,
            Boxman, where the two are close and either may win) times both on a pair of
            calls every :data:`_RETRY_EVERY` calls and uses the faster in between.
    """

    model: TabularModel
    q: np.ndarray
    comps: Compositions
    bounds: tuple[int, int]
    kind: str
    fitness: str = "return"
    sampling: str = "independent"
    episodes: int = 25
    seed: int = 0
    evaluation: str = "auto"

    def __post_init__(self):
        check_composition(self.kind)
        if self.fitness not in FITNESS_KINDS:
            raise ValueError(f"fitness: unknown {self.fitness!r}; allowed: {list(FITNESS_KINDS)}")
        if self.sampling not in SAMPLING_MODES:
            raise ValueError(f"sampling: unknown {self.sampling!r}; allowed: "
                             f"{list(SAMPLING_MODES)}")
        if self.evaluation not in EVALUATIONS:
            raise ValueError(f"evaluation: unknown {self.evaluation!r}; allowed: "
                             f"{list(EVALUATIONS)}")
        if int(self.episodes) < 1:
            raise ValueError(f"episodes: must be >= 1, got {self.episodes!r}")
        # Small problems (9x9, Boxman) keep the operator inputs of every composition over all
        # states, and evaluate identical input tuples once: ``_unique`` holds the distinct
        # tuples, ``_inverse`` (C, S*G*A) indexes them (optimal WVFs have only a few dozen
        # distinct pairs). Large ones (13x13: up to 2145 compositions) gather per call.
        self._sga = self.q.shape[1:]
        self._unique = self._inverse = None
        n_values = len(self.comps) * int(np.prod(self._sga))
        if n_values <= _DEDUPE_VALUES:
            every = np.arange(len(self.comps))
            inputs = operator_inputs(self.q, self.comps, every, self.bounds)
            table = np.stack([x.reshape(-1) for x in inputs], axis=1)
            uniq, inverse = np.unique(table, axis=0, return_inverse=True)
            self._unique = [np.ascontiguousarray(uniq[:, k]) for k in range(uniq.shape[1])]
            self._inverse = inverse.reshape(len(every), -1)
        self._policy_cache: dict[tuple, np.ndarray] = {}
        self._value_cache: dict[bytes, np.ndarray] = {}  # exact sampling's, by policy row
        self._calls, self._seconds, self._faster = 0, {}, "table"  # for evaluation "auto"
        self.last_steps = 0  # environment steps of the last fitness call's sampled episodes

    @property
    def n_inputs(self) -> int:
        return 3 if self.kind == "not" else 2

    def draw(self, generation: int, key: int | None) -> tuple[Episodes, np.ndarray | None]:
        """Episodes and slip uniforms (E, max_steps) for one genome (key None: shared)."""
        return self.draw_many(generation, [key])[0]

    def draw_many(self, generation: int, keys) -> list[tuple[Episodes, np.ndarray | None]]:
        """:meth:`draw` for many genomes at once (one vectorised hash for all of them)."""
        E, H = int(self.episodes), self.model.max_steps
        stochastic = not self.model.deterministic
        width = 2 * E + (E * H if stochastic else 0)
        k = np.array([_SHARED_KEY if key is None else int(key) for key in keys], dtype=np.uint64)
        u = counter_uniforms((int(self.seed), TRAINING_STREAM, int(generation)), k, width)
        starts = self.model.start_states
        comp = (u[:, :E] * len(self.comps)).astype(np.int64)
        start = starts[(u[:, E:2 * E] * len(starts)).astype(np.int64)]
        out = []
        for i in range(len(k)):
            uni = u[i, 2 * E:].reshape(E, H) if stochastic else None
            out.append((Episodes(comp[i], start[i]), uni))
        return out

    def policies(self, structure: tuple, params: np.ndarray, which: np.ndarray) -> np.ndarray:
        """Greedy policies (P, C', S) of P genomes sharing ``structure`` on compositions
        ``which``."""
        cols = params.T[:, :, None]  # (K, P, 1): one column of parameters per genome
        if self._unique is None:
            inputs = [a.reshape(-1) for a in operator_inputs(self.q, self.comps, which,
                                                             self.bounds)]
            out = evaluate_structure(structure, cols, inputs)
            out = np.broadcast_to(out, (len(params), out.shape[-1]))
        elif len(which) == len(self.comps):
            out = evaluate_structure(structure, cols, self._unique)  # (P, U)
            out = np.broadcast_to(out, (len(params), out.shape[-1]))[:, self._inverse]
        else:
            rows, local = np.unique(self._inverse[which], return_inverse=True)
            out = evaluate_structure(structure, cols, [u[rows] for u in self._unique])
            out = np.broadcast_to(out, (len(params), out.shape[-1]))
            out = out[:, local.reshape(len(which), -1)]
        out = out.reshape((len(params), len(which)) + self._sga)
        return greedy_actions(out)

    def _remember(self, key, policy) -> None:
        """Keep a genome's all-composition policy: an unchanged genome (an elite) has the
        same policy in every generation."""
        if len(self._policy_cache) >= 4096:
            self._policy_cache.clear()
        self._policy_cache[key] = policy

    def fitness_of(self, compiled: Sequence[CompiledGenome], keys: Sequence[int],
                   generation: int) -> np.ndarray:
        """Fitness of each genome, (P,): total return or successes over the episodes."""
        return self.fitness_of_operators(
            [(c.structure, c.params) for c in compiled], keys, generation)

    def fitness_of_operators(self, specs, keys, generation: int) -> np.ndarray:
        """Like :meth:`fitness_of` for (structure, params) pairs."""
        self.last_steps = 0  # exact sampling draws no episodes
        if self.sampling == "exact":
            return self._fitness_table(specs, None)
        if self.sampling == "shared":
            draws = [self.draw(generation, None)] * len(specs)
        else:
            draws = self.draw_many(generation, keys)
        path, trial = self._path()
        start = time.perf_counter()
        fitness = (self._fitness_on_demand if path == "on_demand" else self._fitness_table)(
            specs, draws)
        if trial:
            self._seconds[path] = time.perf_counter() - start
            self._faster = min(self._seconds, key=self._seconds.get)
        return fitness

    def _path(self) -> tuple[str, bool]:
        """The evaluation path of this call of sampled fitness, and whether it is timed."""
        if self.evaluation != "auto":
            return self.evaluation, False
        if self._unique is None:
            return "on_demand", False
        phase = self._calls % _RETRY_EVERY
        self._calls += 1
        if phase < 2:  # a trial pair: the table, then on demand
            return ("table", "on_demand")[phase], True
        return self._faster, False

    def _fitness_table(self, specs, draws) -> np.ndarray:
        """Fitness with each genome's policy over every state of the compositions it needs
        (all of them for exact sampling)."""
        P = len(specs)
        E = int(self.episodes)
        C = len(self.comps)
        # Which compositions each genome needs.
        full = C * int(np.prod(self._sga)) <= _FULL_TABLE_VALUES
        if draws is None or full:
            # Small problems: every genome's policy over all compositions, cached by genome.
            needed = [np.arange(C)] * P
        else:
            needed = [np.unique(d[0].composition) for d in draws]
        rows: list[np.ndarray] = [None] * P  # policy rows of each genome, (C_i, S)
        groups: dict[tuple, list[int]] = {}
        for i, (structure, params) in enumerate(specs):
            if full:
                hit = self._policy_cache.get((structure, params.tobytes()))
                if hit is not None:
                    rows[i] = hit
                    continue
            groups.setdefault(structure, []).append(i)
        per_value = int(np.prod(self._sga))
        for structure, idx in groups.items():
            start = 0
            while start < len(idx):
                # Grow the chunk while the union of needed compositions fits the budget.
                stop = start + 1
                union = needed[idx[start]]
                while stop < len(idx):
                    cand = union if full else np.union1d(union, needed[idx[stop]])
                    if (stop - start + 1) * len(cand) * per_value > _CHUNK_VALUES:
                        break
                    union = cand
                    stop += 1
                chunk = idx[start:stop]
                params = np.stack([specs[i][1] for i in chunk])
                pol = self.policies(structure, params, union)  # (len(chunk), |union|, S)
                for j, i in enumerate(chunk):
                    rows[i] = pol[j, np.searchsorted(union, needed[i])]
                    if full:
                        self._remember((structure, specs[i][1].tobytes()), rows[i])
                start = stop
        if draws is None:
            vals = self._exact_values(np.tile(np.arange(C), P), np.concatenate(rows))
            return E * vals.reshape(P, -1).mean(axis=1)
        # One lockstep rollout of every genome's episodes.
        offsets = np.cumsum([0] + [len(r) for r in rows[:-1]])
        policy = np.concatenate(rows)
        target = self.comps.target[np.concatenate(needed)]
        comp_rows = np.concatenate([
            off + np.searchsorted(needed[i], draws[i][0].composition)
            for i, off in enumerate(offsets)])
        starts = np.concatenate([d[0].start for d in draws])
        uniforms = None if draws[0][1] is None else np.concatenate([d[1] for d in draws])
        res = rollout(self.model, policy, target, Episodes(comp_rows, starts),
                      uniforms=uniforms)
        return self._fitness_from(res, P, E)

    def _exact_values(self, comp: np.ndarray, policy: np.ndarray) -> np.ndarray:
        """The exact return (or success probability) from every start state of each
        (composition ``comp[i]``, greedy policy ``policy[i]``) row, (rows, starts).

        Genomes whose policies agree on a composition (most of a population, once it has
        found min's policy) give the same row, in one generation and across generations,
        so each distinct row is evaluated once and remembered: a row's value is its own
        computation, the same floats whatever rows come with it (tests/test_mdp.py). A
        9x9 AND run at 150 x 300 evaluates a quarter of its rows (2026-12-25)."""
        narrow = np.int16 if len(self.comps) < 1 << 15 else np.int64  # actions < 2**15
        key = np.column_stack([comp, policy]).astype(narrow)
        unique, inverse = np.unique(key, axis=0, return_inverse=True)
        cache = self._value_cache
        rows = [r.tobytes() for r in unique]
        values = [cache.get(r) for r in rows]
        new = [i for i, v in enumerate(values) if v is None]
        if new:
            fresh = unique[new].astype(np.int64)
            v, p = evaluate_policy(self.model, fresh[:, 1:], self.comps.target[fresh[:, 0]])
            vals = (v if self.fitness == "return" else p)[:, self.model.start_states]
            if len(cache) + len(new) > _VALUE_CACHE_ROWS:
                cache.clear()
            for i, row in zip(new, vals, strict=True):
                values[i] = cache[rows[i]] = row
        return np.stack(values)[inverse.reshape(-1)]

    def _fitness_on_demand(self, specs, draws) -> np.ndarray:
        """Fitness from one rollout of every genome's episodes, each genome's network
        evaluated only at the (composition, state) pairs its episodes reach: in one C call
        where every network can run there, else in numpy's lockstep (the same floats)."""
        P, E, C = len(specs), int(self.episodes), len(self.comps)
        G, A = self._sga[1:]
        comp = np.concatenate([d[0].composition for d in draws])
        genome = np.repeat(np.arange(P), E)
        # one policy row per (genome, composition) drawn
        pairs, row = np.unique(genome * C + comp, return_inverse=True)
        row_genome, row_comp = pairs // C, pairs % C
        structures: dict[tuple, list[int]] = {}
        for i, (structure, _) in enumerate(specs):
            structures.setdefault(structure, []).append(i)
        ops = self.comps.operands
        lo, hi = self.bounds
        starts = np.concatenate([d[0].start for d in draws])
        uniforms = None if draws[0][1] is None else np.concatenate([d[1] for d in draws])
        episodes = Episodes(row, starts)

        table = network_table(specs)  # every genome's network for one C call
        if table is not None and all(fused_spec(s) is not None or not output_evaluated(s)
                                     for s in structures):
            # Every network runs in C (or is constant): the whole rollout in one call.
            if self.kind == "not":
                inputs = np.column_stack([ops[row_comp, 0], np.full(len(pairs), lo),
                                          np.full(len(pairs), hi)])
            else:
                inputs = ops[row_comp, :2]
            res = rollout_networks(self.model, self.q, table, row_genome, inputs,
                                   self.comps.target[row_comp], episodes, uniforms)
            if res is not None:
                return self._fitness_from(res, P, E)
        group = np.empty(P, dtype=np.int64)  # each genome's structure group ...
        member = np.empty(P, dtype=np.int64)  # ... and its row in the group's parameters
        groups = []
        for g, (structure, idx) in enumerate(structures.items()):
            group[idx], member[idx] = g, np.arange(len(idx))
            groups.append((structure, np.stack([specs[i][1] for i in idx])))
        fused = np.zeros(P, dtype=bool) if table is None else table.spec_at >= 0

        def by_structure(genomes, inputs):
            """Outputs (n, G*A) of genomes without a fused spec, one network pass per
            structure on its slice of the inputs (n_in, n, G*A)."""
            order = np.argsort(group[genomes], kind="stable")
            which = group[genomes[order]]
            at = member[genomes[order]]
            cuts = np.concatenate([[0], np.flatnonzero(np.diff(which)) + 1, [len(order)]])
            values = np.empty((len(genomes), G * A))
            for i, j in zip(cuts[:-1].tolist(), cuts[1:].tolist(), strict=True):
                structure, params = groups[which[i]]
                cols = params[at[i:j]].T[:, :, None]  # (K, pairs, 1)
                v = network_outputs(structure, cols, list(inputs[:, order[i:j]]))
                values[order[i:j]] = 0.0 if v is None else v  # None: the output is never set
            return values

        def actions(rows, states):
            """Greedy actions at (policy row, state) pairs: the inputs gathered once, every
            network with a fused spec in one C call, the others one pass per structure."""
            genomes = row_genome[rows]
            c = row_comp[rows]
            if self.kind == "not":
                inputs = [self.q[ops[c, 0], states], self.q[lo, states], self.q[hi, states]]
            else:
                inputs = [self.q[ops[c, 0], states], self.q[ops[c, 1], states]]
            inputs = np.stack([v.reshape(len(rows), G * A) for v in inputs])
            on = fused[genomes]
            if on.all():
                values = table_outputs(table, genomes, inputs)
            else:
                values = np.empty((len(rows), G * A))
                f, rest = np.flatnonzero(on), np.flatnonzero(~on)
                if len(f):
                    values[f] = table_outputs(table, genomes[f], inputs[:, f])
                values[rest] = by_structure(genomes[rest], inputs[:, rest])
            return greedy_actions(values.reshape(len(rows), G, A))

        res = rollout_on_demand(self.model, actions, len(pairs), self.comps.target[row_comp],
                                episodes, uniforms=uniforms)
        return self._fitness_from(res, P, E)

    def _fitness_from(self, res, P: int, E: int) -> np.ndarray:
        """Each of P genomes' fitness from the results of its E episodes (in genome order)."""
        self.last_steps = int(res.lengths.sum())
        vals = res.returns if self.fitness == "return" else res.success.astype(float)
        return vals.reshape(P, E).sum(axis=1)

    def fitness_of_callable(self, operator, generation: int = 0, key: int | None = None) -> float:
        """Fitness of a plain array operator (fixed, approximations) under the same rules."""
        from neatcomp.evaluate import compose

        E = int(self.episodes)
        if self.sampling == "exact":
            which = np.arange(len(self.comps))
            policy = greedy_actions(compose(self.q, self.comps, operator, which, self.bounds))
            v, p = evaluate_policy(self.model, policy, self.comps.target)
            vals = (v if self.fitness == "return" else p)[:, self.model.start_states]
            return float(E * vals.mean())
        eps, uniforms = self.draw(generation, None if self.sampling == "shared" else key)
        used, inverse = np.unique(eps.composition, return_inverse=True)
        policy = greedy_actions(compose(self.q, self.comps, operator, used, self.bounds))
        res = rollout(self.model, policy, self.comps.target[used],
                      Episodes(inverse.reshape(-1), eps.start), uniforms=uniforms)
        vals = res.returns if self.fitness == "return" else res.success.astype(float)
        return float(vals.sum())

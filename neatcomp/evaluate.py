"""Composing world value functions with an operator and rolling out the greedy policy.

One evaluator serves NEAT fitness, the testing phase, Four Rooms and Boxman: it knows an
environment only through its :class:`~neatcomp.mdp.TabularModel` and a WVF set only through
its arrays. An *operator* is any callable on numpy arrays, applied pointwise: ``op(q1, q2)``
for AND / OR, ``op(q, qmin, qmax)`` for NOT.

Greedy action: ``argmax_a max_g Q_composed(s, g, a)``, ties broken towards the lowest action
index (up, right, down, left, stay/collect), as in :func:`neatcomp.mdp.greedy_actions`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from neatcomp.mdp import TabularModel, evaluate_policy, greedy_actions, optimal_returns
from neatcomp.tasks import Compositions

Operator = Callable[..., np.ndarray]


@dataclass(frozen=True)
class Episodes:
    """A batch of evaluation episodes: composition index and start state, each (E,)."""

    composition: np.ndarray
    start: np.ndarray

    def __len__(self) -> int:
        return len(self.start)


@dataclass(frozen=True)
class EpisodeResults:
    """Per-episode return, success (ended by terminating in a desired goal) and length
    (environment steps taken), each (E,)."""

    returns: np.ndarray
    success: np.ndarray
    lengths: np.ndarray | None = None


def sample_episodes(rng: np.random.Generator, n: int, n_compositions: int,
                    start_states: np.ndarray) -> Episodes:
    """``n`` episodes with a uniform composition and a uniform start state each."""
    comp = rng.integers(n_compositions, size=n)
    start = np.asarray(start_states)[rng.integers(len(start_states), size=n)]
    return Episodes(comp.astype(np.int64), start.astype(np.int64))


def operator_inputs(q: np.ndarray, comps: Compositions, which: np.ndarray,
                    bounds: tuple[int, int] | None = None,
                    states: np.ndarray | None = None) -> tuple[np.ndarray, ...]:
    """Operator arguments for compositions ``which``: a tuple of (C', S, G, A) arrays, or,
    with ``states`` (one per entry of ``which``), of (n, G, A) arrays at those states."""
    ops = comps.operands[which]
    at = slice(None) if states is None else states
    if comps.kind == "not":
        if bounds is None:
            raise ValueError("NOT needs the Qmin and Qmax rows")
        lo, hi = bounds
        x = q[ops[:, 0], at]
        return (x, np.broadcast_to(q[lo, at], x.shape), np.broadcast_to(q[hi, at], x.shape))
    return (q[ops[:, 0], at], q[ops[:, 1], at])


def compose(q: np.ndarray, comps: Compositions, operator: Operator, which: np.ndarray,
            bounds: tuple[int, int] | None = None,
            states: np.ndarray | None = None) -> np.ndarray:
    """Composed WVFs (C', S, G, A) of compositions ``which`` under ``operator`` (with
    ``states``: (n, G, A), at one state per entry of ``which``)."""
    args = operator_inputs(q, comps, which, bounds, states)
    out = np.asarray(operator(*args), dtype=np.float64)
    if out.shape != args[0].shape:
        out = np.broadcast_to(out, args[0].shape)
    return out


def rollout(model: TabularModel, policy: np.ndarray, target: np.ndarray, episodes: Episodes,
            rng: np.random.Generator | None = None,
            uniforms: np.ndarray | None = None) -> EpisodeResults:
    """Roll out deterministic policies for a batch of episodes in lockstep.

    Args:
        policy: (C, S) action of each composition's greedy policy in every state.
        target: (C, G) desired goals of each composition.
        episodes: composition indices into ``policy`` and start states.
        rng: needed only when the dynamics are stochastic (and ``uniforms`` is None); one
            uniform per live episode and step is drawn from it.
        uniforms: (E, max_steps) slip noise given per episode and step instead, so that an
            episode's outcome does not depend on the other episodes of the batch.
    """
    comp = np.asarray(episodes.composition)
    s = np.asarray(episodes.start).copy()
    if not model.deterministic and rng is None and uniforms is None:
        raise ValueError("stochastic dynamics need an rng or uniforms for the rollout")
    goal_r = np.where(target, model.desired_reward, model.undesired_reward)  # (C, G)
    if model.deterministic:
        return _rollout_deterministic(model, policy, target, goal_r, comp, s)
    return _lockstep(model, np.asarray(policy).reshape(-1), None, target, goal_r, comp, s,
                     rng, uniforms)


def rollout_on_demand(model: TabularModel, actions: Callable, n_rows: int, target: np.ndarray,
                      episodes: Episodes, uniforms: np.ndarray | None = None) -> EpisodeResults:
    """:func:`rollout` of policies known only through ``actions(rows, states)``, the greedy
    action of each (policy row, state) pair: it is asked once per pair an episode reaches,
    never for the states no episode visits. Returns, step by step, what :func:`rollout`
    returns for the full policy table."""
    comp = np.asarray(episodes.composition)
    s = np.asarray(episodes.start).copy()
    if not model.deterministic and uniforms is None:
        raise ValueError("stochastic dynamics need uniforms for the rollout")
    goal_r = np.where(target, model.desired_reward, model.undesired_reward)
    table = np.full(int(n_rows) * model.n_states, -1, dtype=np.int64)
    return _lockstep(model, table, actions, target, goal_r, comp, s, None, uniforms)


def rollout_networks(model: TabularModel, q: np.ndarray, table, row_genome: np.ndarray,
                     row_inputs: np.ndarray, target: np.ndarray, episodes: Episodes,
                     uniforms: np.ndarray | None = None) -> EpisodeResults | None:
    """:func:`rollout_on_demand` in one C call, for policies that act greedily on networks.

    Policy row r acts on the outputs of network ``row_genome[r]`` of ``table`` (a
    :class:`~neatcomp.operators.genome.NetworkTable` whose networks all have a fused spec,
    or spec_at -1 for one whose output is never evaluated, i.e. 0.0), fed at state s with
    ``q[row_inputs[r, i], s]`` for each network input i. Each (row, state) an episode
    reaches is evaluated once; episodes step one by one, not in lockstep (every action is a
    pure function of its pair, so the results are those of :func:`rollout_on_demand`, float
    for float). None where the C helper is not built.
    """
    from neatcomp.operators.genome import _libm

    if not hasattr(_libm, "rollout_networks"):
        return None
    if not model.deterministic and uniforms is None:
        raise ValueError("stochastic dynamics need uniforms for the rollout")
    T, S, G, A = q.shape
    rows = np.ascontiguousarray(row_inputs, dtype=np.int64)
    E = len(episodes)
    H = int(model.max_steps)
    if model.deterministic:
        dynamics = np.ascontiguousarray(model.next_state, dtype=np.int64)
        u = np.zeros(0)
    else:
        dynamics = _cdf(model)
        u = np.ascontiguousarray(uniforms[:, :H], dtype=np.float64)
    policy = np.full(len(rows) * S, -1, dtype=np.int64)
    ret, success, length = np.zeros(E), np.zeros(E, dtype=np.uint8), np.zeros(E, np.int64)
    _libm.rollout_networks(
        table.specs, np.ascontiguousarray(table.spec_at, dtype=np.int64), table.params,
        np.ascontiguousarray(table.param_at, dtype=np.int64),
        np.ascontiguousarray(q, dtype=np.float64),
        np.ascontiguousarray(row_genome, dtype=np.int64), rows,
        np.ascontiguousarray(target, dtype=np.uint8),
        np.ascontiguousarray(model.terminal_goal, dtype=np.int64), dynamics, u,
        np.ascontiguousarray(episodes.composition, dtype=np.int64),
        np.ascontiguousarray(episodes.start, dtype=np.int64), policy, ret, success, length,
        S, G, A, rows.shape[1], H, bool(model.deterministic), float(model.step_reward),
        float(model.desired_reward), float(model.undesired_reward))
    return EpisodeResults(ret, success.astype(bool), length)


def _cdf(model: TabularModel) -> np.ndarray:
    """(S, A, S) cumulative next-state probabilities, the last column exactly 1: a uniform
    u picks the number of entries below it."""
    cdf = np.cumsum(model.P, axis=2)
    cdf[..., -1] = 1.0
    return np.ascontiguousarray(cdf, dtype=np.float64)


def _lockstep(model, table, actions, target, goal_r, comp, s, rng, uniforms):
    """Step every live episode once per round. ``table`` is the flat (row, state) policy;
    with ``actions``, its -1 entries are filled on demand. Rewards add in time order."""
    S = model.n_states
    E = len(s)
    ret = np.zeros(E)
    success = np.zeros(E, dtype=bool)
    alive = np.ones(E, dtype=bool)
    length = np.zeros(E, dtype=np.int64)
    deterministic = model.deterministic
    if not deterministic:
        cdf = _cdf(model)
    for step in range(model.max_steps):
        idx = np.flatnonzero(alive)
        if len(idx) == 0:
            break
        si, ci = s[idx], comp[idx]
        pos = ci * S + si
        a = table[pos]
        if actions is not None:
            missing = a < 0
            if missing.any():
                new = np.unique(pos[missing])
                table[new] = actions(new // S, new % S)
                a = table[pos]
        tg = model.terminal_goal[si, a]
        term = tg >= 0
        safe = np.maximum(tg, 0)
        ret[idx] += np.where(term, goal_r[ci, safe], model.step_reward)
        length[idx] += 1
        success[idx] = term & target[ci, safe]
        if deterministic:
            s2 = model.next_state[si, a]
        else:
            u = uniforms[idx, step] if uniforms is not None else rng.random(len(idx))
            s2 = (cdf[si, a] < u[:, None]).sum(axis=1)
        s[idx] = np.where(term, si, s2)
        alive[idx[term]] = False
    return EpisodeResults(ret, success, length)


def _rollout_deterministic(model, policy, target, goal_r, comp, s):
    """Deterministic rollout: tabulate each (composition, state)'s reward, successor and
    outcome under its policy once, then step all episodes by table lookups. Rewards are
    accumulated in time order, as in the general loop."""
    S = model.n_states
    states = np.arange(S)[None, :]
    tg = model.terminal_goal[states, policy]  # (C, S)
    term = tg >= 0
    safe = np.maximum(tg, 0)
    reward = np.where(term, np.take_along_axis(goal_r, safe, axis=1), model.step_reward)
    hit = (term & np.take_along_axis(target, safe, axis=1)).ravel()
    nxt = np.where(term, states, model.next_state[states, policy]).ravel()
    reward, term = reward.ravel(), term.ravel()
    base = comp * S
    pos = base + s
    E = len(s)
    ret = np.zeros(E)
    success = np.zeros(E, dtype=bool)
    alive = np.ones(E, dtype=bool)
    length = np.zeros(E, dtype=np.int64)
    for _ in range(model.max_steps):
        np.add(ret, reward[pos], out=ret, where=alive)
        length += alive
        success |= alive & hit[pos]
        alive &= ~term[pos]
        if not alive.any():
            break
        pos = base + nxt[pos]
    return EpisodeResults(ret, success, length)


def evaluate(model: TabularModel, q: np.ndarray, comps: Compositions, operator: Operator,
             episodes: Episodes, bounds: tuple[int, int] | None = None,
             rng: np.random.Generator | None = None) -> EpisodeResults:
    """Per-episode return and success of ``operator`` composing ``q`` (T, S, G, A).

    The operator is applied to the compositions that occur in ``episodes`` only, over all
    states, and the agent then acts greedily on the result.
    """
    used, inverse = np.unique(episodes.composition, return_inverse=True)
    composed = compose(q, comps, operator, used, bounds)
    policy = greedy_actions(composed)  # (C', S)
    local = Episodes(inverse.reshape(-1), episodes.start)
    return rollout(model, policy, comps.target[used], local, rng)


def evaluate_exact(model: TabularModel, q: np.ndarray, comps: Compositions, operator: Operator,
                   bounds: tuple[int, int] | None = None):
    """Exact expected return and success of every (composition, start) pair.

    Returns:
        (returns, success): each (C, S0) over the model's start states.
    """
    which = np.arange(len(comps))
    policy = greedy_actions(compose(q, comps, operator, which, bounds))
    v, p = evaluate_policy(model, policy, comps.target)
    return v[:, model.start_states], p[:, model.start_states]


def optimal_episode_returns(model: TabularModel, comps: Compositions,
                            episodes: Episodes) -> np.ndarray:
    """Exact optimal step-limited return of each episode's composed task, (E,)."""
    opt = optimal_returns(model, comps.target)  # (C, S)
    return opt[episodes.composition, episodes.start]


# --- the testing phase (spec S6) ----------------------------------------------------------------
VALIDATION_STREAM = 1
TEST_STREAM = 2


def draw_episodes(model: TabularModel, n_compositions: int, n: int, seed: int,
                  stream: int) -> tuple[Episodes, np.ndarray | None]:
    """``n`` episodes and their slip noise (E, max_steps) from ``SeedSequence([seed, stream])``.

    Stream 1 is validation, 2 is test; training draws use stream 0 (see
    :mod:`neatcomp.fitness`), so the three never share episodes.
    """
    rng = np.random.default_rng(np.random.SeedSequence([int(seed), int(stream)]))
    eps = sample_episodes(rng, n, n_compositions, model.start_states)
    uniforms = None if model.deterministic else rng.random((n, model.max_steps))
    return eps, uniforms


def evaluate_on(model: TabularModel, q: np.ndarray, comps: Compositions, operator: Operator,
                bounds, episodes: Episodes, uniforms: np.ndarray | None) -> EpisodeResults:
    """:func:`evaluate` with fixed slip noise, so every operator meets the same episodes."""
    used, inverse = np.unique(episodes.composition, return_inverse=True)
    policy = greedy_actions(compose(q, comps, operator, used, bounds))
    return rollout(model, policy, comps.target[used], Episodes(inverse.reshape(-1),
                   episodes.start), uniforms=uniforms)


def evaluate_many(model: TabularModel, q: np.ndarray, comps: Compositions,
                  operators: list[Operator], bounds, episodes: Episodes,
                  uniforms: np.ndarray | None) -> list[EpisodeResults]:
    """:func:`evaluate_on` of every operator of ``operators`` on the same episodes, in one
    lockstep rollout: each operator is applied only at the (composition, state) pairs its
    episodes reach, not over every state. The results equal :func:`evaluate_on`'s, bit
    for bit (the operators are pointwise; the rollout is :func:`rollout`'s, step by step)."""
    used, inverse = np.unique(episodes.composition, return_inverse=True)
    K, U, E = len(operators), len(used), len(episodes)

    def actions(rows, states):
        out = np.empty(len(rows), dtype=np.int64)
        which, comp = np.divmod(rows, U)
        order = np.argsort(which, kind="stable")
        cuts = np.flatnonzero(np.diff(which[order])) + 1
        for idx in np.split(order, cuts):
            op = operators[int(which[idx[0]])]
            out[idx] = greedy_actions(compose(q, comps, op, used[comp[idx]], bounds, states[idx]))
        return out

    rows = (np.arange(K)[:, None] * U + inverse.reshape(1, -1)).ravel()
    res = rollout_on_demand(model, actions, K * U, np.tile(comps.target[used], (K, 1)),
                            Episodes(rows, np.tile(episodes.start, K)),
                            uniforms=None if uniforms is None else np.tile(uniforms, (K, 1)))
    return [EpisodeResults(res.returns[k * E:(k + 1) * E], res.success[k * E:(k + 1) * E],
                           res.lengths[k * E:(k + 1) * E]) for k in range(K)]


def select_on_validation(model: TabularModel, q: np.ndarray, comps: Compositions, bounds,
                         candidates: list[tuple[str, Operator]], n_episodes: int, seed: int,
                         metric: str = "return", steps: list | None = None) -> tuple[str, dict]:
    """The candidate with the best mean ``metric`` on validation episodes (never test).

    Ties go to the earlier candidate. Returns (name, {name: validation score}); the
    environment steps the validation episodes took are appended to ``steps`` if given.
    """
    eps, uni = draw_episodes(model, len(comps), n_episodes, seed, VALIDATION_STREAM)
    results = evaluate_many(model, q, comps, [op for _, op in candidates], bounds, eps, uni)
    scores = {name: float((res.returns if metric == "return" else res.success).mean())
              for (name, _), res in zip(candidates, results, strict=True)}
    if steps is not None:
        steps.append(sum(int(res.lengths.sum()) for res in results))
    best = max(scores, key=lambda k: (scores[k], -list(scores).index(k)))
    return best, scores


TIDY_COLUMNS = ("experiment", "setting", "operator", "composition", "run", "metric", "value")


def testing_results(model: TabularModel, q: np.ndarray, comps: Compositions, bounds,
                   operators: dict[str, Operator], seed: int, n_episodes: int = 10_000):
    """Test every operator on the same ``n_episodes`` test episodes of seed ``seed`` (spec
    S6: the test stream, disjoint from training and validation): ({name: result}, the exact
    optimal return of each episode (E,)). The testing phase of the pipeline and
    ``neatcomp evaluate`` both test this way."""
    eps, uni = draw_episodes(model, len(comps), n_episodes, seed, TEST_STREAM)
    results = {name: evaluate_on(model, q, comps, op, bounds, eps, uni)
               for name, op in operators.items()}
    return results, optimal_episode_returns(model, comps, eps)


def run_testing_phase(model: TabularModel, q: np.ndarray, comps: Compositions, bounds,
                      operators: dict[str, Operator], seed: int, n_episodes: int = 10_000,
                      experiment: str = "", setting: str = "", run: int = 0) -> list[dict]:
    """Test every operator of one run on the same ``n_episodes`` test episodes (spec S6).

    Returns tidy rows (:data:`TIDY_COLUMNS`): per operator its ``mean_return`` and
    ``success_rate``, plus the exact optimum (operator ``optimal``, the expected optimal
    step-limited return of each test episode's composed task, averaged).
    """
    results, optimum = testing_results(model, q, comps, bounds, operators, seed, n_episodes)
    base = {"experiment": experiment, "setting": setting, "composition": comps.kind, "run": run}
    rows = []
    for name, res in results.items():
        rows.append({**base, "operator": name, "metric": "mean_return",
                     "value": float(res.returns.mean())})
        rows.append({**base, "operator": name, "metric": "success_rate",
                     "value": float(res.success.mean())})
    rows.append({**base, "operator": "optimal", "metric": "mean_return",
                 "value": float(optimum.mean())})
    return [{k: r[k] for k in TIDY_COLUMNS} for r in rows]

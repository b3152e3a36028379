from collections import deque

import numpy as np
import pytest

from neatcomp.envs.fourrooms import GOAL_CELLS, LAYOUTS, FourRoomsEnv
from neatcomp.mdp import (
    evaluate_policy,
    greedy_actions,
    optimal_returns,
    tabular_model,
    value_iteration_wvf,
)
from neatcomp.tasks import desired_matrix, pairwise_base_tasks


def bfs_from_layout(rows, src):
    """Move distances from cell ``src`` over the raw layout strings (independent of neatcomp)."""
    dist = {src: 0}
    queue = deque([src])
    while queue:
        r, c = queue.popleft()
        for dr, dc in ((-1, 0), (0, 1), (1, 0), (0, -1)):
            nxt = (r + dr, c + dc)
            if rows[nxt[0]][nxt[1]] != "#" and nxt not in dist:
                dist[nxt] = dist[(r, c)] + 1
                queue.append(nxt)
    return dist


@pytest.mark.parametrize("layout,diameter", [("9x9", 12), ("13x13", 20)])
def test_diameter(layout, diameter):
    assert tabular_model(FourRoomsEnv(layout=layout)).diameter() == diameter


def test_model_matches_env_sampling():
    env = FourRoomsEnv(layout="9x9", slip=0.2)
    model = tabular_model(env)
    assert np.allclose(model.P.sum(axis=2), 1.0)
    assert not model.deterministic
    assert tabular_model(FourRoomsEnv(layout="9x9")).deterministic
    term = model.terminal_goal
    assert (term[:, 4][model.goals] == np.arange(4)).all()
    assert (term[:, :4] == -1).all() and (np.delete(term[:, 4], model.goals) == -1).all()


@pytest.mark.parametrize("layout", ["9x9", "13x13"])
def test_value_iteration_equals_shortest_path_arithmetic(layout):
    rows = LAYOUTS[layout]
    env = FourRoomsEnv(layout=layout)
    model = tabular_model(env)
    G = model.n_goals
    desired = desired_matrix(pairwise_base_tasks(G)[:5], G)
    q = value_iteration_wvf(model, desired)
    rbar = model.default_rbar_min()
    cells = env.world.cells
    moves = ((-1, 0), (0, 1), (1, 0), (0, -1))
    dists = [bfs_from_layout(rows, GOAL_CELLS[layout][g]) for g in range(G)]
    expected = np.empty_like(q)
    for t, row in enumerate(desired):
        for g in range(G):
            r_g = 4.0 if row[g] else -15.0
            v = {cell: -1.0 * d + r_g for cell, d in dists[g].items()}
            for s, (r, c) in enumerate(cells):
                for a, (dr, dc) in enumerate(moves):
                    nxt = (r + dr, c + dc)
                    nxt = (r, c) if rows[nxt[0]][nxt[1]] == "#" else nxt
                    expected[t, s, g, a] = -1.0 + v[nxt]
                if (r, c) == GOAL_CELLS[layout][g]:
                    expected[t, s, g, 4] = r_g
                elif (r, c) in GOAL_CELLS[layout]:
                    expected[t, s, g, 4] = rbar
                else:
                    expected[t, s, g, 4] = -1.0 + v[(r, c)]
    np.testing.assert_allclose(q, expected, atol=1e-9)
    assert rbar == min(-15.0, (-15.0 - 4.0) * model.diameter())


def test_optimal_returns_deterministic_closed_form():
    env = FourRoomsEnv(layout="9x9")
    model = tabular_model(env)
    rows = LAYOUTS["9x9"]
    desired = np.array([[True, False, False, True]])
    opt = optimal_returns(model, desired)[0]
    d0 = bfs_from_layout(rows, (1, 1))
    d3 = bfs_from_layout(rows, (7, 7))
    for s, cell in enumerate(env.world.cells):
        d = min(d0[cell], d3[cell])
        assert opt[s] == pytest.approx(4.0 - d)  # d moves, then stay pays +4


def test_policy_evaluation_matches_monte_carlo():
    env = FourRoomsEnv(layout="9x9", slip=0.2)
    model = tabular_model(env)
    desired = desired_matrix([(0, 1)], 4, bounds=False)
    q = value_iteration_wvf(model, desired)
    policy = greedy_actions(q)[0]
    v, p = evaluate_policy(model, policy, desired[0])
    s0 = 20
    rng_returns, succ = [], []
    env.reset(seed=7, options={"task": [0, 1]})
    for _ in range(3000):
        _, info = env.reset(options={"start": s0})
        total, done = 0.0, False
        while not done:
            _, r, term, trunc, info = env.step(int(policy[info["state"]]))
            total += r
            done = term or trunc
        rng_returns.append(total)
        succ.append(info["success"])
    se = np.std(rng_returns) / np.sqrt(len(rng_returns))
    assert abs(np.mean(rng_returns) - v[s0]) < 4 * se
    assert abs(np.mean(succ) - p[s0]) < 0.04


def test_greedy_ties_break_to_lowest_action():
    q = np.zeros((3, 2, 5))
    q[0, 1, [2, 3]] = 1.0
    q[1, 0, 4] = 2.0
    assert greedy_actions(q).tolist() == [2, 4, 0]


@pytest.mark.parametrize("layout,slip", [("9x9", 0.0), ("9x9", 0.1), ("13x13", 0.0)])
def test_a_policys_exact_value_is_the_same_floats_whatever_policies_come_with_it(layout, slip):
    """Exact-sampling fitness evaluates each distinct (composition, policy) row once
    (OperatorProblem._exact_values): that is exact only if a row's value does not depend on
    the batch it is computed in."""
    model = tabular_model(FourRoomsEnv(layout=layout, slip=slip))
    G = model.n_goals
    desired = desired_matrix(pairwise_base_tasks(G), G, bounds=False)
    rng = np.random.default_rng(5)
    policy = rng.integers(0, 4, size=(37, model.n_states))
    which = rng.integers(0, len(desired), size=37)
    v, p = evaluate_policy(model, policy, desired[which])
    for rows in (np.arange(5), np.array([36, 2, 2, 17]), np.arange(1, 37, 3)):
        v_part, p_part = evaluate_policy(model, policy[rows], desired[which[rows]])
        assert np.array_equal(v_part, v[rows]) and np.array_equal(p_part, p[rows])
    for i in (0, 11, 36):
        v_one, p_one = evaluate_policy(model, policy[i], desired[which[i]])
        assert np.array_equal(v_one, v[i]) and np.array_equal(p_one, p[i])

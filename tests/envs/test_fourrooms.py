import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import neatcomp  # noqa: F401  (registers the ids)
from neatcomp.envs.fourrooms import GOAL_CELLS, LAYOUTS, FourRoomsEnv


@pytest.mark.parametrize("layout", ["9x9", "13x13"])
@pytest.mark.parametrize("slip", [0.0, 0.2])
@pytest.mark.parametrize("reward", ["standard", "nonviable"])
def test_check_env(layout, slip, reward):
    env = gym.make("neatcomp/FourRooms-v0", layout=layout, slip=slip, reward=reward)
    check_env(env.unwrapped, skip_render_check=False)


@pytest.mark.parametrize("layout,n_free,max_steps", [("9x9", 40, 15), ("13x13", 104, 25)])
def test_geometry(layout, n_free, max_steps):
    env = FourRoomsEnv(layout=layout)
    assert env.observation_space.n == n_free
    assert env.max_steps == max_steps
    rows = LAYOUTS[layout]
    free = [(i, j) for i, r in enumerate(rows) for j, ch in enumerate(r) if ch != "#"]
    assert env.world.cells == free  # row-major order
    assert [env.world.cells[g] for g in env.goals] == list(GOAL_CELLS[layout])


def test_goal_order_9x9():
    env = FourRoomsEnv(layout="9x9")
    assert [env.world.cells[g] for g in env.goals] == [(1, 1), (7, 1), (1, 7), (7, 7)]


def test_stay_on_goal_terminates_with_goal_reward():
    env = FourRoomsEnv(layout="9x9")
    g1, g2 = env.goals[0], env.goals[1]
    env.reset(seed=0, options={"start": int(g1), "task": [0]})
    _, r, term, trunc, info = env.step(4)
    assert (r, term, trunc, info["success"], info["state"]) == (4.0, True, False, True, g1)
    env.reset(options={"start": int(g2)})  # task [0] stays in force
    _, r, term, _, info = env.step(4)
    assert (r, term, info["success"]) == (-15.0, True, False)


def test_walking_over_goal_and_wall_bump_pay_step():
    env = FourRoomsEnv(layout="9x9")
    env.reset(seed=0, options={"start": int(env.goals[0]), "task": [0]})
    _, r, term, _, info = env.step(0)  # up into the wall from (1,1)
    assert (r, term, info["state"]) == (-1.0, False, env.goals[0])
    _, r, term, _, info = env.step(1)  # walk off the goal
    assert (r, term) == (-1.0, False) and env.world.cells[info["state"]] == (1, 2)


def test_truncation_after_max_steps():
    env = FourRoomsEnv(layout="9x9")
    env.reset(seed=0, options={"start": 1, "task": [0, 1, 2, 3]})  # (1,2) is no goal
    for k in range(15):
        _, r, term, trunc, info = env.step(4)
        assert r == -1.0 and not term
        assert trunc == (k == 14)
    assert info["success"] is False


def test_slip_distribution():
    env = FourRoomsEnv(layout="9x9", slip=0.3)
    s = env.world.state_of((2, 2))
    dist = dict((st, p) for p, st in env.transition(s, 1))  # right
    assert dist[env.world.state_of((2, 3))] == pytest.approx(0.7)
    for cell in [(1, 2), (3, 2), (2, 1)]:
        assert dist[env.world.state_of(cell)] == pytest.approx(0.1)
    assert env.transition(s, 4) == [(1.0, s)]  # stay never slips
    # Sampling follows the same distribution.
    env.reset(seed=3)
    hits = 0
    for _ in range(4000):
        env.reset(options={"start": s})
        _, _, _, _, info = env.step(1)
        hits += info["state"] == env.world.state_of((2, 3))
    assert abs(hits / 4000 - 0.7) < 0.03


def test_custom_reward_and_profiles():
    env = FourRoomsEnv(reward={"desired": 1, "undesired": -2, "step": -0.5})
    env.reset(seed=0, options={"start": int(env.goals[3]), "task": [3]})
    assert env.step(4)[1] == 1.0
    nv = FourRoomsEnv(reward="nonviable")
    assert (nv.reward_spec.desired, nv.reward_spec.undesired, nv.reward_spec.step) == (
        0.1, -0.15, -0.1)


def test_render_modes():
    env = FourRoomsEnv(layout="9x9", render_mode="rgb_array")
    env.reset(seed=0)
    img = env.render()
    assert img.dtype == np.uint8 and img.shape == (9 * 16, 9 * 16, 3)
    text = FourRoomsEnv(layout="9x9", render_mode="ansi")
    text.reset(seed=0, options={"start": 1, "task": [0]})
    out = text.render()
    assert out.splitlines()[1] == "#GA #  g#"


@pytest.mark.parametrize("kwargs,match", [
    ({"layout": "7x7"}, "layout"),
    ({"slip": 1.0}, "slip"),
    ({"slip": -0.1}, "slip"),
    ({"reward": "generous"}, "reward"),
    ({"reward": {"desired": 1}}, "reward"),
    ({"max_steps": 0}, "max_steps"),
])
def test_bad_constructor_args(kwargs, match):
    with pytest.raises(ValueError, match=match):
        FourRoomsEnv(**kwargs)


@pytest.mark.parametrize("task", [[4], [-1], [0, 9], [0.5]])
def test_task_naming_a_non_goal(task):
    env = FourRoomsEnv(layout="9x9")
    with pytest.raises(ValueError, match="task"):
        env.reset(options={"task": task})


def test_bad_start():
    env = FourRoomsEnv(layout="9x9")
    with pytest.raises(ValueError, match="start"):
        env.reset(options={"start": 40})

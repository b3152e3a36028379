"""Four Rooms gridworld (spec S1), the tabular domain of thesis chapter 4.

The grid, goals and rewards are defined once here; the exact tabular model in
:mod:`neatcomp.mdp` is read off this class through :meth:`FourRoomsEnv.transition`
and :meth:`FourRoomsEnv.terminal_goal`, so there is a single source of truth for the
dynamics.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from gymnasium import spaces

from neatcomp.envs.grid import GridTaskEnv, GridWorld

UP, RIGHT, DOWN, LEFT, STAY = range(5)
MOVES = ((-1, 0), (0, 1), (1, 0), (0, -1))  # indexed by action 0..3

LAYOUTS = {
    "9x9": (
        "#########",
        "#   #   #",
        "#       #",
        "#   #   #",
        "## ### ##",
        "#   #   #",
        "#       #",
        "#   #   #",
        "#########",
    ),
    "13x13": (
        "#############",
        "#     #     #",
        "#           #",
        "#     #     #",
        "#     #     #",
        "#     #     #",
        "## ####     #",
        "#     ### ###",
        "#     #     #",
        "#     #     #",
        "#           #",
        "#     #     #",
        "#############",
    ),
}

GOAL_CELLS = {
    "9x9": ((1, 1), (7, 1), (1, 7), (7, 7)),
    "13x13": (
        (1, 1), (1, 5), (5, 1), (1, 7), (1, 11), (6, 11),
        (7, 1), (11, 1), (11, 5), (8, 11), (11, 7), (11, 11),
    ),
}

MAX_STEPS = {"9x9": 15, "13x13": 25}


@dataclass(frozen=True)
class Reward:
    """Rewards of one task family: reaching a desired goal, an undesired goal, any other step."""

    desired: float
    undesired: float
    step: float


REWARDS = {
    "standard": Reward(desired=4.0, undesired=-15.0, step=-1.0),  # thesis §4.6
    "nonviable": Reward(desired=0.1, undesired=-0.15, step=-0.1),  # thesis §4.9
}


def parse_reward(reward) -> Reward:
    """``reward`` is a profile name, a :class:`Reward` or a dict with desired/undesired/step."""
    if isinstance(reward, Reward):
        return reward
    if isinstance(reward, str):
        if reward not in REWARDS:
            raise ValueError(f"reward: unknown profile {reward!r}; allowed: {sorted(REWARDS)} "
                             "or a dict with keys desired, undesired, step")
        return REWARDS[reward]
    if isinstance(reward, dict):
        keys = {"desired", "undesired", "step"}
        if set(reward) != keys:
            raise ValueError(f"reward: a custom reward dict needs exactly the keys {sorted(keys)}, "
                             f"got {sorted(reward)}")
        return Reward(**{k: float(v) for k, v in reward.items()})
    raise ValueError(f"reward: expected a profile name {sorted(REWARDS)} or a dict, got {reward!r}")


def reward_name(reward: Reward) -> str | dict:
    """The profile name of ``reward`` if it is one, else its dict (for metadata)."""
    for name, r in REWARDS.items():
        if r == reward:
            return name
    return {"desired": reward.desired, "undesired": reward.undesired, "step": reward.step}


class FourRoomsEnv(GridTaskEnv):
    """Four Rooms with goals that terminate on ``stay`` (spec S1, S13).

    Observation: the tabular state index (``Discrete(S)``), the row-major rank of the
    agent's free cell. Actions: 0 up, 1 right, 2 down, 3 left, 4 stay.
    ``reset(options={"start": s, "task": [goal numbers]})`` fixes the start state and the
    desired goals (0-based positions in :attr:`goals`); a task given once stays in force
    until another is given. Without a task every goal is desired.
    """

    metadata = {"render_modes": ["rgb_array", "ansi"], "render_fps": 4}

    def __init__(self, layout: str = "9x9", slip: float = 0.0, reward="standard",
                 max_steps: int | None = None, render_mode: str | None = None):
        if layout not in LAYOUTS:
            raise ValueError(f"layout: unknown layout {layout!r}; allowed: {sorted(LAYOUTS)}")
        if not isinstance(slip, (int, float)) or not 0.0 <= float(slip) < 1.0:
            raise ValueError(f"slip: must be a number in [0, 1), got {slip!r}")
        if max_steps is None:
            max_steps = MAX_STEPS[layout]
        if not isinstance(max_steps, (int, np.integer)) or max_steps < 1:
            raise ValueError(f"max_steps: must be a positive integer, got {max_steps!r}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: {render_mode!r} not in {self.metadata['render_modes']}")
        self.layout = layout
        self.slip = float(slip)
        self.reward_spec = parse_reward(reward)
        self.world = GridWorld(LAYOUTS[layout])
        goals = [self.world.state_of(cell) for cell in GOAL_CELLS[layout]]
        super().__init__(n_states=self.world.n_states, n_actions=5, goals=goals,
                         max_steps=int(max_steps), render_mode=render_mode)
        self.observation_space = spaces.Discrete(self.world.n_states)
        self.action_space = spaces.Discrete(5)
        self.start_states = np.arange(self.world.n_states)  # goal cells included (S1)

    # --- dynamics: the one definition the exact model is built from ---------------------
    def terminal_goal(self, state: int, action: int) -> int:
        """Goal number that ``action`` in ``state`` terminates at, or -1."""
        if action == STAY:
            return self._goal_number.get(int(state), -1)
        return -1

    def transition(self, state: int, action: int) -> list[tuple[float, int]]:
        """Next-state distribution of a non-terminating ``action``: [(probability, state)]."""
        if action == STAY:
            return [(1.0, int(state))]
        cell = self.world.cells[state]
        if self.slip == 0.0:
            return [(1.0, self.world.move(cell, MOVES[action]))]
        out: dict[int, float] = {}
        for move in range(4):
            p = 1.0 - self.slip if move == action else self.slip / 3.0
            nxt = self.world.move(cell, MOVES[move])
            out[nxt] = out.get(nxt, 0.0) + p
        return [(p, s) for s, p in out.items()]

    def config(self) -> dict:
        """Constructor kwargs that rebuild this environment (stored in WVF metadata)."""
        return {"env": "fourrooms", "layout": self.layout, "slip": self.slip,
                "reward": reward_name(self.reward_spec), "max_steps": self.max_steps}

    # --- observations and rendering -------------------------------------------------------
    def _observation(self):
        return int(self.state)

    def render(self):
        if self.render_mode == "ansi":
            return self.world.ansi(self.state, self.goals, self.task)
        return self.world.rgb(self.state, self.goals, self.task)



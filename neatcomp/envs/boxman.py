"""Boxman (spec S9, thesis §5.1): collect coloured shapes, seen as 84x84 RGB pixels.

The dynamics are those of a :class:`~neatcomp.envs.grid.GridTaskEnv` (so the exact tabular
tools of :mod:`neatcomp.mdp` apply unchanged); only the observation differs: an image the
project draws itself with numpy. The tabular state is the agent's cell (row-major rank of
the free cells); goals are the six object cells in the order of S9.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from neatcomp.envs.fourrooms import MOVES, Reward, parse_reward
from neatcomp.envs.grid import GridTaskEnv, GridWorld

COLLECT = 4

LAYOUT = (
    "##########",
    "#        #",
    "#        #",
    "#    #   #",
    "#   ##   #",
    "#  ##    #",
    "#   #    #",
    "#        #",
    "#        #",
    "##########",
)

# (name, colour, shape, cell) in the order of S9; goal number = position here.
OBJECTS = (
    ("beige square", "beige", "square", (1, 1)),
    ("beige circle", "beige", "circle", (1, 7)),
    ("blue circle", "blue", "circle", (1, 8)),
    ("blue square", "blue", "square", (8, 1)),
    ("purple square", "purple", "square", (6, 3)),
    ("purple circle", "purple", "circle", (7, 7)),
)
COLOURS = ("beige", "blue", "purple")
SHAPES = ("circle", "square")
BASE_TASKS = COLOURS + SHAPES  # S2: beige, blue, purple, circle, square

RGB = {"beige": (222, 196, 145), "blue": (40, 90, 230), "purple": (150, 50, 190),
       "wall": (90, 90, 90), "floor": (20, 20, 20), "agent": (250, 250, 250),
       "border": (0, 0, 0)}

REWARD = Reward(desired=2.0, undesired=-0.1, step=-0.1)
MAX_STEPS = 12
CELL_PX = 8  # 10 cells x 8 px + a 2 px border on each side = 84 px
IMAGE_PX = 84


def base_task_goals(name: str) -> list[int]:
    """Goal numbers of a base task: a colour or a shape."""
    if name in COLOURS:
        return [k for k, o in enumerate(OBJECTS) if o[1] == name]
    if name in SHAPES:
        return [k for k, o in enumerate(OBJECTS) if o[2] == name]
    raise ValueError(f"task: unknown base task {name!r}; allowed: {list(BASE_TASKS)}")


def base_desired() -> np.ndarray:
    """(5, 6) desired goals of the base tasks beige, blue, purple, circle, square."""
    return np.array([np.isin(np.arange(len(OBJECTS)), base_task_goals(t)) for t in BASE_TASKS])


def _shape_mask(shape: str, px: int) -> np.ndarray:
    yy, xx = np.mgrid[0:px, 0:px]
    c = (px - 1) / 2
    if shape == "circle":
        return (yy - c) ** 2 + (xx - c) ** 2 <= (px * 0.45) ** 2
    m = np.zeros((px, px), bool)
    m[1:px - 1, 1:px - 1] = True
    return m


class BoxmanEnv(GridTaskEnv):
    """Boxman: 4 moves + ``collect`` (action 4), which ends the episode on an object's cell
    and is a plain step elsewhere. Starts are uniform over free cells without an object.

    Observations are (84, 84, 3) uint8 images; the terminal observation after a collect
    shows the collected object gone. ``reset(options={"start", "task"})`` as Four Rooms.
    """

    metadata = {"render_modes": ["rgb_array", "ansi"], "render_fps": 4}

    def __init__(self, reward=REWARD, max_steps: int = MAX_STEPS,
                 render_mode: str | None = None):
        if not isinstance(max_steps, (int, np.integer)) or max_steps < 1:
            raise ValueError(f"max_steps: must be a positive integer, got {max_steps!r}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: {render_mode!r} not in {self.metadata['render_modes']}")
        self.world = GridWorld(LAYOUT)
        self.reward_spec = parse_reward(reward) if not isinstance(reward, Reward) else reward
        goals = [self.world.state_of(o[3]) for o in OBJECTS]
        super().__init__(n_states=self.world.n_states, n_actions=5, goals=goals,
                         max_steps=int(max_steps), render_mode=render_mode)
        self.observation_space = spaces.Box(0, 255, (IMAGE_PX, IMAGE_PX, 3), np.uint8)
        self.action_space = spaces.Discrete(5)
        self.start_states = np.array([s for s in range(self.world.n_states)
                                      if s not in set(goals)], dtype=np.int64)
        self._collected: int | None = None
        self._background = self._draw_background()
        self._cache: dict[tuple[int, int | None], np.ndarray] = {}

    # --- dynamics (the one definition the exact model reads) ------------------------------
    def terminal_goal(self, state: int, action: int) -> int:
        if action == COLLECT:
            return self._goal_number.get(int(state), -1)
        return -1

    def transition(self, state: int, action: int) -> list[tuple[float, int]]:
        if action == COLLECT:
            return [(1.0, int(state))]
        return [(1.0, self.world.move(self.world.cells[state], MOVES[action]))]

    def config(self) -> dict:
        from neatcomp.envs.fourrooms import reward_name

        return {"env": "boxman", "reward": reward_name(self.reward_spec),
                "max_steps": self.max_steps}

    # --- episode bookkeeping for the terminal picture -------------------------------------
    def reset(self, *, seed=None, options=None):
        self._collected = None
        return super().reset(seed=seed, options=options)

    def step(self, action):
        goal = self.terminal_goal(self.state, int(action)) if self.action_space.contains(
            action) else -1
        obs, r, term, trunc, info = super().step(action)
        if term:
            self._collected = goal
            obs = self._observation()
        return obs, r, term, trunc, info

    # --- pictures -------------------------------------------------------------------------
    def _draw_background(self) -> np.ndarray:
        img = np.zeros((IMAGE_PX, IMAGE_PX, 3), np.uint8)
        img[:] = RGB["border"]
        H, W = self.world.shape
        for r in range(H):
            for c in range(W):
                y, x = 2 + r * CELL_PX, 2 + c * CELL_PX
                img[y:y + CELL_PX, x:x + CELL_PX] = RGB["wall"] if self.world.wall[r, c] \
                    else RGB["floor"]
        return img

    def draw(self, state: int, collected: int | None = None) -> np.ndarray:
        """The (84, 84, 3) image of the agent on ``state``; ``collected`` is left out."""
        key = (int(state), collected)
        hit = self._cache.get(key)
        if hit is not None:
            return hit.copy()
        img = self._background.copy()
        for k, (_, colour, shape, (r, c)) in enumerate(OBJECTS):
            if k == collected:
                continue
            y, x = 2 + r * CELL_PX, 2 + c * CELL_PX
            patch = img[y:y + CELL_PX, x:x + CELL_PX]
            patch[_shape_mask(shape, CELL_PX)] = RGB[colour]
        r, c = self.world.cells[state]
        y, x = 2 + r * CELL_PX, 2 + c * CELL_PX
        img[y + 2:y + 6, x + 2:x + 6] = RGB["agent"]
        self._cache[key] = img
        return img.copy()

    def _observation(self):
        return self.draw(self.state, self._collected)

    def render(self):
        if self.render_mode == "ansi":
            return self.world.ansi(self.state, self.goals, self.task)
        return self._observation()

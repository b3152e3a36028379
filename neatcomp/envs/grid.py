"""Shared pieces of the grid environments: layout parsing and the goal-task episode logic.

Both Four Rooms and Boxman are "move on a grid, end the episode with one special action on
a goal cell" MDPs. :class:`GridTaskEnv` holds that episode logic once; a subclass supplies
:meth:`terminal_goal` and :meth:`transition`, from which both :meth:`step` samples and
:func:`neatcomp.mdp.tabular_model` builds the exact model.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np


class GridWorld:
    """A layout of ``#`` walls and free cells; state index = row-major rank of a free cell."""

    def __init__(self, rows: tuple[str, ...]):
        if len({len(r) for r in rows}) != 1:
            raise ValueError("layout rows must all have the same length")
        self.rows = tuple(rows)
        self.shape = (len(rows), len(rows[0]))
        self.wall = np.array([[ch == "#" for ch in r] for r in rows], dtype=bool)
        self.cells: list[tuple[int, int]] = [
            (int(i), int(j)) for i, j in zip(*np.nonzero(~self.wall), strict=True)
        ]
        self._index = {c: k for k, c in enumerate(self.cells)}
        self.n_states = len(self.cells)

    def state_of(self, cell: tuple[int, int]) -> int:
        if cell not in self._index:
            raise ValueError(f"cell {cell} is a wall or outside the grid")
        return self._index[cell]

    def move(self, cell: tuple[int, int], delta: tuple[int, int]) -> int:
        """State reached by moving from ``cell`` by ``delta``; a wall leaves the agent put."""
        r, c = cell[0] + delta[0], cell[1] + delta[1]
        if not (0 <= r < self.shape[0] and 0 <= c < self.shape[1]) or self.wall[r, c]:
            return self._index[cell]
        return self._index[(r, c)]

    def ansi(self, state: int, goals, task) -> str:
        grid = [list(r) for r in self.rows]
        for k, g in enumerate(goals):
            i, j = self.cells[g]
            grid[i][j] = "G" if k in task else "g"
        i, j = self.cells[state]
        grid[i][j] = "A"
        return "\n".join("".join(r) for r in grid) + "\n"

    def rgb(self, state: int, goals, task, cell_px: int = 16) -> np.ndarray:
        """(H*cell_px, W*cell_px, 3) uint8 picture: walls, desired/undesired goals, agent."""
        img = np.where(self.wall[..., None], np.uint8(60), np.uint8(235)).astype(np.uint8)
        img = np.repeat(img, 3, axis=2)
        for k, g in enumerate(goals):
            i, j = self.cells[g]
            img[i, j] = (60, 180, 75) if k in task else (170, 220, 170)
        img = np.kron(img, np.ones((cell_px, cell_px, 1), dtype=np.uint8))
        i, j = self.cells[state]
        yy, xx = np.mgrid[0:cell_px, 0:cell_px]
        centre = cell_px / 2 - 0.5
        disk = (yy - centre) ** 2 + (xx - centre) ** 2 <= (cell_px * 0.35) ** 2
        patch = img[i * cell_px:(i + 1) * cell_px, j * cell_px:(j + 1) * cell_px]
        patch[disk] = (40, 90, 220)
        return img


class GridTaskEnv(gym.Env):
    """Episode logic shared by the goal-reaching grid environments (spec S13).

    Subclasses set ``reward_spec`` (a :class:`neatcomp.envs.fourrooms.Reward`),
    ``start_states`` and implement :meth:`terminal_goal`, :meth:`transition` and
    :meth:`_observation`.
    """

    def __init__(self, n_states: int, n_actions: int, goals, max_steps: int,
                 render_mode: str | None = None):
        self.n_states = n_states
        self.n_actions = n_actions
        self.goals = np.asarray(goals, dtype=np.int64)
        self._goal_number = {int(g): k for k, g in enumerate(self.goals)}
        self.max_steps = max_steps
        self.render_mode = render_mode
        self.task: frozenset[int] = frozenset(range(len(self.goals)))
        self.state = 0
        self.steps = 0

    # Subclass hooks ------------------------------------------------------------------
    def terminal_goal(self, state: int, action: int) -> int:  # pragma: no cover - abstract
        raise NotImplementedError

    def transition(self, state: int, action: int) -> list[tuple[float, int]]:  # pragma: no cover
        raise NotImplementedError

    def _observation(self):  # pragma: no cover - abstract
        raise NotImplementedError

    # Task handling ---------------------------------------------------------------------
    def set_task(self, task) -> None:
        """Desired goals, as 0-based goal numbers."""
        try:
            numbers = [int(g) for g in task]
        except TypeError as err:
            raise ValueError(f"task: expected a list of goal numbers, got {task!r}") from err
        bad = [g for g in numbers if not 0 <= g < len(self.goals)]
        if bad or any(float(g) != float(x) for g, x in zip(numbers, task, strict=True)):
            raise ValueError(f"task: goal numbers must be integers in 0..{len(self.goals) - 1}, "
                             f"got {list(task)!r}")
        self.task = frozenset(numbers)

    def goal_reward(self, goal: int) -> float:
        return self.reward_spec.desired if goal in self.task else self.reward_spec.undesired

    # Gymnasium API ---------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        options = options or {}
        unknown = set(options) - {"start", "task"}
        if unknown:
            raise ValueError(f"reset options: unknown keys {sorted(unknown)}; allowed: start, task")
        if options.get("task") is not None:
            self.set_task(options["task"])
        start = options.get("start")
        if start is None:
            self.state = int(self.np_random.choice(self.start_states))
        else:
            if not isinstance(start, (int, np.integer)) or int(start) not in set(
                    self.start_states.tolist()):
                raise ValueError(f"start: {start!r} is not a valid start state index")
            self.state = int(start)
        self.steps = 0
        return self._observation(), {"state": self.state}

    def step(self, action):
        if not self.action_space.contains(action):
            raise ValueError(f"action: {action!r} not in {self.action_space}")
        action = int(action)
        goal = self.terminal_goal(self.state, action)
        terminated = goal >= 0
        if terminated:
            reward = self.goal_reward(goal)
        else:
            dist = self.transition(self.state, action)
            if len(dist) == 1:
                self.state = dist[0][1]
            else:
                probs = np.array([p for p, _ in dist])
                k = self.np_random.choice(len(dist), p=probs / probs.sum())
                self.state = dist[k][1]
            reward = self.reward_spec.step
        self.steps += 1
        truncated = (not terminated) and self.steps >= self.max_steps
        info = {"state": self.state}
        if terminated or truncated:
            info["success"] = bool(terminated and goal in self.task)
            info["goal"] = int(goal)
        return self._observation(), float(reward), terminated, truncated, info

"""Gymnasium environments of neatcomp (spec S1, S9, S13)."""

import gymnasium as gym

from neatcomp.envs.boxman import BoxmanEnv
from neatcomp.envs.fourrooms import FourRoomsEnv

__all__ = ["FourRoomsEnv", "BoxmanEnv", "register_envs", "make_env"]


def make_env(config: dict):
    """Build an environment from its ``config()`` dict (as stored in WVF metadata)."""
    config = dict(config)
    kind = config.pop("env", "fourrooms")
    if kind == "fourrooms":
        return FourRoomsEnv(**config)
    if kind == "boxman":
        return BoxmanEnv(**config)
    raise ValueError(f"env: unknown environment {kind!r}; allowed: ['fourrooms', 'boxman']")


def register_envs() -> None:
    """Register ``neatcomp/FourRooms-v0`` and ``neatcomp/Boxman-v0`` (idempotent)."""
    if "neatcomp/FourRooms-v0" not in gym.registry:
        gym.register(id="neatcomp/FourRooms-v0", entry_point="neatcomp.envs.fourrooms:FourRoomsEnv")
    if "neatcomp/Boxman-v0" not in gym.registry:
        gym.register(id="neatcomp/Boxman-v0", entry_point="neatcomp.envs.boxman:BoxmanEnv")

"""Stage wvf_ENV@LEVEL: the Q-learned WVF sets of one optimality level, one per seed (spec S3)."""

from __future__ import annotations

import json

from neatcomp.envs import make_env
from neatcomp.wvf.protocol import train_at_optimality
from stages.common import fresh_dir, main
from stages.paths import convergence_path, wvf_level_dir, wvf_path


def run(params, env: str, level: float, seed: int):
    """One seed's WVF set at ``level`` of the env's convergence count N."""
    n = int(json.loads(convergence_path(env).read_text())["n"])
    wvf = train_at_optimality(make_env(params.env_config(env)), level, n, seed,
                              params.wvf_learner)
    wvf.save(wvf_path(env, level, seed))
    return wvf


def stage(params, env: str, level: float) -> None:
    fresh_dir(wvf_level_dir(env, level))
    for seed in params.wvf_grid(env).seeds:
        run(params, env, level, seed)


if __name__ == "__main__":
    main(stage, env=str, level=float)

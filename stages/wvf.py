"""Stage wvf_ENV@LEVEL: the Q-learned WVF sets of one optimality level, one per seed (spec S3)."""

from __future__ import annotations

import json

from neatcomp.envs import make_env
from neatcomp.mdp import tabular_model
from neatcomp.tasks import desired_matrix, pairwise_base_tasks
from neatcomp.wvf.defaults import qlearning_defaults
from neatcomp.wvf.tabular import train_wvf_set
from stages.common import main
from stages.paths import convergence_path, wvf_path


def run(params, env: str, level: float, seed: int):
    """One seed's WVF set at ``level`` of the env's convergence count N."""
    cfg = params.env_config(env)
    env_obj = make_env(cfg)
    model = tabular_model(env_obj)
    base = desired_matrix(pairwise_base_tasks(model.n_goals), model.n_goals, bounds=False)
    n = int(json.loads(convergence_path(env).read_text())["n"])
    episodes = max(1, round(float(level) * n))
    wvf = train_wvf_set(model, base, episodes, int(seed), qlearning_defaults(cfg["slip"]),
                        extra_meta={"env": env_obj.config(), "optimality": float(level),
                                    "convergence_episodes": n, "source": "q-learning"})
    wvf.save(wvf_path(env, level, seed))
    return wvf


def stage(params, env: str, level: float) -> None:
    for seed in params.wvf[env]["seeds"]:
        run(params, env, level, seed)


if __name__ == "__main__":
    main(stage, env=str, level=float)

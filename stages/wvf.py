"""Stage: one tabular WVF set at an optimality level and seed (spec S3)."""

from __future__ import annotations

import argparse
import json

from neatcomp.envs import make_env
from neatcomp.mdp import tabular_model
from neatcomp.tasks import desired_matrix, pairwise_base_tasks
from neatcomp.wvf.defaults import qlearning_defaults
from neatcomp.wvf.tabular import train_wvf_set
from stages.common import env_config, load_params


def run(params: dict, env: str, level: float, seed: int, convergence: str, out: str):
    cfg = env_config(params, env)
    if not 0.0 < float(level) <= 1.0:
        raise SystemExit(f"wvf.levels: {level!r} is not in (0, 1]")
    env_obj = make_env(cfg)
    model = tabular_model(env_obj)
    base = desired_matrix(pairwise_base_tasks(model.n_goals), model.n_goals, bounds=False)
    with open(convergence) as f:
        n = int(json.load(f)["n"])
    episodes = max(1, round(float(level) * n))
    wvf = train_wvf_set(model, base, episodes, int(seed), qlearning_defaults(cfg["slip"]),
                        extra_meta={"env": env_obj.config(), "optimality": float(level),
                                    "convergence_episodes": n})
    wvf.save(out)
    return wvf


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--env", required=True)
    parser.add_argument("--level", type=float, required=True)
    parser.add_argument("--seed", type=int, required=True)
    parser.add_argument("--convergence", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    run(load_params(), args.env, args.level, args.seed, args.convergence, args.out)


if __name__ == "__main__":
    main()

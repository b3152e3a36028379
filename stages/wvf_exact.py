"""Stage wvf_exact@ENV: the optimal WVF set of an env config by value iteration."""

from __future__ import annotations

from neatcomp.envs import make_env
from neatcomp.mdp import tabular_model, value_iteration_wvf
from neatcomp.tasks import desired_matrix, pairwise_base_tasks
from neatcomp.wvf import WVFSet
from neatcomp.wvf.tabular import quality
from stages.common import main
from stages.paths import exact_wvf_path


def run(params, env: str) -> WVFSet:
    env_obj = make_env(params.env_config(env))
    model = tabular_model(env_obj)
    desired = desired_matrix(pairwise_base_tasks(model.n_goals), model.n_goals)
    q = value_iteration_wvf(model, desired)
    wvf = WVFSet(q, desired, model.goals, {"env": env_obj.config(), "optimality": 1.0,
                                           "source": "value-iteration",
                                           "quality": quality(model, q, desired)})
    wvf.save(exact_wvf_path(env))
    return wvf


if __name__ == "__main__":
    main(run, env=str)

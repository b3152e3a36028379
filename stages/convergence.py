"""Stage convergence@ENV: the convergence count N of one env config (spec S3)."""

from __future__ import annotations

from neatcomp.envs import make_env
from neatcomp.mdp import tabular_model
from neatcomp.tasks import desired_matrix, pairwise_base_tasks
from neatcomp.wvf.defaults import qlearning_defaults, tolerance_default
from neatcomp.wvf.tabular import convergence_rng, measure_convergence
from stages.common import main, write_json
from stages.paths import convergence_path


def run(params, env: str) -> dict:
    cfg = params.env_config(env)
    model = tabular_model(make_env(cfg))
    base = desired_matrix(pairwise_base_tasks(model.n_goals), model.n_goals, bounds=False)
    conv_p = params.convergence
    rng = convergence_rng(conv_p["seed"])
    conv = measure_convergence(model, base, int(conv_p["max_episodes"][env]),
                               int(conv_p["eval_every"][env]), rng,
                               qlearning_defaults(cfg["slip"]), tolerance_default(cfg["slip"]))
    if conv.n < 0:
        raise SystemExit(f"convergence.max_episodes.{env}: some base task did not converge "
                         "within the budget; raise it")
    result = {"env": cfg, **conv.to_dict()}
    write_json(convergence_path(env), result)
    return result


if __name__ == "__main__":
    main(run, env=str)

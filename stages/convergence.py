"""Stage convergence@ENV: the convergence count N of one env config (spec S3), by its WVF
grid's definition of N (``wvf.ENV.convergence``, else ``wvf.convergence``)."""

from __future__ import annotations

from neatcomp.envs import make_env
from neatcomp.wvf.protocol import convergence_count
from stages.common import main, write_json
from stages.paths import convergence_path


def run(params, env: str) -> dict:
    cfg = params.env_config(env)
    conv_p = params.convergence
    definition, value_tolerance = params.grid_convergence(env)
    conv = convergence_count(make_env(cfg), conv_p.max_episodes[env], conv_p.eval_every[env],
                             conv_p.seed, params.wvf_learner, definition, value_tolerance)
    if conv.n < 0:
        raise SystemExit(f"convergence.max_episodes.{env}: N ({definition} convergence) was "
                         "not reached within the budget; raise it")
    result = {"env": cfg, "learner": params.wvf_learner, **conv.to_dict()}
    write_json(convergence_path(env), result)
    return result


if __name__ == "__main__":
    main(run, env=str)

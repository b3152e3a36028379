"""Stage wvf_optimal@ENV: the "optimal" WVF sets of an env config, one per seed of
``wvf.optimal_seeds``: the exact set (value iteration) for every seed, or Q-learned sets
trained to convergence with the WVF learner (``wvf.optimal_wvfs``, issue 16)."""

from __future__ import annotations

from neatcomp.envs import make_env
from neatcomp.wvf import WVFSet
from neatcomp.wvf.protocol import converged_sets, definition_under, exact_set
from stages.common import fresh_dir, main, write_json
from stages.paths import optimal_wvf_dir, optimal_wvf_path


def sets(params, env: str, env_obj) -> tuple[list[WVFSet], dict | None]:
    """The optimal sets of ``env``, one per seed, and the convergence record of learned
    ones (None for exact sets)."""
    seeds = params.wvf_optimal_seeds
    if params.wvf_optimal == "exact":
        wvf = exact_set(env_obj)
        return [WVFSet(wvf.q, wvf.desired, wvf.goals, {**wvf.meta, "seed": seed})
                for seed in seeds], None
    definition, tolerance = params.wvf_convergence
    budget = params.convergence
    conv, learned = converged_sets(env_obj, seeds, params.wvf_learner, definition,
                                   budget.max_episodes[env], budget.eval_every[env],
                                   budget.seed, tolerance)
    if not learned:
        slip = env_obj.unwrapped.config()["slip"]
        raise SystemExit(f"convergence.max_episodes.{env}: N ({definition_under(definition, slip)}"
                         " convergence) was not reached within the budget; raise it, or "
                         "choose another wvf.convergence or wvf.learner")
    return learned, {"env": env_obj.unwrapped.config(), "learner": params.wvf_learner,
                     **conv.to_dict()}


def run(params, env: str) -> None:
    env_obj = make_env(params.env_config(env))
    made, record = sets(params, env, env_obj)
    out = fresh_dir(optimal_wvf_dir(env))  # only once they are made: a failure writes nothing
    out.mkdir(parents=True)
    if record is not None:
        write_json(out / "convergence.json", record)
    for seed, wvf in zip(params.wvf_optimal_seeds, made, strict=True):
        wvf.save(optimal_wvf_path(env, seed))


if __name__ == "__main__":
    main(run, env=str)

"""Stage boxman_convergence: the convergence count N of the Boxman DQN in steps (S3, S9)."""

from __future__ import annotations

from neatcomp.envs.boxman import BoxmanEnv, base_desired
from neatcomp.mdp import tabular_model
from neatcomp.wvf.deep import measure_deep_convergence, render_table
from stages.common import main, write_json
from stages.paths import convergence_path


def run(params) -> dict:
    box = params.boxman
    c, dqn = box.convergence, box.dqn
    env = BoxmanEnv()
    model = tabular_model(env)
    conv = measure_deep_convergence(model, render_table(env), base_desired(), c.max_steps,
                                    c.eval_every, c.seed, dqn, c.tolerance, progress=True)
    converged = conv.n >= 0
    if not converged and c.if_not_converged == "error":
        raise SystemExit("boxman.convergence.max_steps: some base task did not converge "
                         "within the budget; raise it")
    result = {"env": env.config(), "converged": converged,
              "n_steps": conv.n if converged else c.max_steps, "tolerance": c.tolerance,
              "dqn": dqn.to_dict(), **conv.to_dict()}
    write_json(convergence_path("boxman"), result)
    return result


if __name__ == "__main__":
    main(run)

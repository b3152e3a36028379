"""Stage protocol_study@LEARNER-DEFINITION: one (learner, N definition) of F14's protocol study
(issue 16): N of the study's env, then the fixed AND, OR and NOT on the Q-learned sets at
each level of that N, per seed, and which of the thesis' facts they show."""

from __future__ import annotations

import pandas as pd

from neatcomp.envs import make_env
from neatcomp.mdp import tabular_model
from neatcomp.wvf.protocol import protocol_facts, protocol_study
from stages.common import fresh_dir, main, write_json, write_text
from stages.paths import protocol_dir

COLUMNS = ["learner", "definition", "n", "seed", "level", "task", "mean_return", "optimum",
           "optimal_fraction", "score"]


def run(params, learner: str, definition: str) -> dict:
    ps = params.protocol_study
    cfg = params.env_config(ps.env)
    conv, rows = protocol_study(tabular_model(make_env(cfg)), cfg["slip"], learner, definition,
                                ps.levels, ps.seeds, ps.max_episodes, ps.eval_every,
                                params.convergence.seed, params.wvf_value_tolerance)
    out = fresh_dir(protocol_dir(f"{learner}-{definition}"))
    out.mkdir(parents=True)
    table = pd.DataFrame([{"learner": learner, "definition": definition, "n": conv.n, **r}
                          for r in rows], columns=COLUMNS)
    write_text(out / "rows.csv", table.to_csv(index=False))
    summary = {"learner": learner, "definition": definition, "env": cfg, "n": conv.n,
               "max_episodes": ps.max_episodes, "facts": protocol_facts(rows),
               "convergence": conv.to_dict()}
    write_json(out / "summary.json", summary)
    return summary


if __name__ == "__main__":
    main(run, learner=str, definition=str)

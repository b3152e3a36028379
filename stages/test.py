"""Stage test_EXP@SETTING: every operator of each run on the same test episodes (S6).

Operators: fixed; learned (the validation choice of the run's NEAT folder); and, for AND / OR
where the experiment asks, each approximation at the alpha of the grid that scores best on
the same validation episodes the run's genomes were chosen on (never the test episodes).
Writes one tidy CSV per run (plus the chosen alphas as rows of metric ``alpha``).
"""

from __future__ import annotations

import pandas as pd

from neatcomp.evaluate import TIDY_COLUMNS, run_testing_phase
from neatcomp.operators import fixed_operator
from neatcomp.operators.approx import APPROXIMATIONS, approximation, select_alpha_on_validation
from neatcomp.operators.registry import parse_operator
from neatcomp.wvf.store import load_with_model
from stages.common import experiment_wvf_path, fresh_dir, main, parse_setting, write_text
from stages.paths import operator_dir, test_csv, test_dir


def run(params, experiment: str, setting, run_id: int) -> pd.DataFrame:
    exp = params.experiments[experiment]
    wvf, model = load_with_model(experiment_wvf_path(params, experiment, setting, run_id))
    rows = []
    for comp in exp.compositions:
        comps = wvf.compositions(comp)
        ops = {"fixed": fixed_operator(comp),
               "learned": parse_operator(str(operator_dir(experiment, setting, comp, run_id)),
                                         comp)}
        alphas = {}
        if exp.approximations and comp in ("and", "or"):
            for name in APPROXIMATIONS:
                alphas[name], _ = select_alpha_on_validation(
                    model, wvf.q, comps, wvf.bounds, name,
                    n_episodes=params.testing.validation_episodes, seed=run_id,
                    metric=exp.fitness)
                ops[name] = approximation(name, alphas[name])
        rows += run_testing_phase(model, wvf.q, comps, wvf.bounds, ops, seed=run_id,
                                  n_episodes=params.testing.episodes, experiment=experiment,
                                  setting=str(setting), run=run_id)
        rows += [{"experiment": experiment, "setting": str(setting), "operator": name,
                  "composition": comp, "run": run_id, "metric": "alpha", "value": a}
                 for name, a in alphas.items()]
    df = pd.DataFrame(rows, columns=list(TIDY_COLUMNS))
    write_text(test_csv(experiment, setting, run_id), df.to_csv(index=False))
    return df


def stage(params, experiment: str, setting: str) -> None:
    value = parse_setting(params, experiment, setting)
    fresh_dir(test_dir(experiment, value))
    for run_id in params.experiments[experiment].runs:
        run(params, experiment, value, run_id)


if __name__ == "__main__":
    main(stage, experiment=str, setting=str)

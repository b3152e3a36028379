"""Stage pool_boxman@SETTING: the thesis' pooled view of Boxman (F11): "10 operators from 3
NEAT runs". Per composition, the ``experiments.boxman.pool`` stored genomes with the best
validation scores over all runs (never test scores) are each tested on their own run's WVF
set and test episodes; the fixed operator's value of that run is its pair. Writes one tidy
CSV per pooled operator k (run = k), experiment ``boxman_pool``."""

from __future__ import annotations

import pandas as pd

from neatcomp.evaluate import TIDY_COLUMNS, run_testing_phase
from neatcomp.operators import fixed_operator
from neatcomp.operators.registry import learned_candidates
from neatcomp.runfolder import run_selection
from neatcomp.wvf.store import load_with_model
from stages.common import experiment_wvf_path, fresh_dir, main, parse_setting, write_text
from stages.paths import POOL, operator_dir, test_csv, test_dir


def run(params, setting) -> list[pd.DataFrame]:
    exp = params.experiments["boxman"]
    size = exp.pool or 10
    rows = {k: [] for k in range(size)}
    sets = {r: load_with_model(experiment_wvf_path(params, "boxman", setting, r))
            for r in exp.runs}
    for comp in exp.compositions:
        genomes = {r: dict(learned_candidates(operator_dir("boxman", setting, comp, r)))
                   for r in exp.runs}
        ranked = []
        for r in exp.runs:
            sel = run_selection(operator_dir("boxman", setting, comp, r), list(genomes[r]))
            ranked += [(-score, r, name) for name, score in sel["scores"].items()]
        ranked.sort()
        for k, (_, r, name) in enumerate(ranked[:size]):
            wvf, model = sets[r]
            out = run_testing_phase(model, wvf.q, wvf.compositions(comp), wvf.bounds,
                                    {"fixed": fixed_operator(comp), "learned": genomes[r][name]},
                                    seed=r,
                                    n_episodes=params.testing.episodes,
                                    experiment=POOL, setting=str(setting), run=k)
            rows[k] += out + [{"experiment": POOL, "setting": str(setting),
                               "operator": "learned", "composition": comp, "run": k,
                               "metric": "source_run", "value": r}]
    frames = []
    for k, rs in rows.items():
        df = pd.DataFrame(rs, columns=list(TIDY_COLUMNS))
        write_text(test_csv(POOL, setting, k), df.to_csv(index=False))
        frames.append(df)
    return frames


def stage(params, setting: str) -> None:
    value = parse_setting(params, "boxman", setting)
    fresh_dir(test_dir(POOL, value))
    run(params, value)


if __name__ == "__main__":
    main(stage, setting=str)

"""Stage operator_EXP@SETTING-COMPOSITION-RUN: one NEAT run (thesis Algorithm 2, spec S5).

Run r learns on the WVF set of seed r (or the exact set) with NEAT seed r.
"""

from __future__ import annotations

from neatcomp.evolve import learn_operator
from neatcomp.wvf.store import load_with_model
from stages.common import experiment_wvf_path, fresh_dir, main, parse_setting
from stages.paths import operator_dir


def learn(params, experiment: str, setting, composition: str, run_id: int) -> dict:
    exp = params.experiments[experiment]
    path = experiment_wvf_path(params, experiment, setting, run_id)
    wvf, model = load_with_model(path)
    neat_params, episodes = params.neat_for(experiment)
    meta = {"experiment": experiment, "setting": setting, "run": run_id, "wvf": str(path),
            "env": wvf.meta.get("env")}
    return learn_operator(wvf, model, composition, neat_params, run_id,
                          operator_dir(experiment, setting, composition, run_id),
                          episodes=episodes, fitness=exp.fitness,
                          sampling=params.sampling_for(experiment, setting),
                          n_jobs=params.n_jobs,
                          validation_episodes=params.testing.validation_episodes, meta=meta)


def stage(params, experiment: str, setting: str, composition: str, run: int) -> dict:
    value = parse_setting(params, experiment, setting)
    fresh_dir(operator_dir(experiment, value, composition, run))
    return learn(params, experiment, value, composition, run)


if __name__ == "__main__":
    main(stage, experiment=str, setting=str, composition=str, run=int)

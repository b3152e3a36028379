"""Stage fitness_curve: one NEAT run on optimal 9x9 WVFs (exact or converged, see
``wvf.optimal_wvfs``) whose history is figure F2 (thesis Fig 4.3) and whose operator feeds
F3 (symbolic fit) and F13 (network diagram)."""

from __future__ import annotations

from neatcomp.evolve import learn_operator
from neatcomp.wvf.store import load_with_model
from stages.common import fitness_curve_wvf_path, main
from stages.paths import fitness_curve_dir


def run(params) -> dict:
    fc = params.fitness_curve
    path = fitness_curve_wvf_path(params)
    wvf, model = load_with_model(path)
    neat, episodes = params.fitness_curve_neat()
    return learn_operator(wvf, model, fc.composition, neat, fc.seed, fitness_curve_dir(),
                          episodes=episodes, sampling=params.neat_sampling,
                          n_jobs=params.n_jobs,
                          validation_episodes=params.testing.validation_episodes,
                          meta={"wvf": str(path), "env": wvf.meta.get("env")})


if __name__ == "__main__":
    main(run)

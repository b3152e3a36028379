"""Stage fitness_curve: one NEAT run on exact 9x9 WVFs whose history is figure F2 (thesis
Fig 4.3) and whose operator feeds F3 (symbolic fit) and F13 (network diagram)."""

from __future__ import annotations

from dataclasses import replace

from neatcomp.evolve import learn_and_save
from neatcomp.fitness import OperatorProblem
from neatcomp.wvf.store import load_with_model
from stages.common import RESULTS, exact_wvf_path, load_params


def run(params) -> dict:
    fc = params.fitness_curve
    path = exact_wvf_path(fc["env"])
    wvf, model = load_with_model(path)
    problem = OperatorProblem(model, wvf.q, wvf.compositions(fc["composition"]), wvf.bounds,
                              fc["composition"], fitness="return",
                              sampling=params.neat_sampling, episodes=fc["episodes"],
                              seed=fc["seed"])
    neat = replace(params.neat, population=fc["population"], generations=fc["generations"])
    return learn_and_save(problem, neat, fc["seed"], RESULTS / "fitness_curve",
                          n_jobs=params.neat_jobs,
                          validation_episodes=params.testing["validation_episodes"],
                          meta={"wvf": str(path), "env": wvf.meta.get("env")})


if __name__ == "__main__":
    run(load_params())

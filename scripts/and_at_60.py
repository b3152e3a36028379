"""Issue 3 measurement: 9x9 at 60% optimality, AND, 5 seeds: learned (NEAT 150 x 300 x 25) vs
min vs the approximations on 10,000 test episodes per seed. Run: python scripts/and_at_60.py"""

import json
import tempfile
import time

import numpy as np

from neatcomp.envs.fourrooms import FourRoomsEnv
from neatcomp.evaluate import (
    draw_episodes,
    evaluate_on,
    optimal_episode_returns,
    select_on_validation,
)
from neatcomp.evolve import NEATParams, run_neat
from neatcomp.fitness import OperatorProblem
from neatcomp.mdp import tabular_model
from neatcomp.operators import fixed_operator
from neatcomp.operators.approx import APPROXIMATIONS, approximation, select_alpha
from neatcomp.operators.genome import compile_genome
from neatcomp.stats import mean_ci
from neatcomp.tasks import desired_matrix, pairwise_base_tasks
from neatcomp.wvf.defaults import DETERMINISTIC
from neatcomp.wvf.tabular import convergence_rng, measure_convergence, train_wvf_set

m = tabular_model(FourRoomsEnv(layout="9x9"))
base = desired_matrix(pairwise_base_tasks(4), 4, bounds=False)
N = measure_convergence(
    m, base, 10000, 50, convergence_rng(0), DETERMINISTIC
).n
print("N", N, flush=True)
rows = []
tmp = tempfile.mkdtemp()
for seed in range(5):
    w = train_wvf_set(m, base, round(0.6 * N), seed, DETERMINISTIC)
    comps = w.compositions("and")
    prob = OperatorProblem(m, w.q, comps, w.bounds, "and", episodes=25, seed=seed)
    t = time.time()
    r = run_neat(
        prob,
        NEATParams(population=150, generations=300),
        seed=seed,
        config_path=f"{tmp}/c{seed}.ini",
    )
    cands = [
        (f"best_{i:02d}", compile_genome(g, r.config))
        for i, (k, f, gen, g) in enumerate(r.hall_of_fame)
    ] + [("final_best", compile_genome(r.final_best[3], r.config))]
    chosen, _ = select_on_validation(m, w.q, comps, w.bounds, cands, 1000, seed)
    eps, uni = draw_episodes(m, len(comps), 10000, seed, 2)
    res = {
        "seed": seed,
        "neat_s": round(time.time() - t, 1),
        "learned": evaluate_on(
            m, w.q, comps, dict(cands)[chosen], w.bounds, eps, uni
        ).returns.mean(),
        "min": evaluate_on(m, w.q, comps, fixed_operator("and"), w.bounds, eps, uni).returns.mean(),
        "optimum": optimal_episode_returns(m, comps, eps).mean(),
        "quality": float(np.mean(w.meta["quality"]["quality"][:6])),
    }
    for name in APPROXIMATIONS:
        a, _ = select_alpha(prob, name)
        res[name] = evaluate_on(
            m, w.q, comps, approximation(name, a), w.bounds, eps, uni
        ).returns.mean()
        res[name + "_alpha"] = a
    rows.append(res)
    print(json.dumps(res), flush=True)
for k in ["learned", "min", "boltzmann", "logsumexp", "mellowmax", "optimum"]:
    print(k, mean_ci([r[k] for r in rows]))

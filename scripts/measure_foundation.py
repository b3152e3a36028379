"""Issue 2 measurements: N per env config, wall time of full sets at 100%, quality per level.
Run: python scripts/measure_foundation.py"""

import time

import numpy as np

from neatcomp.envs.fourrooms import FourRoomsEnv
from neatcomp.mdp import tabular_model
from neatcomp.tasks import desired_matrix, pairwise_base_tasks
from neatcomp.wvf.defaults import qlearning_defaults, tolerance_default
from neatcomp.wvf.tabular import convergence_rng, measure_convergence, train_wvf_set

out = {}


def N(layout, slip, budget, every):
    m = tabular_model(FourRoomsEnv(layout=layout, slip=slip))
    base = desired_matrix(pairwise_base_tasks(m.n_goals), m.n_goals, bounds=False)
    t = time.time()
    c = measure_convergence(
        m,
        base,
        budget,
        every,
        convergence_rng(0),
        qlearning_defaults(slip),
        tolerance_default(slip),
    )
    return m, base, c.n, time.time() - t


m9, b9, n9, t = N("9x9", 0, 10000, 50)
print("N 9x9", n9, f"{t:.1f}s")
m13, b13, n13, t = N("13x13", 0, 40000, 500)
print("N 13x13", n13, f"{t:.1f}s")
for slip in [0.05, 0.1, 0.15, 0.2, 0.25]:
    _, _, n, t = N("9x9", slip, 10000, 50)
    print("N 9x9 slip", slip, n, f"{t:.1f}s")
t = time.time()
w = train_wvf_set(m9, b9, n9, 0, qlearning_defaults(0))
print("train full 9x9 set at 100%", f"{time.time() - t:.2f}s")
t = time.time()
w = train_wvf_set(m13, b13, n13, 0, qlearning_defaults(0))
print("train full 13x13 set at 100%", f"{time.time() - t:.2f}s")
for p in [0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0]:
    qs = []
    rr = []
    for seed in range(5):
        w = train_wvf_set(m9, b9, round(p * n9), seed, qlearning_defaults(0))
        qs.append(np.mean(w.meta["quality"]["quality"][:6]))
        rr.append(np.mean(w.meta["quality"]["return"][:6]))
    print(
        f"quality 9x9 {int(p * 100)}%: {np.mean(qs):.3f} (seeds {np.round(qs, 3).tolist()}), "
        f"mean return {np.mean(rr):.3f} vs optimum "
        f"{np.mean(w.meta['quality']['optimal_return'][:6]):.3f}"
    )

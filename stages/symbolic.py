"""Stage symbolic: gplearn fit of the fitness-curve run's learned AND (thesis §4.5, S8)."""

from __future__ import annotations

import numpy as np

from neatcomp.operators.registry import parse_operator
from neatcomp.symbolic import fit_operator
from neatcomp.wvf.store import load_with_model
from stages.common import fitness_curve_wvf_path, main, write_json
from stages.paths import fitness_curve_dir, symbolic_json


def run(params) -> dict:
    fc, sym = params.fitness_curve, params.symbolic
    wvf, _ = load_with_model(fitness_curve_wvf_path(params))
    op = parse_operator(str(fitness_curve_dir()), fc.composition)
    # The grid spans the Q-values the operator meets: those of the base tasks, without the
    # extended-reward penalty rows, which dominate the range but never win an argmax.
    q = wvf.q[wvf.base]
    q = q[q > float(np.min(q))]
    fit = fit_operator(op, q, n_inputs=2, points=sym.points, seed=sym.seed,
                       population=sym.population, generations=sym.generations)
    out = {"expression": fit.expression, "r2": fit.r2, "linear_r2": fit.linear_r2,
           "linear_coef": list(fit.linear_coef), "grid_min": float(fit.grid[0][0]),
           "grid_max": float(fit.grid[0][-1]), "points": sym.points,
           "thesis_expression": "min(2.274*y, 2.771*x - 0.565*y)"}
    write_json(symbolic_json(), out)
    return out


if __name__ == "__main__":
    main(run)

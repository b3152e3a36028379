"""Stage symbolic: gplearn fits of learned AND operators on optimal WVFs (thesis §4.5, S8).

The fitness-curve run's operator (F2's run; F3 draws its fit), and, for C4.5's verdict,
every run's learned AND of experiment SYMBOLIC_RUNS at its 100% level: the thesis fitted one
operator, and one fit can go either way (the two stored scales disagreed).
"""

from __future__ import annotations

import numpy as np

from neatcomp.operators.registry import parse_operator
from neatcomp.symbolic import fit_operator, min_based
from neatcomp.wvf.store import load_with_model
from stages.common import experiment_wvf_path, fitness_curve_wvf_path, main, write_json
from stages.paths import fitness_curve_dir, operator_dir, symbolic_json
from stages.pipeline import SYMBOLIC_RUNS


def _fit(params, wvf, op) -> dict:
    sym = params.symbolic
    # The grid spans the Q-values the operator meets: those of the base tasks, without the
    # extended-reward penalty rows, which dominate the range but never win an argmax.
    q = wvf.q[wvf.base]
    q = q[q > float(np.min(q))]
    fit = fit_operator(op, q, n_inputs=2, points=sym.points, seed=sym.seed,
                       population=sym.population, generations=sym.generations)
    out = {"expression": fit.expression, "r2": fit.r2, "linear_r2": fit.linear_r2,
           "linear_coef": list(fit.linear_coef), "grid_min": float(fit.grid[0][0]),
           "grid_max": float(fit.grid[0][-1])}
    return {**out, "min_based": min_based(out)}


def run_fits(params) -> list[dict]:
    """The fit of each run of SYMBOLIC_RUNS' experiment at its setting (none if the profile
    lacks that setting)."""
    experiment, setting = SYMBOLIC_RUNS
    exp = params.experiments[experiment]
    if setting not in [str(s) for s in exp.settings]:
        return []
    fits = []
    for r in exp.runs:
        wvf, _ = load_with_model(experiment_wvf_path(params, experiment, float(setting), r))
        op = parse_operator(str(operator_dir(experiment, setting, "and", r)), "and")
        fits.append({"run": r, **_fit(params, wvf, op)})
    return fits


def run(params) -> dict:
    wvf, _ = load_with_model(fitness_curve_wvf_path(params))
    op = parse_operator(str(fitness_curve_dir()), params.fitness_curve.composition)
    out = {**_fit(params, wvf, op), "points": params.symbolic.points,
           "thesis_expression": "min(2.274*y, 2.771*x - 0.565*y)", "runs": run_fits(params)}
    write_json(symbolic_json(), out)
    return out


if __name__ == "__main__":
    main(run)

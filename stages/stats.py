"""Stage stats@EXP: significance of every alternative operator against the fixed one (S7).

EXP is an experiment of params, ``transfer`` (S10; its fixed operator is min) or
``boxman_pool`` (the thesis' pooled Boxman view; each pooled operator paired with its run's
fixed operator).

Per (setting, composition, operator): the thesis test over runs (Shapiro-Wilk, then t-test or
Mann-Whitney, one-sided) with its marker, and beside it the exact paired sign-flip test over
independent units (runs; the pooled view's NEAT runs; transfer's WVF seeds) with its p floor,
the Wilcoxon signed-rank test paired by run, Holm-Bonferroni across the experiment's
comparisons, the paired difference over units with its t-based 95% CI, and the probability
of improvement. Writes
results/stats/EXP.csv and a metrics JSON of means per (setting, composition, operator).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from neatcomp.stats import METRIC_BOUNDS, compare, holm, mean_ci
from neatcomp.verdicts import paired_floor, paired_test, t_interval
from stages.common import main, write_json, write_text
from stages.paths import POOL, TRANSFER, metrics_json, stats_csv, stats_tests_csv, test_csv


def metric_of(exp) -> str:
    return "success_rate" if exp.fitness == "success" else "mean_return"


def design(params, experiment: str) -> tuple[list, list, str]:
    """(settings, runs, metric) of an experiment; ``transfer`` is S10's AND in Boxman."""
    if experiment == TRANSFER:
        t = params.transfer
        return [t.level], t.runs, "mean_return"
    if experiment == POOL:
        exp = params.experiments["boxman"]
        return exp.settings, list(range(exp.pool or 10)), "mean_return"
    exp = params.experiments[experiment]
    return exp.settings, exp.runs, metric_of(exp)


def units(params, experiment: str, tidy: pd.DataFrame, wide: pd.DataFrame):
    """What one independent unit of ``wide``'s rows is, and each row's unit: a run; for the
    pooled view the NEAT run a genome came from; for transfer the Boxman WVF seed a run
    works on (run r on seed seeds[r % len(seeds)])."""
    if experiment == POOL:
        src = tidy[tidy.metric == "source_run"].groupby("run")["value"].first()
        return "NEAT runs", src.reindex(wide.index).to_numpy()
    if experiment == TRANSFER:
        seeds = params.boxman.seeds
        return "WVF seeds", np.array([seeds[int(r) % len(seeds)] for r in wide.index])
    return "runs", wide.index.to_numpy()


def clustered(values: pd.Series, clusters) -> np.ndarray:
    """Mean per unit, in sorted unit order."""
    return values.groupby(np.asarray(clusters)).mean().to_numpy(float)


def run(params, experiment: str) -> pd.DataFrame:
    settings, runs, metric = design(params, experiment)
    tidy = pd.concat([pd.read_csv(test_csv(experiment, s, r), dtype={"setting": str})
                      for s in settings for r in runs], ignore_index=True)
    write_text(stats_tests_csv(experiment), tidy.to_csv(index=False))
    data = tidy[tidy.metric == metric]
    rows = []
    for (setting, comp), group in data.groupby(["setting", "composition"], sort=False):
        wide = group.pivot_table(index="run", columns="operator", values="value")
        fixed = wide["fixed"].to_numpy()
        unit, clusters = units(params, experiment, tidy[(tidy.setting == setting)
                                                        & (tidy.composition == comp)], wide)
        for op in [c for c in wide.columns if c not in ("fixed", "optimal")]:
            res = compare(wide[op].to_numpy(), fixed, paired=True, bootstrap=False,
                          bounds=METRIC_BOUNDS.get(metric))
            alt_u, fixed_u = (clustered(wide[op], clusters), clustered(wide["fixed"], clusters))
            rows.append({"experiment": experiment, "setting": setting, "composition": comp,
                         "operator": op, "metric": metric,
                         "n_runs": len(np.unique(clusters)) if experiment == POOL
                         else len(wide), "n_samples": len(wide), "unit": unit,
                         "n_units": len(alt_u),
                         "paired_p": paired_test(alt_u, fixed_u),
                         "paired_p_floor": paired_floor(len(alt_u)),
                         "mean": res["mean_alt"], "ci_lo": res["ci_alt"][0],
                         "ci_hi": res["ci_alt"][1], "mean_fixed": res["mean_fixed"],
                         "fixed_ci_lo": res["ci_fixed"][0], "fixed_ci_hi": res["ci_fixed"][1],
                         "test": res["test"], "p": res["p"], "marker": res["marker"],
                         "wilcoxon_p": res.get("wilcoxon_p", np.nan),
                         **dict(zip(("diff", "diff_ci_lo", "diff_ci_hi"),
                                    t_interval(alt_u - fixed_u), strict=True)),
                         "prob_improvement": res["prob_improvement"]})
    stats = pd.DataFrame(rows)
    if len(stats):
        stats["p_holm"] = holm(stats["p"].to_numpy())
        stats["wilcoxon_p_holm"] = holm(stats["wilcoxon_p"].fillna(1.0).to_numpy())
    write_text(stats_csv(experiment), stats.to_csv(index=False))
    summary = {}
    for (setting, comp, op), g in data.groupby(["setting", "composition", "operator"]):
        m, lo, hi = mean_ci(g["value"].to_numpy(), bounds=METRIC_BOUNDS.get(metric))
        summary.setdefault(f"{comp}@{setting}", {})[op] = {"mean": m, "ci": [lo, hi]}
    write_json(metrics_json(experiment), {"metric": metric, **summary})
    return stats


if __name__ == "__main__":
    main(run, experiment=str)

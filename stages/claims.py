"""Stage claims: every claim of the thesis' chapters 4 and 5 (§4.5-§4.9, §5.3, §5.4) against
our measurement.

A claim is one comparison of the statistics tables (or the symbolic fit): "better" claims
are reproduced when the thesis test is significant (p <= 0.05, one-sided, alternative
better than fixed); "no better" claims when it is not; "equal" claims when the bootstrap
95% CI of the difference contains 0. Writes results/claims.csv and results/claims.json.
"""

from __future__ import annotations

import json

import pandas as pd

from neatcomp.stats import ALPHA, compare
from neatcomp.symbolic import min_based
from stages import paths
from stages.common import main, write_json, write_text
from stages.pipeline import CLAIMS, TRANSFER


def _verdict(kind: str, row) -> bool:
    if kind == "better":
        return bool(row.p <= ALPHA)
    if kind == "no_better":
        return bool(row.p > ALPHA)
    return bool(row.diff_ci_lo <= 0.0 <= row.diff_ci_hi)


def run(params) -> pd.DataFrame:
    rows = []
    for c in CLAIMS:
        stats = pd.read_csv(paths.stats_csv(c.table), dtype={"setting": str})
        sel = stats[(stats.composition == c.composition) & (stats.operator == c.operator)]
        wanted = [str(s) for s in c.settings] if c.settings else sorted(set(sel.setting))
        for s in wanted:
            base = {"claim": c.id, "section": c.section, "figure": c.figure,
                    "statement": c.statement, "experiment": c.table, "setting": s,
                    "composition": c.composition, "operator": c.operator, "kind": c.kind}
            r = sel[sel.setting == s]
            if r.empty:
                rows.append({**base, "verdict": "not measured"})
                continue
            r = next(r.itertuples())
            ok = _verdict(c.kind, r)
            rows.append({**base, "metric": r.metric, "mean_alt": r.mean,
                         "mean_fixed": r.mean_fixed, "diff": r.diff, "diff_ci_lo": r.diff_ci_lo,
                         "diff_ci_hi": r.diff_ci_hi, "test": r.test, "p": r.p,
                         "marker": r.marker, "p_holm": r.p_holm, "wilcoxon_p": r.wilcoxon_p,
                         "n_runs": r.n_runs,
                         "verdict": "reproduced" if ok else "not reproduced"})
    sym_path = paths.symbolic_json()
    if sym_path.exists():
        sym = json.loads(sym_path.read_text())
        rows.append({"claim": "C4.5", "section": "4.5", "figure": "F3",
                     "statement": "A learned AND on optimal WVFs is fitted accurately by a "
                                  "min-based expression", "experiment": "fitness_curve",
                     "composition": "and", "operator": "learned", "kind": "fit",
                     "metric": "r2", "mean_alt": sym["r2"], "test": sym["expression"],
                     "mean_fixed": sym["linear_r2"],
                     "verdict": "reproduced" if min_based(sym) else "not reproduced"})
    rows += _finetune_claims()
    df = pd.DataFrame(rows)
    write_text(paths.claims_csv(), df.to_csv(index=False))
    write_json(paths.claims_json(), {"profile": params.profile_name,
                                     "claims": json.loads(df.to_json(orient="records"))})
    return df


def _finetune_claims() -> list[dict]:
    """§5.4: fine-tuning returns about what a Boxman-only run does (bootstrap CI of the paired
    difference contains 0) at about a quarter of its Boxman samples."""
    path = paths.stats_tests_csv(TRANSFER)
    if not path.exists():
        return []
    tidy = pd.read_csv(path, dtype={"setting": str})
    ret = tidy[tidy.metric == "mean_return"].pivot_table(index="run", columns="operator",
                                                         values="value")
    steps = tidy[tidy.metric == "env_steps"].pivot_table(index="run", columns="operator",
                                                         values="value")
    res = compare(ret["finetune"].to_numpy(), ret["boxman"].to_numpy(), paired=True)
    base = {"section": "5.4", "figure": "F12", "experiment": TRANSFER,
            "setting": str(tidy.setting.iloc[0]), "composition": "and", "operator": "finetune",
            "n_runs": len(ret)}
    equal = res["diff_ci"][0] <= 0.0 <= res["diff_ci"][1]
    ratio = float(steps["finetune"].mean() / steps["boxman"].mean())
    return [
        {**base, "claim": "C5.4d", "kind": "equal", "metric": "mean_return",
         "statement": "Fine-tuned AND returns about as much as AND learned in Boxman",
         "mean_alt": res["mean_alt"], "mean_fixed": res["mean_fixed"], "diff": res["diff"],
         "diff_ci_lo": res["diff_ci"][0], "diff_ci_hi": res["diff_ci"][1],
         "test": f"bootstrap CI vs boxman ({res['test']})", "p": res["p"],
         "marker": res["marker"], "wilcoxon_p": res.get("wilcoxon_p"),
         "verdict": "reproduced" if equal else "not reproduced"},
        {**base, "claim": "C5.4f", "kind": "ratio", "metric": "env_steps",
         "statement": "Fine-tuning uses about a quarter of the Boxman samples of a Boxman-only "
                      "run (the run sizes are params)",
         "mean_alt": float(steps["finetune"].mean()), "mean_fixed": float(steps["boxman"].mean()),
         "diff": ratio, "test": "ratio of mean samples",
         "verdict": "reproduced" if 0.15 <= ratio <= 0.35 else "not reproduced"},
    ]


if __name__ == "__main__":
    main(run)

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
from stages.common import RESULTS, load_params, write_json, write_text

# (id, thesis section, figure, experiment, composition, operator, settings or None = all,
#  kind, statement)
CLAIMS = [
    ("C4.6a", "4.6", "F4", "and_optimality", "and", "learned", [0.45, 0.6, 0.75, 0.9],
     "better", "Learned AND beats min for WVFs of 45-90% optimality"),
    ("C4.6b", "4.6", "F4", "and_optimality", "and", "learned", [1.0], "equal",
     "Learned AND matches min with optimal (100%) WVFs"),
    ("C4.6c", "4.6", "F4", "and_optimality", "and", "boltzmann", [0.15, 0.3], "better",
     "Approximations beat min at 15% and 30% optimality (Boltzmann)"),
    ("C4.6d", "4.6", "F4", "and_optimality", "and", "logsumexp", [0.15, 0.3], "better",
     "Approximations beat min at 15% and 30% optimality (LogSumExp)"),
    ("C4.6e", "4.6", "F4", "and_optimality", "and", "mellowmax", [0.15, 0.3], "better",
     "Approximations beat min at 15% and 30% optimality (MellowMax)"),
    ("C4.6f", "4.6", "F6", "not_optimality", "not", "learned", None, "better",
     "Learned NOT beats the fixed negation across optimality levels"),
    ("C4.6g", "4.6", "F7", "or_optimality", "or", "learned", None, "no_better",
     "No significant OR advantage over max for learned operators"),
    ("C4.6h", "4.6", "F7", "or_optimality", "or", "boltzmann", None, "no_better",
     "No significant OR advantage over max for the approximations (Boltzmann)"),
    ("C4.7a", "4.7", "F8", "large", "and", "learned", None, "better",
     "13x13 at 50%: learned AND beats min"),
    ("C4.7b", "4.7", "F8", "large", "or", "learned", None, "better",
     "13x13 at 50%: learned OR beats max"),
    ("C4.7c", "4.7", "F8", "large", "not", "learned", None, "better",
     "13x13 at 50%: learned NOT beats the fixed negation"),
    ("C4.8a", "4.8", "F9", "slip", "and", "learned", None, "better",
     "Under slip 5-25%, learned AND beats min at every level"),
    ("C4.9a", "4.9", "F10", "nonviable", "and", "learned", None, "better",
     "Non-viable reward: learned AND succeeds more often than min"),
    ("C4.9b", "4.9", "F10", "nonviable", "not", "learned", None, "better",
     "Non-viable reward: learned NOT succeeds more often than the fixed negation"),
    ("C4.9c", "4.9", "F10", "nonviable", "and", "boltzmann", None, "better",
     "Non-viable reward: the AND approximation beats min (Boltzmann)"),
    ("C5.3a", "5.3", "F11", "boxman", "and", "learned", None, "better",
     "Boxman at 50%: learned AND beats min"),
    ("C5.3b", "5.3", "F11", "boxman", "or", "learned", None, "better",
     "Boxman at 50%: learned OR beats max"),
    ("C5.3c", "5.3", "F11", "boxman", "not", "learned", None, "better",
     "Boxman at 50%: learned NOT beats the fixed negation"),
    ("C5.4a", "5.4", "F12", "transfer", "and", "zero_shot", None, "better",
     "Zero-shot AND from Four Rooms beats min in Boxman"),
    ("C5.4b", "5.4", "F12", "transfer", "and", "boxman", None, "better",
     "AND learned in Boxman beats min"),
    ("C5.4c", "5.4", "F12", "transfer", "and", "finetune", None, "better",
     "Fine-tuned AND beats min in Boxman"),
    ("C5.4e", "5.4", "F12", "transfer", "and", "zero_shot_scaled", None, "better",
     "(ours) Zero-shot AND rescaled to Boxman's value range beats min"),
]


def _verdict(kind: str, row) -> bool:
    if kind == "better":
        return bool(row.p <= ALPHA)
    if kind == "no_better":
        return bool(row.p > ALPHA)
    return bool(row.diff_ci_lo <= 0.0 <= row.diff_ci_hi)


def run(params) -> pd.DataFrame:
    rows = []
    for cid, sec, fig, exp, comp, op, settings, kind, text in CLAIMS:
        if exp not in params.experiments and exp != "transfer":
            continue
        path = RESULTS / "stats" / f"{exp}.csv"
        stats = pd.read_csv(path, dtype={"setting": str})
        sel = stats[(stats.composition == comp) & (stats.operator == op)]
        wanted = [str(s) for s in settings] if settings else sorted(set(sel.setting))
        for s in wanted:
            r = sel[sel.setting == s]
            if r.empty:
                rows.append({"claim": cid, "section": sec, "figure": fig, "statement": text,
                             "experiment": exp, "setting": s, "composition": comp,
                             "operator": op, "kind": kind, "verdict": "not measured"})
                continue
            r = next(r.itertuples())
            ok = _verdict(kind, r)
            rows.append({"claim": cid, "section": sec, "figure": fig, "statement": text,
                         "experiment": exp, "setting": s, "composition": comp, "operator": op,
                         "kind": kind, "metric": r.metric, "mean_alt": r.mean,
                         "mean_fixed": r.mean_fixed, "diff": r.diff, "diff_ci_lo": r.diff_ci_lo,
                         "diff_ci_hi": r.diff_ci_hi, "test": r.test, "p": r.p,
                         "marker": r.marker, "p_holm": r.p_holm, "wilcoxon_p": r.wilcoxon_p,
                         "n_runs": r.n_runs,
                         "verdict": "reproduced" if ok else "not reproduced"})
    sym_path = RESULTS / "symbolic.json"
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
    write_text(RESULTS / "claims.csv", df.to_csv(index=False))
    write_json(RESULTS / "claims.json", {"profile": params.profile_name,
                                         "claims": json.loads(df.to_json(orient="records"))})
    return df


def _finetune_claims() -> list[dict]:
    """§5.4: fine-tuning returns about what a Boxman-only run does (bootstrap CI of the paired
    difference contains 0) at about a quarter of its Boxman samples."""
    path = RESULTS / "stats" / "transfer_tests.csv"
    if not path.exists():
        return []
    tidy = pd.read_csv(path, dtype={"setting": str})
    ret = tidy[tidy.metric == "mean_return"].pivot_table(index="run", columns="operator",
                                                         values="value")
    steps = tidy[tidy.metric == "env_steps"].pivot_table(index="run", columns="operator",
                                                         values="value")
    res = compare(ret["finetune"].to_numpy(), ret["boxman"].to_numpy(), paired=True)
    base = {"section": "5.4", "figure": "F12", "experiment": "transfer",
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
    run(load_params())

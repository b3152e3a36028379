"""Stage claims: every claim of the thesis' chapters 4 and 5 (§4.5-§4.9, §5.3, §5.4), and a
few of ours, against our measurement.

Each claim row gets one of four outcomes with its reason (neatcomp.verdicts): reproduced,
contradicted, inconclusive, untestable; decided on the run-paired differences (the exact
sign-flip test, the t interval, the margin of the params' verdict.margin, the reference's
regret). Units that share a WVF set count once: transfer runs are clustered by their Boxman
WVF seed. The thesis' own test (Shapiro-Wilk, then t or Mann-Whitney, unpaired) stays beside
it with its own verdict. The synthesis (C6.1, F16): the learned operator minus the fixed one
against the fixed operator's regret, at every setting and composition of every experiment.
Writes results/claims.csv and results/claims.json (claims, synthesis).
"""

from __future__ import annotations

import json

import numpy as np
import pandas as pd

from neatcomp.stats import ALPHA, compare
from neatcomp.verdicts import Verdict, by_construction, judge, majority, mann_whitney_floor
from stages import paths
from stages.common import main, write_json, write_text
from stages.pipeline import CLAIMS, COINCIDENT, POOL, SYMBOLIC_RUNS, TABLES, TRANSFER
from stages.stats import clustered, units

CEILING = {"success_rate": 1.0}
"""The best a success rate can be; a return's best is the exact optimum of its episodes."""

SYNTHESIS_OPERATORS = {TRANSFER: ("zero_shot", "boxman", "finetune")}
"""The learned operators of the synthesis: "learned", and transfer's three sources."""


def _tidy(table: str) -> pd.DataFrame:
    tidy = pd.read_csv(paths.stats_tests_csv(table), dtype={"setting": str})
    tidy["operator"] = tidy["operator"].replace(COINCIDENT)
    return tidy.drop_duplicates(["setting", "composition", "operator", "run", "metric"])


def _metric(table: str) -> str:
    return str(pd.read_csv(paths.stats_csv(table), usecols=["metric"]).metric.iloc[0])


class Sample:
    """One (table, setting, composition)'s per-run values of every operator, and the
    independent unit each run belongs to (stages.stats.units)."""

    def __init__(self, params, table: str, tidy: pd.DataFrame, metric: str):
        self.metric = metric
        wide = tidy[tidy.metric == metric].pivot_table(index="run", columns="operator",
                                                       values="value")
        opt = tidy[(tidy.metric == "mean_return") & (tidy.operator == "optimal")]
        self.optimum = opt.set_index("run")["value"].reindex(wide.index)
        self.wide = wide
        self.unit, self.clusters = units(params, table, tidy, wide)
        if self.unit != "runs":
            self.unit = f"{self.unit} (of {len(wide)} runs)"

    def units(self, values: pd.Series) -> np.ndarray:
        """Per independent unit: a run, or the runs of one WVF seed averaged."""
        return clustered(values, self.clusters)

    def regret(self, operator: str) -> float:
        """How far ``operator`` is below the best possible, averaged over units."""
        best = CEILING[self.metric] if self.metric in CEILING else self.optimum
        return float(self.units(best - self.wide[operator]).mean())


def _samples(params, table: str) -> dict:
    tidy = _tidy(table)
    metric = _metric(table)
    return {(s, c): Sample(params, table, g, metric)
            for (s, c), g in tidy.groupby(["setting", "composition"], sort=False)}


def _thesis(kind: str, alt, ref) -> dict:
    """The thesis' unpaired test of alt > ref, and the verdict it alone would give."""
    res = compare(alt, ref, paired=False)
    if kind == "better":
        ok = res["p"] <= ALPHA
    elif kind == "no_better":
        ok = res["p"] > ALPHA
    else:
        ok = res["diff_ci"][0] <= 0.0 <= res["diff_ci"][1]
    floor = mann_whitney_floor(len(alt), len(ref)) if res["test"] == "mann-whitney" else 0.0
    return {"thesis_test": res["test"], "thesis_p": res["p"], "thesis_p_floor": floor,
            "marker": res["marker"], "thesis_verdict": "reproduced" if ok else "not reproduced"}


def _row(base: dict, v: Verdict, **extra) -> dict:
    d = v.to_dict()
    return {**base, "verdict": d.pop("outcome"), **d, **extra}


def _comparison(c, setting: str, s: Sample, margins: dict) -> dict:
    base = {"metric": s.metric, "mean_alt": float(s.wide[c.operator].mean())}
    margin = margins[s.metric]
    if c.kind == "level":
        v = judge("level", s.units(s.wide[c.operator]), margin=margin,
                  ceiling=CEILING[s.metric])
        return _row(base, v, unit=s.unit, mean_ref=CEILING[s.metric], thesis_verdict="--")
    alt, ref = s.wide[c.operator], s.wide[c.versus]
    v = judge(c.kind, s.units(alt), s.units(ref), margin=margin, regret=s.regret(c.versus))
    return _row(base, v, unit=s.unit, mean_ref=float(ref.mean()),
                **_thesis(c.kind, alt.to_numpy(), ref.to_numpy()))


def _claim_rows(params) -> list[dict]:
    samples, rows = {}, []
    for c in CLAIMS:
        if c.table not in samples:
            exists = paths.stats_tests_csv(c.table).exists()
            samples[c.table] = _samples(params, c.table) if exists else {}
        settings = sorted({s for s, comp in samples[c.table] if comp == c.composition})
        wanted = [str(s) for s in c.settings] if c.settings else settings or [""]
        for setting in wanted:
            base = {"claim": c.id, "ours": c.ours, "section": c.section, "figure": c.figure,
                    "statement": c.statement, "experiment": c.table, "setting": setting,
                    "composition": c.composition, "operator": c.operator,
                    "versus": c.versus, "kind": c.kind, "protocol": c.protocol}
            s = samples[c.table].get((setting, c.composition))
            if s is None or c.operator not in s.wide or (
                    c.kind != "level" and c.versus not in s.wide):
                rows.append({**base, "verdict": "not measured"})
                continue
            rows.append({**base, **_comparison(c, setting, s, params.verdict.margins)})
    return rows


def _symbolic_row() -> list[dict]:
    """C4.5: over every run of the 100% AND, the fraction whose fit is min-based."""
    fits = json.loads(paths.symbolic_json().read_text())["runs"]
    base = {"claim": "C4.5", "ours": False, "section": "4.5", "figure": "F3",
            "statement": "A learned AND on optimal WVFs is fitted accurately by a min-based "
                         "expression", "experiment": SYMBOLIC_RUNS[0],
            "setting": SYMBOLIC_RUNS[1], "composition": "and", "operator": "learned",
            "versus": "min", "kind": "fit"}
    if not fits:
        return [{**base, "verdict": "not measured"}]
    k = sum(f["min_based"] for f in fits)
    return [_row({**base, "metric": "min-based fits", "mean_alt": k / len(fits),
                  "unit": "runs", "thesis_verdict": "--"},
                 majority(k, len(fits), "give a min-based fit"))]


def _sample_ratio_row() -> list[dict]:
    """C5.4f: fine-tuning's Boxman samples over a Boxman-only run's, fixed by the run sizes."""
    tidy = _tidy(TRANSFER)
    steps = tidy[tidy.metric == "env_steps"].pivot_table(index="run", columns="operator",
                                                         values="value")
    ratio = float(steps["finetune"].mean() / steps["boxman"].mean())
    design = ("the ratio follows from the run sizes, transfer.finetune_neat against "
              "transfer.boxman_neat (population x generations x episodes)")
    return [_row({"claim": "C5.4f", "ours": False, "section": "5.4", "figure": "F12",
                  "statement": "Fine-tuning uses about a quarter of the Boxman samples of a "
                               "Boxman-only run", "experiment": TRANSFER,
                  "setting": str(tidy.setting.iloc[0]), "composition": "and",
                  "operator": "finetune", "versus": "boxman", "kind": "by_design",
                  "metric": "env_steps", "mean_alt": float(steps["finetune"].mean()),
                  "mean_ref": float(steps["boxman"].mean()), "unit": "runs",
                  "thesis_verdict": "reproduced" if 0.15 <= ratio <= 0.35 else
                  "not reproduced"}, by_construction(design, len(steps), ratio))]


def synthesis(params) -> list[dict]:
    """Per experiment, setting, composition and learned operator: its difference from the
    fixed operator (paired, by unit) and the fixed operator's regret (F16's points)."""
    out = []
    for table in [t.name for t, _ in TABLES if t.name != POOL]:
        if not paths.stats_tests_csv(table).exists():
            continue
        for (setting, comp), s in _samples(params, table).items():
            for op in SYNTHESIS_OPERATORS.get(table, ("learned",)):
                if op not in s.wide:
                    continue
                v = judge("better", s.units(s.wide[op]), s.units(s.wide["fixed"]),
                          margin=params.verdict.margins[s.metric], regret=s.regret("fixed"))
                out.append({"experiment": table, "setting": setting, "composition": comp,
                            "operator": op, "metric": s.metric, "n": v.n, "unit": s.unit,
                            "diff": v.diff, "diff_ci_lo": v.diff_ci_lo,
                            "diff_ci_hi": v.diff_ci_hi, "regret": v.regret,
                            "regret_closed": v.regret_closed})
    return out


def _synthesis_rows(points: list[dict], margins: dict) -> list[dict]:
    """C6.1 (ours), pre-stated: (a) where the fixed operator has regret (above the margin),
    the learned operator closes a positive fraction of it on average (the paired sign-flip
    test over those points); (b) where it has none, the learned operator's mean loss is
    within the margin (non-inferiority: the CI's lower bound of the mean difference in
    margins above -1). Points are settings of different experiments, each a mean over its
    runs."""
    base = {"ours": True, "section": "ours", "figure": "F16", "experiment": "all",
            "setting": "all", "composition": "all", "operator": "learned", "versus": "fixed",
            "unit": "settings", "thesis_verdict": "--"}
    df = pd.DataFrame(points)
    if df.empty:
        return []
    margin = df.metric.map(margins)
    room = df[df.regret > margin]
    none = df[df.regret <= margin]
    rows = []
    if len(room):
        v = judge("better", room.regret_closed.to_numpy(), np.zeros(len(room)), margin=0.0)
        rows.append(_row({**base, "claim": "C6.1a", "kind": "better",
                          "statement": "Where the fixed operator has regret, the learned one "
                                       "closes part of it", "metric": "regret closed",
                          "mean_alt": float(room.regret_closed.mean()), "mean_ref": 0.0}, v))
    if len(none):
        v = judge("level", (none["diff"] / margin[none.index]).to_numpy(), margin=1.0,
                  ceiling=0.0)
        rows.append(_row({**base, "claim": "C6.1b", "kind": "level",
                          "statement": "Where the fixed operator has no regret, the learned "
                                       "one loses at most the margin", "metric":
                                       "difference in margins",
                          "mean_alt": float((none["diff"] / margin[none.index]).mean()),
                          "mean_ref": 0.0}, v))
    return rows


def run(params) -> pd.DataFrame:
    rows = _claim_rows(params)
    if paths.symbolic_json().exists():
        rows += _symbolic_row()
    if paths.stats_tests_csv(TRANSFER).exists():
        rows += _sample_ratio_row()
    points = synthesis(params)
    rows += _synthesis_rows(points, params.verdict.margins)
    df = pd.DataFrame(rows)
    write_text(paths.claims_csv(), df.to_csv(index=False))
    write_json(paths.claims_json(), {"profile": params.profile_name,
                                     "claims": json.loads(df.to_json(orient="records")),
                                     "synthesis": points})
    return df


if __name__ == "__main__":
    main(run)

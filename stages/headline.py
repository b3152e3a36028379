"""Stage headline: results/headline.json, the pipeline's one DVC metrics file.

The few numbers a researcher compares across experiments (``dvc exp show``, ``dvc metrics
diff``): the profile and WVF protocol; per figure with a learned-vs-fixed comparison, its key
difference (alternative minus fixed, declared as the figure's ``headline`` in
stages.pipeline) and verdict; how many of the thesis' claim rows have each of the four
outcomes (ours not counted); and the compute spent. Keys
are short and stable so that the experiments table stays readable in a terminal; which
comparison each figure's number is (the setting a profile has) says results/headline.txt.
"""

from __future__ import annotations

import json

import pandas as pd

from neatcomp.report import row_direction
from neatcomp.verdicts import OUTCOMES
from stages import paths
from stages.common import main, write_json, write_text
from stages.pipeline import FIGURES


def protocol(params) -> str:
    """The WVF protocol in a few words: the learner scheme (wvf.learner) and what N counts
    (wvf.convergence); the "optimal" sets of F2, F3, F9 and F10 are value iteration's."""
    learner = params.wvf_learner
    if not isinstance(learner, str):
        learner = ",".join(f"{k}={v}" for k, v in learner.items())
    definition, tolerance = params.wvf_convergence
    n = f"{definition}<{tolerance}" if definition == "values" else definition
    return f"{learner}/{n}"


VERDICTS = (*OUTCOMES, "not measured")


def nearest(wanted: str, available: list[str]) -> str:
    """``wanted`` if available, else the available setting closest to it (numeric settings)
    or the last one (named settings)."""
    if wanted in available:
        return wanted
    try:
        return min(available, key=lambda s: (abs(float(s) - float(wanted)), float(s)))
    except ValueError:
        return available[-1]


def figure_comparisons(results=paths.RESULTS) -> tuple[dict, dict, list[str]]:
    """Per figure with a headline: its difference, its verdict, and a description."""
    diffs, verdicts, compared = {}, {}, []
    for fig in FIGURES:
        h = fig.headline
        if h is None:
            continue
        stats = pd.read_csv(paths.stats_csv(fig.tables[0].name, results),
                            dtype={"setting": str})
        sel = stats[(stats.composition == h.composition) & (stats.operator == h.operator)]
        if sel.empty:
            verdicts[fig.id] = "not measured"
            continue
        setting = nearest(h.setting, list(sel.setting))
        row = sel[sel.setting == setting].iloc[0]
        diffs[fig.id] = round(float(row["diff"]), 4)
        verdicts[fig.id] = row_direction(row)  # as the paper says it
        compared.append(f"{fig.id} {h.composition.upper()} {h.operator} at {setting} "
                        f"({row.metric})")
    return diffs, verdicts, compared


def headline(params, results=paths.RESULTS) -> tuple[dict, list[str]]:
    """The metrics, and one line per figure saying which comparison its number is."""
    diffs, verdicts, compared = figure_comparisons(results)
    claims = pd.read_csv(paths.claims_csv(results))
    counts = claims[~claims.ours.astype(bool)].verdict.value_counts()
    timings = [json.loads(p.read_text()) for p in sorted(paths.timings_dir(results).glob(
        "*.json"))]
    return {"profile": params.profile_name, "protocol": protocol(params),
            **diffs, "verdict": verdicts,
            "claims": {v.replace(" ", "_"): int(counts.get(v, 0)) for v in VERDICTS},
            "cpu_h": round(sum(t["cpu_seconds"] for t in timings) / 3600, 3)}, compared


def run(params) -> None:
    # The stages' timing records are read, not tracked: a cost is no result (as the paper's
    # cost table), so a rerun that only changes costs leaves this stage up to date.
    metrics, compared = headline(params)
    write_json(paths.headline_json(), metrics)
    write_text(paths.headline_json().with_suffix(".txt"),
               "Each figure's headline number: alternative minus fixed operator\n"
               + "".join(f"{line}\n" for line in compared))


if __name__ == "__main__":
    main(run)

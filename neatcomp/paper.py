"""The generated inputs of the paper: every number, comparison sentence and table it shows.

``render(data)`` turns the pipeline's results (read by the paper stage into plain dicts and
DataFrames) into LaTeX files: ``gen-results.tex`` defines ``\\res{key}`` values, the other
files are tables. The text of ``paper/main.tex`` quotes only these, so the paper is rebuilt
from the results and states no direction its tests do not support.
"""

from __future__ import annotations

from collections import defaultdict

import numpy as np
import pandas as pd

from neatcomp.param_sources import THESIS
from neatcomp.param_sources import source as param_source
from neatcomp.report import (
    FIXED_NAMES,
    OPERATOR_NAMES,
    Macros,
    comparison,
    counted,
    env_words,
    flatten,
    integer,
    join_words,
    missing,
    num,
    percent,
    pvalue,
    row_direction,
    seconds,
    summary,
    table,
    tex_escape,
    value_text,
)
from neatcomp.stats import ALPHA
from neatcomp.symbolic import ACCURATE_R2
from neatcomp.verdicts import OUTCOMES

# Order of operators in generated sentences.
ORDER = ["learned", "zero_shot", "zero_shot_scaled", "boxman", "finetune", "boltzmann",
         "logsumexp", "mellowmax"]
TEST_NAMES = {"t-test": "t", "mann-whitney": "MW"}
OUTCOME = {"better": r"\textbf{better}", "worse": "worse", "ahead": "ahead", "none": "n.s."}


def _key(*parts) -> str:
    return "/".join(str(p) for p in parts)


def setting_label(params: dict, experiment: str, setting: str, short: bool = False) -> str:
    """How the paper names a setting: "60\\%", "15\\% slip", "exact sampling, NEAT 300
    $\\times$ 150" (the sampling axis), "the non-viable reward" (``short``, for tables:
    "exact, 300$\\times$150", "non-viable"; a table's rows under the thesis protocol, whose
    N is the return plateau, add "(thesis' $N$)", as they sit beside ours)."""
    if experiment in ("transfer", "boxman_pool"):
        return percent(float(setting))
    exp = params["experiments"][experiment]
    wvf = params.get("wvf", {})
    thesis = short and exp.get("env") in wvf and \
        wvf[exp["env"]].get("convergence", wvf.get("convergence")) == "policy"
    mark = r" (thesis' $N$)" if thesis else ""
    if exp["axis"] == "optimality":
        return percent(float(setting)) + mark
    if exp["axis"] == "sampling":
        neat = exp.get("neat", params["neat"])
        gens, pop = integer(neat["generations"]), integer(neat["population"])
        if short:
            return rf"{tex_escape(setting)}, {gens}{{$\times$}}{pop}{mark}"
        return rf"{tex_escape(setting)} sampling, NEAT {gens} $\times$ {pop}"
    env = params["envs"][setting]
    if env.get("slip", 0):
        return percent(env["slip"]) + " slip"
    if env.get("reward") == "nonviable":
        return "non-viable" if short else "the non-viable reward"
    return tex_escape(setting)


def _operator(op: str) -> str:
    return OPERATOR_NAMES.get(op, tex_escape(op))


def _name(params: dict, experiment: str, composition: str, op: str) -> str:
    """"learned AND", "pooled learned NOT", "fine-tuned AND", "exact-sampling learned AND"
    (an optimality experiment, such as F4's ceiling, that samples exactly where the
    profile's NEAT does not)."""
    prefix = "pooled " if experiment == "boxman_pool" else ""
    exp = params["experiments"].get(experiment)
    if exp is not None and exp["axis"] == "optimality":
        sampling = exp.get("neat", {}).get("sampling", params["neat"]["sampling"])
        if sampling == "exact" != params["neat"]["sampling"]:
            prefix = "exact-sampling "
    return f"{prefix}{_operator(op)} {composition.upper()}"


def _fixed(composition: str) -> str:
    return FIXED_NAMES[composition]


def _test(name: str) -> str:
    return TEST_NAMES.get(name, tex_escape(name))


def _ci(lo, hi) -> str:
    return f"[{num(lo)}, {num(hi)}]"


def with_directions(stats: pd.DataFrame) -> pd.DataFrame:
    """``stats`` with the ``direction`` of each comparison (report.row_direction)."""
    return stats.assign(direction=[row_direction(row) for row in stats.itertuples()])


def stats_macros(m: Macros, params: dict, name: str, stats: pd.DataFrame,
                 tidy: pd.DataFrame) -> None:
    """Per comparison: means, CI, test, p, direction phrase; per (composition, operator): a
    summary sentence over settings; per composition and per figure: the paragraph; per
    (setting, composition): the optimum where it was measured. ``stats`` has directions."""
    unit = {"slip": "slip level", "nonviable": "setting"}.get(name, "level")
    prep = "under" if name == "nonviable" else "at"
    if name in params["experiments"] and params["experiments"][name]["axis"] == "sampling":
        unit, prep = "sampling mode", "with"
    for row in stats.itertuples():
        k = _key(name, row.setting, row.composition, row.operator)
        m[k + "/mean"] = num(row.mean)
        m[k + "/fixed"] = num(row.mean_fixed)
        m[k + "/diff"] = num(row.diff)
        m[k + "/diffci"] = _ci(row.diff_ci_lo, row.diff_ci_hi)
        m[k + "/test"] = tex_escape(row.test)
        m[k + "/p"] = pvalue(row.p)
        m[k + "/dir"] = row.direction
        m[k + "/phrase"] = comparison(row.direction, _fixed(row.composition))
    # The paragraph of a figure: per composition, the learned operator first, then the others,
    # operators with the same outcome at every setting in one sentence.
    texts = []
    for comp, rows in stats.groupby("composition", sort=False):
        outcomes = {op: [(setting_label(params, name, r.setting), r.direction)
                         for r in group.itertuples()]
                    for op, group in rows.groupby("operator", sort=False)}
        for op, pairs in outcomes.items():
            m[_key(name, comp, op, "summary")] = summary(
                "The " + _name(params, name, comp, op), _fixed(comp), pairs, unit, prep)
        ops = sorted(outcomes, key=lambda op: ORDER.index(op) if op in ORDER else len(ORDER))
        sentences, done = [], set()
        for op in ops:
            if op in done:
                continue
            same = [o for o in ops if o not in done and outcomes[o] == outcomes[op]
                    and (o == op or op != "learned" and o != "learned")]
            done.update(same)
            if len(same) == 1:
                sentences.append(m[_key(name, comp, op, "summary")])
            else:
                subject = ("The " + join_words([_operator(o) for o in same]) + " "
                           + comp.upper() + "s")
                sentences.append(summary(subject, _fixed(comp), outcomes[op], unit, prep,
                                         plural=True))
        m[_key(name, comp, "text")] = " ".join(sentences)
        texts.append(m[_key(name, comp, "text")])
    m[_key(name, "text")] = " ".join(texts)
    opt = tidy[(tidy.operator == "optimal") & (tidy.metric == stats.metric.iloc[0])]
    for (setting, comp), rows in opt.groupby(["setting", "composition"]):
        m[_key(name, setting, comp, "optimal")] = num(rows.value.mean())


def budget_macros(m: Macros, params: dict, stats: dict[str, pd.DataFrame]) -> None:
    """F15's paragraph, per env (one per WVF protocol): the learned operator against the
    fixed one at each NEAT budget of the sampling-axis experiments, smallest budget first,
    budgets with the same outcome for every sampling mode in one sentence ("At NEAT 60
    $\\times$ 60 and 1,000 $\\times$ 150 alike, the learned AND ...")."""
    by_env = defaultdict(list)
    for name, exp in params["experiments"].items():
        if exp["axis"] == "sampling" and name in stats:
            neat = exp.get("neat", params["neat"])
            by_env[exp["env"]].append((neat["generations"] * neat["population"],
                                       rf"{integer(neat['generations'])} $\times$ "
                                       f"{integer(neat['population'])}", name))
    for env, budgets in by_env.items():
        sentences = []
        for comp in dict.fromkeys(c for _, _, n in budgets for c in stats[n].composition):
            same: dict[tuple, list[str]] = {}
            for _, label, name in sorted(budgets):
                rows = stats[name][(stats[name].composition == comp)
                                   & (stats[name].operator == "learned")]
                outcome = tuple((f"{tex_escape(r.setting)} sampling", r.direction)
                                for r in rows.itertuples())
                same.setdefault(outcome, []).append(label)
            for outcome, labels in same.items():
                alike = " alike" if len(labels) > 1 else ""
                sentences.append(summary(f"At NEAT {join_words(labels)}{alike}, the learned "
                                         f"{comp.upper()}", _fixed(comp), outcome,
                                         "sampling mode", "with"))
        m[_key("budget", env, "text")] = " ".join(sentences)


def summary_table(params: dict, stats: dict[str, pd.DataFrame], tables: list) -> str:
    """The headline comparisons of every figure: each learned (or transferred) operator
    against the fixed one at every setting (``stats`` with directions)."""
    rows = []
    for name, fig, _title in tables:
        df = stats[name]
        ops = (["zero_shot", "zero_shot_scaled", "boxman", "finetune"] if name == "transfer"
               else ["learned"])
        for op in ops:
            for r in df[df.operator == op].itertuples():
                label = (f"{_name(params, name, r.composition, op)} vs "
                         f"{_fixed(r.composition)}")
                rows.append([fig, label, setting_label(params, name, r.setting, True), num(r.mean),
                             num(r.mean_fixed), num(r.diff), _ci(r.diff_ci_lo, r.diff_ci_hi),
                             pvalue(r.paired_p), f"{_test(r.test)} {pvalue(r.p)}",
                             OUTCOME[r.direction]])
    return table(["Fig.", "Comparison", "Setting", "Alt.", "Fixed", r"$\Delta$",
                  r"95\% CI of $\Delta$", "$p$", "Thesis test", "Outcome"], rows,
                 "lp{3.2cm}p{1.9cm}rrrrrll",
                 "Results summary: the learned (or transferred) operator against the fixed "
                 "one at every setting of each figure with a statistics table (mean over runs "
                 "of the per-run mean return, or success rate for F10). "
                 r"$\Delta$ = alternative $-$ fixed, the mean of the paired units' "
                 "differences (runs; transfer: Boxman WVF seeds; F11 pooled: NEAT runs, so "
                 r"there it need not equal Alt. $-$ Fixed), with its t-based 95\% CI; $p$ of "
                 "the exact one-sided paired sign-flip test; the thesis' unpaired test (t: "
                 r"t-test, MW: Mann--Whitney U) beside it. Outcome: \emph{better} when $p \le "
                 r"0.05$, \emph{worse} when the CI lies below 0, \emph{ahead} when it lies "
                 "above 0 but the run count cannot bring $p$ to 0.05, n.s. otherwise.",
                 "tab:summary", long=True,
                 size=r"\footnotesize", colsep="2pt")


def _setting_cell(params: dict, c: dict) -> str:
    if c.get("setting") in (None, ""):
        return ""
    if c.get("experiment") == "all":  # the synthesis: every setting of every experiment
        return "all"
    return setting_label(params, c["experiment"], c["setting"], short=True)


def _verdict(verdict: str) -> str:
    return r"\textbf{reproduced}" if verdict == "reproduced" else tex_escape(verdict)


def _closed(c: dict) -> str:
    """The share of the reference's regret that the effect closes; a loss of more than the
    whole regret (a small regret, a large loss: -639% in the paper profile) reads as such."""
    x = c.get("regret_closed")
    if missing(x):
        return "--"
    if x < -1:
        return r"$<{-}100\%$"
    return r"$>100\%$" if x > 1 else percent(x)


def _p_floor(c: dict) -> str:
    """The paired p with the smallest p its n allows, in brackets."""
    if missing(c.get("p")):
        return "--"
    return f"{pvalue(c['p'])} ({pvalue(c['p_floor'])})"


def _effect(c: dict) -> str:
    """The row's difference and its CI; for a fit the share of min-based runs, for a design
    the ratio it fixes."""
    kind = c.get("kind")
    if kind == "fit":
        return f"{percent(c['mean_alt'])} of runs"
    if kind == "by_design":
        return f"ratio {num(c['diff'], 2)}"
    unit = EFFECT_UNITS.get(c.get("metric"), "")
    return f"{num(c['diff'])} {_ci(c['diff_ci_lo'], c['diff_ci_hi'])}{unit}"


EFFECT_UNITS = {"regret closed": " (share of the regret closed)",
                "difference in margins": " (in margins)"}
"""The unit of a claim row's effect where it is no return or success rate (C6.1's
synthesis over settings)."""


def claims_table(params: dict, claims: list[dict], margins: dict) -> str:
    rows, last = [], None
    for c in sorted(claims, key=lambda c: (bool(c.get("ours")), c["section"])):
        # stable: the registry's order within a section; a claim again per WVF protocol
        first = (c["claim"], under_thesis_protocol(c)) != last
        last = (c["claim"], under_thesis_protocol(c))
        setting = _setting_cell(params, c)
        statement = tex_escape(c["statement"]) + (" (ours)" if c.get("ours") else "") \
            + (" [thesis protocol]" if under_thesis_protocol(c) else "")
        if c["verdict"] == "not measured":
            cells = ["--", "--", "--", "--", "not measured", "--"]
        else:
            cells = [str(int(c["n"])) if not missing(c.get("n")) else "--", _effect(c),
                     _closed(c), _p_floor(c), _verdict(c["verdict"]),
                     tex_escape(c.get("thesis_verdict") or "--")]
        rows.append([tex_escape(c["claim"]) if first else "", c["figure"] if first else "",
                     statement if first else "", setting] + cells)
    return table(["Claim", "Fig.", "Statement", "Setting", "$n$", r"$\Delta$ [95\% CI]",
                  "Closed", "$p$ (floor)", "Verdict", "Thesis test"], rows,
                 # the statement and the CI wrap, so that no value widens the table past the page
                 r"ll>{\raggedright\arraybackslash}p{3.3cm}>{\raggedright\arraybackslash}p{1.5cm}"
                 r"r>{\raggedright\arraybackslash}p{2.5cm}rlll",
                 "Each claim against our measurement: the thesis' chapters 4 and 5, then ours. "
                 r"$n$: independent units (runs; transfer: Boxman WVF seeds); $\Delta$: the "
                 "alternative minus its reference (min, max, the fixed negation, or the "
                 r"operator the statement names), the mean paired difference with its t-based "
                 r"95\% CI; closed: the share of the reference's regret (optimum $-$ "
                 r"reference) that $\Delta$ closes; $p$: the exact one-sided paired sign-flip "
                 "test, with the smallest $p$ its $n$ allows. Verdict: reproduced, "
                 "contradicted (excluded at the margin), inconclusive (the test cannot reach "
                 r"$\alpha = 0.05$, or the CI spans 0 and the margin) or untestable (no "
                 "headroom, or it holds by design); margins " + margins_text(margins) + ". The "
                 "thesis test column is the verdict the thesis' own unpaired test gives "
                 "alone.", "tab:claims", long=True, size=r"\footnotesize", colsep="2pt")


def _claim_key(c: dict) -> tuple:
    return tuple(str(c.get(k)) for k in ("claim", "experiment", "setting", "composition",
                                         "operator"))


def _scale_cells(c: dict | None) -> list[str]:
    """A claim row's effect, paired p and verdict at one scale ("--" where not measured)."""
    if c is None or c["verdict"] == "not measured":
        return ["--", "--", "not run" if c is None else "not measured"]
    kind = c.get("kind")
    if kind == "fit":
        effect = f"{percent(c['mean_alt'])} min"
    elif kind in ("by_design", "ratio"):
        effect = f"ratio {num(c['diff'], 2)}"
    else:
        effect = num(c["diff"])
    p = "--" if missing(c.get("p")) else pvalue(c["p"])
    return [effect, p, _verdict(c["verdict"])]


def scales_table(params: dict, claims: list[dict], reference: dict | None) -> str:
    """Each claim row at two scales side by side: the ``reference`` profile's stored claims
    ({"profile", "claims"}) and this run's. With no reference, or when this run is the
    reference profile, one sentence says so instead."""
    own = params["profile_name"]
    if reference is None:
        return "No other profile's claims are stored (\\texttt{store/claims/}).\n"
    if reference["profile"] == own:
        return (f"This run is the \\texttt{{{tex_escape(own)}}} profile's, the scale the "
                "pipeline runs by default; a run of another profile (the thesis' sizes: "
                "\\texttt{paper}) sets its claims beside these, as stored in "
                "\\texttt{store/claims/}.\n")
    ref = {_claim_key(c): c for c in reference["claims"]}
    rows, last = [], None
    for c in sorted(claims, key=lambda c: c["section"]):
        first = (c["claim"], under_thesis_protocol(c)) != last
        last = (c["claim"], under_thesis_protocol(c))
        setting = _setting_cell(params, c)
        rows.append([tex_escape(c["claim"]) if first else "", c["figure"] if first else "",
                     setting] + _scale_cells(ref.get(_claim_key(c))) + _scale_cells(c))
    a, b = tex_escape(reference["profile"]), tex_escape(own)
    intro = (r"Table~\ref{tab:scales} sets each comparison beside the same one at the "
             rf"\texttt{{{a}}} profile's scale, from its stored claims "
             r"(\texttt{store/claims/}), so that what changes with the NEAT budget and the "
             "run counts shows row by row: the effect (alternative minus fixed), its "
             "$p$-value and the verdict at each scale. "
             + scale_flips(params, claims, reference) + "\n\n")
    # two header rows: each scale's three columns under its profile's name
    scales = (rf" & & & \multicolumn{{3}}{{c}}{{\texttt{{{a}}}}} & "
              rf"\multicolumn{{3}}{{c}}{{\texttt{{{b}}}}} \\ \cmidrule(lr){{4-6}}"
              r"\cmidrule(lr){7-9} ")
    return intro + table([scales + "Claim", "Fig.", "Setting", r"$\Delta$", "$p$", "Verdict",
                          r"$\Delta$", "$p$", "Verdict"], rows,
                 "llp{2.2cm}rrlrrl",
                 f"Each claim at two scales: the \\texttt{{{a}}} profile's stored verdict "
                 f"(store/claims/{a}.json) beside this run's (\\texttt{{{b}}}). "
                 r"$\Delta$ = alternative $-$ reference, the mean paired difference (for the "
                 r"symbolic claim the share of min-based fits, for the sample-count claim the "
                 "ratio); $p$ of the paired one-sided test. Settings are this run's; a row "
                 "the other profile did not measure reads ``not run''.",
                 "tab:scales", long=True, size=r"\footnotesize", colsep="2pt")


def scale_flips(params: dict, claims: list[dict], reference: dict) -> str:
    """Which verdicts differ between this run and the reference profile's stored claims, per
    claim, with the effect at each scale (the same WVF sets and runs meet a different NEAT
    budget, so a moved effect is the budget's), in words."""
    ref = {_claim_key(c): c for c in reference["claims"]}
    a, b = tex_escape(reference["profile"]), tex_escape(params["profile_name"])
    flips, turned, kept = defaultdict(list), [], []
    for c in sorted(claims, key=lambda c: c["section"]):
        other = ref.get(_claim_key(c))
        if other is None or "not measured" in (c["verdict"], other["verdict"]) \
                or c["verdict"] == other["verdict"]:
            continue
        if not (missing(c.get("diff")) or missing(other.get("diff"))):
            # the effect changed sign: the other budget found another operator; else the
            # same effect met a narrower or wider interval (the run counts, the noise)
            same_sign = np.sign(float(c["diff"])) == np.sign(float(other["diff"]))
            (kept if same_sign else turned).append(c["claim"])
        flips[c["claim"]].append(
            f"{_setting_cell(params, c)}: {tex_escape(other['verdict'])} at \\texttt{{{a}}} "
            f"($\\Delta = {_plain(other.get('diff'))}$), {tex_escape(c['verdict'])} at "
            f"\\texttt{{{b}}} ($\\Delta = {_plain(c.get('diff'))}$)")
    if not flips:
        return "No verdict differs between the two scales."
    rows = sum(len(v) for v in flips.values())
    listed = "; ".join(f"{tex_escape(k)} ({', '.join(v)})" for k, v in flips.items())
    verb = "differs" if rows == 1 else "differ"
    why = []
    if turned:
        why.append(f"in {integer(len(turned))} the effect changes sign, so the two NEAT "
                   "budgets found different operators on the same WVF sets ("
                   + ", ".join(tex_escape(k) for k in dict.fromkeys(turned)) + ")")
    if kept:
        why.append(f"in {integer(len(kept))} it keeps its sign and only its interval, of "
                   "other run counts and other noise, moves across zero or the margin ("
                   + ", ".join(tex_escape(k) for k in dict.fromkeys(kept)) + ")")
    return (f"{counted(rows, 'verdict')} of {counted(len(flips), 'claim')} {verb} between the "
            f"two scales: {listed}. Of these, " + "; ".join(why) + ".") if why else (
        f"{counted(rows, 'verdict')} of {counted(len(flips), 'claim')} {verb} between the "
        f"two scales: {listed}.")


def _plain(x) -> str:
    return "--" if missing(x) else f"{float(x):.3f}"


def _sample_text(stats: pd.DataFrame) -> str:
    """What a statistics table's means are over, and what its independent units are:
    "10 runs"; "10 genomes from 3 NEAT runs"; "10 runs on 3 Boxman WVF seeds"."""
    first = stats.iloc[0]
    unit = first.get("unit", "runs")
    if unit == "NEAT runs":
        return (f"{int(first.n_samples)} genomes from {int(first.n_units)} NEAT runs (the "
                "paired test is over the runs)")
    if unit == "WVF seeds":
        return (f"{int(first.n_runs)} runs on {int(first.n_units)} Boxman WVF seeds (the "
                "paired test is over the seeds)")
    return f"{int(first.n_runs)} runs"


def _fixed_row(composition: str) -> str:
    """"fixed (min)", "fixed (max)"; the negation's name already says it is fixed."""
    name = _fixed(composition)
    return name if name.startswith("the fixed") else f"fixed ({name})"


def _setting_column(rows: list[list[str]]) -> str:
    """A table's setting column: one line wide, or wrapped where a label is long (F15's
    "independent sampling, NEAT 60 x 60")."""
    longest = max((len(r[0]) for r in rows), default=0)
    return r">{\raggedright\arraybackslash}p{2.3cm}" if longest > 30 else "l"


def stats_table(params: dict, name: str, fig: str, title: str, stats: pd.DataFrame) -> str:
    """Every comparison of one experiment, with the extra statistics (Holm, Wilcoxon,
    probability of improvement)."""
    rows, joined = [], []  # a comparison's rows stay on one page
    for (setting, comp), group in stats.groupby(["setting", "composition"], sort=False):
        first = group.iloc[0]
        joined += [True] * len(group) + [False]
        rows.append([setting_label(params, name, setting), comp.upper(),
                     _fixed_row(comp), num(first.mean_fixed),
                     _ci(first.fixed_ci_lo, first.fixed_ci_hi)] + [""] * 6)
        for r in group.itertuples():
            rows.append(["", "", _operator(r.operator), num(r.mean), _ci(r.ci_lo, r.ci_hi),
                         f"{num(r.diff)} {_ci(r.diff_ci_lo, r.diff_ci_hi)}",
                         pvalue(r.paired_p), f"{_test(r.test)} {pvalue(r.p)}",
                         pvalue(r.p_holm), pvalue(r.wilcoxon_p), num(r.prob_improvement, 2)])
    return table(["Setting", "Comp.", "Operator", "Mean", r"95\% CI", r"$\Delta$ [95\% CI]",
                  "$p_\\text{pair}$", "Thesis test", "$p_\\text{Holm}$", "$p_\\text{W}$",
                  "PoI"], rows, _setting_column(rows) + "llrrrrlrrr",
                 f"{fig}: {title}. Mean over {_sample_text(stats)} "
                 r"with its t-based 95\% CI (cut to the metric's range where it has one); "
                 r"$\Delta$: the mean paired difference with its t-based 95\% CI and "
                 r"$p_\text{pair}$, the exact one-sided sign-flip test the verdicts use; thesis "
                 r"test: the thesis' unpaired test (t or MW) and its $p$, $p_\text{Holm}$: "
                 r"Holm--Bonferroni over the figure, $p_\text{W}$: Wilcoxon signed-rank paired by "
                 r"run; PoI: probability of improvement \citep{agarwal2021precipice}, the share "
                 "of (alternative, fixed) pairs of run means in which the alternative is higher, "
                 "ties counted half.", f"tab:stats-{name}", long=True, size=r"\footnotesize",
                 colsep="2pt", joined=joined)


def stage_group(stage: str) -> str:
    """The stage group of the cost table a DVC stage belongs to."""
    base = stage.split("@")[0]
    if base in ("convergence", "boxman_convergence"):
        return "Convergence counts $N$ (Q-learning, DQN)"
    if base in ("wvf_fr9", "wvf_fr13", "wvf_exact", "wvf_optimal"):
        return "Four Rooms WVF sets (Q-learning, value iteration)"
    if base == "protocol_study":
        return "The WVF protocol study (F14)"
    if base in ("wvf_boxman", "tabulate_boxman"):
        return "Boxman WVF sets (DQN from pixels)"
    if base.startswith("transfer"):
        return "Transfer to Boxman: NEAT runs and tests"
    if base == "pool_boxman":
        base = "test_boxman"
    for kind in ("operator_", "test_"):  # one row per experiment: its NEAT runs and tests
        if base.startswith(kind):
            return rf"Experiment \texttt{{{tex_escape(base[len(kind):])}}}: NEAT runs and tests"
    if base in ("fitness_curve", "symbolic"):
        return "F2's NEAT run and the symbolic fit"
    if base in ("stats", "claims"):
        return "Statistics and claims"
    if base.startswith("figure_"):
        return "Figures"
    return "Other"


def batches_sentence(m: Macros, batches: list[dict], profile: str) -> str:
    """The wall clock of a run made in batches (``scripts/paper_batch.py``'s log), which the
    stage records cannot give: they count stages that ran side by side once each."""
    if not batches:
        return ""
    wall = sum(b["wall_s"] for b in batches)
    workers = sorted({b["workers"] for b in batches})
    m["cost/batches"] = str(len(batches))
    m["cost/batches/wall"] = seconds(wall)
    return (f"These results were computed in {counted(len(batches), 'batch')} "
            r"(\texttt{scripts/paper\_batch.py}) on "
            f"{' or '.join(map(str, workers))} workers, from {batches[0]['started'][:10]} to "
            f"{batches[-1]['started'][:10]}: {seconds(wall)} elapsed in all (the batches' "
            "wall clock; the stages' sum above counts each of the stages that ran side by side "
            "in full), the cheap stages run by hand between batches not included "
            f"({_path(f'store/{profile}/batches.json')})." "\n\n")


def cost(m: Macros, timings: list[dict], batches: list[dict] = (),
         profile: str = "") -> str:
    groups = defaultdict(lambda: [0, 0.0, 0.0])
    for t in timings:
        g = groups[stage_group(t["stage"])]
        g[0] += 1
        g[1] += t["seconds"]
        g[2] += t["cpu_seconds"]
    def hours(x):
        return f"{x / 3600:.2f}"

    rows = [[name, str(n), seconds(wall), hours(cpu)] for name, (n, wall, cpu) in
            sorted(groups.items(), key=lambda kv: -kv[1][2])]
    total = [sum(g[i] for g in groups.values()) for i in range(3)]
    rows.append([r"\midrule Total", str(total[0]), seconds(total[1]), hours(total[2])])
    m["cost/stages"] = str(total[0])
    m["cost/wall"] = seconds(total[1])
    m["cost/cpu"] = seconds(total[2])
    m["cost/cpu/hours"] = hours(total[2])
    return batches_sentence(m, list(batches), profile) + table(
        ["Stage group", "Stages", "Wall clock", "CPU-hours"], rows, "lrrr",
        "Compute cost of the run that produced this paper, by experiment and stage "
        "group, as the pipeline recorded it (stages.timed: wall-clock time and CPU "
        "hours of each stage process, interpreter start and NEAT workers included), "
        "summed over the group's stages; stages that ran at the same time on "
        "different cores count once each. Stages restored from DVC's cache or the "
        "repository's store keep the cost of the run that computed them.", "tab:cost")


PARAMS_CAPTION = "Every parameter of the profile that produced this paper"
"""The start of the parameter table's caption: the reader's check of the text stops there
(a table of keys and values beside each other is no prose)."""


def _source_cell(key: str, value) -> str:
    found = param_source(key, value)
    if found is None:
        raise ValueError(f"params key {key}: no entry of neatcomp.param_sources.SOURCES says "
                         "where its value comes from")
    kind, note = found
    return rf"\textbf{{{kind}}}: {tex_escape(note)}" if kind == THESIS else \
        f"{kind}: {tex_escape(note)}"


def params_table(params: dict) -> str:
    """Every param with its value and where the value comes from (neatcomp.param_sources):
    the thesis (bold, with its passage), ours (with the reason's place), or neat-python."""
    rows, joined = [], []  # a section's name never ends a page alone
    for section, value in params.items():
        if isinstance(value, dict):
            rows.append([rf"\multicolumn{{3}}{{l}}{{\textbf{{{tex_escape(section)}}}}}"])
            joined.append(True)
            for key, leaf in flatten(value):
                joined.append(False)
                rows.append([r"\quad\texttt{" + tex_escape(key) + "}",
                             r"\texttt{" + tex_escape(value_text(leaf)) + "}",
                             _source_cell(f"{section}.{key}", leaf)])
        else:
            joined.append(False)
            rows.append([r"\texttt{" + tex_escape(section) + "}",
                         r"\texttt{" + tex_escape(value_text(value)) + "}",
                         _source_cell(section, value)])
    return table(["Parameter", "Value", "Source"], rows, "lp{3.6cm}p{5.0cm}",
                 PARAMS_CAPTION + " (params.yaml: "
                 "conf/base.yaml with the profile's changes from conf/profile/), and where its "
                 "value comes from: the thesis (with its passage; where this profile's value "
                 "differs from the thesis', it is ours), our choice (the reason in "
                 "docs/choices.md), or neat-python's default.", "tab:params",
                 long=True, size=r"\footnotesize", joined=joined)


BOXMAN_TASKS = ("beige", "blue", "purple", "circle", "square")
"""Boxman's base tasks in the order of its WVF sets' quality rows (the two bounds follow)."""


def _optimal_sets(info: dict) -> list[str]:
    """The seeds of one Boxman level whose every base task's quality prints as 1.00."""
    return [seed for seed, s in info["seeds"].items()
            if all(round(x, 2) == 1.0 for x in s["quality"][:len(BOXMAN_TASKS)])]


def boxman_table(m: Macros, boxman_wvf: dict) -> str:
    rows, remarks = [], []
    for level, info in sorted(boxman_wvf.items()):
        for seed, s in info["seeds"].items():
            q = s["quality"]
            rows.append([percent(level), seed] + [num(x, 2) for x in q])
        m[_key("boxman_wvf", level, "quality")] = num(info["mean_base_quality"], 2)
        optimal, n = _optimal_sets(info), len(info["seeds"])
        if float(level) < 1 and optimal:
            k, seeds = len(optimal), ", ".join(optimal)
            which = ("the only set" if n == 1 else f"all {integer(n)} sets" if k == n else
                     f"{integer(k)} of the {integer(n)} sets")
            remarks.append(
                f" At {percent(level)}, {which} ({'seed' if k == 1 else 'seeds'} {seeds}) "
                f"{'is' if k == 1 else 'are'} already optimal on every base task: a level is "
                "a share of $N$'s training steps, and DQN reaches the optimum sooner on some "
                "seeds, so those runs compose optimal WVFs.")
    return table(["Level", "Seed", *BOXMAN_TASKS, r"$Q_{\min}$", r"$Q_{\max}$"], rows,
                 "llrrrrrrr",
                 "Boxman DQN WVFs: normalised quality of each task's greedy policy (1 = the "
                 "step-limited optimum, 0 = never collects), base tasks then the two bounds."
                 + "".join(remarks), "tab:boxman-wvf")


FACT_VALUE = {"a": ("rise", "plateau_spread"), "b": ("worst_optimal_fraction",),
              "c": ("base_score",), "d": ("and_optimal_fraction_max",)}


def _fact_cell(fact: dict, keys) -> str:
    if fact["holds"] is None:
        return "--"
    values = "/".join(num(fact["value"][k]) for k in keys)
    return (r"\textbf{yes} " if fact["holds"] else "no ") + rf"\scriptsize({values})"


def _facts_shown(summary: dict) -> int:
    return sum(bool(f["holds"]) for f in summary["facts"].values())


def _composes(summary: dict) -> bool:
    return bool(summary["facts"]["b"]["holds"])


def protocol_rank(protocol: list[dict]) -> list[tuple[int, dict]]:
    """The study's pairs with the number of facts each shows: those whose 100% sets compose
    (fact b) first, then by the number, most first (ties in the study's order). The default
    protocol is the first (docs/choices.md): without (b) "100%" is not an optimality level
    on which the fixed operators are provably optimal."""
    return sorted(((_facts_shown(s), s) for s in protocol),
                  key=lambda c: (not _composes(c[1]), -c[0]))


def _pairs(summaries) -> str:
    return join_words([tex_escape(f"{s['learner']} / {s['definition']}") for s in summaries])


def protocol_macros(m: Macros, params: dict, protocol: list[dict]) -> None:
    wvf = params["wvf"]
    learner = wvf["learner"] if isinstance(wvf["learner"], str) else "a custom scheme"
    m["protocol/default"] = tex_escape(f"{learner} / {wvf['convergence']}")
    ranked = protocol_rank(protocol)
    best, first = ranked[0][0], _composes(ranked[0][1])
    m["protocol/best"] = _pairs([s for count, s in ranked
                                 if count == best and _composes(s) == first])
    m["protocol/best/facts"] = str(best)
    m["protocol/best/composes"] = "compose" if first else "do not compose"
    most = max(count for count, _ in ranked)
    m["protocol/most"] = _pairs([s for count, s in ranked if count == most])
    m["protocol/most/facts"] = str(most)
    thesis = protocol_rank(anchored(protocol))
    m["protocol/thesis"] = (tex_escape(thesis[0][1]["learner"]) if thesis and
                            _composes(thesis[0][1]) else "none of the learners")
    m["protocol/env"] = tex_escape(env_words(params["envs"][params["protocol_study"]["env"]]))
    m["protocol/seeds"] = str(len(params["protocol_study"]["seeds"]))
    m["protocol/budget"] = integer(params["protocol_study"]["max_episodes"])
    unreached = [s for s in protocol if s["n"] < 0]
    many = len(unreached) > 1
    m["protocol/unreached"] = "" if not unreached else (
        f"The empty panel{'s' if many else ''}: {_pairs(unreached)} never reached "
        f"{'their' if many else 'its'} $N$ within {m['protocol/budget']} episodes, so "
        f"{'they have' if many else 'it has'} no levels.")


def anchored(protocol: list[dict]) -> list[dict]:
    """The thesis protocol of each learner the study ran with both ``policy`` and
    ``composition``: its levels of the policy N (facts a, c, d) with the sets it calls
    converged trained to composition N (fact b at that N's 100%); where composition N is not
    reached, fact b cannot hold (there is no anchor)."""
    by = {(s["learner"], s["definition"]): s for s in protocol}
    out = []
    for learner in dict.fromkeys(s["learner"] for s in protocol):
        policy, comp = by.get((learner, "policy")), by.get((learner, "composition"))
        if policy is None or comp is None:
            continue
        b = comp["facts"]["b"] if comp["n"] > 0 else {**comp["facts"]["b"], "holds": False,
                                                      "no_anchor": True}
        out.append({"learner": learner, "definition": "policy, converged anchor",
                    "n": policy["n"], "anchor_n": comp["n"],
                    "facts": {**policy["facts"], "b": b}})
    return out


def protocol_table(protocol: list[dict]) -> str:
    """F14's facts: per (learner, N definition), its N and whether each fact holds; then the
    thesis protocol of each learner (:func:`anchored`)."""
    rows = []
    for i, s in enumerate([*protocol, *anchored(protocol)]):
        facts = s["facts"]
        n = integer(s["n"]) if s["n"] > 0 else "not reached"
        if "anchor_n" in s:
            n += " / " + (integer(s["anchor_n"]) if s["anchor_n"] > 0 else "not reached")
        b = facts["b"]
        cells = [_fact_cell(facts[k], FACT_VALUE[k]) if not (k == "b" and b.get("no_anchor"))
                 else "no anchor" for k in "abcd"]
        rows.append([(r"\midrule " if i == len(protocol) else "") + tex_escape(s["learner"]),
                     tex_escape(s["definition"]), n, *cells, str(_facts_shown(s))])
    texts = "; ".join(f"({k}) {tex_escape(v['text'])}"
                      for k, v in protocol[0]["facts"].items())
    return table(["Learner", "$N$ counts", "$N$", "(a)", "(b)", "(c)", "(d)", "Facts"], rows,
                 "llrlllll", "The WVF protocol study (F14): which (learner, definition of "
                 "$N$) shows the facts the thesis states. " + texts + ". In brackets the "
                 "value tested. (a), (c): the base tasks' score (return $-$ floor) / (optimum "
                 "$-$ floor), 1 being optimal, the floor a policy that never ends: its rise "
                 "from the lowest level to 100\\% / its largest distance from 100\\%'s at "
                 "75\\% and above (at least 0.2 / at most 0.05); the score at the lowest level "
                 "(at most 0.5). (b), (d): the fraction of (composition, start) pairs on which "
                 "the fixed operator is optimal: the smallest of AND, OR and NOT at 100\\% (at "
                 "least 0.95); AND's largest at 45--90\\% (below 0.95). --: $N$ not reached "
                 "within the budget. Below the rule, the thesis protocol of each learner: "
                 "levels of its policy $N$, with (b) on the sets it calls converged, trained "
                 "to composition $N$ ($N$: policy / composition; no anchor: composition $N$ "
                 "not reached).", "tab:protocol",
                 size=r"\footnotesize")


N_TEXT = {"composition": "the episodes after which the fixed AND, OR and NOT are optimal on "
                          "every composition and start and stay so",
          "policy": "the episodes after which every base task's greedy policy is optimal and "
                     "stays so (the thesis' return plateau)",
          "values": "the episodes after which every $|Q - Q^*|$ is within "
                    "\\texttt{wvf.value\\_tolerance} and stays so"}
"""What N counts under each definition (``wvf.convergence``), for §3."""


THESIS_NEAT = {"fr9": (3000, 300), "boxman": (800, 80)}
"""The thesis' NEAT budgets, (generations, population): Four Rooms and Boxman (its §4)."""


def scale_text(params: dict) -> str:
    """§6's scale item for this document's profile: whether its NEAT budgets are the
    thesis' (the paper profile's) or, if not, what they are."""
    own = (params["neat"]["generations"], params["neat"]["population"])
    box = params["experiments"]["boxman"].get("neat", params["neat"])
    box = (box["generations"], box.get("population", params["neat"]["population"]))
    name = tex_escape(params["profile_name"])
    if (own, box) == (THESIS_NEAT["fr9"], THESIS_NEAT["boxman"]):
        return (rf"This document's profile, \texttt{{{name}}}, uses the thesis' sizes "
                r"(Table~\ref{tab:params}).")
    return (rf"This document's profile, \texttt{{{name}}}, evolves for {integer(own[0])} "
            f"generations of {integer(own[1])} in Four Rooms and {integer(box[0])} of "
            rf"{integer(box[1])} in Boxman (Table~\ref{{tab:params}}); the \texttt{{paper}} "
            "profile uses the thesis' sizes.")


def learners_text() -> str:
    """What each named WVF learner scheme is, from its deterministic-dynamics settings."""
    from neatcomp.wvf.defaults import LEARNERS

    def said(name):
        c = LEARNERS[name][0]
        behaviour = ("uniformly random actions" if c.epsilon == 1 else
                     rf"$\epsilon$-greedy actions ($\epsilon = {c.epsilon:g}$)")
        goals = ", goals known only once reached" if c.discover_goals else ""
        return (rf"\emph{{{name}}}: {behaviour}, learning rate {c.alpha:g}, "
                rf"$\bar{{Q}}_0 = {c.q_init:g}${goals}")
    return ("; ".join(said(n) for n in LEARNERS) + r" (the \emph{reference} scheme is that "
            r"of the public Boolean-task-algebra code \citep{nangue2020boolean})")


def setup_macros(m: Macros, params: dict) -> None:
    m["profile"] = tex_escape(params["profile_name"])
    neat, testing = params["neat"], params["testing"]
    for k in ("population", "generations", "episodes"):
        m[_key("neat", k)] = integer(neat[k])
    m["neat/sampling"] = tex_escape(neat["sampling"])
    m["testing/episodes"] = integer(testing["episodes"])
    for k in ("population", "episodes"):
        m[_key("fitness_curve", k)] = integer(params["fitness_curve"][k])
    m["testing/validation"] = integer(testing["validation_episodes"])
    for name, exp in params["experiments"].items():
        m[_key(name, "runs")] = str(len(exp["runs"]))
        m[_key(name, "settings")] = str(len(exp["settings"]))
        if "neat" in exp:
            for k in ("population", "generations", "episodes"):
                m[_key(name, "neat", k)] = integer(exp["neat"][k])
    t = params["transfer"]
    m["transfer/runs"] = str(len(t["runs"]))
    m["transfer/source"] = setting_label(params, t["source"]["experiment"],
                                         str(t["source"]["setting"]))
    for kind in ("boxman_neat", "finetune_neat"):
        for k in ("population", "generations", "episodes"):
            m[_key("transfer", kind, k)] = integer(t[kind][k])
    m["wvf/optimal/text"] = (
        "are exact value-iteration sets (\\texttt{wvf.optimal\\_wvfs: exact}), not Q-learned "
        "to convergence as in the thesis: a Q-learned set whose base-task policies are "
        "optimal can keep values far from optimal off those policies, which min and max "
        "then combine" if params["wvf"]["optimal_wvfs"] == "exact" else
        "are Q-learned to convergence as in the thesis: with this document's learner, to "
        "100\\% of the environment's $N$ (under slip, $N$ of policy convergence), one set per "
        "run (\\texttt{wvf.optimal\\_wvfs: learned}); value iteration stays the reference of "
        "the tests and of F5")
    m["wvf/n/text"] = N_TEXT[params["wvf"]["convergence"]]
    m["protocol/learners/text"] = learners_text()
    m["scale/text"] = scale_text(params)
    fr9 = params["wvf"]["fr9"]
    m["wvf/fr9/levels"] = ", ".join(percent(x) for x in fr9["levels"])
    m["wvf/fr9/seeds"] = str(len(fr9["seeds"]))
    m["boxman/seeds"] = str(len(params["boxman"]["seeds"]))


def figure_macros(m: Macros, data: dict) -> None:
    for env, conv in data["convergence"].items():
        if env == "boxman":
            m["conv/boxman/n"] = integer(conv["n_steps"])
            m["conv/boxman/converged"] = "converged" if conv["converged"] else \
                "did not converge within the budget (N is the budget)"
        else:
            m[_key("conv", env, "n")] = integer(conv["n"])
    f2 = data["figures"]["F2"]
    m["F2/generations"] = integer(len(f2))
    m["F2/max/first"] = num(f2.max_fitness.iloc[0], 1)
    m["F2/max/best"] = num(f2.max_fitness.max(), 1)
    m["F2/mean/first"] = num(f2.mean_fitness.iloc[0], 1)
    m["F2/mean/last"] = num(f2.mean_fitness.iloc[-1], 1)
    sym = data["symbolic"]
    m["F3/r2"] = num(sym["r2"])
    breakable = tex_escape(sym["expression"]).replace(",", r",\allowbreak{}").replace(
        "(", r"(\allowbreak{}")
    m["F3/expression"] = r"\texttt{" + breakable + "}"
    m["F3/length"] = counted(len(sym["expression"]), "character")
    m["F3/linear_r2"] = num(sym["linear_r2"])
    a, b, c = sym["linear_coef"]
    m["F3/linear"] = rf"${a:.3f}\,\mathrm{{X0}} {'+' if b >= 0 else '-'} {abs(b):.3f}\," \
                     rf"\mathrm{{X1}} {'+' if c >= 0 else '-'} {abs(c):.3f}$"
    m["F3/shape"] = ("follows a plane as closely as the expression does, so the min in it does "
                     "no work: this operator is a weighted sum of its inputs"
                     if sym["linear_r2"] >= ACCURATE_R2 else
                     "leaves clearly more of the variance unexplained than the expression, so "
                     "the operator's kink matters")
    m["F3/thesis"] = r"\texttt{" + tex_escape(sym["thesis_expression"]) + "}"
    m["F5/ours"], m["F5/thesis"] = f5_sentences(data["figures"]["F5"])
    f13 = data["figures"]["F13"]
    m["F13/nodes"] = counted(int(f13["from"].isna().sum()), "node")
    m["F13/connections"] = counted(int(f13["from"].notna().sum()), "enabled connection")
    f12 = data["figures"]["F12"]
    steps = dict(zip(f12.operator, f12.env_steps, strict=True))
    for op, s in steps.items():
        m[_key("F12/samples", op)] = integer(s)
    if steps.get("boxman"):
        m["F12/samples/ratio"] = num(steps["finetune"] / steps["boxman"], 2)


THESIS_STUCK = {"learned": 3, "min": 12}
"""The states from which the greedy policy never ends its episode, in the thesis' Fig 4.6
(one AND composition at about 60% optimality): its learned operator's and min's."""


def _relative(a: int, b: int, less: str, more: str, same: str) -> str:
    return less if a < b else more if a > b else same


def f5_sentences(f5: pd.DataFrame) -> tuple[str, str]:
    """F5's counts in words, one sentence per experiment: (those under a protocol of ours,
    those under the thesis' (N at the return plateau), compared with the thesis' counts).
    Either is empty where F5 draws no such experiment."""
    ours, thesis = [], []
    for _exp, rows in f5.groupby("experiment", sort=False):
        learned = rows[(rows.operator == "learned") & (rows.wvfs == "learned")]
        fixed = rows[(rows.operator == "min") & (rows.wvfs == "learned")]
        exact = rows[rows.wvfs == "exact"]
        n_l, n_m = int(learned.stuck_states.iloc[0]), int(fixed.stuck_states.iloc[0])
        where = tex_escape(learned.panel.iloc[0].removeprefix("learned, "))
        where = where[:-1] + "$N$" if where.endswith(" N") else where
        thesis_protocol = rows.convergence.iloc[0] == "policy"
        where = (r"In \figref{F5}'s bottom row, at " if thesis_protocol else "At ") + where
        if n_l == n_m == 0:
            text = (f"{where}, the greedy policies of the learned AND and of min end their "
                    "episode from every state")
        else:
            text = (f"{where}, the greedy policy of the learned AND never ends its episode "
                    f"from {counted(n_l, 'state') if n_l else 'no state'} and min's from "
                    f"{integer(n_m) if n_m else 'none'}")
        if not exact.empty:
            n_x = int(exact.stuck_states.iloc[0])
            text += (" (min on the exact WVFs: " + (integer(n_x) if n_x else "none")
                     + (", as the Boolean algebra's optimality requires)" if n_x == 0 else
                        ", although the Boolean algebra is optimal on exact WVFs)"))
        same = np.array_equal(learned.sort_values("state").action.to_numpy(),
                              fixed.sort_values("state").action.to_numpy())
        text += "; the two policies are identical." if same else "."
        if thesis_protocol:
            t_l, t_m = THESIS_STUCK["learned"], THESIS_STUCK["min"]
            agree = "as in the thesis" if (n_l < n_m) == (t_l < t_m) else "unlike the thesis"
            text += (f" The thesis counts {t_l} for its learned AND and {t_m} for min at about "
                     "60\\% (its Fig.~4.6): min's count here is "
                     f"{_relative(n_m, t_m, 'lower than', 'higher than', 'the same as')} the "
                     f"thesis' and, {agree}, the learned AND is stuck in "
                     + _relative(n_l, n_m, "fewer states than", "more states than",
                                 "as many states as") + " min.")
            thesis.append(text)
        else:
            ours.append(text)
    return " ".join(ours), " ".join(thesis)


def _ids(rows: list[dict]) -> str:
    """"C4.6a (4 settings), C5.3a": the claims of some rows, in order."""
    count = defaultdict(int)
    for c in rows:
        count[c["claim"]] += 1
    return ", ".join(f"{k} ({n} settings)" if n > 1 else k for k, n in count.items())


def why_claims_fail(params: dict, claims: list[dict], synthesis: list[dict],
                    symbolic: dict) -> str:
    """A paragraph that groups the thesis' rows that are not reproduced by why: no headroom,
    too few runs, the affine learned AND, selection noise (F15), near-optimal Boxman sets, a
    transfer source that loses where it was learned. Each sentence only where its rows are."""
    thesis = [c for c in claims if not c.get("ours") and c["verdict"] != "reproduced"
              and c["verdict"] != "not measured" and not under_thesis_protocol(c)]
    out = []
    room = [c for c in thesis if c["verdict"] == "untestable"
            and c["kind"] in ("better", "no_better")]
    if room:
        out.append(rf"\emph{{No headroom}} ({len(room)} rows: {_ids(room)}): the reference "
                   "is within the margin of the optimum, so nothing can beat it (and an "
                   "``advantage'' claim there holds trivially).")
    weak = [c for c in thesis if c["verdict"] == "inconclusive"
            and not missing(c.get("p_floor")) and c["p_floor"] > ALPHA]
    if weak:
        n = min(int(c["n"]) for c in weak)
        out.append(rf"\emph{{Too few independent units}} ({len(weak)} rows: {_ids(weak)}): "
                   rf"at $n = {n}$ the paired test cannot go below $p = {0.5 ** n:g}$.")
    and_rows = [c for c in thesis if c["composition"] == "and" and c["operator"] == "learned"
                and c["verdict"] == "contradicted" and c["diff"] < 0]
    fits = symbolic.get("runs", [])
    if and_rows and fits:
        planes = sum(f["linear_r2"] >= ACCURATE_R2 for f in fits)
        out.append(rf"\emph{{The learned AND is nearly affine}} ({_ids(and_rows)}): a plane "
                   rf"fits {planes} of the {len(fits)} learned ANDs at 100\% with "
                   rf"$R^2 \ge {ACCURATE_R2}$, and an affine function of $q_1, q_2$ cannot "
                   "be min, so it loses where min is optimal.")
    noise = {p["setting"]: p for p in synthesis if p["experiment"] == "budget_large"}
    if {"independent", "exact"} <= set(noise):
        out.append(r"\emph{Selection noise}: at F15's largest budget the learned AND minus "
                   rf"min is {num(noise['independent']['diff'])} with independent sampling "
                   rf"and {num(noise['exact']['diff'])} with exact sampling, so part of a "
                   "learned operator's shortfall is the noise of choosing genomes on few "
                   "sampled episodes.")
    box = [c for c in thesis if c["experiment"] in ("boxman", "transfer")
           and not missing(c.get("regret"))]
    if box:
        lo, hi = min(c["regret"] for c in box), max(c["regret"] for c in box)
        out.append(rf"\emph{{Near-optimal Boxman sets}} ({_ids(box)}): the fixed operators "
                   rf"are only {num(lo)} to {num(hi)} below the optimum there, which leaves a "
                   "small effect to find with three WVF seeds.")
    src = params.get("transfer", {}).get("source", {})
    source = next((c for c in claims if c["claim"] == "C4.6a" and c["verdict"] != "not measured"
                   and c["experiment"] == src.get("experiment")
                   and float(c["setting"]) == float(src.get("setting", -1))), None)
    zero = next((c for c in thesis if c["claim"] == "C5.4a"), None)
    if source is not None and zero is not None:
        out.append(rf"\emph{{A transfer source that loses at its source}} (C5.4a): the "
                   rf"zero-shot AND is the one learned at {percent(float(src['setting']))}, "
                   rf"which is {num(source['diff'])} against min there.")
    if not out:
        return "Every claim row of the thesis is reproduced at this scale.\n"
    return ("The thesis' rows that are not reproduced fall into these groups. "
            + " ".join(out) + "\n")


def margins_text(margins: dict) -> str:
    """The verdicts' margins in words: "0.05 return and 0.01 success rate"."""
    return (f"{num(margins['mean_return'], 2)} return and "
            f"{num(margins['success_rate'], 2)} success rate")


def under_thesis_protocol(c: dict) -> bool:
    """Whether a claim row is judged again under the thesis' WVF protocol (N at the return
    plateau); rows written before there were two protocols are not."""
    return c.get("protocol") == "thesis"


def _outcomes(rows: list[dict]) -> str:
    """"untestable at 4 settings" or "reproduced at 2 settings and inconclusive at 2"."""
    count = defaultdict(int)
    for c in rows:
        count[c["verdict"]] += 1
    parts = [f"{v} at {n} setting{'s' if n > 1 else ''}" for v, n in count.items()]
    return " and ".join(parts) if len(parts) < 3 else ", ".join(parts[:-1]) + " and " + parts[-1]


def headline_dependence(claims: list[dict], convergence: dict) -> str:
    """One sentence: the headline claim's (C4.6a's) verdicts under each WVF protocol, with
    the N each counts and how far min is from the optimum there."""
    def part(protocol: bool, env: str, what: str) -> str | None:
        rows = [c for c in claims if c["claim"] == "C4.6a" and under_thesis_protocol(c) ==
                protocol and c["verdict"] != "not measured"]
        if not rows or env not in convergence:
            return None
        regrets = [c["regret"] for c in rows if not missing(c.get("regret"))]
        room = (f"min {num(min(regrets))} to {num(max(regrets))} below the optimum"
                if regrets else "min's regret not measured")
        return (f"with $N$ {what} ($N = {integer(convergence[env]['n'])}$ episodes; {room}) "
                f"it is {_outcomes(rows)}")

    parts = [p for p in (part(False, "fr9", "the episodes after which every composition is "
                              "optimal, ours"),
                         part(True, "fr9_plateau", "the base tasks' return plateau, the "
                              "thesis'")) if p]
    if not parts:
        return ""
    return (r"The headline claim, that a learned AND beats min at 45--90\% optimality "
            r"(C4.6a), depends on what 100\% means: " + "; ".join(parts) + ".")


def claim_macros(m: Macros, claims: list[dict], margins: dict) -> None:
    """Counts of the four outcomes over the thesis' claim rows under our WVF protocol, and a
    sentence each for the thesis' rows judged again under its own protocol and for ours."""
    thesis = [c for c in claims if not under_thesis_protocol(c) and not c.get("ours")]
    verdicts = [c["verdict"] for c in thesis]
    m["claims/thesis/rows"] = str(len(verdicts))
    m["claims/thesis/ids"] = str(len({c["claim"] for c in thesis}))
    for outcome in OUTCOMES:
        m[_key("claims", "thesis", outcome)] = str(verdicts.count(outcome))
    unmeasured = verdicts.count("not measured")
    m["claims/thesis/not_measured/text"] = "" if not unmeasured else (
        f"; {unmeasured} comparison{' is' if unmeasured == 1 else 's are'} not measured "
        "at this scale")
    m["claims/margins"] = margins_text(margins)
    plateau = [c["verdict"] for c in claims if under_thesis_protocol(c) and not c.get("ours")]
    m["claims/plateau/text"] = "" if not plateau else (
        f" Judged again on WVF sets made under the thesis' protocol, "
        f"{counted(len(plateau), 'further comparison')} "
        f"{'gives' if len(plateau) == 1 else 'give'} "
        + join_words([f"{integer(plateau.count(o))} {o}" for o in OUTCOMES
                      if plateau.count(o)]) + ".")
    own = [c["verdict"] for c in claims if c.get("ours") and not under_thesis_protocol(c)]
    n_own = own.count("reproduced")
    m["claims/ours/text"] = "" if not own else (
        f" Of the rows of our own claims, {integer(n_own)} of {integer(len(own))} "
        f"{'is' if n_own == 1 else 'are'} reproduced under our protocol.")


def _path(path: str) -> str:
    """A file path in typewriter type that may break after each slash or dot."""
    return r"\texttt{" + tex_escape(path).replace("/", r"/\allowbreak{}").replace(
        ".", r".\allowbreak{}") + "}"


def provenance_text(prov: dict, profile: str) -> str:
    """The code behind the document: the commits of the batches that computed a stored
    profile (or that it was computed in its workspace), the lock file's MD5, and the
    fingerprint of the code that built it (the MD5 of the code stage's record of the paper
    stage's files)."""
    commits = prov["commits"]
    shown = [rf"\texttt{{{c[:10]}}}" for c in commits[:3]]
    listed = join_words(shown) if len(commits) <= 3 else ", ".join(shown) + ", ..."
    where = _path(f"store/{profile}/batches.json")
    if not commits:
        ran = ("No stored batch computed these results: they were computed in this "
               f"document's workspace ({_path('results/code/')} names every stage's files and "
               "their MD5s)")
    elif len(commits) == 1:
        ran = f"The batches that computed stored results ran at commit {listed} ({where})"
    else:
        ran = (f"The batches that computed stored results ran at {len(commits)} commits "
               f"({listed}; {where})")
    return (rf"{ran}, in the environment locked by \texttt{{constraints.txt}} (MD5 "
            rf"\texttt{{{prov['lock'][:12]}}}). The code that built this document has the "
            rf"fingerprint \texttt{{{prov['built'][:12]}}} (the MD5 of "
            f"{_path('results/code/stages.paper.json')}).")


THESIS_COMPOSITIONS = {"9x9": 13, "13x13": 1083}
"""The disjunction counts the thesis reports (both in its §4.7)."""

THESIS_BOXMAN_STEPS = 1_000_000
"""The training steps of the thesis' 50% Boxman WVFs (its Fig. 5.2): half its N."""


def deviation_macros(m: Macros, params: dict, data: dict) -> None:
    """§6's sentences that depend on the profile and its results: the OR counts beside the
    thesis', Boxman's N beside the thesis' and the NEAT set-up that the thesis does not
    name."""
    from neatcomp.envs.fourrooms import GOAL_CELLS
    from neatcomp.tasks import compositions, pairwise_base_desired

    ours = {layout: len(compositions("or", pairwise_base_desired(len(GOAL_CELLS[layout]))))
            for layout in THESIS_COMPOSITIONS}
    m["deviations/or_counts"] = (
        " and ".join(f"{integer(n)} on {k}" for k, n in ours.items())
        + ", where the thesis reports "
        + " and ".join(integer(THESIS_COMPOSITIONS[k]) for k in ours)
        + " without saying which pairs it left out")
    box = data["convergence"]["boxman"]
    m["deviations/boxman_n"] = (
        f"on this implementation ({integer(box['n_steps'])} steps"
        + ("" if box["converged"] else ", the budget: not converged")
        + f"); the thesis trains its 50\\% sets for {integer(THESIS_BOXMAN_STEPS)} steps "
        f"(its Fig.~5.2), which puts its $N$ near {integer(2 * THESIS_BOXMAN_STEPS)}")
    neat = params["neat"]
    hidden = counted(int(neat["num_hidden"]), "hidden node")
    pruning = ("; after each reproduction, hidden nodes with no enabled path to the output are "
               r"removed (\texttt{neat.prune\_dead\_nodes}), which leaves what a network "
               "computes unchanged and keeps long runs from slowing down"
               if neat.get("prune_dead_nodes") else "")
    m["deviations/neat"] = (
        f"neat-python {tex_escape(data['neat_version'])}, released after the thesis, which "
        f"names no version; each initial genome has {hidden} besides its inputs and output, "
        "a number the thesis does not give" + pruning)


def threats_section(params: dict, data: dict) -> str:
    """§ Threats to validity: what could make this document's verdicts wrong about the
    thesis' claims, each with this run's own numbers."""
    from neatcomp.envs import make_env

    conv = data["convergence"]
    box = conv["boxman"]
    world = make_env(box["env"])
    budget = params["boxman"]["convergence"]["max_steps"]
    ratio = box["n_steps"] / budget
    censored = ("did not converge within the budget, so its $N$ is the budget itself"
                if not box["converged"] else
                f"converged at {integer(box['n_steps'])} steps, "
                f"{percent(ratio)} of the {integer(budget)}-step measuring budget"
                + ("; that close to the budget, a later plateau would not have been seen"
                   if ratio > 0.8 else ""))
    t, seeds = params["transfer"], params["boxman"]["seeds"]
    shared = len(t["runs"]) > len(seeds)
    items = [
        r"\textbf{Which $N$, which ``optimal''.} The thesis defines neither the learner of its "
        r"WVFs nor what its $N$ counts. This document's levels count from "
        rf"\res{{protocol/default}} ($N = {integer(conv['fr9']['n'])}$ on 9x9), and the "
        r"thesis protocol's from the base tasks' return plateau ($N = "
        + integer(conv["fr9_plateau"]["n"]) + r"$), with its converged sets trained to "
        r"composition convergence. The two readings give the fixed operators different "
        r"room, so a verdict under one says nothing of the other; both are reported.",
        rf"\textbf{{neat-python {tex_escape(data['neat_version'])} and our NEAT choices.}} "
        r"The thesis names neither its NEAT library's version nor the settings §3.3 leaves "
        r"open; ours (Table~\ref{tab:params}, \texttt{docs/choices.md}) may search "
        r"differently from its own.",
        rf"\textbf{{Boxman is small.}} Its grid has {counted(world.world.n_states, 'state')} "
        rf"({integer(len(world.start_states))} start states): the pixels reach the operators "
        r"only through the DQN's value estimates, so Boxman tests composition on WVFs that "
        r"function approximation has degraded, not composition in a large state space.",
        rf"\textbf{{Censored $N$.}} Boxman's DQN {censored}.",
        r"\textbf{Seed reuse.} Run $r$ of every Four Rooms experiment uses WVF seed $r$, so "
        r"experiments at one level share their sets and are not independent of each other"
        + (rf"; the {integer(len(t['runs']))} transfer runs share "
           rf"{counted(len(seeds), 'Boxman WVF seed')}, and the paired test counts each "
           r"shared set once" if shared else "") + ".",
        r"\textbf{Selection.} A run's operator is chosen on validation episodes and tested on "
        r"others. The thesis (its §4.4) reports the best-performing network of each run on "
        r"the configurations it tests on; the best of several candidates on the same episodes "
        r"is biased upwards by their noise, which may explain part of its stronger results.",
    ]
    return ("\\section{Threats to validity}\n\\label{sec:threats}\n\n\\begin{itemize}\n"
            + "\n".join(rf"\item {item}" for item in items) + "\n\\end{itemize}\n")


def render(data: dict) -> dict[str, str]:
    """``data``: params (dict), tables ([(name, figure, title)] of the statistics tables in
    the paper's order), stats and tidy ({table: DataFrame}), claims (list),
    reference_claims (a profile's stored claims.json to set beside them, or None), margins
    (the verdicts' margin per metric),
    convergence ({env: dict}), symbolic (dict), boxman_wvf ({level: dict}), figures
    ({Fk: DataFrame}), timings (list of dicts), batches (the log of the batches that
    computed a stored profile, or empty), protocol (F14's summaries in the study's order).
    Returns {file name: LaTeX}."""
    params = data["params"]
    stats = {name: with_directions(df) for name, df in data["stats"].items()}
    m = Macros()
    setup_macros(m, params)
    figure_macros(m, data)
    tables = data["tables"]
    for name, _fig, _title in tables:
        stats_macros(m, params, name, stats[name], data["tidy"][name])
    budget_macros(m, params, stats)
    claim_macros(m, data["claims"], data["margins"])
    m["claims/headline/dependence"] = headline_dependence(data["claims"], data["convergence"])
    m["provenance/text"] = provenance_text(data["provenance"], params["profile_name"])
    protocol_macros(m, params, data["protocol"])
    deviation_macros(m, params, data)
    ref = data.get("reference_claims")
    m["claims/reference/text"] = "" if not ref or ref["profile"] == params["profile_name"] \
        else (r", except the verdicts of Table~\ref{tab:scales} and \figref{F16} that the "
              rf"\texttt{{{tex_escape(ref['profile'])}}} profile's stored run gives")
    files = {
        "gen-protocol.tex": protocol_table(data["protocol"]),
        "gen-summary.tex": summary_table(params, stats, tables),
        "gen-claims.tex": claims_table(params, data["claims"], data["margins"]),
        "gen-why.tex": why_claims_fail(params, data["claims"], data["synthesis"],
                                       data["symbolic"]),
        "gen-scales.tex": scales_table(params, data["claims"], data.get("reference_claims")),
        "gen-stats.tex": "\n".join(stats_table(params, name, fig, title, data["stats"][name])
                                   for name, fig, title in tables),
        "gen-params.tex": params_table(params),
        "gen-boxman.tex": boxman_table(m, data["boxman_wvf"]),
        "gen-cost.tex": cost(m, data["timings"], data.get("batches", []), params["profile_name"]),
        "gen-threats.tex": threats_section(params, data),
    }
    files["gen-results.tex"] = m.render()
    return files

"""One function per figure of spec S11: data in, matplotlib figure out.

Each returns ``(figure, tidy DataFrame of exactly what is drawn)``. Colours and order of
operators are fixed across figures.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import matplotlib

matplotlib.use("Agg")

import matplotlib.colors  # noqa: E402
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from neatcomp.stats import METRIC_BOUNDS, mean_ci  # noqa: E402

OPERATOR_ORDER = ["fixed", "learned", "learned_exact", "fixed_pool", "learned_pool", "boltzmann",
                  "logsumexp", "mellowmax"]
OPERATOR_LABEL = {"fixed": "fixed (Boolean algebra)", "learned": "learned (NEAT)",
                  "learned_exact": "learned, exact sampling (ours)",
                  "fixed_pool": "fixed, on the pooled runs",
                  "learned_pool": "learned, pooled over runs",
                  "boltzmann": "Boltzmann", "logsumexp": "LogSumExp", "mellowmax": "MellowMax"}
COLOURS = {"fixed": "#d62728", "learned": "#1f77b4", "boltzmann": "#2ca02c",
           "logsumexp": "#9467bd", "mellowmax": "#ff7f0e", "optimal": "black",
           "zero_shot": "#8c564b", "zero_shot_scaled": "#bcbd22", "boxman": "#1f77b4",
           "finetune": "#17becf", "learned_pool": "#aec7e8",
           "fixed_pool": "#ff9896", "learned_exact": "#e377c2"}
SAMPLING_COLOURS = {"independent": "#1f77b4", "shared": "#ff7f0e", "exact": "#e377c2"}
SOURCE_ORDER = ["zero_shot", "zero_shot_scaled", "boxman", "finetune", "fixed"]
SOURCE_LABEL = {"zero_shot": "Four Rooms,\nzero-shot", "zero_shot_scaled":
                "Four Rooms, zero-shot,\nrescaled (ours)", "boxman": "learned in\nBoxman",
                "finetune": "Four Rooms,\nfine-tuned", "fixed": "min"}


def _summaries(tidy: pd.DataFrame, metric: str, by: list[str]) -> pd.DataFrame:
    rows = []
    for key, g in tidy[tidy.metric == metric].groupby(by, sort=False):
        m, lo, hi = mean_ci(g["value"].to_numpy(), bounds=METRIC_BOUNDS.get(metric))
        rows.append(dict(zip(by, key if isinstance(key, tuple) else (key,), strict=True),
                         mean=m, ci_lo=lo, ci_hi=hi, n=len(g)))
    return pd.DataFrame(rows)


def _markers(stats: pd.DataFrame | None):
    """The significance marker of each (setting, composition, operator) whose test is
    significant: "ns" is not drawn (several at one place print over each other and over the
    error bars' caps); the legend's key says that unmarked means not significant."""
    if stats is None or stats.empty:
        return {}
    return {(str(r.setting), r.composition, r.operator): r.marker for r in stats.itertuples()
            if r.marker and r.marker != "ns"}


def _legend_entries(ax, stats: pd.DataFrame | None, versus: str):
    """The legend's handles and labels, with the key to the markers last when there are
    statistics."""
    return _with_marker_key(*ax.get_legend_handles_labels(), stats, versus)


def _with_marker_key(handles: list, labels: list, stats: pd.DataFrame | None, versus: str):
    if stats is not None and not stats.empty:
        handles.append(plt.Line2D([], [], ls="none"))
        labels.append(f"* to ****: beats {versus}\n(thesis test; unmarked: n.s.)")
    return handles, labels


def along_axis(tidy: pd.DataFrame, stats: pd.DataFrame | None, metric: str, x_values: dict,
               xlabel: str, title: str, ylabel: str = "mean return per episode"):
    """Operators' mean (95% CI over runs) against a setting axis, with the optimum dashed and
    significance markers (vs fixed) above each alternative where its test is significant
    (F4, F6, F7, F9).

    ``x_values`` maps setting strings to positions (e.g. "0.15" -> 15).
    """
    return along_axis_panels([Panel(tidy, stats, x_values, title)], metric, xlabel, ylabel=ylabel)


@dataclass(frozen=True)
class Panel:
    """One panel of :func:`along_axis_panels`: a statistics table's tidy rows and tests,
    setting -> x position, its title, and tick labels for positions that are not numbers
    (e.g. {115: "conv."})."""

    tidy: pd.DataFrame
    stats: pd.DataFrame | None
    x_values: dict
    title: str
    tick_labels: dict = field(default_factory=dict)


def along_axis_panels(panels: list[Panel], metric: str, xlabel: str, suptitle: str = "",
                      ylabel: str = "mean return per episode"):
    """:func:`along_axis` side by side, one panel per table (F4 and F6: one per WVF
    protocol), on one y axis and one legend; the tidy frame gains a ``panel`` column (its
    index) when there are several."""
    fig, axes = plt.subplots(1, len(panels), figsize=(6.4 if len(panels) == 1 else 5.2 *
                                                      len(panels), 4.0 if len(panels) == 1
                                                      else 4.4), sharey=True, squeeze=False)
    frames, entries = [], {}
    for k, (ax, panel) in enumerate(zip(axes[0], panels, strict=True)):
        summ = _along_axis_on(ax, panel, metric)
        frames.append(summ.assign(panel=k) if len(panels) > 1 else summ)
        ax.set_xlabel(xlabel)
        handles, labels = _legend_entries(ax, panel.stats, "fixed")
        entries.update({lab: h for h, lab in zip(handles, labels, strict=True)
                        if lab not in entries})
    axes[0][0].set_ylabel(ylabel)
    key = [lab for lab in entries if lab.startswith("* to")]
    labels = [lab for lab in entries if lab not in key] + key
    if len(panels) == 1:
        axes[0][0].legend([entries[lab] for lab in labels], labels, fontsize=7,
                          loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=3,
                          frameon=False)
    else:
        fig.legend([entries[lab] for lab in labels], labels, fontsize=7, loc="lower center",
                   ncol=min(len(labels), 5), frameon=False)
    if suptitle:
        fig.suptitle(suptitle, fontsize=10)
    fig.tight_layout(rect=(0, 0.1, 1, 1) if len(panels) > 1 else None)
    return fig, pd.concat(frames, ignore_index=True)


def _along_axis_on(ax, panel: Panel, metric: str) -> pd.DataFrame:
    tidy = panel.tidy.copy()
    tidy["setting"] = tidy["setting"].astype(str)
    summ = _summaries(tidy, metric, ["setting", "operator"])
    summ["x"] = summ["setting"].map(panel.x_values)
    marks = _markers(panel.stats)
    comp = tidy["composition"].iloc[0]
    ops = [o for o in OPERATOR_ORDER if o in set(summ["operator"])]
    xs = sorted(set(summ["x"]))
    span = (xs[-1] - xs[0]) if len(xs) > 1 else 10.0
    width = 0.012 * span  # a small horizontal dodge so the error bars do not overlap
    # the optimum as a wide pale band under every series, so that a fixed operator on it
    # leaves it visible; the exact-sampling ceiling dotted and hollow, beneath the others
    opt = summ[summ.operator == "optimal"].sort_values("x")
    if len(opt):
        ax.plot(opt["x"], opt["mean"], color="0.6", lw=6, alpha=0.45, zorder=1,
                solid_capstyle="round", label="optimal")
    for k, op in enumerate(ops):
        d = summ[summ.operator == op].sort_values("x")
        off = (k - (len(ops) - 1) / 2) * width
        ceiling = op == "learned_exact"
        ax.errorbar(d["x"] + off, d["mean"], yerr=[d["mean"] - d["ci_lo"], d["ci_hi"] - d["mean"]],
                    fmt="o:" if ceiling else "o-", ms=4, capsize=3, lw=1.2, color=COLOURS[op],
                    mfc="white" if ceiling else COLOURS[op], zorder=2 if ceiling else 3,
                    label=OPERATOR_LABEL[op])
        if op != "fixed":
            for r in d.itertuples():
                if mk := marks.get((r.setting, comp, op)):
                    ax.annotate(mk, (r.x + off, r.ci_hi), textcoords="offset points",
                                xytext=(0, 3), ha="center", fontsize=7, color=COLOURS[op])
    ax.set_title(panel.title, fontsize=10)
    ax.set_xticks(xs)
    if panel.tick_labels:
        ax.set_xticklabels([panel.tick_labels.get(x, f"{x:g}") for x in xs])
    ax.grid(alpha=0.3)
    return summ


def budget_curve(stats: pd.DataFrame, title: str, panel_titles: list[str] | None = None):
    """F15: learned minus fixed (t-based 95% CI of the difference paired by run) against the
    NEAT budget, generations x population on a log axis, one line per sampling mode; zero
    dashed. ``stats`` has the statistics table's ``diff``, ``diff_ci_lo``, ``diff_ci_hi``
    with ``sampling``, ``generations``, ``population`` and ``runs``; with a ``panel``
    column (0, 1, ...: one per WVF protocol) each panel is drawn side by side, titled by
    ``panel_titles``, on one y axis."""
    data = stats.assign(evaluations=stats["generations"] * stats["population"])
    data = data.sort_values("evaluations", kind="stable")
    if "panel" not in data:
        data = data.assign(panel=0)
    n = int(data["panel"].max()) + 1
    fig, axes = plt.subplots(1, n, figsize=(6.4 if n == 1 else 5.2 * n, 4.0 if n == 1 else 4.4),
                             sharey=True, squeeze=False)
    for p, ax in enumerate(axes[0]):
        _budget_panel(ax, data[data.panel == p])
        if panel_titles:
            ax.set_title(panel_titles[p], fontsize=9)
    axes[0][0].set_ylabel("learned AND minus min (mean return)")
    if n == 1:
        axes[0][0].set_title(title, fontsize=10)
        axes[0][0].legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=4,
                          frameon=False)
        fig.tight_layout()
    else:
        handles, labels = axes[0][0].get_legend_handles_labels()
        fig.legend(handles, labels, fontsize=7, loc="lower center", ncol=4, frameon=False)
        fig.suptitle(title, fontsize=10)
        fig.tight_layout(rect=(0, 0.08, 1, 1))
    cols = ["sampling", "generations", "population", "evaluations", "level", "runs", "diff",
            "diff_ci_lo", "diff_ci_hi", "mean", "mean_fixed", "p", "marker"]
    return fig, data[(["panel"] if n > 1 else []) + cols].reset_index(drop=True)


def _budget_panel(ax, data: pd.DataFrame) -> None:
    modes = [m for m in SAMPLING_COLOURS if m in set(data["sampling"])]
    for k, mode in enumerate(modes):
        d = data[data.sampling == mode]
        x = d["evaluations"] * 1.04 ** (k - (len(modes) - 1) / 2)  # a small dodge
        ax.errorbar(x, d["diff"], yerr=[d["diff"] - d["diff_ci_lo"], d["diff_ci_hi"] - d["diff"]],
                    fmt="o-", ms=4, capsize=3, lw=1.2, color=SAMPLING_COLOURS[mode],
                    label=f"{mode} sampling")
    ax.axhline(0.0, color="black", ls="--", lw=1, label="min (fixed AND)")
    ticks = data.drop_duplicates("evaluations")
    ax.set_xscale("log")
    ax.set_xticks(ticks["evaluations"])
    ax.set_xticklabels([f"{g} x {p}" for g, p in zip(ticks["generations"], ticks["population"],
                                                     strict=True)])
    ax.minorticks_off()
    ax.set_xlabel("NEAT budget (generations x population)")
    ax.grid(alpha=0.3)


SYNTHESIS_MARKERS = {"and": "o", "or": "s", "not": "^"}


def _symlog_ticks(axis, linthresh: float, low: float, high: float) -> None:
    """Ticks of a symlog axis at 0 and at the powers of ten beyond its linear part only:
    inside it the axis is compressed, and ticks there print over the one at 0."""
    powers = [10.0 ** k for k in range(-6, 7) if linthresh <= 10.0 ** k <= max(abs(low),
                                                                               abs(high))]
    ticks = sorted({0.0, *powers, *(-t for t in powers if -t >= low)})
    axis.set_major_locator(matplotlib.ticker.FixedLocator(ticks))
    axis.set_minor_locator(matplotlib.ticker.NullLocator())


def regret_synthesis(points: pd.DataFrame, margins: dict, names: dict, title: str):
    """F16: per experiment, setting and composition, the learned operator minus the fixed
    one (t-based 95% CI over independent units) against the fixed operator's regret, one
    panel per metric; symlog axes (linear within ten margins), the margins shaded.
    ``points``: the claims' synthesis rows with a ``scale`` column (the profile); the first
    scale is drawn filled, the others hollow. ``names``: the legend's name of each
    experiment."""
    metrics = [m for m in ("mean_return", "success_rate") if m in set(points["metric"])]
    scales = list(dict.fromkeys(points["scale"]))
    experiments = list(dict.fromkeys(points["experiment"]))
    n_series = points[points["scale"] == scales[0]].groupby(
        ["experiment", "composition"]).ngroups
    legend_h = 0.4 + 0.13 * -(-n_series // 4)  # four columns of entries below the panels
    height = 4.2 + legend_h
    fig, axes = plt.subplots(1, len(metrics), figsize=(4.6 * len(metrics) + 0.6, height),
                             squeeze=False)
    colours = {e: plt.get_cmap("tab20")(i % 20) for i, e in enumerate(experiments)}
    for ax, metric in zip(axes[0], metrics, strict=True):
        m = margins[metric]
        d = points[points.metric == metric]
        for (scale, exp, comp), g in d.groupby(["scale", "experiment", "composition"],
                                               sort=False):
            filled = scale == scales[0]
            ax.errorbar(g["regret"].clip(lower=0.0), g["diff"],
                        yerr=[g["diff"] - g["diff_ci_lo"], g["diff_ci_hi"] - g["diff"]],
                        fmt=SYNTHESIS_MARKERS.get(comp, "o"), ms=5, capsize=2, lw=0.8,
                        color=colours[exp], mfc=colours[exp] if filled else "white",
                        label=f"{names.get(exp, exp)}: {comp.upper()}" if filled else None)
        ax.axhspan(-m, m, color="grey", alpha=0.2, lw=0)
        ax.axvspan(0, m, color="grey", alpha=0.2, lw=0)
        ax.axhline(0.0, color="black", lw=0.8)
        # both axes span orders of magnitude (NOT gains of 20 beside AND gains of 0.1):
        # linear within ten margins, logarithmic beyond
        ax.set_xscale("symlog", linthresh=10 * m)
        ax.set_yscale("symlog", linthresh=10 * m)
        ax.set_xlim(left=0.0, right=max(float(d["regret"].max()) * 1.5, 20 * m))
        low, high = ax.get_ylim()  # room for the markers at the extremes, not half of one
        ax.set_ylim(low * 1.5 if low < -10 * m else low, high * 1.5 if high > 10 * m else high)
        _symlog_ticks(ax.xaxis, 10 * m, 0.0, ax.get_xlim()[1])
        _symlog_ticks(ax.yaxis, 10 * m, *ax.get_ylim())
        name = metric.replace("_", " ")
        ax.set_xlabel(f"regret of the fixed operator ({name})")
        ax.set_ylabel(f"learned minus fixed ({name})")
        ax.grid(alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    for ax in axes[0][1:]:
        more = ax.get_legend_handles_labels()
        handles, labels = handles + more[0], labels + more[1]
    keep = dict(zip(labels, handles, strict=True))
    fig.legend(list(keep.values()), list(keep.keys()), fontsize=7, loc="lower center",
               ncol=4, frameon=False)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0, legend_h / height, 1, 1))
    return fig, points.reset_index(drop=True)


def grouped_bars(tidy: pd.DataFrame, stats: pd.DataFrame | None, metric: str, title: str,
                 ylabel: str, reference: float | None = None, reference_label: str = ""):
    """Bars per operator with 95% CIs and markers, one panel per composition, each on its
    own y scale (F8, F10, F11: a fixed NOT far below AND and OR would flatten them), each
    panel's bars centred on it."""
    summ = _summaries(tidy, metric, ["setting", "composition", "operator"])
    marks = _markers(stats)
    comps = [c for c in ("and", "or", "not") if c in set(summ["composition"])]
    fig, axes = plt.subplots(1, len(comps), figsize=(2.6 + 1.9 * len(comps), 4.0),
                             squeeze=False)
    for ax, comp in zip(axes[0], comps, strict=True):
        here = summ[summ.composition == comp]
        ops = [o for o in OPERATOR_ORDER if o in set(here["operator"])]
        for k, op in enumerate(ops):
            r = here[here.operator == op].iloc[0]
            ax.bar(k, r["mean"], 0.8, color=COLOURS[op], label=OPERATOR_LABEL[op])
            ax.errorbar(k, r["mean"], yerr=[[r["mean"] - r["ci_lo"]], [r["ci_hi"] - r["mean"]]],
                        color="black", capsize=3, lw=1)
            mk = marks.get((str(r["setting"]), comp, op))
            if mk and op != "fixed":
                top = max(r["ci_hi"], 0) if r["mean"] >= 0 else r["ci_hi"]
                ax.annotate(mk, (k, top), textcoords="offset points", xytext=(0, 3),
                            ha="center", va="bottom", fontsize=7)
        best = here[here.operator == "optimal"]
        if len(best):
            ax.axhline(best["mean"].iloc[0], color="black", ls="--", lw=1, label="optimal")
        if reference is not None:
            ax.axhline(reference, color="black", ls=":", lw=1, label=reference_label)
        if metric == "success_rate":
            ax.set_ylim(0.0, 1.15)
        ax.set_xticks([])
        ax.set_title(comp.upper(), fontsize=10)
        ax.grid(alpha=0.3, axis="y")
    axes[0][0].set_ylabel(ylabel)
    fig.suptitle(title, fontsize=10)
    entries = {}  # every panel's operators, each once
    for ax in axes[0]:
        for h, label in zip(*ax.get_legend_handles_labels(), strict=True):
            entries.setdefault(label, h)
    handles, labels = _with_marker_key(list(entries.values()), list(entries), stats, "fixed")
    fig.legend(handles, labels, fontsize=7, loc="lower center", ncol=4, frameon=False)
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    return fig, summ


def convergence_curve(conv: dict, task: int = 0, task_label: str = "G1 OR G2",
                      n_labels: dict | None = None):
    """F1: exact mean return of one base task's greedy policy against training episodes,
    with this task's N and the set's; ``n_labels`` ({N: label}) names the set's N and any
    other protocol's (default: the record's own N, "all base tasks")."""
    cps = np.asarray(conv["checkpoints"])
    ret = np.asarray(conv["returns"])[:, task]
    opt = float(conv["optimal"][task])
    n = int(conv["per_task"][task])
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    ax.plot(cps, ret, color=COLOURS["learned"], lw=1.2, label="greedy policy (exact)")
    ax.axhline(opt, color="black", ls="--", lw=1, label=f"optimum {opt:.2f}")
    ax.axvline(n, color="grey", ls=":", lw=1, label=f"N = {n} (this task)")
    n_labels = n_labels or {conv["n"]: "all base tasks"}
    for k, (value, label) in enumerate(sorted(n_labels.items())):
        ax.axvline(value, color=(COLOURS["fixed"], COLOURS["boltzmann"])[k % 2],
                   ls=(":", "-.")[k % 2], lw=1, label=f"N = {value} ({label})")
    # the curve and every N drawn, not the measurement's whole budget
    ax.set_xlim(0, min(float(cps[-1]), 2.5 * max(n, *n_labels)))
    ax.set_xlabel("Q-learning episodes")
    ax.set_ylabel("mean return over start states")
    ax.set_title(f"Q-learning of base task {task_label}, 9x9 Four Rooms", fontsize=10)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig, pd.DataFrame({"episodes": cps, "mean_return": ret, "optimal": opt, "n_task": n,
                              "n_all": conv["n"]})


STUDY_COLOURS = {"base": "grey", "and": "#d62728", "or": "#2ca02c", "not": "#9467bd"}
STUDY_LABEL = {"base": "base tasks", "and": "fixed AND (min)", "or": "fixed OR (max)",
               "not": "fixed NOT"}


def protocol_grid(rows: pd.DataFrame, pairs: list[tuple[str, str, int, int]], title: str):
    """F14: per (learner, N definition), the base tasks' and the fixed operators' mean return
    (95% CI over seeds) against the optimality level, each optimum dashed in its colour.
    ``pairs``: (learner, definition, N, budget) in panel order, learners down, definitions
    across; a pair whose N was not reached gets an empty panel that says so."""
    learners = list(dict.fromkeys(p[0] for p in pairs))
    definitions = list(dict.fromkeys(p[1] for p in pairs))
    fig, axes = plt.subplots(len(learners), len(definitions), squeeze=False, sharex=True,
                             sharey=True, figsize=(3.2 * len(definitions),
                                                   2.6 * len(learners) + 0.6))
    drawn = []
    for learner, definition, n, budget in pairs:
        ax = axes[learners.index(learner), definitions.index(definition)]
        ax.grid(alpha=0.3)
        if n < 0:
            ax.set_title(f"{learner} / {definition}: N not reached", fontsize=8)
            ax.text(0.5, 0.5, f"N not reached\nin {budget} episodes", ha="center",
                    va="center", transform=ax.transAxes, fontsize=8, color="grey")
            continue
        ax.set_title(f"{learner} / {definition}: N = {n}", fontsize=8)
        pair = rows[(rows.learner == learner) & (rows.definition == definition)]
        for task, colour in STUDY_COLOURS.items():
            mine = []
            for level, g in pair[pair.task == task].groupby("level", sort=True):
                m, lo, hi = mean_ci(g["mean_return"].to_numpy())
                mine.append({"learner": learner, "definition": definition, "n": n,
                             "task": task, "x": round(100 * level), "mean": m, "ci_lo": lo,
                             "ci_hi": hi, "optimum": float(g["optimum"].iloc[0]),
                             "seeds": len(g)})
            drawn += mine
            x = [d["x"] for d in mine]
            ax.errorbar(x, [d["mean"] for d in mine],
                        yerr=[[d["mean"] - d["ci_lo"] for d in mine],
                              [d["ci_hi"] - d["mean"] for d in mine]],
                        color=colour, lw=1, ms=3, marker="o", capsize=2,
                        label=STUDY_LABEL[task])
            ax.axhline(mine[0]["optimum"], color=colour, ls="--", lw=0.8)
    for ax in axes[-1]:
        ax.set_xlabel("optimality (% of N)", fontsize=8)
    for ax in axes[:, 0]:
        ax.set_ylabel("mean return", fontsize=8)
    handles, labels = next((a.get_legend_handles_labels() for a in axes.flat
                            if a.get_legend_handles_labels()[0]), ([], []))
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=7, frameon=False)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    return fig, pd.DataFrame(drawn, columns=["learner", "definition", "n", "task", "x", "mean",
                                             "ci_lo", "ci_hi", "optimum", "seeds"])


def fitness_curve(history: pd.DataFrame, title: str):
    """F2: mean and max fitness per generation of one NEAT run."""
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    ax.plot(history["generation"], history["mean_fitness"], color=COLOURS["learned"], lw=1,
            label="population mean")
    ax.plot(history["generation"], history["max_fitness"], color=COLOURS["fixed"], lw=1,
            label="generation best")
    ax.set_xlabel("generation")
    ax.set_ylabel("fitness (total return over evaluation episodes)")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig, history[["generation", "mean_fitness", "max_fitness", "std_fitness", "species"]]


def operator_surface(axis: np.ndarray, learned: np.ndarray, reference: np.ndarray,
                     fit: str, title: str):
    """F3: a learned AND over (q1, q2) and min on one set of axes (min as a wireframe), and
    their difference as a map; ``fit`` (the best plane and its R²) under the title."""
    fig = plt.figure(figsize=(8.8, 3.8))
    X, Y = np.meshgrid(axis, axis, indexing="ij")
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    ax.plot_surface(X, Y, learned, color=COLOURS["learned"], alpha=0.6, linewidth=0)
    step = max(1, len(axis) // 10)
    ax.plot_wireframe(X, Y, reference, rstride=step, cstride=step, color=COLOURS["fixed"],
                      lw=0.7)
    ax.set_xlabel("q1", fontsize=8)
    ax.set_ylabel("q2", fontsize=8)
    ax.set_zlabel("composed value", fontsize=8)
    ax.tick_params(labelsize=6)
    ax.legend(handles=[matplotlib.patches.Patch(color=COLOURS["learned"], alpha=0.6,
                                                label="learned AND"),
                       plt.Line2D([], [], color=COLOURS["fixed"], lw=0.7, label="min")],
              fontsize=7, loc="upper left")
    ax2 = fig.add_subplot(1, 2, 2)
    diff = learned - reference
    bound = float(np.nanmax(np.abs(diff))) or 1.0
    im = ax2.imshow(diff.T, origin="lower", cmap="RdBu", vmin=-bound, vmax=bound,
                    extent=(axis[0], axis[-1], axis[0], axis[-1]), aspect="auto")
    ax2.plot([axis[0], axis[-1]], [axis[0], axis[-1]], color="black", lw=0.6, ls=":")
    ax2.set_xlabel("q1", fontsize=8)
    ax2.set_ylabel("q2", fontsize=8)
    ax2.tick_params(labelsize=7)
    ax2.set_title("learned AND minus min (dotted: q1 = q2)", fontsize=9)
    bar = fig.colorbar(im, ax=ax2, fraction=0.05, pad=0.03)
    bar.set_label("learned AND minus min", fontsize=8)
    fig.suptitle(f"{title}\n{fit}", fontsize=9)
    fig.tight_layout()
    df = pd.DataFrame({"q1": X.ravel(), "q2": Y.ravel(), "learned": learned.ravel(),
                       "min": reference.ravel()})
    return fig, df


ARROWS = {0: (0, -1), 1: (1, 0), 2: (0, 1), 3: (-1, 0)}  # action -> (dx, dy) in image coords


def policy_panels(world, goals, target_goal: int, panels: list[tuple[str, np.ndarray,
                                                                       np.ndarray]],
                  stuck: list[np.ndarray], title: str, ncols: int | None = None):
    """F5: greedy policies drawn over their value maps; circles mark stay actions, red
    crosses the stuck states (whose episode never ends).

    ``panels``: (name, policy (S,), value (S,)); ``stuck``: each panel's (S,) mask of stuck
    states; ``ncols`` panels a row (default: all in one). Every panel's values share one
    colour scale and one labelled colourbar.
    """
    ncols = min(ncols or len(panels), len(panels))
    nrows = -(-len(panels) // ncols)
    height = 3.5 * nrows + 1.35  # the panels, the title above, the colourbar below
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.4 * ncols, height), squeeze=False)
    for ax in axes.flat[len(panels):]:
        ax.set_visible(False)
    finite = np.concatenate([v[np.isfinite(v)] for _, _, v in panels])
    norm = matplotlib.colors.Normalize(float(finite.min()), float(finite.max()))
    rows = []
    H, W = world.shape
    for ax, (name, policy, value), stuck_at in zip(axes.flat[:len(panels)], panels, stuck,
                                                  strict=True):
        stuck_at = np.asarray(stuck_at, dtype=bool)
        grid = np.full((H, W), np.nan)
        for s, (r, c) in enumerate(world.cells):
            grid[r, c] = value[s]
        im = ax.imshow(grid, cmap="viridis", norm=norm)
        ax.imshow(np.where(world.wall, 1.0, np.nan), cmap="Greys", vmin=0, vmax=1.2)
        for s, (r, c) in enumerate(world.cells):
            a = int(policy[s])
            if a == 4:
                ax.add_patch(plt.Circle((c, r), 0.25, fill=False, color="white", lw=1.2))
            else:
                dx, dy = ARROWS[a]
                ax.arrow(c - 0.3 * dx, r - 0.3 * dy, 0.5 * dx, 0.5 * dy, head_width=0.2,
                         color="white", length_includes_head=True)
            if stuck_at[s]:
                ax.plot(c, r, marker="x", color="red", markersize=9, mew=2)
            rows.append({"panel": name, "state": s, "row": r, "col": c, "action": a,
                         "value": value[s], "stuck": bool(stuck_at[s])})
        gr, gc = world.cells[goals[target_goal]]
        ax.add_patch(plt.Rectangle((gc - 0.5, gr - 0.5), 1, 1, fill=False, color="red", lw=2))
        n_stuck = int(stuck_at.sum())
        ax.set_title(f"{name}: {n_stuck} stuck state{'' if n_stuck == 1 else 's'}"
                     + (" (×)" if n_stuck else ""),
                     fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
    fig.suptitle(title, fontsize=10)
    fig.subplots_adjust(left=0.02, right=0.98, top=1 - 0.7 / height, bottom=1.0 / height,
                        wspace=0.08, hspace=0.18)
    bar = fig.add_axes((0.25, 0.55 / height, 0.5, 0.15 / height))
    fig.colorbar(im, cax=bar, orientation="horizontal",
                 label="greedy value: the composed Q's maximum over goals and actions")
    return fig, pd.DataFrame(rows)


def network_diagram(structure: tuple, params: np.ndarray, title: str,
                    input_names=("q1", "q2", "q3")):
    """F13: an evolved pointwise operator as a graph: inputs left, output right."""
    input_keys, output, nodes = structure
    depth = {k: 0 for k in input_keys}
    for name, _, _, sources in nodes:
        depth[name] = 1 + max((depth[s] for s in sources), default=0)
    out_depth = max(depth.values()) if nodes else 1
    depth[output] = max(depth[output], out_depth)
    layers: dict[int, list] = {}
    for k, d in depth.items():
        layers.setdefault(d, []).append(k)
    pos = {}
    for d, keys in layers.items():
        for i, k in enumerate(sorted(keys, key=lambda v: (isinstance(v, int) and v >= 0, v))):
            pos[k] = (d, i - (len(keys) - 1) / 2)
    fig, ax = plt.subplots(figsize=(6.4, 3.4))
    rows = []
    col = 0
    # Nodes as scatter markers (sized in points, so they stay round and readable whatever the
    # layout's extent); arrows stop at the marker's edge.
    node_size = 900
    for name, act, agg, sources in nodes:
        bias, resp = params[col], params[col + 1]
        weights = params[col + 2:col + 2 + len(sources)]
        col += 2 + len(sources)
        for s, w in zip(sources, weights, strict=True):
            (x0, y0), (x1, y1) = pos[s], pos[name]
            ax.annotate("", (x1, y1), (x0, y0), zorder=2,
                        arrowprops={"arrowstyle": "-|>", "shrinkA": 17, "shrinkB": 17,
                                    "lw": 0.8 + min(2.5, abs(w)) * 0.6,
                                    "color": "#1f77b4" if w >= 0 else "#d62728"})
            ax.text(x0 + 0.3 * (x1 - x0), y0 + 0.3 * (y1 - y0), f"{w:.2f}", fontsize=8,
                    ha="center", va="center", zorder=4,
                    bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none"})
            rows.append({"from": s, "to": name, "weight": float(w)})
        x, y = pos[name]
        label = "out" if name == output else f"h{name}"
        ax.scatter([x], [y], s=node_size, color="#eeeeee", edgecolors="black", zorder=3)
        ax.text(x, y, label, fontsize=9, ha="center", va="center", zorder=5)
        ax.text(x, y - 0.22, f"{act}\nb = {bias:.2f}, r = {resp:.3f}", fontsize=8,
                ha="center", va="top")
        rows.append({"from": None, "to": name, "activation": act, "aggregation": agg,
                     "bias": float(bias), "response": float(resp)})
    for i, k in enumerate(input_keys):
        x, y = pos[k]
        ax.scatter([x], [y], s=node_size, color="#cce0ee", edgecolors="black", zorder=3)
        ax.text(x, y, input_names[i], fontsize=9, ha="center", va="center", zorder=5)
    ax.set_xlim(-0.4, out_depth + 0.4)
    ys = [p[1] for p in pos.values()]
    ax.set_ylim(min(ys) - 0.75, max(ys) + 0.35)
    ax.axis("off")
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    return fig, pd.DataFrame(rows)


def save(fig, data: pd.DataFrame, stem, write_text) -> None:
    """Write STEM.pdf, STEM.png and STEM.csv (``write_text`` writes atomically)."""
    import io
    import os
    from pathlib import Path

    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    for ext in ("pdf", "png"):
        tmp = stem.with_name(f".{stem.name}.{ext}.tmp")
        # No creation date in the PDF: the same data give the same bytes.
        fig.savefig(tmp, format=ext, dpi=150,
                    metadata={"CreationDate": None} if ext == "pdf" else None)
        os.replace(tmp, stem.with_suffix(f".{ext}"))
    buf = io.StringIO()
    data.to_csv(buf, index=False)
    write_text(stem.with_suffix(".csv"), buf.getvalue())
    plt.close(fig)


def source_bars(tidy: pd.DataFrame, stats: pd.DataFrame | None, title: str):
    """AND in Boxman by operator source (F12): mean return with 95% CI over runs, markers
    vs min, the optimum dashed, and under each bar the Boxman environment steps it used."""
    summ = _summaries(tidy, "mean_return", ["setting", "operator"])
    steps = tidy[tidy.metric == "env_steps"].groupby("operator")["value"].mean()
    marks = _markers(stats)
    ops = [o for o in SOURCE_ORDER if o in set(summ["operator"])]
    fig, ax = plt.subplots(figsize=(6.8, 4.2))
    for x, op in enumerate(ops):
        r = summ[summ.operator == op].iloc[0]
        ax.bar(x, r["mean"], 0.7, color=COLOURS[op])
        ax.errorbar(x, r["mean"], yerr=[[r["mean"] - r["ci_lo"]], [r["ci_hi"] - r["mean"]]],
                    color="black", capsize=3, lw=1)
        mk = marks.get((str(r["setting"]), "and", op))
        if mk and op != "fixed":
            ax.annotate(mk, (x, max(r["ci_hi"], 0)), textcoords="offset points",
                        xytext=(0, 3), ha="center", va="bottom", fontsize=8)
    opt = summ[summ.operator == "optimal"]
    if len(opt):
        top = opt["mean"].iloc[0]
        ax.axhline(top, color="black", ls="--", lw=1, label="optimal")
        # Head room above the optimum for the legend, clear of bars and error bars.
        ax.set_ylim(top=max(top, float(summ["ci_hi"].max())) * 1.25)
    handles, labels = _legend_entries(ax, stats, SOURCE_LABEL["fixed"])
    if handles:
        ax.legend(handles, labels, fontsize=8, loc="upper right")
    ax.set_xticks(range(len(ops)))
    ax.set_xticklabels([f"{SOURCE_LABEL[o]}\n{int(round(steps.get(o, 0))):,} steps"
                        for o in ops], fontsize=8)
    ax.set_ylabel("mean return per episode")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    data = summ.copy()
    data["env_steps"] = data["operator"].map(steps).fillna(0)
    return fig, data

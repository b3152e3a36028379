"""Stage figure_Fk: draw one figure of spec S11 into figures/Fk.{pdf,png,csv}.

Which figures exist, what each draws and reads is declared in stages.pipeline.FIGURES;
each is drawn by the ``draw_<name>`` function here that its entry names.
"""

from __future__ import annotations

import json
import sys

import numpy as np
import pandas as pd

from neatcomp import figures as F
from neatcomp.mdp import evaluate_policy, greedy_actions
from neatcomp.operators import fixed_operator
from neatcomp.operators.registry import parse_operator, selected_operator
from neatcomp.wvf.store import WVFSet, load_with_model
from stages import paths
from stages.common import experiment_wvf_path, main, write_text
from stages.labels import experiment_words, level_name
from stages.paths import POOL, TRANSFER
from stages.pipeline import REFERENCE_PROFILE, stored_claims
from stages.pipeline import figure as declared


def _table(name):
    tidy = pd.read_csv(paths.stats_tests_csv(name), dtype={"setting": str})
    stats = pd.read_csv(paths.stats_csv(name), dtype={"setting": str})
    return tidy, stats


def _optimal(params) -> str:
    """How this run's optimal WVFs were made, for titles (``wvf.optimal_wvfs``)."""
    return "exact" if params.wvf_optimal == "exact" else "converged"


def _levels(exp):
    return {str(s): round(100 * float(s)) for s in exp.settings}


def draw_F1(params, fig):
    """One base task's Q-learning on 9x9 (ours: the first record's run), with N under each
    WVF protocol (each from its own convergence run: the same learner and seed)."""
    records = [json.loads(p.read_text()) for p in fig.inputs]
    conv = records[0]
    labels = {}
    for r in records:
        labels.setdefault(int(r["n"]), N_SHORT[r["definition"]])
    return F.convergence_curve(conv, 0, "G1 OR G2", labels)


def draw_F2(params, fig):
    hist = pd.read_csv(paths.fitness_curve_dir() / "history.csv")
    fc = params.fitness_curve
    return F.fitness_curve(hist, f"NEAT, {fc.composition.upper()} on {_optimal(params)} 9x9 "
                                 f"WVFs (population {fc.population}, {fc.episodes} "
                                 "episodes per evaluation)")


def draw_F3(params, fig):
    sym = json.loads(paths.symbolic_json().read_text())
    op = parse_operator(str(paths.fitness_curve_dir()), "and")
    axis = np.linspace(sym["grid_min"], sym["grid_max"], 40)
    X, Y = np.meshgrid(axis, axis, indexing="ij")
    a, b, c = sym["linear_coef"]
    plane = f"{a:.3f} q1 {'+' if b >= 0 else '-'} {abs(b):.3f} q2 {'+' if c >= 0 else '-'} " \
            f"{abs(c):.3f}"
    return F.operator_surface(axis, op(X, Y), np.minimum(X, Y),
                              f"best plane: {plane} (R² = {sym['linear_r2']:.4f}; symbolic "
                              f"fit R² = {sym['r2']:.4f}, in the text)",
                              f"Learned AND vs min ({_optimal(params)} 9x9 WVFs)")


def draw_F14(params, fig):
    ps = params.protocol_study
    pairs, rows = [], []
    for learner in ps.learners:
        for definition in ps.definitions:
            folder = paths.protocol_dir(f"{learner}-{definition}")
            summary = json.loads((folder / "summary.json").read_text())
            pairs.append((learner, definition, int(summary["n"]), int(summary["max_episodes"])))
            rows.append(pd.read_csv(folder / "rows.csv"))
    return F.protocol_grid(pd.concat(rows), pairs,
                           "The WVF protocol: fixed operators against WVF optimality, "
                           f"{len(ps.seeds)} seeds, 95% CI")


N_DEFINITION = {"composition": "every composition optimal (ours)",
                "policy": "the base tasks' return plateau (the thesis')",
                "values": "every |Q - Q*| within the tolerance"}
"""How a panel's title names what its N counts (neatcomp.wvf.defaults)."""

GENOME_WORDS = {"final_best": "the last generation's best genome", "best_00": "its best genome"}
"""How F13 names the stored genome a run's validation chose (the others: "its 4th best")."""


def genome_words(name: str) -> str:
    if name in GENOME_WORDS:
        return GENOME_WORDS[name]
    k = int(name.removeprefix("best_")) + 1
    return f"its {k}{'nd' if k == 2 else 'rd' if k == 3 else 'th'} best genome"


N_SHORT = {"composition": "every composition optimal, ours",
           "policy": "return plateau, the thesis'", "values": "values within the tolerance"}
"""F1's names of what each N counts."""

CONVERGED = "converged"
"""The setting of a protocol's anchor: the sets trained to composition convergence."""


def _with_learned_exact(tidy, stats, levels, title, params, extra: str):
    """F4's ceiling (an experiment with exact sampling): its learned operator as a series
    of its own, ``learned_exact``."""
    more, more_stats = _table(extra)
    generations, population, _ = params.sizes_for(extra)
    tidy = pd.concat([tidy, more[more.operator == "learned"].assign(operator="learned_exact")],
                     ignore_index=True)
    stats = pd.concat([stats, more_stats[more_stats.operator == "learned"].assign(
        operator="learned_exact")], ignore_index=True)
    exp = params.experiments[extra]
    return tidy, stats, {**levels, **_levels(exp)}, \
        title + f"; exact sampling (NEAT {generations} x {population}): {len(exp.runs)} runs"


def _anchor(env: str, convs: dict) -> str | None:
    """The env among ``convs`` (env -> its convergence record) whose 100% sets are the
    converged anchor of ``env``'s protocol: the same Four Rooms and learner, N counted by
    composition, where ``env``'s N counts something else."""
    own = convs[env]
    if own["definition"] == "composition":
        return None
    return next((e for e, c in convs.items() if c["definition"] == "composition"
                 and c["env"] == own["env"] and c["learner"] == own["learner"]), None)


def draw_along_optimality(params, fig):
    """F4, F6, F7: the fixed and learned operators against WVF optimality, one panel per
    WVF protocol (the env configs of the figure's experiments); a protocol whose N is not
    composition convergence shows its converged anchor (the other protocol's 100% sets and
    runs) as a last point, "conv."."""
    groups: dict[str, list[str]] = {}
    for t in fig.tables:
        groups.setdefault(params.experiments[t.name].env, []).append(t.name)
    convs = {env: json.loads(paths.convergence_path(env).read_text()) for env in groups}
    panels = []
    for env, (name, *extras) in groups.items():
        tidy, stats = _table(name)
        exp = params.experiments[name]
        levels = _levels(exp)
        title = f"{exp.compositions[0].upper()}, {len(exp.runs)} runs"
        for extra in extras:
            tidy, stats, levels, title = _with_learned_exact(tidy, stats, levels, title,
                                                             params, extra)
        ticks = {}
        anchor = _anchor(env, convs)
        a_tidy, a_stats = _table(groups[anchor][0]) if anchor is not None else (None, None)
        if a_tidy is not None and (a_tidy.setting == "1.0").any():
            at = max(levels.values()) + 15
            tidy = pd.concat([tidy, a_tidy[a_tidy.setting == "1.0"].assign(setting=CONVERGED)],
                             ignore_index=True)
            stats = pd.concat([stats, a_stats[a_stats.setting == "1.0"].assign(
                setting=CONVERGED)], ignore_index=True)
            levels, ticks = {**levels, CONVERGED: at}, {at: "conv."}
            title += f"\nconv.: the sets trained to N = {convs[anchor]['n']} (composition)"
        c = convs[env]
        panels.append(F.Panel(tidy, stats, levels, f"N = {c['n']} episodes: "
                              f"{N_DEFINITION[c['definition']]}\n{title}", ticks))
    first = params.experiments[fig.tables[0].name]
    return F.along_axis_panels(panels, "mean_return",
                               "WVF optimality (% of convergence episodes N)",
                               f"{first.compositions[0].upper()} in 9x9 Four Rooms against WVF "
                               "optimality, 95% CI over runs")


def draw_F15(params, fig):
    rows, envs = [], {}
    for t in fig.tables:
        _, stats = _table(t.name)
        generations, population, _ = params.sizes_for(t.name)
        exp = params.experiments[t.name]
        learned = stats[(stats.operator == "learned") & (stats.composition == "and")]
        env = envs.setdefault(exp.env, len(envs))
        rows.append(learned.assign(sampling=learned["setting"], generations=generations,
                                   population=population, runs=len(exp.runs),
                                   level=float(exp.level), panel=env))
    data = pd.concat(rows, ignore_index=True)
    titles = []
    for env in envs:
        c = json.loads(paths.convergence_path(env).read_text())
        titles.append(f"N = {c['n']} episodes: {N_DEFINITION[c['definition']]}")
    levels = sorted(set(data["level"]))
    return F.budget_curve(data, f"Learned AND minus min at {_percent_list(levels)} WVFs "
                          "(9x9) by NEAT budget, "
                          f"{_runs(data)} runs per point, paired 95% CI", titles)


def _runs(data) -> str:
    runs = sorted(set(data["runs"]))
    return str(runs[0]) if len(runs) == 1 else f"{runs[0]}-{runs[-1]}"


def _percent_list(levels) -> str:
    return ", ".join(f"{round(100 * v)}%" for v in levels)


def draw_F9(params, fig):
    tidy, stats = _table("slip")
    exp = params.experiments["slip"]
    # each setting's slip as its exact WVF set records it
    xs = {s: round(100 * WVFSet.load(paths.exact_wvf_path(s)).meta["env"]["slip"])
          for s in exp.settings}
    return F.along_axis(tidy, stats, "mean_return", xs, "slip probability (%)",
                        f"AND with {_optimal(params)} WVFs under slip, {len(exp.runs)} runs, "
                        "95% CI")


def draw_F8(params, fig):
    tidy, stats = _table("large")
    exp = params.experiments["large"]
    return F.grouped_bars(tidy, stats, "mean_return", "13x13 Four Rooms, 12 goals, WVFs at "
                          f"{round(100 * float(exp.settings[0]))}%, {len(exp.runs)} runs",
                          "mean return per episode")


def draw_F10(params, fig):
    tidy, stats = _table("nonviable")
    return F.grouped_bars(tidy, stats, "success_rate",
                          f"Non-viable reward, {_optimal(params)} WVFs, "
                          f"success fitness, {len(params.experiments['nonviable'].runs)} runs",
                          "success rate", reference=1.0, reference_label="perfect")


def draw_F11(params, fig):
    tidy, stats = _table("boxman")
    pool, pool_stats = _table(POOL)
    # The pooled genomes come mostly from the run whose WVFs validate best, so their
    # fixed-operator pairs are drawn too: "fixed_pool" is min / max / negation on the
    # same runs as the pooled operators.
    pool = pool[pool.operator.isin(["learned", "fixed"])
                & (pool.metric == "mean_return")].copy()
    pool["operator"] = pool["operator"] + "_pool"
    pool_stats = pool_stats.assign(operator="learned_pool")
    tidy = pd.concat([tidy, pool], ignore_index=True)
    stats = pd.concat([stats, pool_stats], ignore_index=True)
    exp = params.experiments["boxman"]
    generations, population, episodes = params.sizes_for("boxman")
    return F.grouped_bars(tidy, stats, "mean_return", "Boxman from pixels, DQN WVFs at "
                          f"{round(100 * float(exp.settings[0]))}%, NEAT "
                          f"{generations} generations of {population}, {episodes} episodes, "
                          f"{len(exp.runs)} runs;\npooled (light): the {exp.pool or 10} "
                          "best stored genomes by validation over all runs",
                          "mean return per episode")


def draw_F12(params, fig):
    tidy, stats = _table(TRANSFER)
    t = params.transfer
    src = t.source
    return F.source_bars(tidy, stats, f"AND in Boxman ({round(100 * float(t.level))}% "
                         f"WVFs) by source, {len(t.runs)} runs, 95% CI;\nFour Rooms "
                         f"operators: the AND runs at "
                         f"{level_name(params, src.experiment, src.setting)}; markers vs min")


def draw_F13(params, fig):
    run_dir = paths.fitness_curve_dir()
    chosen, c = selected_operator(run_dir, "and")
    return F.network_diagram(c.structure, c.params, f"Evolved AND operator, {_optimal(params)} 9x9 "
                             f"WVFs\n(the run's validation chose {genome_words(chosen)})\n"
                             "each node computes activation(b + r · Σ w · input)")


def draw_F16(params, fig):
    own = json.loads(paths.claims_json().read_text())
    rows = [pd.DataFrame(own["synthesis"]).assign(scale=own["profile"])]
    ref = json.loads(stored_claims(REFERENCE_PROFILE).read_text())
    if ref["profile"] != own["profile"] and ref.get("synthesis"):
        rows.append(pd.DataFrame(ref["synthesis"]).assign(scale=ref["profile"]))
    points = pd.concat(rows, ignore_index=True)
    scales = " (filled) and ".join(dict.fromkeys(points["scale"]))
    names = {e: experiment_words(params, e) for e in points["experiment"].unique()}
    return F.regret_synthesis(points, params.verdict.margins, names,
                              "Learned minus fixed against the fixed operator's regret, every "
                              f"experiment; {scales}" + (" (hollow)" if len(rows) > 1 else "")
                              + ";\n95% CI over independent runs, margins shaded")


def draw(params, fid: str):
    """(matplotlib figure, tidy DataFrame) of figure ``fid``."""
    try:
        fig = declared(fid)
    except KeyError as err:
        print(err.args[0], file=sys.stderr)
        raise SystemExit(2) from err
    return globals()[f"draw_{fig.draw}"](params, fig)


def draw_F5(params, fig):
    """The greedy policies of one composition at one level, learned and min, for each of
    F5's experiments (one per WVF protocol), and min on the exact WVFs of the first one's
    env; a stuck state is one whose episode never ends."""
    pol = params.policies
    setting, run_id = pol.setting, pol.run
    panels, stuck, about = [], [], []

    def add(label, q, op, k, comps, model, **what):
        if label in [p[0] for p in panels]:  # two experiments of one protocol (smoke's)
            label = f"{label} ({what['experiment']})"
        i, j = comps.operands[k]
        qc = op(q[i], q[j])
        policy = greedy_actions(qc)
        _, p_end = evaluate_policy(model, policy, np.ones(model.n_goals, bool))
        panels.append((label, policy, qc.max(axis=(1, 2))))
        stuck.append(p_end < 0.5)
        about.append(what)

    for n, name in enumerate(pol.experiments):
        wvf, model = load_with_model(experiment_wvf_path(params, name, setting, run_id))
        comps = wvf.compositions("and")
        base = [tuple(np.flatnonzero(wvf.desired[r])) for r in range(len(wvf.desired))]
        want = tuple(base.index(tuple(o)) for o in pol.operands)
        k = [tuple(o) for o in comps.operands].index(want)
        if n == 0:
            first = (wvf, model, comps, k)
        exp = params.experiments[name]
        level = level_name(params, name, setting)
        learned = parse_operator(str(paths.operator_dir(name, setting, "and", run_id)), "and")
        what = dict(experiment=name, convergence=params.grid_convergence(exp.env)[0],
                    wvfs="learned")
        add(f"learned, {level}", wvf.q, learned, k, comps, model, operator="learned", **what)
        add(f"min, {level}", wvf.q, fixed_operator("and"), k, comps, model, operator="min",
            **what)
        if n == 0:
            exact, _ = load_with_model(paths.exact_wvf_path(exp.env))
            add("min, exact WVFs", exact.q, fixed_operator("and"), k, comps, model,
                **dict(what, operator="min", wvfs="exact"))
    wvf, model, comps, k = first
    target = int(np.flatnonzero(comps.target[k])[0])
    from neatcomp.envs import make_env

    world = make_env(wvf.meta["env"]).world
    ops = " AND ".join("(" + " OR ".join(f"G{g + 1}" for g in o) + ")" for o in pol.operands)
    fig, df = F.policy_panels(world, model.goals, target, panels, stuck,
                              f"{ops} = G{target + 1}: greedy policies (run {run_id})", ncols=3)
    names = [p[0] for p in panels]
    df["stuck_states"] = df["panel"].map(
        {name: int(mask.sum()) for name, mask in zip(names, stuck, strict=True)})
    for key in ("experiment", "convergence", "operator", "wvfs"):
        df[key] = df["panel"].map({name: a[key] for name, a in zip(names, about, strict=True)})
    return fig, df


def stage(params, figure: str) -> None:
    fig, data = draw(params, figure)
    F.save(fig, data, paths.figure_base(figure), write_text)


if __name__ == "__main__":
    main(stage, figure=str)

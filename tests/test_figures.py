"""The figure functions draw what their data say (neatcomp.figures)."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from neatcomp.figures import (
    Panel,
    along_axis,
    along_axis_panels,
    budget_curve,
    grouped_bars,
    policy_panels,
    source_bars,
)


def _along(markers: dict[tuple[str, str], str]):
    """Texts drawn on the axes, legend labels and summary of an OR figure at two levels,
    three operators and five runs each, with ``markers`` as its statistics."""
    rng = np.random.default_rng(0)
    rows = [{"setting": s, "composition": "or", "operator": op, "metric": "mean_return",
             "value": base + rng.normal(0, 0.01)}
            for s, base in (("0.15", 0.5), ("0.3", 1.0))
            for op in ("fixed", "learned", "boltzmann") for _ in range(5)]
    stats = pd.DataFrame([{"setting": s, "composition": "or", "operator": op, "marker": m}
                          for (s, op), m in markers.items()])
    fig, summ = along_axis(pd.DataFrame(rows), stats, "mean_return", {"0.15": 15, "0.3": 30},
                           "optimality", "OR")
    ax = fig.axes[0]
    texts, legend = [t.get_text() for t in ax.texts], [t.get_text() for t in ax.get_legend().texts]
    plt.close(fig)
    return texts, legend, summ


def test_only_significant_markers_are_drawn_and_the_legend_keys_them():
    texts, legend, summ = _along({("0.15", "learned"): "**", ("0.15", "boltzmann"): "ns",
                                  ("0.3", "learned"): "ns", ("0.3", "boltzmann"): "ns"})
    assert texts == ["**"]  # five operators' "ns" at one level would print over each other
    assert legend[-1].startswith("* to ****: beats fixed") and "n.s." in legend[-1]
    assert len(summ) == 6 and set(summ["n"]) == {5}


def test_without_statistics_there_is_no_key_to_markers():
    texts, legend, _ = _along({})
    assert texts == [] and not any("****" in label for label in legend)


def _drawn(fig):
    """The texts drawn on every panel, and the legend's entries (the figure's own legend
    where the panels share one)."""
    texts = [t.get_text() for ax in fig.axes for t in ax.texts]
    legend = fig.axes[0].get_legend() or fig.legends[0]
    plt.close(fig)
    return texts, [t.get_text() for t in legend.texts]


def test_bars_draw_only_significant_markers_and_key_them():
    rng = np.random.default_rng(1)
    rows = [{"setting": "0.5", "composition": comp, "operator": op, "metric": "mean_return",
             "value": 1.0 + rng.normal(0, 0.01)}
            for comp in ("and", "or") for op in ("fixed", "learned", "boltzmann")
            for _ in range(3)]
    stats = pd.DataFrame([{"setting": "0.5", "composition": c, "operator": op, "marker": m}
                          for c, op, m in (("and", "learned", "***"), ("and", "boltzmann", "ns"),
                                           ("or", "learned", "ns"), ("or", "boltzmann", "ns"))])
    texts, legend = _drawn(grouped_bars(pd.DataFrame(rows), stats, "mean_return", "t", "y")[0])
    assert texts == ["***"]
    assert legend[-1].startswith("* to ****: beats fixed") and "n.s." in legend[-1]
    texts, legend = _drawn(grouped_bars(pd.DataFrame(rows), None, "mean_return", "t", "y")[0])
    assert texts == [] and not any("****" in label for label in legend)

    rows = [{"setting": "0.5", "operator": op, "metric": metric, "value": value}
            for op in ("zero_shot", "boxman", "fixed", "optimal")
            for metric, value in (("mean_return", 1.0 + rng.normal(0, 0.01)),
                                  ("env_steps", 100.0))
            for _ in range(3)]
    stats = pd.DataFrame([{"setting": "0.5", "composition": "and", "operator": op, "marker": m}
                          for op, m in (("zero_shot", "ns"), ("boxman", "*"))])
    texts, legend = _drawn(source_bars(pd.DataFrame(rows), stats, "t")[0])
    assert texts == ["*"]
    assert legend[0] == "optimal" and legend[-1].startswith("* to ****: beats min")


def test_bars_get_a_panel_per_composition_each_on_its_own_scale_and_centred():
    """F8: a fixed NOT far below AND and OR gets its own y scale, and NOT's two bars (no
    approximations) sit centred in its panel, not where five operators would put them."""
    rows = [{"setting": "0.5", "composition": comp, "operator": op, "metric": "mean_return",
             "value": value}
            for comp, ops in (("and", ("fixed", "learned", "boltzmann", "logsumexp",
                                       "mellowmax")), ("not", ("fixed", "learned")))
            for op in ops
            for value in ((-19.0, -19.5) if comp == "not" and op == "fixed" else (-2.0, -2.1))]
    fig, _ = grouped_bars(pd.DataFrame(rows), None, "mean_return", "t", "y")
    and_ax, not_ax = fig.axes
    assert [ax.get_title() for ax in fig.axes] == ["AND", "NOT"]
    centres = [p.get_x() + p.get_width() / 2 for p in not_ax.patches]
    assert np.isclose(np.mean(centres), np.mean(not_ax.get_xlim()), atol=0.05)
    assert and_ax.get_ylim()[0] > -5 and not_ax.get_ylim()[0] < -19
    plt.close(fig)


def test_panels_share_one_y_axis_and_one_legend_and_name_their_ticks():
    """F4/F6/F7 under two WVF protocols: a panel each, the second with its "conv." point."""
    rng = np.random.default_rng(2)
    rows = pd.DataFrame([{"setting": s, "composition": "and", "operator": op,
                          "metric": "mean_return", "value": -3 + rng.normal(0, 0.1)}
                         for s in ("0.3", "1.0", "converged") for op in ("fixed", "learned")
                         for _ in range(4)])
    stats = pd.DataFrame([{"setting": "0.3", "composition": "and", "operator": "learned",
                           "marker": "*"}])
    left = Panel(rows[rows.setting != "converged"], stats, {"0.3": 30, "1.0": 100}, "ours")
    right = Panel(rows, stats, {"0.3": 30, "1.0": 100, "converged": 115}, "thesis",
                  {115: "conv."})
    fig, summ = along_axis_panels([left, right], "mean_return", "optimality", "AND")
    a, b = fig.axes[:2]
    assert a.get_shared_y_axes().joined(a, b)
    assert [t.get_text() for t in b.get_xticklabels()] == ["30", "100", "conv."]
    assert a.get_legend() is None and len(fig.legends) == 1
    labels = [t.get_text() for t in fig.legends[0].texts]
    assert labels.count("learned (NEAT)") == 1 and labels[-1].startswith("* to ****")
    assert [t.get_text() for t in a.texts] == ["*"] == [t.get_text() for t in b.texts]
    assert sorted(set(summ["panel"])) == [0, 1] and len(summ) == 2 * 2 + 3 * 2
    plt.close(fig)


def test_the_budget_curve_draws_a_panel_per_protocol():
    rows = pd.DataFrame([{"sampling": m, "generations": g, "population": 10, "runs": 3,
                          "level": 0.6, "diff": d, "diff_ci_lo": d - 0.1, "diff_ci_hi": d + 0.1,
                          "mean": d, "mean_fixed": 0.0, "p": 0.5, "marker": "ns", "panel": p}
                         for p, d in ((0, 0.0), (1, 0.4)) for m in ("independent", "exact")
                         for g in (10, 100)])
    fig, data = budget_curve(rows, "F15", ["ours", "thesis"])
    assert [ax.get_title() for ax in fig.axes[:2]] == ["ours", "thesis"]
    assert list(data["panel"]) == [0, 0, 1, 1, 0, 0, 1, 1]  # by budget, each panel's rows
    assert len(fig.legends) == 1
    plt.close(fig)
    one, data = budget_curve(rows[rows.panel == 0].drop(columns="panel"), "F15")
    assert "panel" not in data and one.axes[0].get_legend() is not None
    plt.close(one)


def test_policy_panels_wrap_into_rows_and_hide_the_spare_axes():
    from neatcomp.envs import make_env

    world = make_env({"env": "fourrooms", "layout": "9x9", "reward": "standard",
                      "slip": 0.0}).world
    S = len(world.cells)
    panels = [(f"p{k}", np.zeros(S, int), np.arange(S, dtype=float)) for k in range(5)]
    stuck = [np.arange(S) < k for k in range(5)]
    fig, df = policy_panels(world, [0, 1, 2, 3], 0, panels, stuck, "t", ncols=3)
    shown = [ax for ax in fig.axes if ax.get_visible() and ax.get_title()]
    assert len(shown) == 5 and sum(not ax.get_visible() for ax in fig.axes) == 1
    assert shown[3].get_title() == "p3: 3 stuck states (×)" and df["panel"].nunique() == 5
    assert shown[1].get_title() == "p1: 1 stuck state (×)"
    assert shown[0].get_title() == "p0: 0 stuck states"  # no key to a mark that is not drawn
    # each stuck state is marked where it is, and the figure's data says which they are
    crosses = [line for line in shown[3].lines if line.get_marker() == "x"]
    assert [tuple(line.get_xydata()[0]) for line in crosses] == \
        [(c, r) for r, c in world.cells[:3]]
    assert df[df.panel == "p3"].stuck.tolist() == stuck[3].tolist()
    plt.close(fig)


def test_policy_panels_share_one_labelled_colour_scale():
    """F5: one value scale for every panel (a panel's colours compare with another's), and
    one colourbar that says what the colour is."""
    from neatcomp.envs import make_env

    world = make_env({"env": "fourrooms", "layout": "9x9", "reward": "standard",
                      "slip": 0.0}).world
    S = len(world.cells)
    panels = [("a", np.zeros(S, int), np.linspace(-8, 0, S)),
              ("b", np.zeros(S, int), np.linspace(0, 7, S))]
    fig, _ = policy_panels(world, [0, 1, 2, 3], 0, panels, [np.zeros(S, bool)] * 2, "t")
    limits = {im.get_clim() for ax in fig.axes for im in ax.images if im.get_array().ndim == 2
              and im.get_cmap().name == "viridis"}
    assert limits == {(-8.0, 7.0)}
    bars = [ax for ax in fig.axes if ax.get_xlabel().startswith("greedy value")]
    assert len(bars) == 1
    plt.close(fig)


def test_the_convergence_curve_shows_its_ns_not_the_whole_budget():
    from neatcomp.figures import convergence_curve

    cps = np.arange(0, 10_001, 50)
    conv = {"checkpoints": cps.tolist(), "returns": np.minimum(-0.4, -15 + cps / 15)[:, None]
            .tolist(), "optimal": [-0.4], "per_task": [250], "n": 1500}
    fig, _ = convergence_curve(conv, 0, "G1", {400: "plateau", 1500: "composition"})
    assert fig.axes[0].get_xlim() == (0.0, 3750.0)
    plt.close(fig)


def test_the_regret_synthesis_names_experiments_and_ticks_only_beyond_the_linear_part():
    from neatcomp.figures import regret_synthesis

    points = pd.DataFrame([{"scale": "default", "experiment": e, "composition": "and",
                            "metric": "mean_return", "regret": r, "diff": d,
                            "diff_ci_lo": d - 0.1, "diff_ci_hi": d + 0.1}
                           for e, r, d in (("and_optimality", 0.02, 0.0),
                                           ("and_plateau", 3.0, 0.8),
                                           ("not_plateau", 12.0, 9.0))])
    names = {"and_optimality": "F4", "and_plateau": "F4 (thesis' N)", "not_plateau": "F6"}
    fig, _ = regret_synthesis(points, {"mean_return": 0.05}, names, "t")
    ax = fig.axes[0]
    ticks = [t for t in ax.get_yticks() if ax.get_ylim()[0] <= t <= ax.get_ylim()[1]]
    assert 0.0 in ticks and all(t == 0 or abs(t) >= 0.5 for t in ticks), ticks
    assert [t.get_text() for t in fig.legends[0].texts] == ["F4: AND", "F4 (thesis' N): AND",
                                                           "F6: AND"]
    plt.close(fig)

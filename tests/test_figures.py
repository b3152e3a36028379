"""The figure functions draw what their data say (neatcomp.figures)."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from neatcomp.figures import along_axis, grouped_bars, source_bars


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
    ax = fig.axes[0]
    texts = [t.get_text() for t in ax.texts]
    legend = [t.get_text() for t in ax.get_legend().texts]
    plt.close(fig)
    return texts, legend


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

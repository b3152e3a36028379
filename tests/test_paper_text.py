"""The paper's generated sentences read right for any result and any profile (issue 39):
counts agree with their nouns, F5's counts are compared with the thesis', F15's budgets are
said once each, the ceiling's operator is named apart, §6 names this profile's scale."""

import numpy as np
import pandas as pd
import pytest
import yaml

from neatcomp.config import validate_params
from neatcomp.paper import budget_macros, f5_sentences, scale_text, stats_macros
from neatcomp.report import Macros, counted
from stages.compose import compose
from stages.figures import genome_words
from stages.labels import label_params, level_name


def test_a_count_agrees_with_its_noun():
    assert counted(1, "node") == r"\ensuremath{1} node"
    assert counted(0, "node") == r"\ensuremath{0} nodes"
    assert counted(2, "enabled connection").endswith("enabled connections")


def _panel(name, experiment, convergence, operator, wvfs, stuck, actions):
    return pd.DataFrame({"panel": name, "state": np.arange(len(actions)), "action": actions,
                         "stuck_states": stuck, "experiment": experiment,
                         "convergence": convergence, "operator": operator, "wvfs": wvfs})


def _f5(learned_stuck, min_stuck, same_policy=False, thesis=True):
    a, b = [0, 1, 2, 3], [0, 1, 2, 3] if same_policy else [0, 1, 2, 4]
    parts = [_panel("learned, 60% of our N", "and_optimality", "composition", "learned",
                    "learned", 0, a),
             _panel("min, 60% of our N", "and_optimality", "composition", "min", "learned", 1,
                    b),
             _panel("min, exact WVFs", "and_optimality", "composition", "min", "exact", 0, b)]
    if thesis:
        parts += [_panel("learned, 60% of the thesis' N", "and_plateau", "policy", "learned",
                         "learned", learned_stuck, a),
                  _panel("min, 60% of the thesis' N", "and_plateau", "policy", "min", "learned",
                         min_stuck, b)]
    return pd.concat(parts, ignore_index=True)


def test_f5_counts_are_said_per_protocol_and_compared_with_the_thesis():
    ours, thesis = f5_sentences(_f5(20, 12))
    assert ours.startswith(r"At 60\% of our $N$, the greedy policy")
    assert r"from no state and min's from \ensuremath{1} (min on the exact WVFs: none, as " \
           "the Boolean algebra's optimality requires)" in ours
    assert thesis.startswith(r"In \figref{F5}'s bottom row, at 60\% of the thesis' $N$, the")
    assert "The thesis counts 3 for its learned AND and 12 for min" in thesis
    assert "min's count here is the same as the thesis'" in thesis
    assert "unlike the thesis, the learned AND is stuck in more states than min." in thesis
    _, thesis = f5_sentences(_f5(1, 30))
    assert r"from \ensuremath{1} state and" in thesis
    assert "higher than the thesis' and, as in the thesis, the learned AND is stuck in fewer " \
           "states than min." in thesis
    _, thesis = f5_sentences(_f5(4, 4, same_policy=True))
    assert "the two policies are identical." in thesis and "as many states as min" in thesis
    ours, thesis = f5_sentences(_f5(0, 0, thesis=False))
    assert ours and thesis == ""
    _, thesis = f5_sentences(_f5(0, 0))
    assert "the greedy policies of the learned AND and of min end their episode from every " \
           "state" in thesis and r"\ensuremath{0}" not in thesis


def _stats(rows, metric="mean_return"):
    return pd.DataFrame([{"composition": "and", "operator": op, "setting": s, "direction": d,
                          "metric": metric} for op, s, d in rows])


def _budget_params():
    exps = {f"budget_{k}": {"axis": "sampling", "env": "fr9",
                            "neat": {"generations": g, "population": p}}
            for k, g, p in (("small", 60, 60), ("medium", 300, 150), ("large", 1000, 150))}
    return {"neat": {"generations": 60, "population": 60, "sampling": "independent"},
            "experiments": exps}


def test_f15_says_each_budget_once_and_joins_those_alike():
    none = _stats([("learned", "independent", "none"), ("learned", "exact", "none")])
    mixed = _stats([("learned", "independent", "worse"), ("learned", "exact", "none")])
    m = Macros()
    budget_macros(m, _budget_params(), {"budget_small": none, "budget_medium": mixed,
                                        "budget_large": none})
    text = m["budget/fr9/text"]
    sentences = [s for s in text.split(". ") if s]
    assert len(sentences) == 2, text
    assert sentences[0].startswith(r"At NEAT \ensuremath{60} $\times$ \ensuremath{60} and "
                                   r"\ensuremath{1{,}000} $\times$ \ensuremath{150} alike, "
                                   "the learned AND does not differ significantly from min")
    assert sentences[1].startswith(r"At NEAT \ensuremath{300} $\times$ \ensuremath{150}, the "
                                   "learned AND")
    assert "worse than min with independent sampling" in sentences[1]
    assert text.count("the learned AND") == 2 and ": The" not in text


def test_the_exact_sampling_ceiling_is_named_apart_from_the_main_series():
    params = {"neat": {"sampling": "independent"},
              "experiments": {"and_ceiling": {"axis": "optimality",
                                              "neat": {"sampling": "exact"}},
                              "and_optimality": {"axis": "optimality"}}}
    tidy = pd.DataFrame({"operator": ["optimal"], "metric": ["mean_return"],
                         "setting": ["0.6"], "composition": ["and"], "value": [-2.0]})
    stats = _stats([("learned", "0.6", "better")]).assign(
        mean=1.0, mean_fixed=0.5, diff=0.5, diff_ci_lo=0.1, diff_ci_hi=0.9, test="t-test",
        p=0.01)
    for name, subject in (("and_ceiling", "The exact-sampling learned AND beats"),
                          ("and_optimality", "The learned AND beats")):
        m = Macros()
        stats_macros(m, params, name, stats, tidy)
        assert m[f"{name}/and/text"].startswith(subject), m[f"{name}/and/text"]


@pytest.mark.parametrize("profile,expected", [
    ("paper", r"This document's profile, \texttt{paper}, uses the thesis' sizes"),
    ("default", r"evolves for \ensuremath{60} generations of \ensuremath{60} in Four Rooms"),
])
def test_section_6_names_this_profiles_scale(profile, expected):
    params = compose([f"profile={profile}"])
    text = scale_text(params)
    assert expected in text
    assert ("the \\texttt{paper} profile uses the thesis' sizes" in text) == (profile != "paper")


def test_a_level_says_whose_n_it_counts_from_and_a_genome_is_named_in_words():
    params = validate_params(yaml.safe_load(open("params.yaml")))
    assert level_name(params, "and_optimality", "0.6") == "60% of our N"
    assert level_name(params, "and_plateau", "0.6") == "60% of the thesis' N"
    assert level_name(params, "slip", "fr9_slip05") == "fr9_slip05"
    assert genome_words("final_best") == "the last generation's best genome"
    assert genome_words("best_00") == "its best genome"
    assert [genome_words(f"best_{k:02d}") for k in (1, 2, 9)] == [
        "its 2nd best genome", "its 3rd best genome", "its 10th best genome"]


def test_the_names_declare_the_params_they_read_and_no_more():
    """stages.dvcgen declares for F5, F12 and F16 what their names read: an optimality
    level reads its experiment's env and whose N that env's grid counts (with the tolerance)."""
    raw = yaml.safe_load(open("params.yaml"))
    source = raw["transfer"]["source"]["experiment"]
    env = raw["experiments"][source]["env"]
    n_key = f"wvf.{env}.convergence" if "convergence" in raw["wvf"][env] else "wvf.convergence"
    assert set(label_params(raw, "F12")) == {
        "transfer.source.experiment", "transfer.source.setting", f"experiments.{source}.axis",
        f"experiments.{source}.env", n_key, "wvf.value_tolerance"}
    f5 = label_params(raw, "F5")
    assert "wvf.fr9_plateau.convergence" in f5
    f16 = label_params(raw, "F16")
    assert {f"experiments.{e}.env" for e in raw["experiments"]} <= set(f16)
    assert "experiments.slip.settings" not in f16 and label_params(raw, "F2") == []


@pytest.mark.parametrize("converged,n_steps,needle", [
    (True, 22_000, r"converged at \ensuremath{22{,}000} steps, \ensuremath{37}\% of the"),
    (True, 59_000, "that close to the budget, a later plateau would not have been seen"),
    (False, 60_000, "did not converge within the budget, so its $N$ is the budget itself"),
])
def test_the_threats_name_this_runs_own_numbers(converged, n_steps, needle):
    from neatcomp.paper import threats_section

    params = compose(["profile=paper"])
    box = {"env": {"env": "boxman"}, "converged": converged, "n_steps": n_steps}
    data = {"convergence": {"fr9": {"n": 1500}, "fr9_plateau": {"n": 400}, "boxman": box},
            "neat_version": "2.0.0"}
    text = threats_section(params, data)
    assert needle in text
    assert r"\ensuremath{58} states" in text and "neat-python 2.0.0" in text
    assert r"transfer runs share \ensuremath{3} Boxman WVF seeds" in text


def test_the_code_provenance_names_the_batches_commits_the_lock_and_the_builder():
    from neatcomp.paper import provenance_text

    prov = {"lock": "a" * 32, "built": "b" * 32, "commits": []}
    text = provenance_text(prov, "default")
    assert "No stored batch computed these results" in text
    assert r"\texttt{aaaaaaaaaaaa}" in text and r"\texttt{bbbbbbbbbbbb}" in text
    one = provenance_text({**prov, "commits": ["c" * 40]}, "paper")
    assert r"ran at commit \texttt{cccccccccc} (\texttt{store/" in one
    many = provenance_text({**prov, "commits": [f"{k}" * 40 for k in range(5)]}, "paper")
    assert r"at 5 commits (\texttt{0000000000}, \texttt{1111111111}, \texttt{2222222222}, ...;" \
        in many


def test_the_verdicts_that_differ_between_scales_are_named_with_both_effects():
    from neatcomp.paper import scale_flips

    def claim(verdict, diff, setting="0.6"):
        return {"claim": "C4.6a", "section": "4.6", "experiment": "and_optimality",
                "setting": setting, "composition": "and", "operator": "learned",
                "verdict": verdict, "diff": diff}

    params = {"profile_name": "paper", "experiments": {"and_optimality": {"axis": "optimality"}}}
    ref = {"profile": "default", "claims": [claim("inconclusive", 0.01),
                                            claim("reproduced", 0.2, "0.3")]}
    text = scale_flips(params, [claim("reproduced", 0.4), claim("reproduced", 0.3, "0.3")], ref)
    assert text.startswith(r"\ensuremath{1} verdict of \ensuremath{1} claim differs between")
    assert r"inconclusive at \texttt{default} ($\Delta = 0.010$), reproduced at " \
           r"\texttt{paper} ($\Delta = 0.400$)" in text and "0.300" not in text
    assert r"Of these, in \ensuremath{1} it keeps its sign" in text and "changes sign" not in text
    text = scale_flips(params, [claim("reproduced", 0.4)], {
        "profile": "default", "claims": [claim("contradicted", -0.3)]})
    assert r"in \ensuremath{1} the effect changes sign" in text and "keeps its sign" not in text
    assert scale_flips(params, [claim("inconclusive", 0.0)], ref) == \
        "No verdict differs between the two scales."


def test_a_tables_rows_under_the_thesis_protocol_say_so():
    from neatcomp.paper import setting_label

    params = compose(["profile=default"])
    assert setting_label(params, "and_plateau", "0.6", short=True) == \
        r"\ensuremath{60}\% (thesis' $N$)"
    assert setting_label(params, "and_optimality", "0.6", short=True) == r"\ensuremath{60}\%"
    assert setting_label(params, "and_plateau", "0.6") == r"\ensuremath{60}\%"
    assert setting_label(params, "budget_small_plateau", "exact", short=True).endswith(
        r"(thesis' $N$)")


def test_the_boxman_table_names_the_sets_already_optimal_below_100():
    from neatcomp.paper import boxman_table

    def level(*qualities):
        return {"seeds": {str(i): {"quality": list(q) + [1.0, 1.0]}
                          for i, q in enumerate(qualities)}, "mean_base_quality": 0.9}

    bad, good = (0.98, 0.38, 1.0, 0.63, 0.98), (1.0, 0.999, 1.0, 1.0, 1.0)
    tex = boxman_table(Macros(), {"0.5": level(bad, good, good), "1.0": level(good, bad)})
    assert r"At \ensuremath{50}\%, \ensuremath{2} of the \ensuremath{3} sets (seeds 1, 2) " \
           "are already optimal on every base task" in tex
    assert r"At \ensuremath{100}" not in tex
    one = boxman_table(Macros(), {"0.5": level(bad, good)})
    assert "(seed 1) is already optimal" in one
    assert "already optimal" not in boxman_table(Macros(), {"0.5": level(bad)})


def test_the_deviations_give_the_or_counts_boxmans_n_and_the_neat_setup():
    from neatcomp.paper import deviation_macros

    params = {"neat": {"num_hidden": 1, "prune_dead_nodes": True}}
    data = {"convergence": {"boxman": {"n_steps": 59000, "converged": True}},
            "neat_version": "2.0.0"}
    m = Macros()
    deviation_macros(m, params, data)
    text = m.render()
    assert r"\ensuremath{15} on 9x9 and \ensuremath{2{,}145} on 13x13, where the thesis reports " \
           r"\ensuremath{13} and \ensuremath{1{,}083}" in text
    assert r"(\ensuremath{59{,}000} steps); the thesis trains its 50\% sets for " \
           r"\ensuremath{1{,}000{,}000} steps" in text
    assert r"\ensuremath{1} hidden node besides" in text and "prune" in text
    m = Macros()
    deviation_macros(m, {"neat": {"num_hidden": 0, "prune_dead_nodes": False}}, data)
    assert r"\ensuremath{0} hidden nodes" in m.render() and "prune" not in m.render()


def test_the_statistics_tables_show_the_probability_of_improvement():
    from neatcomp.paper import stats_table

    row = {"setting": "0.5", "composition": "and", "operator": "learned", "mean": -2.0,
           "ci_lo": -2.1, "ci_hi": -1.9, "mean_fixed": -2.5, "fixed_ci_lo": -2.6,
           "fixed_ci_hi": -2.4, "diff": 0.5, "test": "t", "p": 0.01, "p_holm": 0.02,
           "wilcoxon_p": 0.03, "prob_improvement": 0.875, "diff_ci_lo": 0.3,
           "diff_ci_hi": 0.7, "paired_p": 0.001, "n_runs": 10, "n_units": 10,
           "n_samples": 10, "unit": "runs"}
    params = {"experiments": {"large": {"axis": "optimality"}}}
    tex = stats_table(params, "large", "F8", "13x13", pd.DataFrame([row]))
    assert "PoI" in tex and "probability of improvement" in tex
    assert r"\ensuremath{0.88}" in tex
    assert r"\ensuremath{0.500} [\ensuremath{0.300}, \ensuremath{0.700}] & " \
           r"\ensuremath{0.0010}" in tex
    # a comparison's rows stay together: no page break after the fixed row, one after the last
    body = tex.split(r"\endlastfoot")[1]
    assert body.count("\\\\*") == 1 and body.index("fixed (min)") < body.index("\\\\*")

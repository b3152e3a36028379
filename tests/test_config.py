"""Params validation of the Boxman section (the tabular sections are covered end to end in
tests/stages/test_pipeline.py)."""

import os
from pathlib import Path

import pytest

from neatcomp.config import ParamsError, validate_params
from stages.compose import compose

CONF = Path(__file__).resolve().parents[1] / "conf"


def _profile(name: str) -> dict:
    return compose([f"profile={name}"], CONF)


@pytest.mark.parametrize("profile", ["smoke", "default", "paper"])
def test_profiles_validate(profile):
    p = validate_params(_profile(profile))
    assert p.boxman.levels and p.boxman.dqn.batch_size >= 1 and p.testing.episodes >= 1
    assert p.neat_for("boxman")[0].population == _profile(profile)["experiments"]["boxman"][
        "neat"]["population"]


def test_n_jobs_is_capped_at_the_cores():
    p = _profile("default")
    p["execution"]["n_jobs"] = 1000
    assert validate_params(p).n_jobs == (os.cpu_count() or 1)


def test_neat_section_must_name_every_hyperparameter():
    p = _profile("default")
    del p["neat"]["conn_add_prob"]
    with pytest.raises(ParamsError, match=r"neat: missing keys \['conn_add_prob'\]"):
        validate_params(p)


@pytest.mark.parametrize("change,needle", [
    (lambda b: b["dqn"].update(lr=-1.0), "boxman.dqn.lr"),
    (lambda b: b["dqn"].update(batchsize=3), "batchsize"),
    (lambda b: b["dqn"].update(lr="3e-4"), "boxman.dqn.lr"),
    (lambda b: b["convergence"].update(tolerance=2), "boxman.convergence.tolerance"),
    (lambda b: b["convergence"].update(if_not_converged="ignore"),
     "boxman.convergence.if_not_converged"),
    (lambda b: b.update(levels=[0.0]), "boxman.levels[0]"),
    (lambda b: b.update(seeds=[]), "boxman.seeds"),
])
def test_bad_boxman_params_name_the_key(change, needle):
    p = _profile("smoke")
    change(p["boxman"])
    with pytest.raises(ParamsError, match=needle.replace("[", r"\[").replace("]", r"\]")):
        validate_params(p)


@pytest.mark.parametrize("change,needle", [
    (lambda p: p["envs"]["fr9_slip05"].update(slip=float("nan")), "envs.fr9_slip05.slip"),
    (lambda p: p["wvf"]["fr9"].update(levels=[0.3, 1.0, float("nan")]), r"wvf.fr9.levels\[2\]"),
    (lambda p: p["wvf"]["fr9"].update(levels=[float("nan")]), r"wvf.fr9.levels\[0\]"),
    (lambda p: p["neat"].update(conn_add_prob=float("inf")), "neat.conn_add_prob"),
    (lambda p: p["boxman"]["dqn"].update(lr=float("nan")), "boxman.dqn.lr"),
    (lambda p: p["experiments"]["and_optimality"].update(runs=[0, 0, 1]),
     "experiments.and_optimality.runs"),
    (lambda p: p["wvf"]["fr9"].update(seeds=[0, 1, 1]), "wvf.fr9.seeds"),
    (lambda p: p["experiments"]["large"].update(compositions=["and", "and"]),
     "experiments.large.compositions"),
])
def test_non_finite_numbers_and_repeated_list_values_name_the_key(change, needle):
    p = _profile("smoke")
    change(p)
    with pytest.raises(ParamsError, match=needle) as err:
        validate_params(p)
    assert "finite" in str(err.value) or "repeated" in str(err.value)


@pytest.mark.parametrize("override,needle", [
    ("neat.population=abc", "neat.population"),
    ("profile=nope", "allowed: one of ['default', 'paper', 'smoke']"),
    ("neat.populaton=3", "neat.populaton"),
])
def test_compose_validates_before_it_writes(tmp_path, override, needle):
    import subprocess
    import sys

    (tmp_path / "conf").symlink_to(CONF)
    root = CONF.parent
    proc = subprocess.run([sys.executable, "-m", "stages.compose", override], cwd=tmp_path,
                          env={"PYTHONPATH": str(root), "PATH": "/usr/bin:/bin"},
                          capture_output=True, text=True)
    assert proc.returncode == 2 and needle in proc.stderr, proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "params.yaml").exists()


def test_a_population_beyond_the_memory_is_refused_naming_the_limit():
    p = _profile("smoke")
    p["neat"]["population"] = 1_000_000_000
    with pytest.raises(ParamsError, match=r"neat.population: got 1000000000; allowed: at most "
                                          r"\d+ on this machine"):
        validate_params(p)


@pytest.mark.parametrize("change,needle", [
    (lambda w: w.update(learner="fast"), "wvf.learner: got 'fast'"),
    (lambda w: w.update(learner=3), "wvf.learner: got 3"),
    (lambda w: w.update(learner={"alpha": 1.0}), "wvf.learner: missing keys"),
    (lambda w: w.update(learner={"alpha": 0.0, "alpha_decay": 0.0, "epsilon": 1.0,
                                 "q_init": 0.0, "discover_goals": True}), "wvf.learner.alpha"),
    (lambda w: w.update(learner={"alpha": 1.0, "alpha_decay": 0.0, "epsilon": 1.0,
                                 "q_init": 0.0, "discover_goals": "yes"}),
     "wvf.learner.discover_goals"),
    (lambda w: w.update(convergence="returns"), "wvf.convergence: got 'returns'"),
    (lambda w: w.update(value_tolerance=0.0), "wvf.value_tolerance"),
    (lambda w: w.pop("learner"), r"wvf: missing keys \['learner'\]"),
])
def test_bad_learner_or_convergence_params_name_the_key(change, needle):
    p = _profile("smoke")
    change(p["wvf"])
    with pytest.raises(ParamsError, match=needle):
        validate_params(p)


def test_a_learner_mapping_is_a_valid_param():
    p = _profile("smoke")
    p["wvf"]["learner"] = {"alpha": 1.0, "alpha_decay": 0.0, "epsilon": 1.0, "q_init": 0.0,
                           "discover_goals": True}
    p["wvf"]["convergence"] = "values"
    params = validate_params(p)
    assert params.wvf_learner["discover_goals"] is True
    assert params.wvf_convergence == ("values", 0.01)


@pytest.mark.parametrize("change,needle", [
    (lambda e: e["budget_small"].pop("level"), r"experiments.budget_small.level: got None"),
    (lambda e: e["budget_small"].update(level=0.45),
     r"experiments.budget_small.level: got 0.45; allowed: one of \[0.3, 1.0\]"),
    (lambda e: e["budget_small"].update(settings=["exact", "noisy"]),
     r"experiments.budget_small.settings\[1\]: got 'noisy'"),
    (lambda e: e["budget_small"]["neat"].update(sampling="exact"),
     r"experiments.budget_small.neat: unknown keys \['sampling'\]"),
    (lambda e: e["and_ceiling"]["neat"].update(sampling="all"),
     r"experiments.and_ceiling.neat.sampling: got 'all'"),
    (lambda e: e["and_ceiling"].update(level=0.3), r"experiments.and_ceiling.level: got 0.3"),
])
def test_bad_ceiling_or_budget_params_name_the_key(change, needle):
    p = _profile("smoke")
    change(p["experiments"])
    with pytest.raises(ParamsError, match=needle):
        validate_params(p)


def test_an_experiment_samples_as_its_own_neat_or_its_setting_says():
    params = validate_params(_profile("default"))
    assert params.sampling_for("and_optimality") == params.neat_sampling == "independent"
    assert params.sampling_for("and_ceiling") == "exact"
    assert [params.sampling_for("budget_large", s) for s in ("independent", "exact")] == [
        "independent", "exact"]
    assert params.sizes_for("budget_medium") == (300, 150, 25)


@pytest.mark.parametrize("change,needle", [
    (lambda s: s.update(learners=["today", "fast"]), r"protocol_study.learners\[1\]: got 'fast'"),
    (lambda s: s.update(definitions=["returns"]), r"protocol_study.definitions\[0\]"),
    (lambda s: s.update(levels=[0.5, 0.9]), "protocol_study.levels: .*include 1.0"),
    (lambda s: s.update(levels=[0.0, 1.0]), r"protocol_study.levels\[0\]"),
    (lambda s: s.update(env="fr9_slip05"), "protocol_study.env: got 'fr9_slip05'.*without slip"),
    (lambda s: s.update(env="fr7"), "protocol_study.env: got 'fr7'"),
    (lambda s: s.update(seeds=[]), "protocol_study.seeds"),
    (lambda s: s.update(max_episodes=0), "protocol_study.max_episodes"),
    (lambda s: s.pop("eval_every"), r"protocol_study: missing keys \['eval_every'\]"),
])
def test_bad_protocol_study_params_name_the_key(change, needle):
    p = _profile("smoke")
    change(p["protocol_study"])
    with pytest.raises(ParamsError, match=needle):
        validate_params(p)


@pytest.mark.parametrize("change,needle", [
    (lambda p: p["wvf"].update(optimal_wvfs="vi"), "wvf.optimal_wvfs: got 'vi'"),
    (lambda p: p["wvf"].update(optimal_seeds=[0, 0]), "wvf.optimal_seeds"),
    (lambda p: p["experiments"]["slip"].update(runs=[0, 7]),
     r"experiments.slip.runs\[1\]: got 7"),  # an env-axis run r uses optimal seed r
    (lambda p: p["convergence"]["max_episodes"].pop("fr9_slip25"),
     "convergence.max_episodes.fr9_slip25 .*wvf.exact"),
    (lambda p: p["fitness_curve"].update(env="fr13"), "fitness_curve.env: got 'fr13'"),
])
def test_bad_optimal_wvf_params_name_the_key(change, needle):
    p = _profile("smoke")
    change(p)
    with pytest.raises(ParamsError, match=needle):
        validate_params(p)


@pytest.mark.parametrize("change,needle", [
    (lambda p: p["wvf"]["fr9_plateau"].update(convergence="plateau"),
     "wvf.fr9_plateau.convergence: got 'plateau'"),
    (lambda p: p["wvf"]["fr9"].update(anchor="fr9"), r"wvf.fr9: unknown keys \['anchor'\]"),
    (lambda p: p["policies"].update(experiments=[]), "policies.experiments: got \\[\\]"),
    (lambda p: p["policies"].update(experiments=["and_plateau", "and_plateau"]),
     "policies.experiments"),
    (lambda p: p["policies"].update(experiments=["not_optimality"]),
     "policies.experiments: got 'not_optimality'.*learn AND"),
    (lambda p: p["policies"].update(experiments=["and_plateau", "and_optimality"]),
     "policies.experiments: got 'and_plateau'.*exact WVFs"),
    (lambda p: p["policies"].update(experiments=["and_optimality", "boxman"]),
     "policies.experiments: got 'boxman'"),
    (lambda p: p["policies"].update(experiment="and_optimality"),
     r"policies: unknown keys \['experiment'\]"),
])
def test_bad_thesis_protocol_or_policies_params_name_the_key(change, needle):
    p = _profile("smoke")
    change(p)
    with pytest.raises(ParamsError, match=needle):
        validate_params(p)


def test_a_grid_counts_n_its_own_way_or_the_default_way():
    p = _profile("default")
    params = validate_params(p)
    assert params.grid_convergence("fr9_plateau") == ("policy", 0.01)
    assert params.grid_convergence("fr9") == params.wvf_convergence == ("composition", 0.01)
    p["wvf"]["fr9"]["convergence"] = "values"
    assert validate_params(p).grid_convergence("fr9") == ("values", 0.01)


@pytest.mark.parametrize("change,needle", [
    (lambda v: v["margin"].update(mean_return=0.0), "verdict.margin.mean_return"),
    (lambda v: v["margin"].update(success_rate=float("inf")), "verdict.margin.success_rate"),
    (lambda v: v["margin"].update(success_rate="0.01"), "verdict.margin.success_rate"),
    (lambda v: v["margin"].pop("success_rate"), r"verdict.margin: missing keys"),
    (lambda v: v["margin"].update(return_=0.1), r"verdict.margin: unknown keys \['return_'\]"),
    (lambda v: v.update(alpha=0.05), r"verdict: unknown keys \['alpha'\]"),
])
def test_bad_verdict_params_name_the_key(change, needle):
    p = _profile("default")
    change(p["verdict"])
    with pytest.raises(ParamsError, match=needle):
        validate_params(p)


@pytest.mark.parametrize("profile", ["smoke", "default", "paper"])
def test_the_margins_are_the_same_at_every_scale(profile):
    """Fixed before the verdicts were read (docs/choices.md): 0.05 return, 0.01 success."""
    assert validate_params(_profile(profile)).verdict.margins == {"mean_return": 0.05,
                                                                  "success_rate": 0.01}

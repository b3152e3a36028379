"""The file layout of the pipeline: the one place that knows where results live.

The stages and the dvc.yaml generator (``stages.dvcgen``) both take their paths from here.
Arguments may be DVC template expressions (``"${item.setting}"``), so the generator writes
the same layout that the stages use. The library (``neatcomp``) knows no paths.
"""

from __future__ import annotations

from pathlib import Path

# Statistics views that are not experiments of params (each has its own stage and folders).
POOL = "boxman_pool"
"""The thesis' pooled Boxman view: best stored genomes of all runs (F11)."""
TRANSFER = "transfer"
"""AND in Boxman by source (S10, F12)."""

RESULTS = Path("results")
FIGURES = Path("figures")
PAPER = Path("paper")
PARAMS = Path("params.yaml")


def code_fingerprint(module: str) -> Path:
    """The fingerprint of the code stage script ``module`` runs (stages.code)."""
    return RESULTS / "code" / f"{module}.json"


def convergence_path(env: str, root: Path = RESULTS) -> Path:
    """N of a Four Rooms env config, or of Boxman (``env`` "boxman")."""
    return root / "convergence" / f"{env}.json"


def wvf_level_dir(env: str, level) -> Path:
    return RESULTS / "wvf" / env / f"p{level}"


def wvf_path(env: str, level, seed) -> Path:
    return wvf_level_dir(env, level) / f"s{seed}.npz"


def exact_wvf_path(env: str) -> Path:
    return RESULTS / "wvf_exact" / f"{env}.npz"


def optimal_wvf_dir(env: str) -> Path:
    """The "optimal" sets of an env config, one per seed (exact or converged, see
    ``wvf.optimal_wvfs``)."""
    return RESULTS / "wvf_optimal" / env


def optimal_wvf_path(env: str, seed) -> Path:
    return optimal_wvf_dir(env) / f"s{seed}.npz"


def experiment_wvfs(axis: str, env: str, setting, level=None) -> Path:
    """What an experiment's setting trains and tests on: the folder of Q-learned sets of a
    level (axis optimality; axis sampling: the experiment's ``level`` for every setting), or
    the optimal sets of an env config (axis env)."""
    if axis == "sampling":
        return wvf_level_dir(env, level)
    return wvf_level_dir(env, setting) if axis == "optimality" else optimal_wvf_dir(setting)


def experiment_wvf(axis: str, env: str, setting, run, level=None) -> Path:
    """The one WVF set run ``run`` of a setting uses."""
    if axis == "sampling":
        return wvf_path(env, level, run)
    return wvf_path(env, setting, run) if axis == "optimality" else \
        optimal_wvf_path(setting, run)


def operator_setting_dir(experiment: str, setting) -> Path:
    return RESULTS / "operators" / experiment / str(setting)


def operator_dir(experiment: str, setting, composition: str, run) -> Path:
    return operator_setting_dir(experiment, setting) / composition / f"run{run}"


def tests_root(experiment: str) -> Path:
    """Every test CSV of an experiment (or statistics view), all settings."""
    return RESULTS / "tests" / experiment


def test_dir(experiment: str, setting) -> Path:
    return tests_root(experiment) / str(setting)


def test_csv(experiment: str, setting, run) -> Path:
    return test_dir(experiment, setting) / f"run{run}.csv"


def stats_csv(name: str, root: Path = RESULTS) -> Path:
    return root / "stats" / f"{name}.csv"


def stats_tests_csv(name: str, root: Path = RESULTS) -> Path:
    """The tidy test rows a statistics table was computed from."""
    return root / "stats" / f"{name}_tests.csv"


def metrics_json(name: str, root: Path = RESULTS) -> Path:
    return root / "metrics" / f"{name}.json"


def boxman_nets_dir(level) -> Path:
    return RESULTS / "boxman" / "nets" / f"p{level}"


def boxman_checkpoint(level, seed) -> Path:
    return boxman_nets_dir(level) / f"s{seed}.pt"


def boxman_wvf_metrics(level, root: Path = RESULTS) -> Path:
    return metrics_json(f"boxman_wvf_p{level}", root)


def transfer_root(kind: str) -> Path:
    return RESULTS / "transfer" / kind


def transfer_dir(kind: str, run) -> Path:
    return transfer_root(kind) / f"run{run}"


def fitness_curve_dir() -> Path:
    return RESULTS / "fitness_curve"


def symbolic_json(root: Path = RESULTS) -> Path:
    return root / "symbolic.json"


def claims_csv(root: Path = RESULTS) -> Path:
    return root / "claims.csv"


def claims_json(root: Path = RESULTS) -> Path:
    return root / "claims.json"


def headline_json(root: Path = RESULTS) -> Path:
    return root / "headline.json"


def timings_dir(root: Path = RESULTS) -> Path:
    return root / "timings"


def timing_path(stage: str) -> Path:
    """Where ``stages.timed`` records the cost of one stage (its name as in dvc.lock)."""
    return timings_dir() / f"{stage}.json"


def figure_base(fid: str, root: Path = FIGURES) -> Path:
    """figures/Fk, to which .pdf, .png and .csv are added."""
    return root / fid


def figure_files(fid: str) -> list[Path]:
    return [figure_base(fid).with_suffix(ext) for ext in (".pdf", ".png", ".csv")]


def protocol_dir(pair: str | None = None, root: Path = RESULTS) -> Path:
    """F14's protocol study: one folder per (learner, N definition), named LEARNER-DEFINITION."""
    base = root / "protocol"
    return base if pair is None else base / pair

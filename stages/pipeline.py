"""The one declaration of the pipeline's figures, statistics tables and thesis claims.

Experiments (env, axis, settings, runs, sizes) live in params; this registry says what is
drawn, tested and claimed from them. ``dvc.yaml`` (stages.dvcgen), the figure stage, the
claims, the paper's per-figure tables and the pipeline tests all follow from it. Adding a
figure: an entry in FIGURES and its draw function in stages/figures.py.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

from stages import paths

POOL, TRANSFER = paths.POOL, paths.TRANSFER


@dataclass(frozen=True)
class Table:
    """A statistics table (results/stats/NAME.csv): an experiment of params or a view."""

    name: str
    title: str
    """How the paper's appendix names it (LaTeX)."""


@dataclass(frozen=True)
class Headline:
    """A figure's key comparison for results/headline.json: the ``operator`` minus the fixed
    operator for ``composition`` at ``setting`` (the nearest setting a profile has, if it
    lacks this one), from the figure's first statistics table."""

    composition: str
    operator: str
    setting: str


@dataclass(frozen=True)
class Figure:
    """One figure of spec S11, drawn by ``stages.figures.draw_<draw>``.

    ``tables``: the statistics tables it draws (their CSVs are its inputs); ``inputs``:
    other result paths it reads; ``params``: the params keys its draw function reads
    (the tracking test checks them against its reads). ``{policy_experiment}`` and
    ``{policy_env}`` in either stand for each of F5's experiments (``policies.experiments``)
    and its env, ``{exact_env}`` for the first one's env (whose exact WVFs F5 draws).
    """

    id: str
    thesis: str
    content: str
    draw: str
    tables: tuple[Table, ...] = ()
    inputs: tuple[Path, ...] = ()
    params: tuple[str, ...] = ()
    headline: Headline | None = None


def _exp_params(name: str, *keys: str) -> tuple[str, ...]:
    return tuple(f"experiments.{name}.{k}" for k in keys)


REFERENCE_PROFILE = "default"
"""The profile whose stored claims every paper sets beside its own (Table "claims at two
scales"): the scale the pipeline runs by default, against which the thesis-scale paper reads."""


def stored_claims(profile: str) -> Path:
    """A profile's claims as ``neatcomp store claims PROFILE`` stored them, tracked by git."""
    return Path("store") / "claims" / f"{profile}.json"


PROTOCOLS = (paths.convergence_path("fr9"), paths.convergence_path("fr9_plateau"))
"""The N of each WVF protocol's 9x9 sets (ours: composition; the thesis': return plateau),
which F4, F6 and F7 set side by side."""

BUDGETS = ("small", "medium", "large")
"""F15's experiments, ``budget_SIZE`` (and ``budget_SIZE_plateau``), in order of budget."""
BUDGET_PROTOCOLS = (("", ""), ("_plateau", ", the thesis protocol"))
"""F15's experiment-name suffix of each WVF protocol, and how the appendix names it."""

FIGURES = (
    Figure("F1", "Fig 4.2", "Q-learning episodes vs mean return, one base task, 9x9, with N "
           "under both WVF protocols", "F1", inputs=PROTOCOLS),
    Figure("F2", "Fig 4.3", "NEAT mean and max fitness per generation (AND, optimal WVFs)",
           "F2", inputs=(paths.fitness_curve_dir(),),
           params=("fitness_curve.composition", "fitness_curve.population",
                   "fitness_curve.episodes", "wvf.optimal_wvfs")),
    Figure("F3", "Fig 4.4", "learned AND vs min over (q1, q2), with the symbolic fit", "F3",
           inputs=(paths.fitness_curve_dir(), paths.symbolic_json()),
           params=("wvf.optimal_wvfs",)),
    Figure("F4", "Fig 4.5", "AND vs optimality, with the exact-sampling ceiling (ours), "
           "under both WVF protocols", "along_optimality",
           (Table("and_optimality", "AND against WVF optimality (9x9)"),
            Table("and_ceiling", "AND against WVF optimality, NEAT with exact sampling: the "
                  "noise-free ceiling (9x9)"),
            Table("and_plateau", "AND against WVF optimality, the thesis protocol (9x9)"),
            Table("and_ceiling_plateau", "AND against WVF optimality, NEAT with exact "
                  "sampling, the thesis protocol (9x9)")),
           inputs=PROTOCOLS,
           params=_exp_params("and_optimality", "settings", "compositions", "runs", "env")
           + _exp_params("and_ceiling", "settings", "runs", "neat.population",
                         "neat.generations", "neat.episodes", "env")
           + _exp_params("and_plateau", "settings", "compositions", "runs", "env")
           + _exp_params("and_ceiling_plateau", "settings", "runs", "neat.population",
                         "neat.generations", "neat.episodes", "env"),
           headline=Headline("and", "learned", "0.6")),
    Figure("F5", "Fig 4.6", "policies for (G1 OR G2) AND (G2 OR G4) at 60%", "F5",
           inputs=(paths.RESULTS / "operators" / "{policy_experiment}",
                   paths.RESULTS / "wvf" / "{policy_env}", paths.exact_wvf_path("{exact_env}")),
           params=("policies.experiments", "policies.setting", "policies.run",
                   "policies.operands", "experiments.{policy_experiment}.axis",
                   "experiments.{policy_experiment}.env")),
    Figure("F6", "Fig 4.7", "NOT vs optimality, under both WVF protocols",
           "along_optimality",
           (Table("not_optimality", "NOT against WVF optimality (9x9)"),
            Table("not_plateau", "NOT against WVF optimality, the thesis protocol "
                  "(9x9)")),
           inputs=PROTOCOLS,
           params=_exp_params("not_optimality", "settings", "compositions", "runs", "env")
           + _exp_params("not_plateau", "settings", "compositions", "runs", "env"),
           headline=Headline("not", "learned", "0.6")),
    Figure("F7", "Fig 4.8", "OR vs optimality, under both WVF protocols",
           "along_optimality",
           (Table("or_optimality", "OR against WVF optimality (9x9)"),
            Table("or_plateau", "OR against WVF optimality, the thesis protocol "
                  "(9x9)")),
           inputs=PROTOCOLS,
           params=_exp_params("or_optimality", "settings", "compositions", "runs", "env")
           + _exp_params("or_plateau", "settings", "compositions", "runs", "env"),
           headline=Headline("or", "learned", "0.6")),
    Figure("F8", "Fig 4.9", "13x13, 12 goals, AND / OR / NOT at 50%", "F8",
           (Table("large", "13x13, 12 goals, 50\\% WVFs"),),
           params=_exp_params("large", "settings", "runs"),
           headline=Headline("and", "learned", "0.5")),
    Figure("F9", "Fig 4.10", "AND, optimal WVFs, slip 5-25%", "F9",
           (Table("slip", "AND under slip, optimal WVFs (9x9)"),),
           inputs=(paths.RESULTS / "wvf_exact",),
           params=_exp_params("slip", "settings", "runs") + ("wvf.optimal_wvfs",),
           headline=Headline("and", "learned", "fr9_slip25")),
    Figure("F10", "Fig 4.11", "non-viable reward, success-rate fitness, AND / OR / NOT",
           "F10", (Table("nonviable", "non-viable reward, optimal WVFs, success rate (9x9)"),),
           params=_exp_params("nonviable", "runs") + ("wvf.optimal_wvfs",),
           headline=Headline("and", "learned", "fr9_nonviable")),
    Figure("F11", "Fig 5.2", "Boxman AND / OR / NOT at 50%, fixed vs learned", "F11",
           (Table("boxman", "Boxman, 50\\% DQN WVFs, one operator per run"),
            Table(POOL, "Boxman, pooled: best stored genomes of all runs")),
           params=_exp_params("boxman", "settings", "runs", "pool", "neat.population",
                              "neat.generations", "neat.episodes"),
           headline=Headline("and", "learned", "0.5")),
    Figure("F12", "Fig 5.3", "Boxman AND by source, with sample counts", "F12",
           (Table(TRANSFER, "Boxman AND by source (transfer)"),),
           params=("transfer.level", "transfer.runs", "transfer.source.experiment",
                   "transfer.source.setting"),
           headline=Headline("and", "zero_shot", "0.5")),
    Figure("F13", "Fig 3.3", "diagram of an evolved pointwise operator network", "F13",
           inputs=(paths.fitness_curve_dir(),), params=("wvf.optimal_wvfs",)),
    Figure("F14", "ours", "the WVF protocol: fixed operators against optimality for each "
           "(learner, N definition)", "F14", inputs=(paths.protocol_dir(),),
           params=("protocol_study.learners", "protocol_study.definitions",
                   "protocol_study.seeds")),
    Figure("F15", "ours", "learned AND minus min at one WVF level against the NEAT budget, "
           "per sampling mode, under both WVF protocols", "F15",
           tuple(Table(f"budget_{size}{p}", f"NEAT budget curve, {size} budget: AND at one WVF "
                       f"level by sampling mode{t} (9x9)") for p, t in BUDGET_PROTOCOLS
                 for size in BUDGETS),
           inputs=PROTOCOLS,
           params=tuple(k for p, _ in BUDGET_PROTOCOLS for size in BUDGETS
                        for k in _exp_params(f"budget_{size}{p}", "env", "level", "runs",
                                             "neat.population", "neat.generations",
                                             "neat.episodes"))),
    Figure("F16", "ours", "learned minus fixed against the fixed operator's regret, every "
           "experiment, setting and composition, at this scale and the reference's", "F16",
           inputs=(paths.claims_json(), stored_claims(REFERENCE_PROFILE)),
           params=("verdict.margin",)),
)
FIGURE_IDS = tuple(f.id for f in FIGURES)
TABLES = tuple({t.name: (t, f.id) for f in reversed(FIGURES) for t in f.tables}[name]
               for name in dict.fromkeys(t.name for f in FIGURES for t in f.tables))
"""Every statistics table once, with the first figure that draws it, in the paper's order."""


def figure(fid: str) -> Figure:
    for f in FIGURES:
        if f.id == fid:
            return f
    raise KeyError(f"figure: unknown id {fid!r}; allowed: {list(FIGURE_IDS)}")


def figure_of(table: str) -> str:
    return next(fid for t, fid in TABLES if t.name == table)


@dataclass(frozen=True)
class Claim:
    """A claim: one comparison of a statistics table at some settings (None: all).

    ``operator`` is compared with ``versus`` (the fixed operator unless stated) on the same
    runs. ``kind`` says how it is judged (:mod:`neatcomp.verdicts`): "better" by the paired
    one-sided test, "no_better" (also the rows the thesis marks ns) by non-superiority at the
    margin, "equal" by equivalence, "level" against a ceiling; "fit" and "by_design" are
    judged in stages/claims.py. ``ours``: a claim of this project, not of the thesis, counted
    apart from the thesis' claims."""

    id: str
    section: str
    table: str
    composition: str
    operator: str
    settings: tuple | None
    kind: str
    statement: str
    versus: str = "fixed"
    ours: bool = False
    protocol: str = "ours"
    """The WVF protocol of its table: "ours" (N counts composition convergence) or "thesis"
    (the return plateau, :data:`THESIS_PROTOCOL`)."""

    @property
    def figure(self) -> str:
        return figure_of(self.table)


THESIS_PROTOCOL = {"and_optimality": "and_plateau", "not_optimality": "not_plateau",
                   "or_optimality": "or_plateau", "and_ceiling": "and_ceiling_plateau",
                   **{f"budget_{size}": f"budget_{size}_plateau" for size in BUDGETS}}
"""Each 9x9 experiment on today's WVF protocol and its twin on the thesis' (issue 38): the
same experiment, its levels counted from the base tasks' return plateau."""

SYMBOLIC_RUNS = ("and_optimality", "1.0")
"""C4.5 is judged on every run's learned AND of this experiment at this (100%) setting."""

COINCIDENT = {"mellowmax": "logsumexp"}
"""Approximations judged once: MellowMax is LogSumExp less log(2)/alpha, a constant, so at
one alpha both give the same greedy policy; the claims judge LogSumExp's rows for both (each
run chooses its own alpha per approximation, so their means can differ a little: the thesis
protocol's 15% AND, -11.081 against -11.070 in the paper profile)."""

CLAIMS = (
    Claim("C4.6a", "4.6", "and_optimality", "and", "learned", (0.45, 0.6, 0.75, 0.9),
          "better", "Learned AND beats min for WVFs of 45-90% optimality"),
    Claim("C4.6b", "4.6", "and_optimality", "and", "learned", (1.0,), "equal",
          "Learned AND matches min with optimal (100%) WVFs"),
    Claim("C4.6c", "4.6", "and_optimality", "and", "boltzmann", (0.15, 0.3), "better",
          "Approximations beat min at 15% and 30% optimality (Boltzmann)"),
    Claim("C4.6d", "4.6", "and_optimality", "and", "logsumexp", (0.15, 0.3), "better",
          "Approximations beat min at 15% and 30% optimality (LogSumExp)"),
    Claim("C4.6j", "4.6", "and_optimality", "and", "boltzmann", (0.15, 0.3), "better",
          "Approximations beat the learned AND too at 15% and 30% (Boltzmann)",
          versus="learned"),
    Claim("C4.6k", "4.6", "and_optimality", "and", "logsumexp", (0.15, 0.3), "better",
          "Approximations beat the learned AND too at 15% and 30% (LogSumExp)",
          versus="learned"),
    Claim("C4.6f", "4.6", "not_optimality", "not", "learned", None, "better",
          "Learned NOT beats the fixed negation across optimality levels"),
    Claim("C4.6g", "4.6", "or_optimality", "or", "learned", None, "no_better",
          "No significant OR advantage over max for learned operators"),
    Claim("C4.6h", "4.6", "or_optimality", "or", "boltzmann", None, "no_better",
          "No significant OR advantage over max for the approximations (Boltzmann)"),
    Claim("C4.6m", "4.6", "or_optimality", "or", "boltzmann", (0.15,), "no_better",
          "At low optimality the approximations outdo the learned OR, not significantly "
          "(Boltzmann)", versus="learned"),
    Claim("C4.7a", "4.7", "large", "and", "learned", None, "better",
          "13x13 at 50%: learned AND beats min"),
    Claim("C4.7b", "4.7", "large", "or", "learned", None, "better",
          "13x13 at 50%: learned OR beats max"),
    Claim("C4.7c", "4.7", "large", "not", "learned", None, "better",
          "13x13 at 50%: learned NOT beats the fixed negation"),
    Claim("C4.7d", "4.7", "large", "and", "boltzmann", None, "no_better",
          "13x13 at 50%: the AND approximation is only competitive with min (Fig 4.9's ns; "
          "Boltzmann)"),
    Claim("C4.8a", "4.8", "slip", "and", "learned", None, "better",
          "Under slip 5-25%, learned AND beats min at every level"),
    Claim("C4.9a", "4.9", "nonviable", "and", "learned", None, "better",
          "Non-viable reward: learned AND succeeds more often than min"),
    Claim("C4.9b", "4.9", "nonviable", "not", "learned", None, "better",
          "Non-viable reward: learned NOT succeeds more often than the fixed negation"),
    Claim("C4.9c", "4.9", "nonviable", "and", "boltzmann", None, "better",
          "Non-viable reward: the AND approximation beats min (Boltzmann)"),
    Claim("C4.9d", "4.9", "nonviable", "or", "fixed", None, "level",
          "Non-viable reward: max composes OR with perfect success"),
    Claim("C4.9e", "4.9", "nonviable", "or", "learned", None, "level",
          "Non-viable reward: the learned OR composes with perfect success"),
    Claim("C4.9f", "4.9", "nonviable", "or", "boltzmann", None, "level",
          "Non-viable reward: the OR approximation composes with perfect success (Boltzmann)"),
    Claim("C4.6i", "4.6", "and_ceiling", "and", "learned", None, "better",
          "With exact sampling, learned AND beats min at 45-90% optimality", ours=True),
    Claim("C5.3a", "5.3", "boxman", "and", "learned", None, "better",
          "Boxman at 50%: learned AND beats min"),
    Claim("C5.3b", "5.3", "boxman", "or", "learned", None, "no_better",
          "Boxman at 50%: learned OR ahead of max, not significantly (Fig 5.2's ns)"),
    Claim("C5.3c", "5.3", "boxman", "not", "learned", None, "no_better",
          "Boxman at 50%: learned NOT ahead of the fixed negation, not significantly "
          "(Fig 5.2's ns)"),
    Claim("C5.4a", "5.4", TRANSFER, "and", "zero_shot", None, "better",
          "Zero-shot AND from Four Rooms beats min in Boxman"),
    Claim("C5.4b", "5.4", TRANSFER, "and", "boxman", None, "better",
          "AND learned in Boxman beats min"),
    Claim("C5.4c", "5.4", TRANSFER, "and", "finetune", None, "better",
          "Fine-tuned AND beats min in Boxman"),
    Claim("C5.4d", "5.4", TRANSFER, "and", "finetune", None, "equal",
          "Fine-tuned AND returns about as much as AND learned in Boxman", versus="boxman"),
    Claim("C5.4e", "5.4", TRANSFER, "and", "zero_shot_scaled", None, "better",
          "Zero-shot AND rescaled to Boxman's value range beats min", ours=True),
)
"""The comparisons of the thesis' chapters 4 and 5 (and two of ours), in its order. The
symbolic fit (C4.5), the sample ratio of fine-tuning (C5.4f) and the synthesis over every
experiment (C6.1, ours) are judged in stages/claims.py."""

UNDER_BOTH = {"C4.6a", "C4.6c", "C4.6d", "C4.6f", "C4.6g", "C4.6h", "C4.6i", "C4.6j",
              "C4.6k", "C4.6m"}
"""The claims of §4.6 judged under each WVF protocol. C4.6b (learned AND on optimal WVFs)
is one row: under both protocols its sets are the converged ones (the thesis protocol's
anchor is today's 100%)."""

CLAIMS = CLAIMS + tuple(replace(c, table=THESIS_PROTOCOL[c.table], protocol="thesis")
                        for c in CLAIMS if c.id in UNDER_BOTH)
"""Every claim row's comparison: the thesis' claims under today's protocol, then those of
§4.6 again under the thesis' protocol."""

"""Where each parameter's value comes from (issue 39), for the paper's parameter table: given
by the thesis (with the passage), chosen by us (with where docs/choices.md gives the reason),
or neat-python's own default. One annotated list, matched against the params' dotted keys
in order (shell-style patterns, the first match wins); every key must match one
(tests/test_param_sources.py), so a new param cannot reach the paper unannotated."""

from __future__ import annotations

from fnmatch import fnmatchcase
from functools import cache

THESIS, OURS, LIBRARY = "thesis", "ours", "neat-python"

# The thesis' experiments, by our experiment names: the figure (and so the passage) that gives
# their settings and run counts.
_FIGURES = {"and_optimality": "Fig 4.5, §4.6", "not_optimality": "Fig 4.7, §4.6",
            "or_optimality": "Fig 4.8, §4.6", "large": "Fig 4.9, §4.7",
            "slip": "Fig 4.10, §4.8", "nonviable": "Fig 4.11, §4.9",
            "boxman": "Fig 5.2, §5.3"}

_RUNS = {"and_optimality": 10, "not_optimality": 5, "or_optimality": 5, "large": 10,
         "slip": 10, "nonviable": 5, "boxman": 3}
"""The thesis' run count of each of its experiments (its figures' captions)."""

SOURCES: list[tuple] = [
    # (pattern, source, note[, the thesis' value: where this profile's differs, it is ours])
    ("profile_name", OURS, "the profile's name (README)"),
    ("execution.*", OURS, "how stages run; results are the same for any value"),
    ("envs.*.layout", THESIS, "§4.1: 9×9 and 13×13 Four Rooms"),
    ("envs.*.reward", THESIS, "§4.1 and §4.9 (the non-viable reward)"),
    ("envs.*.slip", THESIS, "§4.8: the slip levels of Fig 4.10"),
    ("convergence.*", OURS, "the budget and spacing of the N measurement (choices: WVF learning)"),
    ("wvf.learner", OURS, "the protocol study's choice, F14 (choices: WVF learning)"),
    ("wvf.convergence", OURS, "what N counts, F14 (choices: WVF learning)"),
    ("wvf.value_tolerance", OURS, "F14's `values` definition of N"),
    ("wvf.fr9_plateau.convergence", THESIS, "§4.2 and Fig 4.2: N at the return plateau"),
    ("wvf.fr13.levels", THESIS, "§4.7: sets of about 50% optimality"),
    ("wvf.*.levels", THESIS, "§4.6: the optimality levels of Figs 4.5, 4.7, 4.8"),
    ("wvf.*.seeds", OURS, "one WVF set per run (the thesis re-trains sets per data point, §4.4)"),
    ("wvf.exact", OURS, "value iteration where it is exact (choices: Exact tools)"),
    ("wvf.optimal_wvfs", OURS, "what 'optimal' sets are (choices: WVF learning)"),
    ("wvf.optimal_seeds", OURS, "one optimal set per run, as the level sets"),
    ("protocol_study.*", OURS, "F14, the WVF protocol study"),
    ("neat.population", THESIS, "§4.1", 300),
    ("neat.generations", THESIS, "§4.1", 3000),
    ("neat.episodes", THESIS, "§4.1", 25),
    ("neat.sampling", THESIS, "Algorithm 2: each network's own episodes"),
    ("neat.activations", THESIS, "§3.3: the seven activation functions"),
    ("neat.prune_dead_nodes", OURS, "lean genomes (choices: Learned operators)"),
    ("neat.*", OURS, "§3.3 names the parameter, not its value (choices: Learned operators)"),
    ("testing.episodes", THESIS, "§4.3", 10_000),
    ("testing.validation_episodes", OURS, "selection on validation episodes (choices)"),
    ("verdict.*", OURS, "the margins of the four outcomes (choices: Four outcomes)"),
    *[(f"experiments.{name}.runs", THESIS, _FIGURES[name], ("runs", n))
      for name, n in _RUNS.items()],
    ("experiments.boxman.neat.generations", THESIS, "§5.3", 800),
    ("experiments.boxman.neat.population", THESIS, "§5.3", 80),
    ("experiments.boxman.neat.episodes", THESIS, "§5.3", 15),
    ("experiments.boxman.pool", THESIS, "Fig 5.2: 10 operators pooled"),
    *[(f"experiments.{name}.*", THESIS, fig) for name, fig in _FIGURES.items()],
    ("experiments.*_plateau.*", OURS, "the same experiment on WVF sets made under the "
     "thesis' protocol (N at the return plateau)"),
    ("experiments.and_ceiling*", OURS, "F4's exact-sampling ceiling"),
    ("experiments.budget_*", OURS, "F15, the NEAT budget curve"),
    ("fitness_curve.population", THESIS, "§4.3", 150),
    ("fitness_curve.generations", THESIS, "§4.3", 1500),
    ("fitness_curve.episodes", THESIS, "§4.3", 15),
    ("fitness_curve.seed", OURS, "one seeded run"),
    ("fitness_curve.*", THESIS, "§4.3: AND on optimal 9x9 WVFs"),
    ("policies.operands", THESIS, "Fig 4.6: (G1 OR G2) AND (G2 OR G4)"),
    ("policies.setting", THESIS, "Fig 4.6: about 60% optimality"),
    ("policies.*", OURS, "which run and protocols F5 draws"),
    ("symbolic.*", OURS, "gplearn's search (§4.5 names the library, not its settings)"),
    ("boxman.levels", THESIS, "§5.3: intermediate (and optimal) value functions"),
    ("boxman.seeds", THESIS, "Fig 5.2: three NEAT runs"),
    ("boxman.dqn.multitask", OURS, "one head per task (choices: Boxman deep WVFs)"),
    ("boxman.*", OURS, "the DQN and its N measurement (choices: Boxman deep WVFs)"),
    ("transfer.runs", THESIS, "Fig 5.3", ("runs", 10)),
    ("transfer.boxman_neat.generations", THESIS, "§5.3", 800),
    ("transfer.boxman_neat.population", THESIS, "§5.3", 80),
    ("transfer.boxman_neat.episodes", THESIS, "§5.3", 15),
    ("transfer.*", OURS, "the transfer's source and fine-tuning (choices: Boxman operators)"),
]


def source(key: str, value=None) -> tuple[str, str] | None:
    """(source, note) of a params key ("neat.elitism"), or None if no pattern names it. A
    NEAT value that equals neat-python's own default is marked as the library's."""
    for pattern, kind, note, *thesis in SOURCES:
        if not fnmatchcase(key, pattern):
            continue
        if thesis and value is not None:
            want = thesis[0]
            runs = isinstance(want, tuple)
            if (len(value) if runs else value) != (want[1] if runs else want):
                shown = f"{want[1]} runs" if runs else f"{want:,}"
                return OURS, f"this profile's scale; the thesis' {note}: {shown}"
            return kind, f"{note}: {want[1]} runs" if runs else f"{note}: {want:,}"
        if kind == OURS and key.startswith("neat.") and value is not None:
            default = library_defaults().get(key.removeprefix("neat."))
            if default is not None and default == value:
                return LIBRARY, "neat-python's default"
        return kind, note
    return None


@cache
def library_defaults() -> dict:
    """neat-python's declared defaults of the reproduction and stagnation items (the
    sections whose every item has one); the genome's and species' items have none that
    our params set."""
    from neat.reproduction import DefaultReproduction
    from neat.stagnation import DefaultStagnation

    found = {}
    for cls in (DefaultReproduction, DefaultStagnation):
        found.update({p.name: p.default for p in cls.parse_config({})._params})
    return found

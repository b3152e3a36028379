"""The experiment parameters (params.yaml / Hydra profiles) as typed, validated data.

:func:`validate_params` is the one place params are checked: unknown keys, wrong types and
out-of-range values raise :class:`ParamsError` naming the full key (``neat.population``)
and what it allows, before any stage does work.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import fields
from types import SimpleNamespace

from neatcomp.envs.fourrooms import LAYOUTS, REWARDS
from neatcomp.hyper import (  # noqa: F401  (ParamsError: the error every check raises)
    FITNESS_KINDS,
    SAMPLING_MODES,
    DQNConfig,
    NEATParams,
    ParamsError,
    capped_jobs,
    check_bool,
    check_choice,
    check_float,
    check_int,
    check_keys,
    check_list,
    check_population,
    fail,
)
from neatcomp.tasks import COMPOSITION_TYPES
from neatcomp.wvf.defaults import (
    CONVERGENCE_DEFINITIONS,
    LEARNER_KEYS,
    LEARNERS,
)

NEAT_SIZES = ("population", "generations")
"""NEAT params an experiment or transfer run may set for itself (with ``episodes``)."""
NEAT_RUN_KEYS = ("episodes", "sampling")
"""Keys of the ``neat`` section that are not neat-python hyperparameters."""
AXES = ("optimality", "env", "sampling")
"""What an experiment's settings are: WVF levels, env configs, or NEAT sampling modes."""


def neat_hyper_keys(neat: Mapping) -> list[str]:
    """The neat-python hyperparameters of a ``neat`` section other than the run sizes: what
    an experiment with its own sizes takes from the global section."""
    return [k for k in neat if k not in NEAT_SIZES + NEAT_RUN_KEYS]


def _own_neat(base: Mapping, own: Mapping) -> tuple[NEATParams, int]:
    """(NEAT params, evaluation episodes) of a run with its own sizes ``own``
    ({population, generations, episodes}) and the global hyperparameters of ``base``."""
    hyper = {k: base[k] for k in neat_hyper_keys(base)}
    merged = {**hyper, "population": own["population"], "generations": own["generations"]}
    return NEATParams.from_dict(merged), int(own["episodes"])


class Experiment:
    """One tabular experiment: operators of some compositions along one axis of settings.

    ``axis`` "optimality": settings are WVF levels of ``env`` (Q-learned sets, one per run
    seed); "env": settings are env keys, with the optimal WVF sets ("optimal WVFs");
    "sampling": settings are NEAT sampling modes, all on the sets of one ``level`` of ``env``
    (F15's budget curve: one experiment per NEAT budget).
    A view over the experiment's params: each attribute reads its key when asked for, so a
    stage reads exactly the keys it uses (see :class:`Params`).
    """

    def __init__(self, name: str, raw: Mapping, neat: Mapping):
        self.name, self._raw, self._neat = name, raw, neat

    axis = property(lambda self: self._raw["axis"])
    env = property(lambda self: self._raw["env"])
    compositions = property(lambda self: list(self._raw["compositions"]))
    settings = property(lambda self: list(self._raw["settings"]))
    runs = property(lambda self: list(self._raw["runs"]))
    fitness = property(lambda self: self._raw["fitness"])
    approximations = property(lambda self: self._raw["approximations"])
    level = property(lambda self: self._raw["level"])
    """Axis "sampling": the WVF level of ``env`` every setting uses."""

    @property
    def has_own_neat(self) -> bool:
        return "neat" in self._raw

    @property
    def neat(self) -> NEATParams | None:
        """This experiment's NEAT sizes (population, generations) on the global
        hyperparameters, else None (the global ``neat`` applies)."""
        return _own_neat(self._neat, self._raw["neat"])[0] if self.has_own_neat else None

    @property
    def episodes(self) -> int | None:
        """Its evaluation episodes per fitness evaluation, else None (``neat.episodes``)."""
        return int(self._raw["neat"]["episodes"]) if self.has_own_neat else None

    @property
    def pool(self) -> int | None:
        """Boxman: how many stored genomes of all runs the pooled view tests (thesis: 10)."""
        return self._raw["pool"] if "pool" in self._raw else None


class _Lazy(Mapping):
    """A read-only mapping whose values are computed when read."""

    def __init__(self, thunks: dict):
        self._thunks = thunks

    def __getitem__(self, key):
        return self._thunks[key]()

    def __iter__(self):
        return iter(self._thunks)

    def __len__(self):
        return len(self._thunks)


def _key(name: str, convert=None, doc: str = ""):
    """A typed field of a params view: reads key ``name`` when read."""
    def get(self):
        value = self._raw[name]
        return value if convert is None else convert(value)
    return property(get, doc=doc)


def _list(value) -> list:
    return list(value)


class _View:
    """A typed, read-only view of one section of the params."""

    def __init__(self, raw: Mapping):
        self._raw = raw


class EnvConfig(_View):
    """A Four Rooms env config (spec S1)."""

    layout = _key("layout", str, "9x9 or 13x13")
    reward = _key("reward", lambda v: _plain(v) if isinstance(v, Mapping) else v,
                  "a reward profile name or {desired, undesired, step}")
    slip = _key("slip", float, "probability that a move slips")

    def as_config(self) -> dict:
        """The env's constructor config (neatcomp.envs.make_env); reads every key."""
        return {"env": "fourrooms", "layout": self.layout, "reward": self.reward,
                "slip": self.slip}


class Convergence(_View):
    """How N is measured for each learned env config (spec S3)."""

    seed = _key("seed", int)
    max_episodes = _key("max_episodes", doc="{env: episode budget}")
    eval_every = _key("eval_every", doc="{env: episodes between checkpoints}")


class WVFGrid(_View):
    """The Q-learned WVF sets of one env config: optimality levels x seeds, the levels as
    fractions of N; N counts ``convergence`` where the grid names it (the thesis protocol's
    return plateau, ``policy``), else ``wvf.convergence``."""

    levels = _key("levels", _list)
    seeds = _key("seeds", _list)


class Testing(_View):
    """The testing phase (spec S6)."""

    episodes = _key("episodes", int, "test episodes per run")
    validation_episodes = _key("validation_episodes", int,
                               "episodes that choose a run's operator among its genomes")


class Verdict(_View):
    """How the claims stage judges a row (neatcomp.verdicts)."""

    @property
    def margins(self) -> dict[str, float]:
        """The margin of each metric (``mean_return``, ``success_rate``) within which two
        operators count as equal."""
        m = self._raw["margin"]
        return {k: float(m[k]) for k in VERDICT_METRICS}


VERDICT_METRICS = ("mean_return", "success_rate")


class ProtocolStudy(_View):
    """F14's study of the WVF protocol: N under each (learner, definition) on one env
    config, then the fixed operators at each level, several seeds."""

    env = _key("env", str)
    learners = _key("learners", _list)
    definitions = _key("definitions", _list)
    levels = _key("levels", _list)
    seeds = _key("seeds", _list)
    max_episodes = _key("max_episodes", int)
    eval_every = _key("eval_every", int)


class FitnessCurve(_View):
    """F2's NEAT run on exact WVFs."""

    env = _key("env", str)
    composition = _key("composition", str)
    population = _key("population", int)
    generations = _key("generations", int)
    episodes = _key("episodes", int)
    seed = _key("seed", int)


class Policies(_View):
    """F5: the composition and run whose greedy policies are drawn, in each experiment (one
    per WVF protocol)."""

    experiments = _key("experiments", _list)
    setting = _key("setting")
    run = _key("run", int)
    operands = _key("operands", _list, "the base tasks composed, as goal lists")


class Symbolic(_View):
    """F3's gplearn fit."""

    population = _key("population", int)
    generations = _key("generations", int)
    points = _key("points", int, "grid points per axis")
    seed = _key("seed", int)


class BoxmanConvergence(_View):
    """N of the Boxman DQN in environment steps."""

    max_steps = _key("max_steps", int)
    eval_every = _key("eval_every", int)
    seed = _key("seed", int)
    tolerance = _key("tolerance", float)
    if_not_converged = _key("if_not_converged", str, "error or budget")


class Boxman(_View):
    """The Boxman DQN WVFs (spec S9)."""

    dqn = _key("dqn", lambda d: DQNConfig.from_dict(dict(d)))
    convergence = _key("convergence", BoxmanConvergence)
    levels = _key("levels", _list)
    seeds = _key("seeds", _list)


class TransferSource(_View):
    experiment = _key("experiment", str)
    setting = _key("setting")


class Transfer(_View):
    """AND from Four Rooms to Boxman (spec S10)."""

    def __init__(self, raw: Mapping, neat: Mapping):
        super().__init__(raw)
        self._neat = neat

    source = _key("source", TransferSource)
    level = _key("level")
    runs = _key("runs", _list)

    @property
    def boxman_neat(self) -> tuple[NEATParams, int]:
        """(NEAT params, episodes) of the runs learned in Boxman."""
        return _own_neat(self._neat, self._raw["boxman_neat"])

    @property
    def finetune_neat(self) -> tuple[NEATParams, int]:
        """(NEAT params, episodes) of the fine-tuning runs."""
        return _own_neat(self._neat, self._raw["finetune_neat"])


class Params:
    """The validated params (see :func:`validate_params`), typed.

    Every attribute reads the params it needs when it is asked for, never before: so the
    keys a stage reads are exactly the keys its code uses, which the pipeline's tracking
    test records (``raw`` may be a recording mapping) and compares with what dvc.yaml
    declares for the stage.
    """

    def __init__(self, raw: Mapping):
        self._raw = raw

    profile_name = _key("profile_name", str)
    convergence = _key("convergence", Convergence)
    testing = _key("testing", Testing)
    verdict = _key("verdict", Verdict)
    fitness_curve = _key("fitness_curve", FitnessCurve)
    policies = _key("policies", Policies)
    symbolic = _key("symbolic", Symbolic)
    boxman = _key("boxman", Boxman)
    protocol_study = _key("protocol_study", ProtocolStudy)
    neat_episodes = property(lambda self: int(self._raw["neat"]["episodes"]))
    neat_sampling = property(lambda self: self._raw["neat"]["sampling"])

    @property
    def raw(self) -> dict:
        """Every param as a plain dict (reads them all)."""
        return _plain(self._raw)

    @property
    def envs(self) -> Mapping[str, EnvConfig]:
        envs = self._raw["envs"]
        return _Lazy({name: (lambda n=name: EnvConfig(envs[n])) for name in envs})

    def wvf_grid(self, env: str) -> WVFGrid:
        """The learned WVF sets of env config ``env``."""
        return WVFGrid(self._raw["wvf"][env])

    @property
    def wvf_exact(self) -> list[str]:
        """The env configs with exact value-iteration WVF sets."""
        return list(self._raw["wvf"]["exact"])

    @property
    def wvf_learner(self):
        """The WVF learner scheme: a name of neatcomp.wvf.defaults.LEARNERS or a mapping."""
        learner = self._raw["wvf"]["learner"]
        return learner if isinstance(learner, str) else _plain(learner)

    @property
    def wvf_optimal(self) -> str:
        """Where the thesis says "optimal": ``exact`` or ``learned`` sets (wvf.optimal_wvfs)."""
        return self._raw["wvf"]["optimal_wvfs"]

    @property
    def wvf_optimal_seeds(self) -> list[int]:
        """The seeds of each env config's optimal sets (an env-axis run r uses seed r)."""
        return [int(s) for s in self._raw["wvf"]["optimal_seeds"]]

    @property
    def wvf_value_tolerance(self) -> float:
        """The ``values`` definition's bound on |Q - Q*| (``wvf.value_tolerance``)."""
        return float(self._raw["wvf"]["value_tolerance"])

    @property
    def wvf_convergence(self) -> tuple[str, float]:
        """What N counts (``wvf.convergence``) and, for ``values``, its tolerance."""
        wvf = self._raw["wvf"]
        return wvf["convergence"], float(wvf["value_tolerance"])

    def grid_convergence(self, env: str) -> tuple[str, float]:
        """What N counts for the learned sets of env config ``env``: its grid's own
        ``convergence`` where it names one, else ``wvf.convergence``; and the tolerance."""
        wvf = self._raw["wvf"]
        definition = wvf[env]["convergence"] if "convergence" in wvf[env] else \
            wvf["convergence"]
        return definition, float(wvf["value_tolerance"])

    @property
    def neat(self) -> NEATParams:
        neat = self._raw["neat"]
        return NEATParams.from_dict({k: neat[k] for k in neat if k not in NEAT_RUN_KEYS})

    @property
    def n_jobs(self) -> int:
        """Worker processes for NEAT fitness (``execution.n_jobs``), at most the machine's
        cores. An execution setting: no stage tracks it, results do not depend on it."""
        return capped_jobs(int(self._raw["execution"]["n_jobs"]), "execution.n_jobs")

    @property
    def experiments(self) -> Mapping[str, Experiment]:
        exps, neat = self._raw["experiments"], self._raw["neat"]
        return _Lazy({name: (lambda n=name: Experiment(n, exps[n], neat)) for name in exps})

    @property
    def transfer(self) -> Transfer:
        return Transfer(self._raw["transfer"], self._raw["neat"])

    def env_config(self, key: str) -> dict:
        """The constructor config of env config ``key``."""
        return self.envs[key].as_config()

    def neat_for(self, experiment: str) -> tuple[NEATParams, int]:
        """(NEAT params, evaluation episodes) of an experiment: its own sizes where given."""
        exp = self.experiments[experiment]
        if exp.has_own_neat:
            return exp.neat, exp.episodes
        return self.neat, self.neat_episodes

    def episodes_for(self, experiment: str) -> int:
        """An experiment's evaluation episodes per fitness evaluation (reads only that)."""
        exp = self.experiments[experiment]
        return exp.episodes if exp.has_own_neat else self.neat_episodes

    def sampling_for(self, experiment: str, setting=None) -> str:
        """How an experiment's NEAT runs sample their fitness episodes: the setting on the
        sampling axis, else its own ``neat.sampling`` where given, else ``neat.sampling``."""
        exp = self.experiments[experiment]
        if exp.axis == "sampling":
            return str(setting)
        if exp.has_own_neat and "sampling" in self._raw["experiments"][experiment]["neat"]:
            return self._raw["experiments"][experiment]["neat"]["sampling"]
        return self.neat_sampling

    def sizes_for(self, experiment: str) -> tuple[int, int, int]:
        """(generations, population, episodes) of an experiment's NEAT runs."""
        exp = self.experiments[experiment]
        neat = self._raw["experiments"][experiment]["neat"] if exp.has_own_neat else \
            self._raw["neat"]
        return int(neat["generations"]), int(neat["population"]), int(neat["episodes"])

    def fitness_curve_neat(self) -> tuple[NEATParams, int]:
        """(NEAT params, episodes) of the fitness-curve run: its own sizes on the global
        hyperparameters."""
        return _own_neat(self._raw["neat"], self._raw["fitness_curve"])


def _plain(value):
    """A plain-dict copy of a (possibly recording) mapping, reading every key."""
    if isinstance(value, Mapping):
        return {k: _plain(value[k]) for k in value}
    return value


TOP = {"profile_name", "envs", "convergence", "wvf", "neat", "testing", "verdict",
       "experiments", "fitness_curve", "policies", "symbolic", "boxman", "transfer",
       "execution", "protocol_study"}


WVF_SETTINGS = ("exact", "learner", "convergence", "value_tolerance", "optimal_wvfs",
                "optimal_seeds")
OPTIMAL_WVFS = ("exact", "learned")
"""Where the thesis says "optimal" WVFs: value iteration, or Q-learning to convergence."""
"""The keys of ``wvf`` that are not an env config's learned WVF grid."""


def learned_envs(params: Mapping) -> list[str]:
    """The env configs with Q-learned WVF sets (their grids under ``wvf``)."""
    return [k for k in params["wvf"] if k not in WVF_SETTINGS]


def check_learner(v, key):
    """A learner scheme: a name of LEARNERS, or a mapping of its Q-learning settings."""
    if isinstance(v, str):
        return check_choice(v, key, sorted(LEARNERS))
    if not isinstance(v, Mapping):
        fail(key, v, f"one of {sorted(LEARNERS)} or a mapping of {list(LEARNER_KEYS)}")
    check_keys(dict(v), key, set(LEARNER_KEYS))
    check_float(v["alpha"], f"{key}.alpha", 0.0, 1.0, lo_open=True)
    check_float(v["alpha_decay"], f"{key}.alpha_decay", 0.0)
    check_float(v["epsilon"], f"{key}.epsilon", 0.0, 1.0)
    check_float(v["q_init"], f"{key}.q_init")
    check_bool(v["discover_goals"], f"{key}.discover_goals")
    return v


def validate_params(p: dict) -> Params:
    """Check every key of a params dict and return it typed."""
    check_keys(p, "params", TOP)
    envs = p["envs"]
    check_keys(envs, "envs", set(envs))
    for name, e in envs.items():
        k = f"envs.{name}"
        check_keys(e, k, {"layout", "reward", "slip"})
        check_choice(e["layout"], f"{k}.layout", sorted(LAYOUTS))
        if not isinstance(e["reward"], dict):
            check_choice(e["reward"], f"{k}.reward", sorted(REWARDS))
        check_float(e["slip"], f"{k}.slip", 0.0, 1.0, hi_open=True)

    def env_key(v, key):
        return check_choice(v, key, sorted(envs))

    conv = p["convergence"]
    check_keys(conv, "convergence", {"seed", "max_episodes", "eval_every"})
    check_int(conv["seed"], "convergence.seed", 0)
    for part in ("max_episodes", "eval_every"):
        check_keys(conv[part], f"convergence.{part}", set(), set(envs))
        for k, v in conv[part].items():
            check_int(v, f"convergence.{part}.{k}", 1)

    wvf = p["wvf"]
    check_keys(wvf, "wvf", set(WVF_SETTINGS), set(envs))
    check_list(wvf["exact"], "wvf.exact", env_key, unique=True)
    check_learner(wvf["learner"], "wvf.learner")
    check_choice(wvf["convergence"], "wvf.convergence", CONVERGENCE_DEFINITIONS)
    check_float(wvf["value_tolerance"], "wvf.value_tolerance", 0.0, lo_open=True)
    check_choice(wvf["optimal_wvfs"], "wvf.optimal_wvfs", OPTIMAL_WVFS)
    optimal_seeds = check_list(wvf["optimal_seeds"], "wvf.optimal_seeds",
                               lambda v, kk: check_int(v, kk, 0), unique=True)
    for k in wvf["exact"]:  # the budget of a converged set
        if k not in conv["max_episodes"] or k not in conv["eval_every"]:
            raise ParamsError(f"convergence.max_episodes.{k} / convergence.eval_every.{k}: "
                              f"needed for the optimal WVF sets of {k} (wvf.exact)")
    for k, grid in wvf.items():
        if k in WVF_SETTINGS:
            continue
        check_keys(grid, f"wvf.{k}", {"levels", "seeds"}, {"convergence"})
        if "convergence" in grid:
            check_choice(grid["convergence"], f"wvf.{k}.convergence", CONVERGENCE_DEFINITIONS)
        check_list(grid["levels"], f"wvf.{k}.levels",
                   lambda v, kk: check_float(v, kk, 0.0, 1.0, lo_open=True), unique=True)
        check_list(grid["seeds"], f"wvf.{k}.seeds", lambda v, kk: check_int(v, kk, 0),
                   unique=True)
        if k not in conv["max_episodes"] or k not in conv["eval_every"]:
            raise ParamsError(f"convergence.max_episodes.{k} / convergence.eval_every.{k}: "
                              f"needed for the learned WVF sets of wvf.{k}")

    neat = dict(p["neat"])
    known = {f.name for f in fields(NEATParams)} | set(NEAT_RUN_KEYS)
    # Every key present, so that dvc.yaml can track each one where it is read.
    check_keys(neat, "neat", known)
    check_int(neat["episodes"], "neat.episodes", 1)
    check_choice(neat["sampling"], "neat.sampling", SAMPLING_MODES)
    check_population(neat["population"], "neat.population")
    check_int(neat["generations"], "neat.generations", 1)
    NEATParams.from_dict({k: v for k, v in neat.items() if k not in NEAT_RUN_KEYS})

    execution = p["execution"]
    check_keys(execution, "execution", {"n_jobs"})
    check_int(execution["n_jobs"], "execution.n_jobs", 1)

    testing = p["testing"]
    check_keys(testing, "testing", {"episodes", "validation_episodes"})
    check_int(testing["episodes"], "testing.episodes", 1)
    check_int(testing["validation_episodes"], "testing.validation_episodes", 1)

    verdict = p["verdict"]
    check_keys(verdict, "verdict", {"margin"})
    check_keys(verdict["margin"], "verdict.margin", set(VERDICT_METRICS))
    for k in VERDICT_METRICS:
        check_float(verdict["margin"][k], f"verdict.margin.{k}", 0.0, lo_open=True)

    box = _boxman(p["boxman"])
    exps = {}
    check_keys(p["experiments"], "experiments", set(p["experiments"]))
    for name, e in p["experiments"].items():
        k = f"experiments.{name}"
        check_keys(e, k, {"axis", "env", "compositions", "settings", "runs", "fitness",
                          "approximations"}, {"neat", "pool", "level"})
        axis = check_choice(e["axis"], f"{k}.axis", list(AXES))
        env = check_choice(e["env"], f"{k}.env", sorted(envs) + ["boxman"])
        if ("level" in e) != (axis == "sampling"):
            fail(f"{k}.level", e.get("level"), "a WVF level of the env exactly when axis is "
                 "'sampling'")
        comps = check_list(e["compositions"], f"{k}.compositions",
                           lambda v, kk: check_choice(v, kk, COMPOSITION_TYPES), unique=True)
        if env == "boxman":
            if axis != "optimality":
                fail(f"{k}.axis", axis, "'optimality' for Boxman (DQN WVF levels)")
            levels, seeds = box["levels"], box["seeds"]
        elif axis in ("optimality", "sampling"):
            if env not in wvf:
                raise ParamsError(f"{k}.env: {env!r} has no learned WVF sets (wvf.{env})")
            levels, seeds = wvf[env]["levels"], wvf[env]["seeds"]
            if axis == "sampling":
                check_choice(e["level"], f"{k}.level", levels)
                levels = list(SAMPLING_MODES)
        else:
            levels, seeds = wvf["exact"], optimal_seeds
        settings = check_list(e["settings"], f"{k}.settings",
                              lambda v, kk, opts=levels: check_choice(v, kk, opts), unique=True)
        runs = check_list(e["runs"], f"{k}.runs",
                          lambda v, kk, opts=seeds: check_choice(v, kk, opts), unique=True)
        if len(runs) < 2:
            fail(f"{k}.runs", e["runs"], "at least two runs (statistics need them)")
        check_choice(e["fitness"], f"{k}.fitness", FITNESS_KINDS)
        check_bool(e["approximations"], f"{k}.approximations")
        if "neat" in e:
            _check_sizes(e["neat"], f"{k}.neat", sampling=axis != "sampling")
        if "pool" in e:
            if env != "boxman":
                fail(f"{k}.pool", e["pool"], "only for the Boxman experiment")
            pool = check_int(e["pool"], f"{k}.pool", 1)
            if pool > 11 * len(runs):
                fail(f"{k}.pool", pool, f"at most {11 * len(runs)} (11 stored genomes per run)")
        exps[name] = SimpleNamespace(env=env, compositions=comps, settings=settings, runs=runs)

    fc = p["fitness_curve"]
    check_keys(fc, "fitness_curve", {"env", "composition", "population", "generations",
                                     "episodes", "seed"})
    check_choice(fc["env"], "fitness_curve.env", wvf["exact"])
    check_choice(fc["composition"], "fitness_curve.composition", COMPOSITION_TYPES)
    check_population(fc["population"], "fitness_curve.population")
    check_int(fc["generations"], "fitness_curve.generations", 1)
    check_int(fc["episodes"], "fitness_curve.episodes", 1)
    check_int(fc["seed"], "fitness_curve.seed", 0)

    pol = p["policies"]
    check_keys(pol, "policies", {"experiments", "setting", "run", "operands"})
    policy_exps = check_list(pol["experiments"], "policies.experiments",
                             lambda v, kk: check_choice(v, kk, sorted(exps)), unique=True)
    if not policy_exps:
        fail("policies.experiments", pol["experiments"], "at least one experiment")
    for name in policy_exps:
        ex = exps[name]
        if ex.env == "boxman" or "and" not in ex.compositions:
            fail("policies.experiments", name, "Four Rooms experiments that learn AND")
        check_choice(pol["setting"], "policies.setting", ex.settings)
        check_choice(pol["run"], "policies.run", ex.runs)
    if exps[policy_exps[0]].env not in wvf["exact"]:
        fail("policies.experiments", policy_exps[0], "first an experiment whose env has exact "
             "WVFs (wvf.exact), which F5 draws beside it")

    sym = p["symbolic"]
    check_keys(sym, "symbolic", {"population", "generations", "points", "seed"})
    for k in ("population", "generations", "points"):
        check_int(sym[k], f"symbolic.{k}", 1)
    check_int(sym["seed"], "symbolic.seed", 0)
    _protocol_study(p["protocol_study"], envs)
    if not isinstance(p["profile_name"], str):
        fail("profile_name", p["profile_name"], "a string")
    _transfer(p["transfer"], exps, box)
    return Params(p)


def _protocol_study(ps: dict, envs: dict) -> None:
    """F14's study: a deterministic env config, named learners, N definitions, levels in
    (0, 1] that include 100%, seeds, a budget."""
    k = "protocol_study"
    check_keys(ps, k, {"env", "learners", "definitions", "levels", "seeds", "max_episodes",
                       "eval_every"})
    env = check_choice(ps["env"], f"{k}.env", sorted(envs))
    if envs[env]["slip"] != 0:
        fail(f"{k}.env", env, "an env config without slip (the study's facts are about "
             "deterministic Four Rooms)")
    check_list(ps["learners"], f"{k}.learners",
               lambda v, kk: check_choice(v, kk, sorted(LEARNERS)), unique=True)
    check_list(ps["definitions"], f"{k}.definitions",
               lambda v, kk: check_choice(v, kk, CONVERGENCE_DEFINITIONS), unique=True)
    levels = check_list(ps["levels"], f"{k}.levels",
                        lambda v, kk: check_float(v, kk, 0.0, 1.0, lo_open=True), unique=True)
    if 1.0 not in [float(v) for v in levels]:
        fail(f"{k}.levels", ps["levels"], "levels that include 1.0 (fact b is about 100%)")
    check_list(ps["seeds"], f"{k}.seeds", lambda v, kk: check_int(v, kk, 0), unique=True)
    check_int(ps["max_episodes"], f"{k}.max_episodes", 1)
    check_int(ps["eval_every"], f"{k}.eval_every", 1)


def _check_sizes(d, key: str, sampling: bool = False) -> None:
    """A run's own sizes {population, generations, episodes} (on the global NEAT
    hyperparameters, which are checked with the ``neat`` section), and where ``sampling``
    its own sampling mode if it names one."""
    if not isinstance(d, dict):
        fail(key, d, "a mapping with population, generations, episodes")
    check_keys(d, key, {"population", "generations", "episodes"},
               {"sampling"} if sampling else set())
    if "sampling" in d:
        check_choice(d["sampling"], f"{key}.sampling", SAMPLING_MODES)
    check_population(d["population"], f"{key}.population")
    check_int(d["generations"], f"{key}.generations", 1)
    check_int(d["episodes"], f"{key}.episodes", 1)


def _transfer(t: dict, exps: dict, box: dict) -> None:
    """Transfer of AND from Four Rooms to Boxman (S10): sources, level, runs, run sizes."""
    check_keys(t, "transfer", {"source", "level", "runs", "boxman_neat", "finetune_neat"})
    src = t["source"]
    check_keys(src, "transfer.source", {"experiment", "setting"})
    check_choice(src["experiment"], "transfer.source.experiment", sorted(exps))
    ex = exps[src["experiment"]]
    if ex.env == "boxman" or "and" not in ex.compositions:
        fail("transfer.source.experiment", src["experiment"],
             "a Four Rooms experiment that learns AND")
    check_choice(src["setting"], "transfer.source.setting", ex.settings)
    check_choice(t["level"], "transfer.level", box["levels"])
    runs = check_list(t["runs"], "transfer.runs", lambda v, kk: check_choice(v, kk, ex.runs),
                      unique=True)
    if len(runs) < 2:
        fail("transfer.runs", t["runs"], "at least two runs (statistics need them)")
    _check_sizes(t["boxman_neat"], "transfer.boxman_neat")
    _check_sizes(t["finetune_neat"], "transfer.finetune_neat")


def _boxman(b: dict) -> dict:
    """The Boxman section: DQN hyperparameters, convergence budget, levels and seeds."""
    check_keys(b, "boxman", {"dqn", "convergence", "levels", "seeds"})
    try:
        dqn = DQNConfig.from_dict(b["dqn"]) if isinstance(b["dqn"], dict) else None
    except (TypeError, ValueError) as err:  # DQNConfig names the key as dqn.KEY
        raise ParamsError(f"boxman.{err}") from err
    if dqn is None:
        fail("boxman.dqn", b["dqn"], "a mapping of DQN hyperparameters")
    c = b["convergence"]
    check_keys(c, "boxman.convergence", {"max_steps", "eval_every", "seed", "tolerance",
                                         "if_not_converged"})
    check_int(c["max_steps"], "boxman.convergence.max_steps", 1)
    check_int(c["eval_every"], "boxman.convergence.eval_every", 1)
    if c["eval_every"] > c["max_steps"]:
        fail("boxman.convergence.eval_every", c["eval_every"], "at most max_steps")
    check_int(c["seed"], "boxman.convergence.seed", 0)
    check_float(c["tolerance"], "boxman.convergence.tolerance", 0.0, 1.0)
    check_choice(c["if_not_converged"], "boxman.convergence.if_not_converged",
                 ["error", "budget"])
    levels = check_list(b["levels"], "boxman.levels",
                        lambda v, kk: check_float(v, kk, 0.0, 1.0, lo_open=True), unique=True)
    seeds = check_list(b["seeds"], "boxman.seeds", lambda v, kk: check_int(v, kk, 0),
                       unique=True)
    return {"dqn": dqn, "convergence": dict(c), "levels": levels, "seeds": seeds}

"""The typed hyperparameters of the engines (NEAT, the DQN) and the choices of a NEAT
run: low-level types that both the params model (neatcomp.config) and the engines import,
so that the params know no engine.
"""

from __future__ import annotations

import math
import os
from dataclasses import asdict, dataclass, fields
from pathlib import Path

SUPPORTED_AGGREGATIONS = ("sum", "product", "max", "min", "maxabs", "median", "mean")
"""neat-python aggregations that compiled genomes evaluate (neatcomp.operators.genome)."""
SAMPLING_MODES = ("independent", "shared", "exact")
"""How a NEAT generation draws its evaluation episodes (spec S5)."""
FITNESS_KINDS = ("return", "success")
"""Total return over the episodes, or the number that end in a desired goal (spec S5)."""


# --- the one validation style of every param ------------------------------------------------
class ParamsError(ValueError):
    """A parameter is missing, unknown, of the wrong type or out of range."""


def fail(key: str, value, allowed: str):
    why = ""
    if isinstance(value, str):
        try:
            float(value)
            why = (" (YAML read it as text: a number in exponent form needs a dot and a "
                   "signed exponent, e.g. 1.0e+9, or no exponent: 1000000000)")
        except ValueError:
            pass
    raise ParamsError(f"{key}: got {value!r}{why}; allowed: {allowed}")


def _range_text(lo, hi, lo_open: bool, hi_open: bool) -> str:
    """'a number in [0, 1)', 'a number > 0', 'a number <= 5': half-open ranges without the
    missing bound."""
    if lo is not None and hi is not None:
        return f"a number in {'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"
    if lo is not None:
        return f"a number {'>' if lo_open else '>='} {lo:g}"
    return f"a number {'<' if hi_open else '<='} {hi:g}"


def check_keys(d, key: str, required: set, optional: set = frozenset()):
    if not isinstance(d, dict):
        fail(key, d, "a mapping")
    unknown = sorted(set(d) - set(required) - set(optional))
    if unknown:
        raise ParamsError(f"{key}: unknown keys {unknown}; allowed: "
                          f"{sorted(set(required) | set(optional))}")
    missing = sorted(set(required) - set(d))
    if missing:
        raise ParamsError(f"{key}: missing keys {missing}")


def check_int(v, key, lo=None):
    if isinstance(v, bool) or not isinstance(v, int) or (lo is not None and v < lo):
        fail(key, v, "an integer" + (f" >= {lo}" if lo is not None else ""))
    return v


def check_float(v, key, lo=None, hi=None, lo_open=False, hi_open=False):
    """A finite number in the given range."""
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        fail(key, v, "a finite number")
    v = float(v)
    bad = ((lo is not None and (v <= lo if lo_open else v < lo))
           or (hi is not None and (v >= hi if hi_open else v > hi)))
    if bad:
        fail(key, v, _range_text(lo, hi, lo_open, hi_open))
    return v


GENOME_BYTES = 20 * 1024
"""Memory per NEAT genome, as estimated for refusing sizes up front: a fresh genome of ours
takes about 2.5 KiB (5 KiB at its peak), grown genomes several times that, and a generation
and its offspring are alive together."""


def available_memory() -> int:
    """Bytes of memory available to new work (MemAvailable; free pages elsewhere)."""
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) * 1024
    except OSError:
        pass
    return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")


def check_population(v, key):
    """A NEAT population size >= 2 whose estimated memory fits the memory available now."""
    check_int(v, key, 2)
    limit = available_memory() // GENOME_BYTES
    if v > limit:
        fail(key, v, f"at most {limit} on this machine (an estimated {GENOME_BYTES // 1024} "
                     f"KiB per genome against {available_memory() / 2**30:.1f} GiB available)")
    return v


def _from_dict(cls, d: dict, section: str, tuples: tuple[str, ...]):
    """A frozen dataclass of hyperparameters from a params mapping (lists become tuples)."""
    known = {f.name for f in fields(cls)}
    unknown = sorted(set(d) - known)
    if unknown:
        raise ParamsError(f"{section}: unknown keys {unknown}; allowed: {sorted(known)}")
    return cls(**{k: tuple(v) if k in tuples else v for k, v in d.items()})


def capped_jobs(n_jobs: int, key: str) -> int:
    """Worker processes: at most the machine's cores (more would only compete for them);
    says so on stderr when it caps."""
    import sys

    cores = os.cpu_count() or 1
    if n_jobs > cores:
        print(f"note: {key} {n_jobs} capped at this machine's {cores} cores", file=sys.stderr)
        return cores
    return n_jobs


def check_bool(v, key):
    if not isinstance(v, bool):
        fail(key, v, "true or false")
    return v


def check_choice(v, key, options):
    if v not in options:
        fail(key, v, f"one of {list(options)}")
    return v


def check_list(v, key, item, nonempty=True, unique=False):
    if not isinstance(v, (list, tuple)) or (nonempty and not v):
        fail(key, v, "a non-empty list")
    out = [item(x, f"{key}[{i}]") for i, x in enumerate(v)]
    if unique and len(set(out)) != len(out):
        fail(key, list(v), "a list without repeated values")
    return out


S4_ACTIVATIONS = ("sigmoid", "relu", "tanh", "sin", "softplus", "identity", "abs")


@dataclass(frozen=True)
class NEATParams:
    """NEAT hyperparameters; each maps to one neat-python config item (thesis §3.3)."""

    population: int = 150
    """pop_size: genomes per generation."""
    generations: int = 100
    """Generations to run."""
    activations: tuple[str, ...] = S4_ACTIVATIONS
    """activation_options (spec S4)."""
    activation_default: str = "random"
    activation_mutate_rate: float = 0.1
    aggregations: tuple[str, ...] = ("sum",)
    aggregation_mutate_rate: float = 0.0
    initial_connection: str = "full_direct"
    num_hidden: int = 1
    conn_add_prob: float = 0.3
    conn_delete_prob: float = 0.2
    node_add_prob: float = 0.2
    node_delete_prob: float = 0.1
    bias_init_stdev: float = 1.0
    bias_mutate_rate: float = 0.7
    bias_mutate_power: float = 0.5
    bias_replace_rate: float = 0.1
    response_mutate_rate: float = 0.1
    response_mutate_power: float = 0.1
    weight_init_stdev: float = 1.0
    weight_mutate_rate: float = 0.8
    weight_mutate_power: float = 0.5
    weight_replace_rate: float = 0.1
    value_limit: float = 30.0
    """min/max of biases, responses and weights."""
    enabled_mutate_rate: float = 0.01
    compatibility_threshold: float = 3.0
    compatibility_disjoint_coefficient: float = 1.0
    compatibility_weight_coefficient: float = 0.5
    max_stagnation: int = 20
    species_elitism: int = 2
    elitism: int = 2
    survival_threshold: float = 0.2
    min_species_size: int = 2
    prune_dead_nodes: bool = False
    """Drop hidden nodes without an enabled path to the output from every offspring
    (neatcomp.neat_classes; not a neat-python option)."""

    def __post_init__(self):
        validate_neat_params(self)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["activations"] = list(self.activations)
        d["aggregations"] = list(self.aggregations)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> NEATParams:
        """Build from params; unknown keys and bad values raise ParamsError naming the key."""
        return _from_dict(cls, d, "neat", ("activations", "aggregations"))


RATES = ("activation_mutate_rate", "aggregation_mutate_rate", "conn_add_prob",
         "conn_delete_prob", "node_add_prob", "node_delete_prob", "bias_mutate_rate",
         "bias_replace_rate", "response_mutate_rate", "weight_mutate_rate",
         "weight_replace_rate", "enabled_mutate_rate", "survival_threshold")
SCALES = ("bias_init_stdev", "bias_mutate_power", "response_mutate_power", "weight_init_stdev",
          "weight_mutate_power", "compatibility_disjoint_coefficient",
          "compatibility_weight_coefficient")
INITIAL_CONNECTIONS = ("unconnected", "full_direct", "full_nodirect", "full",
                       "fs_neat_nohidden", "fs_neat_hidden")


def validate_neat_params(p: NEATParams) -> None:
    """Raise ParamsError naming the offending key (``neat.KEY``) and what it allows."""
    def key(name):
        return f"neat.{name}"

    check_population(p.population, key("population"))
    check_int(p.generations, key("generations"), 1)
    check_list(p.activations, key("activations"),
               lambda v, k: check_choice(v, k, S4_ACTIVATIONS), unique=True)
    check_choice(p.activation_default, key("activation_default"),
                 ("random",) + tuple(p.activations))
    check_list(p.aggregations, key("aggregations"),
               lambda v, k: check_choice(v, k, SUPPORTED_AGGREGATIONS), unique=True)
    check_choice(p.initial_connection, key("initial_connection"), INITIAL_CONNECTIONS)
    for name in RATES:
        check_float(getattr(p, name), key(name), 0.0, 1.0)
    for name in SCALES:
        check_float(getattr(p, name), key(name), 0.0)
    check_float(p.value_limit, key("value_limit"), 0.0, lo_open=True)
    check_float(p.compatibility_threshold, key("compatibility_threshold"), 0.0, lo_open=True)
    for name in ("num_hidden", "max_stagnation", "species_elitism", "elitism"):
        check_int(getattr(p, name), key(name), 0)
    check_int(p.min_species_size, key("min_species_size"), 1)
    check_bool(p.prune_dead_nodes, key("prune_dead_nodes"))


@dataclass(frozen=True)
class DQNConfig:
    """Hyperparameters of the goal-conditioned DQN (thesis Algorithm 1); steps are
    environment steps unless named otherwise."""

    lr: float = 3e-4
    """Adam learning rate."""
    batch_size: int = 1024
    """Transitions per gradient step."""
    n_envs: int = 8
    """Environments stepped in lockstep."""
    updates_per_step: float = 0.5
    """Gradient steps per environment step."""
    buffer_size: int = 50_000
    """Replay capacity (transitions)."""
    learning_starts: int = 256
    """Steps of experience before the first gradient step."""
    target_update: int = 200
    """Gradient steps between target-network copies."""
    epsilon_start: float = 1.0
    epsilon_end: float = 0.1
    epsilon_decay_steps: int = 3000
    """Linear decay of epsilon from start to end over this many steps."""
    channels: tuple[int, int] = (16, 32)
    """Conv channels: kernel 10 stride 8 (one output per cell), then kernel 3 stride 2."""
    hidden: int = 128
    """Width of the fully connected layer."""
    huber: bool = True
    """Smooth-L1 loss (else squared error)."""
    double: bool = True
    """Double DQN: the online network picks the bootstrap action, the target network
    values it (curbs the max's over-estimation, which gamma = 1 never discounts away)."""
    clip_bootstrap: bool = True
    """Clip bootstrapped values at the largest terminal reward: with gamma = 1 and step
    costs no return can exceed it, so larger estimates are known to be wrong."""
    multitask: bool = False
    """One network with a head per task on shared experience (else one network per task)."""
    rbar_min: float | None = None
    """Extended-reward penalty; None = the model's default (spec S3)."""

    def to_dict(self) -> dict:
        d = asdict(self)
        d["channels"] = list(self.channels)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> DQNConfig:
        """Build from params; unknown keys and bad values raise ParamsError naming the key."""
        cfg = _from_dict(cls, d, "dqn", ("channels",))
        cfg.validate()
        return cfg

    def validate(self) -> None:
        """Raise ParamsError naming the offending key (``dqn.KEY``) and what it allows."""
        def key(name):
            return f"dqn.{name}"

        check_float(self.lr, key("lr"), 0.0, lo_open=True)
        check_float(self.updates_per_step, key("updates_per_step"), 0.0, lo_open=True)
        check_float(self.epsilon_start, key("epsilon_start"), 0.0, 1.0)
        check_float(self.epsilon_end, key("epsilon_end"), 0.0, self.epsilon_start)
        for name in ("huber", "double", "clip_bootstrap", "multitask"):
            check_bool(getattr(self, name), key(name))
        if self.rbar_min is not None:
            check_float(self.rbar_min, key("rbar_min"))
        for name in ("batch_size", "n_envs", "buffer_size", "target_update", "hidden",
                     "epsilon_decay_steps"):
            check_int(getattr(self, name), key(name), 1)
        check_int(self.learning_starts, key("learning_starts"), 0)
        if len(self.channels) != 2:
            fail(key("channels"), list(self.channels), "two integers >= 1")
        check_list(list(self.channels), key("channels"), lambda v, k: check_int(v, k, 1))

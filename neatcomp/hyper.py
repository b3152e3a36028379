"""The typed hyperparameters of the engines (NEAT, the DQN) and the choices of a NEAT
run: low-level types that both the params model (neatcomp.config) and the engines import,
so that the params know no engine.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields

SUPPORTED_AGGREGATIONS = ("sum", "product", "max", "min", "maxabs", "median", "mean")
"""neat-python aggregations that compiled genomes evaluate (neatcomp.operators.genome)."""
SAMPLING_MODES = ("independent", "shared", "exact")
"""How a NEAT generation draws its evaluation episodes (spec S5)."""
FITNESS_KINDS = ("return", "success")
"""Total return over the episodes, or the number that end in a desired goal (spec S5)."""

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

    def __post_init__(self):
        validate_neat_params(self)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["activations"] = list(self.activations)
        d["aggregations"] = list(self.aggregations)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> NEATParams:
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(d) - known)
        if unknown:
            raise ValueError(f"neat: unknown keys {unknown}; allowed: {sorted(known)}")
        d = dict(d)
        for k in ("activations", "aggregations"):
            if k in d:
                d[k] = tuple(d[k])
        return cls(**d)


def validate_neat_params(p: NEATParams) -> None:
    """Raise ValueError naming the offending key and what it allows."""
    def need(cond, key, allowed):
        if not cond:
            raise ValueError(f"neat.{key}: got {getattr(p, key)!r}; allowed: {allowed}")

    need(isinstance(p.population, int) and p.population >= 2, "population", "an integer >= 2")
    need(isinstance(p.generations, int) and p.generations >= 1, "generations", "an integer >= 1")
    need(len(p.activations) >= 1 and set(p.activations) <= set(S4_ACTIVATIONS), "activations",
         f"a non-empty subset of {list(S4_ACTIVATIONS)}")
    need(p.activation_default in p.activations or p.activation_default == "random",
         "activation_default", "one of the activations or 'random'")
    need(len(p.aggregations) >= 1 and set(p.aggregations) <= set(SUPPORTED_AGGREGATIONS),
         "aggregations", f"a non-empty subset of {list(SUPPORTED_AGGREGATIONS)}")
    need(p.initial_connection in ("unconnected", "full_direct", "full_nodirect", "full",
                                  "fs_neat_nohidden", "fs_neat_hidden"),
         "initial_connection", "unconnected, full_direct, full_nodirect, fs_neat_nohidden, "
         "fs_neat_hidden")
    for key in ("activation_mutate_rate", "aggregation_mutate_rate", "conn_add_prob",
                "conn_delete_prob", "node_add_prob", "node_delete_prob", "bias_mutate_rate",
                "bias_replace_rate", "response_mutate_rate", "weight_mutate_rate",
                "weight_replace_rate", "enabled_mutate_rate", "survival_threshold"):
        v = getattr(p, key)
        need(isinstance(v, (int, float)) and 0.0 <= v <= 1.0, key, "a number in [0, 1]")
    for key in ("bias_init_stdev", "bias_mutate_power", "response_mutate_power",
                "weight_init_stdev", "weight_mutate_power", "compatibility_disjoint_coefficient",
                "compatibility_weight_coefficient"):
        v = getattr(p, key)
        need(isinstance(v, (int, float)) and v >= 0.0, key, "a number >= 0")
    need(p.value_limit > 0, "value_limit", "a number > 0")
    need(p.compatibility_threshold > 0, "compatibility_threshold", "a number > 0")
    for key in ("num_hidden", "max_stagnation", "species_elitism", "elitism"):
        v = getattr(p, key)
        need(isinstance(v, int) and v >= 0, key, "an integer >= 0")
    need(isinstance(p.min_species_size, int) and p.min_species_size >= 1, "min_species_size",
         "an integer >= 1")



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
        """Build from params; unknown keys and bad values raise ValueError naming the key."""
        names = {f.name for f in fields(cls)}
        unknown = sorted(set(d) - names)
        if unknown:
            raise ValueError(f"dqn: unknown keys {unknown}; allowed: {sorted(names)}")
        kw = dict(d)
        if "channels" in kw:
            kw["channels"] = tuple(kw["channels"])
        cfg = cls(**kw)
        cfg.validate()
        return cfg

    def validate(self) -> None:
        def need(ok, key, allowed):
            if not ok:
                raise ValueError(f"dqn.{key}: {getattr(self, key)!r} not allowed; {allowed}")
        for key in ("lr", "updates_per_step", "epsilon_start", "epsilon_end"):
            v = getattr(self, key)
            need(isinstance(v, (int, float)) and not isinstance(v, bool), key, "must be a number")
        for key in ("huber", "double", "clip_bootstrap", "multitask"):
            need(isinstance(getattr(self, key), bool), key, "must be true or false")
        need(self.rbar_min is None or (isinstance(self.rbar_min, (int, float))
                                       and not isinstance(self.rbar_min, bool)), "rbar_min",
             "must be a number or null")
        need(self.lr > 0, "lr", "must be > 0")
        for key in ("batch_size", "n_envs", "buffer_size", "target_update", "hidden",
                    "epsilon_decay_steps"):
            need(isinstance(getattr(self, key), int) and getattr(self, key) >= 1, key,
                 "must be an integer >= 1")
        need(isinstance(self.learning_starts, int) and self.learning_starts >= 0,
             "learning_starts", "must be an integer >= 0")
        need(self.updates_per_step > 0, "updates_per_step", "must be > 0")
        need(0 <= self.epsilon_end <= self.epsilon_start <= 1, "epsilon_end",
             "need 0 <= epsilon_end <= epsilon_start <= 1")
        need(len(self.channels) == 2 and all(isinstance(c, int) and c >= 1
                                             for c in self.channels), "channels",
             "must be two integers >= 1")

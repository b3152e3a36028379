# Every param at its default value (the `default` profile: every figure with real statistics in
# about an hour on 2 cores). Profiles in profile/ state only what they change; params.yaml is
# the composed default, written by DVC (dvc exp run) or `python -m stages.compose`.
profile_name: default
envs:
  fr9: {layout: 9x9, reward: standard, slip: 0.0}
  fr13: {layout: 13x13, reward: standard, slip: 0.0}
  fr9_slip05: {layout: 9x9, reward: standard, slip: 0.05}
  fr9_slip10: {layout: 9x9, reward: standard, slip: 0.1}
  fr9_slip15: {layout: 9x9, reward: standard, slip: 0.15}
  fr9_slip20: {layout: 9x9, reward: standard, slip: 0.2}
  fr9_slip25: {layout: 9x9, reward: standard, slip: 0.25}
  fr9_nonviable: {layout: 9x9, reward: nonviable, slip: 0.0}
  # the thesis protocol's 9x9 (issue 38): Four Rooms as fr9, its WVF levels counted from
  # the base tasks' return plateau (wvf.fr9_plateau.convergence: policy)
  fr9_plateau: {layout: 9x9, reward: standard, slip: 0.0}
convergence:
  seed: 0
  # per env config: its learned grid's N (fr9, fr13) and its converged optimal sets
  # (wvf.optimal_wvfs: learned; every config of wvf.exact). Measured N with the default
  # protocol (reference learner; composition, under slip policy): fr9 1500, fr13 2500,
  # slip 5-25% 1200, 1700, 1800, 1700, 3100, non-viable 500; a budget of at least 3 N
  # checks that it lasts (today's learner needs fr13 40000, slip 40000).
  max_episodes: {fr9: 10000, fr13: 10000, fr9_slip05: 10000, fr9_slip10: 10000,
                 fr9_slip15: 10000, fr9_slip20: 10000, fr9_slip25: 10000, fr9_nonviable: 10000,
                 fr9_plateau: 10000}
  eval_every: {fr9: 50, fr13: 500, fr9_slip05: 100, fr9_slip10: 100, fr9_slip15: 100,
               fr9_slip20: 100, fr9_slip25: 100, fr9_nonviable: 50,
               fr9_plateau: 50}
wvf:
  # How WVFs are learned and what N counts (neatcomp.wvf.defaults, docs/choices.md):
  # learner: today | reference | {alpha, alpha_decay, epsilon, q_init, discover_goals};
  # convergence: policy | composition | values (values: |Q - Q*| < value_tolerance).
  # The default is the protocol study's choice (F14, docs/choices.md): the pair whose 100%
  # sets compose (fact b), with the most of the other facts.
  learner: reference
  convergence: composition
  value_tolerance: 0.01
  fr9:
    levels: [0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0]
    seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  fr13:
    levels: [0.5]
    seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  # The thesis protocol (its §4.2 and Fig 4.2; issue 38): N is the return plateau of the base
  # tasks (`policy`: 400 on 9x9 with the reference learner, against composition's 1,500);
  # its "converged" anchor is fr9's 100% set (composition N), which every figure of this
  # protocol draws from the experiments above beside its own 100%.
  fr9_plateau:
    levels: [0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0]
    seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
    convergence: policy
  exact: [fr9, fr9_slip05, fr9_slip10, fr9_slip15, fr9_slip20, fr9_slip25, fr9_nonviable]
  # Where the thesis says "optimal" (F2, F3, F9, F10): exact (value iteration) or learned
  # (the learner above, trained to 100% of N under wvf.convergence; under slip N counts
  # `policy` convergence, see docs/choices.md), one set per seed; an env-axis run r uses seed r.
  optimal_wvfs: learned
  optimal_seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
protocol_study:
  # F14 (issue 16): N of `env` under each learner x definition (the convergence stage's way,
  # with this budget), then the fixed AND, OR and NOT on the sets at each level of that N,
  # per seed. No NEAT; one Q-learning run per seed gives every level's set.
  env: fr9
  learners: [today, reference]
  definitions: [policy, composition, values]
  levels: [0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0]
  seeds: [0, 1, 2, 3, 4]
  max_episodes: 40000
  eval_every: 50
neat:
  population: 60
  generations: 60
  episodes: 25
  sampling: independent
  # neat-python's hyperparameters (thesis §3.3); each maps to one item of the INI config
  # written with every run (neatcomp.evolve.neat_config_text).
  activations: [sigmoid, relu, tanh, sin, softplus, identity, abs]
  activation_default: random
  activation_mutate_rate: 0.1
  aggregations: [sum]
  aggregation_mutate_rate: 0.0
  initial_connection: full_direct
  num_hidden: 1
  conn_add_prob: 0.3
  conn_delete_prob: 0.2
  node_add_prob: 0.2
  node_delete_prob: 0.1
  bias_init_stdev: 1.0
  bias_mutate_rate: 0.7
  bias_mutate_power: 0.5
  bias_replace_rate: 0.1
  response_mutate_rate: 0.1
  response_mutate_power: 0.1
  weight_init_stdev: 1.0
  weight_mutate_rate: 0.8
  weight_mutate_power: 0.5
  weight_replace_rate: 0.1
  value_limit: 30.0
  enabled_mutate_rate: 0.01
  compatibility_threshold: 3.0
  compatibility_disjoint_coefficient: 1.0
  compatibility_weight_coefficient: 0.5
  max_stagnation: 20
  species_elitism: 2
  elitism: 2
  survival_threshold: 0.2
  min_species_size: 2
  # Not in the thesis: drop hidden nodes without an enabled path to the output from every
  # offspring (neatcomp.neat_classes). Networks compute the same; genomes stay lean, so a
  # 3000-generation run does not slow down (docs/choices.md, docs/pruning_study.json).
  prune_dead_nodes: true
testing:
  episodes: 10000
  validation_episodes: 1000
# How a claim row is judged (neatcomp.verdicts, docs/choices.md "Four outcomes"): the margin
# of each metric within which two operators count as equal, fixed before the verdicts were
# read and the same at every scale. 0.05 return is a twentieth of a Four Rooms step.
verdict:
  margin: {mean_return: 0.05, success_rate: 0.01}
experiments:
  and_optimality:
    axis: optimality
    env: fr9
    compositions: [and]
    settings: [0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0]
    runs: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
    fitness: return
    approximations: true
  not_optimality:
    axis: optimality
    env: fr9
    compositions: [not]
    settings: [0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0]
    runs: [0, 1, 2, 3, 4]
    fitness: return
    approximations: false
  or_optimality:
    axis: optimality
    env: fr9
    compositions: [or]
    settings: [0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0]
    runs: [0, 1, 2, 3, 4]
    fitness: return
    approximations: true
  large:
    axis: optimality
    env: fr13
    compositions: [and, or, not]
    settings: [0.5]
    runs: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
    fitness: return
    approximations: true
  slip:
    axis: env
    env: fr9
    compositions: [and]
    settings: [fr9_slip05, fr9_slip10, fr9_slip15, fr9_slip20, fr9_slip25]
    runs: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
    fitness: return
    approximations: true
  nonviable:
    axis: env
    env: fr9
    compositions: [and, or, not]
    settings: [fr9_nonviable]
    runs: [0, 1, 2, 3, 4]
    fitness: success
    approximations: true
  # F4's noise-free ceiling (ours, issue 16): learned AND with exact sampling (every
  # composition and start, no sampled episodes) at a budget that fits this profile. With
  # this protocol min is optimal here and the best genome equals it by generation 1
  # (measured at 1000 x 150: 331 s a run at 90%), so 300 generations answer the question.
  and_ceiling:
    axis: optimality
    env: fr9
    compositions: [and]
    settings: [0.45, 0.6, 0.9]
    runs: [0, 1, 2, 3, 4]
    fitness: return
    approximations: false
    neat: {population: 150, generations: 300, episodes: 25, sampling: exact}
  # F15's NEAT budget curve (ours): learned AND minus min at one WVF level, one experiment
  # per budget, each with every sampling mode as its settings.
  budget_small:
    axis: sampling
    env: fr9
    level: 0.6
    compositions: [and]
    settings: [independent, shared, exact]
    runs: [0, 1, 2]
    fitness: return
    approximations: false
    neat: {population: 60, generations: 60, episodes: 25}
  budget_medium:
    axis: sampling
    env: fr9
    level: 0.6
    compositions: [and]
    settings: [independent, shared, exact]
    runs: [0, 1, 2]
    fitness: return
    approximations: false
    neat: {population: 150, generations: 300, episodes: 25}
  budget_large:
    axis: sampling
    env: fr9
    level: 0.6
    compositions: [and]
    settings: [independent, shared, exact]
    runs: [0, 1, 2]
    fitness: return
    approximations: false
    neat: {population: 150, generations: 1000, episodes: 25}
  # The same experiments under the thesis protocol (issue 38): levels of the return-plateau N
  and_plateau:
    axis: optimality
    env: fr9_plateau
    compositions: [and]
    settings: [0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0]
    runs: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
    fitness: return
    approximations: true
  not_plateau:
    axis: optimality
    env: fr9_plateau
    compositions: [not]
    settings: [0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0]
    runs: [0, 1, 2, 3, 4]
    fitness: return
    approximations: false
  or_plateau:
    axis: optimality
    env: fr9_plateau
    compositions: [or]
    settings: [0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0]
    runs: [0, 1, 2, 3, 4]
    fitness: return
    approximations: true
  and_ceiling_plateau:
    axis: optimality
    env: fr9_plateau
    compositions: [and]
    settings: [0.45, 0.6, 0.9]
    runs: [0, 1, 2, 3, 4]
    fitness: return
    approximations: false
    neat: {population: 150, generations: 300, episodes: 25, sampling: exact}
  budget_small_plateau:
    axis: sampling
    env: fr9_plateau
    level: 0.6
    compositions: [and]
    settings: [independent, shared, exact]
    runs: [0, 1, 2]
    fitness: return
    approximations: false
    neat: {population: 60, generations: 60, episodes: 25}
  budget_medium_plateau:
    axis: sampling
    env: fr9_plateau
    level: 0.6
    compositions: [and]
    settings: [independent, shared, exact]
    runs: [0, 1, 2]
    fitness: return
    approximations: false
    neat: {population: 150, generations: 300, episodes: 25}
  budget_large_plateau:
    axis: sampling
    env: fr9_plateau
    level: 0.6
    compositions: [and]
    settings: [independent, shared, exact]
    runs: [0, 1, 2]
    fitness: return
    approximations: false
    neat: {population: 150, generations: 1000, episodes: 25}
  boxman:
    axis: optimality
    env: boxman
    compositions: [and, or, not]
    settings: [0.5]
    runs: [0, 1, 2]
    fitness: return
    approximations: false
    neat: {population: 80, generations: 300, episodes: 15}
    pool: 10
fitness_curve:
  env: fr9
  composition: and
  population: 150
  generations: 300
  episodes: 15
  seed: 0
policies:
  # F5 draws each experiment's run (one per WVF protocol; the thesis' 12 and 3 stuck
  # states at about 60% are its Fig 4.6)
  experiments: [and_optimality, and_plateau]
  setting: 0.6
  run: 0
  operands: [[0, 1], [1, 3]]
symbolic:
  population: 1000
  generations: 20
  points: 30
  seed: 0
boxman:
  dqn: {lr: 0.0003, batch_size: 1024, n_envs: 8, updates_per_step: 0.5, buffer_size: 50000,
        learning_starts: 256, target_update: 200, epsilon_start: 1.0, epsilon_end: 0.1,
        epsilon_decay_steps: 3000, channels: [16, 32], hidden: 128, huber: true, double: true,
        clip_bootstrap: true, multitask: true}
  convergence: {max_steps: 40000, eval_every: 1000, seed: 0, tolerance: 0.02, if_not_converged: error}
  levels: [0.5, 1.0]
  seeds: [0, 1, 2]
# S10: AND in Boxman from Four Rooms (zero-shot, fine-tuned), learned in Boxman, and min.
# Run r: Four Rooms run r of the source, Boxman WVF seed boxman.seeds[r % 3], NEAT seed r.
transfer:
  source: {experiment: and_optimality, setting: 0.6}
  level: 0.5
  runs: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  boxman_neat: {population: 80, generations: 300, episodes: 15}
  finetune_neat: {population: 40, generations: 150, episodes: 15}
# How stages run, not what they compute: no stage tracks this section, so changing it
# reruns nothing. Results are bit-identical for any value.
execution:
  # Worker processes for the NEAT fitness of each generation; measured 1.6x (9x9 AND) to
  # 1.7x (13x13) faster per NEAT stage with 2 than with 1. Capped at the machine's cores.
  n_jobs: 2

profile_name: paper
envs:
  fr9: {layout: 9x9, reward: standard, slip: 0.0}
  fr13: {layout: 13x13, reward: standard, slip: 0.0}
  fr9_slip05: {layout: 9x9, reward: standard, slip: 0.05}
  fr9_slip10: {layout: 9x9, reward: standard, slip: 0.1}
  fr9_slip15: {layout: 9x9, reward: standard, slip: 0.15}
  fr9_slip20: {layout: 9x9, reward: standard, slip: 0.2}
  fr9_slip25: {layout: 9x9, reward: standard, slip: 0.25}
  fr9_nonviable: {layout: 9x9, reward: nonviable, slip: 0.0}
  fr9_plateau: {layout: 9x9, reward: standard, slip: 0.0}
convergence:
  seed: 0
  max_episodes: {fr9: 10000, fr13: 10000, fr9_slip05: 10000, fr9_slip10: 10000, fr9_slip15: 10000, fr9_slip20: 10000,
    fr9_slip25: 10000, fr9_nonviable: 10000, fr9_plateau: 10000}
  eval_every: {fr9: 50, fr13: 500, fr9_slip05: 100, fr9_slip10: 100, fr9_slip15: 100, fr9_slip20: 100,
    fr9_slip25: 100, fr9_nonviable: 50, fr9_plateau: 50}
wvf:
  learner: reference
  convergence: composition
  value_tolerance: 0.01
  fr9:
    levels: [0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0]
    seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  fr13:
    levels: [0.5]
    seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  fr9_plateau:
    levels: [0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0]
    seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
    convergence: policy
  exact: [fr9, fr9_slip05, fr9_slip10, fr9_slip15, fr9_slip20, fr9_slip25, fr9_nonviable]
  optimal_wvfs: learned
  optimal_seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
protocol_study:
  env: fr9
  learners: [today, reference]
  definitions: [policy, composition, values]
  levels: [0.15, 0.3, 0.45, 0.6, 0.75, 0.9, 1.0]
  seeds: [0, 1, 2, 3, 4]
  max_episodes: 40000
  eval_every: 50
neat:
  population: 300
  generations: 3000
  episodes: 25
  sampling: independent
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
  prune_dead_nodes: true
testing: {episodes: 10000, validation_episodes: 1000}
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
  and_ceiling:
    axis: optimality
    env: fr9
    compositions: [and]
    settings: [0.45, 0.6, 0.9]
    runs: [0, 1, 2, 3, 4]
    fitness: return
    approximations: false
    neat: {population: 150, generations: 300, episodes: 25, sampling: exact}
  budget_small:
    axis: sampling
    env: fr9
    level: 0.6
    compositions: [and]
    settings: [independent, shared, exact]
    runs: [0, 1, 2]
    fitness: return
    approximations: false
    neat: {population: 150, generations: 300, episodes: 25}
  budget_medium:
    axis: sampling
    env: fr9
    level: 0.6
    compositions: [and]
    settings: [independent, shared, exact]
    runs: [0, 1, 2]
    fitness: return
    approximations: false
    neat: {population: 150, generations: 1000, episodes: 25}
  budget_large:
    axis: sampling
    env: fr9
    level: 0.6
    compositions: [and]
    settings: [independent, shared, exact]
    runs: [0, 1, 2]
    fitness: return
    approximations: false
    neat: {population: 300, generations: 3000, episodes: 25}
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
    neat: {population: 150, generations: 300, episodes: 25}
  budget_medium_plateau:
    axis: sampling
    env: fr9_plateau
    level: 0.6
    compositions: [and]
    settings: [independent, shared, exact]
    runs: [0, 1, 2]
    fitness: return
    approximations: false
    neat: {population: 150, generations: 1000, episodes: 25}
  budget_large_plateau:
    axis: sampling
    env: fr9_plateau
    level: 0.6
    compositions: [and]
    settings: [independent, shared, exact]
    runs: [0, 1, 2]
    fitness: return
    approximations: false
    neat: {population: 300, generations: 3000, episodes: 25}
  boxman:
    axis: optimality
    env: boxman
    compositions: [and, or, not]
    settings: [0.5]
    runs: [0, 1, 2]
    fitness: return
    approximations: false
    neat: {population: 80, generations: 800, episodes: 15}
    pool: 10
fitness_curve: {env: fr9, composition: and, population: 150, generations: 1500, episodes: 15, seed: 0}
policies:
  experiments: [and_optimality, and_plateau]
  setting: 0.6
  run: 0
  operands:
  - [0, 1]
  - [1, 3]
symbolic: {population: 1000, generations: 20, points: 30, seed: 0}
boxman:
  dqn:
    lr: 0.0003
    batch_size: 1024
    n_envs: 8
    updates_per_step: 0.5
    buffer_size: 50000
    learning_starts: 256
    target_update: 200
    epsilon_start: 1.0
    epsilon_end: 0.1
    epsilon_decay_steps: 3000
    channels: [16, 32]
    hidden: 128
    huber: true
    double: true
    clip_bootstrap: true
    multitask: true
  convergence: {max_steps: 60000, eval_every: 1000, seed: 0, tolerance: 0.02, if_not_converged: error}
  levels: [0.5, 1.0]
  seeds: [0, 1, 2]
transfer:
  source: {experiment: and_optimality, setting: 0.6}
  level: 0.5
  runs: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  boxman_neat: {population: 80, generations: 800, episodes: 15}
  finetune_neat: {population: 40, generations: 400, episodes: 15}
execution: {n_jobs: 2}

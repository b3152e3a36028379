# @package _global_
# Smoke profile: the whole pipeline, every stage and figure, in at most 5 minutes on 2 cores.
profile_name: smoke
envs:
  fr9: {layout: 9x9, reward: standard, slip: 0.0}
  fr13: {layout: 13x13, reward: standard, slip: 0.0}
  fr9_slip05: {layout: 9x9, reward: standard, slip: 0.05}
  fr9_slip10: {layout: 9x9, reward: standard, slip: 0.1}
  fr9_slip15: {layout: 9x9, reward: standard, slip: 0.15}
  fr9_slip20: {layout: 9x9, reward: standard, slip: 0.2}
  fr9_slip25: {layout: 9x9, reward: standard, slip: 0.25}
  fr9_nonviable: {layout: 9x9, reward: nonviable, slip: 0.0}
convergence:
  seed: 0
  max_episodes: {fr9: 6000, fr13: 15000}
  eval_every: {fr9: 50, fr13: 500}
wvf:
  fr9:
    levels: [0.3, 1.0]
    seeds: [0, 1]
  fr13:
    levels: [0.5]
    seeds: [0, 1]
  exact: [fr9, fr9_slip05, fr9_slip25, fr9_nonviable]
neat: {population: 10, generations: 3, episodes: 10, sampling: independent, n_jobs: 1}
testing: {episodes: 500, validation_episodes: 100}
experiments:
  and_optimality:
    axis: optimality
    env: fr9
    compositions: [and]
    settings: [0.3, 1.0]
    runs: [0, 1]
    fitness: return
    approximations: true
  not_optimality:
    axis: optimality
    env: fr9
    compositions: [not]
    settings: [0.3, 1.0]
    runs: [0, 1]
    fitness: return
    approximations: false
  or_optimality:
    axis: optimality
    env: fr9
    compositions: [or]
    settings: [0.3, 1.0]
    runs: [0, 1]
    fitness: return
    approximations: true
  large:
    axis: optimality
    env: fr13
    compositions: [and, or, not]
    settings: [0.5]
    runs: [0, 1]
    fitness: return
    approximations: true
  slip:
    axis: env
    env: fr9
    compositions: [and]
    settings: [fr9_slip05, fr9_slip25]
    runs: [0, 1]
    fitness: return
    approximations: true
  nonviable:
    axis: env
    env: fr9
    compositions: [and, or, not]
    settings: [fr9_nonviable]
    runs: [0, 1]
    fitness: success
    approximations: true
  boxman:
    axis: optimality
    env: boxman
    compositions: [and, or, not]
    settings: [0.5]
    runs: [0, 1]
    fitness: return
    approximations: false
    neat: {population: 10, generations: 3, episodes: 5}
    pool: 4
fitness_curve: {env: fr9, composition: and, population: 10, generations: 5, episodes: 10, seed: 0}
policies:
  experiment: and_optimality
  setting: 1.0
  run: 0
  operands:
  - [0, 1]
  - [1, 3]
symbolic: {population: 200, generations: 3, points: 10, seed: 0}
boxman:
  dqn: {lr: 0.0003, batch_size: 256, n_envs: 8, updates_per_step: 0.5, buffer_size: 50000,
        learning_starts: 256, target_update: 200, epsilon_start: 1.0, epsilon_end: 0.1,
        epsilon_decay_steps: 3000, channels: [16, 32], hidden: 128, huber: true, double: true,
        clip_bootstrap: true, multitask: true}
  # A budget too small to converge: N falls back to the budget (recorded as not converged).
  convergence: {max_steps: 1000, eval_every: 500, seed: 0, tolerance: 0.02, if_not_converged: budget}
  levels: [0.5, 1.0]
  seeds: [0, 1]
transfer:
  source: {experiment: and_optimality, setting: 0.3}
  level: 0.5
  runs: [0, 1]
  boxman_neat: {population: 10, generations: 4, episodes: 5}
  finetune_neat: {population: 6, generations: 2, episodes: 5}

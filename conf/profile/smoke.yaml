# @package _global_
# Smoke profile: the whole pipeline, every stage and figure, in at most 5 minutes on 2 cores.
# Only what differs from base.yaml.
profile_name: smoke
convergence:
  max_episodes: {fr9: 2000, fr13: 4000, fr9_slip05: 4000, fr9_slip25: 4000, fr9_nonviable: 2000}
wvf:
  # the reference learner reaches N in a fraction of today's episodes (9x9: 400 vs 2350,
  # 13x13: 2000 vs 11500), which keeps the Q-learning stages short; every path is the same
  learner: reference
  fr9: {levels: [0.3, 1.0], seeds: [0, 1]}
  fr13: {seeds: [0, 1]}
  exact: [fr9, fr9_slip05, fr9_slip25, fr9_nonviable]
  # converged Q-learned sets where the thesis says "optimal" (reference: 9x9 slip 25% N 3050)
  optimal_wvfs: learned
  optimal_seeds: [0, 1]
# today's learner reaches only its policy N within this budget (the others: not reached)
protocol_study: {levels: [0.15, 0.6, 1.0], seeds: [0, 1], max_episodes: 3000}
neat: {population: 10, generations: 3, episodes: 10}
testing: {episodes: 500, validation_episodes: 100}
experiments:
  and_optimality: {settings: [0.3, 1.0], runs: [0, 1]}
  not_optimality: {settings: [0.3, 1.0], runs: [0, 1]}
  or_optimality: {settings: [0.3, 1.0], runs: [0, 1]}
  large: {runs: [0, 1]}
  slip: {settings: [fr9_slip05, fr9_slip25], runs: [0, 1]}
  nonviable: {runs: [0, 1]}
  boxman:
    runs: [0, 1]
    neat: {population: 10, generations: 3, episodes: 5}
    pool: 4
fitness_curve: {population: 10, generations: 5, episodes: 10}
policies: {setting: 1.0}
symbolic: {population: 200, generations: 3, points: 10}
boxman:
  dqn: {batch_size: 256}
  # A budget too small to converge: N falls back to the budget (recorded as not converged).
  convergence: {max_steps: 1000, eval_every: 500, if_not_converged: budget}
  seeds: [0, 1]
transfer:
  source: {setting: 0.3}
  runs: [0, 1]
  boxman_neat: {population: 10, generations: 4, episodes: 5}
  finetune_neat: {population: 6, generations: 2, episodes: 5}
execution: {n_jobs: 1}

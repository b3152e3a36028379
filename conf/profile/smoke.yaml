# @package _global_
# Smoke profile: the whole pipeline, every stage and figure, at the smallest sizes that take every
# path (measured in the README: about 15 minutes on 2 cores since the thesis protocol joined it).
# Only what differs from base.yaml.
profile_name: smoke
convergence:
  max_episodes: {fr9: 2000, fr13: 4000, fr9_slip05: 4000, fr9_slip25: 4000, fr9_nonviable: 2000,
                 fr9_plateau: 2000}
wvf:
  # policy N (reference learner, the default's) is a fraction of the default's composition N
  # (9x9: 400 vs 1500; 13x13: 2000), which keeps the Q-learning stages short; the protocol
  # study runs every definition, so every path is still taken
  convergence: policy
  fr9: {levels: [0.3, 1.0], seeds: [0, 1]}
  fr13: {seeds: [0, 1]}
  fr9_plateau: {levels: [0.3, 1.0], seeds: [0, 1]}
  exact: [fr9, fr9_slip05, fr9_slip25, fr9_nonviable]
  # (the default's learned optimal sets; 9x9 slip 25% N 3050)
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
  and_ceiling: {settings: [0.3], runs: [0, 1], neat: {population: 10, generations: 3, episodes: 10}}
  budget_small: {level: 0.3, settings: [independent, exact], runs: [0, 1],
                 neat: {population: 10, generations: 2, episodes: 10}}
  budget_medium: {level: 0.3, settings: [shared], runs: [0, 1],
                  neat: {population: 10, generations: 3, episodes: 10}}
  budget_large: {level: 0.3, settings: [exact], runs: [0, 1],
                 neat: {population: 10, generations: 4, episodes: 10}}
  # the thesis protocol's: AND at both levels (F5 draws 100%), NOT and OR at one
  and_plateau: {settings: [0.3, 1.0], runs: [0, 1]}
  not_plateau: {settings: [0.3], runs: [0, 1]}
  or_plateau: {settings: [0.3], runs: [0, 1]}
  and_ceiling_plateau: {settings: [0.3], runs: [0, 1],
                        neat: {population: 10, generations: 3, episodes: 10}}
  budget_small_plateau: {level: 0.3, settings: [independent], runs: [0, 1],
                         neat: {population: 10, generations: 2, episodes: 10}}
  budget_medium_plateau: {level: 0.3, settings: [shared], runs: [0, 1],
                          neat: {population: 10, generations: 3, episodes: 10}}
  budget_large_plateau: {level: 0.3, settings: [exact], runs: [0, 1],
                         neat: {population: 10, generations: 4, episodes: 10}}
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

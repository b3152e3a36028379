# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  figure_F1:
    wdir: ../..
    cmd: exec python -m stages.timed figure_F1 stages.figures --figure F1
    deps:
    - results/code/stages.figures.json
    - results/convergence/fr9.json
    - results/convergence/fr9_plateau.json
    outs:
    - figures/F1.pdf
    - figures/F1.png
    - figures/F1.csv
    - results/timings/figure_F1.json
  figure_F2:
    wdir: ../..
    cmd: exec python -m stages.timed figure_F2 stages.figures --figure F2
    deps:
    - results/code/stages.figures.json
    - results/fitness_curve
    params:
    - fitness_curve.composition
    - fitness_curve.population
    - fitness_curve.episodes
    - wvf.optimal_wvfs
    outs:
    - figures/F2.pdf
    - figures/F2.png
    - figures/F2.csv
    - results/timings/figure_F2.json
  figure_F3:
    wdir: ../..
    cmd: exec python -m stages.timed figure_F3 stages.figures --figure F3
    deps:
    - results/code/stages.figures.json
    - results/fitness_curve
    - results/symbolic.json
    params:
    - wvf.optimal_wvfs
    outs:
    - figures/F3.pdf
    - figures/F3.png
    - figures/F3.csv
    - results/timings/figure_F3.json
  figure_F4:
    wdir: ../..
    cmd: exec python -m stages.timed figure_F4 stages.figures --figure F4
    deps:
    - results/code/stages.figures.json
    - results/stats/and_optimality.csv
    - results/stats/and_optimality_tests.csv
    - results/stats/and_ceiling.csv
    - results/stats/and_ceiling_tests.csv
    - results/stats/and_plateau.csv
    - results/stats/and_plateau_tests.csv
    - results/stats/and_ceiling_plateau.csv
    - results/stats/and_ceiling_plateau_tests.csv
    - results/convergence/fr9.json
    - results/convergence/fr9_plateau.json
    params:
    - experiments.and_optimality.settings
    - experiments.and_optimality.compositions
    - experiments.and_optimality.runs
    - experiments.and_optimality.env
    - experiments.and_ceiling.settings
    - experiments.and_ceiling.runs
    - experiments.and_ceiling.neat.population
    - experiments.and_ceiling.neat.generations
    - experiments.and_ceiling.neat.episodes
    - experiments.and_ceiling.env
    - experiments.and_plateau.settings
    - experiments.and_plateau.compositions
    - experiments.and_plateau.runs
    - experiments.and_plateau.env
    - experiments.and_ceiling_plateau.settings
    - experiments.and_ceiling_plateau.runs
    - experiments.and_ceiling_plateau.neat.population
    - experiments.and_ceiling_plateau.neat.generations
    - experiments.and_ceiling_plateau.neat.episodes
    - experiments.and_ceiling_plateau.env
    outs:
    - figures/F4.pdf
    - figures/F4.png
    - figures/F4.csv
    - results/timings/figure_F4.json
  figure_F5:
    wdir: ../..
    cmd: exec python -m stages.timed figure_F5 stages.figures --figure F5
    deps:
    - results/code/stages.figures.json
    - results/operators/and_optimality
    - results/operators/and_plateau
    - results/wvf/fr9
    - results/wvf/fr9_plateau
    - results/wvf_exact/fr9.npz
    params:
    - policies.experiments
    - policies.setting
    - policies.run
    - policies.operands
    - experiments.and_optimality.axis
    - experiments.and_plateau.axis
    - experiments.and_optimality.env
    - experiments.and_plateau.env
    - wvf.convergence
    - wvf.fr9_plateau.convergence
    - wvf.value_tolerance
    outs:
    - figures/F5.pdf
    - figures/F5.png
    - figures/F5.csv
    - results/timings/figure_F5.json
  figure_F6:
    wdir: ../..
    cmd: exec python -m stages.timed figure_F6 stages.figures --figure F6
    deps:
    - results/code/stages.figures.json
    - results/stats/not_optimality.csv
    - results/stats/not_optimality_tests.csv
    - results/stats/not_plateau.csv
    - results/stats/not_plateau_tests.csv
    - results/convergence/fr9.json
    - results/convergence/fr9_plateau.json
    params:
    - experiments.not_optimality.settings
    - experiments.not_optimality.compositions
    - experiments.not_optimality.runs
    - experiments.not_optimality.env
    - experiments.not_plateau.settings
    - experiments.not_plateau.compositions
    - experiments.not_plateau.runs
    - experiments.not_plateau.env
    outs:
    - figures/F6.pdf
    - figures/F6.png
    - figures/F6.csv
    - results/timings/figure_F6.json
  figure_F7:
    wdir: ../..
    cmd: exec python -m stages.timed figure_F7 stages.figures --figure F7
    deps:
    - results/code/stages.figures.json
    - results/stats/or_optimality.csv
    - results/stats/or_optimality_tests.csv
    - results/stats/or_plateau.csv
    - results/stats/or_plateau_tests.csv
    - results/convergence/fr9.json
    - results/convergence/fr9_plateau.json
    params:
    - experiments.or_optimality.settings
    - experiments.or_optimality.compositions
    - experiments.or_optimality.runs
    - experiments.or_optimality.env
    - experiments.or_plateau.settings
    - experiments.or_plateau.compositions
    - experiments.or_plateau.runs
    - experiments.or_plateau.env
    outs:
    - figures/F7.pdf
    - figures/F7.png
    - figures/F7.csv
    - results/timings/figure_F7.json
  figure_F8:
    wdir: ../..
    cmd: exec python -m stages.timed figure_F8 stages.figures --figure F8
    deps:
    - results/code/stages.figures.json
    - results/stats/large.csv
    - results/stats/large_tests.csv
    params:
    - experiments.large.settings
    - experiments.large.runs
    outs:
    - figures/F8.pdf
    - figures/F8.png
    - figures/F8.csv
    - results/timings/figure_F8.json
  figure_F9:
    wdir: ../..
    cmd: exec python -m stages.timed figure_F9 stages.figures --figure F9
    deps:
    - results/code/stages.figures.json
    - results/stats/slip.csv
    - results/stats/slip_tests.csv
    - results/wvf_exact
    params:
    - experiments.slip.settings
    - experiments.slip.runs
    - wvf.optimal_wvfs
    outs:
    - figures/F9.pdf
    - figures/F9.png
    - figures/F9.csv
    - results/timings/figure_F9.json
  figure_F10:
    wdir: ../..
    cmd: exec python -m stages.timed figure_F10 stages.figures --figure F10
    deps:
    - results/code/stages.figures.json
    - results/stats/nonviable.csv
    - results/stats/nonviable_tests.csv
    params:
    - experiments.nonviable.runs
    - wvf.optimal_wvfs
    outs:
    - figures/F10.pdf
    - figures/F10.png
    - figures/F10.csv
    - results/timings/figure_F10.json
  figure_F11:
    wdir: ../..
    cmd: exec python -m stages.timed figure_F11 stages.figures --figure F11
    deps:
    - results/code/stages.figures.json
    - results/stats/boxman.csv
    - results/stats/boxman_tests.csv
    - results/stats/boxman_pool.csv
    - results/stats/boxman_pool_tests.csv
    params:
    - experiments.boxman.settings
    - experiments.boxman.runs
    - experiments.boxman.pool
    - experiments.boxman.neat.population
    - experiments.boxman.neat.generations
    - experiments.boxman.neat.episodes
    outs:
    - figures/F11.pdf
    - figures/F11.png
    - figures/F11.csv
    - results/timings/figure_F11.json
  figure_F12:
    wdir: ../..
    cmd: exec python -m stages.timed figure_F12 stages.figures --figure F12
    deps:
    - results/code/stages.figures.json
    - results/stats/transfer.csv
    - results/stats/transfer_tests.csv
    params:
    - transfer.level
    - transfer.runs
    - transfer.source.experiment
    - transfer.source.setting
    - experiments.and_optimality.axis
    - experiments.and_optimality.env
    - wvf.convergence
    - wvf.value_tolerance
    outs:
    - figures/F12.pdf
    - figures/F12.png
    - figures/F12.csv
    - results/timings/figure_F12.json
  figure_F13:
    wdir: ../..
    cmd: exec python -m stages.timed figure_F13 stages.figures --figure F13
    deps:
    - results/code/stages.figures.json
    - results/fitness_curve
    params:
    - wvf.optimal_wvfs
    outs:
    - figures/F13.pdf
    - figures/F13.png
    - figures/F13.csv
    - results/timings/figure_F13.json
  figure_F14:
    wdir: ../..
    cmd: exec python -m stages.timed figure_F14 stages.figures --figure F14
    deps:
    - results/code/stages.figures.json
    - results/protocol
    params:
    - protocol_study.learners
    - protocol_study.definitions
    - protocol_study.seeds
    outs:
    - figures/F14.pdf
    - figures/F14.png
    - figures/F14.csv
    - results/timings/figure_F14.json
  figure_F15:
    wdir: ../..
    cmd: exec python -m stages.timed figure_F15 stages.figures --figure F15
    deps:
    - results/code/stages.figures.json
    - results/stats/budget_small.csv
    - results/stats/budget_small_tests.csv
    - results/stats/budget_medium.csv
    - results/stats/budget_medium_tests.csv
    - results/stats/budget_large.csv
    - results/stats/budget_large_tests.csv
    - results/stats/budget_small_plateau.csv
    - results/stats/budget_small_plateau_tests.csv
    - results/stats/budget_medium_plateau.csv
    - results/stats/budget_medium_plateau_tests.csv
    - results/stats/budget_large_plateau.csv
    - results/stats/budget_large_plateau_tests.csv
    - results/convergence/fr9.json
    - results/convergence/fr9_plateau.json
    params:
    - experiments.budget_small.env
    - experiments.budget_small.level
    - experiments.budget_small.runs
    - experiments.budget_small.neat.population
    - experiments.budget_small.neat.generations
    - experiments.budget_small.neat.episodes
    - experiments.budget_medium.env
    - experiments.budget_medium.level
    - experiments.budget_medium.runs
    - experiments.budget_medium.neat.population
    - experiments.budget_medium.neat.generations
    - experiments.budget_medium.neat.episodes
    - experiments.budget_large.env
    - experiments.budget_large.level
    - experiments.budget_large.runs
    - experiments.budget_large.neat.population
    - experiments.budget_large.neat.generations
    - experiments.budget_large.neat.episodes
    - experiments.budget_small_plateau.env
    - experiments.budget_small_plateau.level
    - experiments.budget_small_plateau.runs
    - experiments.budget_small_plateau.neat.population
    - experiments.budget_small_plateau.neat.generations
    - experiments.budget_small_plateau.neat.episodes
    - experiments.budget_medium_plateau.env
    - experiments.budget_medium_plateau.level
    - experiments.budget_medium_plateau.runs
    - experiments.budget_medium_plateau.neat.population
    - experiments.budget_medium_plateau.neat.generations
    - experiments.budget_medium_plateau.neat.episodes
    - experiments.budget_large_plateau.env
    - experiments.budget_large_plateau.level
    - experiments.budget_large_plateau.runs
    - experiments.budget_large_plateau.neat.population
    - experiments.budget_large_plateau.neat.generations
    - experiments.budget_large_plateau.neat.episodes
    outs:
    - figures/F15.pdf
    - figures/F15.png
    - figures/F15.csv
    - results/timings/figure_F15.json
  figure_F16:
    wdir: ../..
    cmd: exec python -m stages.timed figure_F16 stages.figures --figure F16
    deps:
    - results/code/stages.figures.json
    - results/claims.json
    - store/claims/default.json
    params:
    - verdict.margin
    - experiments.and_ceiling.axis
    - experiments.and_ceiling.env
    - experiments.and_ceiling.neat.sampling
    - experiments.and_ceiling_plateau.axis
    - experiments.and_ceiling_plateau.env
    - experiments.and_ceiling_plateau.neat.sampling
    - experiments.and_optimality.axis
    - experiments.and_optimality.env
    - experiments.and_plateau.axis
    - experiments.and_plateau.env
    - experiments.boxman.axis
    - experiments.boxman.env
    - experiments.budget_large.axis
    - experiments.budget_large.env
    - experiments.budget_large.neat.episodes
    - experiments.budget_large.neat.generations
    - experiments.budget_large.neat.population
    - experiments.budget_large_plateau.axis
    - experiments.budget_large_plateau.env
    - experiments.budget_large_plateau.neat.episodes
    - experiments.budget_large_plateau.neat.generations
    - experiments.budget_large_plateau.neat.population
    - experiments.budget_medium.axis
    - experiments.budget_medium.env
    - experiments.budget_medium.neat.episodes
    - experiments.budget_medium.neat.generations
    - experiments.budget_medium.neat.population
    - experiments.budget_medium_plateau.axis
    - experiments.budget_medium_plateau.env
    - experiments.budget_medium_plateau.neat.episodes
    - experiments.budget_medium_plateau.neat.generations
    - experiments.budget_medium_plateau.neat.population
    - experiments.budget_small.axis
    - experiments.budget_small.env
    - experiments.budget_small.neat.episodes
    - experiments.budget_small.neat.generations
    - experiments.budget_small.neat.population
    - experiments.budget_small_plateau.axis
    - experiments.budget_small_plateau.env
    - experiments.budget_small_plateau.neat.episodes
    - experiments.budget_small_plateau.neat.generations
    - experiments.budget_small_plateau.neat.population
    - experiments.large.axis
    - experiments.large.env
    - experiments.nonviable.axis
    - experiments.nonviable.env
    - experiments.not_optimality.axis
    - experiments.not_optimality.env
    - experiments.not_plateau.axis
    - experiments.not_plateau.env
    - experiments.or_optimality.axis
    - experiments.or_optimality.env
    - experiments.or_plateau.axis
    - experiments.or_plateau.env
    - experiments.slip.axis
    - experiments.slip.env
    - neat.sampling
    - wvf.convergence
    - wvf.fr9_plateau.convergence
    - wvf.value_tolerance
    outs:
    - figures/F16.pdf
    - figures/F16.png
    - figures/F16.csv
    - results/timings/figure_F16.json

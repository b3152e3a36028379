# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  stats:
    foreach:
    - and_optimality
    - not_optimality
    - or_optimality
    - large
    - slip
    - nonviable
    - and_ceiling
    - budget_small
    - budget_medium
    - budget_large
    - and_plateau
    - not_plateau
    - or_plateau
    - and_ceiling_plateau
    - budget_small_plateau
    - budget_medium_plateau
    - budget_large_plateau
    - boxman
    do:
      wdir: ../..
      cmd: exec python -m stages.timed stats@${item} stages.stats --experiment ${item}
      deps:
      - results/code/stages.stats.json
      - results/tests/${item}
      params:
      - experiments.${item}.settings
      - experiments.${item}.runs
      - experiments.${item}.fitness
      outs:
      - results/stats/${item}.csv
      - results/stats/${item}_tests.csv
      - results/metrics/${item}.json
      - results/timings/stats@${item}.json
  stats_boxman_pool:
    wdir: ../..
    cmd: exec python -m stages.timed stats_boxman_pool stages.stats --experiment boxman_pool
    deps:
    - results/code/stages.stats.json
    - results/tests/boxman_pool
    params:
    - experiments.boxman.settings
    - experiments.boxman.pool
    outs:
    - results/stats/boxman_pool.csv
    - results/stats/boxman_pool_tests.csv
    - results/metrics/boxman_pool.json
    - results/timings/stats_boxman_pool.json
  stats_transfer:
    wdir: ../..
    cmd: exec python -m stages.timed stats_transfer stages.stats --experiment transfer
    deps:
    - results/code/stages.stats.json
    - results/tests/transfer
    params:
    - transfer.level
    - transfer.runs
    - boxman.seeds
    outs:
    - results/stats/transfer.csv
    - results/stats/transfer_tests.csv
    - results/metrics/transfer.json
    - results/timings/stats_transfer.json

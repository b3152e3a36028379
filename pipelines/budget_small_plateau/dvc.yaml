# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  operator_budget_small_plateau:
    wdir: ../..
    matrix:
      setting: ${experiments.budget_small_plateau.settings}
      composition: ${experiments.budget_small_plateau.compositions}
      run: ${experiments.budget_small_plateau.runs}
    cmd: exec python -m stages.timed operator_budget_small_plateau@${item.setting}-${item.composition}-${item.run}
      stages.operator --experiment budget_small_plateau --setting ${item.setting} --composition ${item.composition}
      --run ${item.run}
    deps:
    - results/code/stages.operator.json
    - results/wvf/fr9_plateau/p${experiments.budget_small_plateau.level}/s${item.run}.npz
    params:
    - experiments.budget_small_plateau.axis
    - experiments.budget_small_plateau.env
    - experiments.budget_small_plateau.fitness
    - testing.validation_episodes
    - experiments.budget_small_plateau.level
    - neat.activations
    - neat.activation_default
    - neat.activation_mutate_rate
    - neat.aggregations
    - neat.aggregation_mutate_rate
    - neat.initial_connection
    - neat.num_hidden
    - neat.conn_add_prob
    - neat.conn_delete_prob
    - neat.node_add_prob
    - neat.node_delete_prob
    - neat.bias_init_stdev
    - neat.bias_mutate_rate
    - neat.bias_mutate_power
    - neat.bias_replace_rate
    - neat.response_mutate_rate
    - neat.response_mutate_power
    - neat.weight_init_stdev
    - neat.weight_mutate_rate
    - neat.weight_mutate_power
    - neat.weight_replace_rate
    - neat.value_limit
    - neat.enabled_mutate_rate
    - neat.compatibility_threshold
    - neat.compatibility_disjoint_coefficient
    - neat.compatibility_weight_coefficient
    - neat.max_stagnation
    - neat.species_elitism
    - neat.elitism
    - neat.survival_threshold
    - neat.min_species_size
    - neat.prune_dead_nodes
    - experiments.budget_small_plateau.neat
    outs:
    - results/operators/budget_small_plateau/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_budget_small_plateau@${item.setting}-${item.composition}-${item.run}.json
  test_budget_small_plateau:
    foreach: ${experiments.budget_small_plateau.settings}
    do:
      wdir: ../..
      cmd: exec python -m stages.timed test_budget_small_plateau@${item} stages.test --experiment budget_small_plateau
        --setting ${item}
      deps:
      - results/code/stages.test.json
      - results/wvf/fr9_plateau/p${experiments.budget_small_plateau.level}
      - results/operators/budget_small_plateau/${item}
      params:
      - experiments.budget_small_plateau.axis
      - experiments.budget_small_plateau.env
      - experiments.budget_small_plateau.compositions
      - experiments.budget_small_plateau.runs
      - experiments.budget_small_plateau.approximations
      - testing.episodes
      - experiments.budget_small_plateau.level
      outs:
      - results/tests/budget_small_plateau/${item}
      - results/timings/test_budget_small_plateau@${item}.json

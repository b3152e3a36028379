# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  operator_budget_small:
    wdir: ../..
    matrix:
      setting: ${experiments.budget_small.settings}
      composition: ${experiments.budget_small.compositions}
      run: ${experiments.budget_small.runs}
    cmd: exec python -m stages.timed operator_budget_small@${item.setting}-${item.composition}-${item.run}
      stages.operator --experiment budget_small --setting ${item.setting} --composition ${item.composition}
      --run ${item.run}
    deps:
    - results/code/stages.operator.json
    - results/wvf/fr9/p${experiments.budget_small.level}/s${item.run}.npz
    params:
    - experiments.budget_small.axis
    - experiments.budget_small.env
    - experiments.budget_small.fitness
    - testing.validation_episodes
    - experiments.budget_small.level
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
    - experiments.budget_small.neat
    outs:
    - results/operators/budget_small/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_budget_small@${item.setting}-${item.composition}-${item.run}.json
  test_budget_small:
    foreach: ${experiments.budget_small.settings}
    do:
      wdir: ../..
      cmd: exec python -m stages.timed test_budget_small@${item} stages.test --experiment budget_small
        --setting ${item}
      deps:
      - results/code/stages.test.json
      - results/wvf/fr9/p${experiments.budget_small.level}
      - results/operators/budget_small/${item}
      params:
      - experiments.budget_small.axis
      - experiments.budget_small.env
      - experiments.budget_small.compositions
      - experiments.budget_small.runs
      - experiments.budget_small.approximations
      - testing.episodes
      - experiments.budget_small.level
      outs:
      - results/tests/budget_small/${item}
      - results/timings/test_budget_small@${item}.json

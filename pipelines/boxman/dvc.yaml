# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  operator_boxman:
    wdir: ../..
    matrix:
      setting: ${experiments.boxman.settings}
      composition: ${experiments.boxman.compositions}
      run: ${experiments.boxman.runs}
    cmd: exec python -m stages.timed operator_boxman@${item.setting}-${item.composition}-${item.run} stages.operator
      --experiment boxman --setting ${item.setting} --composition ${item.composition} --run ${item.run}
    deps:
    - results/code/stages.operator.json
    - results/wvf/boxman/p${item.setting}/s${item.run}.npz
    params:
    - experiments.boxman.axis
    - experiments.boxman.env
    - experiments.boxman.fitness
    - testing.validation_episodes
    - neat.sampling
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
    - experiments.boxman.neat
    outs:
    - results/operators/boxman/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_boxman@${item.setting}-${item.composition}-${item.run}.json
  test_boxman:
    foreach: ${experiments.boxman.settings}
    do:
      wdir: ../..
      cmd: exec python -m stages.timed test_boxman@${item} stages.test --experiment boxman --setting ${item}
      deps:
      - results/code/stages.test.json
      - results/wvf/boxman/p${item}
      - results/operators/boxman/${item}
      params:
      - experiments.boxman.axis
      - experiments.boxman.env
      - experiments.boxman.compositions
      - experiments.boxman.runs
      - experiments.boxman.approximations
      - testing.episodes
      outs:
      - results/tests/boxman/${item}
      - results/timings/test_boxman@${item}.json
  pool_boxman:
    foreach: ${experiments.boxman.settings}
    do:
      wdir: ../..
      cmd: exec python -m stages.timed pool_boxman@${item} stages.pool_boxman --setting ${item}
      deps:
      - results/code/stages.pool_boxman.json
      - results/wvf/boxman/p${item}
      - results/operators/boxman/${item}
      params:
      - testing.episodes
      - experiments.boxman.axis
      - experiments.boxman.env
      - experiments.boxman.compositions
      - experiments.boxman.runs
      - experiments.boxman.pool
      outs:
      - results/tests/boxman_pool/${item}
      - results/timings/pool_boxman@${item}.json

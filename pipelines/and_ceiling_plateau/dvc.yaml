# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  operator_and_ceiling_plateau:
    wdir: ../..
    matrix:
      setting: ${experiments.and_ceiling_plateau.settings}
      composition: ${experiments.and_ceiling_plateau.compositions}
      run: ${experiments.and_ceiling_plateau.runs}
    cmd: exec python -m stages.timed operator_and_ceiling_plateau@${item.setting}-${item.composition}-${item.run}
      stages.operator --experiment and_ceiling_plateau --setting ${item.setting} --composition ${item.composition}
      --run ${item.run}
    deps:
    - results/code/stages.operator.json
    - results/wvf/fr9_plateau/p${item.setting}/s${item.run}.npz
    params:
    - experiments.and_ceiling_plateau.axis
    - experiments.and_ceiling_plateau.env
    - experiments.and_ceiling_plateau.fitness
    - testing.validation_episodes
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
    - experiments.and_ceiling_plateau.neat
    outs:
    - results/operators/and_ceiling_plateau/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_and_ceiling_plateau@${item.setting}-${item.composition}-${item.run}.json
  test_and_ceiling_plateau:
    foreach: ${experiments.and_ceiling_plateau.settings}
    do:
      wdir: ../..
      cmd: exec python -m stages.timed test_and_ceiling_plateau@${item} stages.test --experiment and_ceiling_plateau
        --setting ${item}
      deps:
      - results/code/stages.test.json
      - results/wvf/fr9_plateau/p${item}
      - results/operators/and_ceiling_plateau/${item}
      params:
      - experiments.and_ceiling_plateau.axis
      - experiments.and_ceiling_plateau.env
      - experiments.and_ceiling_plateau.compositions
      - experiments.and_ceiling_plateau.runs
      - experiments.and_ceiling_plateau.approximations
      - testing.episodes
      outs:
      - results/tests/and_ceiling_plateau/${item}
      - results/timings/test_and_ceiling_plateau@${item}.json

# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  transfer_operator_boxman:
    wdir: ../..
    cmd: exec python -m stages.timed transfer_operator_boxman stages.transfer_operator --kind boxman
    deps:
    - results/code/stages.transfer_operator.json
    - results/wvf/boxman/p${transfer.level}
    params:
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
    - transfer.boxman_neat
    - testing.validation_episodes
    - transfer.runs
    - transfer.level
    - boxman.seeds
    outs:
    - results/transfer/boxman
    - results/timings/transfer_operator_boxman.json
  transfer_operator_finetune:
    wdir: ../..
    cmd: exec python -m stages.timed transfer_operator_finetune stages.transfer_operator --kind finetune
    deps:
    - results/code/stages.transfer_operator.json
    - results/wvf/boxman/p${transfer.level}
    - results/operators/${transfer.source.experiment}/${transfer.source.setting}/and
    params:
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
    - transfer.finetune_neat
    - testing.validation_episodes
    - transfer.runs
    - transfer.level
    - boxman.seeds
    - transfer.source
    outs:
    - results/transfer/finetune
    - results/timings/transfer_operator_finetune.json
  transfer_test:
    wdir: ../..
    cmd: exec python -m stages.timed transfer_test stages.transfer_test
    deps:
    - results/code/stages.transfer_test.json
    - results/wvf/boxman/p${transfer.level}
    - results/transfer/boxman
    - results/transfer/finetune
    - results/operators/${transfer.source.experiment}/${transfer.source.setting}/and
    params:
    - testing.episodes
    - transfer.runs
    - transfer.level
    - transfer.source
    - boxman.seeds
    outs:
    - results/tests/transfer
    - results/timings/transfer_test.json

# neatcomp pipeline, written by `python -m stages.dvcgen` from params.yaml's experiments,
# stages/pipeline.py (figures, tables, claims) and stages/paths.py; edit those, not this file.
# Stage names: KIND_EXPERIMENT@SETTING-...; outputs under results/, figures/ and paper/.
# The WVF, NEAT and transfer stages are in pipelines/*/dvc.yaml.
# shape: {"experiments": {"and_ceiling": {"approximations": false, "axis": "optimality", "env": "fr9", "own_neat": true, "own_sampling": true}, "and_optimality": {"approximations": true, "axis": "optimality", "env": "fr9", "own_neat": false, "own_sampling": false}, "boxman": {"approximations": false, "axis": "optimality", "env": "boxman", "own_neat": true, "own_sampling": false}, "budget_large": {"approximations": false, "axis": "sampling", "env": "fr9", "own_neat": true, "own_sampling": false}, "budget_medium": {"approximations": false, "axis": "sampling", "env": "fr9", "own_neat": true, "own_sampling": false}, "budget_small": {"approximations": false, "axis": "sampling", "env": "fr9", "own_neat": true, "own_sampling": false}, "large": {"approximations": true, "axis": "optimality", "env": "fr13", "own_neat": false, "own_sampling": false}, "nonviable": {"approximations": true, "axis": "env", "env": "fr9", "own_neat": false, "own_sampling": false}, "not_optimality": {"approximations": false, "axis": "optimality", "env": "fr9", "own_neat": false, "own_sampling": false}, "or_optimality": {"approximations": true, "axis": "optimality", "env": "fr9", "own_neat": false, "own_sampling": false}, "slip": {"approximations": true, "axis": "env", "env": "fr9", "own_neat": false, "own_sampling": false}}, "learned": ["fr13", "fr9"], "neat": ["activation_default", "activation_mutate_rate", "activations", "aggregation_mutate_rate", "aggregations", "bias_init_stdev", "bias_mutate_power", "bias_mutate_rate", "bias_replace_rate", "compatibility_disjoint_coefficient", "compatibility_threshold", "compatibility_weight_coefficient", "conn_add_prob", "conn_delete_prob", "elitism", "enabled_mutate_rate", "episodes", "generations", "initial_connection", "max_stagnation", "min_species_size", "node_add_prob", "node_delete_prob", "num_hidden", "population", "prune_dead_nodes", "response_mutate_power", "response_mutate_rate", "sampling", "species_elitism", "survival_threshold", "value_limit", "weight_init_stdev", "weight_mutate_power", "weight_mutate_rate", "weight_replace_rate"], "policies": "and_optimality"}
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
    - boxman
    do:
      cmd: exec python -m stages.timed stats@${item} stages.stats --experiment ${item}
      deps:
      - neatcomp/__init__.py
      - neatcomp/config.py
      - neatcomp/envs/__init__.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/hyper.py
      - neatcomp/io.py
      - neatcomp/mdp.py
      - neatcomp/neat_classes.py
      - neatcomp/provenance.py
      - neatcomp/runfolder.py
      - neatcomp/stats.py
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/paths.py
      - stages/shape.py
      - stages/stats.py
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
    cmd: exec python -m stages.timed stats_boxman_pool stages.stats --experiment boxman_pool
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/paths.py
    - stages/shape.py
    - stages/stats.py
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
    cmd: exec python -m stages.timed stats_transfer stages.stats --experiment transfer
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/paths.py
    - stages/shape.py
    - stages/stats.py
    - results/tests/transfer
    params:
    - transfer.level
    - transfer.runs
    outs:
    - results/stats/transfer.csv
    - results/stats/transfer_tests.csv
    - results/metrics/transfer.json
    - results/timings/stats_transfer.json
  fitness_curve:
    cmd: exec python -m stages.timed fitness_curve stages.fitness_curve
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/evaluate.py
    - neatcomp/evolve.py
    - neatcomp/fitness.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/reporters.py
    - neatcomp/runfolder.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/fitness_curve.py
    - stages/paths.py
    - stages/shape.py
    - results/wvf_optimal/${fitness_curve.env}
    params:
    - fitness_curve
    - neat.sampling
    - testing.validation_episodes
    - wvf.optimal_seeds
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
    outs:
    - results/fitness_curve
    - results/timings/fitness_curve.json
  symbolic:
    cmd: exec python -m stages.timed symbolic stages.symbolic
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/symbolic.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/paths.py
    - stages/shape.py
    - stages/symbolic.py
    - results/fitness_curve
    - results/wvf_optimal/${fitness_curve.env}
    params:
    - symbolic
    - fitness_curve.env
    - fitness_curve.composition
    - wvf.optimal_seeds
    outs:
    - results/symbolic.json
    - results/timings/symbolic.json
  figure_F1:
    cmd: exec python -m stages.timed figure_F1 stages.figures --figure F1
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/figures/__init__.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/figures.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
    - results/convergence/fr9.json
    outs:
    - figures/F1.pdf
    - figures/F1.png
    - figures/F1.csv
    - results/timings/figure_F1.json
  figure_F2:
    cmd: exec python -m stages.timed figure_F2 stages.figures --figure F2
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/figures/__init__.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/figures.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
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
    cmd: exec python -m stages.timed figure_F3 stages.figures --figure F3
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/figures/__init__.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/figures.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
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
    cmd: exec python -m stages.timed figure_F4 stages.figures --figure F4
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/figures/__init__.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/figures.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
    - results/stats/and_optimality.csv
    - results/stats/and_optimality_tests.csv
    - results/stats/and_ceiling.csv
    - results/stats/and_ceiling_tests.csv
    params:
    - experiments.and_optimality.settings
    - experiments.and_optimality.compositions
    - experiments.and_optimality.runs
    - experiments.and_ceiling.settings
    - experiments.and_ceiling.runs
    - experiments.and_ceiling.neat.population
    - experiments.and_ceiling.neat.generations
    - experiments.and_ceiling.neat.episodes
    outs:
    - figures/F4.pdf
    - figures/F4.png
    - figures/F4.csv
    - results/timings/figure_F4.json
  figure_F5:
    cmd: exec python -m stages.timed figure_F5 stages.figures --figure F5
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/figures/__init__.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/figures.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
    - results/operators/and_optimality
    - results/wvf/fr9
    - results/wvf_exact/fr9.npz
    params:
    - policies.experiment
    - policies.setting
    - policies.run
    - policies.operands
    - experiments.and_optimality.axis
    - experiments.and_optimality.env
    outs:
    - figures/F5.pdf
    - figures/F5.png
    - figures/F5.csv
    - results/timings/figure_F5.json
  figure_F6:
    cmd: exec python -m stages.timed figure_F6 stages.figures --figure F6
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/figures/__init__.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/figures.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
    - results/stats/not_optimality.csv
    - results/stats/not_optimality_tests.csv
    params:
    - experiments.not_optimality.settings
    - experiments.not_optimality.compositions
    - experiments.not_optimality.runs
    outs:
    - figures/F6.pdf
    - figures/F6.png
    - figures/F6.csv
    - results/timings/figure_F6.json
  figure_F7:
    cmd: exec python -m stages.timed figure_F7 stages.figures --figure F7
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/figures/__init__.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/figures.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
    - results/stats/or_optimality.csv
    - results/stats/or_optimality_tests.csv
    params:
    - experiments.or_optimality.settings
    - experiments.or_optimality.compositions
    - experiments.or_optimality.runs
    outs:
    - figures/F7.pdf
    - figures/F7.png
    - figures/F7.csv
    - results/timings/figure_F7.json
  figure_F8:
    cmd: exec python -m stages.timed figure_F8 stages.figures --figure F8
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/figures/__init__.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/figures.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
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
    cmd: exec python -m stages.timed figure_F9 stages.figures --figure F9
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/figures/__init__.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/figures.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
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
    cmd: exec python -m stages.timed figure_F10 stages.figures --figure F10
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/figures/__init__.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/figures.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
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
    cmd: exec python -m stages.timed figure_F11 stages.figures --figure F11
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/figures/__init__.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/figures.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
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
    cmd: exec python -m stages.timed figure_F12 stages.figures --figure F12
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/figures/__init__.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/figures.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
    - results/stats/transfer.csv
    - results/stats/transfer_tests.csv
    params:
    - transfer.level
    - transfer.runs
    - transfer.source.experiment
    - transfer.source.setting
    outs:
    - figures/F12.pdf
    - figures/F12.png
    - figures/F12.csv
    - results/timings/figure_F12.json
  figure_F13:
    cmd: exec python -m stages.timed figure_F13 stages.figures --figure F13
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/figures/__init__.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/figures.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
    - results/fitness_curve
    params:
    - wvf.optimal_wvfs
    outs:
    - figures/F13.pdf
    - figures/F13.png
    - figures/F13.csv
    - results/timings/figure_F13.json
  figure_F14:
    cmd: exec python -m stages.timed figure_F14 stages.figures --figure F14
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/figures/__init__.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/figures.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
    - results/protocol
    params:
    - protocol_study.env
    - protocol_study.learners
    - protocol_study.definitions
    - protocol_study.seeds
    outs:
    - figures/F14.pdf
    - figures/F14.png
    - figures/F14.csv
    - results/timings/figure_F14.json
  figure_F15:
    cmd: exec python -m stages.timed figure_F15 stages.figures --figure F15
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/figures/__init__.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/_libm.c
    - neatcomp/operators/approx.py
    - neatcomp/operators/fixed.py
    - neatcomp/operators/genome.py
    - neatcomp/operators/registry.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/figures.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
    - results/stats/budget_small.csv
    - results/stats/budget_small_tests.csv
    - results/stats/budget_medium.csv
    - results/stats/budget_medium_tests.csv
    - results/stats/budget_large.csv
    - results/stats/budget_large_tests.csv
    params:
    - experiments.budget_small.level
    - experiments.budget_small.runs
    - experiments.budget_small.neat.population
    - experiments.budget_small.neat.generations
    - experiments.budget_small.neat.episodes
    - experiments.budget_medium.level
    - experiments.budget_medium.runs
    - experiments.budget_medium.neat.population
    - experiments.budget_medium.neat.generations
    - experiments.budget_medium.neat.episodes
    - experiments.budget_large.level
    - experiments.budget_large.runs
    - experiments.budget_large.neat.population
    - experiments.budget_large.neat.generations
    - experiments.budget_large.neat.episodes
    outs:
    - figures/F15.pdf
    - figures/F15.png
    - figures/F15.csv
    - results/timings/figure_F15.json
  claims:
    cmd: exec python -m stages.timed claims stages.claims
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/symbolic.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/claims.py
    - stages/common.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
    - results/stats/and_optimality.csv
    - results/stats/and_ceiling.csv
    - results/stats/not_optimality.csv
    - results/stats/or_optimality.csv
    - results/stats/large.csv
    - results/stats/slip.csv
    - results/stats/nonviable.csv
    - results/stats/boxman.csv
    - results/stats/boxman_pool.csv
    - results/stats/transfer.csv
    - results/stats/budget_small.csv
    - results/stats/budget_medium.csv
    - results/stats/budget_large.csv
    - results/stats/transfer_tests.csv
    - results/symbolic.json
    params:
    - profile_name
    outs:
    - results/claims.csv
    - results/claims.json
    - results/timings/claims.json
  headline:
    cmd: exec python -m stages.timed headline stages.headline
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/provenance.py
    - neatcomp/report.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/headline.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
    - results/stats/and_optimality.csv
    - results/stats/not_optimality.csv
    - results/stats/or_optimality.csv
    - results/stats/large.csv
    - results/stats/slip.csv
    - results/stats/nonviable.csv
    - results/stats/boxman.csv
    - results/stats/transfer.csv
    - results/claims.csv
    params:
    - profile_name
    - wvf.learner
    - wvf.convergence
    - wvf.value_tolerance
    outs:
    - results/headline.txt
    - results/timings/headline.json
    metrics:
    - results/headline.json
  paper:
    cmd: exec python -m stages.paper
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/paper.py
    - neatcomp/provenance.py
    - neatcomp/report.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/symbolic.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/paper.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/shape.py
    - paper/main.tex
    - paper/refs.bib
    - figures
    - results/stats
    - results/claims.json
    - results/convergence
    - results/symbolic.json
    - results/metrics
    - results/protocol
    params:
    - profile_name
    - envs
    - convergence
    - wvf
    - protocol_study
    - neat
    - testing
    - experiments
    - fitness_curve
    - policies
    - symbolic
    - boxman
    - transfer
    outs:
    - paper/generated
    - paper/main.pdf
plots:
- figures/F1.png: {}
- figures/F2.png: {}
- figures/F3.png: {}
- figures/F4.png: {}
- figures/F5.png: {}
- figures/F6.png: {}
- figures/F7.png: {}
- figures/F8.png: {}
- figures/F9.png: {}
- figures/F10.png: {}
- figures/F11.png: {}
- figures/F12.png: {}
- figures/F13.png: {}
- figures/F14.png: {}
- figures/F15.png: {}
- figures/F1.csv:
    x: episodes
    y: mean_return
    title: 'F1: Q-learning episodes vs mean return'
    template: linear
- figures/F2.csv:
    x: generation
    y:
    - mean_fitness
    - max_fitness
    title: 'F2: NEAT fitness per generation'
    template: linear
- figures/F4.csv:
    x: x
    y: mean
    title: 'F4: AND vs WVF optimality'
    template: by_operator
    x_label: optimality (%)
    y_label: mean return
- figures/F6.csv:
    x: x
    y: mean
    title: 'F6: NOT vs WVF optimality'
    template: by_operator
    x_label: optimality (%)
    y_label: mean return
- figures/F7.csv:
    x: x
    y: mean
    title: 'F7: OR vs WVF optimality'
    template: by_operator
    x_label: optimality (%)
    y_label: mean return
- figures/F9.csv:
    x: x
    y: mean
    title: 'F9: AND under slip'
    template: by_operator
    x_label: slip (%)
    y_label: mean return

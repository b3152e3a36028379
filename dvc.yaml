# neatcomp pipeline, written by `python -m stages.dvcgen` from params.yaml's experiments,
# stages/pipeline.py (figures, tables, claims) and stages/paths.py; edit those, not this file.
# Stage names: KIND_EXPERIMENT@SETTING-...; outputs under results/, figures/ and paper/.
# The WVF, NEAT and transfer stages are in pipelines/*/dvc.yaml.
# shape: {"experiments": {"and_ceiling": {"approximations": false, "axis": "optimality", "env": "fr9", "own_neat": true, "own_sampling": true}, "and_ceiling_plateau": {"approximations": false, "axis": "optimality", "env": "fr9_plateau", "own_neat": true, "own_sampling": true}, "and_optimality": {"approximations": true, "axis": "optimality", "env": "fr9", "own_neat": false, "own_sampling": false}, "and_plateau": {"approximations": true, "axis": "optimality", "env": "fr9_plateau", "own_neat": false, "own_sampling": false}, "boxman": {"approximations": false, "axis": "optimality", "env": "boxman", "own_neat": true, "own_sampling": false}, "budget_large": {"approximations": false, "axis": "sampling", "env": "fr9", "own_neat": true, "own_sampling": false}, "budget_large_plateau": {"approximations": false, "axis": "sampling", "env": "fr9_plateau", "own_neat": true, "own_sampling": false}, "budget_medium": {"approximations": false, "axis": "sampling", "env": "fr9", "own_neat": true, "own_sampling": false}, "budget_medium_plateau": {"approximations": false, "axis": "sampling", "env": "fr9_plateau", "own_neat": true, "own_sampling": false}, "budget_small": {"approximations": false, "axis": "sampling", "env": "fr9", "own_neat": true, "own_sampling": false}, "budget_small_plateau": {"approximations": false, "axis": "sampling", "env": "fr9_plateau", "own_neat": true, "own_sampling": false}, "large": {"approximations": true, "axis": "optimality", "env": "fr13", "own_neat": false, "own_sampling": false}, "nonviable": {"approximations": true, "axis": "env", "env": "fr9", "own_neat": false, "own_sampling": false}, "not_optimality": {"approximations": false, "axis": "optimality", "env": "fr9", "own_neat": false, "own_sampling": false}, "not_plateau": {"approximations": false, "axis": "optimality", "env": "fr9_plateau", "own_neat": false, "own_sampling": false}, "or_optimality": {"approximations": true, "axis": "optimality", "env": "fr9", "own_neat": false, "own_sampling": false}, "or_plateau": {"approximations": true, "axis": "optimality", "env": "fr9_plateau", "own_neat": false, "own_sampling": false}, "slip": {"approximations": true, "axis": "env", "env": "fr9", "own_neat": false, "own_sampling": false}}, "learned": ["fr13", "fr9", "fr9_plateau"], "neat": ["activation_default", "activation_mutate_rate", "activations", "aggregation_mutate_rate", "aggregations", "bias_init_stdev", "bias_mutate_power", "bias_mutate_rate", "bias_replace_rate", "compatibility_disjoint_coefficient", "compatibility_threshold", "compatibility_weight_coefficient", "conn_add_prob", "conn_delete_prob", "elitism", "enabled_mutate_rate", "episodes", "generations", "initial_connection", "max_stagnation", "min_species_size", "node_add_prob", "node_delete_prob", "num_hidden", "population", "prune_dead_nodes", "response_mutate_power", "response_mutate_rate", "sampling", "species_elitism", "survival_threshold", "value_limit", "weight_init_stdev", "weight_mutate_power", "weight_mutate_rate", "weight_replace_rate"], "own_convergence": ["fr9_plateau"], "policies": ["and_optimality", "and_plateau"]}
stages:
  code:
    cmd: exec python -m stages.code stages.boxman_convergence stages.claims stages.convergence stages.figures
      stages.fitness_curve stages.headline stages.operator stages.paper stages.pool_boxman stages.protocol_study
      stages.stats stages.symbolic stages.tabulate_boxman stages.test stages.transfer_operator stages.transfer_test
      stages.wvf stages.wvf_boxman stages.wvf_exact stages.wvf_optimal
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/evaluate.py
    - neatcomp/evolve.py
    - neatcomp/figures/__init__.py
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
    - neatcomp/paper.py
    - neatcomp/param_sources.py
    - neatcomp/provenance.py
    - neatcomp/readcheck.py
    - neatcomp/report.py
    - neatcomp/reporters.py
    - neatcomp/runfolder.py
    - neatcomp/stats.py
    - neatcomp/symbolic.py
    - neatcomp/tasks.py
    - neatcomp/transfer.py
    - neatcomp/verdicts.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/deep.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/protocol.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/boxman_convergence.py
    - stages/claims.py
    - stages/code.py
    - stages/common.py
    - stages/convergence.py
    - stages/figures.py
    - stages/fitness_curve.py
    - stages/headline.py
    - stages/labels.py
    - stages/operator.py
    - stages/paper.py
    - stages/paths.py
    - stages/pipeline.py
    - stages/pool_boxman.py
    - stages/protocol_study.py
    - stages/shape.py
    - stages/stats.py
    - stages/symbolic.py
    - stages/tabulate_boxman.py
    - stages/test.py
    - stages/transfer_operator.py
    - stages/transfer_test.py
    - stages/wvf.py
    - stages/wvf_boxman.py
    - stages/wvf_exact.py
    - stages/wvf_optimal.py
    outs:
    - results/code/stages.boxman_convergence.json
    - results/code/stages.claims.json
    - results/code/stages.convergence.json
    - results/code/stages.figures.json
    - results/code/stages.fitness_curve.json
    - results/code/stages.headline.json
    - results/code/stages.operator.json
    - results/code/stages.paper.json
    - results/code/stages.pool_boxman.json
    - results/code/stages.protocol_study.json
    - results/code/stages.stats.json
    - results/code/stages.symbolic.json
    - results/code/stages.tabulate_boxman.json
    - results/code/stages.test.json
    - results/code/stages.transfer_operator.json
    - results/code/stages.transfer_test.json
    - results/code/stages.wvf.json
    - results/code/stages.wvf_boxman.json
    - results/code/stages.wvf_exact.json
    - results/code/stages.wvf_optimal.json
  fitness_curve:
    cmd: exec python -m stages.timed fitness_curve stages.fitness_curve
    deps:
    - results/code/stages.fitness_curve.json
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
    - results/code/stages.symbolic.json
    - results/fitness_curve
    - results/wvf_optimal/${fitness_curve.env}
    - results/wvf/fr9/p1.0
    - results/operators/and_optimality/1.0
    params:
    - symbolic
    - fitness_curve.env
    - fitness_curve.composition
    - wvf.optimal_seeds
    - experiments.and_optimality.settings
    - experiments.and_optimality.runs
    - experiments.and_optimality.axis
    - experiments.and_optimality.env
    outs:
    - results/symbolic.json
    - results/timings/symbolic.json
  claims:
    cmd: exec python -m stages.timed claims stages.claims
    deps:
    - results/code/stages.claims.json
    - results/stats/and_optimality.csv
    - results/stats/and_optimality_tests.csv
    - results/stats/and_ceiling.csv
    - results/stats/and_ceiling_tests.csv
    - results/stats/and_plateau.csv
    - results/stats/and_plateau_tests.csv
    - results/stats/and_ceiling_plateau.csv
    - results/stats/and_ceiling_plateau_tests.csv
    - results/stats/not_optimality.csv
    - results/stats/not_optimality_tests.csv
    - results/stats/not_plateau.csv
    - results/stats/not_plateau_tests.csv
    - results/stats/or_optimality.csv
    - results/stats/or_optimality_tests.csv
    - results/stats/or_plateau.csv
    - results/stats/or_plateau_tests.csv
    - results/stats/large.csv
    - results/stats/large_tests.csv
    - results/stats/slip.csv
    - results/stats/slip_tests.csv
    - results/stats/nonviable.csv
    - results/stats/nonviable_tests.csv
    - results/stats/boxman.csv
    - results/stats/boxman_tests.csv
    - results/stats/transfer.csv
    - results/stats/transfer_tests.csv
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
    - results/symbolic.json
    params:
    - profile_name
    - boxman.seeds
    - verdict.margin
    outs:
    - results/claims.csv
    - results/claims.json
    - results/timings/claims.json
  headline:
    cmd: exec python -m stages.timed headline stages.headline
    deps:
    - results/code/stages.headline.json
    - results/stats/and_optimality.csv
    - results/stats/not_optimality.csv
    - results/stats/or_optimality.csv
    - results/stats/large.csv
    - results/stats/slip.csv
    - results/stats/nonviable.csv
    - results/stats/boxman.csv
    - results/stats/transfer.csv
    - results/claims.csv
    - figures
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
    - results/code/stages.paper.json
    - paper/main.tex
    - paper/refs.bib
    - constraints.txt
    - figures
    - results/stats
    - results/claims.json
    - results/convergence
    - results/symbolic.json
    - results/metrics
    - results/protocol
    - results/headline.json
    - store/claims/default.json
    params:
    - profile_name
    - envs
    - convergence
    - wvf
    - protocol_study
    - neat
    - testing
    - verdict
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
- figures/F16.png: {}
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

# neatcomp pipeline, written by `python -m stages.dvcgen` from params.yaml's experiments,
# stages/pipeline.py (figures, tables, claims) and stages/paths.py; edit those, not this file.
# Stage names: KIND_EXPERIMENT@SETTING-...; outputs under results/, figures/ and paper/.
# shape: {"experiments": {"and_optimality": {"approximations": true, "axis": "optimality", "env": "fr9", "own_neat": false}, "boxman": {"approximations": false, "axis": "optimality", "env": "boxman", "own_neat": true}, "large": {"approximations": true, "axis": "optimality", "env": "fr13", "own_neat": false}, "nonviable": {"approximations": true, "axis": "env", "env": "fr9", "own_neat": false}, "not_optimality": {"approximations": false, "axis": "optimality", "env": "fr9", "own_neat": false}, "or_optimality": {"approximations": true, "axis": "optimality", "env": "fr9", "own_neat": false}, "slip": {"approximations": true, "axis": "env", "env": "fr9", "own_neat": false}}, "learned": ["fr13", "fr9"], "neat": ["activation_default", "activation_mutate_rate", "activations", "aggregation_mutate_rate", "aggregations", "bias_init_stdev", "bias_mutate_power", "bias_mutate_rate", "bias_replace_rate", "compatibility_disjoint_coefficient", "compatibility_threshold", "compatibility_weight_coefficient", "conn_add_prob", "conn_delete_prob", "elitism", "enabled_mutate_rate", "episodes", "generations", "initial_connection", "max_stagnation", "min_species_size", "node_add_prob", "node_delete_prob", "num_hidden", "population", "prune_dead_nodes", "response_mutate_power", "response_mutate_rate", "sampling", "species_elitism", "survival_threshold", "value_limit", "weight_init_stdev", "weight_mutate_power", "weight_mutate_rate", "weight_replace_rate"], "policies": "and_optimality"}
stages:
  convergence:
    foreach:
    - fr9
    - fr13
    do:
      cmd: exec python -m stages.timed convergence@${item} stages.convergence --env ${item}
      deps:
      - neatcomp/__init__.py
      - neatcomp/config.py
      - neatcomp/envs/__init__.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/evaluate.py
      - neatcomp/hyper.py
      - neatcomp/io.py
      - neatcomp/mdp.py
      - neatcomp/neat_classes.py
      - neatcomp/operators/__init__.py
      - neatcomp/operators/fixed.py
      - neatcomp/provenance.py
      - neatcomp/runfolder.py
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/protocol.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/convergence.py
      - stages/paths.py
      - stages/shape.py
      params:
      - envs.${item}
      - convergence.seed
      - convergence.max_episodes.${item}
      - convergence.eval_every.${item}
      - wvf.learner
      - wvf.convergence
      - wvf.value_tolerance
      outs:
      - results/convergence/${item}.json
      - results/timings/convergence@${item}.json
  wvf_fr9:
    matrix:
      level: ${wvf.fr9.levels}
    cmd: exec python -m stages.timed wvf_fr9@${item.level} stages.wvf --env fr9 --level ${item.level}
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/evaluate.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/fixed.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/protocol.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/paths.py
    - stages/shape.py
    - stages/wvf.py
    - results/convergence/fr9.json
    params:
    - envs.fr9
    - wvf.fr9.seeds
    - wvf.learner
    outs:
    - results/wvf/fr9/p${item.level}
    - results/timings/wvf_fr9@${item.level}.json
  wvf_fr13:
    matrix:
      level: ${wvf.fr13.levels}
    cmd: exec python -m stages.timed wvf_fr13@${item.level} stages.wvf --env fr13 --level ${item.level}
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/evaluate.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/fixed.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/protocol.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/paths.py
    - stages/shape.py
    - stages/wvf.py
    - results/convergence/fr13.json
    params:
    - envs.fr13
    - wvf.fr13.seeds
    - wvf.learner
    outs:
    - results/wvf/fr13/p${item.level}
    - results/timings/wvf_fr13@${item.level}.json
  wvf_exact:
    foreach: ${wvf.exact}
    do:
      cmd: exec python -m stages.timed wvf_exact@${item} stages.wvf_exact --env ${item}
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
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/paths.py
      - stages/shape.py
      - stages/wvf_exact.py
      params:
      - envs.${item}
      outs:
      - results/wvf_exact/${item}.npz
      - results/timings/wvf_exact@${item}.json
  boxman_convergence:
    cmd: exec python -m stages.timed boxman_convergence stages.boxman_convergence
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
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/deep.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/boxman_convergence.py
    - stages/common.py
    - stages/paths.py
    - stages/shape.py
    params:
    - boxman.dqn
    - boxman.convergence
    outs:
    - results/convergence/boxman.json
    - results/timings/boxman_convergence.json
  wvf_boxman:
    foreach: ${boxman.levels}
    do:
      cmd: exec python -m stages.timed wvf_boxman@${item} stages.wvf_boxman --level ${item}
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
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/deep.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/paths.py
      - stages/shape.py
      - stages/wvf_boxman.py
      - results/convergence/boxman.json
      params:
      - boxman.dqn
      - boxman.seeds
      outs:
      - results/boxman/nets/p${item}
      - results/timings/wvf_boxman@${item}.json
  tabulate_boxman:
    foreach: ${boxman.levels}
    do:
      cmd: exec python -m stages.timed tabulate_boxman@${item} stages.tabulate_boxman --level ${item}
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
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/deep.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/paths.py
      - stages/shape.py
      - stages/tabulate_boxman.py
      - results/boxman/nets/p${item}
      params:
      - boxman.seeds
      outs:
      - results/wvf/boxman/p${item}
      - results/metrics/boxman_wvf_p${item}.json
      - results/timings/tabulate_boxman@${item}.json
  operator_and_optimality:
    matrix:
      setting: ${experiments.and_optimality.settings}
      composition: ${experiments.and_optimality.compositions}
      run: ${experiments.and_optimality.runs}
    cmd: exec python -m stages.timed operator_and_optimality@${item.setting}-${item.composition}-${item.run}
      stages.operator --experiment and_optimality --setting ${item.setting} --composition ${item.composition}
      --run ${item.run}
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
    - stages/operator.py
    - stages/paths.py
    - stages/shape.py
    - results/wvf/fr9/p${item.setting}/s${item.run}.npz
    params:
    - experiments.and_optimality.axis
    - experiments.and_optimality.env
    - experiments.and_optimality.fitness
    - testing.validation_episodes
    - neat
    outs:
    - results/operators/and_optimality/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_and_optimality@${item.setting}-${item.composition}-${item.run}.json
  test_and_optimality:
    foreach: ${experiments.and_optimality.settings}
    do:
      cmd: exec python -m stages.timed test_and_optimality@${item} stages.test --experiment and_optimality
        --setting ${item}
      deps:
      - neatcomp/__init__.py
      - neatcomp/config.py
      - neatcomp/envs/__init__.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/evaluate.py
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
      - neatcomp/runfolder.py
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/paths.py
      - stages/shape.py
      - stages/test.py
      - results/wvf/fr9/p${item}
      - results/operators/and_optimality/${item}
      params:
      - experiments.and_optimality.axis
      - experiments.and_optimality.env
      - experiments.and_optimality.compositions
      - experiments.and_optimality.runs
      - experiments.and_optimality.approximations
      - testing.episodes
      - experiments.and_optimality.fitness
      - neat.sampling
      - neat.episodes
      outs:
      - results/tests/and_optimality/${item}
      - results/timings/test_and_optimality@${item}.json
  operator_not_optimality:
    matrix:
      setting: ${experiments.not_optimality.settings}
      composition: ${experiments.not_optimality.compositions}
      run: ${experiments.not_optimality.runs}
    cmd: exec python -m stages.timed operator_not_optimality@${item.setting}-${item.composition}-${item.run}
      stages.operator --experiment not_optimality --setting ${item.setting} --composition ${item.composition}
      --run ${item.run}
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
    - stages/operator.py
    - stages/paths.py
    - stages/shape.py
    - results/wvf/fr9/p${item.setting}/s${item.run}.npz
    params:
    - experiments.not_optimality.axis
    - experiments.not_optimality.env
    - experiments.not_optimality.fitness
    - testing.validation_episodes
    - neat
    outs:
    - results/operators/not_optimality/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_not_optimality@${item.setting}-${item.composition}-${item.run}.json
  test_not_optimality:
    foreach: ${experiments.not_optimality.settings}
    do:
      cmd: exec python -m stages.timed test_not_optimality@${item} stages.test --experiment not_optimality
        --setting ${item}
      deps:
      - neatcomp/__init__.py
      - neatcomp/config.py
      - neatcomp/envs/__init__.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/evaluate.py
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
      - neatcomp/runfolder.py
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/paths.py
      - stages/shape.py
      - stages/test.py
      - results/wvf/fr9/p${item}
      - results/operators/not_optimality/${item}
      params:
      - experiments.not_optimality.axis
      - experiments.not_optimality.env
      - experiments.not_optimality.compositions
      - experiments.not_optimality.runs
      - experiments.not_optimality.approximations
      - testing.episodes
      outs:
      - results/tests/not_optimality/${item}
      - results/timings/test_not_optimality@${item}.json
  operator_or_optimality:
    matrix:
      setting: ${experiments.or_optimality.settings}
      composition: ${experiments.or_optimality.compositions}
      run: ${experiments.or_optimality.runs}
    cmd: exec python -m stages.timed operator_or_optimality@${item.setting}-${item.composition}-${item.run}
      stages.operator --experiment or_optimality --setting ${item.setting} --composition ${item.composition}
      --run ${item.run}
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
    - stages/operator.py
    - stages/paths.py
    - stages/shape.py
    - results/wvf/fr9/p${item.setting}/s${item.run}.npz
    params:
    - experiments.or_optimality.axis
    - experiments.or_optimality.env
    - experiments.or_optimality.fitness
    - testing.validation_episodes
    - neat
    outs:
    - results/operators/or_optimality/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_or_optimality@${item.setting}-${item.composition}-${item.run}.json
  test_or_optimality:
    foreach: ${experiments.or_optimality.settings}
    do:
      cmd: exec python -m stages.timed test_or_optimality@${item} stages.test --experiment or_optimality
        --setting ${item}
      deps:
      - neatcomp/__init__.py
      - neatcomp/config.py
      - neatcomp/envs/__init__.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/evaluate.py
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
      - neatcomp/runfolder.py
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/paths.py
      - stages/shape.py
      - stages/test.py
      - results/wvf/fr9/p${item}
      - results/operators/or_optimality/${item}
      params:
      - experiments.or_optimality.axis
      - experiments.or_optimality.env
      - experiments.or_optimality.compositions
      - experiments.or_optimality.runs
      - experiments.or_optimality.approximations
      - testing.episodes
      - experiments.or_optimality.fitness
      - neat.sampling
      - neat.episodes
      outs:
      - results/tests/or_optimality/${item}
      - results/timings/test_or_optimality@${item}.json
  operator_large:
    matrix:
      setting: ${experiments.large.settings}
      composition: ${experiments.large.compositions}
      run: ${experiments.large.runs}
    cmd: exec python -m stages.timed operator_large@${item.setting}-${item.composition}-${item.run} stages.operator
      --experiment large --setting ${item.setting} --composition ${item.composition} --run ${item.run}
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
    - stages/operator.py
    - stages/paths.py
    - stages/shape.py
    - results/wvf/fr13/p${item.setting}/s${item.run}.npz
    params:
    - experiments.large.axis
    - experiments.large.env
    - experiments.large.fitness
    - testing.validation_episodes
    - neat
    outs:
    - results/operators/large/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_large@${item.setting}-${item.composition}-${item.run}.json
  test_large:
    foreach: ${experiments.large.settings}
    do:
      cmd: exec python -m stages.timed test_large@${item} stages.test --experiment large --setting ${item}
      deps:
      - neatcomp/__init__.py
      - neatcomp/config.py
      - neatcomp/envs/__init__.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/evaluate.py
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
      - neatcomp/runfolder.py
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/paths.py
      - stages/shape.py
      - stages/test.py
      - results/wvf/fr13/p${item}
      - results/operators/large/${item}
      params:
      - experiments.large.axis
      - experiments.large.env
      - experiments.large.compositions
      - experiments.large.runs
      - experiments.large.approximations
      - testing.episodes
      - experiments.large.fitness
      - neat.sampling
      - neat.episodes
      outs:
      - results/tests/large/${item}
      - results/timings/test_large@${item}.json
  operator_slip:
    matrix:
      setting: ${experiments.slip.settings}
      composition: ${experiments.slip.compositions}
      run: ${experiments.slip.runs}
    cmd: exec python -m stages.timed operator_slip@${item.setting}-${item.composition}-${item.run} stages.operator
      --experiment slip --setting ${item.setting} --composition ${item.composition} --run ${item.run}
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
    - stages/operator.py
    - stages/paths.py
    - stages/shape.py
    - results/wvf_exact/${item.setting}.npz
    params:
    - experiments.slip.axis
    - experiments.slip.env
    - experiments.slip.fitness
    - testing.validation_episodes
    - neat
    outs:
    - results/operators/slip/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_slip@${item.setting}-${item.composition}-${item.run}.json
  test_slip:
    foreach: ${experiments.slip.settings}
    do:
      cmd: exec python -m stages.timed test_slip@${item} stages.test --experiment slip --setting ${item}
      deps:
      - neatcomp/__init__.py
      - neatcomp/config.py
      - neatcomp/envs/__init__.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/evaluate.py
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
      - neatcomp/runfolder.py
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/paths.py
      - stages/shape.py
      - stages/test.py
      - results/wvf_exact/${item}.npz
      - results/operators/slip/${item}
      params:
      - experiments.slip.axis
      - experiments.slip.env
      - experiments.slip.compositions
      - experiments.slip.runs
      - experiments.slip.approximations
      - testing.episodes
      - experiments.slip.fitness
      - neat.sampling
      - neat.episodes
      outs:
      - results/tests/slip/${item}
      - results/timings/test_slip@${item}.json
  operator_nonviable:
    matrix:
      setting: ${experiments.nonviable.settings}
      composition: ${experiments.nonviable.compositions}
      run: ${experiments.nonviable.runs}
    cmd: exec python -m stages.timed operator_nonviable@${item.setting}-${item.composition}-${item.run}
      stages.operator --experiment nonviable --setting ${item.setting} --composition ${item.composition}
      --run ${item.run}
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
    - stages/operator.py
    - stages/paths.py
    - stages/shape.py
    - results/wvf_exact/${item.setting}.npz
    params:
    - experiments.nonviable.axis
    - experiments.nonviable.env
    - experiments.nonviable.fitness
    - testing.validation_episodes
    - neat
    outs:
    - results/operators/nonviable/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_nonviable@${item.setting}-${item.composition}-${item.run}.json
  test_nonviable:
    foreach: ${experiments.nonviable.settings}
    do:
      cmd: exec python -m stages.timed test_nonviable@${item} stages.test --experiment nonviable --setting
        ${item}
      deps:
      - neatcomp/__init__.py
      - neatcomp/config.py
      - neatcomp/envs/__init__.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/evaluate.py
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
      - neatcomp/runfolder.py
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/paths.py
      - stages/shape.py
      - stages/test.py
      - results/wvf_exact/${item}.npz
      - results/operators/nonviable/${item}
      params:
      - experiments.nonviable.axis
      - experiments.nonviable.env
      - experiments.nonviable.compositions
      - experiments.nonviable.runs
      - experiments.nonviable.approximations
      - testing.episodes
      - experiments.nonviable.fitness
      - neat.sampling
      - neat.episodes
      outs:
      - results/tests/nonviable/${item}
      - results/timings/test_nonviable@${item}.json
  operator_boxman:
    matrix:
      setting: ${experiments.boxman.settings}
      composition: ${experiments.boxman.compositions}
      run: ${experiments.boxman.runs}
    cmd: exec python -m stages.timed operator_boxman@${item.setting}-${item.composition}-${item.run} stages.operator
      --experiment boxman --setting ${item.setting} --composition ${item.composition} --run ${item.run}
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
    - stages/operator.py
    - stages/paths.py
    - stages/shape.py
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
      cmd: exec python -m stages.timed test_boxman@${item} stages.test --experiment boxman --setting ${item}
      deps:
      - neatcomp/__init__.py
      - neatcomp/config.py
      - neatcomp/envs/__init__.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/evaluate.py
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
      - neatcomp/runfolder.py
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/paths.py
      - stages/shape.py
      - stages/test.py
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
      cmd: exec python -m stages.timed pool_boxman@${item} stages.pool_boxman --setting ${item}
      deps:
      - neatcomp/__init__.py
      - neatcomp/config.py
      - neatcomp/envs/__init__.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/evaluate.py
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
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/paths.py
      - stages/pool_boxman.py
      - stages/shape.py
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
  transfer_operator_boxman:
    cmd: exec python -m stages.timed transfer_operator_boxman stages.transfer_operator --kind boxman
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
    - stages/paths.py
    - stages/shape.py
    - stages/transfer_operator.py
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
    cmd: exec python -m stages.timed transfer_operator_finetune stages.transfer_operator --kind finetune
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
    - stages/paths.py
    - stages/shape.py
    - stages/transfer_operator.py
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
    cmd: exec python -m stages.timed transfer_test stages.transfer_test
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/evaluate.py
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
    - neatcomp/tasks.py
    - neatcomp/transfer.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/paths.py
    - stages/shape.py
    - stages/transfer_test.py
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
  stats:
    foreach:
    - and_optimality
    - not_optimality
    - or_optimality
    - large
    - slip
    - nonviable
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
    - results/wvf_exact/${fitness_curve.env}.npz
    params:
    - fitness_curve
    - neat.sampling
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
    - results/wvf_exact/${fitness_curve.env}.npz
    params:
    - symbolic
    - fitness_curve.env
    - fitness_curve.composition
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
    params:
    - experiments.and_optimality.settings
    - experiments.and_optimality.compositions
    - experiments.and_optimality.runs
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
    outs:
    - figures/F13.pdf
    - figures/F13.png
    - figures/F13.csv
    - results/timings/figure_F13.json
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
    - results/stats/not_optimality.csv
    - results/stats/or_optimality.csv
    - results/stats/large.csv
    - results/stats/slip.csv
    - results/stats/nonviable.csv
    - results/stats/boxman.csv
    - results/stats/boxman_pool.csv
    - results/stats/transfer.csv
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
    params:
    - profile_name
    - envs
    - convergence
    - wvf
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

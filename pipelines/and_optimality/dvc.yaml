# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  operator_and_optimality:
    wdir: ../..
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
      wdir: ../..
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
      - testing.validation_episodes
      outs:
      - results/tests/and_optimality/${item}
      - results/timings/test_and_optimality@${item}.json

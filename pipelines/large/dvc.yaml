# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  operator_large:
    wdir: ../..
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
      wdir: ../..
      cmd: exec python -m stages.timed test_large@${item} stages.test --experiment large --setting ${item}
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
      - testing.validation_episodes
      outs:
      - results/tests/large/${item}
      - results/timings/test_large@${item}.json

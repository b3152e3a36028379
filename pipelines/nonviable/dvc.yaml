# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  operator_nonviable:
    wdir: ../..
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
    - results/wvf_optimal/${item.setting}/s${item.run}.npz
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
      wdir: ../..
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
      - results/wvf_optimal/${item}
      - results/operators/nonviable/${item}
      params:
      - experiments.nonviable.axis
      - experiments.nonviable.env
      - experiments.nonviable.compositions
      - experiments.nonviable.runs
      - experiments.nonviable.approximations
      - testing.episodes
      - experiments.nonviable.fitness
      - testing.validation_episodes
      outs:
      - results/tests/nonviable/${item}
      - results/timings/test_nonviable@${item}.json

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
    - results/code/stages.operator.json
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
      - results/code/stages.test.json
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

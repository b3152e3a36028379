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
    - results/code/stages.operator.json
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
      - results/code/stages.test.json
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

# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  operator_slip:
    wdir: ../..
    matrix:
      setting: ${experiments.slip.settings}
      composition: ${experiments.slip.compositions}
      run: ${experiments.slip.runs}
    cmd: exec python -m stages.timed operator_slip@${item.setting}-${item.composition}-${item.run} stages.operator
      --experiment slip --setting ${item.setting} --composition ${item.composition} --run ${item.run}
    deps:
    - results/code/stages.operator.json
    - results/wvf_optimal/${item.setting}/s${item.run}.npz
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
      wdir: ../..
      cmd: exec python -m stages.timed test_slip@${item} stages.test --experiment slip --setting ${item}
      deps:
      - results/code/stages.test.json
      - results/wvf_optimal/${item}
      - results/operators/slip/${item}
      params:
      - experiments.slip.axis
      - experiments.slip.env
      - experiments.slip.compositions
      - experiments.slip.runs
      - experiments.slip.approximations
      - testing.episodes
      - experiments.slip.fitness
      - testing.validation_episodes
      outs:
      - results/tests/slip/${item}
      - results/timings/test_slip@${item}.json

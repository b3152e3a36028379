# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  operator_not_optimality:
    wdir: ../..
    matrix:
      setting: ${experiments.not_optimality.settings}
      composition: ${experiments.not_optimality.compositions}
      run: ${experiments.not_optimality.runs}
    cmd: exec python -m stages.timed operator_not_optimality@${item.setting}-${item.composition}-${item.run}
      stages.operator --experiment not_optimality --setting ${item.setting} --composition ${item.composition}
      --run ${item.run}
    deps:
    - results/code/stages.operator.json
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
      wdir: ../..
      cmd: exec python -m stages.timed test_not_optimality@${item} stages.test --experiment not_optimality
        --setting ${item}
      deps:
      - results/code/stages.test.json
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

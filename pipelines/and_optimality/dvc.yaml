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
    - results/code/stages.operator.json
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
      - results/code/stages.test.json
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

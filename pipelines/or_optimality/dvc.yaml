# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  operator_or_optimality:
    wdir: ../..
    matrix:
      setting: ${experiments.or_optimality.settings}
      composition: ${experiments.or_optimality.compositions}
      run: ${experiments.or_optimality.runs}
    cmd: exec python -m stages.timed operator_or_optimality@${item.setting}-${item.composition}-${item.run}
      stages.operator --experiment or_optimality --setting ${item.setting} --composition ${item.composition}
      --run ${item.run}
    deps:
    - results/code/stages.operator.json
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
      wdir: ../..
      cmd: exec python -m stages.timed test_or_optimality@${item} stages.test --experiment or_optimality
        --setting ${item}
      deps:
      - results/code/stages.test.json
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
      - testing.validation_episodes
      outs:
      - results/tests/or_optimality/${item}
      - results/timings/test_or_optimality@${item}.json

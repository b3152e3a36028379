# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  operator_and_plateau:
    wdir: ../..
    matrix:
      setting: ${experiments.and_plateau.settings}
      composition: ${experiments.and_plateau.compositions}
      run: ${experiments.and_plateau.runs}
    cmd: exec python -m stages.timed operator_and_plateau@${item.setting}-${item.composition}-${item.run}
      stages.operator --experiment and_plateau --setting ${item.setting} --composition ${item.composition}
      --run ${item.run}
    deps:
    - results/code/stages.operator.json
    - results/wvf/fr9_plateau/p${item.setting}/s${item.run}.npz
    params:
    - experiments.and_plateau.axis
    - experiments.and_plateau.env
    - experiments.and_plateau.fitness
    - testing.validation_episodes
    - neat
    outs:
    - results/operators/and_plateau/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_and_plateau@${item.setting}-${item.composition}-${item.run}.json
  test_and_plateau:
    foreach: ${experiments.and_plateau.settings}
    do:
      wdir: ../..
      cmd: exec python -m stages.timed test_and_plateau@${item} stages.test --experiment and_plateau --setting
        ${item}
      deps:
      - results/code/stages.test.json
      - results/wvf/fr9_plateau/p${item}
      - results/operators/and_plateau/${item}
      params:
      - experiments.and_plateau.axis
      - experiments.and_plateau.env
      - experiments.and_plateau.compositions
      - experiments.and_plateau.runs
      - experiments.and_plateau.approximations
      - testing.episodes
      - experiments.and_plateau.fitness
      - testing.validation_episodes
      outs:
      - results/tests/and_plateau/${item}
      - results/timings/test_and_plateau@${item}.json

# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  operator_not_plateau:
    wdir: ../..
    matrix:
      setting: ${experiments.not_plateau.settings}
      composition: ${experiments.not_plateau.compositions}
      run: ${experiments.not_plateau.runs}
    cmd: exec python -m stages.timed operator_not_plateau@${item.setting}-${item.composition}-${item.run}
      stages.operator --experiment not_plateau --setting ${item.setting} --composition ${item.composition}
      --run ${item.run}
    deps:
    - results/code/stages.operator.json
    - results/wvf/fr9_plateau/p${item.setting}/s${item.run}.npz
    params:
    - experiments.not_plateau.axis
    - experiments.not_plateau.env
    - experiments.not_plateau.fitness
    - testing.validation_episodes
    - neat
    outs:
    - results/operators/not_plateau/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_not_plateau@${item.setting}-${item.composition}-${item.run}.json
  test_not_plateau:
    foreach: ${experiments.not_plateau.settings}
    do:
      wdir: ../..
      cmd: exec python -m stages.timed test_not_plateau@${item} stages.test --experiment not_plateau --setting
        ${item}
      deps:
      - results/code/stages.test.json
      - results/wvf/fr9_plateau/p${item}
      - results/operators/not_plateau/${item}
      params:
      - experiments.not_plateau.axis
      - experiments.not_plateau.env
      - experiments.not_plateau.compositions
      - experiments.not_plateau.runs
      - experiments.not_plateau.approximations
      - testing.episodes
      outs:
      - results/tests/not_plateau/${item}
      - results/timings/test_not_plateau@${item}.json

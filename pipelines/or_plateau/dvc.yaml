# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  operator_or_plateau:
    wdir: ../..
    matrix:
      setting: ${experiments.or_plateau.settings}
      composition: ${experiments.or_plateau.compositions}
      run: ${experiments.or_plateau.runs}
    cmd: exec python -m stages.timed operator_or_plateau@${item.setting}-${item.composition}-${item.run}
      stages.operator --experiment or_plateau --setting ${item.setting} --composition ${item.composition}
      --run ${item.run}
    deps:
    - results/code/stages.operator.json
    - results/wvf/fr9_plateau/p${item.setting}/s${item.run}.npz
    params:
    - experiments.or_plateau.axis
    - experiments.or_plateau.env
    - experiments.or_plateau.fitness
    - testing.validation_episodes
    - neat
    outs:
    - results/operators/or_plateau/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_or_plateau@${item.setting}-${item.composition}-${item.run}.json
  test_or_plateau:
    foreach: ${experiments.or_plateau.settings}
    do:
      wdir: ../..
      cmd: exec python -m stages.timed test_or_plateau@${item} stages.test --experiment or_plateau --setting
        ${item}
      deps:
      - results/code/stages.test.json
      - results/wvf/fr9_plateau/p${item}
      - results/operators/or_plateau/${item}
      params:
      - experiments.or_plateau.axis
      - experiments.or_plateau.env
      - experiments.or_plateau.compositions
      - experiments.or_plateau.runs
      - experiments.or_plateau.approximations
      - testing.episodes
      - experiments.or_plateau.fitness
      - testing.validation_episodes
      outs:
      - results/tests/or_plateau/${item}
      - results/timings/test_or_plateau@${item}.json

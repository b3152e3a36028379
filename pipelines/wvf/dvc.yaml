# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  convergence:
    foreach:
      fr9:
        definition: wvf.convergence
      fr13:
        definition: wvf.convergence
      fr9_plateau:
        definition: wvf.fr9_plateau.convergence
    do:
      wdir: ../..
      cmd: exec python -m stages.timed convergence@${key} stages.convergence --env ${key}
      deps:
      - results/code/stages.convergence.json
      params:
      - envs.${key}
      - convergence.seed
      - convergence.max_episodes.${key}
      - convergence.eval_every.${key}
      - wvf.learner
      - ${item.definition}
      - wvf.value_tolerance
      outs:
      - results/convergence/${key}.json
      - results/timings/convergence@${key}.json
  wvf_fr9:
    wdir: ../..
    matrix:
      level: ${wvf.fr9.levels}
    cmd: exec python -m stages.timed wvf_fr9@${item.level} stages.wvf --env fr9 --level ${item.level}
    deps:
    - results/code/stages.wvf.json
    - results/convergence/fr9.json
    params:
    - envs.fr9
    - wvf.fr9.seeds
    - wvf.learner
    outs:
    - results/wvf/fr9/p${item.level}
    - results/timings/wvf_fr9@${item.level}.json
  wvf_fr13:
    wdir: ../..
    matrix:
      level: ${wvf.fr13.levels}
    cmd: exec python -m stages.timed wvf_fr13@${item.level} stages.wvf --env fr13 --level ${item.level}
    deps:
    - results/code/stages.wvf.json
    - results/convergence/fr13.json
    params:
    - envs.fr13
    - wvf.fr13.seeds
    - wvf.learner
    outs:
    - results/wvf/fr13/p${item.level}
    - results/timings/wvf_fr13@${item.level}.json
  wvf_fr9_plateau:
    wdir: ../..
    matrix:
      level: ${wvf.fr9_plateau.levels}
    cmd: exec python -m stages.timed wvf_fr9_plateau@${item.level} stages.wvf --env fr9_plateau --level
      ${item.level}
    deps:
    - results/code/stages.wvf.json
    - results/convergence/fr9_plateau.json
    params:
    - envs.fr9_plateau
    - wvf.fr9_plateau.seeds
    - wvf.learner
    outs:
    - results/wvf/fr9_plateau/p${item.level}
    - results/timings/wvf_fr9_plateau@${item.level}.json
  wvf_exact:
    foreach: ${wvf.exact}
    do:
      wdir: ../..
      cmd: exec python -m stages.timed wvf_exact@${item} stages.wvf_exact --env ${item}
      deps:
      - results/code/stages.wvf_exact.json
      params:
      - envs.${item}
      outs:
      - results/wvf_exact/${item}.npz
      - results/timings/wvf_exact@${item}.json
  wvf_optimal:
    foreach: ${wvf.exact}
    do:
      wdir: ../..
      cmd: exec python -m stages.timed wvf_optimal@${item} stages.wvf_optimal --env ${item}
      deps:
      - results/code/stages.wvf_optimal.json
      params:
      - envs.${item}
      - wvf.optimal_wvfs
      - wvf.optimal_seeds
      - wvf.learner
      - wvf.convergence
      - wvf.value_tolerance
      - convergence.seed
      - convergence.max_episodes.${item}
      - convergence.eval_every.${item}
      outs:
      - results/wvf_optimal/${item}
      - results/timings/wvf_optimal@${item}.json

# Tabular foundation of the pipeline: convergence counts and WVF sets per level and seed.
stages:
  convergence:
    foreach: [fr9]
    do:
      cmd: python -m stages.convergence --env ${item} --out results/convergence/${item}.json
      deps:
        - stages/convergence.py
        - neatcomp/wvf/tabular.py
        - neatcomp/wvf/defaults.py
        - neatcomp/envs
        - neatcomp/mdp.py
      params:
        - envs.${item}
        - convergence.seed
        - convergence.max_episodes.${item}
        - convergence.eval_every.${item}
      metrics:
        - results/convergence/${item}.json:
            cache: false
  wvf:
    matrix:
      env: [fr9]
      level: ${wvf.levels}
      seed: ${wvf.seeds}
    cmd: >-
      python -m stages.wvf --env ${item.env} --level ${item.level} --seed ${item.seed}
      --convergence results/convergence/${item.env}.json
      --out results/wvf/${item.env}/p${item.level}_s${item.seed}.npz
    deps:
      - stages/wvf.py
      - neatcomp/wvf/tabular.py
      - neatcomp/wvf/defaults.py
      - results/convergence/${item.env}.json
    params:
      - envs.${item.env}
    outs:
      - results/wvf/${item.env}/p${item.level}_s${item.seed}.npz

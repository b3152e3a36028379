# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  boxman_convergence:
    wdir: ../..
    cmd: exec python -m stages.timed boxman_convergence stages.boxman_convergence
    deps:
    - results/code/stages.boxman_convergence.json
    params:
    - boxman.dqn
    - boxman.convergence
    outs:
    - results/convergence/boxman.json
    - results/timings/boxman_convergence.json
  wvf_boxman:
    foreach: ${boxman.levels}
    do:
      wdir: ../..
      cmd: exec python -m stages.timed wvf_boxman@${item} stages.wvf_boxman --level ${item}
      deps:
      - results/code/stages.wvf_boxman.json
      - results/convergence/boxman.json
      params:
      - boxman.dqn
      - boxman.seeds
      outs:
      - results/boxman/nets/p${item}
      - results/timings/wvf_boxman@${item}.json
  tabulate_boxman:
    foreach: ${boxman.levels}
    do:
      wdir: ../..
      cmd: exec python -m stages.timed tabulate_boxman@${item} stages.tabulate_boxman --level ${item}
      deps:
      - results/code/stages.tabulate_boxman.json
      - results/boxman/nets/p${item}
      params:
      - boxman.seeds
      outs:
      - results/wvf/boxman/p${item}
      - results/metrics/boxman_wvf_p${item}.json
      - results/timings/tabulate_boxman@${item}.json

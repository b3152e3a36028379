# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  boxman_convergence:
    wdir: ../..
    cmd: exec python -m stages.timed boxman_convergence stages.boxman_convergence
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/deep.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/boxman_convergence.py
    - stages/common.py
    - stages/paths.py
    - stages/shape.py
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
      - neatcomp/__init__.py
      - neatcomp/config.py
      - neatcomp/envs/__init__.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/hyper.py
      - neatcomp/io.py
      - neatcomp/mdp.py
      - neatcomp/neat_classes.py
      - neatcomp/provenance.py
      - neatcomp/runfolder.py
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/deep.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/paths.py
      - stages/shape.py
      - stages/wvf_boxman.py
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
      - neatcomp/__init__.py
      - neatcomp/config.py
      - neatcomp/envs/__init__.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/hyper.py
      - neatcomp/io.py
      - neatcomp/mdp.py
      - neatcomp/neat_classes.py
      - neatcomp/provenance.py
      - neatcomp/runfolder.py
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/deep.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/paths.py
      - stages/shape.py
      - stages/tabulate_boxman.py
      - results/boxman/nets/p${item}
      params:
      - boxman.seeds
      outs:
      - results/wvf/boxman/p${item}
      - results/metrics/boxman_wvf_p${item}.json
      - results/timings/tabulate_boxman@${item}.json

# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
  convergence:
    foreach:
    - fr9
    - fr13
    do:
      wdir: ../..
      cmd: exec python -m stages.timed convergence@${item} stages.convergence --env ${item}
      deps:
      - neatcomp/__init__.py
      - neatcomp/config.py
      - neatcomp/envs/__init__.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/evaluate.py
      - neatcomp/hyper.py
      - neatcomp/io.py
      - neatcomp/mdp.py
      - neatcomp/neat_classes.py
      - neatcomp/operators/__init__.py
      - neatcomp/operators/fixed.py
      - neatcomp/provenance.py
      - neatcomp/runfolder.py
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/protocol.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/convergence.py
      - stages/paths.py
      - stages/shape.py
      params:
      - envs.${item}
      - convergence.seed
      - convergence.max_episodes.${item}
      - convergence.eval_every.${item}
      - wvf.learner
      - wvf.convergence
      - wvf.value_tolerance
      outs:
      - results/convergence/${item}.json
      - results/timings/convergence@${item}.json
  wvf_fr9:
    wdir: ../..
    matrix:
      level: ${wvf.fr9.levels}
    cmd: exec python -m stages.timed wvf_fr9@${item.level} stages.wvf --env fr9 --level ${item.level}
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/evaluate.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/fixed.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/protocol.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/paths.py
    - stages/shape.py
    - stages/wvf.py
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
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/evaluate.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/fixed.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/protocol.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/paths.py
    - stages/shape.py
    - stages/wvf.py
    - results/convergence/fr13.json
    params:
    - envs.fr13
    - wvf.fr13.seeds
    - wvf.learner
    outs:
    - results/wvf/fr13/p${item.level}
    - results/timings/wvf_fr13@${item.level}.json
  protocol_study:
    wdir: ../..
    matrix:
      learner: ${protocol_study.learners}
      definition: ${protocol_study.definitions}
    cmd: exec python -m stages.timed protocol_study@${item.learner}-${item.definition} stages.protocol_study
      --learner ${item.learner} --definition ${item.definition}
    deps:
    - neatcomp/__init__.py
    - neatcomp/config.py
    - neatcomp/envs/__init__.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/evaluate.py
    - neatcomp/hyper.py
    - neatcomp/io.py
    - neatcomp/mdp.py
    - neatcomp/neat_classes.py
    - neatcomp/operators/__init__.py
    - neatcomp/operators/fixed.py
    - neatcomp/provenance.py
    - neatcomp/runfolder.py
    - neatcomp/tasks.py
    - neatcomp/wvf/__init__.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/protocol.py
    - neatcomp/wvf/store.py
    - neatcomp/wvf/tabular.py
    - stages/__init__.py
    - stages/common.py
    - stages/paths.py
    - stages/protocol_study.py
    - stages/shape.py
    params:
    - protocol_study.env
    - protocol_study.levels
    - protocol_study.seeds
    - protocol_study.max_episodes
    - protocol_study.eval_every
    - envs.${protocol_study.env}
    - convergence.seed
    - wvf.value_tolerance
    outs:
    - results/protocol/${item.learner}-${item.definition}
    - results/timings/protocol_study@${item.learner}-${item.definition}.json
  wvf_exact:
    foreach: ${wvf.exact}
    do:
      wdir: ../..
      cmd: exec python -m stages.timed wvf_exact@${item} stages.wvf_exact --env ${item}
      deps:
      - neatcomp/__init__.py
      - neatcomp/config.py
      - neatcomp/envs/__init__.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/evaluate.py
      - neatcomp/hyper.py
      - neatcomp/io.py
      - neatcomp/mdp.py
      - neatcomp/neat_classes.py
      - neatcomp/operators/__init__.py
      - neatcomp/operators/fixed.py
      - neatcomp/provenance.py
      - neatcomp/runfolder.py
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/protocol.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/paths.py
      - stages/shape.py
      - stages/wvf_exact.py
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
      - neatcomp/__init__.py
      - neatcomp/config.py
      - neatcomp/envs/__init__.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/evaluate.py
      - neatcomp/hyper.py
      - neatcomp/io.py
      - neatcomp/mdp.py
      - neatcomp/neat_classes.py
      - neatcomp/operators/__init__.py
      - neatcomp/operators/fixed.py
      - neatcomp/provenance.py
      - neatcomp/runfolder.py
      - neatcomp/tasks.py
      - neatcomp/wvf/__init__.py
      - neatcomp/wvf/defaults.py
      - neatcomp/wvf/protocol.py
      - neatcomp/wvf/store.py
      - neatcomp/wvf/tabular.py
      - stages/__init__.py
      - stages/common.py
      - stages/paths.py
      - stages/shape.py
      - stages/wvf_optimal.py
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

# written by `python -m stages.dvcgen`, like ../../dvc.yaml; edit what it is written from, not this file.
vars:
- ../../params.yaml
stages:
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

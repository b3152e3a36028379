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
    - results/code/stages.protocol_study.json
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

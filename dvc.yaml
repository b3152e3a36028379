# neatcomp pipeline, written by scripts/gen_dvc_yaml.py (edit there). Params: params.yaml
# (= the default Hydra profile in conf/). Stage names: KIND_EXPERIMENT@SETTING-... ; outputs
# under results/, figures/ and paper/; every stage's cost under results/timings/.
stages:
  convergence:
    foreach:
    - fr9
    - fr13
    do:
      cmd: python -m stages.timed convergence@${item} stages.convergence --env ${item}
      deps:
      - stages/convergence.py
      - neatcomp/wvf/tabular.py
      - neatcomp/wvf/defaults.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/mdp.py
      params:
      - envs.${item}
      - convergence.seed
      - convergence.max_episodes.${item}
      - convergence.eval_every.${item}
      metrics:
      - results/convergence/${item}.json:
          cache: false
      outs:
      - results/timings/convergence@${item}.json
  wvf_fr9:
    matrix:
      level: ${wvf.fr9.levels}
    cmd: python -m stages.timed wvf_fr9@${item.level} stages.wvf --env fr9 --level ${item.level}
    deps:
    - stages/wvf.py
    - neatcomp/wvf/tabular.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/mdp.py
    - results/convergence/fr9.json
    params:
    - envs.fr9
    - wvf.fr9.seeds
    outs:
    - results/wvf/fr9/p${item.level}
    - results/timings/wvf_fr9@${item.level}.json
  wvf_fr13:
    matrix:
      level: ${wvf.fr13.levels}
    cmd: python -m stages.timed wvf_fr13@${item.level} stages.wvf --env fr13 --level ${item.level}
    deps:
    - stages/wvf.py
    - neatcomp/wvf/tabular.py
    - neatcomp/wvf/defaults.py
    - neatcomp/wvf/store.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/envs/grid.py
    - neatcomp/mdp.py
    - results/convergence/fr13.json
    params:
    - envs.fr13
    - wvf.fr13.seeds
    outs:
    - results/wvf/fr13/p${item.level}
    - results/timings/wvf_fr13@${item.level}.json
  wvf_exact:
    foreach: ${wvf.exact}
    do:
      cmd: python -m stages.timed wvf_exact@${item} stages.wvf_exact --env ${item}
      deps:
      - stages/wvf_exact.py
      - neatcomp/wvf/store.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/envs/grid.py
      - neatcomp/mdp.py
      params:
      - envs.${item}
      outs:
      - results/wvf_exact/${item}.npz
      - results/timings/wvf_exact@${item}.json
  boxman_convergence:
    cmd: python -m stages.timed boxman_convergence stages.boxman_convergence
    deps:
    - stages/boxman_convergence.py
    - neatcomp/envs/boxman.py
    - neatcomp/envs/grid.py
    - neatcomp/envs/fourrooms.py
    - neatcomp/mdp.py
    - neatcomp/wvf/deep.py
    - neatcomp/wvf/tabular.py
    params:
    - boxman.dqn
    - boxman.convergence
    metrics:
    - results/convergence/boxman.json:
        cache: false
    outs:
    - results/timings/boxman_convergence.json
  wvf_boxman:
    foreach: ${boxman.levels}
    do:
      cmd: python -m stages.timed wvf_boxman@${item} stages.wvf_boxman --level ${item}
      deps:
      - stages/wvf_boxman.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/grid.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/mdp.py
      - neatcomp/wvf/deep.py
      - neatcomp/wvf/tabular.py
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
      cmd: python -m stages.timed tabulate_boxman@${item} stages.tabulate_boxman --level ${item}
      deps:
      - stages/tabulate_boxman.py
      - neatcomp/wvf/store.py
      - neatcomp/envs/boxman.py
      - neatcomp/envs/grid.py
      - neatcomp/envs/fourrooms.py
      - neatcomp/mdp.py
      - neatcomp/wvf/deep.py
      - neatcomp/wvf/tabular.py
      - results/boxman/nets/p${item}
      params:
      - boxman.seeds
      outs:
      - results/wvf/boxman/p${item}
      - results/timings/tabulate_boxman@${item}.json
      metrics:
      - results/metrics/boxman_wvf_p${item}.json:
          cache: false
  operator_and_optimality:
    matrix:
      setting: ${experiments.and_optimality.settings}
      composition: ${experiments.and_optimality.compositions}
      run: ${experiments.and_optimality.runs}
    cmd: python -m stages.timed operator_and_optimality@${item.setting}-${item.composition}-${item.run}
      stages.operator --experiment and_optimality --setting ${item.setting} --composition ${item.composition}
      --run ${item.run}
    deps:
    - stages/operator.py
    - neatcomp/evolve.py
    - neatcomp/fitness.py
    - neatcomp/evaluate.py
    - neatcomp/operators
    - neatcomp/mdp.py
    - results/wvf/fr9/p${item.setting}/s${item.run}.npz
    params:
    - neat
    - testing.validation_episodes
    - experiments.and_optimality.fitness
    outs:
    - results/operators/and_optimality/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_and_optimality@${item.setting}-${item.composition}-${item.run}.json
  test_and_optimality:
    foreach: ${experiments.and_optimality.settings}
    do:
      cmd: python -m stages.timed test_and_optimality@${item} stages.test --experiment and_optimality
        --setting ${item}
      deps:
      - stages/test.py
      - neatcomp/evaluate.py
      - neatcomp/operators
      - results/wvf/fr9/p${item}
      - results/operators/and_optimality/${item}
      params:
      - testing
      - neat.episodes
      - neat.sampling
      - experiments.and_optimality
      outs:
      - results/tests/and_optimality/${item}
      - results/timings/test_and_optimality@${item}.json
  operator_not_optimality:
    matrix:
      setting: ${experiments.not_optimality.settings}
      composition: ${experiments.not_optimality.compositions}
      run: ${experiments.not_optimality.runs}
    cmd: python -m stages.timed operator_not_optimality@${item.setting}-${item.composition}-${item.run}
      stages.operator --experiment not_optimality --setting ${item.setting} --composition ${item.composition}
      --run ${item.run}
    deps:
    - stages/operator.py
    - neatcomp/evolve.py
    - neatcomp/fitness.py
    - neatcomp/evaluate.py
    - neatcomp/operators
    - neatcomp/mdp.py
    - results/wvf/fr9/p${item.setting}/s${item.run}.npz
    params:
    - neat
    - testing.validation_episodes
    - experiments.not_optimality.fitness
    outs:
    - results/operators/not_optimality/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_not_optimality@${item.setting}-${item.composition}-${item.run}.json
  test_not_optimality:
    foreach: ${experiments.not_optimality.settings}
    do:
      cmd: python -m stages.timed test_not_optimality@${item} stages.test --experiment not_optimality
        --setting ${item}
      deps:
      - stages/test.py
      - neatcomp/evaluate.py
      - neatcomp/operators
      - results/wvf/fr9/p${item}
      - results/operators/not_optimality/${item}
      params:
      - testing
      - neat.episodes
      - neat.sampling
      - experiments.not_optimality
      outs:
      - results/tests/not_optimality/${item}
      - results/timings/test_not_optimality@${item}.json
  operator_or_optimality:
    matrix:
      setting: ${experiments.or_optimality.settings}
      composition: ${experiments.or_optimality.compositions}
      run: ${experiments.or_optimality.runs}
    cmd: python -m stages.timed operator_or_optimality@${item.setting}-${item.composition}-${item.run}
      stages.operator --experiment or_optimality --setting ${item.setting} --composition ${item.composition}
      --run ${item.run}
    deps:
    - stages/operator.py
    - neatcomp/evolve.py
    - neatcomp/fitness.py
    - neatcomp/evaluate.py
    - neatcomp/operators
    - neatcomp/mdp.py
    - results/wvf/fr9/p${item.setting}/s${item.run}.npz
    params:
    - neat
    - testing.validation_episodes
    - experiments.or_optimality.fitness
    outs:
    - results/operators/or_optimality/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_or_optimality@${item.setting}-${item.composition}-${item.run}.json
  test_or_optimality:
    foreach: ${experiments.or_optimality.settings}
    do:
      cmd: python -m stages.timed test_or_optimality@${item} stages.test --experiment or_optimality --setting
        ${item}
      deps:
      - stages/test.py
      - neatcomp/evaluate.py
      - neatcomp/operators
      - results/wvf/fr9/p${item}
      - results/operators/or_optimality/${item}
      params:
      - testing
      - neat.episodes
      - neat.sampling
      - experiments.or_optimality
      outs:
      - results/tests/or_optimality/${item}
      - results/timings/test_or_optimality@${item}.json
  operator_large:
    matrix:
      setting: ${experiments.large.settings}
      composition: ${experiments.large.compositions}
      run: ${experiments.large.runs}
    cmd: python -m stages.timed operator_large@${item.setting}-${item.composition}-${item.run} stages.operator
      --experiment large --setting ${item.setting} --composition ${item.composition} --run ${item.run}
    deps:
    - stages/operator.py
    - neatcomp/evolve.py
    - neatcomp/fitness.py
    - neatcomp/evaluate.py
    - neatcomp/operators
    - neatcomp/mdp.py
    - results/wvf/fr13/p${item.setting}/s${item.run}.npz
    params:
    - neat
    - testing.validation_episodes
    - experiments.large.fitness
    outs:
    - results/operators/large/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_large@${item.setting}-${item.composition}-${item.run}.json
  test_large:
    foreach: ${experiments.large.settings}
    do:
      cmd: python -m stages.timed test_large@${item} stages.test --experiment large --setting ${item}
      deps:
      - stages/test.py
      - neatcomp/evaluate.py
      - neatcomp/operators
      - results/wvf/fr13/p${item}
      - results/operators/large/${item}
      params:
      - testing
      - neat.episodes
      - neat.sampling
      - experiments.large
      outs:
      - results/tests/large/${item}
      - results/timings/test_large@${item}.json
  operator_slip:
    matrix:
      setting: ${experiments.slip.settings}
      composition: ${experiments.slip.compositions}
      run: ${experiments.slip.runs}
    cmd: python -m stages.timed operator_slip@${item.setting}-${item.composition}-${item.run} stages.operator
      --experiment slip --setting ${item.setting} --composition ${item.composition} --run ${item.run}
    deps:
    - stages/operator.py
    - neatcomp/evolve.py
    - neatcomp/fitness.py
    - neatcomp/evaluate.py
    - neatcomp/operators
    - neatcomp/mdp.py
    - results/wvf_exact/${item.setting}.npz
    params:
    - neat
    - testing.validation_episodes
    - experiments.slip.fitness
    outs:
    - results/operators/slip/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_slip@${item.setting}-${item.composition}-${item.run}.json
  test_slip:
    foreach: ${experiments.slip.settings}
    do:
      cmd: python -m stages.timed test_slip@${item} stages.test --experiment slip --setting ${item}
      deps:
      - stages/test.py
      - neatcomp/evaluate.py
      - neatcomp/operators
      - results/wvf_exact/${item}.npz
      - results/operators/slip/${item}
      params:
      - testing
      - neat.episodes
      - neat.sampling
      - experiments.slip
      outs:
      - results/tests/slip/${item}
      - results/timings/test_slip@${item}.json
  operator_nonviable:
    matrix:
      setting: ${experiments.nonviable.settings}
      composition: ${experiments.nonviable.compositions}
      run: ${experiments.nonviable.runs}
    cmd: python -m stages.timed operator_nonviable@${item.setting}-${item.composition}-${item.run} stages.operator
      --experiment nonviable --setting ${item.setting} --composition ${item.composition} --run ${item.run}
    deps:
    - stages/operator.py
    - neatcomp/evolve.py
    - neatcomp/fitness.py
    - neatcomp/evaluate.py
    - neatcomp/operators
    - neatcomp/mdp.py
    - results/wvf_exact/${item.setting}.npz
    params:
    - neat
    - testing.validation_episodes
    - experiments.nonviable.fitness
    outs:
    - results/operators/nonviable/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_nonviable@${item.setting}-${item.composition}-${item.run}.json
  test_nonviable:
    foreach: ${experiments.nonviable.settings}
    do:
      cmd: python -m stages.timed test_nonviable@${item} stages.test --experiment nonviable --setting
        ${item}
      deps:
      - stages/test.py
      - neatcomp/evaluate.py
      - neatcomp/operators
      - results/wvf_exact/${item}.npz
      - results/operators/nonviable/${item}
      params:
      - testing
      - neat.episodes
      - neat.sampling
      - experiments.nonviable
      outs:
      - results/tests/nonviable/${item}
      - results/timings/test_nonviable@${item}.json
  operator_boxman:
    matrix:
      setting: ${experiments.boxman.settings}
      composition: ${experiments.boxman.compositions}
      run: ${experiments.boxman.runs}
    cmd: python -m stages.timed operator_boxman@${item.setting}-${item.composition}-${item.run} stages.operator
      --experiment boxman --setting ${item.setting} --composition ${item.composition} --run ${item.run}
    deps:
    - stages/operator.py
    - neatcomp/evolve.py
    - neatcomp/fitness.py
    - neatcomp/evaluate.py
    - neatcomp/operators
    - neatcomp/mdp.py
    - results/wvf/boxman/p${item.setting}/s${item.run}.npz
    params:
    - neat
    - testing.validation_episodes
    - experiments.boxman.fitness
    - experiments.boxman.neat
    outs:
    - results/operators/boxman/${item.setting}/${item.composition}/run${item.run}
    - results/timings/operator_boxman@${item.setting}-${item.composition}-${item.run}.json
  test_boxman:
    foreach: ${experiments.boxman.settings}
    do:
      cmd: python -m stages.timed test_boxman@${item} stages.test --experiment boxman --setting ${item}
      deps:
      - stages/test.py
      - neatcomp/evaluate.py
      - neatcomp/operators
      - results/wvf/boxman/p${item}
      - results/operators/boxman/${item}
      params:
      - testing
      - neat.episodes
      - neat.sampling
      - experiments.boxman
      outs:
      - results/tests/boxman/${item}
      - results/timings/test_boxman@${item}.json
  stats:
    foreach:
    - and_optimality
    - not_optimality
    - or_optimality
    - large
    - slip
    - nonviable
    - boxman
    - boxman_pool
    - transfer
    do:
      cmd: python -m stages.timed stats@${item} stages.stats --experiment ${item}
      deps:
      - stages/stats.py
      - neatcomp/stats.py
      - results/tests/${item}
      params:
      - experiments
      - transfer
      outs:
      - results/stats/${item}.csv
      - results/stats/${item}_tests.csv
      - results/timings/stats@${item}.json
      metrics:
      - results/metrics/${item}.json:
          cache: false
  pool_boxman:
    foreach: ${experiments.boxman.settings}
    do:
      cmd: python -m stages.timed pool_boxman@${item} stages.pool_boxman --setting ${item}
      deps:
      - stages/pool_boxman.py
      - neatcomp/evaluate.py
      - neatcomp/operators
      - results/wvf/boxman/p${item}
      - results/operators/boxman/${item}
      params:
      - testing
      - experiments.boxman
      outs:
      - results/tests/boxman_pool/${item}
      - results/timings/pool_boxman@${item}.json
  transfer_operator:
    foreach:
    - boxman
    - finetune
    do:
      cmd: python -m stages.timed transfer_operator@${item} stages.transfer_operator --kind ${item}
      deps:
      - stages/transfer_operator.py
      - neatcomp/evolve.py
      - neatcomp/fitness.py
      - neatcomp/evaluate.py
      - neatcomp/operators
      - neatcomp/mdp.py
      - results/wvf/boxman/p${transfer.level}
      - results/operators/${transfer.source.experiment}/${transfer.source.setting}/and
      params:
      - neat
      - testing.validation_episodes
      - transfer
      - boxman.seeds
      outs:
      - results/transfer/${item}
      - results/timings/transfer_operator@${item}.json
  transfer_test:
    cmd: python -m stages.timed transfer_test stages.transfer_test
    deps:
    - stages/transfer_test.py
    - neatcomp/evaluate.py
    - neatcomp/operators
    - neatcomp/transfer.py
    - results/wvf/boxman/p${transfer.level}
    - results/transfer
    - results/operators/${transfer.source.experiment}/${transfer.source.setting}/and
    params:
    - testing
    - transfer
    - boxman.seeds
    outs:
    - results/tests/transfer
    - results/timings/transfer_test.json
  fitness_curve:
    cmd: python -m stages.timed fitness_curve stages.fitness_curve
    deps:
    - stages/fitness_curve.py
    - neatcomp/evolve.py
    - neatcomp/fitness.py
    - neatcomp/evaluate.py
    - neatcomp/operators
    - neatcomp/mdp.py
    - results/wvf_exact/fr9.npz
    params:
    - fitness_curve
    - neat
    - testing.validation_episodes
    outs:
    - results/fitness_curve
    - results/timings/fitness_curve.json
  symbolic:
    cmd: python -m stages.timed symbolic stages.symbolic
    deps:
    - stages/symbolic.py
    - neatcomp/symbolic.py
    - results/fitness_curve
    - results/wvf_exact/fr9.npz
    params:
    - symbolic
    metrics:
    - results/symbolic.json:
        cache: false
    outs:
    - results/timings/symbolic.json
  figure_F1:
    cmd: python -m stages.timed figure_F1 stages.figures --figure F1
    deps:
    - stages/figures.py
    - neatcomp/figures
    - results/convergence/fr9.json
    params:
    - fitness_curve
    outs:
    - figures/F1.pdf
    - figures/F1.png
    - figures/F1.csv
    - results/timings/figure_F1.json
  figure_F2:
    cmd: python -m stages.timed figure_F2 stages.figures --figure F2
    deps:
    - stages/figures.py
    - neatcomp/figures
    - results/fitness_curve
    params:
    - fitness_curve
    outs:
    - figures/F2.pdf
    - figures/F2.png
    - figures/F2.csv
    - results/timings/figure_F2.json
  figure_F3:
    cmd: python -m stages.timed figure_F3 stages.figures --figure F3
    deps:
    - stages/figures.py
    - neatcomp/figures
    - results/fitness_curve
    - results/symbolic.json
    params:
    - fitness_curve
    outs:
    - figures/F3.pdf
    - figures/F3.png
    - figures/F3.csv
    - results/timings/figure_F3.json
  figure_F4:
    cmd: python -m stages.timed figure_F4 stages.figures --figure F4
    deps:
    - stages/figures.py
    - neatcomp/figures
    - results/stats/and_optimality.csv
    - results/stats/and_optimality_tests.csv
    params:
    - experiments
    outs:
    - figures/F4.pdf
    - figures/F4.png
    - figures/F4.csv
    - results/timings/figure_F4.json
  figure_F5:
    cmd: python -m stages.timed figure_F5 stages.figures --figure F5
    deps:
    - stages/figures.py
    - neatcomp/figures
    - results/operators/and_optimality
    - results/wvf/fr9
    - results/wvf_exact/fr9.npz
    params:
    - experiments
    - policies
    outs:
    - figures/F5.pdf
    - figures/F5.png
    - figures/F5.csv
    - results/timings/figure_F5.json
  figure_F6:
    cmd: python -m stages.timed figure_F6 stages.figures --figure F6
    deps:
    - stages/figures.py
    - neatcomp/figures
    - results/stats/not_optimality.csv
    - results/stats/not_optimality_tests.csv
    params:
    - experiments
    outs:
    - figures/F6.pdf
    - figures/F6.png
    - figures/F6.csv
    - results/timings/figure_F6.json
  figure_F7:
    cmd: python -m stages.timed figure_F7 stages.figures --figure F7
    deps:
    - stages/figures.py
    - neatcomp/figures
    - results/stats/or_optimality.csv
    - results/stats/or_optimality_tests.csv
    params:
    - experiments
    outs:
    - figures/F7.pdf
    - figures/F7.png
    - figures/F7.csv
    - results/timings/figure_F7.json
  figure_F8:
    cmd: python -m stages.timed figure_F8 stages.figures --figure F8
    deps:
    - stages/figures.py
    - neatcomp/figures
    - results/stats/large.csv
    - results/stats/large_tests.csv
    params:
    - experiments
    outs:
    - figures/F8.pdf
    - figures/F8.png
    - figures/F8.csv
    - results/timings/figure_F8.json
  figure_F9:
    cmd: python -m stages.timed figure_F9 stages.figures --figure F9
    deps:
    - stages/figures.py
    - neatcomp/figures
    - results/stats/slip.csv
    - results/stats/slip_tests.csv
    params:
    - experiments
    outs:
    - figures/F9.pdf
    - figures/F9.png
    - figures/F9.csv
    - results/timings/figure_F9.json
  figure_F10:
    cmd: python -m stages.timed figure_F10 stages.figures --figure F10
    deps:
    - stages/figures.py
    - neatcomp/figures
    - results/stats/nonviable.csv
    - results/stats/nonviable_tests.csv
    params:
    - experiments
    outs:
    - figures/F10.pdf
    - figures/F10.png
    - figures/F10.csv
    - results/timings/figure_F10.json
  figure_F11:
    cmd: python -m stages.timed figure_F11 stages.figures --figure F11
    deps:
    - stages/figures.py
    - neatcomp/figures
    - results/stats/boxman.csv
    - results/stats/boxman_tests.csv
    - results/stats/boxman_pool.csv
    - results/stats/boxman_pool_tests.csv
    params:
    - experiments
    - neat
    outs:
    - figures/F11.pdf
    - figures/F11.png
    - figures/F11.csv
    - results/timings/figure_F11.json
  figure_F12:
    cmd: python -m stages.timed figure_F12 stages.figures --figure F12
    deps:
    - stages/figures.py
    - neatcomp/figures
    - results/stats/transfer.csv
    - results/stats/transfer_tests.csv
    params:
    - experiments
    - transfer
    outs:
    - figures/F12.pdf
    - figures/F12.png
    - figures/F12.csv
    - results/timings/figure_F12.json
  figure_F13:
    cmd: python -m stages.timed figure_F13 stages.figures --figure F13
    deps:
    - stages/figures.py
    - neatcomp/figures
    - results/fitness_curve
    params:
    - fitness_curve
    outs:
    - figures/F13.pdf
    - figures/F13.png
    - figures/F13.csv
    - results/timings/figure_F13.json
  claims:
    cmd: python -m stages.timed claims stages.claims
    deps:
    - stages/claims.py
    - neatcomp/stats.py
    - neatcomp/symbolic.py
    - results/stats
    - results/symbolic.json
    params:
    - experiments
    outs:
    - results/claims.csv
    - results/timings/claims.json
    metrics:
    - results/claims.json:
        cache: false
  paper:
    cmd: python -m stages.paper
    deps:
    - stages/paper.py
    - neatcomp/paper.py
    - neatcomp/report.py
    - neatcomp/stats.py
    - neatcomp/symbolic.py
    - paper/main.tex
    - paper/refs.bib
    - figures
    - results/stats
    - results/claims.json
    - results/convergence
    - results/symbolic.json
    - results/metrics
    - results/timings
    params:
    - profile_name
    - envs
    - convergence
    - wvf
    - neat
    - testing
    - experiments
    - fitness_curve
    - policies
    - symbolic
    - boxman
    - transfer
    outs:
    - paper/generated
    - paper/main.pdf
plots:
- results/fitness_curve/history.csv:
    x: generation
    y:
    - mean_fitness
    - max_fitness
    title: NEAT fitness per generation (F2 data)
- results/fitness_curve/dvclive/plots/metrics:
    x: step

"""Writes dvc.yaml (run from the repository root: python scripts/gen_dvc_yaml.py); edit here,
not in dvc.yaml, so the per-experiment stage blocks stay consistent."""
import yaml

exps = {
 "and_optimality": ("optimality", "fr9", ["and"]),
 "not_optimality": ("optimality", "fr9", ["not"]),
 "or_optimality": ("optimality", "fr9", ["or"]),
 "large": ("optimality", "fr13", ["and", "or", "not"]),
 "slip": ("env", "fr9", ["and"]),
 "nonviable": ("env", "fr9", ["and", "or", "not"]),
 "boxman": ("optimality", "boxman", ["and", "or", "not"]),
}
FR_ENV = ["neatcomp/envs/fourrooms.py", "neatcomp/envs/grid.py", "neatcomp/mdp.py"]
LIB_OP = ["neatcomp/evolve.py", "neatcomp/fitness.py", "neatcomp/evaluate.py", "neatcomp/operators", "neatcomp/mdp.py"]
def blist(items, indent):
    pad = " " * indent
    return "".join(f"\n{pad}- {i}" for i in items)
out = ['''# neatcomp pipeline. Params: params.yaml (= the default Hydra profile in conf/).
# Stage names: KIND_EXPERIMENT@SETTING-... ; outputs under results/ and figures/.
stages:
  convergence:
    foreach: [fr9, fr13]
    do:
      cmd: python -m stages.convergence --env ${item}
      deps:''' + blist(["stages/convergence.py", "neatcomp/wvf/tabular.py", "neatcomp/wvf/defaults.py"] + FR_ENV, 8) + '''
      params:''' + blist(["envs.${item}", "convergence.seed", "convergence.max_episodes.${item}", "convergence.eval_every.${item}"], 8) + '''
      metrics:
        - results/convergence/${item}.json:
            cache: false
''']
for env in ["fr9", "fr13"]:
    out.append(f'''  wvf_{env}:
    matrix:
      level: ${{wvf.{env}.levels}}
    cmd: python -m stages.wvf --env {env} --level ${{item.level}}
    deps:''' + blist(["stages/wvf.py", "neatcomp/wvf/tabular.py", "neatcomp/wvf/defaults.py", "neatcomp/wvf/store.py"] + FR_ENV + [f"results/convergence/{env}.json"], 6) + f'''
    params:''' + blist([f"envs.{env}", f"wvf.{env}.seeds"], 6) + f'''
    outs:''' + blist([f"results/wvf/{env}/p${{item.level}}"], 6) + "\n")
out.append('''  wvf_exact:
    foreach: ${wvf.exact}
    do:
      cmd: python -m stages.wvf_exact --env ${item}
      deps:''' + blist(["stages/wvf_exact.py", "neatcomp/wvf/store.py"] + FR_ENV, 8) + '''
      params:''' + blist(["envs.${item}"], 8) + '''
      outs:''' + blist(["results/wvf_exact/${item}.npz"], 8) + "\n")
BOX_LIB = ["neatcomp/envs/boxman.py", "neatcomp/envs/grid.py", "neatcomp/envs/fourrooms.py",
           "neatcomp/mdp.py", "neatcomp/wvf/deep.py", "neatcomp/wvf/tabular.py"]
out.append('''  boxman_convergence:
    cmd: python -m stages.boxman_convergence
    deps:''' + blist(["stages/boxman_convergence.py"] + BOX_LIB, 6) + '''
    params:''' + blist(["boxman.dqn", "boxman.convergence"], 6) + '''
    metrics:
      - results/convergence/boxman.json:
          cache: false
  wvf_boxman:
    foreach: ${boxman.levels}
    do:
      cmd: python -m stages.wvf_boxman --level ${item}
      deps:''' + blist(["stages/wvf_boxman.py"] + BOX_LIB + ["results/convergence/boxman.json"], 8) + '''
      params:''' + blist(["boxman.dqn", "boxman.seeds"], 8) + '''
      outs:''' + blist(["results/boxman/nets/p${item}"], 8) + '''
  tabulate_boxman:
    foreach: ${boxman.levels}
    do:
      cmd: python -m stages.tabulate_boxman --level ${item}
      deps:''' + blist(["stages/tabulate_boxman.py", "neatcomp/wvf/store.py"] + BOX_LIB + ["results/boxman/nets/p${item}"], 8) + '''
      params:''' + blist(["boxman.seeds"], 8) + '''
      outs:''' + blist(["results/wvf/boxman/p${item}"], 8) + '''
      metrics:
        - results/metrics/boxman_wvf_p${item}.json:
            cache: false
''')
for name, (axis, env, _comps) in exps.items():
    wvf = f"results/wvf/{env}/p${{item.setting}}/s${{item.run}}.npz" if axis == "optimality" else "results/wvf_exact/${item.setting}.npz"
    out.append(f'''  operator_{name}:
    matrix:
      setting: ${{experiments.{name}.settings}}
      composition: ${{experiments.{name}.compositions}}
      run: ${{experiments.{name}.runs}}
    cmd: >-
      python -m stages.operator --experiment {name} --setting ${{item.setting}}
      --composition ${{item.composition}} --run ${{item.run}}
    deps:''' + blist(["stages/operator.py"] + LIB_OP + [wvf], 6) + f'''
    params:''' + blist(["neat", "testing.validation_episodes", f"experiments.{name}.fitness"]
                        + ([f"experiments.{name}.neat"] if env == "boxman" else []), 6) + f'''
    outs:''' + blist([f"results/operators/{name}/${{item.setting}}/${{item.composition}}/run${{item.run}}"], 6) + "\n")
    wvfs = f"results/wvf/{env}/p${{item}}" if axis == "optimality" else "results/wvf_exact/${item}.npz"
    out.append(f'''  test_{name}:
    foreach: ${{experiments.{name}.settings}}
    do:
      cmd: python -m stages.test --experiment {name} --setting ${{item}}
      deps:''' + blist(["stages/test.py", "neatcomp/evaluate.py", "neatcomp/operators", wvfs,
                        f"results/operators/{name}/${{item}}"], 8) + f'''
      params:''' + blist(["testing", "neat.episodes", "neat.sampling", f"experiments.{name}"], 8) + f'''
      outs:''' + blist([f"results/tests/{name}/${{item}}"], 8) + "\n")
out.append('''  stats:
    foreach: [and_optimality, not_optimality, or_optimality, large, slip, nonviable, boxman,
              boxman_pool, transfer]
    do:
      cmd: python -m stages.stats --experiment ${item}
      deps:''' + blist(["stages/stats.py", "neatcomp/stats.py", "results/tests/${item}"], 8) + '''
      params:''' + blist(["experiments", "transfer"], 8) + '''
      outs:''' + blist(["results/stats/${item}.csv", "results/stats/${item}_tests.csv"], 8) + '''
      metrics:
        - results/metrics/${item}.json:
            cache: false
''')
out.append('''  pool_boxman:
    foreach: ${experiments.boxman.settings}
    do:
      cmd: python -m stages.pool_boxman --setting ${item}
      deps:''' + blist(["stages/pool_boxman.py", "neatcomp/evaluate.py", "neatcomp/operators",
                        "results/wvf/boxman/p${item}", "results/operators/boxman/${item}"], 8) + '''
      params:''' + blist(["testing", "experiments.boxman"], 8) + '''
      outs:
        - results/tests/boxman_pool/${item}
''')
out.append('''  transfer_operator:
    foreach: [boxman, finetune]
    do:
      cmd: python -m stages.transfer_operator --kind ${item}
      deps:''' + blist(["stages/transfer_operator.py"] + LIB_OP + ["results/wvf/boxman/p${transfer.level}",
                        "results/operators/${transfer.source.experiment}/${transfer.source.setting}/and"], 8) + '''
      params:''' + blist(["neat", "testing.validation_episodes", "transfer", "boxman.seeds"], 8) + '''
      outs:
        - results/transfer/${item}
  transfer_test:
    cmd: python -m stages.transfer_test
    deps:''' + blist(["stages/transfer_test.py", "neatcomp/evaluate.py", "neatcomp/operators",
                        "neatcomp/transfer.py", "results/wvf/boxman/p${transfer.level}",
                        "results/transfer", "results/operators/${transfer.source.experiment}/${transfer.source.setting}/and"], 6) + '''
    params:''' + blist(["testing", "transfer", "boxman.seeds"], 6) + '''
    outs:
      - results/tests/transfer
''')
out.append('''  fitness_curve:
    cmd: python -m stages.fitness_curve
    deps:''' + blist(["stages/fitness_curve.py"] + LIB_OP + ["results/wvf_exact/fr9.npz"], 6) + '''
    params:''' + blist(["fitness_curve", "neat", "testing.validation_episodes"], 6) + '''
    outs:
      - results/fitness_curve
  symbolic:
    cmd: python -m stages.symbolic
    deps:''' + blist(["stages/symbolic.py", "neatcomp/symbolic.py", "results/fitness_curve", "results/wvf_exact/fr9.npz"], 6) + '''
    params:''' + blist(["symbolic"], 6) + '''
    metrics:
      - results/symbolic.json:
          cache: false
''')
FIG_DEPS = {
  "F1": ["results/convergence/fr9.json"],
  "F2": ["results/fitness_curve"],
  "F3": ["results/fitness_curve", "results/symbolic.json"],
  "F4": ["results/stats/and_optimality.csv", "results/stats/and_optimality_tests.csv"],
  "F5": ["results/operators/and_optimality", "results/wvf/fr9", "results/wvf_exact/fr9.npz"],
  "F6": ["results/stats/not_optimality.csv", "results/stats/not_optimality_tests.csv"],
  "F7": ["results/stats/or_optimality.csv", "results/stats/or_optimality_tests.csv"],
  "F8": ["results/stats/large.csv", "results/stats/large_tests.csv"],
  "F9": ["results/stats/slip.csv", "results/stats/slip_tests.csv"],
  "F10": ["results/stats/nonviable.csv", "results/stats/nonviable_tests.csv"],
  "F11": ["results/stats/boxman.csv", "results/stats/boxman_tests.csv",
          "results/stats/boxman_pool.csv", "results/stats/boxman_pool_tests.csv"],
  "F12": ["results/stats/transfer.csv", "results/stats/transfer_tests.csv"],
  "F13": ["results/fitness_curve"],
}
for fid, deps in FIG_DEPS.items():
    out.append(f'''  figure_{fid}:
    cmd: python -m stages.figures --figure {fid}
    deps:''' + blist(["stages/figures.py", "neatcomp/figures"] + deps, 6) + f'''
    params:''' + blist(["experiments", "policies"] if fid == "F5" else (["experiments", "transfer"] if fid == "F12" else (["experiments", "neat"] if fid == "F11" else (["experiments"] if fid not in ("F1", "F2", "F3", "F13") else ["fitness_curve"]))), 6) + f'''
    outs:''' + blist([f"figures/{fid}.pdf", f"figures/{fid}.png", f"figures/{fid}.csv"], 6) + "\n")
out.append('''  claims:
    cmd: python -m stages.claims
    deps:''' + blist(["stages/claims.py", "neatcomp/stats.py", "neatcomp/symbolic.py",
                        "results/stats", "results/symbolic.json"], 6) + '''
    params:
      - experiments
    outs:
      - results/claims.csv
    metrics:
      - results/claims.json:
          cache: false
''')
PARAM_SECTIONS = ["profile_name", "envs", "convergence", "wvf", "neat", "testing", "experiments",
                  "fitness_curve", "policies", "symbolic", "boxman", "transfer"]
out.append('''  paper:
    cmd: python -m stages.paper
    deps:''' + blist(["stages/paper.py", "neatcomp/paper.py", "neatcomp/report.py",
                        "neatcomp/stats.py", "neatcomp/symbolic.py", "paper/main.tex",
                        "paper/refs.bib", "figures", "results/stats", "results/claims.json",
                        "results/convergence", "results/symbolic.json", "results/metrics",
                        "results/timings"], 6) + '''
    params:''' + blist(PARAM_SECTIONS, 6) + '''
    outs:
      - paper/generated
      - paper/main.pdf
''')
out.append('''
# NEAT fitness curves (dvclive logs and history) for `dvc plots show`.
plots:
  - results/fitness_curve/history.csv:
      x: generation
      y: [mean_fitness, max_fitness]
      title: NEAT fitness per generation (F2 data)
  - results/fitness_curve/dvclive/plots/metrics:
      x: step
''')


def timed(doc):
    """Route every stage through ``stages.timed`` (its cost is recorded in
    results/timings/NAME.json, NAME as DVC spells the stage) and declare that record."""
    for stage, spec in doc["stages"].items():
        if stage == "paper":  # its cost cannot be in itself; latexmk's time is printed
            continue
        body = spec.get("do", spec)
        if "foreach" in spec:
            name = f"{stage}@${{item}}"
        elif "matrix" in spec:
            name = f"{stage}@" + "-".join(f"${{item.{k}}}" for k in spec["matrix"])
        else:
            name = stage
        assert body["cmd"].startswith("python -m stages."), body["cmd"]
        body["cmd"] = body["cmd"].replace("python -m ", f"python -m stages.timed {name} ", 1)
        body.setdefault("outs", []).append(f"results/timings/{name}.json")
    return doc


HEADER = """# neatcomp pipeline, written by scripts/gen_dvc_yaml.py (edit there). Params: params.yaml
# (= the default Hydra profile in conf/). Stage names: KIND_EXPERIMENT@SETTING-... ; outputs
# under results/, figures/ and paper/; every stage's cost under results/timings/.
"""
doc = timed(yaml.safe_load("".join(out)))
open("dvc.yaml", "w").write(HEADER + yaml.safe_dump(doc, sort_keys=False, width=100))

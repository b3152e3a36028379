"""Write the pipeline's dvc.yaml files: ``python -m stages.dvcgen`` (``--check``: exit 1 if
one is out of date).

The pipeline is one DVC project in several dvc.yaml files (:func:`shard`): the root's
``dvc.yaml`` holds the claims, the paper and what feeds them directly; ``pipelines/wvf/`` the
Four Rooms WVF sets, ``pipelines/boxman_wvf/`` the Boxman ones, ``pipelines/protocol/`` the
protocol study; ``pipelines/EXPERIMENT/dvc.yaml`` one experiment's NEAT runs and tests;
``pipelines/transfer/`` the transfer runs; ``pipelines/stats/`` the statistics tables and
``pipelines/figures/`` the figures. Each file has its own dvc.lock, so that recording one
stage (DVC re-reads and rewrites its lock file with a pure-Python round-trip YAML parser,
holding the repository's lock meanwhile) costs in proportion to its file's stages, not the
whole pipeline's. Every stage runs in the repository root (``wdir``), so that paths and
params read the same in each file; stage names stay unique over the files.

The pipeline follows from three sources and nothing else: the experiments and env configs of
params.yaml, the registry of figures and tables (stages.pipeline) and the layout
(stages.paths). DVC's own templating expands what varies with the profile: ``foreach`` over
levels, env configs and figures, ``matrix`` over (setting, composition, run). The generator
writes what templating cannot: one block per experiment (its axis decides its inputs), each
stage's code dependency (the fingerprint of every repository module its script imports,
found from the imports so that it cannot drift, written by the first stage, ``code``:
stages.code) and the exact params each stage reads.

Which params a stage reads may depend on an experiment's shape (its axis, env, own NEAT
sizes, whether it tests approximations) and on which experiments and env configs exist; a
profile may not change these (:func:`shape`), which stages check against the shape
recorded in dvc.yaml's header.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import yaml

from neatcomp.config import learned_envs, neat_hyper_keys
from stages import paths
from stages.code import STAGE as CODE_STAGE
from stages.code import code_deps
from stages.labels import label_params
from stages.pipeline import (
    FIGURES,
    POOL,
    REFERENCE_PROFILE,
    SYMBOLIC_RUNS,
    TABLES,
    TRANSFER,
    stored_claims,
)
from stages.shape import SHAPE_TAG, shape

DVC_YAML = Path("dvc.yaml")
SHARDS = Path("pipelines")
#: stage groups with a dvc.yaml of their own that are not experiments
GROUPS = ("wvf", "boxman_wvf", "protocol", "transfer", "stats", "figures")


# --- code dependencies ---------------------------------------------------------------------
# --- stages ----------------------------------------------------------------------------------
def _stage(module: str, args: str, deps=(), params=(), outs=(), metrics=(), extra_code=()):
    # exec: the stage is the process DVC starts, whatever its shell, so that it dies with DVC
    # (a DVC killed with its Dask worker by neatcomp repro leaves no stage running behind it)
    body = {"cmd": f"exec python -m stages.{module} {args}".strip(),
            "deps": [str(paths.code_fingerprint(f"stages.{module}"))]
            + [str(d) for d in (*extra_code, *deps)]}
    if params:
        body["params"] = list(params)
    if outs:
        body["outs"] = [str(o) for o in outs]
    if metrics:
        body["metrics"] = [str(m) for m in metrics]  # cached: they travel with the run-cache
    return body


def _foreach(items, body):
    return {"foreach": items, "do": body}


def _matrix(axes: dict, body):
    return {"matrix": axes, **body}


def _neat_params(params: dict, own: str | None, sampling: bool = True) -> list[str]:
    """The ``neat`` keys a NEAT run reads: all of them, or, for a run with its own sizes
    (the params key ``own``), the hyperparameters plus those sizes, and ``neat.sampling``
    where ``sampling`` (the run neither names its own nor has it from its setting)."""
    if own is None:
        return ["neat"] if sampling else [f"neat.{k}" for k in params["neat"] if k != "sampling"]
    return ["neat.sampling"] * sampling + [f"neat.{k}" for k in neat_hyper_keys(params["neat"])] \
        + [own]


def _code_stage(modules: list[str]) -> dict:
    """The stage that writes the fingerprint of each stage script's code (stages.code): it
    depends on every file any of them runs, each once."""
    files = sorted({f for m in [*modules, "stages.code"] for f in code_deps(m)})
    return {"cmd": "exec python -m stages.code " + " ".join(modules), "deps": files,
            "outs": [str(paths.code_fingerprint(m)) for m in modules]}


def stages(params: dict) -> dict:
    body = _stages(params)
    modules = sorted({spec.get("do", spec)["cmd"].split()[3] for spec in body.values()})
    return {CODE_STAGE: _code_stage(modules), **body}


def _stages(params: dict) -> dict:
    out = {}
    learned = learned_envs(params)
    # N's definition: a grid's own (the thesis protocol's return plateau) or wvf.convergence
    definition = {env: {"definition": f"wvf.{env}.convergence"
                        if "convergence" in params["wvf"][env] else "wvf.convergence"}
                  for env in learned}
    out["convergence"] = _foreach(definition, _stage(
        "convergence", "--env ${key}",
        params=["envs.${key}", "convergence.seed", "convergence.max_episodes.${key}",
                "convergence.eval_every.${key}", "wvf.learner", "${item.definition}",
                "wvf.value_tolerance"],
        outs=[paths.convergence_path("${key}")]))
    for env in learned:
        out[f"wvf_{env}"] = _matrix({"level": f"${{wvf.{env}.levels}}"}, _stage(
            "wvf", f"--env {env} --level ${{item.level}}",
            deps=[paths.convergence_path(env)],
            params=[f"envs.{env}", f"wvf.{env}.seeds", "wvf.learner"],
            outs=[paths.wvf_level_dir(env, "${item.level}")]))
    ps = "protocol_study"
    out[ps] = _matrix(
        {"learner": f"${{{ps}.learners}}", "definition": f"${{{ps}.definitions}}"},
        _stage(ps, "--learner ${item.learner} --definition ${item.definition}",
               params=[f"{ps}.{k}" for k in ("env", "levels", "seeds", "max_episodes",
                                             "eval_every")]
               + [f"envs.${{{ps}.env}}", "convergence.seed", "wvf.value_tolerance"],
               outs=[paths.protocol_dir("${item.learner}-${item.definition}")]))
    out["wvf_exact"] = _foreach("${wvf.exact}", _stage(
        "wvf_exact", "--env ${item}", params=["envs.${item}"],
        outs=[paths.exact_wvf_path("${item}")]))
    out["wvf_optimal"] = _foreach("${wvf.exact}", _stage(
        "wvf_optimal", "--env ${item}",
        params=["envs.${item}", "wvf.optimal_wvfs", "wvf.optimal_seeds", "wvf.learner",
                "wvf.convergence", "wvf.value_tolerance", "convergence.seed",
                "convergence.max_episodes.${item}", "convergence.eval_every.${item}"],
        outs=[paths.optimal_wvf_dir("${item}")]))
    out["boxman_convergence"] = _stage(
        "boxman_convergence", "", params=["boxman.dqn", "boxman.convergence"],
        outs=[paths.convergence_path("boxman")])
    out["wvf_boxman"] = _foreach("${boxman.levels}", _stage(
        "wvf_boxman", "--level ${item}", deps=[paths.convergence_path("boxman")],
        params=["boxman.dqn", "boxman.seeds"], outs=[paths.boxman_nets_dir("${item}")]))
    out["tabulate_boxman"] = _foreach("${boxman.levels}", _stage(
        "tabulate_boxman", "--level ${item}", deps=[paths.boxman_nets_dir("${item}")],
        params=["boxman.seeds"], outs=[paths.wvf_level_dir("boxman", "${item}"),
                                       paths.boxman_wvf_metrics("${item}")]))
    for name, e in params["experiments"].items():
        out.update(_experiment(params, name, e))
    box = "experiments.boxman"
    out["pool_boxman"] = _foreach(f"${{{box}.settings}}", _stage(
        "pool_boxman", "--setting ${item}",
        deps=[paths.experiment_wvfs("optimality", "boxman", "${item}"),
              paths.operator_setting_dir("boxman", "${item}")],
        params=["testing.episodes", f"{box}.axis", f"{box}.env", f"{box}.compositions",
                f"{box}.runs", f"{box}.pool"],
        outs=[paths.test_dir(POOL, "${item}")]))
    src = paths.operator_setting_dir("${transfer.source.experiment}",
                                     "${transfer.source.setting}") / "and"
    transfer_wvfs = paths.wvf_level_dir("boxman", "${transfer.level}")
    for kind in ("boxman", "finetune"):
        out[f"transfer_operator_{kind}"] = _stage(
            "transfer_operator", f"--kind {kind}",
            deps=[transfer_wvfs] + ([src] if kind == "finetune" else []),
            params=_neat_params(params, f"transfer.{kind}_neat")
            + ["testing.validation_episodes", "transfer.runs", "transfer.level", "boxman.seeds"]
            + (["transfer.source"] if kind == "finetune" else []),
            outs=[paths.transfer_root(kind)])
    out["transfer_test"] = _stage(
        "transfer_test", "",
        deps=[transfer_wvfs, paths.transfer_root("boxman"), paths.transfer_root("finetune"), src],
        params=["testing.episodes", "transfer.runs", "transfer.level", "transfer.source",
                "boxman.seeds"],
        outs=[paths.tests_root(TRANSFER)])
    out["stats"] = _foreach(list(params["experiments"]), _stage(
        "stats", "--experiment ${item}", deps=[paths.tests_root("${item}")],
        params=["experiments.${item}.settings", "experiments.${item}.runs",
                "experiments.${item}.fitness"],
        outs=[paths.stats_csv("${item}"), paths.stats_tests_csv("${item}"),
              paths.metrics_json("${item}")]))
    for view, keys in ((POOL, [f"{box}.settings", f"{box}.pool"]),
                       (TRANSFER, ["transfer.level", "transfer.runs", "boxman.seeds"])):
        out[f"stats_{view}"] = _stage(
            "stats", f"--experiment {view}", deps=[paths.tests_root(view)],
            params=keys, outs=[paths.stats_csv(view), paths.stats_tests_csv(view),
                               paths.metrics_json(view)])
    fc = paths.fitness_curve_dir()
    fc_wvfs = paths.optimal_wvf_dir("${fitness_curve.env}")
    out["fitness_curve"] = _stage(
        "fitness_curve", "", deps=[fc_wvfs],
        params=["fitness_curve", "neat.sampling", "testing.validation_episodes",
                "wvf.optimal_seeds"]
        + [f"neat.{k}" for k in neat_hyper_keys(params["neat"])], outs=[fc])
    sym_exp, sym_setting = SYMBOLIC_RUNS
    e = params["experiments"][sym_exp]
    sym_deps = ([paths.experiment_wvfs(e["axis"], e["env"], sym_setting, e.get("level")),
                 paths.operator_setting_dir(sym_exp, sym_setting)]
                if sym_setting in [str(s) for s in e["settings"]] else [])
    out["symbolic"] = _stage(
        "symbolic", "", deps=[fc, fc_wvfs] + sym_deps,
        params=["symbolic", "fitness_curve.env", "fitness_curve.composition",
                "wvf.optimal_seeds", f"experiments.{sym_exp}.settings",
                f"experiments.{sym_exp}.runs", f"experiments.{sym_exp}.axis",
                f"experiments.{sym_exp}.env"],
        outs=[paths.symbolic_json()])
    policy_exps = params["policies"]["experiments"]
    policy_names = [{"policy_experiment": e, "policy_env": params["experiments"][e]["env"],
                     "exact_env": params["experiments"][policy_exps[0]]["env"]}
                    for e in policy_exps]

    def each_policy(templates) -> list[str]:  # one per F5 experiment, each once
        return list(dict.fromkeys(str(t).format(**names) for t in templates
                                  for names in policy_names))

    for fig in FIGURES:
        deps = [p for t in fig.tables for p in (paths.stats_csv(t.name),
                                                 paths.stats_tests_csv(t.name))]
        deps += each_policy(fig.inputs)
        out[f"figure_{fig.id}"] = _stage(
            "figures", f"--figure {fig.id}", deps=deps,
            params=list(dict.fromkeys(each_policy(fig.params) + label_params(params, fig.id))),
            outs=paths.figure_files(fig.id))
    out["claims"] = _stage(
        "claims", "", deps=[p for t, _ in TABLES if t.name != POOL
                            for p in (paths.stats_csv(t.name), paths.stats_tests_csv(t.name))]
        + [paths.symbolic_json()],
        params=["profile_name", "boxman.seeds", "verdict.margin"],
        outs=[paths.claims_csv(), paths.claims_json()])
    # The headline's cpu_h adds up every stage's timing record, so it runs after every timed
    # stage but itself: the figures are downstream of all the others. (Without them a
    # parallel build could finish a figure after it, and a rerun on the same records differ.)
    out["headline"] = _stage(
        "headline", "", deps=[paths.stats_csv(f.tables[0].name) for f in FIGURES if f.headline]
        + [paths.claims_csv(), paths.FIGURES],
        params=["profile_name", "wvf.learner", "wvf.convergence", "wvf.value_tolerance"],
        outs=[paths.headline_json().with_suffix(".txt")], metrics=[paths.headline_json()])
    sections = [k for k in params if k != "execution"]
    # the paper's cost table reads every stage's timing record, so it runs last: after the
    # headline too (whose file it does not read), else a parallel run could build it before
    # the headline's record exists and a rebuild from the same results would differ
    # (and the lock file: the code provenance it prints)
    out["paper"] = _stage(
        "paper", "", extra_code=[paths.PAPER / "main.tex", paths.PAPER / "refs.bib",
                                 Path("constraints.txt")],
        deps=[paths.FIGURES, paths.RESULTS / "stats", paths.claims_json(),
              paths.RESULTS / "convergence", paths.symbolic_json(), paths.RESULTS / "metrics",
              paths.protocol_dir(), paths.headline_json(), stored_claims(REFERENCE_PROFILE)],
        params=sections, outs=[paths.PAPER / "generated", paths.PAPER / "main.pdf"])
    return out


def _experiment(params: dict, name: str, e: dict) -> dict:
    """The operator and test stages of one experiment."""
    key = f"experiments.{name}"
    own = f"{key}.neat" if "neat" in e else None
    axis, env = e["axis"], e["env"]
    # the sampling axis: every setting on the sets of one level; its setting is the sampling
    own_sampling = axis == "sampling" or "sampling" in e.get("neat", {})
    level = f"${{{key}.level}}" if axis == "sampling" else None
    located = [f"{key}.level"] if axis == "sampling" else []
    operator = _matrix(
        {"setting": f"${{{key}.settings}}", "composition": f"${{{key}.compositions}}",
         "run": f"${{{key}.runs}}"},
        _stage("operator", f"--experiment {name} --setting ${{item.setting}} "
               "--composition ${item.composition} --run ${item.run}",
               deps=[paths.experiment_wvf(axis, env, "${item.setting}", "${item.run}", level)],
               params=[f"{key}.axis", f"{key}.env", f"{key}.fitness",
                       "testing.validation_episodes"] + located
               + _neat_params(params, own, not own_sampling),
               outs=[paths.operator_dir(name, "${item.setting}", "${item.composition}",
                                        "${item.run}")]))
    reads = [f"{key}.{k}" for k in ("axis", "env", "compositions", "runs", "approximations")]
    reads += ["testing.episodes"] + located
    if e["approximations"]:  # alphas are chosen on the genomes' validation episodes
        reads += [f"{key}.fitness", "testing.validation_episodes"]
    test = _foreach(f"${{{key}.settings}}", _stage(
        "test", f"--experiment {name} --setting ${{item}}",
        deps=[paths.experiment_wvfs(axis, env, "${item}", level),
              paths.operator_setting_dir(name, "${item}")],
        params=reads, outs=[paths.test_dir(name, "${item}")]))
    return {f"operator_{name}": operator, f"test_{name}": test}


def timed(doc: dict) -> dict:
    """Route every stage but the paper through ``stages.timed``, which records its cost in
    results/timings/NAME.json (NAME as DVC spells the stage), and declare that record."""
    for stage, spec in doc.items():
        if stage in ("paper", CODE_STAGE):  # the paper's cost cannot be in itself
            continue  # (latexmk's time is printed); reading the code costs nothing
        body = spec.get("do", spec)
        if "foreach" in spec:  # a dict's items are named by their key
            name = f"{stage}@${{{'key' if isinstance(spec['foreach'], dict) else 'item'}}}"
        elif "matrix" in spec:
            name = f"{stage}@" + "-".join(f"${{item.{k}}}" for k in spec["matrix"])
        else:
            name = stage
        body["cmd"] = body["cmd"].replace("python -m ", f"python -m stages.timed {name} ", 1)
        body.setdefault("outs", []).append(str(paths.timing_path(name)))
    return doc


def plots() -> list[dict]:
    """DVC plots: every figure's PNG as an image plot, and the tidy CSVs of the figures with a
    curve as data plots, so that ``dvc plots diff`` sets two experiments side by side. The
    per-operator curves (F4, F6, F7, F9) use the template in .dvc/plots/by_operator.json: one
    colour per operator, one dash per experiment."""
    def data(fid, x, y, title, template="linear", x_label=None, y_label=None):
        spec = {"x": x, "y": y, "title": f"{fid}: {title}", "template": template}
        spec.update({k: v for k, v in (("x_label", x_label), ("y_label", y_label)) if v})
        return {str(paths.figure_base(fid).with_suffix(".csv")): spec}

    by_op = dict(template="by_operator", y="mean", y_label="mean return")
    return [
        *({str(paths.figure_base(f.id).with_suffix(".png")): {}} for f in FIGURES),
        data("F1", "episodes", "mean_return", "Q-learning episodes vs mean return"),
        data("F2", "generation", ["mean_fitness", "max_fitness"],
             "NEAT fitness per generation"),
        data("F4", "x", title="AND vs WVF optimality", x_label="optimality (%)", **by_op),
        data("F6", "x", title="NOT vs WVF optimality", x_label="optimality (%)", **by_op),
        data("F7", "x", title="OR vs WVF optimality", x_label="optimality (%)", **by_op),
        data("F9", "x", title="AND under slip", x_label="slip (%)", **by_op),
    ]


def shard(stage: str, experiments) -> Path:
    """The dvc.yaml file that holds ``stage``."""
    if stage.startswith("figure_"):
        return SHARDS / "figures" / "dvc.yaml"
    if stage.startswith("stats"):
        return SHARDS / "stats" / "dvc.yaml"
    if stage == "protocol_study":
        return SHARDS / "protocol" / "dvc.yaml"
    if stage in ("boxman_convergence", "wvf_boxman", "tabulate_boxman"):
        return SHARDS / "boxman_wvf" / "dvc.yaml"
    if stage in ("convergence", "wvf_exact") or stage.startswith("wvf_"):
        return SHARDS / "wvf" / "dvc.yaml"
    if stage.startswith("transfer_"):
        return SHARDS / "transfer" / "dvc.yaml"
    if stage == "pool_boxman":
        return SHARDS / "boxman" / "dvc.yaml"
    for name in experiments:
        if stage in (f"operator_{name}", f"test_{name}"):
            return SHARDS / name / "dvc.yaml"
    return DVC_YAML


def _in_root(body: dict) -> dict:
    """A stage of a dvc.yaml below the root, run in the root."""
    if "do" in body:
        return {**body, "do": {"wdir": "../..", **body["do"]}}
    return {"wdir": "../..", **body}


def render(params: dict) -> dict[Path, str]:
    """Every dvc.yaml of the pipeline, by path."""
    clash = sorted(set(params["experiments"]) & set(GROUPS))
    if clash:
        raise ValueError(f"experiments.{clash[0]}: the name is taken by "
                         f"{SHARDS / clash[0]}; name the experiment otherwise")
    files: dict[Path, dict] = {DVC_YAML: {}}
    for name, body in timed(stages(params)).items():
        files.setdefault(shard(name, params["experiments"]), {})[name] = body
    header = ("# neatcomp pipeline, written by `python -m stages.dvcgen` from params.yaml's "
              "experiments,\n# stages/pipeline.py (figures, tables, claims) and "
              "stages/paths.py; edit those, not this file.\n# Stage names: "
              "KIND_EXPERIMENT@SETTING-...; outputs under results/, figures/ and paper/.\n"
              "# The WVF, NEAT and transfer stages are in pipelines/*/dvc.yaml.\n"
              f"{SHAPE_TAG}{json.dumps(shape(params), sort_keys=True)}\n")
    out = {DVC_YAML: header + yaml.safe_dump(
        {"stages": files.pop(DVC_YAML), "plots": plots()}, sort_keys=False, width=100)}
    for path, group in sorted(files.items()):
        doc = {"vars": ["../../params.yaml"],
               "stages": {name: _in_root(body) for name, body in group.items()}}
        out[path] = (f"# written by `python -m stages.dvcgen`, like ../../{DVC_YAML}; edit "
                     "what it is written from, not this file.\n"
                     + yaml.safe_dump(doc, sort_keys=False, width=100))
    return out


def stale_files(texts: dict[Path, str], root: Path = Path(".")) -> list[Path]:
    """The pipeline files under ``root`` that differ from ``texts``, and any dvc.yaml under
    pipelines/ that the generator no longer writes."""
    stale = [p for p, t in texts.items()
             if not (root / p).exists() or (root / p).read_text() != t]
    stale += [p.relative_to(root) for p in sorted((root / SHARDS).glob("*/dvc.yaml"))
              if p.relative_to(root) not in texts]
    return stale


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    params = yaml.safe_load(paths.PARAMS.read_text())
    try:
        texts = render(params)
    except ValueError as err:
        print(f"stages.dvcgen: {err}", file=sys.stderr)
        return 2
    stale = stale_files(texts)
    if "--check" in argv:
        if stale:
            print(f"{stale[0]} is out of date: run python -m stages.dvcgen", file=sys.stderr)
            return 1
        return 0
    from neatcomp.io import write_atomic

    for path in stale:
        if path in texts:
            path.parent.mkdir(parents=True, exist_ok=True)
            write_atomic(path, texts[path].encode())
        else:  # an experiment that is gone: its stages go with it (its dvc.lock stays)
            path.unlink()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

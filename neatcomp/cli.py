"""``neatcomp`` command line: train WVF sets and evaluate operators outside DVC, and run the
pipeline's stages in parallel (``neatcomp repro``, the one command that knows DVC: it runs
the workspace's own ``stages.parallel``)."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np

from neatcomp.envs.fourrooms import LAYOUTS, REWARDS
from neatcomp.hyper import capped_jobs
from neatcomp.io import WorkerLost
from neatcomp.operators.registry import parse_operator
from neatcomp.wvf.defaults import (
    CONVERGENCE_DEFINITIONS,
    DEFAULT_CONVERGENCE,
    DEFAULT_LEARNER,
    LEARNERS,
    VALUE_TOLERANCE,
)
from neatcomp.wvf.store import load_with_model

ALPHA_SAMPLING, ALPHA_EPISODES = "independent", 25
"""select-alpha's training fitness when neither --sampling nor --episodes is given."""


class CLIError(Exception):
    """A user error: printed as one line, exit status 2."""


def _int_at_least(lo: int, what: str):
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            v = None
        if v is None or v < lo:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
        return v
    return parse


_positive_int = _int_at_least(1, "a positive integer")
_nonnegative_int = _int_at_least(0, "an integer >= 0")
_seed = _int_at_least(0, "a seed, an integer >= 0")


def _positive_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        v = float("nan")
    if not v > 0 or v == float("inf"):
        raise argparse.ArgumentTypeError(f"expected a number > 0, got {text!r}")
    return v


def _optimality(text: str) -> float:
    try:
        v = float(text)
    except ValueError as err:
        raise argparse.ArgumentTypeError(f"expected a fraction in (0, 1], got {text!r}") from err
    if not 0.0 < v <= 1.0:
        raise argparse.ArgumentTypeError(f"expected a fraction in (0, 1], got {text!r}")
    return v


def _slip(text: str) -> float:
    try:
        v = float(text)
    except ValueError as err:
        raise argparse.ArgumentTypeError(f"expected a number in [0, 1), got {text!r}") from err
    if not 0.0 <= v < 1.0:
        raise argparse.ArgumentTypeError(f"slip must be in [0, 1), got {text!r}")
    return v


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="neatcomp", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    tw = sub.add_parser("train-wvf", help="train a WVF set at an optimality level (tabular "
                        "Q-learning in Four Rooms, a DQN from pixels in Boxman)")
    tw.add_argument("--env", choices=["fourrooms", "boxman"], default="fourrooms")
    tw.add_argument("--layout", choices=sorted(LAYOUTS), default=None,
                    help="Four Rooms (default 9x9)")
    tw.add_argument("--reward", choices=sorted(REWARDS), default=None,
                    help="Four Rooms (default standard)")
    tw.add_argument("--slip", type=_slip, default=None, help="Four Rooms (default 0)")
    tw.add_argument("--optimality", type=_optimality, default=1.0,
                    help="fraction p of the convergence count N to train for (round(p*N))")
    tw.add_argument("--seed", type=_seed, default=0)
    tw.add_argument("--out", required=True, help="output .npz")
    tw.add_argument("--convergence-episodes", type=_positive_int, default=None,
                    help="Four Rooms: use this N instead of measuring it")
    tw.add_argument("--convergence-seed", type=_seed, default=0)
    tw.add_argument("--learner", choices=sorted(LEARNERS), default=None,
                    help="Four Rooms: the WVF learner scheme (neatcomp.wvf.defaults.LEARNERS; "
                         "reference: the public reference code's, alpha 1 and epsilon 1; "
                         f"default {DEFAULT_LEARNER})")
    tw.add_argument("--convergence", choices=list(CONVERGENCE_DEFINITIONS), default=None,
                    help="Four Rooms: what N counts: every base task's greedy policy optimal "
                         "(policy), the fixed AND/OR/NOT optimal on every composition and "
                         "start (composition), or |Q - Q*| below --value-tolerance (values); "
                         f"default {DEFAULT_CONVERGENCE}; under slip always policy (as the "
                         "pipeline's optimal sets)")
    tw.add_argument("--value-tolerance", type=_positive_float, default=None,
                    help=f"Four Rooms, --convergence values: the bound on |Q - Q*| "
                         f"(default {VALUE_TOLERANCE})")
    tw.add_argument("--max-episodes", type=_positive_int, default=None,
                    help="Four Rooms: budget of the convergence measurement (default: "
                         "neatcomp.wvf.defaults.CONVERGENCE_BUDGETS, 10000 on 9x9)")
    tw.add_argument("--eval-every", type=_positive_int, default=None,
                    help="checkpoint spacing of the convergence measurement (default 50; 500 "
                         "on 13x13; 1000 steps in Boxman)")
    tw.add_argument("--convergence-steps", type=_positive_int, default=None,
                    help="Boxman: use this N (environment steps) instead of measuring it")
    tw.add_argument("--max-steps", type=_positive_int, default=None,
                    help="Boxman: budget of the convergence measurement in steps (default "
                         "40000)")
    tw.add_argument("--dqn-params", default=None,
                    help="Boxman: JSON file of DQN hyperparameters (keys of DQNConfig)")
    tw.add_argument("--checkpoint-dir", default=None,
                    help="Boxman: folder for the network checkpoint (default: beside --out)")
    tw.add_argument("--no-progress", action="store_true")

    lo = sub.add_parser("learn-operator", help="evolve a NEAT operator on a WVF set")
    lo.add_argument("--wvf", required=True)
    lo.add_argument("--composition", choices=["and", "or", "not"], required=True)
    lo.add_argument("--fitness", choices=["return", "success"], default="return")
    lo.add_argument("--sampling", choices=["independent", "shared", "exact"],
                    default="independent")
    lo.add_argument("--generations", type=_positive_int, required=True)
    lo.add_argument("--population", type=int, required=True)
    lo.add_argument("--episodes", type=_positive_int, required=True,
                    help="evaluation episodes per fitness evaluation")
    lo.add_argument("--seed", type=_seed, default=0)
    lo.add_argument("--n-jobs", type=_positive_int, default=1,
                    help="worker processes for fitness (at most the machine's cores)")
    lo.add_argument("--checkpoint-every", type=_nonnegative_int, default=0,
                    help="write a checkpoint every k generations (0: never); a rerun resumes")
    lo.add_argument("--validation-episodes", type=_positive_int, default=1000)
    lo.add_argument("--neat-params", default=None,
                    help="JSON file of further NEAT params (keys of neatcomp.evolve.NEATParams)")
    lo.add_argument("--no-progress", action="store_true")
    lo.add_argument("--out", required=True, help="run folder")

    sa = sub.add_parser("select-alpha", help="choose an approximation's alpha on the grid "
                        "[-20, 20] \\ {0} (step 0.5) by the NEAT training fitness, or on "
                        "validation episodes")
    sa.add_argument("--wvf", required=True)
    sa.add_argument("--composition", choices=["and", "or"], required=True)
    sa.add_argument("--approximation", choices=["boltzmann", "logsumexp", "mellowmax"],
                    required=True)
    sa.add_argument("--fitness", choices=["return", "success"], default="return")
    sa.add_argument("--sampling", choices=["independent", "shared", "exact"], default=None,
                    help=f"the training fitness' sampling (default {ALPHA_SAMPLING})")
    sa.add_argument("--episodes", type=_positive_int, default=None,
                    help=f"the training fitness' episodes per genome (default {ALPHA_EPISODES})")
    sa.add_argument("--validation-episodes", type=_positive_int, default=None,
                    help="choose alpha instead on this many validation episodes of --seed, "
                         "as the pipeline's testing stage does (the episodes a run's genomes "
                         "are chosen on)")
    sa.add_argument("--seed", type=_seed, default=0)
    sa.add_argument("--json", action="store_true")

    ev = sub.add_parser("evaluate", help="test an operator on a WVF set")
    ev.add_argument("--wvf", required=True)
    ev.add_argument("--composition", choices=["and", "or", "not"], required=True)
    ev.add_argument("--operator", default="fixed",
                    help="fixed | boltzmann:ALPHA | logsumexp:ALPHA | mellowmax:ALPHA | a "
                         "learn-operator run folder")
    ev.add_argument("--episodes", type=_positive_int, default=10_000)
    ev.add_argument("--seed", type=_seed, default=1,
                    help="the test episodes of this seed: those the testing phase gives run "
                         "SEED")
    ev.add_argument("--json", action="store_true", help="print one JSON object")

    cl = sub.add_parser("claims", help="the claims against a run's results: per claim and "
                                        "setting its verdict (reproduced, contradicted, "
                                        "inconclusive, untestable), why, and the thesis "
                                        "test's verdict")
    cl.add_argument("--results", default="results", metavar="DIR",
                    help="the results folder with claims.csv (default: results)")
    cl.add_argument("--compare", default=None, metavar="DIR2",
                    help="a second results folder, set side by side with the first")

    rp = sub.add_parser("repro", help="run the pipeline's stale stages in parallel on Dask "
                                      "distributed (in the workspace's root)")
    rp.add_argument("targets", nargs="*", help="stages to bring up to date (default: all)")
    rp.add_argument("--workers", type=_positive_int, default=None,
                    help="local cluster: worker processes, one stage each (default: the "
                         "machine's cores)")
    rp.add_argument("--scheduler", default=None, metavar="ADDRESS",
                    help="a running Dask scheduler (tcp://HOST:PORT) whose workers share this "
                         "workspace; each needs the resource stage=1")
    rp.add_argument("--remote", default=None, metavar="NAME",
                    help="with --scheduler: the workers run in clones of their own and share "
                         "only this DVC remote (run-cache pushed and pulled)")
    rp.add_argument("--profile", default=None,
                    help="compose this profile into params.yaml first (conf/profile/NAME.yaml)"
                         " as `dvc exp run -S profile=NAME` does, and record the run as an "
                         "experiment (`dvc exp save`)")
    ex = sub.add_parser("exp", help="`dvc exp run -S KEY=VALUE` at the speed of `neatcomp "
                                    "repro`: compose the params, run the stale stages in "
                                    "parallel, record an experiment (`dvc exp save`)")
    ex.add_argument("action", choices=["run"])
    ex.add_argument("-S", "--set-param", action="append", default=[], metavar="KEY=VALUE",
                    dest="overrides",
                    help="a Hydra override of params.yaml, as for `dvc exp run -S` (e.g. "
                         "profile=smoke, neat.population=50); repeatable")
    ex.add_argument("-n", "--name", default=None,
                    help="the experiment's name (default: one DVC draws)")
    ex.add_argument("--workers", type=_positive_int, default=None,
                    help="local cluster: worker processes, one stage each (default: the "
                         "machine's cores)")
    st = sub.add_parser("store", help="a profile's results stored with the repository "
                                      "(store/): save, restore, check, re-record")
    st.add_argument("action", choices=["save", "claims", "restore", "check", "rerecord"],
                    help="save: push this workspace's run of PROFILE to the store; claims: "
                         "store only its claims (store/claims/PROFILE.json, which papers set "
                         "beside their own); restore: "
                         "put the stored results into this workspace (add --build to build "
                         "what they feed, never a NEAT or WVF stage); check: what is stored "
                         "and current, figure by figure; rerecord: after a code change, "
                         "rerun a sample of the stale stored stages and, if every output is "
                         "the same, re-record them all")
    st.add_argument("profile", help="the profile (conf/profile/NAME.yaml), e.g. paper")
    st.add_argument("--store", default=None, metavar="DIR",
                    help="the records' folder (default: the workspace's store/)")
    st.add_argument("--build", action="store_true",
                    help="restore: then run what the stored stages feed (figures, "
                         "statistics, the paper) as `neatcomp repro --profile PROFILE`, "
                         "only if no NEAT or WVF stage would run")
    st.add_argument("--per-kind", type=_positive_int, default=1,
                    help="rerecord: how many stale stages of each stage kind are rerun, the "
                         "cheapest (default 1)")
    st.add_argument("--workers", type=_positive_int, default=None,
                    help="rerecord: stages rerun at once (default: the machine's cores)")
    st.add_argument("--rebuild", action="append", default=[], metavar="KIND",
                    help="rerecord: a stage kind whose outputs the change is meant to alter "
                         "(e.g. paper): its stale stages and what follows them are rerun and "
                         "stored anew, after the sample of the others is proven the same; "
                         "never a NEAT or WVF kind (repeatable)")
    return parser


def _workspace(command: str) -> Path:
    root = Path.cwd()
    if not (root / "dvc.yaml").exists() or not (root / "stages" / "parallel.py").exists():
        raise CLIError(f"{root}: not a neatcomp workspace (no dvc.yaml and stages/); run "
                       f"`neatcomp {command}` in the repository's root")
    sys.path.insert(0, str(root))
    return root


def _idle(root: Path, command: str) -> None:
    """Refuse a workspace where DVC commands still run (another ``neatcomp repro``, a batch):
    one line naming a holder, before anything in it changes, in place of DVC's lock error
    midway through the run."""
    from stages.parallel import busy

    if holders := busy(root):
        raise CLIError(f"{root} is busy: {len(holders)} DVC commands run there (PID "
                       f"{holders[0]}); run `neatcomp {command}` once they end")


def cmd_store(args) -> int:
    if args.rebuild and args.action != "rerecord":
        raise CLIError(f"--rebuild: only for `store rerecord`, not `store {args.action}`")
    root = _workspace("store")
    from stages import store

    if args.action in ("restore", "rerecord"):
        _idle(root, f"store {args.action}")

    try:
        if args.action == "save":
            store.save(root, args.profile, args.store)
            return 0
        if args.action == "claims":
            store.save_claims(root, args.profile, args.store)
            return 0
        if args.action == "rerecord":
            return store.rerecord(root, args.profile, args.per_kind, args.store,
                                  workers=args.workers, rebuild=tuple(args.rebuild))
        if args.action == "check":
            print(store.summary(store.check_profile(root, args.profile, args.store),
                                args.profile))
            return 0
        report = store.restore(root, args.profile, args.store)
    except store.StoreError as err:
        raise CLIError(str(err)) from err
    if not args.build:
        return 1 if report.corrupt else 0  # the store is damaged (and maybe not restored)
    todo = sorted(s for s, state in report.state.items() if state != "stored")
    costly = [s for s in todo if store.costly(s)]
    if costly:
        print(f"neatcomp store: not built: {len(costly)} NEAT or WVF stages of the "
              f"{args.profile} profile are not stored (e.g. {costly[0]}); "
              f"`neatcomp repro --profile {args.profile}` computes them", file=sys.stderr)
        return 1
    from stages.parallel import repro

    status = repro(root, [], record=True, label=f"profile={args.profile}")
    if status == 0 and report.corrupt:
        n = len(report.corrupt)
        print(f"neatcomp store: recomputed what {n} corrupt stored file{'s' * (n != 1)} held; "
              "the store is as it was (`neatcomp store save` replaces them)")
    return status


def _validate(root: Path, overrides: list[str]) -> None:
    """Refuse, before anything is written, overrides that are not KEY=VALUE or that compose
    params the project's schema refuses."""
    from neatcomp.config import ParamsError
    from stages.compose import compose, params_text

    for o in overrides:
        if "=" not in o.lstrip("~") or ":" in o.partition("=")[0]:
            raise CLIError(f"-S {o!r}: expected KEY=VALUE (a Hydra override of params.yaml, "
                           "e.g. profile=smoke)")
    try:
        params_text(compose(overrides, root / "conf"))
    except ParamsError as err:
        raise CLIError(f"params: {err}") from err


def cmd_repro(args) -> int:
    root = _workspace("repro")
    _idle(root, "repro")
    if args.profile is not None:
        from stages.experiment import write_params

        _validate(root, [f"profile={args.profile}"])
        write_params(root, [f"profile={args.profile}"])
    from stages.parallel import repro

    return repro(root, args.targets, workers=args.workers, scheduler=args.scheduler,
                 remote=args.remote, record=args.profile is not None,
                 label=f"profile={args.profile}" if args.profile else "")


def cmd_exp(args) -> int:
    root = _workspace("exp run")
    _idle(root, "exp run")
    _validate(root, args.overrides)
    from stages.experiment import exp_run

    return exp_run(root, args.overrides, name=args.name, workers=args.workers)


CLAIMS_COLUMNS = ("claim", "ours", "figure", "statement", "setting", "operator", "kind",
                  "verdict", "reason", "thesis_verdict", "mean_alt", "mean_ref", "diff",
                  "diff_ci_lo", "diff_ci_hi", "p")
"""What ``neatcomp claims`` reads of a claims table (the claims stage writes them)."""


def _claims_table(folder: str):
    import pandas as pd

    path = Path(folder) / "claims.csv"
    if not path.is_file():
        raise CLIError(f"{folder}: no claims.csv there; run the pipeline first (neatcomp "
                       "repro), or name a results folder that has one")
    try:
        df = pd.read_csv(path, dtype={"setting": str})
    except (pd.errors.ParserError, UnicodeDecodeError) as err:
        raise CLIError(f"{path}: not a claims table ({err})") from err
    if "verdict" in df.columns and "reason" not in df.columns and "mean_fixed" in df.columns:
        raise CLIError(f"{path}: a claims table written before the four outcomes; rebuild "
                       "it with `dvc repro claims` (or `neatcomp repro`)")
    missing = set(CLAIMS_COLUMNS) - set(df.columns)
    if missing:
        raise CLIError(f"{path}: not a claims table (no column {sorted(missing)[0]!r})")
    return df


def cmd_claims(args) -> int:
    from neatcomp.terminal import claims_lines, compare_lines

    table = _claims_table(args.results)
    if args.compare is None:
        lines = claims_lines(table)
    else:
        lines = compare_lines(table, _claims_table(args.compare),
                              (args.results, args.compare))
    try:
        print("\n".join(lines), flush=True)
    except BrokenPipeError:  # a pager or head that stopped reading
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    return 0


#: train-wvf's flags of one env only, with their defaults there
FOURROOMS_FLAGS = {"layout": "9x9", "reward": "standard", "slip": 0.0,
                   "learner": DEFAULT_LEARNER, "convergence": DEFAULT_CONVERGENCE,
                   "value_tolerance": None, "max_episodes": None, "convergence_episodes": None}
BOXMAN_FLAGS = {"convergence_steps": None, "max_steps": 40_000, "dqn_params": None,
                "checkpoint_dir": None}


def _flag(key: str) -> str:
    return "--" + key.replace("_", "-")


def _env_flags(args) -> None:
    """Refuse train-wvf's flags that would do nothing (those of the other env, and
    --value-tolerance without --convergence values); give the others their defaults."""
    mine, other, who = ((FOURROOMS_FLAGS, BOXMAN_FLAGS, "Boxman") if args.env == "fourrooms"
                        else (BOXMAN_FLAGS, FOURROOMS_FLAGS, "Four Rooms"))
    given = [_flag(k) for k in other if getattr(args, k) is not None]
    if given:
        raise CLIError(f"{', '.join(given)}: {who} only, not for --env {args.env}")
    for key, default in mine.items():
        if getattr(args, key) is None:
            setattr(args, key, default)
    if args.env == "fourrooms":
        if args.value_tolerance is not None and args.convergence != "values":
            raise CLIError("--value-tolerance: bounds |Q - Q*| for --convergence values only, "
                           f"not {args.convergence}")
        args.value_tolerance = args.value_tolerance or VALUE_TOLERANCE


def _out_path(path: str, flag: str, kind: str) -> Path:
    """An output path (``kind`` "file" or "folder") that can be written, checked before any
    work: not a folder where a file goes (or the reverse), and the nearest existing folder
    on its way writable."""
    out = Path(os.path.abspath(path))
    if kind == "file" and out.is_dir():
        raise CLIError(f"{flag} {path}: is a folder; give the path of a file")
    if kind == "folder" and out.exists() and not out.is_dir():
        raise CLIError(f"{flag} {path}: is a file; give a folder")
    start = out if kind == "folder" else out.parent
    existing = next(p for p in (start, *start.parents) if p.exists())
    if not existing.is_dir() or not os.access(existing, os.W_OK | os.X_OK):
        raise CLIError(f"{flag} {path}: {existing} is not a writable folder")
    return out


def cmd_train_wvf(args) -> dict:
    _env_flags(args)
    _out_path(args.out, "--out", "file")
    if args.env == "boxman":
        if args.checkpoint_dir is not None:
            _out_path(args.checkpoint_dir, "--checkpoint-dir", "folder")
        return cmd_train_wvf_boxman(args)
    from neatcomp.envs import make_env
    from neatcomp.wvf.defaults import CONVERGENCE_BUDGETS
    from neatcomp.wvf.protocol import convergence_count, definition_under, train_at_optimality

    env = make_env({"env": args.env, "layout": args.layout, "reward": args.reward,
                    "slip": args.slip})
    budget, every = CONVERGENCE_BUDGETS[args.layout]
    n = args.convergence_episodes
    if n is None:
        definition = definition_under(args.convergence, args.slip)
        conv = convergence_count(env, args.max_episodes or budget, args.eval_every or every,
                                 args.convergence_seed, args.learner, definition,
                                 args.value_tolerance)
        if conv.n < 0:
            raise CLIError(f"convergence: N ({definition} convergence) was not reached "
                           "within the budget; raise --max-episodes")
        n = conv.n
    wvf = train_at_optimality(env, args.optimality, n, args.seed, args.learner)
    wvf.save(args.out)
    q = wvf.meta["quality"]
    nb = len(wvf.base)
    return {"out": args.out, "convergence_episodes": int(n), "episodes": wvf.meta["episodes"],
            "mean_quality": float(np.mean(q["quality"][:nb]))}


def cmd_train_wvf_boxman(args) -> dict:
    from neatcomp.envs.boxman import BoxmanEnv, base_desired
    from neatcomp.mdp import tabular_model
    from neatcomp.wvf import deep

    try:
        config = deep.DQNConfig.from_dict(
            json.loads(Path(args.dqn_params).read_text()) if args.dqn_params else
            {"multitask": True})
    except (OSError, TypeError, ValueError) as err:
        raise CLIError(f"--dqn-params: {err}") from err
    env = BoxmanEnv()
    model = tabular_model(env)
    images = deep.render_table(env)
    n = args.convergence_steps
    if n is None:
        conv = deep.measure_deep_convergence(model, images, base_desired(), args.max_steps,
                                             args.eval_every or 1000, args.convergence_seed,
                                             config, progress=not args.no_progress)
        if conv.n < 0:
            raise CLIError("convergence: some base task did not converge within the budget; "
                           "raise --max-steps")
        n = conv.n
    steps = max(1, round(args.optimality * n))
    ckpt, _ = deep.train_deep_networks(model, images, deep.set_desired(base_desired()), steps,
                                       args.seed, config, progress=not args.no_progress)
    ckpt["optimality"], ckpt["convergence_steps"] = args.optimality, int(n)
    out = Path(args.out)
    ckpt_path = Path(args.checkpoint_dir or out.parent) / f"{out.stem}.pt"
    sha = deep.save_checkpoint(ckpt, ckpt_path)
    wvf = deep.tabulate_checkpoint(model, images, ckpt, sha, extra_meta={
        "env": env.config(), "optimality": args.optimality, "convergence_steps": int(n)})
    wvf.save(out)
    q = wvf.meta["quality"]["quality"]
    return {"out": str(out), "checkpoint": str(ckpt_path), "convergence_steps": int(n),
            "steps": steps, "mean_quality": float(np.mean(q[:5]))}


def cmd_learn_operator(args) -> dict:
    from neatcomp.evolve import NEATParams, learn_operator

    _out_path(args.out, "--out", "folder")
    extra = {}
    if args.neat_params:
        try:
            extra = json.loads(Path(args.neat_params).read_text())
        except (OSError, json.JSONDecodeError) as err:
            raise CLIError(f"--neat-params: cannot read {args.neat_params}: {err}") from err
        if not isinstance(extra, dict):
            raise CLIError(f"--neat-params: {args.neat_params}: not a JSON object of NEAT "
                           "params")
        clash = [k for k in ("population", "generations") if k in extra]
        if clash:
            verb, it = ("set", "them") if len(clash) > 1 else ("sets", "it")
            raise CLIError(f"--neat-params: {args.neat_params} sets {' and '.join(clash)}; "
                           f"{' and '.join(_flag(k) for k in clash)} {verb} {it} on the "
                           f"command line: leave {it} out of the file")
    params = NEATParams.from_dict({**extra, "population": args.population,
                                   "generations": args.generations})
    wvf, model = load_with_model(args.wvf)
    meta = {"wvf": str(args.wvf), "env": wvf.meta.get("env")}
    summary = learn_operator(wvf, model, args.composition, params, args.seed, Path(args.out),
                             episodes=args.episodes, fitness=args.fitness,
                             sampling=args.sampling, n_jobs=capped_jobs(args.n_jobs, "--n-jobs"),
                             checkpoint_every=args.checkpoint_every,
                             validation_episodes=args.validation_episodes,
                             progress=not args.no_progress, meta=meta)
    return {"out": str(args.out), "already_complete": summary.get("already_complete", False),
            "best_fitness": summary["best_fitness"],
            "selected": summary["selected"], "wall_seconds": summary["wall_seconds"],
            "eval_seconds": summary["eval_seconds"], "neat_seconds": summary["neat_seconds"]}


def cmd_select_alpha(args) -> dict:
    from neatcomp.fitness import OperatorProblem
    from neatcomp.operators.approx import alpha_grid, select_alpha, select_alpha_on_validation

    if args.validation_episodes is not None and (args.sampling or args.episodes):
        raise CLIError("--validation-episodes: chooses on validation episodes; --sampling and "
                       "--episodes set the training fitness, give one or the other")
    wvf, model = load_with_model(args.wvf)
    comps = wvf.compositions(args.composition)
    if args.validation_episodes is not None:
        best, scores = select_alpha_on_validation(model, wvf.q, comps, wvf.bounds,
                                                  args.approximation, args.validation_episodes,
                                                  args.seed, args.fitness)
    else:
        problem = OperatorProblem(model, wvf.q, comps, wvf.bounds, args.composition,
                                  fitness=args.fitness, sampling=args.sampling or ALPHA_SAMPLING,
                                  episodes=args.episodes or ALPHA_EPISODES, seed=args.seed)
        best, scores = select_alpha(problem, args.approximation)
    return {"approximation": args.approximation, "alpha": best,
            "operator": f"{args.approximation}:{best:g}", "fitness": float(scores.max()),
            "grid": alpha_grid().tolist(), "scores": scores.tolist()}


def cmd_evaluate(args) -> dict:
    from neatcomp.evaluate import testing_results
    from neatcomp.stats import mean_ci

    wvf, model = load_with_model(args.wvf)
    comps = wvf.compositions(args.composition)
    op = parse_operator(args.operator, args.composition)
    results, optimum = testing_results(model, wvf.q, comps, wvf.bounds, {args.operator: op},
                                      args.seed, args.episodes)
    res = results[args.operator]
    m, lo, hi = mean_ci(res.returns)
    return {"wvf": args.wvf, "composition": args.composition, "operator": args.operator,
            "episodes": args.episodes, "seed": args.seed, "mean_return": m,
            "ci95": [lo, hi], "success_rate": float(res.success.mean()),
            "optimal_mean_return": float(optimum.mean())}


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        if args.command == "repro":
            return cmd_repro(args)
        if args.command == "exp":
            return cmd_exp(args)
        if args.command == "claims":
            return cmd_claims(args)
        if args.command == "store":
            return cmd_store(args)
        if args.command == "train-wvf":
            out = cmd_train_wvf(args)
        elif args.command == "learn-operator":
            out = cmd_learn_operator(args)
        elif args.command == "select-alpha":
            out = cmd_select_alpha(args)
        else:
            out = cmd_evaluate(args)
    except (CLIError, ValueError) as err:
        print(f"neatcomp {args.command}: error: {err}", file=sys.stderr)
        return 2
    except WorkerLost as err:  # not the input's fault
        print(f"neatcomp {args.command}: error: {err}", file=sys.stderr)
        return 1
    if getattr(args, "json", False):
        print(json.dumps(out))
    elif args.command == "evaluate":
        print(f"{out['composition'].upper()} with {out['operator']} on {out['wvf']} "
              f"({out['episodes']} episodes, seed {out['seed']}):")
        print(f"  mean return   {out['mean_return']:.4f}  95% CI [{out['ci95'][0]:.4f}, "
              f"{out['ci95'][1]:.4f}]")
        print(f"  success rate  {out['success_rate']:.4f}")
        print(f"  optimum       {out['optimal_mean_return']:.4f}")
    elif args.command == "select-alpha":
        print(f"{out['operator']} (training fitness {out['fitness']:.2f})")
    elif args.command == "learn-operator" and out["already_complete"]:
        print(f"{out['out']} is complete (a finished run with these arguments); nothing to do")
    elif args.command == "learn-operator":
        print(f"wrote {out['out']}: best training fitness {out['best_fitness']:.2f}, selected "
              f"{out['selected']} on validation; {out['wall_seconds']:.1f}s "
              f"(evaluation {out['eval_seconds']:.1f}s, neat-python {out['neat_seconds']:.1f}s)")
    elif "steps" in out:
        print(f"wrote {out['out']} (networks: {out['checkpoint']}): N = "
              f"{out['convergence_steps']} steps, trained {out['steps']} steps, mean base-task "
              f"quality {out['mean_quality']:.3f}")
    else:
        print(f"wrote {out['out']}: N = {out['convergence_episodes']}, trained "
              f"{out['episodes']} episodes, mean base-task quality {out['mean_quality']:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""One batch of a profile's run, sized to finish in a given time, then stored.

The paper profile costs ~25 CPU-hours of NEAT runs; on a small machine it runs as a series of
batches that each end with their results stored (``neatcomp store save``), so that nothing
computed is lost when a session ends. A batch takes the stages that are not yet done in the
order the figures need them (issue 18: F4, F6, F7, F10, F9, F11, F12, F8, then the rest and
the paper), each with what it needs, while their estimated schedule on the given workers
fits the time; it runs them with ``neatcomp repro``, then stores the workspace's run and appends
the batch's wall time to the records (``batches.json``).

The workspace is a clone of the repository at the same commit as the one whose store/ the
records go to; its remote ``store`` is pointed at that store (``.dvc/config.local``).

    python scripts/paper_batch.py WORKSPACE --store REPO/store [--hours 2] [--workers 2]
        [--stop-after H] [--profile paper] [--dry-run]

Past ``--stop-after`` hours the run is stopped as by Ctrl-C (running stages end; DVC has
recorded only finished ones); the planned stages that train and evolve nothing and need
nothing that does (a figure whose runs all finished, say) then run to the end, and what
finished is stored all the same. (``neatcomp repro`` starts the stages with the longest chain
behind them first, so such a stage would otherwise wait behind every NEAT run of the batch.)

A stage's estimate (``estimate``): the mean of what the runs of its setting took in this
workspace so far (the timing records of earlier batches, restored with their results); else,
for a NEAT run, the benchmark price (the measured whole runs of ``python -m benchmarks
--only runs``, as scripts/paper_cost.py uses them) scaled by what the runs of its setting in
the other experiments of its environment took against theirs; else the mean of its kind's
runs here; else the benchmark price, or for any other stage the median of its kind in a
measured default run (stages/stage_costs.json).
"""

from __future__ import annotations

import argparse
import json
import re
import signal
import subprocess
import sys
import time
from pathlib import Path
from statistics import mean

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from scripts.parallel_projection import (  # noqa: E402
    neat_run_seconds,
    price,
    recorded_seconds,
    simulate,
)
from stages import store  # noqa: E402
from stages.compose import compose  # noqa: E402
from stages.parallel import _prior, busy, plan, stage_name  # noqa: E402

ORDER = ["F4", "F6", "F7", "F10", "F9", "F11", "F12", "F8"]
#: the share of the batch's time its planned schedule may take (DVC's own per-stage work,
#: stages slower than their estimate)
FILL = 0.8
#: how long a stopped batch may take to finish its stages that evolve and train nothing
FINISH_HOURS = 0.25


def closures(ws: Path) -> dict[str, set[str]]:
    """Each figure's stages (the paper's too: ``paper``), as ``dvc repro`` in ``ws`` names
    them, itself and all it needs."""
    from dvc.repo import Repo

    from stages.parallel import address

    with Repo(str(ws)) as repo:
        return {fid: {address(n, ws) for n in need}
                for fid, need in store.figure_stages(repo.index.graph).items()}


def variant(stage: str) -> str:
    """A stage's name without its run index (``operator_large@0.5-or-9`` ->
    ``operator_large@0.5-or``): the runs of one setting, which do the same work at the same
    sizes. Its kind mixes settings that cost differently (a 13x13 OR run took ~1.5x a NOT
    run; exact sampling ~3x independent)."""
    return re.sub(r"-\d+$", "", stage.rsplit(":", 1)[-1])


def measured(ws: Path) -> dict[str, list[float]]:
    """The seconds each stage variant and each stage kind took in this workspace's runs so
    far (its timing records, those of earlier batches restored with them): a batch prices a
    stage by what its variant, else its kind, cost here before the benchmarks' estimate,
    which the first batch found ~1.5x short."""
    out: dict[str, list[float]] = {}
    for stage, seconds in recorded_seconds(ws).items():
        for key in dict.fromkeys([variant(stage), store.kind(stage)]):
            out.setdefault(key, []).append(seconds)
    return out


def calibrated(stage: str, ran: dict[str, list[float]], prior: dict[str, float],
               neat: dict[str, float], envs: dict[str, str]) -> float | None:
    """The benchmarks' price of a NEAT run whose setting has not run in its experiment, times
    the mean ratio of measured to benchmark seconds of the runs of that setting in the other
    experiments of its environment (``envs``: an operator kind's environment) that have
    (``operator_budget_large@exact-and-0`` from the exact runs of the small and medium
    budgets: the benchmarks price a run by its sizes alone, an exact run at an independent
    one's cost, ~4.5x and ~1.4x short there); None where no such run is known, or the stage
    is no NEAT run of an environment's experiment."""
    name = variant(stage)
    setting, env = name.partition("@")[2], envs.get(store.kind(name))
    if not setting or env is None:
        return None
    ratios = [mean(seconds) / p for key, seconds in ran.items()  # kinds have no setting
              if key.partition("@")[2] == setting and envs.get(store.kind(key)) == env
              and (p := price(key, prior, neat)) > 0]
    return price(stage, prior, neat) * mean(ratios) if ratios else None


def estimate(stage: str, ran: dict[str, list[float]], prior: dict[str, float],
             neat: dict[str, float], envs: dict[str, str]) -> float:
    """A stage's seconds: the mean of its setting's runs here; else the calibrated price of
    its setting's runs in the other experiments of its environment; else the mean of its
    kind's runs here (which mixes settings: F15's exact runs cost ~2.6x its others); else
    the benchmarks' or the default run's price."""
    same = ran.get(variant(stage))
    if same:
        return mean(same)
    elsewhere = calibrated(stage, ran, prior, neat, envs)
    if elsewhere is not None:
        return elsewhere
    of_kind = ran.get(store.kind(stage))
    return mean(of_kind) if of_kind else price(stage, prior, neat)


def choose(ws: Path, profile: str, seconds: float,
           workers: int) -> tuple[list[str], float, float]:
    """The stages of the next batch, in dependency order, whose schedule on ``workers`` is
    estimated to end within ``seconds``; with their estimated stage-seconds and that wall
    time. (Fitting the schedule, not the sum of stage-seconds, leaves no worker idle behind
    an odd last run of equal ones.)"""
    left = plan(ws)
    todo = left.stages  # dependency order
    groups = closures(ws)
    figures = ORDER + sorted((f for f in groups if f not in ORDER and f != "paper"),
                             key=lambda f: int(f[1:])) + ["paper"]
    params = compose([f"profile={profile}"], ROOT / "conf")
    neat = neat_run_seconds(params)
    envs = {f"operator_{name}": exp["env"] for name, exp in params["experiments"].items()}
    prior = _prior()
    ran = measured(ws)
    chosen: list[str] = []
    cost: dict[str, float] = {}
    needs: dict[str, list[str]] = {}  # within the batch: a chosen stage's needs are chosen
    wall = 0.0
    for fid in figures:
        for stage in todo:
            if stage in groups[fid] and stage not in cost:
                name = stage_name(stage)
                cost[stage] = estimate(name, ran, prior, neat, envs)
                needs[stage] = [d for d in left.after.get(stage, []) if d in cost]
                trial = [*chosen, stage]
                after = simulate(trial, needs, cost, workers)
                if chosen and after > seconds:
                    return chosen, sum(cost[s] for s in chosen), wall
                chosen, wall = trial, after
    return chosen, sum(cost[s] for s in chosen), wall


def finishable(ws: Path, planned: list[str]) -> list[str]:
    """The planned stages still to run that neither train nor evolve, nor need a stage still
    to run that does: what a stopped batch can finish in moments."""
    left = plan(ws)
    cheap: dict[str, bool] = {}
    for s in left.stages:  # dependency order: what a stage needs is settled before it
        cheap[s] = not store.costly(s) and all(cheap[d] for d in left.after[s])
    return [s for s in left.stages if s in planned and cheap[s]]


def interruptible(cmd: list[str], cwd: Path) -> subprocess.Popen:
    """Start ``cmd`` so that SIGINT reaches it as Ctrl-C even where this process ignores
    SIGINT: a batch started in the background of a non-interactive shell (``... &``, as a
    session starts one) inherits an ignored SIGINT, which Python keeps and its children
    inherit, so ``run``'s stop signal was ignored until the kill 300 s later, and the run
    started new stages meanwhile."""
    return subprocess.Popen(cmd, cwd=cwd,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))


def run(ws: Path, stages: list[str], workers: int, hours: float) -> int:
    """``neatcomp repro`` of ``stages``, stopped as by Ctrl-C after ``hours`` (running stages
    end, none half-recorded); its exit status."""
    proc = interruptible([sys.executable, "-m", "neatcomp.cli", "repro", "--workers",
                          str(workers), *stages], ws)
    try:
        return proc.wait(timeout=hours * 3600)
    except subprocess.TimeoutExpired:
        print(f"paper_batch: {hours} h are up; stopping the run", flush=True)
        proc.send_signal(signal.SIGINT)
        try:
            return proc.wait(timeout=300)
        except subprocess.TimeoutExpired:
            proc.kill()
            return proc.wait()


def settle(ws: Path, seconds: float = 120.0) -> None:
    """Wait (up to ``seconds``) for the DVC commands of a stopped run to end: ``neatcomp
    repro`` refuses a workspace where one still holds a lock."""
    deadline = time.monotonic() + seconds
    while busy(ws) and time.monotonic() < deadline:
        time.sleep(1.0)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python scripts/paper_batch.py")
    ap.add_argument("workspace", type=Path)
    ap.add_argument("--store", type=Path, required=True, help="the records' folder")
    ap.add_argument("--profile", default="paper")
    ap.add_argument("--hours", type=float, default=2.0)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--stop-after", type=float, default=None,
                    help="hours after which the run is stopped as by Ctrl-C and what finished "
                         "is stored (default: 1.25 x --hours)")
    ap.add_argument("--dry-run", action="store_true")
    args = ap.parse_args(argv)
    args.stop_after = args.stop_after or 1.25 * args.hours
    ws, records = args.workspace.resolve(), store.records_dir(args.profile, args.store.resolve())
    if holders := busy(ws):
        print(f"paper_batch: {ws} is busy: {len(holders)} DVC commands are running there "
              f"(PID {holders[0]}); plan or run a batch once they end", file=sys.stderr)
        return 2

    def sh(*cmd):
        subprocess.run(list(cmd), cwd=ws, check=True)

    sh(sys.executable, "-m", "dvc", "remote", "modify", "--local", store.REMOTE, "url",
       str(args.store.resolve() / "dvc"))
    if not store.lockfiles(ws) and (records / "locks").is_dir():
        store.restore(ws, args.profile, args.store.resolve())
    sh(sys.executable, "-m", "stages.compose", f"profile={args.profile}")
    stages, estimate, planned = choose(ws, args.profile, args.hours * 3600 * FILL,
                                       args.workers)
    print(f"paper_batch: {len(stages)} stages, estimated {estimate / 3600:.2f} stage-hours, "
          f"{planned / 3600:.2f} h on {args.workers} workers (for {args.hours} h)", flush=True)
    for s in stages:
        print("  " + stage_name(s))
    if args.dry_run or not stages:
        return 0
    start = time.time()
    status = run(ws, stages, args.workers, args.stop_after)
    if status and (rest := finishable(ws, stages)):
        print(f"paper_batch: finishing {len(rest)} stages that evolve and train nothing",
              flush=True)
        settle(ws)
        run(ws, rest, args.workers, FINISH_HOURS)
    wall = time.time() - start
    report = store.save(ws, args.profile, args.store.resolve())
    log = records / store.BATCHES
    batches = json.loads(log.read_text()) if log.exists() else []
    batches.append({"started": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(start)),
                    "wall_s": round(wall, 1), "workers": args.workers, "stages": len(stages),
                    # planned stages stored when it ended (fewer when --stop-after cut it)
                    "finished": sum(report.state.get(s) == "stored"
                                    for s in stages),
                    "estimated_stage_s": round(estimate, 1),
                    "estimated_wall_s": round(planned, 1), "exit": status,
                    "commit": subprocess.run(["git", "rev-parse", "HEAD"], cwd=ws,
                                             capture_output=True, text=True).stdout.strip()})
    log.write_text(json.dumps(batches, indent=1) + "\n")
    print(f"paper_batch: ran in {wall / 3600:.2f} h (exit {status}); stored in "
          f"{records}", flush=True)
    return status


if __name__ == "__main__":
    raise SystemExit(main())

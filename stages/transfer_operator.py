"""Stage transfer_operator@KIND: the NEAT runs for AND in Boxman (S10), one per transfer
run: KIND ``boxman`` (learned in Boxman from scratch) or ``finetune`` (a smaller run whose
first population holds the 11 stored genomes of Four Rooms run r). Run r learns on the
Boxman WVF set of seed boxman.seeds[r % len(seeds)] with NEAT seed r."""

from __future__ import annotations

from neatcomp.evolve import learn_operator
from neatcomp.runfolder import load_run_genomes
from neatcomp.wvf.store import load_with_model
from stages.common import fresh_dir, main, transfer_source_dir, transfer_wvf_path
from stages.paths import TRANSFER, transfer_dir, transfer_root


def run(params, kind: str, run_id: int) -> dict:
    t = params.transfer
    if kind not in ("boxman", "finetune"):
        raise SystemExit(f"--kind: {kind!r} not one of ['boxman', 'finetune']")
    path = transfer_wvf_path(params, run_id)
    wvf, model = load_with_model(path)
    neat_params, episodes = t.boxman_neat if kind == "boxman" else t.finetune_neat
    seeds = None
    meta = {"experiment": TRANSFER, "kind": kind, "run": run_id, "wvf": str(path),
            "env": wvf.meta.get("env")}
    if kind == "finetune":
        src = transfer_source_dir(params, run_id)
        _, named = load_run_genomes(src)
        seeds = [g for _, g in named]
        meta["initial_genomes_from"] = str(src)
    return learn_operator(wvf, model, "and", neat_params, run_id, transfer_dir(kind, run_id),
                          episodes=episodes, sampling=params.neat_sampling,
                          n_jobs=params.n_jobs,
                          validation_episodes=params.testing.validation_episodes, meta=meta,
                          initial_genomes=seeds)


def stage(params, kind: str) -> None:
    fresh_dir(transfer_root(kind))
    for run_id in params.transfer.runs:
        run(params, kind, run_id)


if __name__ == "__main__":
    main(stage, kind=str)

"""Stage wvf_boxman@LEVEL: train the DQN world value functions of one optimality level, one
checkpoint per seed (round(level * N) steps each; S3 with steps, S9)."""

from __future__ import annotations

import json

import pandas as pd

from neatcomp.envs.boxman import BoxmanEnv, base_desired
from neatcomp.io import dvclive_logger
from neatcomp.mdp import tabular_model
from neatcomp.wvf.deep import render_table, save_checkpoint, set_desired, train_deep_networks
from stages.common import fresh_dir, main, write_json
from stages.paths import boxman_checkpoint, boxman_nets_dir, convergence_path


def log_curves(histories, path, bin_steps: int = 500) -> None:
    """dvclive curves per ``bin_steps`` steps: mean episode return, epsilon and loss."""
    live = dvclive_logger(path)
    for h, hist in enumerate(histories):
        if not hist:
            continue
        df = pd.DataFrame(hist)
        bins = df.groupby((df["step"] - 1) // bin_steps).agg(
            ret=("return", "mean"), epsilon=("epsilon", "last"), loss=("loss", "last"))
        for row in bins.itertuples():
            live.log_metric(f"net{h}/return", float(row.ret))
            live.log_metric(f"net{h}/epsilon", float(row.epsilon))
            if row.loss == row.loss:  # NaN before learning starts
                live.log_metric(f"net{h}/loss", float(row.loss))
            live.next_step()
    live.end()


def run(params, level: float, seed: int) -> dict:
    env = BoxmanEnv()
    model = tabular_model(env)
    conv = json.loads(convergence_path("boxman").read_text())
    steps = max(1, round(float(level) * int(conv["n_steps"])))
    ckpt, histories = train_deep_networks(model, render_table(env), set_desired(base_desired()),
                                          steps, seed, params.boxman.dqn, progress=True)
    ckpt["optimality"] = float(level)
    ckpt["convergence_steps"] = int(conv["n_steps"])
    path = boxman_checkpoint(level, seed)
    sha = save_checkpoint(ckpt, path)
    log_curves(histories, path.with_suffix(".dvclive"))
    info = {"steps": steps, "sha256": sha}
    write_json(path.with_suffix(".json"), info)
    return info


def stage(params, level: float) -> None:
    fresh_dir(boxman_nets_dir(level))
    for seed in params.boxman.seeds:
        run(params, level, seed)


if __name__ == "__main__":
    main(stage, level=float)

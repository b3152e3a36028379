"""Stage tabulate_boxman@LEVEL: read each checkpoint's networks over every state and store
the S13 WVF set, tagged with the checkpoint's hash (S9)."""

from __future__ import annotations

import numpy as np

from neatcomp.envs.boxman import BoxmanEnv
from neatcomp.mdp import tabular_model
from neatcomp.wvf.deep import load_checkpoint, render_table, tabulate_checkpoint
from stages.common import fresh_dir, main, write_json
from stages.paths import boxman_checkpoint, boxman_wvf_metrics, wvf_level_dir, wvf_path


def run(params, level: float) -> dict:
    env = BoxmanEnv()
    model = tabular_model(env)
    images = render_table(env)
    summary = {"level": float(level), "seeds": {}}
    fresh_dir(wvf_level_dir("boxman", level))
    for seed in params.boxman.seeds:
        ckpt, sha = load_checkpoint(boxman_checkpoint(level, seed))
        wvf = tabulate_checkpoint(model, images, ckpt, sha, extra_meta={
            "env": env.config(), "optimality": float(level),
            "convergence_steps": ckpt["convergence_steps"]})
        wvf.save(wvf_path("boxman", level, seed))
        q = wvf.meta["quality"]["quality"]
        summary["seeds"][str(seed)] = {"quality": q,
                                       "checkpoint_sha256": sha}
    base = np.array([[v["quality"][t] for t in range(5)] for v in summary["seeds"].values()])
    summary["mean_base_quality"] = float(base.mean())
    write_json(boxman_wvf_metrics(level), summary)
    return summary


if __name__ == "__main__":
    main(run, level=float)

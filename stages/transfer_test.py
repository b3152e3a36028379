"""Stage transfer_test: every AND source of S10 on the same Boxman test episodes per run.

Sources: ``fixed`` (min), ``zero_shot`` (Four Rooms run r's validation choice, as is, as the
thesis applies it), ``zero_shot_scaled`` (the same network on Boxman values mapped onto the
Four Rooms scale from the reward constants alone; our variant), ``boxman`` (learned in
Boxman) and ``finetune``. Besides the S6 rows, each source gets a row of metric
``env_steps``: the Boxman environment steps it consumed (training and validation rollouts;
zero for min and the zero-shot sources).
"""

from __future__ import annotations

import json

import pandas as pd

from neatcomp.envs import make_env
from neatcomp.evaluate import TIDY_COLUMNS, run_testing_phase
from neatcomp.mdp import tabular_model
from neatcomp.operators import fixed_operator
from neatcomp.operators.registry import parse_operator
from neatcomp.transfer import rescaled, value_range
from neatcomp.wvf.store import load_with_model
from stages.common import fresh_dir, main, transfer_source_dir, transfer_wvf_path, write_text
from stages.paths import TRANSFER, test_csv, test_dir, transfer_dir


def run(params, run_id: int) -> pd.DataFrame:
    t = params.transfer
    wvf, model = load_with_model(transfer_wvf_path(params, run_id))
    src = transfer_source_dir(params, run_id)
    # the Four Rooms env the source operators learned in, as their run folder records it
    src_env = json.loads((src / "summary.json").read_text())["env"]
    fr_model = tabular_model(make_env(src_env))
    zero = parse_operator(str(src), "and")
    ops = {"fixed": fixed_operator("and"), "zero_shot": zero,
           "zero_shot_scaled": rescaled(zero, value_range(fr_model), value_range(model)),
           "boxman": parse_operator(str(transfer_dir("boxman", run_id)), "and"),
           "finetune": parse_operator(str(transfer_dir("finetune", run_id)), "and")}
    level = str(t.level)
    rows = run_testing_phase(model, wvf.q, wvf.compositions("and"), wvf.bounds, ops,
                             seed=run_id, n_episodes=params.testing.episodes,
                             experiment=TRANSFER, setting=level, run=run_id)
    for name in ops:
        steps = 0
        if name in ("boxman", "finetune"):
            summary = json.loads((transfer_dir(name, run_id) / "summary.json").read_text())
            steps = int(summary["env_steps"])
        rows.append({"experiment": TRANSFER, "setting": level, "operator": name,
                     "composition": "and", "run": run_id, "metric": "env_steps",
                     "value": steps})
    df = pd.DataFrame(rows, columns=list(TIDY_COLUMNS))
    write_text(test_csv(TRANSFER, level, run_id), df.to_csv(index=False))
    return df


def stage(params) -> None:
    fresh_dir(test_dir(TRANSFER, params.transfer.level))
    for run_id in params.transfer.runs:
        run(params, run_id)


if __name__ == "__main__":
    main(stage)

"""The claims stage on hand-made statistics: units that share a WVF set count once, and each
row's verdict follows neatcomp.verdicts on those units."""

from pathlib import Path

import pandas as pd
import pytest

from stages import claims
from stages.common import load_params


@pytest.fixture
def params():
    return load_params(Path(__file__).resolve().parents[2] / "params.yaml")


def _transfer_tables(folder, gain):
    """Six transfer runs on the three Boxman WVF seeds (run r on seed r mod 3)."""
    rows = []
    for r in range(6):
        fixed = 1.0 + 0.01 * r
        values = {"fixed": fixed, "zero_shot": fixed + gain[r], "boxman": fixed + 0.1,
                  "finetune": fixed + 0.1, "zero_shot_scaled": fixed, "optimal": fixed + 0.5}
        rows += [{"experiment": "transfer", "setting": "0.5", "operator": op,
                  "composition": "and", "run": r, "metric": "mean_return", "value": v}
                 for op, v in values.items()]
        rows += [{"experiment": "transfer", "setting": "0.5", "operator": op,
                  "composition": "and", "run": r, "metric": "env_steps", "value": steps}
                 for op, steps in (("boxman", 4000), ("finetune", 1000))]
    stats = folder / "results" / "stats"
    stats.mkdir(parents=True)
    pd.DataFrame(rows).to_csv(stats / "transfer_tests.csv", index=False)
    pd.DataFrame({"metric": ["mean_return"]}).to_csv(stats / "transfer.csv", index=False)


def test_transfer_runs_on_one_wvf_seed_are_one_unit(params, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _transfer_tables(tmp_path, gain=[1.0, 1.0, 1.0, 3.0, 3.0, 3.0])
    rows = {r["claim"]: r for r in claims._claim_rows(params)}
    zero = rows["C5.4a"]
    assert zero["n"] == 3 and zero["unit"] == "WVF seeds (of 6 runs)"
    assert zero["diff"] == pytest.approx(2.0)  # each seed's two runs averaged: 2, 2, 2
    assert zero["regret"] == pytest.approx(0.5)
    # every seed gains, but three units cannot reach 0.05: the floor decides
    assert zero["verdict"] == "inconclusive" and "floor is 0.125" in zero["reason"]
    # the thesis test still sees the six runs, unpaired
    assert zero["thesis_verdict"] == "reproduced"
    assert rows["C5.4d"]["verdict"] == "reproduced"  # fine-tuned = Boxman-only exactly
    # a table the profile lacks is not measured, not an error
    assert rows["C4.6a"]["verdict"] == "not measured"
    ratio = claims._sample_ratio_row()[0]
    assert ratio["verdict"] == "untestable" and ratio["diff"] == pytest.approx(0.25)


def test_a_fixed_operator_at_the_optimum_leaves_nothing_to_win(params, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _transfer_tables(tmp_path, gain=[1.0] * 6)
    tidy = tmp_path / "results" / "stats" / "transfer_tests.csv"
    df = pd.read_csv(tidy)
    fixed = df[(df.operator == "fixed") & (df.metric == "mean_return")].set_index("run").value
    opt = (df.operator == "optimal")
    df.loc[opt, "value"] = df.loc[opt, "run"].map(fixed) + 0.01  # within the 0.05 margin
    df.to_csv(tidy, index=False)
    zero = next(r for r in claims._claim_rows(params) if r["claim"] == "C5.4a")
    assert zero["verdict"] == "untestable" and "no headroom" in zero["reason"]

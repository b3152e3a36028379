"""Print results/claims.csv as a markdown table (for notes and the README)."""

import sys
from pathlib import Path

import pandas as pd

root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(".")
df = pd.read_csv(root / "results" / "claims.csv", dtype={"setting": str})
print("| claim | figure | statement | setting | ours (alt vs fixed) | test | p | verdict |")
print("|---|---|---|---|---|---|---|---|")
for r in df.itertuples():
    if r.kind == "fit":
        meas = f"R² = {r.mean_alt:.3f}: `{r.test}`"
        test, p = "gplearn", ""
    elif isinstance(r.verdict, str) and r.verdict == "not measured":
        meas, test, p = "", "", ""
    else:
        meas = f"{r.mean_alt:.3f} vs {r.mean_fixed:.3f}"
        test, p = r.test, f"{r.p:.3g} {r.marker}"
    setting = "" if pd.isna(r.setting) else r.setting
    print(f"| {r.claim} | {r.figure} | {r.statement} | {setting} | {meas} | {test} | {p} | "
          f"{r.verdict} |")

"""Write stages/stage_costs.json: each stage kind's median seconds in a measured run, the prior
``neatcomp repro`` ranks stages by where a workspace has no timing record of a stage yet (a
fresh clone), so that long chains (Boxman's DQN training) start first there too.

    python scripts/stage_costs.py WORKSPACE "what the run was (commit, profile, machine)"
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from statistics import median

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from scripts.parallel_projection import recorded_seconds  # noqa: E402
from stages.store import kind  # noqa: E402


def main(argv=None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    workspace, source = Path(argv[0]), argv[1]
    by_kind: dict[str, list[float]] = {}
    for stage, seconds in recorded_seconds(workspace).items():
        by_kind.setdefault(kind(stage), []).append(seconds)
    out = {"source": source,
           "seconds": {k: round(median(v), 1) for k, v in sorted(by_kind.items())}}
    (ROOT / "stages" / "stage_costs.json").write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()

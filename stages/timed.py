"""Run one stage and record what it cost: ``python -m stages.timed NAME stages.MODULE ARGS...``.

Every command in dvc.yaml goes through here, so the paper's compute-cost table is measured by
the pipeline itself: wall-clock seconds of the whole stage process (interpreter start and
imports included) and the CPU seconds of it and every process it waited for (NEAT workers
included). The record is written, atomically, only when the stage succeeds; the stage's exit
status is passed on.
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import time

from stages.common import STAGE_ENV, write_json
from stages.paths import timing_path


def _cpu_seconds() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) < 2 or not argv[1].startswith("stages."):
        print("usage: python -m stages.timed NAME stages.MODULE [ARGS...]", file=sys.stderr)
        return 2
    name, module, args = argv[0], argv[1], argv[2:]
    cpu0, start = _cpu_seconds(), time.perf_counter()
    env = {**os.environ, STAGE_ENV: name}
    status = subprocess.run([sys.executable, "-m", module, *args], env=env).returncode
    seconds, cpu = time.perf_counter() - start, _cpu_seconds() - cpu0
    if status == 0:
        write_json(timing_path(name), {"stage": name, "seconds": round(seconds, 3),
                                       "cpu_seconds": round(cpu, 3)})
    return status


if __name__ == "__main__":
    raise SystemExit(main())

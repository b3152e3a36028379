"""Run one stage and record what it cost: ``python -m stages.timed NAME stages.MODULE ARGS...``.

Every command in dvc.yaml goes through here, so the paper's compute-cost table is measured by
the pipeline itself: wall-clock seconds of the stage (its imports included) and the CPU
seconds of it and every process it waited for (NEAT workers included). The stage runs in
this same process, and asks to die with its parent: dvc.yaml's commands ``exec`` it, so its
parent is the DVC process that runs it (``neatcomp repro``'s DVC dies with its Dask worker),
and a command started through a shell that does not exec still ends with that shell. The
stage's own child processes die with their parent too (neatcomp.io.die_with_parent). The record is
written, atomically, only when the stage succeeds; the stage's exit status is passed on.
"""

from __future__ import annotations

import os
import resource
import runpy
import sys
import time
import traceback

from neatcomp.io import die_with_parent
from stages.common import STAGE_ENV, write_json
from stages.paths import timing_path


def _cpu_seconds() -> float:
    total = 0.0
    for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN):
        usage = resource.getrusage(who)
        total += usage.ru_utime + usage.ru_stime
    return total


def _run_module(module: str, args: list[str]) -> int:
    """Run ``python -m module args`` here; its exit status."""
    sys.argv = [module, *args]
    try:
        runpy.run_module(module, run_name="__main__", alter_sys=True)
    except SystemExit as exit_:
        code = exit_.code
        if code is None or isinstance(code, int):
            return code or 0
        print(code, file=sys.stderr)
        return 1
    except BaseException:  # what the interpreter would print for python -m
        traceback.print_exc()
        return 1
    return 0


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) < 2 or not argv[1].startswith("stages."):
        print("usage: python -m stages.timed NAME stages.MODULE [ARGS...]", file=sys.stderr)
        return 2
    name, module, args = argv[0], argv[1], argv[2:]
    die_with_parent()
    os.environ[STAGE_ENV] = name
    cpu0, start = _cpu_seconds(), time.perf_counter()
    status = _run_module(module, args)
    seconds, cpu = time.perf_counter() - start, _cpu_seconds() - cpu0
    if status == 0:
        write_json(timing_path(name), {"stage": name, "seconds": round(seconds, 3),
                                       "cpu_seconds": round(cpu, 3)})
    return status


if __name__ == "__main__":
    raise SystemExit(main())

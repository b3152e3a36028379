"""Processes that hold DVC stage locks, for the tests of the busy-workspace checks: a live
holder whose command line a lock entry can name exactly, an ended one, and the entries."""

import json
import subprocess
import sys
import time


def until(condition, what, seconds: float = 10.0) -> None:
    """Wait for ``condition()`` to hold, failing with ``what()`` if it does not in time."""
    deadline = time.time() + seconds
    while not condition():
        assert time.time() < deadline, what()
        time.sleep(0.05)


def child(tmp_path, seconds: float):
    """A child process whose command line is ``python SCRIPT``, SCRIPT a path without spaces,
    once the process shows it; with the command a lock entry names it by (DVC's own first
    word differs from the process': only the arguments are matched)."""
    import psutil

    script = tmp_path / "wait.py"
    script.write_text(f"import time\ntime.sleep({seconds})\n")
    proc = subprocess.Popen([sys.executable, str(script)])
    until(lambda: psutil.Process(proc.pid).cmdline()[-1:] == [str(script)],
          lambda: psutil.Process(proc.pid).cmdline())
    return proc, f"/x/python {script}"


def ended_pid() -> int:
    """The PID of a process that has ended and been reaped."""
    ended = subprocess.Popen(["true"])
    ended.wait()
    return ended.pid


def write_locks(ws, *holders) -> None:
    """DVC's rwlock in the workspace ``ws``, with ``holders`` ({"pid", "cmd"}) reading."""
    lock = ws / ".dvc" / "tmp" / "rwlock"
    lock.parent.mkdir(parents=True, exist_ok=True)
    lock.write_text(json.dumps({"read": {"a": list(holders)}, "write": {}}))

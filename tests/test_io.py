"""Atomic writes and worker processes."""

import os
import stat
import subprocess
import sys
import time

from neatcomp.io import write_atomic


def test_atomic_writes_follow_the_umask(tmp_path):
    old = os.umask(0o022)
    try:
        write_atomic(tmp_path / "a" / "f.txt", b"x")
    finally:
        os.umask(old)
    mode = stat.S_IMODE((tmp_path / "a" / "f.txt").stat().st_mode)
    assert mode == 0o644
    assert [p.name for p in (tmp_path / "a").iterdir()] == ["f.txt"]


def test_a_worker_dies_with_its_parent(tmp_path):
    """A parent that starts a die_with_parent child and is then killed leaves no child."""
    script = f"""
import os, sys, time
sys.path.insert(0, {str(os.getcwd())!r})
from neatcomp.io import die_with_parent
parent = os.getpid()
pid = os.fork()
if pid == 0:
    die_with_parent(parent)
    open({str(tmp_path / "child.pid")!r}, "w").write(str(os.getpid()))
    time.sleep(60)
    os._exit(0)
time.sleep(60)
"""
    proc = subprocess.Popen([sys.executable, "-c", script])
    pid_file = tmp_path / "child.pid"
    for _ in range(100):
        if pid_file.exists() and pid_file.read_text():
            break
        time.sleep(0.05)
    child = int(pid_file.read_text())
    proc.kill()
    proc.wait()
    for _ in range(100):
        if not _alive(child):
            break
        time.sleep(0.05)
    else:
        os.kill(child, 9)
        raise AssertionError("the child outlived its killed parent")


def _alive(pid: int) -> bool:
    """Running (a zombie waiting to be reaped has ended)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False

"""File output: atomic writes (a temporary file in the same folder, then a rename, so an
interrupted writer never leaves a half-written file behind) and dvclive loggers."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def current_umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_atomic(path, data: bytes) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o666 & ~current_umask())  # mkstemp's 0600, made what open() would give
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def dvclive_logger(path):
    """A dvclive logger that writes its files under ``path`` and does nothing else: no git,
    no DVC repository or experiment, no DVC Studio, no signal to DVC's VS Code extension.

    dvclive (3.49) would otherwise open the DVC repository it runs in (seconds in a
    workspace of 400 stages, and inside ``dvc exp run`` it makes sure its folder is tracked
    when it ends), send events to Studio where a token is set, and on every ``next_step``
    gather Studio's data even when Studio is off: it reads every metric's whole history
    back from its files, which cost a NEAT run of 3000 generations ~90 ms a generation by
    its end (quadratic in the run's length). On every step it also rewrites metrics.json,
    writes and fsyncs a step file for the VS Code extension in the DVC repository around it,
    and opens each metric's file to append one row: 5-8 ms a step on this project's
    machine, a sixth of a late generation's bookkeeping. Here the rows are kept and each
    metric's file written once, with the summary, when the logger ends (or syncs); a run
    killed before that leaves no curves, and its resume logs every row again. The files are
    dvclive's, byte for byte (tests/test_evolve.py).
    """
    import csv

    from dvclive import Live
    from dvclive.plots import Metric

    class _KeptMetric(Metric):
        """A metric whose rows are written by :meth:`flush`, all at once, as ``dump``
        would have written them one by one."""

        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            self.rows: list[dict] = []

        def dump(self, val, **kwargs) -> None:
            if kwargs.get("timestamp", False):
                self.flush()
                return super().dump(val, **kwargs)
            self.rows.append({"step": self.step, os.path.basename(self.name): val})

        def flush(self) -> None:
            if not self.rows:
                return
            existed = self.output_path.exists()
            with open(self.output_path, "a", encoding="utf-8", newline="") as fobj:
                writer = csv.DictWriter(fobj, self.rows[0].keys(), delimiter="\t",
                                        lineterminator=os.linesep)
                if not existed:
                    writer.writeheader()
                writer.writerows(self.rows)
            self.rows = []

    class _OfflineLive(Live):
        def _init_dvc(self):
            self._dvc_file = None  # read only with a dvc.yaml, which this logger never writes

        def _init_studio(self):
            self._studio_events_to_skip = {"start", "data", "done"}

        def post_data_to_studio(self):
            pass

        def log_metric(self, name, val, timestamp=False, plot=True):
            if name not in self._metrics:
                self._metrics[name] = _KeptMetric(name, self.plots_dir)
            super().log_metric(name, val, timestamp=timestamp, plot=plot)

        def next_step(self):
            # Live.next_step less its sync and the VS Code step file: the summary's step
            # is what its make_summary would have set
            if self._step is None:
                self._step = 0
            self.summary["step"] = self.step
            self.step += 1

        def sync(self):
            for metric in self._metrics.values():
                metric.flush()
            super().sync()

    return _OfflineLive(dir=str(path), save_dvc_exp=False, dvcyaml=None, report=None)


class RunFolderError(ValueError):
    """A run folder, or a file in it, is missing, incomplete or corrupt. Defined here, not
    in neatcomp.runfolder, so that the stage wrapper can catch it without runfolder's
    NEAT imports entering every stage's code fingerprint."""


class WorkerLost(RuntimeError):
    """A worker process died before returning its share of the work (killed, or out of
    memory): what it owed will never come, so the work stops with this error."""


def die_with_parent(parent_pid: int | None = None) -> None:
    """Ask the kernel to kill this process when its parent dies (Linux; elsewhere a no-op):
    for worker processes, so that killing a stage leaves no process writing behind it.
    ``parent_pid``: the parent's pid as the parent saw it, to catch a parent that died before
    the request took effect."""
    import ctypes
    import signal
    import sys

    if not sys.platform.startswith("linux"):
        return
    try:
        libc = ctypes.CDLL(None, use_errno=True)
    except OSError:
        return
    PR_SET_PDEATHSIG = 1
    libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
    if parent_pid is not None and os.getppid() != parent_pid:
        os._exit(1)

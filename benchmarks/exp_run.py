"""``dvc exp run`` against ``dvc repro`` on generated projects of N trivial stages
(``python -m benchmarks --only exp``): the cost of recording a run as an experiment.

Each project is a fresh git repository with one ``dvc.yaml`` of N independent stages; stage i
runs ``echo i > out/s{i}.txt``, depends on the same K source files (``src/f{k}.py``, as a
pipeline stage depends on its code) and writes one output. Per (N, K) it times, each in a
fresh copy of the project:

- ``dvc repro`` of every stage;
- ``dvc exp run`` of every stage (what ``dvc exp run -S ...`` does after its params change);
- ``dvc exp save`` of one stage after ``dvc repro`` (the recording ``neatcomp exp run``
  uses), and ``dvc exp run`` once everything is done (the recording ``neatcomp repro
  --profile`` used before).

The ratio ``exp run / repro`` growing with N is the quadratic cost (treeverse/dvc#8809):
after every stage the experiment executor collects the stage's files
(``dvc.stage.utils._get_stage_files``), and that asks ``DVCFileSystem.isdvc`` of each
dependency, which builds the repository's index anew. A cProfile of ``dvc exp run`` at
N = 100 (K = 1) and N = 25 (K = 30) gives the share of its time under ``_get_stage_files``
and how often the index was built.
"""

from __future__ import annotations

import cProfile
import os
import pstats
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SIZES = (50, 100, 200, 400)
#: the stage counts run with 30 dependencies per stage (as the pipeline's stages have):
#: fewer, because each stage's lock entry lists them and DVC rewrites the whole lockfile
#: after every stage, so even ``dvc repro`` grows with N there
SIZES_30 = (25, 50)


def _env() -> dict:
    env = dict(os.environ, DVC_NO_ANALYTICS="1", GIT_AUTHOR_NAME="bench",
               GIT_AUTHOR_EMAIL="bench@localhost", GIT_COMMITTER_NAME="bench",
               GIT_COMMITTER_EMAIL="bench@localhost")
    env.pop("DVC_ROOT", None)
    return env


def _sh(args: list[str], cwd: Path) -> str:
    proc = subprocess.run(args, cwd=cwd, env=_env(), capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(args)} failed in {cwd}:\n{proc.stdout}{proc.stderr}")
    return proc.stdout


def _dvc(*args: str) -> list[str]:
    return [sys.executable, "-m", "dvc", *args]


def make_project(root: Path, n_stages: int, n_deps: int) -> Path:
    """A committed git + DVC project of ``n_stages`` independent trivial stages, each
    depending on the same ``n_deps`` source files."""
    root.mkdir(parents=True)
    _sh(["git", "init", "-q"], root)
    _sh(_dvc("init", "-q"), root)
    _sh(_dvc("config", "core.analytics", "false"), root)
    (root / "src").mkdir()
    deps = [f"src/f{k}.py" for k in range(n_deps)]
    for k, path in enumerate(deps):
        (root / path).write_text(f"X = {k}\n")
    (root / "out").mkdir()
    (root / "out" / ".gitkeep").write_text("")
    lines = ["stages:"]
    for i in range(n_stages):
        lines += [f"  s{i}:", f"    cmd: echo {i} > out/s{i}.txt", "    deps:"]
        lines += [f"    - {d}" for d in deps]
        lines += ["    outs:", f"    - out/s{i}.txt"]
    (root / "dvc.yaml").write_text("\n".join(lines) + "\n")
    _sh(["git", "add", "-A"], root)
    _sh(["git", "commit", "-qm", "project"], root)
    return root


def _timed(args: list[str], cwd: Path) -> float:
    t = time.perf_counter()
    _sh(args, cwd)
    return time.perf_counter() - t


def bench_size(tmp: Path, n_stages: int, n_deps: int) -> dict:
    template = make_project(tmp / f"p{n_stages}-{n_deps}", n_stages, n_deps)

    def fresh(tag: str) -> Path:
        dst = tmp / f"p{n_stages}-{n_deps}-{tag}"
        shutil.copytree(template, dst, symlinks=True)
        return dst

    repo = fresh("repro")
    repro_s = _timed(_dvc("repro", "-q"), repo)
    save_s = _timed(_dvc("exp", "save", "-q", f"s{n_stages - 1}"), repo)
    done_s = _timed(_dvc("exp", "run", "-q"), repo)
    exp_s = _timed(_dvc("exp", "run", "-q"), fresh("exp"))
    for p in tmp.glob(f"p{n_stages}-{n_deps}*"):
        shutil.rmtree(p)
    return {"stages": n_stages, "deps_per_stage": n_deps, "repro_s": repro_s,
            "exp_run_s": exp_s, "ratio": exp_s / repro_s, "exp_save_after_repro_s": save_s,
            "exp_run_all_done_s": done_s}


def profile_exp_run(tmp: Path, n_stages: int, n_deps: int) -> dict:
    """cProfile of ``dvc exp run`` in this process on a fresh project of ``n_stages``."""
    from dvc.cli import main as dvc_main

    repo = make_project(tmp / f"prof{n_stages}-{n_deps}", n_stages, n_deps)
    old = os.getcwd()
    prof = cProfile.Profile()
    os.chdir(repo)
    try:
        prof.enable()
        rc = dvc_main(["exp", "run", "-q"])
        prof.disable()
    finally:
        os.chdir(old)
    if rc != 0:
        raise RuntimeError(f"dvc exp run exited {rc} in {repo}")
    stats = pstats.Stats(prof)
    total = stats.total_tt

    def find(module_part: str, func: str) -> tuple[int, float]:
        for (path, _, name), (_, ncalls, _, cum, _) in stats.stats.items():
            if name == func and module_part in path:
                return ncalls, cum
        return 0, 0.0

    stage_files_calls, stage_files_s = find(os.path.join("stage", "utils.py"),
                                            "_get_stage_files")
    isdvc_calls, _ = find("fs" + os.sep + "dvc.py", "isdvc")
    index_calls, index_s = find(os.path.join("repo", "index.py"), "from_repo")
    shutil.rmtree(repo)
    return {"stages": n_stages, "deps_per_stage": n_deps, "total_s": total,
            "get_stage_files_calls": stage_files_calls, "get_stage_files_s": stage_files_s,
            "isdvc_calls": isdvc_calls, "index_from_repo_calls": index_calls,
            "index_from_repo_s": index_s}


def bench_exp_run(sizes=SIZES, sizes_30=SIZES_30, profile_n: int | None = 100,
                  out=sys.stdout) -> dict:
    """Every size with 1 dependency per stage and ``sizes_30`` with 30, each row printed as
    it is measured; then the profiles."""
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, ns in ((1, sizes), (30, sizes_30)):
            for n in ns:
                rows.append(bench_size(Path(tmp), n, k))
                print(_row(rows[-1]), file=out, flush=True)
        prof = [profile_exp_run(Path(tmp), profile_n, 1),
                profile_exp_run(Path(tmp), min(sizes_30), 30)] if profile_n else []
    return {"rows": rows, "profile": prof}


HEADER = (f"{'N':>5} {'K':>3} {'repro s':>8} {'exp run s':>10} {'ratio':>6} "
          f"{'exp save s':>11} {'exp run, done s':>16}")


def _row(r: dict) -> str:
    return (f"{r['stages']:>5} {r['deps_per_stage']:>3} {r['repro_s']:>8.1f} "
            f"{r['exp_run_s']:>10.1f} {r['ratio']:>6.2f} {r['exp_save_after_repro_s']:>11.1f} "
            f"{r['exp_run_all_done_s']:>16.1f}")


def print_exp_run(results: dict) -> None:
    print("\ndvc exp run against dvc repro, N trivial stages with K source files each")
    print(HEADER)
    for r in results["rows"]:
        print(_row(r))
    for p in results["profile"]:
        print(f"profile, N = {p['stages']}, K = {p['deps_per_stage']}: {p['total_s']:.1f} s, "
              f"{p['get_stage_files_s']:.1f} s ({p['get_stage_files_s'] / p['total_s']:.0%}) "
              f"under _get_stage_files ({p['get_stage_files_calls']} calls, "
              f"{p['isdvc_calls']} isdvc), index built {p['index_from_repo_calls']} times "
              f"({p['index_from_repo_s']:.1f} s)")

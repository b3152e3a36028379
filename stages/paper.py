"""Stage paper: write paper/generated/ from the results, then build paper/main.pdf with latexmk.

The generated files (every number, comparison sentence and table the paper shows; see
neatcomp.paper) are written and compiled in a fresh folder, kept afterwards as paper/build/;
only when the PDF has built without an undefined reference or citation do paper/generated/
and paper/main.pdf replace the old ones. Figures are the pipeline's own figures/Fk.pdf.
Without TeX the stage stops and says what to install.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

from neatcomp import readcheck
from neatcomp.config import learned_envs
from neatcomp.io import current_umask, die_with_parent, write_atomic
from neatcomp.paper import PARAMS_CAPTION, render
from neatcomp.provenance import versions
from stages import paths
from stages.common import main
from stages.paths import FIGURES, PAPER, RESULTS
from stages.pipeline import REFERENCE_PROFILE, TABLES, stored_claims

TOOLS = ("latexmk", "pdflatex", "bibtex", "pdftotext")
INSTALL_HINT = (
    "the paper needs LaTeX and poppler: on Debian/Ubuntu run (as root; `make repro` does it "
    "for you)\n"
    "  apt-get update && apt-get install -y --no-install-recommends latexmk "
    "texlive-latex-recommended texlive-fonts-recommended poppler-utils\n"
    "elsewhere install a TeX distribution with latexmk, pdflatex and bibtex "
    "(TeX Live, MacTeX, MiKTeX) and poppler's pdftotext.")
READCHECK = "readcheck.txt"
"""The reader's checks of the built paper (neatcomp.readcheck), written into generated/:
one problem a line, or the line CLEAN."""
CLEAN = "no problems found"
# Fixed PDF dates and ID, so the same results give the same PDF bytes.
SOURCE_DATE_EPOCH = "1798761600"  # 2027-01-01


def stored_batches(profile: str) -> Path:
    """The wall-clock log of the batches (``scripts/paper_batch.py``) that computed a
    profile's stored results, tracked by git; absent for a profile never run in batches.
    (``stages.store`` names the file, BATCHES; not imported here, which would make the store's
    code a dependency of the paper stage.)"""
    return Path("store") / profile / "batches.json"


class PaperError(RuntimeError):
    pass


def read_data(params: dict, results: Path = RESULTS, figures: Path = FIGURES) -> dict:
    """Everything neatcomp.paper.render needs, read from the results and figures folders."""
    def csv(path):
        return pd.read_csv(path, dtype={"setting": str})

    def js(path):
        return json.loads(Path(path).read_text())

    names = [t.name for t, _ in TABLES]
    claims = js(paths.claims_json(results))
    return {
        "params": params, "tables": [(t.name, fid, t.title) for t, fid in TABLES],
        "stats": {name: csv(paths.stats_csv(name, results)) for name in names},
        "tidy": {name: csv(paths.stats_tests_csv(name, results)) for name in names},
        "claims": claims["claims"], "synthesis": claims["synthesis"],
        "margins": {k: float(v) for k, v in params["verdict"]["margin"].items()},
        # the reference profile's stored claims, set beside this run's (a dependency of the
        # stage, tracked by git, so it always exists)
        "reference_claims": js(stored_claims(REFERENCE_PROFILE)),
        # every grid with Q-learned sets (each has its own N) and Boxman
        "convergence": {env: js(paths.convergence_path(env, results))
                        for env in (*sorted(learned_envs(params)), "boxman")},
        "symbolic": js(paths.symbolic_json(results)),
        # the locked NEAT library the runs used (constraints.txt)
        "neat_version": versions()["neat-python"],
        "provenance": code_provenance(stored_batches(params["profile_name"]), results),
        "boxman_wvf": {float(level): js(paths.boxman_wvf_metrics(level, results))
                       for level in params["boxman"]["levels"]},
        "figures": {fid: pd.read_csv(paths.figure_base(fid, figures).with_suffix(".csv"))
                    for fid in ("F2", "F5", "F12", "F13")},
        "protocol": [{k: v for k, v in js(paths.protocol_dir(f"{lr}-{d}", results)
                                          / "summary.json").items() if k != "convergence"}
                     for lr in params["protocol_study"]["learners"]
                     for d in params["protocol_study"]["definitions"]],
        # every stage but the paper, which is not timed
        "timings": [js(p) for p in sorted(paths.timings_dir(results).glob("*.json"))],
        # the wall clock of the batches that computed a stored profile, read like the timing
        # records (not a dependency: only a profile run in batches has one)
        "batches": js(batches) if (batches := stored_batches(params["profile_name"])).exists()
        else [],
    }


def code_provenance(batches: Path, results: Path = RESULTS) -> dict:
    """What the document's numbers were computed and built with: the commits the stored
    batches ran (none for a run not made in batches), the MD5 of the lock file, and of the
    paper stage's own code fingerprint."""
    commits = list(dict.fromkeys(b["commit"] for b in json.loads(batches.read_text())
                                 if b.get("commit"))) if batches.exists() else []
    own = Path(results) / paths.code_fingerprint("stages.paper").relative_to(RESULTS)
    return {"commits": commits, "built": hashlib.md5(own.read_bytes()).hexdigest(),
            "lock": hashlib.md5(Path("constraints.txt").read_bytes()).hexdigest()}


def check_log(log: str) -> None:
    """Stop on anything a reader would see as ?? or [?]."""
    bad = re.findall(r"^(?:LaTeX|Package natbib) Warning: (?:Reference|Citation) .*$", log,
                     flags=re.M)
    if bad or "There were undefined references" in log:
        raise PaperError("undefined references or citations:\n  " + "\n  ".join(bad))


def build(files: dict[str, str], source: Path, figures: Path, out: Path,
          profile: str | None = None) -> Path:
    """Compile source/main.tex with ``files`` as its generated inputs; on success they
    replace out/generated and the PDF replaces out/main.pdf, and generated/readcheck.txt
    says what a reader of it would trip on (the profile named as the document's checked
    against ``profile``). Returns the PDF's path.
    (``run`` has checked for the TeX tools before reading any result.)"""
    source, figures, out = source.resolve(), figures.resolve(), out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    # A fresh build folder every time, outside the workspace: a killed build (or a TeX
    # process that outlived it) leaves nothing in it, and nothing a rerun reads. It becomes
    # out/build once latexmk has finished. (.build-* folders are what older versions left.)
    for stale in out.glob(".build-*"):
        shutil.rmtree(stale, ignore_errors=True)
    staging = Path(tempfile.mkdtemp(prefix="neatcomp-paper-"))
    try:
        return _compile(files, source, figures, out, staging, profile)
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def _compile(files: dict[str, str], source: Path, figures: Path, out: Path,
             staging: Path, profile: str | None) -> Path:
    generated = staging / "generated"
    generated.mkdir()
    for name, text in files.items():
        (generated / name).write_text(text)
    env = {**os.environ, "SOURCE_DATE_EPOCH": SOURCE_DATE_EPOCH,
           "TEXINPUTS": f"{generated}//:{figures}//:{source}//:",
           "BIBINPUTS": f"{source}//:"}
    cmd = ["latexmk", "-pdf", "-norc", "-interaction=nonstopmode", "-halt-on-error",
           "-file-line-error", f"-outdir={staging}", "main.tex"]
    parent = os.getpid()
    proc = subprocess.run(cmd, cwd=source, env=env, capture_output=True, text=True,
                          preexec_fn=lambda: die_with_parent(parent))
    os.chmod(staging, 0o777 & ~current_umask())  # mkdtemp makes it private
    shutil.rmtree(out / "build", ignore_errors=True)
    staging = Path(shutil.move(staging, out / "build"))
    generated = staging / "generated"
    log_path = staging / "main.log"
    log = log_path.read_text(errors="replace") if log_path.exists() else ""
    if proc.returncode != 0:
        errors = [line for line in log.splitlines() if line.startswith(str(source)) or
                  line.startswith("!")]
        raise PaperError("latexmk failed (log: {}):\n{}".format(
            log_path, "\n".join(errors[:20]) or proc.stdout[-3000:]))
    check_log(log)
    problems = reader_problems(files, log, staging / "main.pdf", profile)
    (generated / READCHECK).write_text("\n".join(problems or [CLEAN]) + "\n")
    if problems:
        print(f"paper: {len(problems)} problems a reader would see (generated/{READCHECK}):\n  "
              + "\n  ".join(problems[:10]), file=sys.stderr)
    final = out / "generated"
    old = out / ".generated.old"
    shutil.rmtree(old, ignore_errors=True)
    if final.exists():
        final.rename(old)
    generated.rename(final)
    shutil.rmtree(old, ignore_errors=True)
    pdf = out / "main.pdf"
    write_atomic(pdf, (staging / "main.pdf").read_bytes())
    return pdf


def reader_problems(files: dict[str, str], log: str, pdf: Path,
                    profile: str | None) -> list[str]:
    """What a reader of the PDF would trip on (neatcomp.readcheck): the log's overfull boxes,
    generated tables with no rows, and the problems of its text."""
    text = subprocess.run(["pdftotext", str(pdf), "-"], capture_output=True, text=True,
                          check=True).stdout
    words = " ".join(text.replace("\u2212", "-").split()).split(PARAMS_CAPTION)[0]
    return (readcheck.overfull(log)
            + [f"{name}: table {label} has no rows" for name, tex in sorted(files.items())
               for label in readcheck.empty_tables(tex)]
            + readcheck.text_problems(words, profile))


def check_tools() -> None:
    missing = [t for t in TOOLS if shutil.which(t) is None]
    if missing:
        raise PaperError(f"{', '.join(missing)} not found; {INSTALL_HINT}")


def run(params: dict, results: Path = RESULTS, figures: Path = FIGURES, source: Path = PAPER,
        out: Path = PAPER) -> Path:
    check_tools()
    # what the results were computed from: every section but how the stages ran (untracked)
    params = {k: v for k, v in params.items() if k != "execution"}
    return build(render(read_data(params, results, figures)), source, figures, out,
                 params["profile_name"])


def stage(params) -> None:
    start = time.perf_counter()
    try:
        pdf = run(params.raw)
    except PaperError as err:
        print(f"paper: {err}", file=sys.stderr)
        raise SystemExit(1) from err
    print(f"paper: wrote {pdf} in {time.perf_counter() - start:.1f} s")


if __name__ == "__main__":
    main(stage)

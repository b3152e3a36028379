"""End to end: the smoke profile through DVC in a temporary copy of the repository."""

import contextlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path
from unittest import mock

import pandas as pd
import pytest
import yaml

from stages.pipeline import FIGURE_IDS, TABLES
from tests.stages.exps import experiments
from tests.stages.smoke import (
    READS,
    REPO,
    _copy_repo,
    _dvc,
    _env,
    _kinds,
    _leaves,
    _outputs,
    _ran,
    _sh,
    _stale,
    _target,
    _tracked,
)


@pytest.mark.slow
def test_smoke_profile_builds_every_figure_and_table(smoke_repo):
    for fid in FIGURE_IDS:
        for ext in ("pdf", "png"):
            path = smoke_repo / "figures" / f"{fid}.{ext}"
            assert path.exists() and path.stat().st_size > 5000, path
        data = pd.read_csv(smoke_repo / "figures" / f"{fid}.csv")
        assert len(data) > 1, fid
    assert len(FIGURE_IDS) == 16
    params = yaml.safe_load((smoke_repo / "params.yaml").read_text())
    # F4's ceiling is its own labelled series at its own levels; F15 has a point per
    # (budget, sampling mode) with the budget from that experiment's own sizes
    f4 = pd.read_csv(smoke_repo / "figures" / "F4.csv", dtype={"setting": str})
    ceiling = params["experiments"]["and_ceiling"]
    assert set(f4[f4.operator == "learned_exact"].setting) == {str(x) for x in ceiling["settings"]}
    f15 = pd.read_csv(smoke_repo / "figures" / "F15.csv")
    want = {(m, e["neat"]["generations"], e["neat"]["population"])
            for name, e in params["experiments"].items() if e["axis"] == "sampling"
            for m in e["settings"]}
    assert set(zip(f15.sampling, f15.generations, f15.population, strict=True)) == want
    assert (f15.diff_ci_lo <= f15["diff"]).all() and (f15["diff"] <= f15.diff_ci_hi).all()
    run = json.loads((smoke_repo / "results" / "operators" / "budget_small" / "exact" / "and" /
                      "run0" / "run.json").read_text())
    assert run["sampling"] == "exact" and run["neat"]["generations"] == 2
    study = yaml.safe_load((smoke_repo / "params.yaml").read_text())["protocol_study"]
    drawn = pd.read_csv(smoke_repo / "figures" / "F14.csv")
    for learner in study["learners"]:
        for definition in study["definitions"]:
            summary = json.loads((smoke_repo / "results" / "protocol" /
                                  f"{learner}-{definition}" / "summary.json").read_text())
            assert set(summary["facts"]) == {"a", "b", "c", "d"}
            mine = drawn[(drawn.learner == learner) & (drawn.definition == definition)]
            # a pair is drawn at every level exactly when its N was reached
            assert len(mine) == (4 * len(study["levels"]) if summary["n"] > 0 else 0)
    for exp in [t.name for t, _ in TABLES]:
        stats = pd.read_csv(smoke_repo / "results" / "stats" / f"{exp}.csv")
        assert len(stats) >= 1 and stats["p"].between(0, 1).all()
        assert set(stats["marker"]) <= {"ns", "*", "**", "***", "****"}
    for level in ("0.5", "1.0"):
        wvf = smoke_repo / "results" / "wvf" / "boxman" / f"p{level}" / "s0.npz"
        assert wvf.exists() and wvf.stat().st_size > 10_000, wvf
        assert (smoke_repo / "results" / "boxman" / "nets" / f"p{level}" / "s0.pt").exists()
        metrics = yaml.safe_load((smoke_repo / "results" / "metrics" /
                                  f"boxman_wvf_p{level}.json").read_text())
        assert len(metrics["seeds"]["0"]["checkpoint_sha256"]) == 64
    tests = pd.read_csv(smoke_repo / "results" / "stats" / "transfer_tests.csv")
    steps = tests[tests.metric == "env_steps"].groupby("operator")["value"]
    assert (steps.max()[["fixed", "zero_shot", "zero_shot_scaled"]] == 0).all()
    assert (steps.min()[["boxman", "finetune"]] > 0).all()
    tuned = yaml.safe_load((smoke_repo / "results" / "transfer" / "finetune" / "run0" /
                            "summary.json").read_text())
    assert tuned["initial_genomes_from"].endswith("and_optimality/0.3/and/run0")
    assert tuned["env_steps"] == tuned["training_env_steps"] + tuned["validation_env_steps"]
    claims = pd.read_csv(smoke_repo / "results" / "claims.csv")
    assert {"C4.5", "C4.6a", "C4.7a", "C4.8a", "C4.9a", "C5.3a", "C5.4a", "C5.4d",
            "C5.4f", "C6.1a"} <= set(claims["claim"])
    assert set(claims["verdict"]) <= {"reproduced", "contradicted", "inconclusive",
                                      "untestable", "not measured"}
    assert set(claims["thesis_verdict"].dropna()) <= {"reproduced", "not reproduced", "--"}
    # n counts independent units: transfer's runs share the Boxman WVF seeds
    transfer = claims[(claims.experiment == "transfer") & (claims.kind != "by_design")]
    assert (transfer.n <= 2).all() and transfer.unit.str.startswith("WVF seeds").all()
    assert "mellowmax" not in set(claims.operator)  # shown once, as LogSumExp
    assert (claims[claims.claim == "C5.4f"].verdict == "untestable").all()
    fits = json.loads((smoke_repo / "results" / "symbolic.json").read_text())["runs"]
    assert [f["run"] for f in fits] == [0, 1]  # C4.5 over every run of the 100% AND


@pytest.mark.slow
def test_neatcomp_repro_records_the_profile_and_plain_dvc_repro_gives_the_same_bytes(
        smoke_repo, tmp_path):
    """The parallel smoke run left DVC's records complete and the run recorded as an
    experiment; a plain serial `dvc repro` of two experiments' statistics in a fresh copy (every
    kind of Four Rooms stage from N to the tests) writes byte for byte what it wrote. (Before
    the tests that change the smoke workspace's params.)"""
    out = (smoke_repo.parent / "repro.out").read_text()
    assert "0 failed, 0 not run" in out
    assert _stale(smoke_repo) == set()
    # recorded as an experiment of the profile by `dvc exp save`
    assert re.search(r"recorded as experiment \S+ \(profile=smoke\) by `dvc exp save`", out)
    exps = _sh(_dvc("exp", "list", "--name-only"), smoke_repo).stdout.split()
    assert len(exps) == 1, exps
    (tmp_path / "serial").mkdir()
    repo = _copy_repo(tmp_path / "serial")
    targets = [_target(repo, f"stats@{e}") for e in ("and_optimality", "nonviable")]
    ran = _sh(_dvc("repro", *targets), repo).stdout
    assert _kinds(ran) == {"code", "convergence", "wvf_fr9", "wvf_optimal",
                           "operator_and_optimality", "test_and_optimality",
                           "operator_nonviable", "test_nonviable", "stats"}
    parallel, serial = _outputs(smoke_repo), _outputs(repo)
    assert set(serial) <= set(parallel)
    differ = [f for f in serial if serial[f] != parallel[f]]
    assert not differ, differ[:10]
    assert len(serial) > 50 and len(parallel) > 300


def _pdf_text(pdf: Path) -> str:
    """The PDF's words, one space apart, with math's minus sign as '-'."""
    if shutil.which("pdftotext") is None:
        pytest.fail("pdftotext not found (poppler-utils; `make test` installs it as root)")
    out = _sh(["pdftotext", str(pdf), "-"], pdf.parent).stdout
    return " ".join(out.replace("\u2212", "-").split())


def _headline_numbers(results: Path) -> list[str]:
    """Means of the F4, F9 and F12 headline comparisons as the paper prints them."""
    numbers = []
    for exp, ops in (("and_optimality", ["learned"]), ("slip", ["learned"]),
                     ("transfer", ["zero_shot", "zero_shot_scaled", "boxman", "finetune"])):
        stats = pd.read_csv(results / "stats" / f"{exp}.csv")
        for r in stats[stats.operator.isin(ops)].itertuples():
            numbers += [f"{r.mean:.3f}", f"{r.mean_fixed:.3f}"]
    return numbers


@pytest.mark.slow
def test_smoke_profile_builds_the_paper(smoke_repo):
    pdf = smoke_repo / "paper" / "main.pdf"
    assert pdf.exists() and pdf.read_bytes().startswith(b"%PDF")
    log = (smoke_repo / "paper" / "build" / "main.log").read_text(errors="replace")
    assert "undefined" not in log.lower(), [line for line in log.splitlines()
                                            if "undefined" in line.lower()]
    assert "Overfull" not in log  # every table fits the text width
    # nothing a reader would trip on (issue 39): the paper stage's own reading of its PDF
    from stages.paper import CLEAN, READCHECK

    readcheck = smoke_repo / "paper" / "generated" / READCHECK
    assert readcheck.read_text().strip() == CLEAN, readcheck.read_text()
    text = _pdf_text(pdf)
    missing = [n for n in _headline_numbers(smoke_repo / "results") if n not in text]
    assert not missing, missing
    assert "smoke profile" in text and "C4.6a" in text and "C5.4f" in text
    # the claims at two scales: the stored default profile's beside the smoke run's
    scales = "stored verdict (store/claims/default.json) beside this run's (smoke)"
    assert scales in text.replace("\u2019", "'")
    generated = {p.name for p in (smoke_repo / "paper" / "generated").iterdir()}
    assert {"gen-results.tex", "gen-claims.tex", "gen-scales.tex", "gen-summary.tex",
            "gen-cost.tex", "gen-params.tex", "gen-why.tex"} <= generated
    # every stage but the paper and the code fingerprints recorded its cost, and the
    # paper's cost table adds them up
    timings = list((smoke_repo / "results" / "timings").glob("*.json"))
    stages = _sh(_dvc("stage", "list", "--all", "--name-only"), smoke_repo).stdout.split()
    assert len(timings) == len(stages) - 2


@pytest.mark.slow
def test_changing_one_result_changes_the_paper(smoke_repo, tmp_path):
    from stages.paper import run

    params = yaml.safe_load((smoke_repo / "params.yaml").read_text())
    source = smoke_repo / "paper"
    # the same results give the same bytes
    same = run(params, smoke_repo / "results", smoke_repo / "figures", source, tmp_path / "same")
    assert same.read_bytes() == (source / "main.pdf").read_bytes()
    # one changed result: its number and the sentence stating its direction follow it
    results = tmp_path / "results"
    shutil.copytree(smoke_repo / "results", results)
    path = results / "stats" / "transfer.csv"
    stats = pd.read_csv(path, dtype={"setting": str})
    row = stats.index[stats.operator == "finetune"][0]
    stats.loc[row, ["mean", "p", "paired_p", "marker", "diff"]] = [9.876, 0.001, 0.001, "***",
                                                                    9.0]
    stats.to_csv(path, index=False)
    changed = _pdf_text(run(params, results, smoke_repo / "figures", source, tmp_path / "new"))
    original = _pdf_text(source / "main.pdf")
    assert "9.876" in changed and "9.876" not in original
    assert "The fine-tuned AND beats min" in changed


def test_paper_without_tex_says_what_to_install(tmp_path):
    (tmp_path / "params.yaml").symlink_to(REPO / "params.yaml")
    (tmp_path / "bin").mkdir()
    env = _env()
    env["PATH"] = str(tmp_path / "bin")
    env["PYTHONPATH"] = str(REPO)
    proc = subprocess.run([sys.executable, "-m", "stages.paper"], cwd=tmp_path, env=env,
                          capture_output=True, text=True)
    assert proc.returncode == 1
    assert "latexmk" in proc.stderr and "apt-get install" in proc.stderr
    assert not (tmp_path / "paper").exists()


@pytest.mark.slow
def test_second_repro_runs_nothing_and_status_is_clean(smoke_repo):
    out = _sh(_dvc("repro"), smoke_repo).stdout
    assert "Running stage" not in out
    status = _sh(_dvc("status"), smoke_repo).stdout
    assert "up to date" in status


@pytest.mark.slow
def test_every_stage_tracks_exactly_the_params_it_reads(smoke_repo):
    tracked = _tracked(smoke_repo)
    reads_dir = smoke_repo.parent / READS
    params = yaml.safe_load((smoke_repo / "params.yaml").read_text())
    wrong = {}
    for stage, keys in tracked.items():
        if stage == "paper":  # not timed, so not recorded: it reads every section
            assert {k.split(".")[0] for k in keys} == set(params) - {"execution"}
            continue
        if stage == "code":  # the code fingerprints read no params
            assert keys == set()
            continue
        # execution settings are read but deliberately not tracked
        read = {k for k in json.loads((reads_dir / f"{stage}.json").read_text())
                if not k.startswith("execution.")}
        read = set().union(*(_leaves(_get_from(params, k), k) for k in read)) if read else set()
        if read != keys:
            wrong[stage] = {"read, not tracked": sorted(read - keys),
                            "tracked, not read": sorted(keys - read)}
    assert not wrong, json.dumps(wrong, indent=1)


def _changed(value):
    """Another value of the same kind (DVC compares values; validity does not matter)."""
    if isinstance(value, bool):
        return not value
    if isinstance(value, (int, float)):
        return value + 1
    if isinstance(value, list):
        return value + value[-1:] if value else [0]
    return f"{value}_changed"


def _nodes(tree, prefix="") -> dict:
    """Every node of a parsed params file by its dotted path, as dpath.get names them."""
    out = {}
    for key, value in tree.items():
        path = f"{prefix}{key}"
        out[path] = value
        if isinstance(value, dict):
            out.update(_nodes(value, path + "."))
    return out


@contextlib.contextmanager
def _params_status(repo: Path):
    """A function naming the stages whose params DVC finds changed: each stage's
    ParamsDependency.status(), DVC's own comparison with dvc.lock, on one loaded index;
    params.yaml is parsed once per content, not once per stage, and a key is looked up in a
    table of the file's nodes made once per content (DVC's dpath.get walks the whole tree
    for each key of each stage; the table gives what it gives, checked on the first
    content for every key, and dpath answers any key not in it)."""
    from dvc.dependency import param
    from dvc.repo import Repo

    parsed, load_path, get = {}, param.load_path, param.dpath.get
    state = {"nodes": None, "checked": False}

    def load_once(path, fs, **kwargs):
        text = Path(path).read_bytes()
        if text not in parsed:
            parsed.clear()
            parsed[text] = load_path(path, fs, **kwargs)
            state["nodes"] = _nodes(parsed[text])
        return parsed[text]

    def get_from_nodes(config, key, **kwargs):
        nodes = state["nodes"]
        if config is not next(iter(parsed.values()), None) or key not in nodes:
            return get(config, key, **kwargs)
        return nodes[key]

    with Repo(str(repo)) as dvc_repo, mock.patch.object(param, "load_path", load_once), \
            mock.patch.object(param.dpath, "get", get_from_nodes):
        deps = [(stage.name, dep) for stage in dvc_repo.index.stages for dep in stage.deps
                if isinstance(dep, param.ParamsDependency)]

        def stale():
            names = {name for name, dep in deps if dep.status()}
            if not state["checked"]:  # the table agrees with dpath on every tracked key
                config = next(iter(parsed.values()))
                for key in sorted({k for _, dep in deps for k in dep.params}):
                    assert get_from_nodes(config, key, separator=".") == get(
                        config, key, separator="."), key
                state["checked"] = True
            return names

        yield stale


@pytest.mark.slow
def test_changing_each_param_stales_exactly_the_stages_that_track_it(smoke_repo):
    """Every leaf key of the smoke params, changed alone, makes stale exactly the stages whose
    dvc.lock params include it; execution settings none. Every key through DVC's params
    comparison; some also through ``dvc status``."""
    assert _stale(smoke_repo) == set()
    path = smoke_repo / "params.yaml"
    original = path.read_text()
    params = yaml.safe_load(original)
    tracked = _tracked(smoke_repo)
    keys = sorted(k[1:] for k in _leaves(params, ""))  # without the leading dot
    # a whole dvc status for the first key, and one of the dvc.yaml files that interpolate it
    # for each key a dvc.yaml interpolates (those change commands and stage lists, which no
    # params comparison sees)
    files = {str(p.relative_to(smoke_repo)): p.read_text() for p in [
        smoke_repo / "dvc.yaml", *sorted(smoke_repo.glob("pipelines/*/dvc.yaml"))]}
    stages_in = {f: set(yaml.safe_load((smoke_repo / f).with_suffix(".lock").read_text())
                        ["stages"]) for f in files}
    templated = set(re.findall(r"\$\{((?!item\b)[\w.]+)\}", "".join(files.values())))

    def templates(key):
        return [t for t in templated if key == t or key.startswith(t + ".")]

    def interpolating(key):
        return [f for f, text in files.items() if any("${" + t + "}" in text
                                                      for t in templates(key))]

    # (one experiment's key per template, axis and env: the generator writes the blocks of
    # experiments on one axis and env alike)
    by_template = {}
    for k in filter(templates, keys):
        parts = k.split(".")
        if parts[0] == "experiments":
            parts[1] = "{axis}/{env}".format(**params["experiments"][parts[1]])
        by_template.setdefault(".".join(parts), k)
    whole = {keys[0]} | set(by_template.values())
    wrong, checked = {}, 0
    try:
        with _params_status(smoke_repo) as params_stale:
            for key in keys:
                changed = yaml.safe_load(original)
                node = changed
                *parents, last = key.split(".")
                for part in parents:
                    node = node[part]
                node[last] = _changed(node[last])
                path.write_text(yaml.safe_dump(changed, sort_keys=False))
                want = {s for s, ks in tracked.items() if key in ks}
                got = params_stale()
                if key == keys[0]:
                    assert _stale(smoke_repo) == got, key
                elif key in whole:
                    where = interpolating(key)
                    assert _stale(smoke_repo, where) == got & set().union(
                        *(stages_in[f] for f in where)), (key, where)
                checked += 1
                if key.startswith("execution."):
                    want = set()
                elif not want:
                    wrong[key] = "no stage reads it"
                if got != want:
                    wrong[key] = {"stale, not tracking": sorted(got - want),
                                  "tracking, not stale": sorted(want - got)}
    finally:
        path.write_text(original)
    assert not wrong, json.dumps(wrong, indent=1)
    assert checked == len(keys) > 150
    print(f"param tracking: {checked} keys checked, {len(whole)} through dvc status")


def _processes(needle: str, repo: Path) -> list[int]:
    """Live (not zombie) processes working in ``repo`` whose command line contains ``needle``
    (tests running beside this one, in their own copies, have theirs)."""
    found = []
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            cmd = (proc / "cmdline").read_bytes().replace(b"\0", b" ").decode()
            state = (proc / "stat").read_text().rsplit(")", 1)[1].split()[0]
            cwd = (proc / "cwd").resolve()
        except OSError:
            continue
        if needle in cmd and state != "Z" and int(proc.name) != os.getpid() \
                and cwd.is_relative_to(repo.resolve()):
            found.append(int(proc.name))
    return found


def _parent(pid: int) -> int:
    try:
        return int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])
    except OSError:
        return -1


def _kill_stage_after(repo: Path, stage: str, seconds: float):
    """Start ``dvc repro --force -s STAGE`` with /bin/sh as DVC's shell, kill -9 the process
    DVC started for the stage after ``seconds``, and return DVC's exit status once it has given
    up. dvc.yaml's commands start with ``exec``, so even under Debian's /bin/sh (dash) the
    process killed is the stage itself, with its NEAT workers below it, which must not outlive
    it."""
    dvc = subprocess.Popen(_dvc("repro", "--force", "-s", _target(repo, stage)), cwd=repo,
                           env=_env(SHELL="/bin/sh"),
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    needle = f"stages.timed {stage}"
    deadline = time.time() + 120
    while not _processes(needle, repo) and time.time() < deadline and dvc.poll() is None:
        time.sleep(0.1)
    time.sleep(seconds)
    victims = [pid for pid in _processes(needle, repo) if _parent(pid) == dvc.pid]
    assert len(victims) == 1, f"{stage} did not start"
    os.kill(victims[0], signal.SIGKILL)
    return dvc.wait(timeout=60), needle


def _run_files(folder: Path) -> dict[str, bytes]:
    """A NEAT run folder's files but its cost (timing.json), as bytes."""
    return {str(f.relative_to(folder)): f.read_bytes() for f in sorted(folder.rglob("*"))
            if f.is_file() and f.name != "timing.json"}


@pytest.mark.slow
def test_a_forced_rerun_with_the_same_results_leaves_everything_up_to_date(smoke_repo):
    """A stage's cost is no result: rerunning stages (their timing records change) makes
    nothing after them stale, the paper included."""
    for stage in ("operator_and_optimality@0.3-and-0", "wvf_boxman@0.5", "convergence@fr9"):
        _sh(_dvc("repro", "-f", "-s", _target(smoke_repo, stage)), smoke_repo)
    assert _stale(smoke_repo) == set()


@pytest.mark.slow
def test_a_killed_operator_stage_leaves_no_process_and_reruns_identically(smoke_repo):
    path = smoke_repo / "params.yaml"
    original = path.read_text()
    params = yaml.safe_load(original)
    params["neat"].update(generations=400, population=40)
    params["execution"]["n_jobs"] = 2
    stage = "operator_slip@fr9_slip05-and-0"
    out = smoke_repo / "results" / "operators" / "slip" / "fr9_slip05" / "and" / "run0"
    try:
        path.write_text(yaml.safe_dump(params, sort_keys=False))
        _sh(_dvc("repro", "-s", _target(smoke_repo, stage)), smoke_repo)
        uninterrupted = _run_files(out)
        status, needle = _kill_stage_after(smoke_repo, stage, 3.0)
        assert status != 0
        time.sleep(0.5)
        assert not _processes(needle, smoke_repo), "a process of the killed stage survived"
        _sh(_dvc("repro", "-s", _target(smoke_repo, stage)), smoke_repo)
        assert _run_files(out) == uninterrupted
    finally:
        path.write_text(original)
    _sh(_dvc("repro"), smoke_repo)  # back to the smoke results, from DVC's run-cache
    assert _stale(smoke_repo) == set()


@pytest.mark.slow
def test_a_killed_paper_stage_does_not_block_the_rerun(smoke_repo):
    dvc = subprocess.Popen(_dvc("repro", "-s", "--force", "paper"), cwd=smoke_repo, env=_env(),
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 60
    while not _processes("latexmk", smoke_repo) and time.time() < deadline:
        time.sleep(0.05)
    time.sleep(1.0)
    stage = [p for p in _processes("stages.paper", smoke_repo) if p != dvc.pid]
    assert stage, "the paper stage did not start latexmk"
    for pid in stage:
        os.kill(pid, signal.SIGKILL)
    assert dvc.wait(timeout=60) != 0
    time.sleep(1.0)
    assert not _processes("latexmk", smoke_repo), "latexmk outlived the killed paper stage"
    _sh(_dvc("repro"), smoke_repo)
    assert (smoke_repo / "paper" / "main.pdf").read_bytes().startswith(b"%PDF")
    assert _stale(smoke_repo) == set()


@pytest.mark.slow
def test_the_headline_is_the_one_metrics_file_and_reads_at_a_glance(smoke_repo):
    shown = json.loads(_sh(_dvc("metrics", "show", "--json"), smoke_repo).stdout)
    files = shown[""]["data"] if "" in shown else next(iter(shown.values()))["data"]
    assert list(files) == ["results/headline.json"]

    def count(node):
        return sum(count(v) for v in node.values()) if isinstance(node, dict) else 1

    headline = files["results/headline.json"]["data"]
    assert count(headline) <= 40
    assert headline["profile"] == "smoke" and headline["protocol"] == "reference/policy"
    claims = pd.read_csv(smoke_repo / "results" / "claims.csv")
    thesis = claims[~claims.ours]  # the headline counts the thesis' rows, not ours
    assert sum(headline["claims"].values()) == len(thesis)
    for outcome in ("reproduced", "contradicted", "inconclusive", "untestable"):
        assert headline["claims"][outcome] == (thesis.verdict == outcome).sum()
    stats = pd.read_csv(smoke_repo / "results" / "stats" / "and_optimality.csv",
                        dtype={"setting": str})
    row = stats[(stats.operator == "learned") & (stats.setting == "0.3")].iloc[0]
    assert headline["F4"] == round(row["diff"], 4)  # smoke's nearest level to 60%
    assert "F4 AND learned at 0.3" in (smoke_repo / "results" / "headline.txt").read_text()
    assert set(headline["verdict"]) == {"F4", "F6", "F7", "F8", "F9", "F10", "F11", "F12"}
    assert headline["cpu_h"] > 0


@pytest.mark.slow
def test_neatcomp_claims_reads_the_smoke_results(smoke_repo):
    out = _sh([sys.executable, "-m", "neatcomp.cli", "claims"], smoke_repo).stdout
    lines = out.splitlines()
    assert max(map(len, lines)) <= 100
    claims = pd.read_csv(smoke_repo / "results" / "claims.csv")
    for claim in claims.claim.unique():
        assert any(line.startswith(f"{claim} ") for line in lines), claim
    again = claims.protocol == "thesis"  # judged again under the thesis' WVF protocol
    assert again.any()
    for name, part in [("thesis", claims[~claims.ours & ~again]),
                       ("under the thesis protocol", claims[again])]:
        counts = [line for line in lines if line.startswith(f"{name}: ")]
        assert len(counts) == 1 and counts[0].startswith(
            f"{name}: {part.claim.nunique()} claims at {len(part)} settings"), counts
    other = smoke_repo.parent / "other_results"
    other.mkdir(exist_ok=True)
    changed = claims.copy()
    changed.loc[0, "verdict"] = ("contradicted" if changed.loc[0, "verdict"] == "reproduced"
                                 else "reproduced")
    changed.to_csv(other / "claims.csv", index=False)
    out = _sh([sys.executable, "-m", "neatcomp.cli", "claims", "--compare", str(other)],
              smoke_repo).stdout
    lines = out.splitlines()
    assert max(map(len, lines)) <= 100
    assert sum(line.startswith("*    ") for line in lines) == 1


def _flat_metrics(repo: Path) -> dict:
    """The workspace's headline metrics as `dvc exp show` names them (nested keys dotted)."""
    metrics = json.loads((repo / "results" / "headline.json").read_text())
    return pd.json_normalize(metrics).iloc[0].to_dict()


def _ran_by_neatcomp(out: str) -> list[str]:
    """The stages a `neatcomp repro` / `neatcomp exp run` output says it ran, by name."""
    return re.findall(r"\] (\S+): ran in ", out)


def _experiments(repo: Path) -> dict:
    return experiments(_sh(_dvc("exp", "show", "--json"), repo).stdout)


@pytest.mark.slow
def test_exp_run_of_one_neat_param_reruns_only_what_it_reaches(smoke_repo):
    """`neatcomp exp run -S` of one experiment's own NEAT size reruns that experiment's runs
    and what reads them, nothing else (that every param reaches exactly the stages tracking it
    is the param-tracking test's). It records the experiment `dvc exp run -S` records: a plain
    `dvc exp run` of the same params afterwards runs nothing, and `dvc exp show` has the same
    params and metrics for both; `dvc exp apply` of it leaves `dvc status` clean; `dvc exp
    show` and `dvc plots diff` say what moved."""
    _sh(["git", "add", "-A"], smoke_repo)
    _sh(["git", "commit", "-qm", "smoke results"], smoke_repo)
    before = _flat_metrics(smoke_repo)
    key = "experiments.and_ceiling.neat.population"  # smoke: 10 (a new population, new results)
    sets = ["-S", "profile=smoke", "-S", f"{key}=20"]
    out = _sh([sys.executable, "-m", "neatcomp.cli", "exp", "run", *sets, "--name", "fast",
               "--workers", "2"], smoke_repo).stdout
    ran = _ran_by_neatcomp(out)
    assert {name.split("@")[0] for name in ran} == {
        "operator_and_ceiling", "test_and_ceiling", "stats", "figure_F4", "claims",
        "figure_F16", "headline", "paper"}, out
    stats = [name for name in ran if name.startswith("stats@")]
    assert stats == ["stats@and_ceiling"], stats
    assert "recorded as experiment fast" in out, out
    params = yaml.safe_load((smoke_repo / "params.yaml").read_text())
    assert params["experiments"]["and_ceiling"]["neat"]["population"] == 20
    assert params["profile_name"] == "smoke"
    plain = _sh(_dvc("exp", "run", *sets, "--name", "plain"), smoke_repo).stdout
    assert _ran(plain) == [], plain
    exps = _experiments(smoke_repo)
    assert exps["fast"] == exps["plain"], (exps["fast"], exps["plain"])
    # what moved reads in a 160-column terminal once the data dependencies' hashes are
    # dropped (--only-changed lists every one that changed): the param and each headline
    # metric that moved (which ones is the run's: cpu_h, rounded, moves only with the timing)
    after = _flat_metrics(smoke_repo)
    moved = [name for name, value in after.items() if before.get(name) != value]
    table = _sh(_dvc("exp", "show", "--only-changed", "--drop", "^(results|figures|paper)",
                     "--no-pager"), smoke_repo, COLUMNS="160").stdout
    assert "\u2026" not in table and max(map(len, table.splitlines())) <= 160, table
    header = table.splitlines()[1].split()
    assert key in header and all(name in header for name in moved), (moved, table)
    assert not set(header) & (set(after) - set(moved)), table
    # every figure (and the data plots) of the workspace and of HEAD side by side
    plots = smoke_repo.parent / "plots"
    _sh(_dvc("plots", "diff", "HEAD", "--out", str(plots)), smoke_repo)
    html = (plots / "index.html").read_text()
    for fid in FIGURE_IDS:
        assert re.search(rf"workspace[^\"']*figures[_/]{fid}\.png", html), fid
        assert re.search(rf"HEAD[^\"']*figures[_/]{fid}\.png", html), fid
    for fid in ("F1", "F2", "F4", "F6", "F7", "F9"):  # the data plots, by their titles
        assert f"{fid}: " in html, fid
    # back to the committed smoke results, then the experiment applied: its params and
    # results, every stage current
    _sh(["git", "checkout", "-q", "--", "."], smoke_repo)
    _sh(_dvc("checkout", "-q", "--force"), smoke_repo)
    assert _flat_metrics(smoke_repo) == before
    _sh(_dvc("exp", "apply", "fast"), smoke_repo)
    params = yaml.safe_load((smoke_repo / "params.yaml").read_text())
    assert params["experiments"]["and_ceiling"]["neat"]["population"] == 20
    assert _flat_metrics(smoke_repo) == after
    assert _stale(smoke_repo) == set()


@pytest.mark.parametrize("change,needle", [
    (lambda p: p["neat"].update(population=-3), "neat.population"),
    (lambda p: p["neat"].update(populaton=10), "populaton"),
    (lambda p: p["experiments"]["and_optimality"].update(fitness="speed"),
     "experiments.and_optimality.fitness"),
])
def test_wrong_param_fails_naming_the_key_and_writes_nothing(tmp_path, change, needle):
    from stages.compose import compose

    params = compose(["profile=smoke"], REPO / "conf")
    change(params)
    (tmp_path / "params.yaml").write_text(yaml.safe_dump(params))
    env = _env()
    env["PYTHONPATH"] = str(REPO)
    proc = subprocess.run([sys.executable, "-m", "stages.operator", "--experiment",
                           "and_optimality", "--setting", "0.3", "--composition", "and",
                           "--run", "0"], cwd=tmp_path, env=env, capture_output=True,
                          text=True)
    assert proc.returncode == 2
    assert needle in proc.stderr
    assert not (tmp_path / "results").exists()


def _overrides(profile: str) -> dict:
    raw = yaml.safe_load((REPO / "conf" / "profile" / f"{profile}.yaml").read_text())
    return raw or {}


def _merge(base: dict, over: dict) -> dict:
    out = dict(base)
    for k, v in over.items():
        out[k] = _merge(base[k], v) if isinstance(v, dict) and isinstance(base.get(k), dict) \
            else v
    return out


@pytest.mark.parametrize("profile", ["default", "smoke", "paper"])
def test_profiles_state_only_what_differs_from_the_base(profile):
    from stages.compose import compose

    base = yaml.safe_load((REPO / "conf" / "base.yaml").read_text())
    over = _overrides(profile)
    # composing a profile is the base with the profile's keys replaced, nothing else
    assert compose([f"profile={profile}"], REPO / "conf") == _merge(base, over)
    # and the profile restates no value of the base
    for key in (k[1:] for k in _leaves(over, "")):
        value, known = base, True
        for part in key.split("."):
            known = known and isinstance(value, dict) and part in value
            value = value[part] if known else None
        assert known, f"{profile}.yaml: {key} is not a param of base.yaml"
        assert value != _get_from(over, key), f"{profile}.yaml restates {key}"


def _get_from(d: dict, key: str):
    for part in key.split("."):
        d = d[part]
    return d


def test_dvc_yaml_is_what_the_generator_writes():
    proc = _sh([sys.executable, "-m", "stages.dvcgen", "--check"], REPO, check=False)
    assert proc.returncode == 0, proc.stderr


def test_the_generator_finds_a_stale_or_orphaned_pipeline_file(tmp_path):
    from stages.dvcgen import render, stale_files

    params = yaml.safe_load((REPO / "params.yaml").read_text())
    texts = render(params)
    assert {str(p) for p in texts} == {"dvc.yaml"} | {
        f"pipelines/{group}/dvc.yaml" for group in ("wvf", "boxman_wvf", "protocol", "transfer",
                                                    "stats", "figures")} | {
        f"pipelines/{name}/dvc.yaml" for name in params["experiments"]}
    for path, text in texts.items():
        (tmp_path / path).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / path).write_text(text)
    assert stale_files(texts, tmp_path) == []
    (tmp_path / "pipelines" / "gone").mkdir()
    (tmp_path / "pipelines" / "gone" / "dvc.yaml").write_text("stages: {}\n")
    (tmp_path / "pipelines" / "slip" / "dvc.yaml").write_text("stages: {}\n")
    assert stale_files(texts, tmp_path) == [Path("pipelines/slip/dvc.yaml"),
                                            Path("pipelines/gone/dvc.yaml")]
    params["experiments"]["wvf"] = params["experiments"]["slip"]
    with pytest.raises(ValueError, match="experiments.wvf: the name is taken"):
        render(params)


def test_a_param_that_changes_the_pipelines_shape_is_refused(tmp_path):
    params = yaml.safe_load((REPO / "params.yaml").read_text())
    params["experiments"]["boxman"]["approximations"] = True
    (tmp_path / "params.yaml").write_text(yaml.safe_dump(params))
    shutil.copy(REPO / "dvc.yaml", tmp_path / "dvc.yaml")
    proc = subprocess.run([sys.executable, "-m", "stages.claims"], cwd=tmp_path,
                          env=_env(PYTHONPATH=str(REPO)), capture_output=True, text=True)
    assert proc.returncode == 2
    assert "experiments.boxman" in proc.stderr and "stages.dvcgen" in proc.stderr
    assert not (tmp_path / "results").exists()


def test_params_yaml_is_the_default_profile():
    from stages.compose import compose

    composed = compose([], REPO / "conf")
    assert yaml.safe_load((REPO / "params.yaml").read_text()) == composed
    for profile in ("smoke", "default", "paper"):
        from neatcomp.config import validate_params

        validate_params(compose([f"profile={profile}"], REPO / "conf"))


@pytest.mark.filterwarnings("ignore::DeprecationWarning")  # DVC's graph code
def test_each_experiments_statistics_depend_on_its_own_stages_only():
    """A dependency on a folder wider than a stage's own inputs (results/tests instead of
    results/tests/EXP) would make every experiment's statistics stale with any other."""
    import networkx as nx
    from dvc.repo import Repo

    graph = Repo(str(REPO)).index.graph
    by_name = {s.name: s for s in graph.nodes}
    experiments = yaml.safe_load((REPO / "params.yaml").read_text())["experiments"]
    for name in experiments:
        upstream = {s.name for s in nx.descendants(graph, by_name[f"stats@{name}"])}
        foreign = {u for u in upstream if u.startswith(("operator_", "test_", "stats", "pool"))
                   and not u.startswith((f"operator_{name}@", f"test_{name}@"))}
        assert not foreign, (name, sorted(foreign)[:5])
        assert {u.split("@")[0] for u in upstream} >= {f"operator_{name}", f"test_{name}"}



@pytest.mark.parametrize("profile", ["default", "paper"])
def test_each_stored_paper_reads_clean(profile):
    """Issue 39: the paper stage's reading of each stored profile's PDF (overfull boxes,
    empty tables, TeX printed as text, counts that disagree with their noun, missing values,
    another profile named as the document's) found nothing; read from the store's objects,
    with nothing restored."""
    from stages import store
    from stages.paper import CLEAN, READCHECK

    listed = store.records_dir(profile, REPO / store.STORE) / "figures.json"
    if "paper" not in json.loads(listed.read_text())["complete"]:
        pytest.skip(f"{profile}: the stored paper is not complete (it waits for stages not "
                    "stored yet)")
    text = store.stored_output(REPO, profile, f"paper/generated/{READCHECK}")
    assert text is not None, f"{profile}: the stored paper was built before its reader's check"
    assert text.decode().strip() == CLEAN, text.decode()


def test_the_stored_paper_results_hold_every_figure_they_call_complete():
    """store/paper/: each figure its records call complete is stored and current for this
    commit (every stage it needs: command, sources, params, dependencies, files in the
    remote); the incomplete ones are named in a warning."""
    import warnings

    from stages import store

    records = store.records_dir("paper", REPO / store.STORE)
    listed = records / "figures.json"
    claimed = json.loads(listed.read_text())["complete"] if listed.exists() else []
    report = store.check_profile(REPO, "paper")
    broken = {f: report.figures[f] for f in claimed if report.figures[f]}
    assert not broken, {f: (len(need), need[0], report.why[need[0]])
                        for f, need in broken.items()}
    if report.incomplete():
        warnings.warn(store.summary(report, "paper"), stacklevel=1)

"""A profile's results stored with the repository (``neatcomp store``), so that a fresh clone
restores them instead of recomputing them.

What is stored, under ``store/`` (git-tracked):

- ``store/dvc/``: the DVC remote ``store`` (``.dvc/config``; ``dvc remote modify --local store
  url s3://...`` points it anywhere else), filled by ``dvc push --run-cache``: every output's
  files and DVC's run-cache, so ``dvc exp run --pull -S profile=PROFILE`` restores each stored
  stage instead of running it;
- ``store/PROFILE/``: which results those are: the ``params.yaml`` they ran with, the run's
  lockfiles (``locks/``), what each NEAT run cost (``costs.json``: the run folders'
  ``timing.json``, which DVC does not store; the stages' own timing records are outputs)
  and the figures whose every stage is stored (``figures.json``).

:func:`save` stores a workspace's run of a profile, :func:`restore` puts it back in a
workspace (lockfiles in place, ``dvc pull`` from the remote), :func:`check` says, stage by
stage and figure by figure, whether what is stored is what the current code and params
would compute (each stage's command, source files and params as its lock entry recorded
them, its data dependencies what the stages that make them stored, every output's files in
the remote), and :func:`rerecord` re-records stored stages after a code change once a sample
of them, rerun, gave the same bytes.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
from collections import Counter
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath

import yaml

from neatcomp.io import write_atomic
from stages import code
from stages.paths import RESULTS

STORE = Path("store")
REMOTE = "store"
LOCKFILES = ("dvc.lock", "pipelines/*/dvc.lock")
BATCHES = "batches.json"  # scripts/paper_batch.py's log of its batches (read by the paper)
KEPT = (BATCHES,)  # records that a save keeps as they were
#: the stage kinds that evolve NEAT networks
NEAT_KINDS = ("operator_", "transfer_operator_", "fitness_curve")
#: ... and those that train WVFs: restoring stored results must never run one of them
COSTLY_KINDS = (*NEAT_KINDS, "protocol_study", "wvf_", "boxman_convergence", "convergence")


class StoreError(RuntimeError):
    """A one-line reason why the store cannot do what was asked (exit status 2)."""


def stored_result(path: str) -> bool:
    """Whether a repository path is part of the stored results (the remote and the
    profiles' records), not an input: store/claims/ is an input, the paper reads it."""
    return path.startswith(f"{STORE}/") and not path.startswith(f"{STORE}/claims/")


def records_dir(profile: str, store: Path = STORE) -> Path:
    return Path(store) / profile


def stored_profiles(store: Path = STORE) -> list[str]:
    return sorted(p.parent.name for p in Path(store).glob("*/locks"))


def lockfiles(root: Path) -> list[str]:
    """The workspace's lockfiles, relative to its root."""
    root = Path(root)
    found = [p for pattern in LOCKFILES for p in sorted(root.glob(pattern))]
    return [str(p.relative_to(root)) for p in found if p.is_file()]


def composed_params(profile: str, root: Path) -> str:
    """params.yaml as ``python -m stages.compose profile=PROFILE`` writes it in ``root``."""
    from stages.compose import compose, params_text

    try:
        return params_text(compose([f"profile={profile}"], Path(root) / "conf"))
    except ValueError as err:  # ParamsError: an unknown profile, a bad override
        raise StoreError(str(err)) from err


def kind(stage: str) -> str:
    """A stage's kind: its name before any ``@`` of a foreach, without a ``file:`` address."""
    return stage.rsplit(":", 1)[-1].split("@")[0]


def costly(stage: str) -> bool:
    return kind(stage).startswith(COSTLY_KINDS)


def _dvc(root: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    from stages.parallel import run_dvc

    proc = run_dvc(root, *args)
    if check and proc.returncode != 0:
        tail = (proc.stdout + proc.stderr).strip().splitlines()[-1:] or ["(no output)"]
        raise StoreError(f"`dvc {' '.join(args)}` failed in {root}: {tail[0]}")
    return proc


# --- costs: what NEAT runs cost, kept beside the DVC outputs ------------------------------

def _cost_files(root: Path) -> list[Path]:
    """The NEAT run folders' timing.json (in .dvcignore: a cost is no result, so DVC neither
    hashes nor stores it; the stages' own records, results/timings, are DVC outputs)."""
    return sorted((Path(root) / "results").rglob("timing.json"))


def read_costs(root: Path) -> dict[str, str]:
    return {str(f.relative_to(root)): f.read_text() for f in _cost_files(root)}


def write_costs(root: Path, costs: dict[str, str]) -> None:
    for rel, text in costs.items():
        path = Path(root) / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        write_atomic(path, text.encode())


# --- check --------------------------------------------------------------------------------

@dataclass
class Report:
    """Each stage of the profile's graph: ``stored`` (its lock entry is what the code and
    params compute now, and every output is in the remote), ``stale`` or ``missing``, with
    why; each figure's stages that are not ``stored`` (itself and all it needs)."""

    state: dict[str, str] = field(default_factory=dict)
    why: dict[str, str] = field(default_factory=dict)
    figures: dict[str, list[str]] = field(default_factory=dict)
    corrupt: dict[str, str | None] = field(default_factory=dict)  # restore: file: its output

    def complete(self) -> list[str]:
        return sorted((f for f, missing in self.figures.items() if not missing), key=_fig_key)

    def incomplete(self) -> list[str]:
        return sorted((f for f, missing in self.figures.items() if missing), key=_fig_key)

    def counts(self) -> Counter:
        return Counter(self.state.values())


def _fig_key(fid: str) -> tuple:
    return (0, int(fid[1:])) if fid[1:].isdigit() else (1, fid)


def _load_locks(records: Path) -> dict[str, dict]:
    """Stored lock entries by lockfile (relative path) and stage name."""
    out = {}
    for f in sorted((records / "locks").rglob("dvc.lock")):
        data = yaml.safe_load(f.read_text()) or {}
        out[str(f.relative_to(records / "locks"))] = data.get("stages", {})
    return out


def _norm(wdir: str, path: str) -> str:
    return os.path.normpath(os.path.join(wdir, path))


def _stored_files(entries, odb) -> tuple[dict[str, str], set[str]]:
    """Every file the stored outputs hold (repository path -> md5), from the remote's
    directory manifests, and the outputs whose files the remote lacks."""
    from dvc_data.hashfile.hash_info import HashInfo
    from dvc_data.hashfile.tree import Tree

    files: dict[str, str] = {}
    lacking: set[str] = set()
    for (wdir, out) in entries:
        path, md5 = _norm(wdir, out["path"]), out.get("md5")
        if not md5:
            lacking.add(path)
        elif md5.endswith(".dir"):
            try:
                tree = Tree.load(odb, HashInfo("md5", md5))
            except (FileNotFoundError, OSError, ValueError):
                lacking.add(path)
                continue
            for key, _, info in tree:
                files[str(PurePosixPath(path, *key))] = info.value
                if not odb.exists(info.value):
                    lacking.add(path)
        else:
            files[path] = md5
            if not odb.exists(md5):
                lacking.add(path)
    return files, lacking


def _expected_hash(path: str, files: dict[str, str], ordered: list[str]) -> str | None:
    """The md5 DVC gives ``path`` (a file, or a folder of stored files) from the stored
    outputs (``files``; ``ordered``: their paths sorted); None if no stored output holds
    anything there."""
    from bisect import bisect_left

    from dvc_data.hashfile.tree import Tree

    if path in files:
        return files[path]
    prefix = path.rstrip("/") + "/"
    lo, hi = bisect_left(ordered, prefix), bisect_left(ordered, prefix[:-1] + "0")
    if lo == hi:  # "0" follows "/": the paths below the folder lie in [lo, hi)
        return None
    tree = Tree.from_list([{"relpath": p[len(prefix):], "md5": files[p]}
                           for p in ordered[lo:hi]], hash_name="md5")
    tree.digest()
    return tree.hash_info.value


def check(workspace: Path, records: Path, odb=None) -> Report:
    """What of the graph of ``workspace`` (its params.yaml the profile's) ``records`` hold,
    current. ``odb``: the remote's object database (default: the workspace's remote
    ``store``)."""
    from dvc.repo import Repo

    from stages.parallel import address

    workspace, records = Path(workspace), Path(records)
    locks = _load_locks(records) if records.is_dir() else {}
    report = Report()
    with Repo(str(workspace)) as repo:
        odb = odb or repo.cloud.get_remote_odb(REMOTE, hash_name="md5")
        graph = repo.index.graph
        addr = {s: address(s, workspace) for s in graph}
        entry = {}
        for s in graph:
            lock = str(Path(os.path.relpath(s.dvcfile.path, workspace)).with_suffix(".lock"))
            entry[s] = locks.get(lock, {}).get(s.name)
        wdir = {s: os.path.relpath(s.wdir, workspace) for s in graph}
        outs = [(wdir[s], o) for s in graph if entry[s] for o in entry[s].get("outs", [])]
        files, lacking = _stored_files(outs, odb)
        ordered = sorted(files)
        produced = {_norm(wdir[s], o.def_path) for s in graph for o in s.outs}

        def made_by_stages(path):
            return any(p == path or p.startswith(path + "/") or path.startswith(p + "/")
                       for p in produced)

        @functools.cache
        def current(module):  # what the code stage writes for the code as it is now
            return code.fingerprint(module, workspace)

        def dep_hash(dep, path):  # what the dependency at ``path`` hashes to now
            module = fingerprinted(path)
            if module:
                return hashlib.md5(current(module).encode()).hexdigest()
            if made_by_stages(path):
                return _expected_hash(path, files, ordered)
            hi = dep.get_hash()
            return hi.value if hi else None

        def changed_code(path, ran):  # the first file of a fingerprint that changed
            try:
                with odb.fs.open(odb.oid_to_path(ran), "r") as f:
                    before = f.read()
            except (OSError, TypeError):
                return None
            changed = code.changed_files(before, current(fingerprinted(path)))
            return changed[0] if changed else None

        known: dict[str, str | None] = {}  # dependency hashes, by path
        for s in graph:
            e = entry[s]
            if e is None:
                report.state[addr[s]], report.why[addr[s]] = "missing", "not stored"
                continue
            why = _stage_differs(s, e, wdir[s], lacking, dep_hash, known, changed_code)
            report.state[addr[s]] = "stale" if why else "stored"
            if why:
                report.why[addr[s]] = why
        for fid, need in figure_stages(graph).items():
            # the code stage counts through the fingerprints each stage is checked on
            report.figures[fid] = sorted(addr[n] for n in need if n.name != code.STAGE
                                         and report.state[addr[n]] != "stored")
    return report


def figure_stages(graph) -> dict:
    """Each figure's stages in DVC's ``graph`` (the paper's too, as ``paper``): the figure's
    stage and every stage it needs."""
    import networkx as nx

    return {s.name.removeprefix("figure_"): {s} | nx.descendants(graph, s)
            for s in graph if s.name.startswith("figure_") or s.name == "paper"}


def fingerprinted(path: str) -> str | None:
    """The stage script whose code fingerprint (stages.code) is at ``path``, else None."""
    p = PurePosixPath(path)
    return p.stem if str(p.parent) == f"{RESULTS}/code" and p.suffix == ".json" else None


def _stage_differs(stage, e, wdir, lacking, dep_hash, known,
                   changed_code=lambda path, ran: None) -> str | None:
    """Why the stored lock entry ``e`` is not what ``stage`` computes now (None if it is);
    ``dep_hash(dep, path)`` is a dependency's hash now, memoised in ``known``;
    ``changed_code(path, ran)`` the file of a code fingerprint that changed since ``ran``."""
    from dvc.dependency.param import ParamsDependency as params_dep

    cmd = e.get("cmd")
    if cmd != stage.cmd:
        return "its command changed"
    stored_deps = {_norm(wdir, d["path"]): d.get("md5") for d in e.get("deps", [])}
    deps = [d for d in stage.deps if not isinstance(d, params_dep)]
    now = {_norm(wdir, d.def_path) for d in deps}
    if now != set(stored_deps):
        return f"its dependencies changed: {sorted(now ^ set(stored_deps))[:3]}"
    for d in deps:
        path = _norm(wdir, d.def_path)
        if path not in known:
            known[path] = dep_hash(d, path)
        if known[path] != stored_deps[path]:
            changed = fingerprinted(path) and changed_code(path, stored_deps[path])
            return f"{changed or path} differs from what it ran with"
    stored_params = e.get("params", {})
    for d in stage.deps:
        if isinstance(d, params_dep):
            values = d.read_params()
            ran = stored_params.get(d.def_path, {})
            changed = sorted(k for k in set(values) | set(ran) if values.get(k) != ran.get(k))
            if changed:
                return f"param {changed[0]} differs from what it ran with"
    stored_outs = [_norm(wdir, o["path"]) for o in e.get("outs", [])]
    if sorted(stored_outs) != sorted(_norm(wdir, o.def_path) for o in stage.outs):
        return "its outputs changed"
    missing = [p for p in stored_outs if p in lacking]
    if missing:
        return f"the remote lacks files of {missing[0]}"
    return None


def remote_odb(root: Path, url: Path | None = None):
    """The object database of the workspace's remote ``store``, as its DVC config has it
    (at ``url`` if given)."""
    from dvc.repo import Repo

    config = {"remote": {REMOTE: {"url": str(url)}}} if url is not None else None
    with Repo(str(root), config=config) as repo:
        return repo.cloud.get_remote_odb(REMOTE, hash_name="md5")


def stored_output(root: Path, profile: str, path: str, store: Path | None = None) -> bytes | None:
    """One file of a profile's stored outputs (``path`` from the repository root, inside an
    output folder or an output itself), read from its records and the store's objects with
    nothing restored; None if no stored output holds it."""
    files, odb = _stored_index(Path(root), profile, _store_dir(root, store))
    md5 = files.get(path)
    return None if md5 is None or not odb.exists(md5) else Path(odb.oid_to_path(md5)).read_bytes()


@functools.lru_cache(maxsize=4)
def _stored_index(root: Path, profile: str, folder: Path):
    """(every stored file's md5 by path, the store's object database) of a profile."""
    outs = [(".", out) for stages in _load_locks(records_dir(profile, folder)).values()
            for entry in stages.values() for out in entry.get("outs", [])]
    odb = remote_odb(root, folder / "dvc")
    return _stored_files(outs, odb)[0], odb


def _store_dir(root: Path, store: Path | None) -> Path:
    """The store's folder: ``store`` if given, else the workspace's own store/."""
    return Path(store) if store is not None else Path(root) / STORE


def check_profile(root: Path, profile: str, store: Path | None = None) -> Report:
    """:func:`check` of ``profile``'s records against the code of the workspace ``root``,
    whatever profile the workspace holds: in a scratch copy of its git-tracked files (the
    stored results aside) with the profile composed."""
    root = Path(root)
    store = _store_dir(root, store)
    records = records_dir(profile, store)
    with tempfile.TemporaryDirectory(prefix="neatcomp-check-") as tmp:
        scratch = tracked_copy(root, Path(tmp))
        (scratch / "params.yaml").write_text(composed_params(profile, root))
        return check(scratch, records, remote_odb(root))


def tracked_files(root: Path) -> list[str]:
    """The paths git's index holds in the workspace ``root`` (one `git ls-files`)."""
    listing = subprocess.run(["git", "ls-files", "-z"], cwd=root, capture_output=True,
                             check=True).stdout.decode()
    return [f for f in listing.split("\0") if f]


def tracked_copy(root: Path, dst: Path) -> Path:
    """The git-tracked files of the workspace ``root`` (not the stored results, no lockfiles)
    in ``dst``, a new git repository: the code as a fresh clone has it, nothing run."""
    for f in tracked_files(root):
        if not stored_result(f) and (root / f).is_file():
            (dst / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(root / f, dst / f)
    for rel in lockfiles(dst):
        (dst / rel).unlink()
    subprocess.run(["git", "init", "-q"], cwd=dst, check=True)
    return dst


# --- save / restore -----------------------------------------------------------------------

def _profile_params(root: Path, profile: str) -> str:
    """The workspace's params.yaml text, which must hold the profile's composed values."""
    params = (root / "params.yaml").read_text()
    if yaml.safe_load(params) != yaml.safe_load(composed_params(profile, root)):
        raise StoreError(f"{root / 'params.yaml'}: not the {profile} profile (`python -m "
                         f"stages.compose profile={profile}` composes other values); run the "
                         "profile there first")
    return params


def save(root: Path, profile: str, store: Path | None = None, out=sys.stdout) -> Report:
    """Store the workspace ``root``'s run of ``profile``: push its outputs and run-cache to
    the remote ``store`` and write the records (``store``, default ROOT/store) of what was
    stored. The workspace's params.yaml must be the profile's composition."""
    root = Path(root)
    store = _store_dir(root, store)
    params = _profile_params(root, profile)
    if not lockfiles(root):
        raise StoreError(f"{root}: no dvc.lock; nothing has run there to store")
    print(f"neatcomp store: pushing {root}'s outputs and run-cache to the remote "
          f"'{REMOTE}'", file=out, flush=True)
    _dvc(root, "push", "--run-cache", "-r", REMOTE)
    records = records_dir(profile, store)
    tmp = Path(tempfile.mkdtemp(prefix=f".{profile}-", dir=store))
    try:
        (tmp / "params.yaml").write_text(params)
        for kept in KEPT:  # what others write into the records
            if (records / kept).exists():
                shutil.copy2(records / kept, tmp / kept)
        for rel in lockfiles(root):
            (tmp / "locks" / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(root / rel, tmp / "locks" / rel)
        (tmp / "costs.json").write_text(json.dumps(read_costs(root), indent=0,
                                                   sort_keys=True) + "\n")  # text as is
        report = check(root, tmp)
        (tmp / "figures.json").write_text(json.dumps(
            {"complete": report.complete(), "incomplete": report.incomplete()}, indent=1)
            + "\n")
        old = store / f".{profile}-old"
        shutil.rmtree(old, ignore_errors=True)
        if records.exists():
            records.rename(old)
        tmp.rename(records)
        shutil.rmtree(old, ignore_errors=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(summary(report, profile), file=out)
    if report.state.get("claims") == "stored":  # params checked, claims current
        _write_claims(root, profile, store, out)
    return report


def save_claims(root: Path, profile: str, store: Path | None = None, out=sys.stdout) -> Path:
    """Store the workspace ``root``'s claims of ``profile`` (results/claims.json, as DVC's
    ``claims`` stage last recorded it) as store/claims/PROFILE.json, which every paper sets
    beside its own claims; results themselves need not be stored."""
    root = Path(root)
    _profile_params(root, profile)
    status = _dvc(root, "status", "claims", check=False)
    if status.returncode or "up to date" not in status.stdout:
        raise StoreError(f"{root}: the claims stage is not current (`dvc status claims`); run "
                         f"the {profile} profile there first")
    return _write_claims(root, profile, _store_dir(root, store), out)


def _write_claims(root: Path, profile: str, store: Path, out) -> Path:
    from stages.pipeline import stored_claims

    text = (root / "results" / "claims.json").read_bytes()
    if json.loads(text).get("profile") != profile:
        raise StoreError(f"{root / 'results/claims.json'}: not the {profile} profile's claims")
    dest = store / stored_claims(profile).relative_to(STORE)
    dest.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(dest, text)
    print(f"neatcomp store: {profile}'s claims stored as {dest}", file=out)
    return dest


def restore(root: Path, profile: str, store: Path | None = None, out=sys.stdout) -> Report:
    """Put ``profile``'s stored results into the workspace ``root``: its params.yaml composed,
    the stored lockfiles in place, the outputs pulled from the remote and checked out, the
    cost records written back. Returns what the store holds for the current code."""
    root = Path(root)
    store = _store_dir(root, store)
    records = records_dir(profile, store)
    if not (records / "locks").is_dir():
        raise StoreError(f"{records}: no stored results of the {profile} profile (stored: "
                         f"{stored_profiles(store) or 'none'})")
    write_atomic(root / "params.yaml", composed_params(profile, root).encode())
    for rel in lockfiles(root):
        (root / rel).unlink()
    for lock in sorted((records / "locks").rglob("dvc.lock")):
        rel = lock.relative_to(records / "locks")
        shutil.copy2(lock, root / rel)
    print(f"neatcomp store: pulling the {profile} profile's outputs from the remote "
          f"'{REMOTE}'", file=out, flush=True)
    # a partial store (a profile run in batches) leaves stages with no lock entry, whose
    # outputs DVC counts as missing; what is stored but absent shows in the check below
    folder = local_remote(root)
    if folder is None:  # a remote elsewhere (s3, ...): DVC checks what it transfers
        _dvc(root, "pull", "-r", REMOTE, "--allow-missing")
        report = check(root, records)
    else:
        with sound_copy(root, folder) as (copy, corrupt):
            _pull(root, copy, holes=bool(corrupt))
            report = check(root, records, remote_odb(root, copy))
            report.corrupt = corrupt_outputs(corrupt, records, copy)
        for stage, why in report.why.items():
            lacking = why.removeprefix("the remote lacks files of ")
            if any(p == lacking or p.startswith(lacking + "/")
                   for p in filter(None, report.corrupt.values())):
                report.why[stage] = f"a stored file of {lacking} is corrupt"
    write_costs(root, json.loads((records / "costs.json").read_text()))
    ignore_outputs(root)
    print(summary(report, profile), file=out)
    return report


# --- the store is read-only to a restore -----------------------------------------------------

def local_remote(root: Path) -> Path | None:
    """The folder of the workspace's remote ``store`` when it is one on this machine (as
    the repository's own store/dvc), else None."""
    odb = remote_odb(root)
    if odb.fs.protocol != "local":
        return None
    return Path(odb.path).parents[1]  # odb.path is FOLDER/files/md5


def corrupt_objects(folder: Path) -> dict[str, Path]:
    """{md5: file} of the remote folder's objects whose bytes do not hash to their name
    (files/md5/ab/cdef... holds the bytes of md5 abcdef..., a folder's manifest with .dir)."""
    import hashlib

    bad = {}
    for f in sorted((Path(folder) / "files" / "md5").glob("*/*")):
        oid = f.parent.name + f.name
        if f.is_file() and hashlib.md5(f.read_bytes()).hexdigest() != oid.removesuffix(".dir"):
            bad[oid] = f
    return bad


@contextmanager
def sound_copy(root: Path, folder: Path):
    """(copy, corrupt): ``copy`` a folder holding the remote ``folder``'s sound objects as
    hard links (copies across file systems) in the workspace's .dvc/tmp, removed on exit;
    ``corrupt`` :func:`corrupt_objects`. A pull from the copy never reaches the remote
    itself: DVC deletes an object it finds corrupt in a local remote, and store/dvc is
    tracked by git."""
    corrupt = corrupt_objects(folder)
    bad = {str(f) for f in corrupt.values()}

    def link(src, dst):
        if src not in bad:
            try:
                os.link(src, dst)
            except OSError:
                shutil.copy2(src, dst)
        return dst

    tmp = Path(root) / ".dvc" / "tmp"
    tmp.mkdir(parents=True, exist_ok=True)
    copy = Path(tempfile.mkdtemp(prefix="store-", dir=tmp))
    try:
        shutil.copytree(Path(folder) / "files", copy / "files", copy_function=link)
        yield copy, corrupt
    finally:
        shutil.rmtree(copy, ignore_errors=True)


def _pull(root: Path, folder: Path, holes: bool) -> None:
    """``dvc pull --allow-missing`` of the workspace from the remote ``store`` at ``folder``.
    With ``holes`` (objects left out of it), what fails to download is expected: what was
    fetched is checked out all the same, and the check that follows names what is lacking."""
    from dvc.exceptions import DownloadError, DvcException
    from dvc.repo import Repo

    try:
        with Repo(str(root), config={"remote": {REMOTE: {"url": str(folder)}}}) as repo:
            try:
                repo.pull(remote=REMOTE, allow_missing=True)
            except DownloadError:
                if not holes:
                    raise
                repo.checkout(allow_missing=True)
    except DvcException as err:
        raise StoreError(f"`dvc pull` from the remote '{REMOTE}' failed in {root}: {err}") \
            from err


def corrupt_outputs(corrupt: dict[str, Path], records: Path,
                    folder: Path) -> dict[str, str | None]:
    """{stored file: the output it holds} for each corrupt object (an output's file, a file
    in a stored folder, or a folder's manifest; None for one the records do not use), the
    folders' manifests read from the remote at ``folder``."""
    if not corrupt:
        return {}
    from dvc.fs import LocalFileSystem
    from dvc_data.hashfile.db.local import LocalHashFileDB

    odb = LocalHashFileDB(LocalFileSystem(), str(Path(folder) / "files" / "md5"))
    # every stage runs in the repository's root (stages.dvcgen writes wdir: ../.. below it)
    outs = [(".", o) for entries in _load_locks(records).values() for e in entries.values()
            for o in e.get("outs", [])]
    files, _ = _stored_files(outs, odb)
    held = {md5: path for path, md5 in files.items()}
    held.update({o["md5"]: _norm(w, o["path"]) for w, o in outs if o.get("md5")})
    return {str(f): held.get(oid) for oid, f in sorted(corrupt.items())}


def ignore_outputs(root: Path, stages: set[str] | None = None) -> None:
    """The .gitignore entries DVC writes for outputs when it runs a stage with git (a
    checkout does not, nor a stage run without git, as ``neatcomp repro`` runs them), for
    the outputs of ``stages`` (addresses as ``dvc repro`` names them; default: every stage),
    so git sees the workspace as ``dvc repro`` would leave it; quiet, without DVC's hint to
    `git add` each of them.

    DVC's ``Output.ignore`` asks git whether the output is tracked first, and its git
    library reads the whole index for each output it asks about (store/dvc is most of that
    index: a paper-profile restore spent ~9 of its ~11 minutes here). The same refusal is
    made here from one listing of the index, then DVC's own ``scm_context.ignore`` writes
    the entries."""
    from dvc.output import OutputAlreadyTrackedError
    from dvc.repo import Repo

    from stages.parallel import address

    tracked = set(tracked_files(root))
    tracked |= {str(parent) for p in tracked for parent in PurePosixPath(p).parents}
    with Repo(str(root)) as repo, repo.scm_context(quiet=True):
        for stage in repo.index.stages:
            if stages is not None and address(stage, root) not in stages:
                continue
            for out in stage.outs:
                if not out.use_scm_ignore:
                    continue
                if Path(os.path.relpath(out.fspath, root)).as_posix() in tracked:
                    raise OutputAlreadyTrackedError(out)
                repo.scm_context.ignore(out.fspath)


def summary(report: Report, profile: str) -> str:
    c = report.counts()
    lines = [f"neatcomp store: corrupt: {f} (its bytes do not hash to its name), which holds "
             + (f"{path}; not restored" if path else f"no output of {profile}")
             + ", the store left as it is" for f, path in report.corrupt.items()]
    lines += [f"neatcomp store: {profile}: {c['stored']} stages stored and current, "
              f"{c['stale']} stale, {c['missing']} not stored; figures complete: "
              f"{', '.join(report.complete()) or 'none'}"]
    for fid in report.incomplete():
        need = report.figures[fid]
        lines.append(f"  {fid}: {len(need)} stages not stored or stale, e.g. "
                     f"{need[0].rsplit(':', 1)[-1]} ({report.why.get(need[0], '')})")
    return "\n".join(lines)


# --- re-record after a code change ----------------------------------------------------------

def recorded_seconds(stage: str, root: Path) -> float:
    """The seconds of ``stage``'s timing record in ``root`` (inf without one)."""
    from stages.paths import timing_path

    try:
        record = json.loads((Path(root) / timing_path(stage.rsplit(":", 1)[-1])).read_text())
        return float(record["seconds"])
    except (OSError, ValueError, KeyError, TypeError):
        return float("inf")


def sample(stale: list[str], per_kind: int, root: Path) -> list[str]:
    """The ``per_kind`` cheapest stages of each stage kind among ``stale`` (by the seconds
    of their timing records in ``root``; a stage without one counts as costly), by name on
    ties."""
    by_kind: dict[str, list[str]] = {}
    for s in sorted(stale, key=lambda s: (recorded_seconds(s, root), s)):
        by_kind.setdefault(kind(s), []).append(s)
    return sorted(s for group in by_kind.values() for s in group[:per_kind])


def rerecord(root: Path, profile: str, per_kind: int = 1, store: Path | None = None,
             out=sys.stdout, workers: int | None = None, rebuild: tuple[str, ...] = ()) -> int:
    """After a change to code that stored stages depend on: restore the stored results,
    rerun the ``per_kind`` cheapest stale stages of each kind (``workers`` at a time, on a
    local Dask cluster as ``neatcomp repro`` runs stages; default: the machine's cores) and
    compare every output's bytes (DVC's hashes) with the stored ones. Only if all are equal
    are the stale stages re-recorded (``dvc commit``: their lock entries and run-cache for
    the new code, outputs as stored) and the store updated; else nothing is stored and the
    differing outputs are named. The stored costs (stage timing records, NEAT runs'
    timing.json) stay as stored, and the stages that read them (COST_READERS) rerun last,
    on them. ``rebuild``: stage kinds whose outputs the change is meant to alter (e.g. the
    paper, when a new param enters its table): their stale stages, and every stage
    downstream of them, are not compared but rerun in full after the sample passed, and
    stored with their new outputs; never a costly kind (NEAT, WVF, ...), which a re-record
    only proves the same. A stale stage that reads a stage not stored yet (a new
    experiment's, before its batches) is neither compared nor rebuilt: it waits, as stored,
    for what it reads. Exit status 0 (re-recorded or nothing to do) or 1 (outputs
    changed)."""
    costly_kinds = [k for k in rebuild if costly(k) or k == code.STAGE]
    if costly_kinds:
        raise StoreError(f"--rebuild {costly_kinds[0]}: a re-record proves the costly stages "
                         "(NEAT, WVF, convergence, protocol study) and the code stage "
                         "unchanged, it never rebuilds them")
    root = Path(root)
    store = _store_dir(root, store)
    report = restore(root, profile, store, out)
    # The code stage's outputs are the code's fingerprints: that they change is the point,
    # and the other stages' records are checked against them, so it runs first, unsampled.
    fingerprints = [s for s, st in report.state.items() if kind(s) == code.STAGE
                    and st != "stored"]
    if fingerprints:
        _dvc(root, "repro", "--single-item", *fingerprints)
    stale = [s for s, st in report.state.items() if st == "stale" and s not in fingerprints]
    # A stage that reads a stage not stored yet (a new experiment's) cannot be rerun here:
    # it waits, as stored, for the batches that run what it reads.
    waiting = _waiting(root, stale, [s for s, st in report.state.items() if st == "missing"])
    if waiting:
        print(f"neatcomp store: {len(waiting)} stale stage{'s' * (len(waiting) != 1)} read "
              "stages not stored yet and wait for them, left as stored: "
              + ", ".join(s.rsplit(":", 1)[-1] for s in waiting[:10])
              + (" ..." if len(waiting) > 10 else ""), file=out, flush=True)
        stale = [s for s in stale if s not in waiting]
    missing = sorted(set(rebuild) - {kind(s) for s in stale})
    if missing:
        raise StoreError(f"--rebuild {missing[0]}: no stale stage of that kind; stale kinds: "
                         + (", ".join(sorted({kind(s) for s in stale})) or "none"))
    if not stale:
        if fingerprints:
            save(root, profile, store, out)
            return 0
        print("neatcomp store: nothing stale; nothing to re-record", file=out)
        return 0
    records = records_dir(profile, store)
    locks = _load_locks(records)
    rebuilt = [s for s in _to_rebuild(root, stale, rebuild) if s not in waiting]
    compared = [s for s in stale if s not in rebuilt]
    chosen = sample(compared, per_kind, root)
    print(f"neatcomp store: {len(stale)} stored stages are stale; rerunning {len(chosen)} "
          f"({per_kind} per kind) to compare their outputs"
          + (f", then rebuilding {len(rebuilt)} ({', '.join(sorted(set(map(kind, rebuilt))))})"
             if rebuilt else ""), file=out, flush=True)
    readers = [s for s in chosen if s.rsplit(":", 1)[-1] in COST_READERS]
    first = [s for s in chosen if s not in readers]
    _rerun(root, first, workers, out)
    # What the reruns cost is no result: the stored costs stay, and the stages that read
    # them rerun on them, one at a time (each reads the others' records too).
    _commit(root, _put_back_timings(root, first, locks))
    write_costs(root, json.loads((records / "costs.json").read_text()))
    for reader in readers:
        _rerun(root, [reader], workers, out)
        _commit(root, _put_back_timings(root, [reader], locks))
    changed = [o for s in chosen for o in _changed_outputs(root, s, locks)]
    if changed:
        print("neatcomp store: outputs changed, nothing re-recorded: "
              + ", ".join(changed[:10]), file=out)
        return 1
    _commit(root, [s for s in compared if s not in chosen])
    if rebuilt:  # what the change is meant to alter, on the outputs just proven the same
        readers = [s for s in rebuilt if s.rsplit(":", 1)[-1] in COST_READERS]
        _rerun(root, [s for s in rebuilt if s not in readers], workers, out)
        for reader in readers:
            _rerun(root, [reader], workers, out)
        print(f"neatcomp store: rebuilt {len(rebuilt)} stage{'s' * (len(rebuilt) != 1)} "
              "with their new outputs: "
              + ", ".join(s.rsplit(":", 1)[-1] for s in rebuilt[:10]), file=out)
    save(root, profile, store, out)
    return 0


def _waiting(root: Path, stale: list[str], missing: list[str]) -> list[str]:
    """The ``stale`` stages downstream of a ``missing`` (not stored) one in DVC's graph,
    in the order they run."""
    import networkx as nx
    from dvc.repo import Repo

    from stages import parallel

    if not stale or not missing:
        return []
    with Repo(str(root)) as repo:
        graph, addr, topological = parallel.stage_order(repo, root)
        absent, stale_set = [st for st in graph if addr[st] in set(missing)], set(stale)
        below = set().union(*(nx.ancestors(graph, st) for st in absent))
        return [addr[st] for st in topological if st in below and addr[st] in stale_set]


def _to_rebuild(root: Path, stale: list[str], kinds: tuple[str, ...]) -> list[str]:
    """The stale stages of ``kinds`` and every stage downstream of them, in DVC's graph, in
    the order they run; StoreError if a costly stage would be among them."""
    import networkx as nx
    from dvc.repo import Repo

    from stages import parallel

    if not kinds:
        return []
    with Repo(str(root)) as repo:
        graph, addr, topological = parallel.stage_order(repo, root)
        named = [st for st in graph if addr[st] in stale and kind(addr[st]) in kinds]
        # what follows a rebuilt stage reads its new outputs: stale or not, it reruns
        below = set(named).union(*(nx.ancestors(graph, st) for st in named))
        order = [addr[st] for st in topological if st in below]
    costly_ones = [s for s in order if costly(s)]
    if costly_ones:
        raise StoreError(f"--rebuild: {costly_ones[0]} follows what would be rebuilt; a "
                         "re-record never rebuilds a costly stage")
    return order


#: stages that read the stage timing records without depending on them (the cost table and
#: the headline's CPU-hours; stages.dvcgen): a re-record reruns them on the stored records
COST_READERS = ("headline", "paper")


def _commit(root: Path, stages: list[str]) -> None:
    """``dvc commit --force`` of ``stages``, 50 at a time."""
    for i in range(0, len(stages), 50):
        _dvc(root, "commit", "--force", *stages[i:i + 50])


def _lock_of(stage: str) -> tuple[str, str]:
    """(its lockfile, its name) of a stage address ``[dvcfile:]name``."""
    lockfile, _, name = stage.rpartition(":")
    return str(Path(lockfile or "dvc.yaml").with_suffix(".lock")), name


def _put_back_timings(root: Path, stages: list[str], stored_locks: dict) -> list[str]:
    """Write the stored timing records of ``stages`` (from DVC's cache, by their stored
    hashes) over those their reruns wrote; the stages whose records were put back."""
    from dvc.repo import Repo

    from stages.paths import timings_dir

    timings = f"{timings_dir()}/"
    put = []
    with Repo(str(root)) as repo:
        for stage in stages:
            lock, name = _lock_of(stage)
            for o in stored_locks[lock][name].get("outs", []):
                if o["path"].startswith(timings) and o.get("md5"):
                    cached = Path(repo.cache.local.oid_to_path(o["md5"]))
                    write_atomic(root / o["path"], cached.read_bytes())
                    put.append(stage)
    return put


def _rerun(root: Path, stages: list[str], workers: int | None, out) -> None:
    """Run ``stages`` with ``dvc repro --force`` on a local Dask cluster, longest first, each
    after those of them it depends on in DVC's graph (a sample holds stages of different
    kinds, and DVC's locks refuse a stage that runs beside one it reads or feeds);
    StoreError naming those that failed."""
    import networkx as nx
    from dvc.repo import Repo

    from stages import parallel

    if not stages:
        return
    with Repo(str(root)) as repo:
        graph, addr, topological = parallel.stage_order(repo, root)
        by_addr = {a: st for st, a in addr.items()}
        needs = {s: {addr[d] for d in nx.descendants(graph, by_addr[s])} for s in stages}
    stages = [addr[st] for st in topological if addr[st] in needs]  # dependencies first
    cores = os.cpu_count() or 1
    workers = max(1, min(workers or cores, len(stages)))
    the_plan = parallel.Plan(stages=stages, force=True,
                             after={s: sorted(needs[s] & set(stages)) for s in stages},
                             rank={s: min(recorded_seconds(s, root), 1e9) for s in stages})
    cluster, client = parallel.local_cluster(workers)
    try:
        result = parallel.execute(root, the_plan, client, max(1, cores // workers), out)
    finally:
        client.close()
        cluster.close()
    if result.failed:
        raise StoreError(f"re-record: {len(result.failed)} stages failed: "
                         + ", ".join(sorted(result.failed)[:10]))


def _changed_outputs(root: Path, stage: str, stored_locks: dict) -> list[str]:
    """The outputs of ``stage`` whose hash in the workspace's lock differs from the stored
    (its timing record aside)."""
    from stages.paths import timings_dir

    lock, name = _lock_of(stage)
    now = (yaml.safe_load((root / lock).read_text()) or {})["stages"][name]
    ran = stored_locks[lock][name]
    before = {o["path"]: o.get("md5") for o in ran.get("outs", [])}
    timings = f"{timings_dir()}/"  # what the rerun cost is no result
    return [o["path"] for o in now.get("outs", [])
            if before.get(o["path"]) != o.get("md5") and not o["path"].startswith(timings)]

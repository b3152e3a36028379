"""Stage code: the fingerprint of the code each stage script runs.

``python -m stages.code MODULE...`` writes results/code/MODULE.json for each stage script
(``stages.operator``, ...): every repository file the script runs (the modules it imports,
lazily imported ones included, found from the imports; a C helper by its source) with the
MD5 of its bytes. Each stage of dvc.yaml depends on its script's fingerprint instead of on
those ~30 files one by one, and the ``code`` stage depends on all of them once. A change to
a file changes exactly the fingerprints of the scripts that run it, so the same stages go
stale as when each listed its files, and DVC checks one file per stage instead of ~30 (the
status of a 400-stage workspace, and ``dvc exp run``'s walk after each stage, grow with the
number of dependencies; docs/choices.md). A fingerprint names the files it covers, so a
stage's cache key stays explained: ``neatcomp store check`` names the file that changed.
"""

from __future__ import annotations

import ast
import functools
import hashlib
import json
import sys
from pathlib import Path

from stages import paths

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("neatcomp", "stages")
STAGE = "code"
"""The stage's name in dvc.yaml."""


def _module_file(name: str, root: Path = ROOT) -> Path | None:
    base = root.joinpath(*name.split("."))
    for candidate in (base.with_suffix(".py"), base / "__init__.py", base.with_suffix(".c")):
        if candidate.is_file():
            return candidate
    return None


def _imports(path: Path, root: Path = ROOT) -> set[str]:
    """Repository modules a file imports, lazily imported ones included; a C extension's
    source stands for the compiled module."""
    if path.suffix != ".py":
        return set()
    package = ".".join(path.relative_to(root).with_suffix("").parts)
    if path.name == "__init__.py":
        package += ".__init__"
    return _imported(path.read_text(), package)


@functools.lru_cache(maxsize=1024)
def _imported(text: str, package: str) -> frozenset[str]:
    """:func:`_imports` of a module's text (parsed once per text)."""
    names = set()
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parent = package.rsplit(".", node.level)[0]
                base = f"{parent}.{base}" if base else parent
            names.add(base)
            names |= {f"{base}.{a.name}" for a in node.names}
    out = set()
    for n in names:
        if n.split(".")[0] in PACKAGES:
            # the packages above a module run their __init__ when it is imported
            parts = n.split(".")
            out |= {".".join(parts[:i]) for i in range(1, len(parts) + 1)}
    return frozenset(out)


def code_deps(module: str, root: Path = ROOT) -> list[str]:
    """Every repository file the stage script ``module`` runs, as repository paths."""
    seen, todo = set(), [module]
    while todo:
        name = todo.pop()
        path = _module_file(name, root)
        if path is None or path in seen:
            continue
        seen.add(path)
        todo += sorted(_imports(path, root))
        if path.name == "_libm.c":
            continue
        if path.stem == "genome":  # the optional C helper it loads, by its source
            todo.append(f"{name.rsplit('.', 1)[0]}._libm")
    return sorted(str(p.relative_to(root)) for p in seen)


def fingerprint(module: str, root: Path = ROOT) -> str:
    """The text of ``module``'s fingerprint: its files and the MD5 of each, sorted."""
    files = {f: hashlib.md5((root / f).read_bytes()).hexdigest()
             for f in code_deps(module, root)}
    return json.dumps({"module": module, "files": files}, indent=1) + "\n"


def changed_files(before: str, after: str) -> list[str]:
    """The files whose MD5 differs between two fingerprint texts (or that one lacks)."""
    a, b = (json.loads(t)["files"] for t in (before, after))
    return sorted(f for f in set(a) | set(b) if a.get(f) != b.get(f))


def main(argv: list[str]) -> int:
    from neatcomp.io import write_atomic

    if not argv or any(not m.startswith("stages.") or _module_file(m) is None for m in argv):
        print("usage: python -m stages.code stages.MODULE... (stage scripts of stages/)",
              file=sys.stderr)
        return 2
    for module in argv:
        write_atomic(paths.code_fingerprint(module), fingerprint(module).encode())
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

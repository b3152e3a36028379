import shutil

import pytest
from filelock import FileLock

from tests.stages.smoke import build_smoke, copy_built


@pytest.fixture(scope="session")
def smoke_built(tmp_path_factory, request):
    """The folder of the session's one smoke build. Under xdist every worker shares the
    session's base folder, so the first to ask builds and the others wait on the lock."""
    if not hasattr(request.config, "workerinput"):  # one process: build it here
        folder = tmp_path_factory.mktemp("smoke-built")
        build_smoke(folder)
        return folder
    folder = tmp_path_factory.getbasetemp().parent / "smoke-built"
    with FileLock(str(folder) + ".lock"):
        if not (folder / "done").exists():  # none yet, or a build that failed: (re)build
            shutil.rmtree(folder, ignore_errors=True)
            folder.mkdir()
            build_smoke(folder)
            (folder / "done").touch()
    return folder


@pytest.fixture(scope="module")
def smoke_repo(smoke_built, tmp_path_factory):
    """A module's own copy of the smoke build (its tests change the workspace)."""
    return copy_built(smoke_built, tmp_path_factory.mktemp("smoke"))

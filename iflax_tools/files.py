"""Small file helpers shared by the tools and the library; no click here (the generators use it too)."""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile
import time
from importlib import resources
from importlib.util import find_spec
from pathlib import Path

from .exitcodes import PLANNER_ERROR, ToolError


RUN_PREFIX = "iflax-run-"  # a tool run's temporary folder: iflax-run-<pid>-<random>


@contextlib.contextmanager
def run_folder():
    """Put this process's temporary files (its planner calls', its branches' and children's) in one folder of its
    own, removed when the block ends; yields the folder. A SIGKILL leaves the folder behind (nothing runs then),
    so folders of runs whose process is gone (no /proc/<pid>) are removed at the start of the next one."""
    base = tempfile.gettempdir()
    for folder in Path(base).glob(f"{RUN_PREFIX}*"):
        pid = folder.name[len(RUN_PREFIX):].split("-", 1)[0]
        if pid.isdigit() and not Path(f"/proc/{pid}").exists():
            shutil.rmtree(folder, ignore_errors=True)
    own = tempfile.mkdtemp(prefix=f"{RUN_PREFIX}{os.getpid()}-", dir=base)
    saved, tempfile.tempdir = tempfile.tempdir, own
    try:
        yield own
    finally:
        tempfile.tempdir = saved
        # a child stopped on the way out (a 3R branch, an expansion step) may still be writing for a moment
        for _ in range(20):
            shutil.rmtree(own, ignore_errors=True)
            if not os.path.exists(own):
                break
            time.sleep(0.05)


def atomic_write(path, text: str) -> None:
    """Write ``text`` to ``path`` atomically (see `atomic_write_with`)."""
    atomic_write_with(path, lambda f: f.write(text), binary=False)


def atomic_write_with(path, write, binary: bool = True) -> None:
    """Call ``write(file)`` on a temporary file beside ``path``, then move it there: no partial file is left.

    A path that exists and is not a regular file (/dev/null, a FIFO, /dev/stdout) is written in place:
    replacing it would put a plain file where the device was."""
    path = Path(path)
    mode = "wb" if binary else "w"
    if path.exists() and not path.is_file():
        with open(path, mode) as f:
            write(f)
        return
    if path.parent and not path.parent.exists():
        path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=str(path.parent))
    try:
        with os.fdopen(fd, mode) as f:
            write(f)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; an artifact is as readable as any new file
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


# What the package ships beside its code: in a wheel iflax_tools/<name>, in a checkout the repository's folder.
SHIPPED_DIRS = {"domains": "domains", "models": "data/models"}


def shipped_dir(name: str) -> Path:
    """Return the folder of shipped ``name`` ('domains' or 'models'): the installed package's copy (a wheel, see
    pyproject.toml's package-dir), else the source checkout's (an editable install, or no install)."""
    package = Path(str(resources.files("iflax_tools")))
    inside = package / name
    return inside if inside.is_dir() else package.parent / SHIPPED_DIRS[name]


def package_file(package: str, relative: str, what: str, role: str) -> str:
    """Return the path of ``relative`` inside the installed ``package``, found without importing it.

    A ToolError (PLANNER_ERROR) says '<what> not installed' or '<what> <role> missing: <path>'."""
    spec = find_spec(package)
    if spec is None or not spec.submodule_search_locations:
        raise ToolError(f"{what} not installed: run 'make install'", PLANNER_ERROR)
    path = Path(list(spec.submodule_search_locations)[0]) / relative
    if not path.is_file():
        raise ToolError(f"{what} {role} missing: {path}", PLANNER_ERROR)
    return str(path)


def problem_file(problem, tmp: str) -> str:
    """Return the path of a problem given as a path, or as PDDL text written into the folder ``tmp``."""
    if isinstance(problem, str) and "(define" in problem.lower():  # text (it may open with a comment)
        path = os.path.join(tmp, "problem.pddl")
        Path(path).write_text(problem)
        return path
    return os.path.abspath(str(problem))

"""Shared test fixtures: paths, the published benchmark (skipped when ../shared is absent), tool runners."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
TESTS = ROOT / "tests"
TEST_DATA = TESTS / "data"
SHARED = Path(os.environ.get("IFLAX_SHARED", ROOT.parent / "shared"))
BENCH = SHARED / "benchmarks" / "flax"
BIN = ROOT / "bin"

requires_shared = pytest.mark.skipif(not BENCH.is_dir(), reason="../shared/benchmarks/flax is absent")


def published_domain(name: str) -> Path:
    """Return the path of a published domain file (mazenamo, sokomindplus, difficultlogistics)."""
    return BENCH / "domains" / f"{name}.pddl"


def published_problems(split: str) -> list:
    """Return the sorted problem files of a published training split, e.g. 'mazenamo/8x8_train'."""
    return sorted((BENCH / "train" / split).glob("*.pddl"), key=lambda p: int(p.stem.rsplit("_", 1)[-1]))


def assert_refused(tool, result, code, text):
    """Assert a CliRunner ``result`` is a clean refusal: exit ``code``, no stdout, and one stderr line
    'tool: ...' that contains ``text``."""
    assert result.exit_code == code, result.output
    assert result.stdout == ""
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"{tool}: ") and text in lines[0], lines


def run_tool(*args, input=None, cwd=None, timeout=120, env=None):
    """Run a bin/ tool as a real subprocess (``env``: the environment, default this one); return the
    CompletedProcess (text mode)."""
    env = dict(env or os.environ, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}")
    return subprocess.run(
        [str(BIN / args[0]), *map(str, args[1:])],
        input=input, capture_output=True, text=True, cwd=cwd, env=env, timeout=timeout,
    )


def run_make(*args, timeout=600):
    """Run `make -j2 ARGS` in the project root; return the CompletedProcess, asserting it succeeded."""
    res = subprocess.run(["make", "--no-print-directory", "-j2", *args], cwd=ROOT, capture_output=True, text=True,
                         timeout=timeout)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    return res


def fd_processes_of(marker: str) -> list:
    """Return the pids of live processes whose command line contains ``marker`` (e.g. a temp dir)."""
    pids = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            cmd = (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            continue
        if marker in cmd and int(entry.name) != os.getpid():
            pids.append(int(entry.name))
    return pids


@pytest.fixture
def python():
    """Return the interpreter running the tests."""
    return sys.executable

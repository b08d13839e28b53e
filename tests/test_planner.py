"""The Fast Downward wrapper: statuses, statistics, wall-clock budgets, clean kills, parallel calls."""

import glob
import re
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

import pytest

from conftest import ROOT, TEST_DATA, fd_processes_of, run_tool, published_domain, published_problems, requires_shared
from iflax_tools.planner import FD_STATUS, SOLVED, TIMEOUT, UNSOLVABLE, format_plan, parse_plan, plan
from iflax_tools.validator import validate

PIGEONS = TEST_DATA / "pigeons-domain.pddl"


def _fd_temp_dirs():
    return set(glob.glob(f"{tempfile.gettempdir()}/iflax-fd-*"))


@pytest.fixture
def private_tmp(tmp_path, monkeypatch):
    """Point tempfile at a private folder, so other planners running on the machine do not count."""
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    return tmp_path


def test_solves_tiny_problem_with_statistics():
    result = plan(PIGEONS, TEST_DATA / "pigeons-3.pddl", 10)
    assert result.status == SOLVED and result.fd_exit_code == 0
    assert len(result.plan) == 3 and all(s.startswith("(place ") for s in result.plan)
    assert result.evaluated >= 1 and result.expanded >= 1 and result.wall_time > 0


def test_unsolvable_problem():
    result = plan(PIGEONS, TEST_DATA / "pigeons-unsolvable.pddl", 10)
    assert result.status == UNSOLVABLE and result.fd_exit_code in (10, 11, 12) and result.plan == []


def test_wall_clock_timeout_kills_everything(private_tmp):
    before = _fd_temp_dirs()
    start = time.monotonic()
    result = plan(PIGEONS, TEST_DATA / "pigeons-hard.pddl", 1.0)
    elapsed = time.monotonic() - start
    assert result.status == TIMEOUT
    assert elapsed < 1.5, elapsed
    assert fd_processes_of("pigeons-hard.pddl") == []
    assert _fd_temp_dirs() - before == set()


def test_problem_text_is_accepted():
    result = plan(PIGEONS, (TEST_DATA / "pigeons-3.pddl").read_text(), 10)
    assert result.solved


def test_parallel_calls_do_not_interfere():
    with ThreadPoolExecutor(4) as pool:
        results = list(pool.map(lambda _: plan(PIGEONS, TEST_DATA / "pigeons-3.pddl", 20), range(4)))
    assert all(r.solved and len(r.plan) == 3 for r in results)


def test_status_table_follows_fast_downward():
    assert all(FD_STATUS[c] == SOLVED for c in range(4))
    assert FD_STATUS[11] == FD_STATUS[12] == UNSOLVABLE
    assert FD_STATUS[23] == TIMEOUT and 30 not in FD_STATUS


def test_plan_format_round_trip():
    steps = ["(place b0 h0)", "(place b1 h1)"]
    text = format_plan(steps)
    assert text.endswith("; cost = 2 (unit cost)\n")
    assert parse_plan(text) == steps
    assert parse_plan("(PLACE  b0 h0)\n\n; comment\n") == ["(place b0 h0)"]


@requires_shared
def test_published_8x8_maze_solves():
    result = plan(published_domain("mazenamo"), published_problems("mazenamo/8x8_train")[0], 30)
    assert result.solved and result.evaluated > 0


def test_only_the_process_layer_starts_or_kills_processes():
    """Forks, pools, process groups and the parent-death signal live in `processes` (tools and library alike)."""
    root = ROOT
    starts = re.compile(r"^\s*(import (subprocess|multiprocessing|ctypes)|from (subprocess|multiprocessing)\b)"
                        r"|os\.(fork|kill|killpg|waitpid)\(|\bPopen\(|prctl", re.M)
    offenders = [str(p.relative_to(root)) for folder in ("iflax_tools", "generators")
                 for p in (root / folder).rglob("*.py") if p.name != "processes.py" and starts.search(p.read_text())]
    assert offenders == []


def test_any_alias_of_the_installed_driver_plans_and_an_unknown_one_is_one_line(tmp_path):
    from iflax_tools.fd_output import driver_aliases

    assert {"lama-first", "seq-opt-lmcut", "seq-opt-bjolp", "lama"} <= set(driver_aliases())
    for alias in ("seq-opt-bjolp", "lama"):  # an optimal one, and an anytime one (its last numbered plan)
        result = plan(PIGEONS, TEST_DATA / "pigeons-3.pddl", 20, alias=alias)
        assert result.status == SOLVED and result.plan, (alias, result.message)
        assert validate(PIGEONS, TEST_DATA / "pigeons-3.pddl", result.plan).valid
    proc = run_tool("plan", "--domain", PIGEONS, TEST_DATA / "pigeons-3.pddl", "--alias", "no-such-alias")
    assert proc.returncode == 40 and proc.stdout == ""
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "seq-opt-lmcut" in lines[0]

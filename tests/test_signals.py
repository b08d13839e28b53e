"""SIGINT, SIGTERM and SIGKILL of `plan` and `plan3r` mid-call: no planner process of the run survives,
an interrupted run says so (exit 130 / 143, never "unsolved"), and no output file and no temporary folder is left
behind (after a SIGKILL, the next run removes the killed one's folder)."""

import os
import signal
import subprocess
import time
import uuid
from pathlib import Path

import pytest

from conftest import BIN, ROOT, TEST_DATA
from iflax_tools import processes
from lower_records import uniform_record

HARD = ROOT / "data" / "mazenamo" / "test" / "10x10-expert" / "mazenamo_problem_2.pddl"  # ~29 s of search
LONG_SEARCH = ROOT / "data" / "sokomindplus" / "test" / "15x15-hard" / "sokomindplus_problem_0.pddl"  # ~1 s + ~6 s
PIGEONS, PIGEONS_3 = TEST_DATA / "pigeons-domain.pddl", TEST_DATA / "pigeons-3.pddl"
SLOW_TRANSLATION = ROOT / "data" / "mazenamo" / "test" / "12x12-medium" / "mazenamo_problem_0.pddl"
EXPECTED = {signal.SIGINT: 130, signal.SIGTERM: 143, signal.SIGKILL: -signal.SIGKILL}


def processes_of_run(mark: str) -> list:
    """Return [(pid, command)] of live processes whose environment carries the run's mark."""
    needle = f"IFLAX_TEST_MARK={mark}".encode()
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            if needle in (entry / "environ").read_bytes().split(b"\0"):
                status = (entry / "status").read_text()
                if "State:\tZ" in status:
                    continue  # a zombie is already dead: it waits for its parent to read its status
                found.append((int(entry.name), (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode()))
        except OSError:
            continue
    return found


def start(tool: str, *args, tmp_path):
    mark = uuid.uuid4().hex
    (tmp_path / "tmp").mkdir(exist_ok=True)  # the run's temporary folder goes here
    env = dict(os.environ, IFLAX_TEST_MARK=mark, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}",
               TMPDIR=str(tmp_path / "tmp"))
    out = tmp_path / "out.plan"
    proc = subprocess.Popen([str(BIN / tool), *map(str, args), "-o", str(out)], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return proc, mark, out


def wait_for(condition, mark: str, timeout: float = 30.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        procs = processes_of_run(mark)
        if condition(procs):
            return procs
        time.sleep(0.05)
    pytest.fail(f"the run never reached the phase to interrupt: {processes_of_run(mark)}")


def searching(procs) -> bool:
    return any("builds/release/bin/downward" in cmd for _, cmd in procs)


def tools(procs) -> int:
    return sum("iflax_tools.tools" in cmd for _, cmd in procs)


def translating(procs) -> bool:
    """The tool and its forked translator child (same command line), and no search process yet."""
    return tools(procs) >= 2 and not searching(procs)


def recovering(procs) -> bool:
    """plan3r with its 3R branch processes (Rollback and the relaxed plan, or Repair/Restart/Rollback)."""
    return tools(procs) >= 3


def interrupt_and_check(proc, mark, out, signum):
    os.kill(proc.pid, signum)
    try:
        _, stderr = proc.communicate(timeout=15)
    except subprocess.TimeoutExpired:
        proc.kill()
        pytest.fail("the tool did not exit within 15 s of the signal")
    assert proc.returncode == EXPECTED[signum], stderr
    if signum != signal.SIGKILL:
        lines = stderr.strip().splitlines()
        assert lines and "interrupted" in lines[-1] and "unsolved" not in stderr, stderr
    deadline = time.monotonic() + 5  # the parent-death signal is delivered asynchronously
    while processes_of_run(mark) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert processes_of_run(mark) == []
    assert not out.exists()
    assert not [p for p in out.parent.iterdir() if p.name.startswith(f".{out.name}.")]
    tmp = out.parent / "tmp"
    left = [p.name for p in tmp.iterdir()]
    if signum != signal.SIGKILL:
        assert left == []  # the run removed its temporary folder (planner calls, 3R branches) on the way out
    else:  # nothing runs on SIGKILL: the folder stays until the next tool run, which removes it
        assert left and all(name.startswith(f"iflax-run-{proc.pid}-") for name in left)
        after = subprocess.run([str(BIN / "plan"), "--domain", PIGEONS, PIGEONS_3], capture_output=True,
                               env=dict(os.environ, TMPDIR=str(tmp)), timeout=60)
        assert after.returncode == 0 and list(tmp.iterdir()) == []


SIGNALS = [signal.SIGINT, signal.SIGTERM, signal.SIGKILL]


@pytest.mark.parametrize("signum", SIGNALS, ids=lambda s: signal.Signals(s).name)
@pytest.mark.parametrize("phase", ["translation", "search"])
def test_plan_leaves_no_planner_behind(tmp_path, phase, signum):
    problem = SLOW_TRANSLATION if phase == "translation" else LONG_SEARCH
    proc, mark, out = start("plan", problem, "--budget", "60", tmp_path=tmp_path)
    wait_for(translating if phase == "translation" else searching, mark)
    interrupt_and_check(proc, mark, out, signum)


@pytest.fixture(scope="module")
def scored_hard(tmp_path_factory):
    """Every object scored 0.99: each expansion set is the full problem, and so are Repair's and Restart's,
    so 3R runs for many seconds."""
    path = tmp_path_factory.mktemp("scored") / "hard.json"
    uniform_record(HARD, 0.99, path)
    return path


@pytest.mark.parametrize("signum", SIGNALS, ids=lambda s: signal.Signals(s).name)
def test_plan3r_in_3r_leaves_no_planner_behind(tmp_path, scored_hard, signum):
    proc, mark, out = start("plan3r", scored_hard, "--budget", "60", "--t1", "0.3", tmp_path=tmp_path)
    wait_for(recovering, mark)
    interrupt_and_check(proc, mark, out, signum)


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGKILL], ids=lambda s: signal.Signals(s).name)
def test_plan3r_in_search_leaves_no_planner_behind(tmp_path, signum):
    """A plain problem: plan3r plans the full task (method lama), so the search phase is reached at once."""
    proc, mark, out = start("plan3r", LONG_SEARCH, "--budget", "60", tmp_path=tmp_path)
    wait_for(searching, mark)
    interrupt_and_check(proc, mark, out, signum)


def test_plan3r_in_translation_leaves_no_planner_behind(tmp_path):
    proc, mark, out = start("plan3r", SLOW_TRANSLATION, "--budget", "60", tmp_path=tmp_path)
    wait_for(translating, mark)
    interrupt_and_check(proc, mark, out, signal.SIGINT)


def _deaf_to_sigterm():
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    processes.release_signals()


def test_a_pool_worker_that_lets_sigterm_by_does_not_hang_the_stop():
    """Pool.terminate holds the task queue's lock, SIGTERMs the workers and waits for each: a worker that outlives
    its SIGTERM finishes its task and waits for that lock for ever. `stop_pool` SIGKILLs it after the grace."""
    pool = processes.fork_pool(1, _deaf_to_sigterm, ())
    pool.apply_async(time.sleep, (60,))
    time.sleep(0.5)  # the task is running
    start = time.monotonic()
    processes.stop_pool(pool, grace=1.0)
    assert time.monotonic() - start < 30  # Pool.terminate alone would wait for ever (the task, then the lock)

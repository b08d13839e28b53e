"""3R's branch pool: results read from real forked children, one of them stopped while another's is handled."""

import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

from iflax_tools import processes
from iflax_tools.recovery import Branches


def _send(writer, payload):
    writer.send(("result", payload))
    writer.close()
    os._exit(0)


def _pool_of_two_ready_children():
    pool = Branches(ctx=None, stuck=None, settings=None, deadline=time.monotonic() + 30)
    for name in ("first", "second"):
        reader, writer = processes.FORK.Pipe(duplex=False)
        p = processes.FORK.Process(target=_send, args=(writer, {"from": name}), daemon=True)
        p.start()
        writer.close()
        pool.live[name] = (p, reader, tempfile.mkdtemp(prefix="iflax-test-"))
    conns = [conn for _, conn, _ in pool.live.values()]
    end = time.monotonic() + 10
    while len(processes.wait(conns, timeout=0.1)) < 2 and time.monotonic() < end:
        pass
    assert len(processes.wait(conns, timeout=0)) == 2  # both results are in before the pool reads either
    return pool


def test_a_branch_stopped_while_another_result_is_handled_is_passed_over():
    pool = _pool_of_two_ready_children()
    seen = []
    for name, payload in pool.results(time.monotonic() + 10):
        seen.append((name, payload))
        other = "second" if name == "first" else "first"
        if other in pool.live:
            pool._stop([other])
    assert len(seen) == 1 and seen[0][1] == {"from": seen[0][0]}
    assert pool.live == {}


def test_every_result_in_by_the_deadline_is_read_and_its_branch_finished():
    pool = _pool_of_two_ready_children()
    seen = dict(pool.results(time.monotonic() + 10))
    assert seen == {"first": {"from": "first"}, "second": {"from": "second"}}
    assert pool.live == {}


def test_lower_priority_reaches_a_branch_and_the_planner_in_a_session_under_it():
    child = subprocess.Popen([sys.executable, "-c", "import subprocess, sys; subprocess.run([sys.executable, '-c', "
                              "'import time; time.sleep(30)'], start_new_session=True)"])
    try:
        end = time.monotonic() + 10
        while not processes.descendants(child.pid) and time.monotonic() < end:
            time.sleep(0.05)
        (grandchild,) = processes.descendants(child.pid)
        before = os.getpriority(os.PRIO_PROCESS, grandchild)
        processes.lower_priority(child.pid)
        after = min(19, before + processes.BACKGROUND_NICENESS)
        for pid in (child.pid, grandchild):
            assert os.getpriority(os.PRIO_PROCESS, pid) == after
        if Path("/proc/self/autogroup").exists():  # the planner leads a session: its group is niced too
            assert Path(f"/proc/{grandchild}/autogroup").read_text().split()[-1] == str(after)
    finally:
        for pid in processes.descendants(child.pid):
            os.kill(pid, signal.SIGKILL)
        child.kill()
        child.wait()


def _autogroup_of_a_planner_started_at_niceness(nice: int, setup) -> str:
    reader, writer = processes.FORK.Pipe(duplex=False)

    def child():
        os.nice(nice)
        _, out, _ = processes.run_killable(["sh", "-c", "sleep 0.3; cat /proc/self/autogroup"], 10,
                                           setup=setup)  # (spawned directly, its group is niced as it starts)
        writer.send(out)
        os._exit(0)

    pid = processes.fork(child)
    out = reader.recv() if reader.poll(20) else ""
    os.waitpid(pid, 0)
    return out


def test_a_niced_callers_planner_is_niced_in_its_own_session():
    if not Path("/proc/self/autogroup").exists():
        pytest.skip("this kernel has no autogroups")
    for setup in (None, lambda: None):  # spawned directly, and forked with Python code before exec
        assert _autogroup_of_a_planner_started_at_niceness(7, setup).split()[-1] == "7"
    assert _autogroup_of_a_planner_started_at_niceness(0, None).split()[-1] == "0"


def test_a_planners_timeout_counts_the_time_it_took_to_start():
    """A forked child that is slow to exec (here its pre-exec code sleeps two seconds, as on a loaded machine) does
    not push the deadline back: the call still ends at its timeout, not two seconds after it."""
    _, _, elapsed = processes.run_killable(["sleep", "30"], 2.0, setup=lambda: time.sleep(2.0))
    assert 1.9 <= elapsed < 3.5, elapsed


def _branch_running_a_busy_planner():
    processes.child_begins(on_sigterm=processes.exit_on_sigterm)
    processes.run_killable([sys.executable, "-c", "while True: pass"], 60)  # a planner in a session of its own


def _running_the_planner(pid) -> bool:
    """Return whether the branch's child has exec'd its program (a pause mid-spawn holds both in the spawn)."""
    try:
        return any(b"while True" in Path(f"/proc/{kid}/cmdline").read_bytes() for kid in processes.descendants(pid))
    except OSError:
        return False


def _states_and_cpu(pids):
    """Return ({pid: state letter}, user + system ticks over all) from /proc/<pid>/stat."""
    states, ticks = {}, 0
    for pid in pids:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        states[pid] = fields[0]
        ticks += int(fields[11]) + int(fields[12])
    return states, ticks


def test_a_paused_branch_and_its_planner_stop_using_the_cpu_until_resumed_and_can_be_stopped_paused():
    pool = Branches(ctx=None, stuck=None, settings=None, deadline=time.monotonic() + 60)
    p = processes.start_child(_branch_running_a_busy_planner, (), "iflax-busy", daemon=True)
    reader, writer = processes.FORK.Pipe(duplex=False)
    writer.close()
    pool.live["busy"] = (p, reader, tempfile.mkdtemp(prefix="iflax-test-"))
    try:
        end = time.monotonic() + 10
        while not _running_the_planner(p.pid) and time.monotonic() < end:
            time.sleep(0.05)
        (planner,) = processes.descendants(p.pid)
        pool.pause("busy")
        end = time.monotonic() + 5  # the signal lands once a process leaves an uninterruptible sleep ("D")
        while set(_states_and_cpu([p.pid, planner])[0].values()) != {"T"} and time.monotonic() < end:
            time.sleep(0.05)
        states, ticks = _states_and_cpu([p.pid, planner])
        assert set(states.values()) == {"T"}, states
        time.sleep(0.5)
        assert _states_and_cpu([p.pid, planner])[1] == ticks  # not a tick of CPU while paused
        assert pool.resume("busy") >= 0.5 and pool.resume("busy") == 0.0  # (resumed once)
        time.sleep(0.2)
        assert _states_and_cpu([planner])[0][planner] == "R"
        pool.pause("busy")
        pool.terminate_all()  # paused: let go on first, so that SIGTERM ends it, not the SIGKILL after the wait
        assert p.exitcode == 128 + signal.SIGTERM
        time.sleep(0.2)
        assert not Path(f"/proc/{planner}").exists() or _states_and_cpu([planner])[0][planner] == "Z"
    finally:
        for pid in processes.descendants(p.pid):
            os.kill(pid, signal.SIGKILL)
        if p.is_alive():
            p.kill()

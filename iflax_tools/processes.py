"""Every process the toolchain starts or stops: forked children, planner process groups, stop signals.

The planner's engines, 3R's branches, streams' per-problem children and the generators' worker pools all start
and stop their processes through this module, so that these rules hold everywhere:
- a child gets the parent-death signal: a SIGKILLed tool leaves nothing behind;
- SIGINT and SIGTERM are held while forking (a handler's exception inside Python's after-fork hooks is
  swallowed, and the stop lost) and let in again by the child once its own handlers are set;
- a program run for its output (FD's search, the driver, VAL) gets a process group of its own, killed whole,
  and, since that group is a session of its own, its caller's niceness given to the session (`carry_niceness`).
"""

from __future__ import annotations

import contextlib
import ctypes
import multiprocessing
import os
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from multiprocessing.connection import wait  # noqa: F401 - the children's pipes and sentinels, waited on here
from pathlib import Path

BACKGROUND_NICENESS = 10  # a search that yields the cores to another (`lower_priority`): CFS weight 110 against 1024
JOIN_TIMEOUT_S = 5.0  # how long a stopped child may take to exit before it is SIGKILLed
STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)
FORK = multiprocessing.get_context("fork")  # children inherit the parsed domain, model and imports
_PR_SET_PDEATHSIG = 1  # <linux/prctl.h>
_SETPRIV = shutil.which("setpriv")  # util-linux: sets the parent-death signal of a command it then execs


def set_parent_death_signal() -> None:
    """Ask Linux to SIGKILL this process when its parent dies (no-op elsewhere); exit if it already has."""
    parent = os.getppid()
    try:
        ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:  # the parent died before the request took effect
        os._exit(1)


@contextlib.contextmanager
def signals_held():
    """Hold SIGINT and SIGTERM while forking: delivered inside Python's after-fork hooks, a handler's
    exception is swallowed there ("Exception ignored") and the stop is lost. Held ones arrive on exit."""
    old = signal.pthread_sigmask(signal.SIG_BLOCK, STOP_SIGNALS)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def release_signals() -> None:
    """In a child forked under `signals_held`: let SIGINT and SIGTERM in again (after its own handlers are set)."""
    signal.pthread_sigmask(signal.SIG_UNBLOCK, STOP_SIGNALS)


def _flush() -> None:
    sys.stdout.flush()
    sys.stderr.flush()


def child_begins(on_sigterm=None, ignore_sigint: bool = False) -> None:
    """In a forked child, first thing: the parent-death signal, its own SIGTERM handler (``on_sigterm``; the
    inherited one otherwise) and SIGINT ignored when the parent decides; then the stop signals let in."""
    set_parent_death_signal()
    if on_sigterm is not None:
        signal.signal(signal.SIGTERM, on_sigterm)
    if ignore_sigint:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    release_signals()


def exit_on_sigterm(signum, frame):
    """A SIGTERM handler that raises SystemExit, so that `run_killable` takes the child's planner down with it."""
    raise SystemExit(128 + signum)


def start_child(target, args: tuple, name: str, daemon: bool = False):
    """Return a started forked `multiprocessing.Process` running ``target(*args)`` (stdio flushed before, the
    stop signals held across the fork); ``target`` calls `child_begins` first."""
    _flush()
    p = FORK.Process(target=target, args=args, name=name, daemon=daemon)
    with signals_held():
        p.start()
    return p


def stop(processes) -> None:
    """SIGTERM every live process of ``processes``, then join each (SIGKILL one that does not exit in time)."""
    processes = list(processes)
    for p in processes:
        if p.is_alive():
            p.terminate()
    for p in processes:
        p.join(JOIN_TIMEOUT_S)
        if p.is_alive():
            p.kill()
            p.join()


def descendants(pid: int) -> list:
    """Return the pids of a process's children, their children and so on (Linux's /proc; [] elsewhere)."""
    out, todo = [], [pid]
    while todo:
        p = todo.pop()
        for children in Path(f"/proc/{p}/task").glob("*/children"):
            try:
                kids = [int(k) for k in children.read_text().split()]
            except OSError:  # gone meanwhile
                continue
            out += kids
            todo += kids
    return out


def signal_tree(pid: int, sig: int) -> None:
    """Send ``sig`` to a process, then to every process under it, again until no new one appears (a process
    stopped meanwhile starts no more); returns None. A process that is gone meanwhile is passed over."""
    sent, todo = set(), [pid]
    for _ in range(3):
        for p in todo:
            try:
                os.kill(p, sig)
            except ProcessLookupError:
                pass
        sent.update(todo)
        todo = [p for p in descendants(pid) if p not in sent]
        if not todo:
            return


def lower_priority(pid: int, by: int = BACKGROUND_NICENESS) -> None:
    """Raise the niceness of a process and of every process under it by ``by`` (19 at most), and of the scheduling
    group of each that leads a session; returns None. A planner it starts later gets its niceness (`carry_niceness`);
    a process that is gone meanwhile is passed over."""
    for p in [pid, *descendants(pid)]:
        try:
            nice = min(19, os.getpriority(os.PRIO_PROCESS, p) + by)
            os.setpriority(os.PRIO_PROCESS, p, nice)
            if os.getsid(p) == p:  # a planner in a session of its own: its group's niceness is what counts
                _nice_session(p, nice)
        except (ProcessLookupError, PermissionError):
            pass


def stop_pool(pool, grace: float = JOIN_TIMEOUT_S) -> None:
    """Terminate a fork `Pool` and join it; a worker still alive ``grace`` seconds into Pool.terminate's own joins
    is SIGKILLed (its planners die with it: the parent-death signal). Pool.terminate holds the task queue's lock
    and waits for each worker with no timeout, and a worker that let its SIGTERM by (seen, rarely, in the
    generators' pools) would keep it waiting for ever."""
    workers = list(pool._pool)  # this pool's own worker processes (Pool has no public accessor; others' are not ours)
    stopper = threading.Thread(target=pool.terminate, name="stop-pool", daemon=True)
    stopper.start()
    stopper.join(grace)
    if stopper.is_alive():
        for worker in workers:
            if worker.exitcode is None:
                worker.kill()
        stopper.join()
    pool.join()


def fork_pool(jobs: int, initializer, initargs: tuple):
    """Return a fork `multiprocessing.Pool` of ``jobs`` workers, started with the stop signals held (the
    initializer sets its handlers, then calls `release_signals`)."""
    with signals_held():
        return FORK.Pool(jobs, initializer=initializer, initargs=initargs)


def fork(child) -> int:
    """Fork this process, run ``child()`` in the child (it must end with os._exit) and return the child's pid."""
    _flush()
    with signals_held():
        pid = os.fork()
        if pid == 0:
            child()
            os._exit(1)  # child() must not return; if it does, the child still never runs the parent's code
    return pid


def kill_pid(pid: int) -> None:
    """SIGKILL a forked child and reap it; returns None (a child already gone is fine)."""
    try:
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    os.waitpid(pid, 0)


def _kill_group(proc: subprocess.Popen, wait: bool = True) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    if wait:
        proc.wait()


def carry_niceness(pid="self") -> None:
    """Give a session's scheduling group (Linux's autogroup) the niceness of this process; returns None. Across
    sessions the kernel weighs groups, not processes, so without it the planner that a niced process starts in a
    session of its own would not be niced at all."""
    nice = os.getpriority(os.PRIO_PROCESS, 0)
    if nice > 0:
        _nice_session(pid, nice)


def _nice_session(pid, nice: int) -> None:
    try:
        with open(f"/proc/{pid}/autogroup", "w") as group:
            group.write(str(nice))
    except OSError:  # no autogroups here, or the process is gone
        pass


def _child_setup(setup):
    """Return the pre-exec function of a planner child: the parent-death signal, the stop signals let in, the
    caller's niceness carried into its session, then ``setup`` (resource limits) when given."""
    def preexec():
        set_parent_death_signal()
        release_signals()
        carry_niceness()
        if setup is not None:
            setup()
    return preexec


def run_killable(cmd: list, timeout: float, cwd: str | None = None, stdin=None, setup=None) -> tuple:
    """Run ``cmd`` in its own process group; return (exit code or None on timeout, stdout, elapsed).

    The child dies with this process (parent-death signal). With ``setup`` (run in the child before exec) the
    child is forked with Python code in it; without, it is spawned directly (vfork: nothing of a large parent is
    copied into the child's CPU time, which the generators measure) and `setpriv` sets the signal, when present."""
    start = time.monotonic()
    preexec, held = None, contextlib.nullcontext()
    if setup is not None:
        preexec = _child_setup(setup)
        held = signals_held()  # Python's fork hooks run only on this path
    elif _SETPRIV:
        cmd = [_SETPRIV, "--pdeathsig", "KILL", "--", *cmd]
    proc = None
    try:
        with held:
            proc = subprocess.Popen(
                cmd, cwd=cwd, stdin=stdin if stdin is not None else subprocess.DEVNULL, stdout=subprocess.PIPE,
                stderr=subprocess.STDOUT, text=True, start_new_session=True, preexec_fn=preexec,
            )
        if preexec is None:
            carry_niceness(proc.pid)
        # the timeout counts from the call: on a loaded machine a forked child can take a second to exec
        out, _ = proc.communicate(timeout=max(timeout - (time.monotonic() - start), 0.01))
        _kill_group(proc, wait=False)  # a driver that died (or was killed) may leave its search process behind
        return proc.returncode, out, time.monotonic() - start
    except subprocess.TimeoutExpired:
        _kill_group(proc)
        return None, "", time.monotonic() - start
    except BaseException:  # interrupted (SIGTERM handler, KeyboardInterrupt): take the planner down too
        if proc is not None:
            _kill_group(proc)
        raise


def run_first(cmds: list, timeout: float, stdin_paths: list, decisive, cwd: str | None = None, setups=None,
              delays=None) -> tuple:
    """Run the commands side by side, each in its own process group (stdin from its file, the parent-death signal,
    ``setups[i]`` run before exec), command i once ``delays[i]`` seconds have passed (all at once unless told);
    return (index, exit code, stdout, elapsed) of the first to end with an exit code that ``decisive(index, code)``
    accepts, killing the others, or (None, None, "", elapsed) at ``timeout``. The others' ends that are not
    decisive are waited past; command 0 should always be decisive and start at once."""
    start = time.monotonic()
    setups = setups or [None] * len(cmds)
    delay = (lambda i: 0.0) if delays is None else delays.__getitem__  # noqa: E731
    waiting = sorted(range(len(cmds)), key=delay)
    procs, outs, live = {}, {}, {}  # index -> Popen, its stdout file; pidfd -> index

    def launch(i):
        outs[i] = tempfile.TemporaryFile(mode="w+", dir=cwd)
        with signals_held(), open(stdin_paths[i]) as stdin:
            procs[i] = subprocess.Popen(cmds[i], cwd=cwd, stdin=stdin, stdout=outs[i], stderr=subprocess.STDOUT,
                                        text=True, start_new_session=True, preexec_fn=_child_setup(setups[i]))
        live[os.pidfd_open(procs[i].pid)] = i

    try:
        try:
            while live or waiting:
                now = time.monotonic() - start
                while waiting and delay(waiting[0]) <= now:
                    launch(waiting.pop(0))
                left = timeout - now
                if left <= 0:
                    break
                if waiting:
                    left = min(left, delay(waiting[0]) - now)
                for fd in select.select(list(live), [], [], left)[0]:
                    i = live.pop(fd)
                    os.close(fd)
                    code = procs[i].wait()
                    if decisive(i, code):
                        outs[i].seek(0)
                        return i, code, outs[i].read(), time.monotonic() - start
        finally:
            for fd in live:
                os.close(fd)
        return None, None, "", time.monotonic() - start
    finally:  # a win, the timeout, or an interruption: every group goes, whatever it left behind
        for proc in procs.values():
            _kill_group(proc)
        for out in outs.values():
            out.close()

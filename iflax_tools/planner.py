"""Fast Downward (lama-first) with a wall-clock budget and a clean kill, by one of two engines.

- ``warm`` (the default, `warm_engine`): the translator imported once in this process, each task translated
  in a forked child and searched by the `downward` binary directly;
- ``driver`` (the reference): FD's `fast-downward.py` driver as a subprocess, a new interpreter per call.

This module, `warm_engine` and `validator` are the only ones that start or kill processes. Each call plans
in its own temporary directory, so calls can run in parallel; the directory and the planner's whole
process group are gone when `plan` returns, raises, or its caller is interrupted; every child gets the
parent-death signal, so a SIGKILLed tool leaves no planner behind either.
"""

from __future__ import annotations

import contextlib
import ctypes
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

from .exitcodes import ToolError
from .files import package_file

SOLVED, UNSOLVABLE, TIMEOUT, MEMOUT, ERROR = "solved", "unsolvable", "timeout", "memout", "error"

# Fast Downward driver exit code -> our status (driver/returncodes.py). 11 and 12 both mean
# "this task has no plan" for us: lama-first prunes nothing that makes it incomplete here.
FD_STATUS = {
    0: SOLVED, 1: SOLVED, 2: SOLVED, 3: SOLVED,
    10: UNSOLVABLE, 11: UNSOLVABLE, 12: UNSOLVABLE,
    20: MEMOUT, 21: TIMEOUT, 22: MEMOUT, 23: TIMEOUT, 24: MEMOUT,
}  # 30-37 and anything else: ERROR

ALIAS = "lama-first"
# The driver aliases a user may ask for: the satisficing default, and the optimal one the Flax release labels with.
ALIASES = ("lama-first", "seq-opt-lmcut")
ENGINES = ("warm", "driver")
DEFAULT_ENGINE = os.environ.get("IFLAX_ENGINE", "warm")
_PR_SET_PDEATHSIG = 1  # <linux/prctl.h>
_SETPRIV = shutil.which("setpriv")  # util-linux: sets the parent-death signal of a command it then execs


# The per-call time split and grounded size that every report's planner calls carry.
SPLIT = ("translate_time", "search_time", "atoms", "variables", "facts", "operators")
# The translator's own log lines for the grounded size (the driver prints all four; the warm engine's child
# reads the SAS task's sizes directly and only the atoms from its log).
SIZE_PATTERNS = {"atoms": r"(\d+) relevant atoms", "variables": r"Translator variables: (\d+)",
                 "facts": r"Translator facts: (\d+)", "operators": r"Translator operators: (\d+)"}


def grounded_size(log: str) -> dict:
    """Return the grounded size that a translator log states (field -> int; absent lines give no entry)."""
    out = {}
    for key, pattern in SIZE_PATTERNS.items():
        value = _number(pattern, log)
        if value is not None:
            out[key] = value
    return out


@dataclass
class PlanResult:
    """What one planner call did: status, plan lines and search statistics."""

    status: str
    plan: list = field(default_factory=list)  # ["(action arg ...)", ...], lower-case as FD writes them
    evaluated: int | None = None
    expanded: int | None = None
    wall_time: float = 0.0
    translate_time: float | None = None
    search_time: float | None = None
    fd_exit_code: int | None = None
    message: str = ""
    proof: str | None = None  # for unsolvable: "reachability" (relaxed exploration), "translator" or None (search)
    engine: str = ""
    # The grounded size: the translator's relevant atoms, and the SAS task's variables, facts and operators.
    atoms: int | None = None
    variables: int | None = None
    facts: int | None = None
    operators: int | None = None

    @property
    def solved(self) -> bool:
        """Return True when a plan was found."""
        return self.status == SOLVED

    def split(self) -> dict:
        """Return where the call's time went and what it grounded (`SPLIT`'s fields; None where not reached)."""
        return {k: getattr(self, k) for k in SPLIT}

    def to_json(self) -> dict:
        """Return the result as plain JSON types."""
        return asdict(self)


def fast_downward_driver() -> str:
    """Return the path of the bundled fast-downward.py, located without importing up_fast_downward."""
    return package_file("up_fast_downward", "downward/fast-downward.py", "Fast Downward", "driver")


def _number(pattern: str, text: str, cast=int):
    found = re.findall(pattern, text)
    return cast(found[-1]) if found else None


def _kill_group(proc: subprocess.Popen) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    proc.wait()


def _kill_stragglers(proc: subprocess.Popen) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass


def set_parent_death_signal() -> None:
    """Ask Linux to SIGKILL this process when its parent dies (no-op elsewhere); exit if it already has."""
    parent = os.getppid()
    try:
        ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:  # the parent died before the request took effect
        os._exit(1)


STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)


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


def run_killable(cmd: list, timeout: float, cwd: str | None = None, stdin=None, setup=None) -> tuple:
    """Run ``cmd`` in its own process group; return (exit code or None on timeout, stdout, elapsed).

    The child dies with this process (parent-death signal). With ``setup`` (run in the child before exec) the
    child is forked with Python code in it; without, it is spawned directly (vfork: nothing of a large parent is
    copied into the child's CPU time, which the generators measure) and `setpriv` sets the signal, when present."""
    start = time.monotonic()
    preexec, held = None, contextlib.nullcontext()
    if setup is not None:
        def preexec():
            set_parent_death_signal()
            release_signals()
            setup()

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
        out, _ = proc.communicate(timeout=max(timeout, 0.01))
        _kill_stragglers(proc)  # a driver that died (or was killed) may leave its search process behind
        return proc.returncode, out, time.monotonic() - start
    except subprocess.TimeoutExpired:
        _kill_group(proc)
        return None, "", time.monotonic() - start
    except BaseException:  # interrupted (SIGTERM handler, KeyboardInterrupt): take the planner down too
        if proc is not None:
            _kill_group(proc)
        raise


def problem_file(problem, tmp: str) -> str:
    """Return the path of a problem given as a path, or as PDDL text written into the folder ``tmp``."""
    if isinstance(problem, str) and problem.lstrip().startswith("("):
        path = os.path.join(tmp, "problem.pddl")
        Path(path).write_text(problem)
        return path
    return os.path.abspath(str(problem))


def plan(domain_path, problem, time_limit: float, memory_limit_mb: int | None = None,
         engine: str | None = None, alias: str = ALIAS) -> PlanResult:
    """Return the result of a driver alias (lama-first unless told) on a problem (path, PDDL text or Task)
    within ``time_limit`` wall seconds."""
    engine = engine or DEFAULT_ENGINE
    if alias not in ALIASES:
        raise ToolError(f"unknown planner configuration '{alias}' (one of {', '.join(ALIASES)})")
    if engine == "warm":
        from . import warm_engine

        result = warm_engine.plan(domain_path, problem, time_limit, memory_limit_mb, alias)
    elif engine == "driver":
        result = _plan_by_driver(domain_path, problem, time_limit, memory_limit_mb, alias)
    else:
        raise ToolError(f"unknown planner engine '{engine}' (one of {', '.join(ENGINES)})")
    result.engine = engine
    return result


def _plan_by_driver(domain_path, problem, time_limit: float, memory_limit_mb: int | None, alias: str) -> PlanResult:
    if time_limit <= 0:
        return PlanResult(TIMEOUT, message="no time left")
    if not isinstance(problem, (str, Path)):
        problem = problem.to_pddl()
    with tempfile.TemporaryDirectory(prefix="iflax-fd-") as tmp:
        problem_path = problem_file(problem, tmp)
        plan_file = os.path.join(tmp, "sas_plan")
        backstop = max(1, math.ceil(time_limit) + 1)  # FD's own limit is integer CPU seconds
        cmd = [
            sys.executable, fast_downward_driver(),
            "--plan-file", plan_file, "--sas-file", os.path.join(tmp, "output.sas"),
            "--overall-time-limit", f"{backstop}s",
        ]
        if memory_limit_mb:
            cmd += ["--overall-memory-limit", f"{memory_limit_mb}M"]
        cmd += ["--alias", alias, os.path.abspath(str(domain_path)), problem_path]
        code, out, elapsed = run_killable(cmd, time_limit, cwd=tmp)
        if code is None:
            return PlanResult(TIMEOUT, wall_time=elapsed, message=f"killed at the {time_limit:g} s deadline")
        result = result_from_output(code, out, plan_file, elapsed,
                                    _number(r"Done! \[[\d.]+s CPU, ([\d.]+)s wall-clock\]", out, float))
        if code == 10:
            result.proof = "translator"
        return result


def result_from_output(code: int, out: str, plan_file: str, wall: float, translate_time=None,
                       size: dict | None = None) -> PlanResult:
    """Return the PlanResult of a finished FD run (driver or search binary): status, plan, statistics;
    ``size`` is the grounded size when the output does not state it (the search binary's)."""
    status = FD_STATUS.get(code, ERROR)
    steps = []
    if status == SOLVED and os.path.isfile(plan_file):
        steps = [ln.strip() for ln in Path(plan_file).read_text().splitlines() if ln.strip().startswith("(")]
    elif status == SOLVED:
        status = ERROR
    message = ""
    if status == ERROR:
        tail = [ln for ln in out.strip().splitlines() if ln.strip()][-3:]
        message = f"Fast Downward exit code {code}: " + " | ".join(tail)[:300]
    return PlanResult(
        status,
        steps,
        evaluated=_number(r"Evaluated (\d+) state", out),
        expanded=_number(r"Expanded (\d+) state", out),
        wall_time=wall,
        translate_time=translate_time,
        search_time=_number(r"Search time: ([\d.]+)s", out, float),
        fd_exit_code=code,
        message=message,
        **{**grounded_size(out), **(size or {})},
    )


def format_plan(steps: list) -> str:
    """Return a plan in Fast Downward's sas_plan format, with its unit-cost trailer."""
    return "".join(f"{s}\n" for s in steps) + f"; cost = {len(steps)} (unit cost)\n"


def parse_plan(text: str) -> list:
    """Return the action lines of a sas_plan text (comments and blank lines dropped)."""
    steps = []
    for line in text.splitlines():
        line = line.split(";", 1)[0].strip()
        if line:
            if not (line.startswith("(") and line.endswith(")")):
                raise ToolError(f"malformed plan line: {line[:80]}")
            steps.append(" ".join(line.split()).lower())
    return steps

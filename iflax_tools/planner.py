"""Fast Downward (lama-first) as a subprocess, with a wall-clock budget and a clean kill.

The only module, with `validator`, that starts or kills processes. Each call plans in its own
temporary directory, so calls can run in parallel; the directory and the planner's whole
process group are gone when `plan` returns, raises, or its caller is interrupted.
"""

from __future__ import annotations

import math
import os
import re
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

    @property
    def solved(self) -> bool:
        """Return True when a plan was found."""
        return self.status == SOLVED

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


def run_killable(cmd: list, timeout: float, cwd: str | None = None) -> tuple:
    """Run ``cmd`` in its own process group; return (exit code or None on timeout, stdout, elapsed)."""
    start = time.monotonic()
    proc = subprocess.Popen(
        cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True
    )
    try:
        out, _ = proc.communicate(timeout=max(timeout, 0.01))
        _kill_stragglers(proc)  # a driver that died (or was killed) may leave its search process behind
        return proc.returncode, out, time.monotonic() - start
    except subprocess.TimeoutExpired:
        _kill_group(proc)
        return None, "", time.monotonic() - start
    except BaseException:  # interrupted (SIGTERM handler, KeyboardInterrupt): take the planner down too
        _kill_group(proc)
        raise


def problem_file(problem, tmp: str) -> str:
    """Return the path of a problem given as a path, or as PDDL text written into the folder ``tmp``."""
    if isinstance(problem, str) and problem.lstrip().startswith("("):
        path = os.path.join(tmp, "problem.pddl")
        Path(path).write_text(problem)
        return path
    return os.path.abspath(str(problem))


def plan(domain_path, problem, time_limit: float, memory_limit_mb: int | None = None) -> PlanResult:
    """Return the result of lama-first on a problem (a path, or PDDL text) within ``time_limit`` wall seconds."""
    if time_limit <= 0:
        return PlanResult(TIMEOUT, message="no time left")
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
        cmd += ["--alias", ALIAS, os.path.abspath(str(domain_path)), problem_path]
        code, out, elapsed = run_killable(cmd, time_limit, cwd=tmp)
        if code is None:
            return PlanResult(TIMEOUT, wall_time=elapsed, message=f"killed at the {time_limit:g} s deadline")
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
            wall_time=elapsed,
            translate_time=_number(r"Done! \[[\d.]+s CPU, ([\d.]+)s wall-clock\]", out, float),
            search_time=_number(r"Search time: ([\d.]+)s", out, float),
            fd_exit_code=code,
            message=message,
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

"""Fast Downward with a wall-clock budget and a clean kill, by one of two engines.

- ``warm`` (the default, `warm_engine`): the translator imported once in this process, each task translated
  in a forked child and searched by the `downward` binary directly;
- ``ground``: the warm engine with our own grounder (`grounder`) in place of FD's translator wherever the
  task is in its fragment (plain STRIPS with types), the translator elsewhere;
- ``driver`` (the reference): FD's `fast-downward.py` driver as a subprocess, a new interpreter per call.

Each call plans in its own temporary directory, so calls can run in parallel; the directory and the planner's
whole process group are gone when `plan` returns, raises, or its caller is interrupted (`processes`). What FD
prints is read by `fd_output`, whose names this module re-exports for its callers.
"""

from __future__ import annotations

import math
import os
import sys
import tempfile
from pathlib import Path

from . import reachability, warm_engine
from .exitcodes import ToolError
from .fd_output import (  # noqa: F401 - FD_STATUS ... parse_plan re-exported: the planner's vocabulary for callers
    ALIAS, FD_STATUS, REFUTERS, SOLVED, SPLIT, TIMEOUT, UNSOLVABLE, Configuration, PlanResult, check_alias, fast_downward_driver,
    format_plan, number, parse_plan, result_from_output, stopped_at_deadline,
)
from .files import problem_file
from .processes import run_killable

ENGINES = ("warm", "ground", "driver")
DEFAULT_ENGINE = os.environ.get("IFLAX_ENGINE", "ground")


def plan(domain_path, problem, time_limit: float, memory_limit_mb: int | None = None,
         engine: str | None = None, alias: str = ALIAS, config: Configuration | None = None) -> PlanResult:
    """Return the result of Fast Downward on a problem (path, PDDL text or Task) within ``time_limit`` wall
    seconds: a driver alias (lama-first unless told), or ``config`` (an alias or a search of one's own)."""
    engine = engine or DEFAULT_ENGINE
    config = config or Configuration(alias)
    if config.search is None:
        check_alias(config.alias)
    if engine in ("warm", "ground"):
        result = warm_engine.plan(domain_path, problem, time_limit, memory_limit_mb, config, ground=engine == "ground")
    elif engine == "driver":
        result = _plan_by_driver(domain_path, problem, time_limit, memory_limit_mb, config)
    else:
        raise ToolError(f"unknown planner engine '{engine}' (one of {', '.join(ENGINES)})")
    result.engine = engine
    return result


def prepare(domain_path, task, deadline: float, engine: str | None = None) -> object:
    """Return the goal's verdict in the delete relaxation of a sub-task (`reachability`'s UNREACHABLE, or another
    value), found in this process before its call is planned in a forked child: with the ground engine, the relaxed
    fixpoint and FD's invariants that the call will look up are found here too, kept for the child and for the
    next, larger sub-task of this process (`warm_engine.explore_here`)."""
    if (engine or DEFAULT_ENGINE) == "ground":
        return warm_engine.explore_here(os.path.abspath(str(domain_path)), task, deadline)[1]
    return reachability.goal_reachable(task, deadline)


searched_without_plan, remember = warm_engine.searched_without_plan, warm_engine.remember  # a child's verdicts


def _plan_by_driver(domain_path, problem, time_limit: float, memory_limit_mb: int | None,
                    config: Configuration) -> PlanResult:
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
        cmd += config.driver_args(os.path.abspath(str(domain_path)), problem_path)
        code, out, elapsed = run_killable(cmd, time_limit, cwd=tmp)
        if code is None:
            return stopped_at_deadline(plan_file, elapsed, time_limit)
        result = result_from_output(code, out, plan_file, elapsed,
                                    number(r"Done! \[[\d.]+s CPU, ([\d.]+)s wall-clock\]", out, float))
        if code == 10:
            result.proof = "translator"
        return result

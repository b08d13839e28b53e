"""Warm Fast Downward: the translator imported once per process, the search binary run on each SAS task.

Per call: the problem is translated in a forked child of this process (so the wall-clock deadline covers
translation too: a slow translation is killed like a slow search), then the `downward` search binary runs
lama-first (its configuration read from the driver's own alias table) on the SAS file, in its own process
group. No Python interpreter starts per call.

A task given as a `Task` (every sub-task) is first checked for relaxed reachability in this process
(`reachability`): a goal unreachable without delete effects proves the sub-task unsolvable, with no fork,
translation or search. When the translator itself finds the task unsolvable (its own relaxed exploration
or a trivially false goal), the child says so and no search runs either. With our grounder (`ground`), that check
is the whole relaxed fixpoint, which the grounding child inherits instead of finding it again; the process keeps
the last call's fixpoint, and a call on a sub-task that contains the last one continues it. A SAS task that this
process already searched to the end without a plan (with the same configuration) is not searched again (proof
"unchanged"): a Restart or Rollback step whose new objects no ground action reaches.
"""

from __future__ import annotations

import contextlib
import gc
import hashlib
import json
import math
import os
import resource
import select
import signal
import sys
import tempfile
import time
from pathlib import Path

from . import grounder, processes, reachability
from .fd_output import ALIAS, ERROR, MEMOUT, REFUTER_MEMORY_MB, REFUTERS, TIMEOUT, UNSOLVABLE, Configuration, \
    PlanResult, grounded_size, result_from_output, stopped_at_deadline
from .files import package_file, problem_file

REACHABILITY = "reachability"  # PlanResult.proof when relaxed reachability refuted the goal
UNCHANGED = "unchanged"  # PlanResult.proof: a SAS task this process already searched to the end, without a plan
_FIXPOINT: dict = {}  # "last": the last call's relaxed fixpoint (a next, larger sub-task continues it)
_NO_PLAN: dict = {}  # digest of a (configuration, SAS task) pair this process searched without a plan -> FD's code
_NO_PLAN_KEPT = 256  # the newest ones


@contextlib.contextmanager
def from_scratch():
    """Within this, calls continue no earlier call's fixpoint and reuse no earlier call's verdict; what the calls
    before kept is back after it (benchmarks that time a call from scratch, tests that compare engines)."""
    saved = dict(_FIXPOINT), dict(_NO_PLAN)
    _FIXPOINT.clear()
    _NO_PLAN.clear()
    try:
        yield
    finally:
        for kept, old in zip((_FIXPOINT, _NO_PLAN), saved):
            kept.clear()
            kept.update(old)


def _digest(config: Configuration, sas_file: str) -> bytes:
    """Return a digest of the search configuration and the SAS file: equal digests, the same search."""
    h = hashlib.blake2b(repr((config.search_args(), config.refute)).encode(), digest_size=16)
    with open(sas_file, "rb") as f:
        while chunk := f.read(1 << 20):
            h.update(chunk)
    return h.digest()


def search_binary() -> str:
    """Return the path of Fast Downward's `downward` search binary inside the installed wheel."""
    return package_file("up_fast_downward", "downward/builds/release/bin/downward", "Fast Downward", "search binary")


def search_options(alias: str = ALIAS) -> tuple:
    """Return the search component's arguments for a driver alias, read from the driver's alias table."""
    return Configuration(alias).search_args()


def _problem_lists(task) -> list:
    """Return a Task as the nested lists the translator's lisp parser would make of its PDDL (lower-cased)."""
    low = str.lower
    objects = []
    for name, typ in task.objects.items():
        objects += [low(name), "-", low(typ)] if task.domain.typed else [low(name)]
    return [
        "define", ["problem", low(task.name)], [":domain", low(task.domain.name)],
        [":objects", *objects],
        [":init", *[[low(x) for x in atom] for atom in sorted(task.init)],
         *[["=", [low(x) for x in fluent], value] for fluent, value in task.numeric]],
        [":goal", ["and", *[[low(x) for x in atom] for atom in task.goal],
                   *[["not", [low(x) for x in atom]] for atom in task.negative_goal]]],
        *([[":metric", *_lists(task.metric)]] if task.metric is not None else []),
    ]


def _lists(form):
    """Return a form held as tuples as the translator's nested lists, lower-cased."""
    return form.lower() if isinstance(form, str) else [_lists(x) for x in form]


def _translate_child(domain_path: str, problem, sas_file: str, log_file: str, conn: int, options: tuple,
                     ground: bool, explored) -> None:
    """In the forked child: translate, write the SAS file, send one JSON verdict line, never return."""
    code = 0
    gc.freeze()  # the inherited heap (a whole tool, a test runner) is not the translator's: keep GC off it
    try:
        processes.child_begins(on_sigterm=signal.SIG_DFL, ignore_sigint=True)  # the parent decides, and kills it
        out = os.open(log_file, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        os.dup2(out, 1)
        os.dup2(out, 2)
        sys.stdout = sys.stderr = open(out, "w", closefd=False)  # even where sys.stdout was not fd 1 (pytest)
        verdict = None
        if ground and not options:
            verdict = _ground(domain_path, problem, sas_file, explored)
        if verdict is None:
            verdict = _translate(domain_path, problem, sas_file, log_file, options)
    except MemoryError:
        verdict = {"status": MEMOUT, "message": "the translator ran out of memory"}
    except BaseException as err:  # noqa: BLE001 - anything else is the translator's error, reported as such
        verdict = {"status": ERROR, "message": f"translator: {type(err).__name__}: {str(err)[:200]}"}
    try:
        os.write(conn, (json.dumps(verdict) + "\n").encode())
    except BaseException:  # noqa: BLE001 - the parent is gone or stopped listening
        code = 1
    os._exit(code)


@contextlib.contextmanager
def _collector_off():
    """The relaxed fixpoint and our grounder make millions of tuples and no reference cycles: Python's collector
    would only walk them (and the whole heap of the tool around them) again and again."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


def _ground(domain_path: str, problem, sas_file: str, explored=None) -> dict | None:
    """Return the verdict of our own grounder (`grounder`), or None where the translator must decide."""
    start = time.monotonic()
    if isinstance(problem, str):
        from .pddl_task import load_task

        try:
            problem = load_task(problem, domain=domain_path)
        except Exception:  # noqa: BLE001 - what our reader refuses, the translator reads or reports
            return None
    with _collector_off():
        encoded = grounder.encode(domain_path, problem, explored=explored)
    if encoded is None:
        return None
    if encoded.sas is None:
        verdict = {"status": UNSOLVABLE, "proof": "grounder", "message": encoded.message}
    else:
        with open(sas_file, "w") as f:
            f.write(encoded.sas)
        verdict = {"status": "translated"}
    return {**verdict, "translate_time": round(time.monotonic() - start, 4), "size": encoded.size,
            "grounder": "iflax"}


class _Refuted(Exception):
    pass


def _translate(domain_path: str, problem, sas_file: str, log_file: str, translate_options: tuple = ()) -> dict:
    from fast_downward.translate import main as translator, normalize, options
    from fast_downward.translate.pddl_parser import parsing_functions
    from fast_downward.translate.pddl_parser.pddl_file import parse_pddl_file

    start = time.monotonic()
    options.set_options([domain_path, "problem.pddl", "--sas-file", sas_file, *translate_options])
    if isinstance(problem, str):
        problem_lists = parse_pddl_file("problem", problem)
    else:
        problem_lists = _problem_lists(problem)
    task = parsing_functions.parse_task(reachability.parsed_domain(domain_path), problem_lists)
    normalize.normalize(task)

    def refuted(message):
        raise _Refuted(message)

    translator.unsolvable_sas_task = refuted  # only in this child: stop at the translator's "no plan" verdict
    try:
        sas_task = translator.pddl_to_sas(task)
    except _Refuted as verdict:
        return {"status": UNSOLVABLE, "proof": "translator", "message": str(verdict), "grounder": "translator",
                "translate_time": round(time.monotonic() - start, 4), "size": _logged_size(log_file)}
    with open(sas_file, "w") as f:
        sas_task.output(f)
    ranges = sas_task.variables.ranges
    size = {**_logged_size(log_file), "variables": len(ranges), "facts": sum(ranges),
            "operators": len(sas_task.operators)}
    return {"status": "translated", "translate_time": round(time.monotonic() - start, 4), "size": size,
            "grounder": "translator"}


def _logged_size(log_file: str) -> dict:
    sys.stdout.flush()  # the translator prints to this child's stdout, which is the log file
    with open(log_file) as f:
        return grounded_size(f.read())


def _wait_translation(pid: int, conn: int, deadline: float) -> dict | None:
    """Return the child's verdict, or None when the deadline came first (the child is killed then)."""
    data = b""
    try:
        while b"\n" not in data:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([conn], [], [], left)[0]:
                return None
            chunk = os.read(conn, 65536)
            if not chunk:
                break
            data += chunk
    finally:
        os.close(conn)
        processes.kill_pid(pid)
    try:
        return json.loads(data.decode())
    except ValueError:
        return {"status": ERROR, "message": "the translator process died without a verdict"}


def translate(domain_path: str, problem, sas_file: str, deadline: float, options: tuple = (),
              ground: bool = False, explored=None) -> dict | None:
    """Return the translation verdict of a problem (path, or Task) written to ``sas_file``; None on timeout.
    With ``ground``, our own grounder writes the SAS task where it can, FD's translator elsewhere; ``explored``:
    the Task's relaxed fixpoint, found in this process (the child inherits it).

    A verdict is {"status": "translated" | "unsolvable" | "memout" | "error", "translate_time", "grounder",
    ...}."""
    reachability.parsed_domain(domain_path)  # parsed here, before the fork, so every later call finds it parsed
    if ground:
        grounder.prepare(domain_path)  # read and compiled here too, once, for every child
    from fast_downward.translate import main as _  # noqa: F401 - imported once, inherited by each child

    reader, writer = os.pipe()
    log = os.path.join(os.path.dirname(sas_file), "translate.log")

    def child():
        os.close(reader)
        _translate_child(domain_path, problem, sas_file, log, writer, options, ground, explored)

    pid = processes.fork(child)
    os.close(writer)
    return _wait_translation(pid, reader, deadline)


def explore_here(domain_path: str, task, deadline: float):
    """Return (the task's whole relaxed fixpoint or None, its goal verdict), found in this process and kept as the
    last fixpoint: a next, larger sub-task continues it, and a child forked after this inherits it and what it
    found of FD's invariants (`grounder.preload`), so that a call planned there grounds as it would here."""
    with _collector_off():
        explored = reachability.explore(task, deadline, _FIXPOINT.pop("last", None))
        if explored is not None and explored.reachable:
            grounder.preload(domain_path, task, explored)
    if explored is not None:
        _FIXPOINT["last"] = explored  # `explore` checks that a later task may continue it
    return explored, None if explored is None else explored.reachable


def searched_without_plan() -> dict:
    """Return the verdicts this process keeps of SAS tasks it searched to the end without a plan (digest -> FD's
    code): a forked child sends them back, and `remember` takes them in."""
    return dict(_NO_PLAN)


def remember(verdicts: dict) -> None:
    """Keep another process's `searched_without_plan` verdicts as this one's own."""
    _NO_PLAN.update(verdicts)
    while len(_NO_PLAN) > _NO_PLAN_KEPT:
        del _NO_PLAN[next(iter(_NO_PLAN))]


def plan(domain_path, problem, time_limit: float, memory_limit_mb: int | None = None,
         config: Configuration = Configuration(), ground: bool = False) -> PlanResult:
    """Return the result of a configuration (an alias, or a search of one's own) on a problem (path, PDDL text or
    Task) within ``time_limit`` wall seconds; ``ground`` grounds with our own grounder where it can."""
    start = time.monotonic()
    if time_limit <= 0:
        return PlanResult(TIMEOUT, message="no time left")
    deadline = start + time_limit
    domain_path = os.path.abspath(str(domain_path))
    with tempfile.TemporaryDirectory(prefix="iflax-fd-") as tmp:
        explored, reachable = None, None
        if isinstance(problem, (str, Path)):
            problem = problem_file(str(problem), tmp)
        elif ground and not config.translate:
            # The whole relaxed fixpoint here, not only up to the goal; it continues the last call's where this
            # sub-task contains that one (the next step of an expansion schedule, of Rollback).
            explored, reachable = explore_here(domain_path, problem, deadline)
        else:
            reachable = reachability.goal_reachable(problem, deadline)
        if reachable is reachability.UNREACHABLE:
            return PlanResult(UNSOLVABLE, evaluated=0, wall_time=time.monotonic() - start, proof=REACHABILITY,
                              message="the goal is unreachable in the delete relaxation")
        sas_file = os.path.join(tmp, "output.sas")
        explored_time = time.monotonic() - start if explored is not None else 0.0
        try:
            verdict = translate(domain_path, problem, sas_file, deadline, config.translate, ground, explored)
        except OSError as err:
            return PlanResult(ERROR, wall_time=time.monotonic() - start, message=f"cannot translate: {err}")
        if verdict is None:
            return PlanResult(TIMEOUT, wall_time=time.monotonic() - start,
                              message=f"killed at the {time_limit:g} s deadline (translating)")
        translated = time.monotonic()
        if verdict.get("grounder") == "iflax" and verdict.get("translate_time") is not None:
            verdict["translate_time"] = round(verdict["translate_time"] + explored_time, 4)  # its fixpoint came first
        if verdict["status"] != "translated":
            return PlanResult(verdict["status"], evaluated=0 if verdict["status"] == UNSOLVABLE else None,
                              wall_time=translated - start, translate_time=verdict.get("translate_time"),
                              fd_exit_code=10 if verdict["status"] == UNSOLVABLE else None,
                              message=verdict.get("message", ""), proof=verdict.get("proof"),
                              grounder=verdict.get("grounder"), **verdict.get("size", {}))
        digest = _digest(config, sas_file)
        if digest in _NO_PLAN:  # e.g. a Restart or Rollback step whose new objects no ground action reaches
            return PlanResult(UNSOLVABLE, evaluated=0, wall_time=time.monotonic() - start,
                              fd_exit_code=_NO_PLAN[digest], translate_time=verdict.get("translate_time"),
                              proof=UNCHANGED, message="the same SAS task as an earlier call, searched without a plan",
                              grounder=verdict.get("grounder"), **verdict.get("size", {}))
        result = _search(tmp, sas_file, deadline, start, verdict, time_limit, memory_limit_mb, config)
        result.grounder = verdict.get("grounder")
        if result.status == UNSOLVABLE:
            remember({digest: result.fd_exit_code})
        return result


def _search(tmp, sas_file, deadline, start, verdict, time_limit, memory_limit_mb, config) -> PlanResult:
    plan_file = os.path.join(tmp, "sas_plan")
    cmd = [search_binary(), *config.search_args(), "--internal-plan-file", plan_file]
    cpu_backstop = max(1, math.ceil(time_limit) + 1)  # the wall deadline rules; this only guards a lost parent

    def limits(memory_mb=memory_limit_mb):
        resource.setrlimit(resource.RLIMIT_CPU, (cpu_backstop, cpu_backstop + 1))
        if memory_mb:
            size = memory_mb * 1024 * 1024
            resource.setrlimit(resource.RLIMIT_AS, (size, size))

    proof = None
    if config.refute:
        refuter_plan = os.path.join(tmp, "refuter_plan")
        search, late, floor, niceness = REFUTERS[config.refute]
        refuter = [search_binary(), "--search", search, "--internal-plan-file", refuter_plan]
        memory = min(memory_limit_mb or REFUTER_MEMORY_MB, REFUTER_MEMORY_MB)

        def refuter_setup():
            limits(memory)
            if niceness:
                os.nice(niceness)
                processes.carry_niceness()  # its session's group: what the kernel weighs against the search's
        # the refuter counts only when it proves the task unsolvable (11) or finds a plan (0)
        index, code, out, _ = processes.run_first(
            [cmd, refuter], deadline - time.monotonic(), [sas_file, sas_file], lambda i, c: i == 0 or c in (0, 11),
            cwd=tmp, setups=[limits, refuter_setup],
            delays=[0.0, max(late * (verdict.get("translate_time") or 0.0), floor)])
        if index == 1:
            plan_file, proof = refuter_plan, f"{config.refute} search"
    else:
        with open(sas_file) as sas:
            code, out, _ = processes.run_killable(cmd, deadline - time.monotonic(), cwd=tmp, stdin=sas, setup=limits)
    wall = time.monotonic() - start
    if code is None:
        return stopped_at_deadline(plan_file, wall, time_limit, translate_time=verdict.get("translate_time"),
                                   **verdict.get("size", {}))
    if code == -signal.SIGXCPU or code == 128 + signal.SIGXCPU:
        code = 23  # the CPU backstop: FD's own "search out of time"
    result = result_from_output(code, out, plan_file, wall, verdict.get("translate_time"), verdict.get("size"))
    if proof is not None and result.status == UNSOLVABLE:
        result.proof = proof
    return result

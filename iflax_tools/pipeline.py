"""The planning pipeline: methods as data (lama, ploi, flax, iflax), one run of a method, and its report.

iFlax (Algorithm 1): score-guided expansion for T1; when stuck, Repair, Restart and Rollback run in parallel
*processes* for T2 (`recovery`). Deploy mode: the first valid plan wins and the other processes are terminated at
once and joined. Train mode: every branch runs to its end (within T2) and the valid plan with the fewest
evaluated states wins (ties: `recovery.BRANCHES`' order).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from . import planner, processes, rules as rules_mod
from .expansion import Context, Outcome, iterative_expansion, plan_objects
from .methods import METHODS, Settings
from .pddl_task import Task
from .recovery import Branches, parallel_expansion, recover_3r, relaxed_plan_objects, repair_set, summary
from .rules_inference import infer_rules


@dataclass
class Result:
    """What the stages of one run ended with: the winning stage's plan, objects and evaluated states (empty when
    unsolved), the 3R branches' summaries and the stuck state expansion handed to recovery (None: never stuck)."""

    solved: bool = False
    stage: str = "none"
    plan: list = field(default_factory=list)
    objects: list = field(default_factory=list)
    evaluated: int | None = None
    unsolvable: bool = False
    branches: dict = field(default_factory=dict)
    stuck: dict | None = None
    cost: str | None = None  # the winning call's cost trailer, as FD wrote it

    @classmethod
    def of(cls, found, stage: str, branches=None, stuck=None) -> "Result":
        """Return the result of a stage that ended with ``found`` (an Attempt, an Outcome or a winning branch's
        dict with plan, objects and evaluated); unsolved unless it solved."""
        get = found.get if isinstance(found, dict) else lambda k: getattr(found, k)
        solved = get("status") == "solved"
        if not solved:
            return cls(unsolvable=get("status") == "unsolvable", branches=branches or {}, stuck=stuck)
        return cls(True, stage, get("plan"), get("objects"), get("evaluated"), False, branches or {}, stuck,
                   get("cost"))


def run(task: Task, scores: dict | None, settings: Settings, log=None, rules=None, spent: float = 0.0) -> dict:
    """Return the plan report (a dict; see `report_skeleton`) of planning ``task`` under ``settings``, with
    ``rules`` when given, else with `rules_for`'s, made when recovery first needs them; ``spent``: seconds of the
    budget already gone (scoring, parsing), so that no stage plans past it."""
    log = log or (lambda msg: None)
    method = settings.method if scores is not None else "lama"
    if scores is None and settings.method != "lama":
        log("no scores in the input: planning the full problem with lama")
    notes = []

    def noted(inferred):
        notes.append(f"domain '{task.domain.name}' has no rules file: recovery rules inferred from the domain "
                     f"and this problem (infer-rules writes them)")
        log(notes[-1])
        return inferred

    rules = rules or file_rules(task, settings) or (lambda: noted(_inferred(task)))
    if not callable(rules) and rules.path == INFERRED:
        noted(rules)

    start = time.monotonic()
    end = start + max(settings.budget - spent, 0.0)
    calls = []
    ctx = Context(task, scores or {}, rules, on_call=calls.append, engine=settings.engine, t0=start,
                  call_cap=settings.call_cap, refute=settings.refuter(method))
    if method == "lama":
        result = Result.of(ctx.attempt(task.objects, end, "full"), "full")
    else:
        result = _run_scored(ctx, method, settings, start, end, log, notes)
    if not result.solved and settings.fallback_full and time.monotonic() < end:
        log("every stage failed: planning the full problem with the time left (fallback)")
        a = ctx.attempt(task.objects, end, "fallback")
        if a.solved:
            result = Result.of(a, "fallback", result.branches, result.stuck)
    wall = time.monotonic() - start
    report = _report(task, ctx, method, settings, result, calls, wall, notes)
    if report["status"] == "solved" and settings.ssp:
        ssp_start = time.monotonic()
        necessary = plan_objects(task, report["plan"])
        a = ctx.attempt(necessary, time.monotonic() + settings.budget, "ssp")
        report["ssp_evaluated_necessary"] = a.evaluated if a.solved else None
        report["ssp_time"] = round(time.monotonic() - ssp_start, 3)  # measured, never charged to the run
        report["calls"].append(a.record())
    return report


INFERRED = "inferred"  # a report's "rules" when the run inferred them


def rules_for(task: Task, settings: Settings):
    """Return the rules a run plans with: `file_rules`, else rules inferred from the domain and this task."""
    return file_rules(task, settings) or _inferred(task)


def file_rules(task: Task, settings: Settings):
    """Return the rules of the file ``settings.rules_file`` names, else of the domain's rules file, else None."""
    return rules_mod.load_rules(settings.rules_file) if settings.rules_file else rules_mod.find_rules(task)


def _inferred(task: Task):
    return rules_mod.rules_from(infer_rules(task.domain.path, task.domain.name, [task]), INFERRED)


def relaxes_early(rules, settings: Settings) -> bool:
    """Return whether 3R's relaxed plan is made from t = 0, in a process beside expansion: as the run or the method
    says, unless the relaxation reads it off the delete relaxation, which takes a second at most, so it is made
    only once expansion is stuck and never competes with expansion for a core."""
    if not settings.relax_early() or rules is None or not rules.relaxations:
        return False
    return not rules.delete_relaxed(settings.rule)


def _run_scored(ctx: Context, method: str, settings: Settings, start: float, end: float, log, notes) -> Result:
    recovery = METHODS[method].recovery
    pool = None  # 3R's processes that outlive expansion: the early relaxed plan, the stuck call kept
    if recovery == "3r":
        pool = Branches(ctx, None, settings, end)  # the relaxed plan's deadline: the run's end at the latest
        if settings.relax_early() and relaxes_early(ctx.rules, settings):  # asked first: ctx.rules may infer
            pool.start("relax")
        if settings.keeps_stuck():
            ctx.repair_continues = processes.FORK.Event()  # before any branch forks: Rollback reads it
            if settings.pauses_stuck():
                ctx.stuck_held = processes.FORK.Event()
    try:
        return _expand_then_recover(ctx, recovery, settings, start, end, log, pool)
    finally:
        if pool is not None:  # whatever happened (solved, exhausted, interrupted); a no-op once 3R ended it
            pool.terminate_all()


def _expand_then_recover(ctx: Context, recovery: str, settings: Settings, start: float, end: float, log,
                         pool) -> Result:
    t1, t2 = settings.budgets()
    keep = pool if pool is not None and settings.keeps_stuck() else None
    outcome = expand(ctx, ctx.task.goal_objects(), min(start + t1, end), settings, keep)
    if outcome.solved or outcome.status != "stuck" or recovery == "none":
        return Result.of(outcome, "expansion")
    stuck = {k: getattr(outcome, k) for k in ("current", "previous", "q", "n", "trace")}
    stuck["at"] = round(time.monotonic() - start, 3)  # seconds into the run: when recovery took over
    log(f"expansion stuck at step {outcome.n} (q={outcome.q:.4g}, {len(outcome.current)} objects): recovering")
    ctx.rules  # made here, before recovery forks a branch: a child's would be made again in every child
    if recovery == "flax":
        return _flax_repair(ctx, outcome, settings, end, stuck)
    deadline = min(time.monotonic() + t2, end)
    winner, branches = recover_3r(ctx, outcome, settings, deadline, log, pool)
    if winner is None:
        return Result(branches=branches, stuck=stuck)
    return Result.of(winner, winner["branch"], branches, stuck)


def expand(ctx: Context, base, deadline: float, settings: Settings, keep=None) -> Outcome:
    """Return the outcome of score-guided expansion from ``base`` until ``deadline``: one step after another, or
    with ``settings.expansion_jobs`` > 1 that many steps at once, or with ``keep`` each step in a process that
    can outlive the deadline (`parallel_expansion`)."""
    if settings.expansion_jobs > 1 or keep is not None:
        return parallel_expansion(ctx, base, deadline, settings, keep)
    return iterative_expansion(ctx, base, deadline, settings.q_max, settings.gamma)


def _flax_repair(ctx: Context, stuck: Outcome, settings: Settings, end: float, stuck_info: dict) -> Result:
    """Flax's recovery, in this process: one relaxed plan, Comp(O_n ∪ Õ), then expansion from that set."""
    if ctx.rules is None:
        return Result(stuck=stuck_info)
    sketch = relaxed_plan_objects(ctx, settings.rule, end)
    if sketch is None:
        return Result(branches={"repair": {"status": "no relaxed plan"}}, stuck=stuck_info)
    base = repair_set(ctx, stuck, sketch, settings)
    o = iterative_expansion(ctx, base, end, settings.q_max, settings.gamma, branch="repair")
    return Result.of(o, "repair", {"repair": summary(o.to_json())}, stuck_info)


# ---------------------------------------------------------------- the report


def _report(task: Task, ctx: Context, method: str, settings: Settings, result: Result, calls: list, wall: float,
            notes: list) -> dict:
    t1, t2 = settings.budgets() if method != "lama" else (0.0, settings.budget)
    n_all = len(task.objects)
    rules = None if callable(ctx.given_rules) else ctx.given_rules
    solved = result.solved
    status = "solved" if solved else ("unsolvable" if result.unsolvable else "unsolved")
    objects = result.objects
    report = {
        "format": "iflax-plan-report", "version": 1,
        "status": status, "stage": result.stage, "method": method,
        "plan": result.plan, "plan_length": len(result.plan), "cost": result.cost,
        "valid": True if solved else None,
        "problem": task.path, "domain": task.domain.path,
        "objects": objects, "n_objects": len(objects), "n_all_objects": n_all,
        "selection_ratio": round(len(objects) / n_all, 6) if solved and n_all else None,
        "evaluated": result.evaluated,
        "ssp_evaluated_original": result.evaluated,
        "calls": [c.record() for c in calls],
        "branches": result.branches,
        "stuck": result.stuck,
        "planning_time": round(wall, 3),
        "engine": settings.engine or planner.DEFAULT_ENGINE,
        "mode": settings.mode, "budget": settings.budget, "t1": round(t1, 3), "t2": round(t2, 3),
        "q_max": settings.q_max, "gamma": settings.gamma,
        "rule": rules.relaxation(settings.rule)[0] if rules and rules.relaxations else None,
        "rules": rules.path if rules else None,  # None also where they were to be inferred and no stage needed them
        "fallback_full": settings.fallback_full, "call_cap": settings.call_cap,
        "expansion_jobs": settings.expansion_jobs, "refute": ctx.refute, "sketch_margin": settings.margin(),
        "restart_rules": list(settings.restart_rules),
        "early_relax": METHODS[method].recovery == "3r" and relaxes_early(rules, settings),
        "keep_stuck": METHODS[method].recovery == "3r" and settings.keeps_stuck(),
        "pause_stuck": METHODS[method].recovery == "3r" and settings.pauses_stuck(),
        "notes": notes,
    }
    return report

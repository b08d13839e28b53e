"""3R's processes: the relaxed plan, Repair, Restart and Rollback, and expansion's steps, each in a forked process
of its own, and the parallel recovery that runs the branches (`recover_3r`).

Each branch process turns SIGTERM into SystemExit, so `processes.run_killable` takes its Fast Downward process group
down with it. The relaxed plan that Repair and Restart share is computed once, in its own process started together
with Rollback; its time is charged to Repair's and Restart's T2 (they start when it ends, with the same deadline).
The expansion call stuck at T1 may be kept (`KEPT`): when Repair's set is the stuck set, it is Repair's search,
and Restart and Rollback run at a lower CPU priority beside it.
"""

from __future__ import annotations

import gc
import shutil
import signal
import tempfile
import time
from dataclasses import asdict

from . import planner, processes, reachability, rules as rules_mod
from .expansion import EXPAND, HANDED, Attempt, Context, Outcome, incremental_expansion, iterative_expansion, \
    plan_objects, threshold_schedule
from .methods import Settings
from .pddl_task import Task, natural_key

BRANCHES = ("repair", "restart", "rollback")  # also the tie-break order in train mode


KEPT = "stuck"  # the name of the stuck expansion call's process once 3R holds it


def parallel_expansion(ctx: Context, base, deadline: float, settings: Settings, keep=None) -> Outcome:
    """Return the outcome of expansion with up to ``settings.expansion_jobs`` threshold steps planned at once, each
    in its own process, the next step starting as soon as one ends. A step whose goal is unreachable in the delete
    relaxation is decided here, in milliseconds. Deploy mode: the first valid plan wins, whatever its step. Train
    mode: the steps already running finish, and the valid plan with the fewest evaluated states wins. Stuck at the
    deadline: at the lowest step that did not end in a "go on" verdict, as one step after another would be. With
    ``keep`` (3R's `Branches`), each call may run until keep's deadline, and the stuck step's call, still running
    at ``deadline``, is not stopped: it moves to ``keep`` as `KEPT` (``keep.kept`` says which step it plans)."""
    steps = threshold_schedule(ctx.scores, base, ctx.task.objects, settings.q_max, settings.gamma)
    pool = Branches(ctx, None, settings, keep.deadline if keep is not None else deadline)
    done, solved, nxt, began = {}, [], 0, {}
    try:
        while True:
            while len(pool.live) < settings.expansion_jobs and nxt < len(steps) and not solved \
                    and time.monotonic() < deadline:
                q, objs = steps[nxt]
                capped = nxt < len(steps) - 1  # the last (largest) set: no cap
                # the relaxed fixpoint here: the step's child inherits it, and the next step continues it
                if planner.prepare(ctx.task.domain.path, ctx.restrict(objs), deadline, ctx.engine) \
                        is reachability.UNREACHABLE:
                    done[nxt] = {**asdict(ctx.attempt(objs, deadline, "expansion", q, capped=capped)), "n": nxt}
                else:
                    pool.start(f"step:{nxt}", (nxt, q, sorted(objs), capped))
                    began[nxt] = time.monotonic()
                nxt += 1
            if not pool.live:
                break
            grace = deadline if keep is not None else deadline + processes.JOIN_TIMEOUT_S
            for _, payload in pool.results(grace):
                if payload is None:
                    continue
                planner.remember(payload.pop("no_plan", {}))
                if "n" in payload:
                    done[payload["n"]] = payload
                    if payload["status"] == "solved":
                        solved.append(payload)
            if solved and settings.mode == "deploy" or time.monotonic() >= grace:
                break
        n = next((k for k in range(len(steps)) if k not in done or done[k]["status"] not in EXPAND), None)
        if keep is not None and not solved and n is not None and f"step:{n}" in pool.live:
            keep.live[KEPT] = pool.live.pop(f"step:{n}")
            keep.kept = {"n": n, "q": steps[n][0], "objects": frozenset(steps[n][1]), "began": began[n]}
    finally:
        pool.terminate_all()
    trace = [{"n": n, "q": round(done[n]["q"], 6), "n_objects": done[n]["n_objects"], "status": done[n]["status"],
              "time": done[n]["time"]} for n in sorted(done)]
    if keep is not None and keep.kept is not None:
        trace.append({"n": n, "q": round(steps[n][0], 6), "n_objects": len(steps[n][1]), "status": planner.TIMEOUT,
                      "time": round(time.monotonic() - began[n], 3)})
    if solved:
        win = solved[0] if settings.mode == "deploy" else \
            min(solved, key=lambda a: (a["evaluated"] is None, a["evaluated"] or 0, a["n"]))
        return Outcome("solved", "expansion", win["plan"], win["objects"], win["evaluated"], q=win["q"], n=win["n"],
                       trace=trace, cost=win["cost"])
    if n is None:
        return Outcome("unsolvable" if trace and trace[-1]["status"] == "unsolvable" else "exhausted", "expansion",
                       q=steps[-1][0], n=len(steps) - 1, trace=trace)
    previous = steps[n - 1][1] if n > 0 else frozenset(base)
    return Outcome("stuck", "expansion", current=sorted(steps[n][1], key=natural_key),
                   previous=sorted(previous, key=natural_key), q=steps[n][0], n=n, previous_planned=n - 1 in done,
                   trace=trace)


def relaxed_plan_objects(ctx: Context, rule: str | None, deadline: float, branch: str = "relax") -> list | None:
    """Return the objects of a plan for the relaxed full problem (sorted), or None when none was found: planned by
    lama-first, or, for a relaxation whose ``plan`` is "delete-relaxed", read off the relaxed task's delete
    relaxation (`reachability.relaxed_plan`; the planner only where that gives no verdict)."""
    relaxed = rules_mod.relax(ctx.task, ctx.rules, rule)
    t0 = time.monotonic()
    if ctx.rules.delete_relaxed(rule):
        verdict, actions = reachability.relaxed_plan(relaxed, deadline)
        if verdict is not None:
            status = "solved" if verdict is reachability.REACHABLE else "unsolvable"
            if ctx.on_call:
                ctx.on_call(Attempt(branch, len(relaxed.objects), status, round(time.monotonic() - t0, 3),
                                    message=f"{rules_mod.DELETE_RELAXED}: {len(actions)} actions",
                                    start=round(t0 - ctx.t0, 3)))
            steps = [f"({' '.join((name,) + args)})" for name, args in actions]
            return sorted(plan_objects(ctx.task, steps), key=natural_key) if status == "solved" else None
    result = planner.plan(ctx.task.domain.path, relaxed, deadline - t0, engine=ctx.engine)
    if ctx.on_call:
        ctx.on_call(Attempt(branch, len(relaxed.objects), result.status, round(time.monotonic() - t0, 3),
                            result.evaluated, message=result.message, proof=result.proof,
                            start=round(t0 - ctx.t0, 3), split=result.split()))
    if not result.solved:
        return None
    return sorted(plan_objects(ctx.task, result.plan), key=natural_key)


def sketch_set(task: Task, rules, sketch, margin: int = 0) -> set:
    """Return Comp(goal ∪ sketch), widened by ``margin`` neighbour steps and closed again when margin > 0:
    Restart's base (no margin) and Repair's patch."""
    core = rules_mod.comp(task, task.goal_objects() | set(sketch), rules)
    return rules_mod.comp(task, rules_mod.widen(task, core, rules, margin), rules) if margin else core


def repair_set(ctx: Context, stuck: Outcome, sketch, settings: Settings) -> set:
    """Return Repair's set: Comp(O_n ∪ the patch), the patch being the relaxed plan's objects (`sketch_set`)."""
    patch = sketch_set(ctx.task, ctx.rules, sketch, settings.margin())
    return rules_mod.comp(ctx.task, set(stuck.current) | patch, ctx.rules)


# ---------------------------------------------------------------- the 3R branches, each in its own process


def _repair(ctx: Context, stuck: Outcome, sketch: list, settings: Settings, deadline: float) -> Outcome:
    objs = repair_set(ctx, stuck, sketch, settings)
    a = ctx.attempt(objs, deadline, "repair")
    status = "solved" if a.solved else ("stuck" if a.status in ("timeout", "memout") else a.status)
    return Outcome(status, "repair", a.plan, a.objects, a.evaluated, cost=a.cost)


def _restart(ctx: Context, stuck: Outcome, sketch: list, settings: Settings, deadline: float) -> Outcome:
    base, patch = sketch_set(ctx.task, ctx.rules, sketch), set(sketch)
    # A base proved to hold no plan may lack what the relaxation removed (a heavy obstacle to push where the light
    # ones were taken away): another relaxation's path may use it. Each base is planned once.
    rules = list(settings.restart_rules)
    while rules:
        a = ctx.attempt(base, deadline, "restart")
        if a.solved:
            return Outcome("solved", "restart", a.plan, a.objects, a.evaluated, cost=a.cost)
        if a.status != "unsolvable":
            break
        while rules:
            more = relaxed_plan_objects(ctx, rules.pop(0), deadline, branch="restart")
            if more is not None and not set(more) <= patch:
                patch |= set(more)
                base = sketch_set(ctx.task, ctx.rules, patch)
                break
    skip = None if stuck is None else frozenset(repair_set(ctx, stuck, sketch, settings)).__eq__  # Repair's
    return iterative_expansion(ctx, base, deadline, settings.q_max, settings.gamma, branch="restart", skip=skip)


def _step(ctx: Context, stuck, step: tuple, settings: Settings, deadline: float) -> dict:
    n, q, objects, capped = step
    attempt = ctx.attempt(objects, deadline, "expansion", q, capped=capped)
    return {**asdict(attempt), "n": n, "no_plan": planner.searched_without_plan()}


def _rollback(ctx: Context, stuck: Outcome, sketch, settings: Settings, deadline: float) -> Outcome:
    kept, held, stuck_set = ctx.repair_continues, ctx.stuck_held, set(stuck.current)
    skip = None if kept is None else (lambda objs: objs == stuck_set and kept.is_set())  # Repair goes on with it
    if sketch is not None:  # {"after": the stuck set}: the stuck call, Rollback's, ended there with no plan
        return incremental_expansion(ctx, sketch["after"], deadline, try_start=False)
    # uncapped, this set's call would be the stuck call again from zero: the kept one has T1 of it done
    handover = None if held is None or ctx.call_cap else (lambda objs: objs == stuck_set and held.is_set())
    return incremental_expansion(ctx, stuck.previous, deadline, try_start=not stuck.previous_planned, skip=skip,
                                 handover=handover)


def _relax_step(ctx: Context, stuck: Outcome, sketch, settings: Settings, deadline: float) -> dict:
    return {"sketch": relaxed_plan_objects(ctx, settings.rule, deadline)}


BRANCH_FUNCTIONS = {"repair": _repair, "restart": _restart, "rollback": _rollback, "relax": _relax_step, "step": _step}


def _branch_main(name: str, ctx: Context, stuck: Outcome, sketch, settings: Settings, deadline: float, conn,
                 tmp: str):
    """Run one branch in a child process; send each planner call, then the result, over ``conn``. Its planner
    calls make their temporary directories inside ``tmp``, which the parent removes once the branch is gone."""
    tempfile.tempdir = tmp
    gc.freeze()  # the inherited heap (the task, the translator) is the parent's: the collector leaves it alone
    # A SIGKILLed plan3r takes its branches (and so their planners) along; the parent decides: Ctrl-C reaches
    # it and it terminates us.
    processes.child_begins(on_sigterm=processes.exit_on_sigterm, ignore_sigint=True)
    ctx.on_call = lambda a: conn.send(("call", a.record()))
    try:
        out = BRANCH_FUNCTIONS[name.split(":")[0]](ctx, stuck, sketch, settings, deadline)
        conn.send(("done", out if isinstance(out, dict) else out.to_json()))
    except SystemExit:
        pass
    except Exception as err:  # report, do not crash the parent
        conn.send(("done", {"status": "error", "branch": name, "message": f"{type(err).__name__}: {err}"}))
    finally:
        conn.close()


class Branches:
    """The live branch processes, each with the read end of its pipe: one pool a run (`pipeline`), and one of
    expansion's steps (`parallel_expansion`)."""

    def __init__(self, ctx, stuck, settings, deadline):
        self.ctx, self.stuck, self.settings, self.deadline = ctx, stuck, settings, deadline
        self.live = {}  # name -> (process, connection, temporary directory)
        self.kept = None  # the stuck expansion call held as `KEPT` (`parallel_expansion`): n, q, objects, began
        self.paused = {}  # name -> when it was paused (time.monotonic), for the live branches stopped by SIGSTOP

    def start(self, name: str, sketch=None) -> None:
        reader, writer = processes.FORK.Pipe(duplex=False)
        # A branch terminated mid-call can leave its planner's temporary directory (SIGTERM may land between
        # mkdtemp and the cleanup's registration): each branch works in a directory of its own that we remove.
        tmp = tempfile.mkdtemp(prefix=f"iflax-{name}-")
        p = processes.start_child(_branch_main, (name, self.ctx, self.stuck, sketch, self.settings, self.deadline,
                                                 writer, tmp), f"iflax-{name}", daemon=True)
        writer.close()
        self.live[name] = (p, reader, tmp)

    def results(self, until: float):
        """Yield (name, result) for each branch whose result is in by ``until``, or (name, None) for one that
        ended without one, each finished; progress messages ("call") go to ``ctx.on_call``. A branch stopped
        while an earlier result was handled (`stop_kept`) is passed over: its pipe is closed."""
        conns = {conn: name for name, (_, conn, _) in self.live.items()}
        for conn in processes.wait(list(conns), timeout=max(until - time.monotonic(), 0.01)):
            name = conns[conn]
            if self.live.get(name, (None, None))[1] is not conn:
                continue
            try:
                kind, payload = conn.recv()
            except (EOFError, OSError):
                self.finish(name)
                yield name, None
                continue
            if kind == "call":
                self.ctx.on_call and self.ctx.on_call(_AttemptRecord(payload))
                continue
            self.finish(name)
            yield name, payload

    def lower_priority(self, names) -> None:
        """Lower the CPU priority of the named live branches and of their planners (`processes.lower_priority`)."""
        for name in names:
            if name in self.live:
                processes.lower_priority(self.live[name][0].pid)

    def pause(self, name: str) -> None:
        """Stop a live branch and its planner with SIGSTOP (no CPU, its search kept), until `resume`."""
        if name in self.live and name not in self.paused:
            processes.signal_tree(self.live[name][0].pid, signal.SIGSTOP)
            self.paused[name] = time.monotonic()

    def resume(self, name: str) -> float:
        """Let a paused branch go on (SIGCONT); return the seconds it was paused (0 for one that was not)."""
        began = self.paused.pop(name, None)
        if began is None:
            return 0.0
        if name in self.live:
            processes.signal_tree(self.live[name][0].pid, signal.SIGCONT)
        return time.monotonic() - began

    def finish(self, name: str) -> None:
        p, conn, tmp = self.live.pop(name)
        conn.close()
        p.join(processes.JOIN_TIMEOUT_S)
        shutil.rmtree(tmp, ignore_errors=True)

    def stop_kept(self, why: str = "Repair's set is not the stuck set") -> None:
        """Stop the kept stuck call, if it still runs, and report it as the call it was: timed out."""
        if KEPT not in self.live:
            return
        self._stop([KEPT])
        k, now = self.kept, time.monotonic()
        if self.ctx.on_call:
            self.ctx.on_call(Attempt("expansion", len(k["objects"]), planner.TIMEOUT, round(now - k["began"], 3),
                                     q=k["q"], message=f"stopped: {why}",
                                     start=round(k["began"] - self.ctx.t0, 3)))

    def terminate_all(self) -> None:
        """Send SIGTERM to every live branch, then join each (SIGKILL only if one does not exit in time)."""
        self._stop(list(self.live))

    def _stop(self, names: list) -> None:
        for name in names:  # a stopped process lets SIGTERM wait, and its planner would be left stopped
            self.resume(name)
        entries = [self.live.pop(name) for name in names]
        processes.stop([p for p, _, _ in entries])
        for _, conn, tmp in entries:
            conn.close()
            shutil.rmtree(tmp, ignore_errors=True)


def recover_3r(ctx: Context, stuck: Outcome, settings: Settings, deadline: float, log, pool=None) -> tuple:
    """Return (winning branch result or None, per-branch summaries) of parallel Repair/Restart/Rollback. ``pool``
    holds the processes started before: the relaxed plan's when it was started beside expansion (--early-relax),
    and the stuck expansion call when it was kept (`KEPT`). The kept call is Repair's search when Repair's set is
    the stuck set (the relaxed plan adds nothing to it): a search that has already run T1 goes on instead of
    starting again, Restart and Rollback leave that set to it. Otherwise it stops once the relaxed plan is read,
    or, with ``settings.pauses_stuck()``, it is paused there and goes on as Rollback's search if Rollback's
    one-by-one sets reach the stuck set (`HANDED`)."""
    branches = pool or Branches(ctx, stuck, settings, deadline)
    branches.stuck, branches.deadline = stuck, deadline
    results, summaries = {}, {}
    winner, kept_is_repair, kept_is_rollback, kept_result = None, False, False, None
    held = ctx.stuck_held if KEPT in branches.live else None  # set while the kept call may be Rollback's

    def set_aside(why: str) -> None:  # the kept call is not Repair's: paused for Rollback, or stopped
        if kept_is_rollback or KEPT not in branches.live:
            return
        if held is not None:
            branches.pause(KEPT)
            log(f"{why}: the stuck call is paused until Rollback reaches its set")
        else:
            branches.stop_kept(why)

    try:
        if held is not None:
            held.set()
        if ctx.rules is None:
            set_aside("no rules")
        branches.start("rollback")
        if ctx.rules is not None and "relax" not in branches.live:
            branches.start("relax")
        # The planner's own deadline ends each branch; the grace only guards hangs.
        grace = deadline + processes.JOIN_TIMEOUT_S
        while branches.live and time.monotonic() < grace:
            for name, payload in branches.results(grace):
                if payload is None:
                    summaries.setdefault(name, {"status": "ended without a result"})
                    continue
                if name == KEPT:
                    held is not None and held.clear()
                    planner.remember(payload.pop("no_plan", {}))
                    payload = {**payload, "continued": True}
                    if kept_is_repair or kept_is_rollback:
                        name = "repair" if kept_is_repair else "rollback"
                        payload = _as_branch(payload, name)
                        if name == "rollback" and payload["status"] in EXPAND and time.monotonic() < deadline:
                            # as its own call on that set would have: one object at a time past it
                            branches.start("rollback", {"after": sorted(branches.kept["objects"])})
                            summaries.pop("rollback", None)  # the new search's, once it ends or is terminated
                            log(f"the stuck set: {payload['status']}; Rollback goes on past it")
                            continue
                    else:  # ended before the relaxed plan decided what it is
                        kept_result = payload
                        if payload["status"] != "solved":
                            continue
                        name = "expansion"  # expansion's own call, done within T2
                elif name == "rollback" and payload.get("status") == HANDED:
                    if KEPT in branches.live:
                        kept_is_rollback = True
                        paused = branches.resume(KEPT)
                        summaries["rollback"] = {"status": HANDED, "n": payload["n"],
                                                 "n_objects": len(payload["current"]), "paused": round(paused, 3)}
                        log("Rollback reached the stuck set: the stuck call goes on as Rollback's search"
                            + (f" (paused for {paused:.2f} s)" if paused else ""))
                        continue
                    if kept_result is not None:  # it ended meanwhile: its verdict is Rollback's on that set
                        payload = _as_branch(kept_result, "rollback")
                if name == "relax":
                    sketch = payload["sketch"]
                    summaries["relax"] = {"status": "solved" if sketch is not None else "no relaxed plan",
                                          "objects": sketch}
                    if sketch is None:
                        set_aside("no relaxed plan")
                        summaries["repair"] = summaries["restart"] = {"status": "no relaxed plan"}
                        log("no relaxed plan: Repair and Restart give up")
                    elif time.monotonic() < deadline:
                        kept = branches.kept
                        if kept is not None and repair_set(ctx, stuck, sketch, settings) == kept["objects"]:
                            kept_is_repair = True
                            ctx.repair_continues.set()
                            log("Repair's set is the stuck set: the stuck call goes on as Repair's search")
                            branches.resume(KEPT)  # (a no-op unless it was paused)
                            if kept_result is not None:  # it ended unsolved before: Repair's verdict is known
                                results["repair"] = _as_branch(kept_result, "repair")
                                summaries["repair"] = summary(results["repair"])
                        else:
                            set_aside("Repair's set is not the stuck set")
                            branches.start("repair", sketch)
                        branches.start("restart", sketch)
                        if kept_is_repair:
                            # the kept search has T1 of progress that a new search lacks: it gets a core of its
                            # own, Restart and Rollback the time it leaves (on Miconic it is the winner)
                            branches.lower_priority(("restart", "rollback"))
                            log("Restart and Rollback yield the cores to it")
                    else:
                        branches.stop_kept()
                    continue
                results[name] = payload
                summaries[name] = summary(payload)
                if payload.get("status") == "solved" and settings.mode == "deploy":
                    winner = payload
                    break
            if winner is not None:
                break
        for name in branches.live:
            summaries.setdefault(name, {"status": "terminated"})
        if KEPT in summaries:
            into = "repair" if kept_is_repair else "rollback" if kept_is_rollback else "expansion"
            summaries[into] = {**summaries.get(into, {}), **summaries.pop(KEPT), "continued": True}
    finally:
        branches.stop_kept("recovery ended" if kept_is_repair or kept_is_rollback else
                           "recovery ended, Rollback short of its set" if held is not None else
                           "recovery ended before the relaxed plan")
        branches.terminate_all()
    if winner is None:
        solved = [results[b] for b in (*BRANCHES, "expansion") if results.get(b, {}).get("status") == "solved"]
        if solved:
            winner = min(solved, key=lambda r: (r.get("evaluated") is None, r.get("evaluated") or 0))
    if winner is not None:
        summaries[winner["branch"]]["winner"] = True
    return winner, summaries


class _AttemptRecord:
    """A planner call that a branch process reported, shaped for `Context.on_call` consumers."""

    def __init__(self, record: dict):
        self._record = record

    def record(self) -> dict:
        return dict(self._record)


def _as_branch(step: dict, branch: str) -> dict:
    """Return a kept expansion call's result as a branch's: Repair's or Rollback's (a timeout is the branch
    stuck, as `_repair` and `incremental_expansion` say)."""
    status = "stuck" if step["status"] in ("timeout", "memout") else step["status"]
    return {**step, "branch": branch, "status": status}


def summary(payload: dict) -> dict:
    """Return what a report says of a branch's result: its status, evaluated states, step, message, set size."""
    keys = ("status", "evaluated", "n", "q", "message", "continued", "paused")
    out = {k: payload[k] for k in keys if payload.get(k) is not None}
    if payload.get("objects"):
        out["n_objects"] = len(payload["objects"])
    return out

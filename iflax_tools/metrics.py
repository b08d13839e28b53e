"""The paper's metrics over plan reports: failure rate, weighted planning time, OSR, SSP, stage counts.

A report is the JSON object that `plan3r --report` writes. Unsolved tasks count the full budget in
the weighted planning time (WPT); SSP is the paper's success weighted by search space,
mean over tasks of 1[solved] * min(n_nec / n_ori, 1).
"""

from __future__ import annotations

import math

STAGES = ("expansion", "repair", "restart", "rollback", "fallback", "full", "none")
RECOVERY_STAGES = ("repair", "restart", "rollback")  # a task solved by one of these was rescued from stuck


def recovery_facts(report: dict) -> dict:
    """Return what recovery did in a plan report (or a result row, which carries these fields already):
    stuck (bool), stuck_at and relax_ready (seconds into the run: when expansion gave up, when the relaxed
    plan came back; None where there was none) and branches (branch -> how it ended)."""
    if "calls" not in report:
        return {k: report.get(k) for k in ("stuck", "stuck_at", "relax_ready", "branches")}
    stuck = report.get("stuck") or {}
    relax = [c for c in report["calls"] if c.get("branch") == "relax" and c.get("start") is not None]
    return {
        "stuck": bool(stuck),
        "stuck_at": stuck.get("at"),
        "relax_ready": round(relax[0]["start"] + relax[0]["time"], 3) if relax else None,
        "branches": {name: b.get("status") for name, b in (report.get("branches") or {}).items()} or None,
    }


def recovery_summary(reports: list, budget: float | None = None) -> dict:
    """Return the stuck tasks, how many a recovery branch rescued (solved in time), the rescue rate, the
    branches' wins, and the mean wait for the relaxed plan after expansion gave up (0 when it was ready)."""
    facts = [(r, recovery_facts(r)) for r in reports]
    if all(f["stuck"] is None for _, f in facts):  # rows collected before reports said
        return dict.fromkeys(("stuck", "rescued", "rescue_rate", "wins", "relax_wait"))
    stuck = [(r, f) for r, f in facts if f["stuck"]]
    rescued = [r for r, _ in stuck if solved(r, budget if budget is not None else r.get("budget"))
               and r.get("stage") in RECOVERY_STAGES]
    waits = [max(f["relax_ready"] - f["stuck_at"], 0.0) for _, f in stuck
             if f["relax_ready"] is not None and f["stuck_at"] is not None]
    return {
        "stuck": len(stuck),
        "rescued": len(rescued),
        "rescue_rate": len(rescued) / len(stuck) if stuck else None,
        "wins": {b: sum(r.get("stage") == b for r in rescued) for b in RECOVERY_STAGES},
        "relax_wait": sum(waits) / len(waits) if waits else None,
    }


def solved(report: dict, budget: float | None = None) -> bool:
    """Return True when the report holds a validated plan, found within ``budget`` wall seconds if given.

    The wall time includes the task's share of scoring, so a plan the planner found in time can still
    come too late: that counts as a failure."""
    if report.get("status") != "solved":
        return False
    return budget is None or float(report.get("wall_time", 0.0)) <= budget


def planning_time(report: dict, budget: float) -> float:
    """Return the task's weighted planning time: its wall time (with scoring) if solved in time, else the budget."""
    return float(report["wall_time"]) if solved(report, budget) else budget


def ssp_term(report: dict) -> float:
    """Return 1[solved] * min(n_nec / n_ori, 1), or 0 when either count is missing."""
    n_ori, n_nec = report.get("evaluated"), report.get("ssp_evaluated_necessary")
    if not solved(report) or not n_ori or n_nec is None:
        return 0.0
    return min(n_nec / n_ori, 1.0)


def summarize(reports: list, budget: float | None = None) -> dict:
    """Return FR, WPT (s and % of budget), mean end-to-end time (reports that have one), mean OSR over solved
    tasks, SSP and stage counts of reports."""
    n = len(reports)
    if n == 0:
        return {"tasks": 0}
    budgets = [float(budget if budget is not None else r.get("budget", math.nan)) for r in reports]
    times = [planning_time(r, b) for r, b in zip(reports, budgets)]
    ok = [r for r, b in zip(reports, budgets) if solved(r, b)]
    osr = [r["selection_ratio"] for r in ok if r.get("selection_ratio") is not None]
    e2e = [float(r["end_to_end_time"]) for r in reports if r.get("end_to_end_time") is not None]
    stages = {s: 0 for s in STAGES}
    for r, b in zip(reports, budgets):
        stage = r.get("stage") if solved(r, b) else "none"
        stages[stage if stage in stages else "none"] += 1
    return {
        "tasks": n,
        "solved": len(ok),
        "failure_rate": 1 - len(ok) / n,
        "wpt": sum(times) / n,
        "wpt_pct": 100 * sum(t / b for t, b in zip(times, budgets)) / n,
        "budget": budgets[0] if len(set(budgets)) == 1 else None,
        "end_to_end": sum(e2e) / len(e2e) if e2e else None,
        "osr": sum(osr) / len(osr) if osr else None,
        "ssp": sum(ssp_term(r) if solved(r, b) else 0.0 for r, b in zip(reports, budgets)) / n,
        "stages": stages,
        **recovery_summary(reports, budget),
    }

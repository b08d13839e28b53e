"""The paper's metrics over plan reports: failure rate, weighted planning time, OSR, SSP, stage counts.

A report is the JSON object that `plan3r --report` writes. Unsolved tasks count the full budget in
the weighted planning time (WPT); SSP is the paper's success weighted by search space,
mean over tasks of 1[solved] * min(n_nec / n_ori, 1).
"""

from __future__ import annotations

import math

STAGES = ("expansion", "repair", "restart", "rollback", "fallback", "full", "none")


def solved(report: dict) -> bool:
    """Return True when the report holds a validated plan."""
    return report.get("status") == "solved"


def planning_time(report: dict, budget: float) -> float:
    """Return the task's weighted planning time: its wall time (with scoring) if solved, else the budget."""
    if not solved(report):
        return budget
    return min(float(report.get("wall_time", budget)), budget)


def ssp_term(report: dict) -> float:
    """Return 1[solved] * min(n_nec / n_ori, 1), or 0 when either count is missing."""
    n_ori, n_nec = report.get("evaluated"), report.get("ssp_evaluated_necessary")
    if not solved(report) or not n_ori or n_nec is None:
        return 0.0
    return min(n_nec / n_ori, 1.0)


def summarize(reports: list, budget: float | None = None) -> dict:
    """Return FR, WPT (s and % of budget), mean OSR over solved tasks, SSP and stage counts of reports."""
    n = len(reports)
    if n == 0:
        return {"tasks": 0}
    budgets = [float(budget if budget is not None else r.get("budget", math.nan)) for r in reports]
    times = [planning_time(r, b) for r, b in zip(reports, budgets)]
    ok = [r for r in reports if solved(r)]
    osr = [r["selection_ratio"] for r in ok if r.get("selection_ratio") is not None]
    stages = {s: 0 for s in STAGES}
    for r in reports:
        stage = r.get("stage") if solved(r) else "none"
        stages[stage if stage in stages else "none"] += 1
    return {
        "tasks": n,
        "solved": len(ok),
        "failure_rate": 1 - len(ok) / n,
        "wpt": sum(times) / n,
        "wpt_pct": 100 * sum(t / b for t, b in zip(times, budgets)) / n,
        "budget": budgets[0] if len(set(budgets)) == 1 else None,
        "osr": sum(osr) / len(osr) if osr else None,
        "ssp": sum(ssp_term(r) for r in reports) / n,
        "stages": stages,
    }

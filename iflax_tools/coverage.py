"""How well scores cover a known plan's objects: what the threshold schedule admits before every needed object is in.

The needed set N of a problem is the plan's objects (a label record's mask) and the goal objects (expansion's
base set, in every sub-task anyway); |N| is the oracle, the smallest set that planning on could start from.
No planner runs here: the numbers say what expansion would be handed, step by step, not what it would solve.
"""

from __future__ import annotations

import statistics

from .expansion import GAMMA, Q_MAX, rollback_order, threshold_schedule

GRID_STEPS = 25  # thresholds q_max * gamma^k, k < GRID_STEPS, for precision and recall (0.81 * 0.9^24 = 0.064)


def problem_coverage(scored: dict, mask: list, q_max: float = Q_MAX, gamma: float = GAMMA) -> dict:
    """Return one problem's coverage: oracle size, objects admitted when the schedule first covers the needed set,
    that step's index and threshold, the needed objects' worst rank, and precision/recall on the threshold grid."""
    objects, scores = scored["objects"], scored["scores"]
    by_name = dict(zip(objects, scores))
    base = set(scored.get("goal_objects") or [])
    needed = base | {o for o, m in zip(objects, mask) if m}
    steps = threshold_schedule(by_name, base, objects, q_max, gamma)
    step = next(i for i, (_, objs) in enumerate(steps) if needed <= objs)
    order = [*sorted(base), *rollback_order(by_name, base, objects)]
    rank = {o: i + 1 for i, o in enumerate(order)}
    grid = []
    for k in range(GRID_STEPS):
        q = q_max * gamma**k
        admitted = base | {o for o in objects if by_name[o] >= q}
        hit = len(admitted & needed)
        grid.append({"q": round(q, 6), "admitted": len(admitted),
                     "precision": round(hit / len(admitted), 4), "recall": round(hit / len(needed), 4)})
    return {
        "problem": scored["problem"],
        "objects": len(objects),
        "oracle": len(needed),
        "admitted": len(steps[step][1]),
        "step": step,
        "q": round(steps[step][0], 6),
        "full": len(steps[step][1]) == len(objects) and len(needed) < len(objects),
        "last_rank": max(rank[o] for o in needed),
        "grid": grid,
    }


def summarize(rows: list) -> dict:
    """Return the summary of problem rows: median/mean of admitted/oracle and last-rank/oracle, the share covered
    within 1.5x and 2x the oracle, the share covered only by the full set, and mean precision/recall per grid step."""
    ratio = [r["admitted"] / r["oracle"] for r in rows]
    rank_ratio = [r["last_rank"] / r["oracle"] for r in rows]
    n = len(rows)
    grid = []
    for k in range(len(rows[0]["grid"])):
        cells = [r["grid"][k] for r in rows]
        grid.append({"q": cells[0]["q"],
                     "admitted": statistics.fmean(c["admitted"] for c in cells),
                     "precision": statistics.fmean(c["precision"] for c in cells),
                     "recall": statistics.fmean(c["recall"] for c in cells),
                     "covered": sum(c["recall"] == 1.0 for c in cells) / n})
    return {
        "problems": n,
        "oracle_median": statistics.median(r["oracle"] for r in rows),
        "admitted_median": statistics.median(r["admitted"] for r in rows),
        "ratio_median": statistics.median(ratio),
        "ratio_mean": statistics.fmean(ratio),
        "rank_ratio_median": statistics.median(rank_ratio),
        "within_1_5": sum(x <= 1.5 for x in ratio) / n,
        "within_2": sum(x <= 2.0 for x in ratio) / n,
        "full_share": sum(r["full"] for r in rows) / n,
        "grid": grid,
    }

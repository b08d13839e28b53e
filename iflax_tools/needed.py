"""The objects a plan needs: drop each object whose removal still leaves a sub-task with a valid plan.

A plan found on the full problem (lama-first in particular) may push boxes it did not have to or walk through
cells another route avoids; a label that marks those objects teaches the scorer to admit them. Here the plan's
objects are shrunk greedily, one object at a time (in name order, so the result is deterministic): without it,
the sub-task is planned again and, when that plan is valid on the full problem, it and its objects replace the
current ones. What remains is locally minimal: removing any single object of it leaves no plan that the
planner finds within the per-call limit.
"""

from __future__ import annotations

import time

from .expansion import Context, plan_objects
from .pddl_task import Task, natural_key


def needed_plan(task: Task, steps: list, call_limit: float = 5.0) -> list:
    """Return a plan, valid on the full task, whose objects are those of ``steps`` that it cannot do without."""
    ctx = Context(task, scores={})
    goal = task.goal_objects()
    current, plan = plan_objects(task, steps) | goal, list(steps)
    for obj in sorted(current - goal, key=natural_key):
        if obj not in current:
            continue
        attempt = ctx.attempt(current - {obj}, time.monotonic() + call_limit, "needed")
        if attempt.solved:
            plan = attempt.plan
            current = plan_objects(task, plan) | goal
    return plan

"""Scored records for the lower-level tests, built without a model: scores from a full-problem lama plan."""

import json

from iflax_tools.expansion import plan_objects
from iflax_tools.pddl_task import load_task, natural_key
from iflax_tools.planner import plan


def plan_based_record(problem, domain=None, hit=1.0, miss=0.0, omit=(), path=None) -> tuple:
    """Return (record, plan objects): score ``hit`` for objects of a lama plan (minus ``omit``), ``miss`` else."""
    task = load_task(problem, domain)
    result = plan(task.domain.path, task.path, 60)
    assert result.solved, f"lama could not solve {problem}"
    used = plan_objects(task, result.plan)
    objects = sorted(task.objects, key=natural_key)
    scores = [hit if o in used and o not in omit else miss for o in objects]
    record = {"format": "iflax-graph", "version": 1, "problem": task.path, "domain": task.domain.path,
              "objects": objects, "scores": scores, "goal_objects": sorted(task.goal_objects(), key=natural_key)}
    if path is not None:
        path.write_text(json.dumps(record) + "\n")
    return record, used


def uniform_record(problem, score, path, domain=None) -> dict:
    """Return (and write to ``path``) a record that gives every object the same score."""
    task = load_task(problem, domain)
    objects = sorted(task.objects, key=natural_key)
    record = {"problem": task.path, "domain": task.domain.path, "objects": objects,
              "scores": [score] * len(objects), "goal_objects": sorted(task.goal_objects())}
    path.write_text(json.dumps(record) + "\n")
    return record

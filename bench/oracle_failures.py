#!/usr/bin/env python3
"""What the tasks that every scorer fails would cost with the right objects (a diagnostic, not a test).

Per problem: the full problem planned by lama-first (our grounder, up to --full-limit seconds); then the sub-task of
that plan's objects (and the goal's), and of the objects the plan needs (`label --needed`'s shrinking); and, for each
scorer, the rank of the worst-ranked needed object in the scorer's order (the objects expansion must admit before
that sub-task is one of its steps), and its four lowest-ranked needed objects. One JSON line per problem on stdout.

    .venv/bin/python bench/oracle_failures.py data/mazenamo/val12/mazenamo_problem_19.pddl \\
        --scorer offline=data/models/mazenamo-offline.npz --scorer bind=data/models/mazenamo.npz
"""

import argparse
import json
from pathlib import Path

from iflax_tools import api, planner, warm_engine
from iflax_tools.expansion import plan_objects
from iflax_tools.needed import needed_plan

ROOT = Path(__file__).resolve().parents[1]


def call(domain: Path, task, objects, limit: float) -> tuple:
    """Return (the planner's result, its summary) for the task restricted to ``objects`` (None: the full task)."""
    sub = task if objects is None else task.restrict(objects)
    with warm_engine.from_scratch():
        result = planner.plan(domain, sub, limit, engine="ground")
    return result, {"status": result.status, "wall": round(result.wall_time, 3), "evaluated": result.evaluated,
                    "objects": len(sub.objects), **result.split()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("problems", nargs="+", type=Path)
    ap.add_argument("--domain", type=Path, default=ROOT / "domains" / "mazenamo" / "domain.pddl")
    ap.add_argument("--scorer", action="append", default=[], help="NAME=MODEL: rank the needed objects by its scores")
    ap.add_argument("--full-limit", type=float, default=120.0)
    ap.add_argument("--call-limit", type=float, default=10.0, help="seconds per call of the needed-objects shrinking")
    args = ap.parse_args()
    for path in args.problems:
        task = api.load(path, args.domain)
        full, row = call(args.domain, task, None, args.full_limit)
        out = {"problem": str(path), "n_objects": len(task.objects), "full": row}
        if full.solved:
            out["plan_objects"] = call(args.domain, task, plan_objects(task, full.plan) | task.goal_objects(), 60)[1]
            needed = plan_objects(task, needed_plan(task, full.plan, args.call_limit)) | task.goal_objects()
            out["needed_objects"] = call(args.domain, task, needed, 60)[1]
            for name, model in (s.split("=", 1) for s in args.scorer):
                scores = api.score(task, model)
                order = sorted(task.objects, key=lambda o: -scores.get(o, 0.0))
                ranked = sorted(((order.index(o) + 1, o, task.objects[o], round(scores[o], 3)) for o in needed), reverse=True)
                out[f"rank_of_last_needed_{name}"] = ranked[0][0]
                out[f"lowest_needed_{name}"] = ranked[:4]  # [rank, object, type, score]
        print(json.dumps(out), flush=True)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Whether Restart's start set holds a plan, widened or not (a MazeNamo diagnostic, not a test).

Per problem: a full-problem lama-first plan and the objects it needs (`label --needed`'s shrinking); the relaxed
plan's objects Õ (the domain's default relaxation, RR1 for MazeNamo); and three start sets, each planned alone:
``sketch`` = Comp(goal ∪ Õ) (Restart's base as it was), ``room`` = that set with the cells beside its movable
obstacles' cells, closed again, and ``margin1`` = Comp(widen(Comp(goal ∪ Õ), 1)) (`plan3r --sketch-margin 1`). For
each: its size, the needed objects it misses, and the planner's verdict and wall time (one in-process call,
grounding and search; no imports or process start). One JSON line per problem on stdout.

    .venv/bin/python bench/sketch_cover.py data/mazenamo/val12/*.pddl > results/mazenamo-val-sketch.jsonl
"""

import argparse
import json
from pathlib import Path

from iflax_tools import api, planner, rules as rules_mod, warm_engine
from iflax_tools.expansion import plan_objects
from iflax_tools.needed import needed_plan

ROOT = Path(__file__).resolve().parents[1]


def call(domain: Path, task, objects, limit: float) -> tuple:
    """Return (the planner's result, (status, wall seconds)) of lama-first on the task (restricted to ``objects``
    unless None)."""
    with warm_engine.from_scratch():
        result = planner.plan(domain, task if objects is None else task.restrict(objects), limit, engine="ground")
    return result, (result.status, round(result.wall_time, 3))


def start_sets(task, rules, sketch: set) -> dict:
    """Return the three start sets (name -> objects) built from the relaxed plan's objects."""
    base = rules_mod.comp(task, task.goal_objects() | sketch, rules)
    movable = {a[1] for a in task.init if a[0] == "isMoveable"}
    obstacle_cells = {a[2] for a in task.init if a[0] == "oAt" and a[1] in base and a[1] in movable}
    room = rules_mod.widen(task, obstacle_cells, rules, 1) | base
    return {"sketch": base, "room": rules_mod.comp(task, room, rules),
            "margin1": rules_mod.comp(task, rules_mod.widen(task, base, rules, 1), rules)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("problems", nargs="+", type=Path)
    ap.add_argument("--domain", type=Path, default=ROOT / "domains" / "mazenamo" / "domain.pddl")
    ap.add_argument("--limit", type=float, default=5.0, help="seconds per start-set call")
    args = ap.parse_args()
    for path in args.problems:
        task = api.load(path, args.domain)
        rules = rules_mod.require_rules(task)
        full, _ = call(args.domain, task, None, 60)
        out = {"problem": str(path), "n_objects": len(task.objects)}
        relaxed, _ = call(args.domain, rules_mod.relax(task, rules), None, 30)
        if full.solved and relaxed.solved:
            needed = plan_objects(task, needed_plan(task, full.plan, 10)) | task.goal_objects()
            out["needed"] = len(needed)
            for name, objects in start_sets(task, rules, plan_objects(task, relaxed.plan)).items():
                out[name] = {"size": len(objects), "missing": sorted(needed - objects),
                             "planned": call(args.domain, task, objects, args.limit)[1]}
        print(json.dumps(out), flush=True)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Which relaxation's path holds a plan on a MazeNamo problem, widened or not (a diagnostic, not a test).

Per problem: the objects a full-problem lama-first plan needs (`label --needed`'s shrinking), then for each
relaxation of the rules file the relaxed plan's objects, closed (Comp(goal ∪ path)) and widened by 0, 1 and 2
neighbour steps, each planned alone (one in-process call, 5 s; its wall time, no imports or process start), and
RR1's and RR3's paths together with one step of margin. Per set: [size, needed objects it misses, [status, wall s]].
One JSON line per problem on stdout.

    .venv/bin/python bench/relaxation_cover.py data/mazenamo/val12/mazenamo_problem_{4,19,20}.pddl
"""

import argparse
import json
from pathlib import Path

from iflax_tools import api, rules as rules_mod
from iflax_tools.expansion import plan_objects
from iflax_tools.needed import needed_plan
from sketch_cover import ROOT, call


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("problems", nargs="+", type=Path)
    ap.add_argument("--domain", type=Path, default=ROOT / "domains" / "mazenamo" / "domain.pddl")
    args = ap.parse_args()
    for path in args.problems:
        task = api.load(path, args.domain)
        rules = rules_mod.require_rules(task)
        full, _ = call(args.domain, task, None, 60)
        needed = plan_objects(task, needed_plan(task, full.plan, 10)) | task.goal_objects()
        out = {"problem": str(path), "n_objects": len(task.objects), "needed": len(needed)}

        def planned(objects):
            return [len(objects), len(needed - objects), call(args.domain, task, objects, 5)[1]]

        paths = {}
        for name in rules.relaxations:
            relaxed, verdict = call(args.domain, rules_mod.relax(task, rules, name), None, 30)
            if not relaxed.solved:
                out[name] = verdict
                continue
            paths[name] = plan_objects(task, relaxed.plan) & set(task.objects)
            base = rules_mod.comp(task, task.goal_objects() | paths[name], rules)
            for margin in (0, 1, 2):
                widened = rules_mod.comp(task, rules_mod.widen(task, base, rules, margin), rules) if margin else base
                out[f"{name}-m{margin}"] = planned(widened)
        if {"RR1", "RR3"} <= set(paths):
            base = rules_mod.comp(task, task.goal_objects() | paths["RR1"] | paths["RR3"], rules)
            out["RR1+RR3-m1"] = planned(rules_mod.comp(task, rules_mod.widen(task, base, rules, 1), rules))
        print(json.dumps(out), flush=True)


if __name__ == "__main__":
    main()

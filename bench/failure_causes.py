#!/usr/bin/env python3
"""Where each failed run's time went, and why it failed (a diagnostic, not a test).

For every unsolved report of the given folders (plan3r reports of one method): when expansion got stuck and when the
relaxed plan was ready, what each 3R branch did (calls, largest set, time, outcome), and whether a known plan's objects
(a full-problem plan, e.g. `plan --budget 300 --out-dir KNOWN`, or the first solved report of the same problem
among several folders: other methods' runs) lie inside Repair's set, Restart's base, or the
largest set that Restart or Rollback planned (rebuilt from the report's stuck state, the relaxed plan and the
scores). The cause, in this order: no relaxed plan in time; a branch's set held the known plan and its search ran
out; no set held it (which objects were missing, by their type or first unary fact); no known plan. Prints one JSON
line per failed run, then a Markdown table of the causes.

    .venv/bin/python bench/failure_causes.py runs/logisticsplus-levers-3r/reports/valtest/dr --known runs/known
"""

import argparse
import collections
import json
from pathlib import Path

from iflax_tools import api
from iflax_tools.expansion import plan_objects
from iflax_tools.methods import Settings
from iflax_tools.pipeline import INFERRED, rules_for
from iflax_tools.recovery import sketch_set
from iflax_tools.rules import comp
from iflax_tools.tools.tables import machine_caption


def kind_of(task, obj: str) -> str:
    """Return an object's type, or in an untyped domain the first static unary fact that names it."""
    if task.objects[obj] != "object":
        return task.objects[obj]
    unary = sorted(a[0] for a in task.init if len(a) == 2 and a[1] == obj)
    return unary[0] if unary else "object"


def known_objects(task, known_dirs: list) -> set | None:
    """Return the objects of the problem's known plan (its first solved report among ``known_dirs``), or None."""
    for folder in known_dirs:
        path = folder / f"{Path(task.path).stem}.json"
        report = json.loads(path.read_text()) if path.is_file() else {}
        if report.get("status") == "solved":
            return plan_objects(task, report["plan"]) | task.goal_objects()
    return None


def scores_of(path: Path) -> dict:
    """Return problem path -> object -> score from a file of scored records (`score`'s output)."""
    out = {}
    if path.is_file():
        for line in path.read_text().splitlines():
            rec = json.loads(line)
            out[rec["problem"]] = dict(zip(rec["objects"], rec["scores"]))
    return out


def diagnose(report: dict, known_dirs: list, scores: dict) -> dict:
    """Return the diagnosis of one failed run (see the module's docstring)."""
    task = api.load(report["problem"], report["domain"])
    rules = rules_for(task, Settings(rules_file=None if report.get("rules") in (None, INFERRED) else report["rules"]))
    stuck, branches = report.get("stuck") or {}, report.get("branches") or {}
    calls = report["calls"]
    relax = [c for c in calls if c["branch"] == "relax"]
    out = {"problem": Path(task.path).stem, "objects": len(task.objects), "stuck_at": stuck.get("at"),
           "relax_ready": round(relax[0]["start"] + relax[0]["time"], 3) if relax else None, "branches": {}}
    for name in ("repair", "restart", "rollback"):
        mine = [c for c in calls if c["branch"] == name]
        if mine or name in branches:
            out["branches"][name] = {"calls": len(mine), "largest": max((c["n_objects"] for c in mine), default=0),
                                     "time": round(sum(c["time"] for c in mine), 3),
                                     "status": (branches.get(name) or {}).get("status")}
    known = known_objects(task, known_dirs)
    sketch = (branches.get("relax") or {}).get("objects")
    sets = {}
    if stuck and sketch is not None:
        margin = report.get("sketch_margin") or 0
        sets["repair"] = comp(task, set(stuck["current"]) | sketch_set(task, rules, sketch, margin), rules)
        sets["restart base"] = sketch_set(task, rules, sketch)
        sets["stuck"] = set(stuck["current"])  # inside Repair's set: told apart, never a cause of its own
    order = sorted(task.objects, key=lambda o: -scores.get(task.path, {}).get(o, 0.0))
    for name in ("restart", "rollback"):
        largest = out["branches"].get(name, {}).get("largest", 0)
        if largest and scores.get(task.path):
            base = set(stuck.get("previous", [])) if name == "rollback" else sets.get("restart base", set())
            grown = set(base)
            for o in order:
                if len(grown) >= largest:
                    break
                grown.add(o)
            sets[f"{name} largest"] = grown
    if known is not None:
        out["known_plan_objects"] = len(known)
        out["holds_known_plan"] = {k: known <= v for k, v in sets.items()}
    if out["relax_ready"] is None or (sketch is None and "relax" in branches):
        cause = "no relaxed plan"
    elif known is None:
        cause = "no known plan"
    elif any(out["holds_known_plan"].values()):
        first = next(k for k, v in out["holds_known_plan"].items() if v)
        cause = f"{first.split()[0]}'s set held a plan: its search ran out"
    else:
        missing = known - set().union(*sets.values()) if sets else known
        kinds = collections.Counter(kind_of(task, o) for o in missing)
        out["missing"] = sorted(missing)
        cause = "no set held the known plan: missing " + ", ".join(f"{n} {k}" for k, n in kinds.most_common())
    out["cause"] = cause
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("folders", nargs="+", type=Path, help="folders of plan3r reports (one method's)")
    ap.add_argument("--known", type=Path, nargs="+", required=True,
                    help="folders of reports that may hold a plan of the problem (<stem>.json; the first solved one)")
    ap.add_argument("--scores", type=Path, help="the scored records the runs planned with (default: <folder>.scores.jsonl"
                    " beside each folder, as a lever's run leaves them)")
    ap.add_argument("--machine", help="the machine factor `make calibrate` wrote, stated above the table of causes")
    args = ap.parse_args()
    rows = []
    for folder in args.folders:
        scores = scores_of(args.scores or folder.parent / f"{folder.name}.scores.jsonl")
        for path in sorted(folder.glob("*.json")):
            report = json.loads(path.read_text())
            if report.get("status") != "solved":
                rows.append({"run": str(folder), **diagnose(report, args.known, scores)})
                print(json.dumps(rows[-1]))
    causes = collections.Counter(r["cause"].split(": missing")[0] for r in rows)
    print("\n" + machine_caption(args.machine) + "| cause | failed runs |\n|---|---|")
    for cause, n in causes.most_common():
        print(f"| {cause} | {n} |")


if __name__ == "__main__":
    main()

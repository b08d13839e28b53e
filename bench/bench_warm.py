#!/usr/bin/env python3
"""Warm vs driver engine, side by side in one run, on published MazeNamo dev mazes (a benchmark, not a test).

Sets: ../shared/benchmarks/flax/test/mazenamo/10x10_easy (budget 5 s) and 12x12_medium (budget 20 s), the first
N problems of each, the shipped model. Per problem, interleaved so that machine load hits both engines alike:
- sub-task calls: the first K steps of the shipped model's threshold schedule, each planned by both engines
  (one `planner.plan` call each), split by the warm engine's verdict: unsolvable by reachability, other
  unsolvable, solved;
- end to end, as a user runs it: `pddl2graph p | score | plan3r --engine E` (one shell pipeline per problem) and
  `plan p --engine E` (full-problem LAMA), wall time of the whole pipeline or process;
- the oracle: LAMA on the objects of the known plan (the plan LAMA found on the full problem), both engines;
- `score` on one record (wall time of the call, torch import or not).
Per-problem rows go to bench/results/warm.jsonl as they are measured; a rerun skips problems already there
(delete the file to measure afresh). The Markdown report goes to stdout.

    .venv/bin/python bench/bench_warm.py [--count 20] [--steps 8] [--sets 10x10_easy:5,12x12_medium:20]
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
BIN = ROOT / "bin"
SHARED = Path(os.environ.get("IFLAX_SHARED", ROOT.parent / "shared"))
TEST = SHARED / "benchmarks" / "flax" / "test" / "mazenamo"
ENGINES = ("driver", "warm")
CATEGORIES = ("reachability", "unsolvable", "solved")

from iflax_tools import planner  # noqa: E402
from iflax_tools.expansion import plan_objects, threshold_schedule  # noqa: E402
from iflax_tools.pddl_task import load_task  # noqa: E402


def sh(command: str, env=None) -> tuple:
    """Return (exit code, wall seconds) of a shell command line."""
    start = time.monotonic()
    proc = subprocess.run(["bash", "-o", "pipefail", "-c", command], capture_output=True, text=True, env=env)
    return proc.returncode, time.monotonic() - start, proc.stderr


def measure(problem: Path, budget: float, steps: int, tmp: Path) -> dict:
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}")
    row = {"problem": problem.name, "set": problem.parent.name, "budget": budget}
    graph = tmp / "g.json"
    scored = tmp / "s.json"
    sh(f"pddl2graph {problem} > {graph}", env)
    _, row["score_wall"], _ = sh(f"score {graph} > {scored}", env)
    for engine in ENGINES:
        report = tmp / f"{engine}.json"
        code, wall, _ = sh(f"pddl2graph {problem} | score | plan3r --budget {budget} --engine {engine} "
                           f"--report {report} > /dev/null", env)
        rep = json.loads(report.read_text())
        row[f"iflax_{engine}"] = {"wall": wall, "status": rep["status"], "planning_time": rep["planning_time"],
                                  "stage": rep["stage"], "calls": len(rep["calls"])}
        report = tmp / f"lama-{engine}.json"
        code, wall, _ = sh(f"plan {problem} --budget {budget} --engine {engine} --report {report} > /dev/null",
                           env)
        rep = json.loads(report.read_text()) if report.exists() else {"status": f"exit {code}"}
        row[f"lama_{engine}"] = {"wall": wall, "status": rep["status"], "plan": rep.get("plan", [])}
    task = load_task(problem)
    rec = json.loads(scored.read_text())
    scores = dict(zip(rec["objects"], rec["scores"]))
    calls = []
    for _, objs in threshold_schedule(scores, task.goal_objects(), task.objects)[:steps]:
        sub = task.restrict(objs)
        pair = {"n_objects": len(sub.objects)}
        for engine in ENGINES:
            result = planner.plan(task.domain.path, sub, budget, engine=engine)
            pair[engine] = {"wall": result.wall_time, "status": result.status, "proof": result.proof}
        calls.append(pair)
    row["calls"] = calls
    known = next((row[f"lama_{e}"]["plan"] for e in ENGINES if row[f"lama_{e}"]["status"] == "solved"), None)
    if known:
        sub = task.restrict(plan_objects(task, known))
        row["oracle"] = {"n_objects": len(sub.objects)}
        for engine in ENGINES:
            result = planner.plan(task.domain.path, sub, budget, engine=engine)
            row["oracle"][engine] = {"wall": result.wall_time, "status": result.status}
    for engine in ENGINES:
        row[f"lama_{engine}"].pop("plan")
    return row


def category(call: dict) -> str:
    warm = call["warm"]
    if warm["status"] == "solved":
        return "solved"
    if warm["status"] == "unsolvable":
        return "reachability" if warm["proof"] == "reachability" else "unsolvable"
    return "other"


def median(xs):
    return statistics.median(xs) if xs else float("nan")


def solved_in_budget(entry: dict, budget: float, clock: str) -> bool:
    return entry["status"] == "solved" and entry[clock] <= budget


def report(rows: list, sets: list) -> str:
    out = ["# Warm vs driver engine (published MazeNamo dev mazes, shipped model)", ""]
    out += ["Measured side by side in one run on this machine, engines interleaved per problem. "
            "Ratios are warm / driver (sub-task calls) and pipeline / `plan` (end to end).", ""]
    for name, budget in sets:
        rs = [r for r in rows if r["set"] == name]
        if not rs:
            continue
        out += [f"## {name} ({len(rs)} problems, budget {budget:g} s)", ""]
        out += ["### One pruned sub-task call (median wall s)", "",
                "| verdict | calls | driver | warm | warm / driver |", "|---|---|---|---|---|"]
        calls = [c for r in rs for c in r["calls"]]
        for cat in CATEGORIES:
            cs = [c for c in calls if category(c) == cat]
            d, w = median([c["driver"]["wall"] for c in cs]), median([c["warm"]["wall"] for c in cs])
            out.append(f"| {cat} | {len(cs)} | {d:.3f} | {w:.3f} | {w / d:.2f} |" if cs else f"| {cat} | 0 | | | |")
        agree = sum(c["driver"]["status"] == c["warm"]["status"] for c in calls)
        out += ["", f"Verdicts agree on {agree} of {len(calls)} sub-tasks.", ""]
        oracle = [r["oracle"] for r in rs if "oracle" in r]
        if oracle:
            d = median([o["driver"]["wall"] for o in oracle])
            w = median([o["warm"]["wall"] for o in oracle])
            n = median([o["n_objects"] for o in oracle])
            out += [f"Oracle (LAMA on the objects of LAMA's own plan, median {n:g} objects, {len(oracle)} problems): "
                    f"driver {d:.3f} s, warm {w:.3f} s (warm / driver {w / d:.2f}).", ""]
        out += ["### End to end, one problem per pipeline", "",
                "| method | engine | FR (wall ≤ budget) | WPT wall (s) | median wall (s) | median planning time (s) "
                "| median wall / `plan` wall (same engine) |", "|---|---|---|---|---|---|---|"]
        for engine in ENGINES:
            lama = [r[f"lama_{engine}"] for r in rs]
            iflax = [r[f"iflax_{engine}"] for r in rs]
            for label, entries in (("LAMA (`plan`)", lama), ("iFlax (`pddl2graph | score | plan3r`)", iflax)):
                fr = 1 - sum(solved_in_budget(e, budget, "wall") for e in entries) / len(entries)
                wpt = sum(e["wall"] if solved_in_budget(e, budget, "wall") else budget for e in entries) / len(entries)
                med = median([e["wall"] for e in entries])
                pt = median([e["planning_time"] for e in entries]) if "planning_time" in entries[0] else None
                ratio = med / median([e["wall"] for e in lama])
                out.append(f"| {label} | {engine} | {fr:.2f} | {wpt:.2f} | {med:.2f} | "
                           f"{'' if pt is None else f'{pt:.2f}'} | {ratio:.2f} |")
        out += ["", f"`score` on one record: median {median([r['score_wall'] for r in rs]):.3f} s wall "
                    f"(the whole tool call).", ""]
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=20)
    ap.add_argument("--steps", type=int, default=8)
    ap.add_argument("--sets", default="10x10_easy:5,12x12_medium:20")
    ap.add_argument("--rows", type=Path, default=ROOT / "bench" / "results" / "warm.jsonl")
    args = ap.parse_args()
    sets = [(s.split(":")[0], float(s.split(":")[1])) for s in args.sets.split(",")]
    if not TEST.is_dir():
        print(f"bench: {TEST} is absent: nothing to measure", file=sys.stderr)
        return
    rows = [json.loads(ln) for ln in args.rows.read_text().splitlines()] if args.rows.exists() else []
    done = {(r["set"], r["problem"]) for r in rows}
    args.rows.parent.mkdir(parents=True, exist_ok=True)
    for name, budget in sets:
        files = sorted((TEST / name).glob("*.pddl"), key=lambda p: int(p.stem.rsplit("_", 1)[-1]))[:args.count]
        for problem in files:
            if (name, problem.name) in done:
                continue
            with tempfile.TemporaryDirectory() as tmp:
                row = measure(problem, budget, args.steps, Path(tmp))
            rows.append(row)
            with open(args.rows, "a") as f:
                f.write(json.dumps(row) + "\n")
            print(f"bench: {name}/{problem.name}: iflax warm {row['iflax_warm']['wall']:.2f} s, "
                  f"driver {row['iflax_driver']['wall']:.2f} s; lama warm {row['lama_warm']['wall']:.2f} s",
                  file=sys.stderr)
    sys.stdout.write(report(rows, sets))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Incremental grounding against grounding from scratch, on the nested sub-tasks of one problem (a benchmark, not a
test).

Per problem of the grounding bench's sets (bench_ground.SETS; its shipped scorer): two chains of nested
sub-tasks, as one process plans them:
- the threshold schedule's steps, up to two after the first whose goal is relaxed-reachable (expansion plans the
  later ones only when that one has no plan in time);
- Rollback's: from the step before the first reachable one, the objects added one at a time in its order.

Each sub-task is grounded twice in this process, the two alternating first: from scratch (the relaxed fixpoint,
then our grounder's SAS task), and continuing the fixpoint of the chain's previous sub-task. Both SAS tasks are
compared, text for text. A sub-task whose SAS task is its predecessor's, text for text, is marked ``unchanged``:
where the predecessor's search ended without a plan, the engine gives it that verdict without a search. Rows go to bench/results/incremental.jsonl as they
are measured (a rerun skips what is there); the Markdown report goes to stdout.

    .venv/bin/python bench/bench_incremental.py [--count 3] [--rollback 10]
"""

import argparse
import gc
import json
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_ground import DOMAIN_DIR, RELEASE, ROOT, SETS, first_problems, resumed  # noqa: E402

from iflax_tools import api, grounder, reachability  # noqa: E402
from iflax_tools.expansion import rollback_order, threshold_schedule  # noqa: E402


def ground(domain_path: str, sub, previous) -> tuple:
    """Return (the fixpoint, its seconds, the SAS text or verdict, the grounding's seconds in all)."""
    gc.disable()
    try:
        start = time.perf_counter()
        explored = reachability.explore(sub, previous=previous)
        fixpoint = time.perf_counter() - start
        encoded = grounder.encode(domain_path, sub, explored=explored) if explored.reachable else None
        total = time.perf_counter() - start
    finally:
        gc.enable()
    text = None if encoded is None else (encoded.sas or encoded.message)
    return explored, fixpoint, text, total


def chain_rows(domain_path: str, chain: list) -> list:
    """Return one measurement per sub-task of a nested chain, fresh and continued alternating first."""
    out, previous, last = [], None, None
    for k, sub in enumerate(chain):
        runs = {}
        for name in (("fresh", "continued") if k % 2 == 0 else ("continued", "fresh")):
            runs[name] = ground(domain_path, sub, previous if name == "continued" else None)
        explored, text = runs["continued"][0], runs["continued"][2]
        out.append({"step": k, "n_objects": len(sub.objects), "reachable": explored.reachable,
                    "actions": len(explored.actions), "continued": explored.continued,
                    "unchanged": bool(text) and text.startswith("begin_version") and text == last,
                    "same_sas": runs["fresh"][2] == text,
                    "fixpoint": {n: round(r[1], 4) for n, r in runs.items()},
                    "grounding": {n: round(r[3], 4) for n, r in runs.items()}})
        previous, last = explored, text
    return out


def measure(problem: Path, domain: str, rollback: int) -> dict:
    domain_path = str(ROOT / "domains" / DOMAIN_DIR[domain] / "domain.pddl")
    task = api.load(problem, domain_path)
    scores = api.score(task)
    steps = [task.restrict(objs) for _, objs in threshold_schedule(scores, task.goal_objects(), task.objects)]
    first = next((k for k, sub in enumerate(steps) if reachability.goal_reachable(sub)), None)
    row = {"set": problem.parent.name, "domain": domain, "problem": problem.name, "first_reachable": first}
    if first is None:
        return {**row, "schedule": [], "rollback": []}
    row["schedule"] = chain_rows(domain_path, steps[: first + 3])
    start = set(steps[max(first - 1, 0)].objects)
    added = rollback_order(scores, start, task.objects)[:rollback]
    row["rollback"] = chain_rows(domain_path, [task.restrict(start | set(added[:k])) for k in range(len(added) + 1)])
    return row


def median(xs):
    xs = list(xs)
    return statistics.median(xs) if xs else None


def fmt(x, digits=3):
    return "–" if x is None else f"{x:.{digits}f}"


def report(rows: list) -> str:
    out = ["# Incremental grounding against grounding from scratch ", "",
           "Our grounder (relaxed fixpoint, SAS task) on the nested sub-tasks of one problem, in one process, the two "
           "alternating first per sub-task; seconds are medians. *Later*: the sub-tasks after a chain's first, "
           "where the continued fixpoint is not empty (what expansion grounds after a step without a plan). "
           "*Unchanged*: a sub-task whose SAS task is its predecessor's, text for text (after a search without a "
           "plan, the engine reuses that verdict: no search).", "",
           "| set | chain | later sub-tasks | fixpoint fresh | continued | ratio | grounding fresh | continued | "
           "ratio | unchanged | same SAS |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for set_name in dict.fromkeys(r["set"] for r in rows):
        for chain in ("schedule", "rollback"):
            later = [c for r in rows if r["set"] == set_name for c in r[chain][1:] if c["reachable"]]
            if not later:
                continue
            ff, fc = (median(c["fixpoint"][n] for c in later) for n in ("fresh", "continued"))
            gf, gc_ = (median(c["grounding"][n] for c in later) for n in ("fresh", "continued"))
            out.append(f"| {set_name} | {chain} | {len(later)} | {fmt(ff)} | {fmt(fc)} | "
                       f"{fmt(median(c['fixpoint']['continued'] / c['fixpoint']['fresh'] for c in later), 2)} | "
                       f"{fmt(gf)} | {fmt(gc_)} | "
                       f"{fmt(median(c['grounding']['continued'] / c['grounding']['fresh'] for c in later), 2)} | "
                       f"{sum(c['unchanged'] for c in later)} | {sum(c['same_sas'] for c in later)} of {len(later)} |")
    every = [c for r in rows for chain in ("schedule", "rollback") for c in r[chain][1:] if c["reachable"]]
    if every:
        fixpoint = median(c["fixpoint"]["continued"] / c["fixpoint"]["fresh"] for c in every)
        grounding = median(c["grounding"]["continued"] / c["grounding"]["fresh"] for c in every)
        unchanged = sum(c["unchanged"] for c in every)
        out += ["", f"All {len(every)} later sub-tasks: the fixpoint continued takes a median {fmt(fixpoint, 2)}× "
                    f"of a fresh one, the grounding {fmt(grounding, 2)}×; {unchanged} are unchanged (their "
                    f"search skipped after a \"no plan\"); the SAS task is the same text on "
                    f"{sum(c['same_sas'] for c in every)} of {len(every)}.", ""]
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=3, help="problems per set")
    ap.add_argument("--rollback", type=int, default=10, help="objects Rollback adds, at most")
    ap.add_argument("--rows", type=Path, default=ROOT / "bench" / "results" / "incremental.jsonl")
    args = ap.parse_args()
    if not RELEASE.is_dir():
        print(f"bench: {RELEASE} is absent: nothing to measure", file=sys.stderr)
        return
    rows, done = resumed(args.rows)
    for domain, name, _ in SETS:
        for problem in first_problems(RELEASE / "test" / domain / name, args.count):
            if (name, problem.name) in done:
                continue
            row = measure(problem, domain, args.rollback)
            rows.append(row)
            with open(args.rows, "a") as f:
                f.write(json.dumps(row) + "\n")
            print(f"bench: {domain}/{name}/{problem.name}", file=sys.stderr)
    sys.stdout.write(report(rows))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Methods on published test mazes, one problem per pipeline, as a user runs them; FR and both clocks.

Each (method, problem) is one shell pipeline, timed end to end here:
`pddl2graph p.pddl | score -m MODEL | plan3r --method M --budget B --report r.json` (LAMA: `plan3r --method lama
--budget B p.pddl`). A problem counts as solved when plan3r exits 0 (a plan validated on the full problem) within
the budget on the planner's clock (the report's wall time, scoring share included, as in the paper's tables);
the end-to-end time (process starts, imports, model load, graph building, validation) is reported beside it.
Rows are appended to a JSON-lines file as they finish, so a stopped run resumes where it was.

    .venv/bin/python bench/dev_eval.py --out results/mazenamo-dev.jsonl \\
        --method lama:none --method iflax:data/models/mazenamo.npz --method flax:data/models/mazenamo-offline.npz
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
BIN = ROOT / "bin"
SHARED = Path(os.environ.get("IFLAX_SHARED", ROOT.parent / "shared"))
TEST = SHARED / "benchmarks" / "flax" / "test" / "mazenamo"


def problems(split: str, count: int) -> list:
    """Return the first ``count`` problems of a published test split, in number order."""
    files = sorted((TEST / split).glob("*.pddl"), key=lambda p: int(p.stem.rsplit("_", 1)[-1]))
    return files[:count]


def run_one(problem: Path, label: str, method: str, model: str, budget: float, work: Path) -> dict:
    """Return the row of one timed pipeline."""
    report = work / "report.json"
    report.unlink(missing_ok=True)
    plan3r = f"{BIN}/plan3r --method {method} --budget {budget} --report {report}"
    if model == "none":
        cmd = f"{plan3r} {problem} > /dev/null"
    else:
        cmd = f"{BIN}/pddl2graph {problem} | {BIN}/score -m {model} | {plan3r} > /dev/null"
    start = time.monotonic()
    proc = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], capture_output=True, text=True)
    end_to_end = time.monotonic() - start
    rep = json.loads(report.read_text()) if report.exists() else {}
    wall = float(rep.get("wall_time", end_to_end))
    return {"problem": str(problem), "set": problem.parent.name, "method": label, "model": model,
            "budget": budget, "exit": proc.returncode, "stage": rep.get("stage"),
            "solved": proc.returncode == 0 and wall <= budget, "planning_time": wall,
            "end_to_end": end_to_end, "objects": rep.get("n_objects"),
            "stderr": proc.stderr.strip()[-200:] if proc.returncode not in (0, 12) else ""}


def markdown(rows: list, labels: list) -> str:
    """Return FR, WPT (planning clock) and mean end-to-end time per set and method."""
    sets = sorted({r["set"] for r in rows})
    head = ["set", "n"] + [f"{m} {k}" for m in labels for k in ("FR", "WPT (s)", "end-to-end (s)")]
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for s in sets + ["all"]:
        cells, n = [s], None
        for m in labels:
            rs = [r for r in rows if r["method"] == m and (s == "all" or r["set"] == s)]
            n = n or len(rs)
            if not rs:
                cells += ["–"] * 3
                continue
            fr = 1 - sum(r["solved"] for r in rs) / len(rs)
            wpt = statistics.fmean(r["planning_time"] if r["solved"] else r["budget"] for r in rs)
            e2e = statistics.fmean(r["end_to_end"] for r in rs)
            cells += [f"{fr:.3f}", f"{wpt:.2f}", f"{e2e:.2f}"]
        out.append("| " + " | ".join([cells[0], str(n)] + cells[1:]) + " |")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--set", dest="sets", action="append", default=None,
                    help="published test split (repeatable; default 10x10_hard and 10x10_expert)")
    ap.add_argument("--count", type=int, default=20, help="problems per split (default 20)")
    ap.add_argument("--budget", type=float, default=5.0, help="seconds (default 5, the published 10x10 budget)")
    ap.add_argument("--method", dest="methods", action="append", required=True,
                    help="LABEL:MODEL or METHOD:MODEL (model 'none' = the full problem); LABEL=METHOD:MODEL too")
    ap.add_argument("--out", required=True, help="JSON-lines rows (appended; done rows are skipped)")
    args = ap.parse_args()
    if not TEST.is_dir():
        print(f"dev-eval: {TEST} is absent; nothing to run", file=sys.stderr)
        return
    methods = []
    for spec in args.methods:
        label, _, rest = spec.rpartition("=")
        method, _, model = rest.partition(":")
        methods.append((label or method, method, model or "none"))
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    rows = [json.loads(x) for x in out.read_text().splitlines()] if out.exists() else []
    done = {(r["method"], r["problem"]) for r in rows}
    todo = [(p, m) for s in (args.sets or ["10x10_hard", "10x10_expert"]) for p in problems(s, args.count)
            for m in methods if (m[0], str(p)) not in done]
    with tempfile.TemporaryDirectory(prefix="iflax-dev-") as tmp:
        for i, (p, (label, method, model)) in enumerate(todo, 1):
            row = run_one(p, label, method, model, args.budget, Path(tmp))
            rows.append(row)
            with out.open("a") as f:
                f.write(json.dumps(row, sort_keys=True) + "\n")
            print(f"[{i}/{len(todo)}] {label} {p.parent.name}/{p.stem}: {'solved' if row['solved'] else 'FAILED'} "
                  f"{row['planning_time']:.2f} s ({row['end_to_end']:.2f} s end to end)", file=sys.stderr)
    sys.stdout.write(markdown(rows, [m[0] for m in methods]))


if __name__ == "__main__":
    main()

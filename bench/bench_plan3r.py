#!/usr/bin/env python3
"""The plan3r table: `plan3r --method lama` vs `iflax` (untrained model, and a trained one when given).

Problems: the first N published 10x10 MazeNamo problems (budget 5 s, the published test budget) and M generated
12x12 ones (`gen-maze --size 12 --level any`, budget 20 s; skipped when gen-maze is not available). Reports the
failure rate (FR) and weighted planning time (WPT: mean planning time, unsolved instances count the full budget)
side by side, as a markdown table on stdout; progress on stderr. Every call is a real tool call in a pipeline:
`pddl2graph p | score -m model | plan3r --report r.json`.

    .venv/bin/python bench/bench_plan3r.py --n10 20 --n12 10 [--trained data/models/mazenamo.npz]
    .venv/bin/python bench/bench_plan3r.py --n10 3 --n12 0        # a quick check
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BIN = ROOT / "bin"
SHARED = Path(os.environ.get("IFLAX_SHARED", ROOT.parent / "shared"))
PUBLISHED_10 = SHARED / "benchmarks" / "flax" / "train" / "mazenamo" / "10x10_train"
BUDGETS = {10: 5.0, 12: 20.0}  # the published test budgets (seconds)


def tool(*args, stdin=None, check=True) -> subprocess.CompletedProcess:
    proc = subprocess.run([str(BIN / args[0]), *map(str, args[1:])], input=stdin, capture_output=True, text=True)
    if check and proc.returncode != 0:
        raise SystemExit(f"bench: {' '.join(map(str, args))} failed ({proc.returncode}): {proc.stderr.strip()[-300:]}")
    return proc


def published(n: int) -> list:
    files = sorted(PUBLISHED_10.glob("*.pddl"), key=lambda p: int(p.stem.rsplit("_", 1)[-1]))
    return files[:n]


def generated(n: int, work: Path, seed: int) -> list:
    """Return n 12x12 problems: the project's test sets when generated (data/mazenamo/test/12x12-*), else new ones."""
    if n <= 0:
        return []
    ours = sorted(ROOT.glob("data/mazenamo/test/12x12-*/*.pddl"))
    if len(ours) >= n:
        return ours[:n]
    out = work / "maze12"
    proc = tool("gen-maze", "--size", 12, "--level", "any", "--count", n, "--seed", seed, "-o", out, check=False)
    if proc.returncode != 0:
        print(f"bench: no generated 12x12 problems (gen-maze: {proc.stderr.strip()[-200:]})", file=sys.stderr)
        return []
    return sorted(out.glob("*.pddl"), key=lambda p: int(p.stem.rsplit("_", 1)[-1]))


def run_one(problem: Path, method: str, model, budget: float, work: Path) -> dict:
    """Return {solved, time, stage, scoring_time} of one plan3r call (scoring timed here, not in WPT)."""
    report = work / f"report-{os.getpid()}.json"
    scoring = 0.0
    if model is None:
        source = problem.read_text()
        args = ["-"]
    else:
        t0 = time.monotonic()
        graph = tool("pddl2graph", problem).stdout
        source = tool("score", "-m", model, "-", stdin=graph).stdout
        scoring = time.monotonic() - t0
        args = ["-"]
    proc = tool("plan3r", *args, "--method", method, "--budget", budget, "--report", report, stdin=source, check=False)
    info = json.loads(report.read_text()) if report.exists() else {}
    report.unlink(missing_ok=True)
    solved = proc.returncode == 0 and info.get("status") == "solved"
    return {"solved": solved, "time": info.get("planning_time", budget) if solved else budget,
            "stage": info.get("stage", "none"), "scoring_time": scoring}


def table_rows(sets: dict, configs: list, work: Path) -> list:
    rows = []
    for label, (problems, budget) in sets.items():
        row = {"set": label, "n": len(problems), "budget": budget}
        by_config = {name: [] for name, _, _ in configs}
        for p in problems:  # configurations interleaved per problem, so load drift hits them alike
            for name, method, model in configs:
                r = run_one(p, method, model, budget, work)
                by_config[name].append(r)
                print(f"bench: {label} {p.name} {name}: {'solved' if r['solved'] else 'FAILED'} "
                      f"{r['time']:.2f}s ({r['stage']})", file=sys.stderr)
        for name, _, _ in configs:
            results = by_config[name]
            n = max(len(results), 1)
            row[name] = {"FR": sum(not r["solved"] for r in results) / n,
                         "WPT": sum(r["time"] for r in results) / n,
                         "score_s": sum(r["scoring_time"] for r in results) / n,
                         "stages": _count(r["stage"] for r in results)}
        rows.append(row)
    return rows


def _count(items) -> dict:
    out = {}
    for i in items:
        out[i] = out.get(i, 0) + 1
    return out


def markdown(rows: list, configs: list) -> str:
    head = "| set | n | budget (s) | " + " | ".join(f"{c[0]} FR | {c[0]} WPT (s)" for c in configs) + " |"
    sep = "|" + "---|" * (3 + 2 * len(configs))
    lines = [head, sep]
    for row in rows:
        cells = [row["set"], str(row["n"]), f"{row['budget']:g}"]
        for name, _, _ in configs:
            cells += [f"{row[name]['FR']:.3f}", f"{row[name]['WPT']:.2f}"]
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    for row in rows:
        for name, _, _ in configs:
            lines.append(f"- {row['set']} {name}: stages {row[name]['stages']}, scoring {row[name]['score_s']:.2f} s/problem")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n10", type=int, default=20, help="published 10x10 problems (default 20)")
    ap.add_argument("--n12", type=int, default=10, help="generated 12x12 problems (default 10)")
    ap.add_argument("--trained", default=None, help="a model trained on full-problem plans (optional)")
    ap.add_argument("--seed", type=int, default=12, help="gen-maze seed for the 12x12 set")
    ap.add_argument("--json", default=None, help="also write the rows as JSON here")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench-plan3r-") as tmp:
        work = Path(tmp)
        untrained = work / "untrained.npz"
        tool("score", "--init", "--domain", "mazenamo", "-o", untrained)
        configs = [("lama", "lama", None), ("iflax-untrained", "iflax", untrained)]
        if args.trained:
            if not Path(args.trained).is_file():
                raise SystemExit(f"bench: no model at {args.trained}")
            configs.append(("iflax-trained", "iflax", Path(args.trained)))
        sets = {}
        if PUBLISHED_10.is_dir() and args.n10 > 0:
            sets["10x10 published"] = (published(args.n10), BUDGETS[10])
        maze12 = generated(args.n12, work, args.seed)
        if maze12:
            sets["12x12 generated"] = (maze12, BUDGETS[12])
        rows = table_rows(sets, configs, work)
    sys.stdout.write(markdown(rows, configs))
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1) + "\n")


if __name__ == "__main__":
    main()

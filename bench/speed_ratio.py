#!/usr/bin/env python3
"""This machine's speed against the paper's (the machine factor): full-problem plain Fast Downward lama-first (and
lama-first through our grounder, beside it) on the published easy sets, run here with a budget
long enough that every problem is solved, against the paper's LAMA WPT on the same splits (FR 0 there, so its WPT
is its mean planning time). The ratio of the means per set, and their geometric mean, is the budget scale that puts
our budgets on the paper's footing (`make eval BUDGET_SCALE=...`). The ratio is of planning times (the paper reports
no other); each run's end-to-end time stands beside it.

    .venv/bin/python bench/speed_ratio.py results/mazenamo-speed.jsonl data/paper/results.jsonl [results/machine-factor.json]

With a third path it also writes the factor there as JSON, where `tables` and `readme-tables` read it.
"""

import json
import math
import os
import statistics
import sys
import time

FACTOR_METHOD = "lama-fd"  # plain Fast Downward, its driver and translator, as a user runs it: the machine factor
NAMES = {"lama-fd": "plain FD lama-first", "lama": "lama-first, our grounder"}


def main(rows_path: str, paper_path: str, factor_path: str | None = None) -> None:
    rows = [json.loads(x) for x in open(rows_path) if x.strip()]
    paper = {(p["set"], p["method"]): p for p in (json.loads(x) for x in open(paper_path) if x.strip())}
    out = ["| set | planner here | problems | solved here | mean here (s) | median (s) | end to end, mean (s) | paper LAMA WPT (s) "
           "| ratio |", "|---|---|---|---|---|---|---|---|---|"]
    ratios = []
    for s, method in sorted({(r["set"], r["method"]) for r in rows}, key=lambda k: (k[0], k[1] != FACTOR_METHOD)):
        mine = [r for r in rows if r["set"] == s and r["method"] == method]
        times = [r["wall_time"] for r in mine if r["status"] == "solved"]
        e2e = [r["end_to_end_time"] for r in mine if r["status"] == "solved" and r.get("end_to_end_time") is not None]
        theirs = paper.get((s, "lama"))
        if not times or not theirs or theirs["fr"] != 0:
            continue
        ratio = statistics.fmean(times) / theirs["wpt"]
        if method == FACTOR_METHOD:
            ratios.append(ratio)
        e2e_mean = f"{statistics.fmean(e2e):.2f}" if e2e else "–"
        out.append(f"| {s} | {NAMES.get(method, method)} | {len(mine)} | {len(times)} | {statistics.fmean(times):.2f} | "
                   f"{statistics.median(times):.2f} | {e2e_mean} | {theirs['wpt']:.2f} | {ratio:.2f} |")
    if not ratios:
        sys.exit(f"speed_ratio: no set with solved {FACTOR_METHOD} runs and a paper LAMA row at FR 0")
    scale = math.exp(statistics.fmean(math.log(r) for r in ratios))
    out.append(f"\nMachine factor (plain Fast Downward lama-first here against the paper's LAMA, geometric mean of "
               f"the sets' ratios; `make eval BUDGET_SCALE=...` puts budgets on the paper's footing): **{scale:.2f}**")
    print("\n".join(out))
    if factor_path:
        record = {"factor": round(scale, 3), "planner": FACTOR_METHOD, "rows": rows_path,
                  "sets": sorted({r["set"] for r in rows}), "measured": time.strftime("%Y-%m-%d")}
        with open(factor_path + ".tmp", "w") as f:
            f.write(json.dumps(record, sort_keys=True) + "\n")
        os.replace(factor_path + ".tmp", factor_path)


if __name__ == "__main__":
    main(*sys.argv[1:4])

#!/usr/bin/env python3
"""The scorer-levers table: coverage (from `coverage`'s JSON lines) and validation FR (from `make val-fr` reports)
side by side, one row per lever; the hard column keeps the validation problems that full-problem LAMA
(`plan3r --method lama`, in val-fr/<any lever>/lama/) did not solve within the budget.

    .venv/bin/python bench/levers_table.py --coverage results/mazenamo-coverage.jsonl --levers runs/mazenamo-levers \\
        --budget 5 --describe base="our 8x8, lama-first labels, K=3, H=16, pw 10" > results/mazenamo-levers.md
"""

import argparse
import json
import sys
from pathlib import Path

from iflax_tools.tools.tables import machine_caption


def val_fr(folder: Path, budget: float, hard: set) -> tuple:
    """Return (FR over all reports, FR over the hard ones, count) of a folder of plan3r reports, or None."""
    reports = [json.loads(p.read_text()) for p in sorted(folder.glob("*.json"))]
    if not reports:
        return None
    ok = {Path(r["problem"]).stem: r.get("status") == "solved" and float(r.get("wall_time", 1e9)) <= budget
          for r in reports}
    hard_ok = [v for k, v in ok.items() if k in hard]
    fr_hard = 1 - sum(hard_ok) / len(hard_ok) if hard_ok else None
    return 1 - sum(ok.values()) / len(ok), fr_hard, len(ok)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--coverage", required=True)
    ap.add_argument("--levers", required=True, help="the levers' run folder (val-fr/<lever>/<method>/, lama/)")
    ap.add_argument("--budget", type=float, default=5.0, help="budget of --levers/val-fr (seconds)")
    ap.add_argument("--also", action="append", default=[],
                    help="FOLDER:BUDGET: another val-fr folder under --levers (e.g. val-fr-2.5s:2.5), FR columns of its own")
    ap.add_argument("--methods", default="iflax flax")
    ap.add_argument("--describe", action="append", default=[], help="LEVER=what it changes")
    ap.add_argument("--machine", help="the machine factor `make calibrate` wrote, stated above the table")
    args = ap.parse_args()
    described = dict(d.split("=", 1) for d in args.describe)
    root = Path(args.levers)
    models = [json.loads(x) for x in Path(args.coverage).read_text().splitlines()]
    problems = {Path(r["problem"]).stem for r in models[0]["problems"]}
    runs = [("val-fr", args.budget)] + [(f, float(b)) for f, b in (a.rsplit(":", 1) for a in args.also)]
    hard = {}
    for folder, budget in runs:
        lama = {p.stem: json.loads(p.read_text()) for p in root.glob(f"{folder}/*/lama/*.json") if p.stem in problems}
        hard[folder] = {k for k, r in lama.items() if not (r.get("status") == "solved" and r["wall_time"] <= budget)}
    methods = args.methods.split()
    head = ["lever", "change", "admitted / oracle (median)", "(mean)", "≤ 2×", "full set", "R / P at q=0.53"]
    for folder, budget in runs:
        head += [f"val FR {m} {budget:g} s" for m in methods]
        head += [f"val-hard FR {m} {budget:g} s ({len(hard[folder])})" for m in methods]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for m in models:
        s, name = m["summary"], m["model"]
        cells = [name, described.get(name, ""), f'{s["ratio_median"]:.2f}', f'{s["ratio_mean"]:.2f}',
                 f'{s["within_2"]:.2f}', f'{s["full_share"]:.2f}',
                 f'{s["grid"][4]["recall"]:.2f} / {s["grid"][4]["precision"]:.2f}']
        for folder, budget in runs:
            frs = [val_fr(root / folder / name / meth, budget, hard[folder]) for meth in methods]
            cells += [f"{fr[0]:.2f} ({fr[2]})" if fr else "–" for fr in frs]
            cells += [f"{fr[1]:.2f}" if fr and fr[1] is not None else "–" for fr in frs]
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    lines.append(f"Validation: {len(problems)} problems; full-problem LAMA fails "
                 + ", ".join(f"{len(hard[f])} within {b:g} s" for f, b in runs) + " (`val-hard`).")
    sys.stdout.write(machine_caption(args.machine) + "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()

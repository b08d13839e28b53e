"""Speed of the upper level: `pddl2graph` and `score` on a large MazeNamo problem, and torch's share of `score`.

A script, not a test: `python bench/bench_upper.py [--size 15] [--repeat 3]` prints a Markdown table.
It draws an n x n maze with `gen-maze --no-check` and also times the largest published 10x10 problem
when ../shared is present.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BIN = ROOT / "bin"
SHARED = Path(os.environ.get("IFLAX_SHARED", ROOT.parent / "shared")) / "benchmarks" / "flax"


def maze_domain() -> Path:
    """Return our MazeNamo domain file."""
    return ROOT / "domains" / "mazenamo" / "domain.pddl"


def generate_maze(n: int, seed: int = 0) -> str:
    """Return an n x n MazeNamo problem drawn by gen-maze (no planner check: only its size matters here)."""
    proc = subprocess.run([BIN / "gen-maze", "--size", str(n), "--seed", str(seed), "--no-check"],
                          capture_output=True, text=True, check=True)
    return proc.stdout


def timed(cmd, stdin=None) -> tuple:
    """Return (seconds, stdout) of one subprocess run; raise when it fails."""
    start = time.perf_counter()
    proc = subprocess.run(cmd, input=stdin, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if proc.returncode != 0:
        raise SystemExit(f"bench: {' '.join(map(str, cmd))} failed: {proc.stderr.strip()}")
    return seconds, proc.stdout


def median_run(cmd, repeat, stdin=None) -> tuple:
    """Return (median seconds, last stdout) over ``repeat`` runs."""
    times, out = [], ""
    for _ in range(repeat):
        t, out = timed(cmd, stdin)
        times.append(t)
    return statistics.median(times), out


def score_with_torch_share(model: Path, graph: str, repeat: int) -> tuple:
    """Return median (seconds of a `score` call, seconds of it spent importing torch), from -X importtime."""
    cmd = [sys.executable, "-X", "importtime", "-m", "iflax_tools.tools", "score", "-m", str(model)]
    walls, torch_s = [], []
    for _ in range(repeat):
        start = time.perf_counter()
        proc = subprocess.run(cmd, input=graph, capture_output=True, text=True, cwd=ROOT)
        walls.append(time.perf_counter() - start)
        if proc.returncode != 0:
            raise SystemExit(f"bench: score failed: {proc.stderr.strip().splitlines()[-1]}")
        found = re.findall(r"import time:\s+\d+ \|\s+(\d+) \|\s+torch$", proc.stderr, re.MULTILINE)
        torch_s.append(max(map(int, found)) / 1e6 if found else 0.0)
    return statistics.median(walls), statistics.median(torch_s)


def bench_problem(label: str, problem: Path, domain: Path, model: Path, repeat: int) -> str:
    """Return one Markdown table row for a problem."""
    g_s, graph = median_run([BIN / "pddl2graph", "--domain", domain, problem], repeat)
    s_s, _ = median_run([BIN / "score", "-m", model], repeat, stdin=graph)
    traced_s, torch_s = score_with_torch_share(model, graph, repeat)
    rec = json.loads(graph)
    return (f"| {label} | {len(rec['objects'])} | {len(rec['senders'])} | {g_s:.2f} | {s_s:.2f} "
            f"| {torch_s:.2f} | {100 * torch_s / traced_s:.0f}% |")


def main() -> None:
    """Print the upper-level speed table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=15, help="side of the generated maze")
    parser.add_argument("--repeat", type=int, default=3, help="runs per measurement (median)")
    args = parser.parse_args()
    domain = maze_domain()
    if not domain.is_file():
        raise SystemExit("bench: no MazeNamo domain (domains/mazenamo/domain.pddl or ../shared)")
    with tempfile.TemporaryDirectory(prefix="bench-upper-") as tmp:
        tmp = Path(tmp)
        problem = tmp / f"maze{args.size}.pddl"
        problem.write_text(generate_maze(args.size))
        model = tmp / "m.npz"
        timed([BIN / "score", "--init", "--domain", domain, "-o", model])
        rows = [bench_problem(f"generated {args.size}x{args.size}", problem, domain, model, args.repeat)]
        published = sorted((SHARED / "train" / "mazenamo" / "10x10_train").glob("*.pddl"),
                           key=lambda p: p.stat().st_size)
        if published:
            rows.append(bench_problem(f"published 10x10 ({published[-1].name})", published[-1], domain, model,
                                      args.repeat))
    print(f"Upper level, median of {args.repeat} runs (wall seconds of the whole tool call; torch import measured "
          "inside a score call with -X importtime):\n")
    print("| problem | objects | edges | pddl2graph s | score s | import torch s | torch share of score |")
    print("|---|---|---|---|---|---|---|")
    print("\n".join(rows))


if __name__ == "__main__":
    main()

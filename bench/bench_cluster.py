"""One bilevel epoch's planning two ways, side by side on this machine: `make -j2` (one plan3r process per task,
as `make epoch` runs) and `make CLUSTER=local` (one plan3r batch on a Ray instance started here with JOBS=2 CPUs).

The timed step is the Makefile's own `$(E)/labels.jsonl`: every training task planned in train mode with
TRAIN_BUDGET, then `label`. Both arms start from the same scores (the shipped model on the training set, computed
once) and run in the order make, cluster, cluster, make (for --reps 2), so drift on this shared machine falls on
both. The cluster arm's times include starting and stopping Ray. Prints a Markdown report on stdout.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TRAIN = ROOT / "data" / "mazenamo" / "train"
MODEL = ROOT / "data" / "models" / "mazenamo.npz"


def make(*args) -> float:
    """Run make in the project root; return its wall seconds (a failure stops the benchmark)."""
    start = time.monotonic()
    res = subprocess.run(["make", "--no-print-directory", *args], cwd=ROOT, capture_output=True, text=True)
    if res.returncode != 0:
        sys.exit(f"bench_cluster: make {' '.join(args)} failed:\n{res.stderr[-2000:]}")
    return time.monotonic() - start


def prepare(run: Path, source: Path) -> None:
    """Make ``run`` an epoch-01 ready to plan: the graphs, the model and the scores of ``source``, newest last."""
    (run / "epoch-01").mkdir(parents=True)
    shutil.copy(source / "graphs.jsonl", run / "graphs.jsonl")
    shutil.copy(source / "init.npz", run / "init.npz")
    shutil.copytree(source / "epoch-01" / "scores", run / "epoch-01" / "scores")
    shutil.copy(source / "epoch-01" / "scores.jsonl", run / "epoch-01" / "scores.jsonl")
    later = time.time() + 1
    for path in [run / "epoch-01" / "scores.jsonl", *(run / "epoch-01" / "scores").iterdir()]:
        os.utime(path, (later, later))


def solved(run: Path) -> int:
    reports = (run / "epoch-01" / "reports").glob("*.json")
    return sum(json.loads(p.read_text())["status"] == "solved" for p in reports)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=200, help="training tasks (200: the whole epoch)")
    parser.add_argument("--reps", type=int, default=2, help="runs of each arm")
    parser.add_argument("--budget", type=float, default=10.0, help="TRAIN_BUDGET (the MazeNamo epoch's: 10 s)")
    args = parser.parse_args()
    tasks = sorted((p.stem for p in TRAIN.glob("*.pddl")), key=lambda s: int(s.rsplit("_", 1)[1]))[: args.count]
    common = [f"TRAIN_TASKS={' '.join(tasks)}", f"TRAIN_BUDGET={args.budget:g}", "JOBS=2", "EPOCH=01"]
    with tempfile.TemporaryDirectory(prefix="bench-cluster-") as tmp:
        source = Path(tmp) / "source"
        source.mkdir()
        shutil.copy(MODEL, source / "init.npz")
        make(f"RUN={source}", *common, f"{source}/graphs.jsonl")
        make(f"RUN={source}", *common, f"{source}/epoch-01/scores.jsonl")
        order = (["make", "cluster", "cluster", "make"] * args.reps)[: 2 * args.reps]
        times: dict = {"make": [], "cluster": []}
        counts: dict = {"make": [], "cluster": []}
        for i, arm in enumerate(order):
            run = Path(tmp) / f"{arm}-{i}"
            prepare(run, source)
            extra = ["-j2"] if arm == "make" else ["CLUSTER=local"]
            times[arm].append(make(f"RUN={run}", *common, *extra, f"{run}/epoch-01/labels.jsonl"))
            counts[arm].append(solved(run))
            print(f"bench_cluster: {arm} {times[arm][-1]:.1f} s, {counts[arm][-1]} solved", file=sys.stderr)
    med = {arm: statistics.median(t) for arm, t in times.items()}
    print("# One epoch's planning: make -j2 vs make CLUSTER=local (Ray, 2 CPUs)\n")
    print(f"{len(tasks)} MazeNamo training tasks (data/mazenamo/train), plan3r --mode train --budget {args.budget:g},")
    print("scores of the shipped model; the timed step is `make $(E)/labels.jsonl` (planning + label), wall seconds;")
    print(f"arms run in the order {', '.join(order)} on this 2-core machine, one after the other.\n")
    print("| arm | runs (s) | median (s) | solved |")
    print("|---|---|---|---|")
    labels = {"make": "`make -j2` (a plan3r process per task)", "cluster": "`make CLUSTER=local JOBS=2` (one batch on Ray)"}
    for arm in ("make", "cluster"):
        runs = ", ".join(f"{t:.1f}" for t in times[arm])
        print(f"| {labels[arm]} | {runs} | {med[arm]:.1f} | {', '.join(map(str, counts[arm]))} of {len(tasks)} |")
    ratio = med["cluster"] / med["make"]
    print(f"\nCluster / make: **{ratio:.2f}×** (target ≤ 1.10×: the engine's overhead "
          f"{'within' if ratio <= 1.10 else 'over'} it).")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Our own grounder against the translator (the ground and warm engines), side by side in one run (a benchmark,
not a test).

The corpus: the sub-tasks that expansion plans on published dev problems, scored by the shipped model of their
domain: per problem the threshold schedule's steps up to the first one the warm engine solves (at most
--steps), each planned by both engines, in alternating order so that machine load hits both alike. Sets:
MazeNamo 10x10, 12x12, 15x15 (hard), SokoMindPlus 15x15 and 20x20, LogisticsPlus, each with its evaluation
budget per call. Plus the frozen 126-object sub-task of 15x15 hard problem 51 (bench/corpus/), --repeat
times, and on it the translator's options (judged by the search time that follows too).

Per call: verdict, wall time, translate (grounding) time, search time, grounded size. Rows go to
bench/results/ground.jsonl as they are measured; a rerun skips what is there (delete it to measure afresh).
--refuter NAME adds a pass over the corpus's searched sub-tasks (--refuter-on: which kinds): the ground engine
with that refuter beside its search (`--refute NAME`), alternating with the ground engine alone again (except where
that one ran out of the budget in the first pass: it cannot end sooner). The Markdown report goes to stdout.

    .venv/bin/python bench/bench_ground.py [--count 3] [--steps 12] [--repeat 3] [--refuter blind]
"""

import argparse
import json
import os
import statistics
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
SHARED = Path(os.environ.get("IFLAX_SHARED", ROOT.parent / "shared"))
RELEASE = SHARED / "benchmarks" / "flax"
SETS = (("mazenamo", "10x10_hard", 5), ("mazenamo", "12x12_hard", 20), ("mazenamo", "15x15_hard", 40),
        ("sokomindplus", "test_15x15", 10), ("sokomindplus", "test_20x20", 60), ("difficultlogistics", "test", 30))
DOMAIN_DIR = {"mazenamo": "mazenamo", "sokomindplus": "sokomindplus", "difficultlogistics": "logisticsplus"}
ENGINES = ("warm", "ground")
FROZEN = ROOT / "bench" / "corpus" / "mazenamo-15x15_hard-51-126.json"
# The translator's options measured on the frozen sub-task (the warm engine, the translator otherwise unchanged).
TRANSLATE_OPTIONS = {"default": (), "skip reordering": ("--skip-variable-reordering",),
                     "keep unimportant variables": ("--keep-unimportant-variables",),
                     "no invariants": ("--invariant-generation-max-candidates", "0")}

from iflax_tools import api, planner, warm_engine  # noqa: E402
from iflax_tools.expansion import threshold_schedule  # noqa: E402
from iflax_tools.fd_output import REFUTERS, Configuration  # noqa: E402


def call(task, sub, budget: float, engine: str, config=None) -> dict:
    """Return one planner call's verdict, wall time, time split and grounded size: a call from scratch (no fixpoint
    continued from the previous call's: bench_incremental.py measures that)."""
    with warm_engine.from_scratch():
        result = planner.plan(task.domain.path, sub, budget, engine=engine, config=config)
    return {"status": result.status, "proof": result.proof, "wall": round(result.wall_time, 4),
            "evaluated": result.evaluated, **result.split()}


def measure(problem: Path, domain: str, budget: float, steps: int) -> dict:
    task = api.load(problem, ROOT / "domains" / DOMAIN_DIR[domain] / "domain.pddl")
    scores = api.score(task)
    calls = []
    for k, (_, objs) in enumerate(threshold_schedule(scores, task.goal_objects(), task.objects)[:steps]):
        sub = task.restrict(objs)
        order = ENGINES if k % 2 == 0 else ENGINES[::-1]
        pair = {"step": k, "n_objects": len(sub.objects)}
        for engine in order:
            pair[engine] = call(task, sub, budget, engine)
        calls.append(pair)
        if pair["warm"]["status"] == "solved":
            break
    return {"set": problem.parent.name, "domain": domain, "problem": problem.name, "budget": budget, "calls": calls}


def refuter_pass(row: dict, refuter: str, kinds) -> None:
    """Add ``refuter`` (ground + that refuter) and "ground2" (ground again) to a row's searched sub-tasks of the
    given kinds (category names)."""
    domain = row["domain"]
    task = api.load(RELEASE / "test" / domain / row["set"] / row["problem"],
                    ROOT / "domains" / DOMAIN_DIR[domain] / "domain.pddl")
    steps = threshold_schedule(api.score(task), task.goal_objects(), task.objects)
    for pair in row["calls"]:
        if category(pair) not in kinds or refuter in pair:
            continue
        sub = task.restrict(steps[pair["step"]][1])
        order = (refuter, "ground2") if pair["step"] % 2 == 0 else ("ground2", refuter)
        for name in order:
            if name == refuter:
                pair[name] = call(task, sub, row["budget"], "ground", Configuration(refute=refuter))
            elif pair["ground"]["status"] != "timeout":
                pair[name] = call(task, sub, row["budget"], "ground")
    row.setdefault("refuters", []).append(refuter)


def measure_frozen(repeat: int) -> dict:
    spec = json.loads(FROZEN.read_text())
    task = api.load(RELEASE / spec["benchmark_file"], ROOT / "domains" / "mazenamo" / "domain.pddl")
    sub = task.restrict(spec["objects"])
    runs = []
    for i in range(repeat):
        run = {}
        names = list(TRANSLATE_OPTIONS) + ["ground"]
        for name in names if i % 2 == 0 else names[::-1]:
            if name == "ground":
                run[name] = call(task, sub, 120, "ground")
            else:
                run[name] = call(task, sub, 120, "warm", Configuration(translate=TRANSLATE_OPTIONS[name]))
        runs.append(run)
    return {"set": "frozen", "problem": spec["benchmark_file"], "n_objects": len(sub.objects), "runs": runs}


def resumed(path: Path) -> tuple:
    """Return the rows a benchmark measured so far (a JSONL file, its folder made) and their (set, problem) keys."""
    rows = [json.loads(ln) for ln in path.read_text().splitlines()] if path.exists() else []
    path.parent.mkdir(parents=True, exist_ok=True)
    return rows, {(r["set"], r["problem"]) for r in rows}


def first_problems(folder: Path, count: int) -> list:
    """Return a published set's first ``count`` problem files by number."""
    return sorted(folder.glob("*.pddl"), key=lambda p: int(p.stem.rsplit("_", 1)[-1]))[:count]


def category(pair: dict) -> str:
    warm = pair["warm"]
    if warm["status"] == "solved":
        return "solved"
    if warm["status"] == "unsolvable":
        return "refuted by reachability" if warm["proof"] == "reachability" else "search-refuted"
    return warm["status"]


def median(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None


def fmt(x, digits=3):
    return "–" if x is None else f"{x:.{digits}f}"


def ratio(a, b):
    return None if a is None or not b else a / b


SEARCHED = ("search-refuted", "solved", "timeout")  # the kinds of searched call (`category`)


def refuter_report(refuter: str, pairs: list, subs: list) -> list:
    """Return the report's lines on one refuter's pass (none when it was not run): per set and kind of call, the
    median wall time of the ground engine alone and with the refuter beside it, and the refuter's verdicts."""
    with_refuter = [c for c in pairs if refuter in c]
    if not with_refuter:
        return []
    out = [f"## The refuter `--refute {refuter}` beside the search, on the searched sub-tasks (median wall s)", "",
           "Ground again (`ground2`) alternating with ground + refuter in a second pass; where the ground engine "
           "had run out of the budget in the first pass it is not run again (it cannot end sooner): its wall "
           "is the budget.", "",
           "| set | warm verdict | calls | ground | ground + refuter | ratio | refuter's verdicts |",
           "|---|---|---|---|---|---|---|"]
    for domain, name, _ in SETS:
        cs = [c for r in subs if r["set"] == name and r["domain"] == domain for c in r["calls"] if refuter in c]
        for cat in SEARCHED:
            group = [c for c in cs if category(c) == cat]
            if not group:
                continue
            g = median([c.get("ground2", c["ground"])["wall"] for c in group])
            b = median([c[refuter]["wall"] for c in group])
            verdicts = ", ".join(f"{v} {sum(c[refuter]['status'] == v for c in group)}"
                                 for v in ("solved", "unsolvable", "timeout")
                                 if any(c[refuter]["status"] == v for c in group))
            out.append(f"| {domain} {name} | {cat} | {len(group)} | {fmt(g)} | {fmt(b)} | {fmt(ratio(b, g), 2)} | "
                       f"{verdicts} |")
    wrong = [c for c in with_refuter if {c[refuter]["status"], c["warm"]["status"]} == {"solved", "unsolvable"}]
    return out + ["", f"Verdicts against the warm engine's: {len(wrong)} contradict (solved vs unsolvable) of "
                      f"{len(with_refuter)}.", ""]


def report(rows: list) -> str:
    out = ["# Our own grounder vs FD's translator (the ground and warm engines)", "",
           "Measured side by side in one run on this machine (2 cores), the engines alternating per sub-task. "
           "Wall: the whole planner call (fork, grounding or translation, the search binary). Ratios: ground / warm, "
           "of medians.", ""]
    subs = [r for r in rows if r["set"] != "frozen"]
    out += ["## One sub-task call, by the warm engine's verdict (median wall s)", "",
            "| set | verdict | calls | warm | ground | ground / warm | translate warm | ground's grounding | ratio |",
            "|---|---|---|---|---|---|---|---|---|"]
    pooled = {}
    for domain, name, _ in SETS:
        pairs = [c for r in subs if r["set"] == name and r["domain"] == domain for c in r["calls"]]
        for cat in ("refuted by reachability", "search-refuted", "solved"):
            cs = [c for c in pairs if category(c) == cat]
            pooled.setdefault(cat, []).extend(cs)
            if not cs:
                continue
            w, g = median([c["warm"]["wall"] for c in cs]), median([c["ground"]["wall"] for c in cs])
            tw = median([c["warm"]["translate_time"] for c in cs])
            tg = median([c["ground"]["translate_time"] for c in cs])
            out.append(f"| {domain} {name} | {cat} | {len(cs)} | {fmt(w)} | {fmt(g)} | {fmt(ratio(g, w), 2)} | "
                       f"{fmt(tw)} | {fmt(tg)} | {fmt(ratio(tg, tw), 2)} |")
    for cat, cs in pooled.items():
        if cs:
            w, g = median([c["warm"]["wall"] for c in cs]), median([c["ground"]["wall"] for c in cs])
            tw = median([c["warm"]["translate_time"] for c in cs])
            tg = median([c["ground"]["translate_time"] for c in cs])
            out.append(f"| *all sets* | {cat} | {len(cs)} | {fmt(w)} | {fmt(g)} | {fmt(ratio(g, w), 2)} | "
                       f"{fmt(tw)} | {fmt(tg)} | {fmt(ratio(tg, tw), 2)} |")
    pairs = [c for r in subs for c in r["calls"]]
    decided = [c for c in pairs if {c["warm"]["status"], c["ground"]["status"]} <= {"solved", "unsolvable"}]
    agree = sum(c["warm"]["status"] == c["ground"]["status"] for c in decided)
    fallback = sum(c["ground"]["grounder"] == "translator" for c in pairs)
    out += ["", f"Verdicts agree on {agree} of {len(decided)} sub-tasks that both engines decided "
                f"({len(pairs)} calls; {fallback} ground calls fell back to the translator).", ""]
    big = [c for c in pairs if c["n_objects"] > 100 and c["warm"]["translate_time"] and c["ground"]["translate_time"]]
    if big:
        ratios = [c["ground"]["translate_time"] / c["warm"]["translate_time"] for c in big]
        out += [f"Sub-tasks over 100 objects that both grounded ({len(big)}): grounding takes a median "
                f"{fmt(median(ratios), 3)} of the translator's time (max {max(ratios):.3f}); translator median "
                f"{fmt(median([c['warm']['translate_time'] for c in big]), 2)} s, ours "
                f"{fmt(median([c['ground']['translate_time'] for c in big]), 2)} s.", ""]
    searched = [c for c in decided if c["warm"]["proof"] is None and c["ground"]["search_time"] is not None
                and c["warm"]["search_time"] is not None]
    if searched:
        out += [f"Search time after each (searched sub-tasks, {len(searched)}): median ground / warm "
                f"{fmt(median([ratio(c['ground']['search_time'], c['warm']['search_time']) for c in searched]), 2)}; "
                f"evaluated states equal on {sum(c['ground']['evaluated'] == c['warm']['evaluated'] for c in searched)}.",
                ""]
    for refuter in REFUTERS:
        out += refuter_report(refuter, pairs, subs)
    for r in rows:
        if r["set"] != "frozen":
            continue
        out += [f"## The frozen {r['n_objects']}-object sub-task ({r['problem']}), {len(r['runs'])} runs, medians", "",
                "| engine | verdict | wall (s) | grounding / translation (s) | search (s) | operators | variables |",
                "|---|---|---|---|---|---|---|"]
        for name in list(TRANSLATE_OPTIONS) + ["ground"]:
            runs = [run[name] for run in r["runs"]]
            label = "ground (our grounder)" if name == "ground" else f"warm, translator {name}"
            out.append(f"| {label} | {runs[0]['status']} | {fmt(median([x['wall'] for x in runs]), 2)} | "
                       f"{fmt(median([x['translate_time'] for x in runs]), 2)} | "
                       f"{fmt(median([x['search_time'] for x in runs]), 2)} | {runs[0]['operators']} | "
                       f"{runs[0]['variables']} |")
        out.append("")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=3, help="problems per set")
    ap.add_argument("--steps", type=int, default=12, help="threshold-schedule steps per problem, at most")
    ap.add_argument("--repeat", type=int, default=3, help="runs of the frozen sub-task")
    ap.add_argument("--rows", type=Path, default=ROOT / "bench" / "results" / "ground.jsonl")
    ap.add_argument("--refuter", choices=list(REFUTERS), default=None,
                    help="a pass over the measured rows with this refuter beside the ground engine's search")
    ap.add_argument("--refuter-on", nargs="+", default=list(SEARCHED), choices=SEARCHED,
                    help="the kinds of call the refuter pass plans")
    args = ap.parse_args()
    if not RELEASE.is_dir():
        print(f"bench: {RELEASE} is absent: nothing to measure", file=sys.stderr)
        return
    rows, done = resumed(args.rows)

    def keep(row):
        rows.append(row)
        with open(args.rows, "a") as f:
            f.write(json.dumps(row) + "\n")

    if ("frozen", json.loads(FROZEN.read_text())["benchmark_file"]) not in done:
        keep(measure_frozen(args.repeat))
        print("bench: the frozen sub-task measured", file=sys.stderr)
    for domain, name, budget in SETS:
        for problem in first_problems(RELEASE / "test" / domain / name, args.count):
            if (name, problem.name) in done:
                continue
            row = measure(problem, domain, budget, args.steps)
            keep(row)
            print(f"bench: {domain}/{name}/{problem.name}: {len(row['calls'])} sub-tasks", file=sys.stderr)
    if args.refuter:
        for row in rows:
            if row["set"] != "frozen" and args.refuter not in row.get("refuters", ()):
                refuter_pass(row, args.refuter, args.refuter_on)
                args.rows.write_text("".join(json.dumps(r) + "\n" for r in rows))  # rewritten whole, row by row
                print(f"bench: refuter pass {row['domain']}/{row['set']}/{row['problem']}", file=sys.stderr)
    sys.stdout.write(report(rows))


if __name__ == "__main__":
    main()

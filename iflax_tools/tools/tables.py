"""`tables`: render result rows (from collect-results) as the paper's Markdown tables."""

import json
import statistics
from pathlib import Path

import click

from ..cli import emit, read_records, tool, version_option
from ..metrics import STAGES, summarize

# Display names of the methods, in the paper's column order; unknown labels follow, as written.
METHOD_NAMES = {
    "lama-fd": "FD lama-first", "lama": "LAMA", "ploi": "PLOI", "flax": "Flax", "flax3r": "Flax3R", "iflax-no3r": "iFlax w/o 3R",
    "iflax": "iFlax", "iflax-no3r-bind": "iFlax w/o 3R (binding-trained, Flax planner)",
    "iflax-bind": "iFlax (binding-trained scorer)", "iflax-10s": "iFlax (10 s-trained scorer)",
    **{f"iflax-RR{i}": f"iFlax (RR{i})" for i in range(1, 6)},
    "iflax-zeroshot": "iFlax (MazeNamo model, zero-shot)", "iflax-untrained": "iFlax (untrained model)",
    "iflax-trained": "iFlax (containers model, bilevel)",
    "iflax-warm": "iFlax, FD's translator, no refuter",
    "iflax-inferred": "iFlax, inferred rules", "flax3r-inferred": "Flax3R, inferred rules",
    "iflax-hand-written": "iFlax, hand-written rules",
    "iflax-bind-warm": "iFlax (binding-trained), FD's translator, no refuter",
}


def machine_factor(path) -> str:
    """Return the machine factor that `make calibrate` wrote to ``path`` (JSON with "factor") as the text a caption
    quotes, or "not measured" when there is no such file."""
    if not path or not Path(path).is_file():
        return "not measured (`make calibrate`)"
    record = json.loads(Path(path).read_text())
    return f"{record['factor']:.2f} (`make calibrate`, {record.get('measured', 'undated')})"


def machine_caption(path) -> str:
    """Return the sentence above a results table that states the machine factor in ``path``; "" without a path."""
    if not path:
        return ""
    return (f"Machine factor {machine_factor(path)}: plain Fast Downward lama-first's time on this machine over the "
            f"paper's LAMA's, on the published easy mazes.\n\n")


def _fmt(value, digits=3):
    return "–" if value is None else f"{value:.{digits}f}"


def _cell(summaries, key, digits=3):
    """Return one metric over the seeds' summaries: the value, or mean ± sample SD when there are several."""
    values = [st[key] for st in summaries if st.get(key) is not None]
    if not values:
        return "–"
    if len(values) == 1:
        return _fmt(values[0], digits)
    return f"{statistics.fmean(values):.{digits}f} ± {statistics.stdev(values):.{digits}f}"


def _short(summaries, n: int) -> str:
    """Return " (k of n)" where a seed's summary holds only k of the n tasks (a run still going on), else ""."""
    k = min((st["tasks"] for st in summaries), default=n)
    return f" ({k} of {n})" if k < n else ""


def _grouped(rows):
    """Return the sets and methods in table order, and the rows of each (set, method, seed)."""
    sets, methods, groups = [], [], {}
    for r in rows:
        if r["set"] not in sets:
            sets.append(r["set"])
        if r["method"] not in methods:
            methods.append(r["method"])
        groups.setdefault((r["set"], r["method"]), {}).setdefault(r.get("seed", 0), []).append(r)
    order = list(METHOD_NAMES)
    methods.sort(key=lambda m: (order.index(m) if m in order else len(order), m))
    return sets, methods, groups


def render_tables(rows: list) -> str:
    """Return Markdown tables: FR/WPT/end-to-end time per set and method (mean ± SD over scorer seeds), OSR/SSP,
    and which stage solved each task."""
    sets, methods, groups = _grouped(rows)
    stats = _seed_stats(groups)
    seeds = {m: max(len(by_seed) for (s, mm), by_seed in groups.items() if mm == m) for m in methods}
    names = [METHOD_NAMES.get(m, m) + (f" ({seeds[m]} seeds)" if seeds[m] > 1 else "") for m in methods]
    out = ["### Failure rate (FR), weighted planning time (WPT: plan3r's wall time with the task's share of scoring, "
           "a failure counting the budget) and end-to-end time (E2E)", "",
           "E2E is the mean wall time of one problem through `pddl2graph | score | plan3r` (LAMA: `plan3r` on the "
           "problem), process starts and model loading included. With several scorer seeds: mean ± SD over seeds.", "",
           "| Set | Budget (s) | n | " + " | ".join(f"{n} FR | {n} WPT (s) | {n} E2E (s)" for n in names) + " |",
           "|---|---|---|" + "---|---|---|" * len(methods)]
    for s in sets:
        first = next(stats[(s, m)][0] for m in methods if (s, m) in stats)
        n_set = max(st["tasks"] for m in methods for st in stats.get((s, m), []))
        cells = []
        for m in methods:
            st = stats.get((s, m), [])
            cells += [_cell(st, "failure_rate") + _short(st, n_set), _cell(st, "wpt", 2), _cell(st, "end_to_end", 2)]
        budget = "–" if first["budget"] is None else f"{first['budget']:g}"
        out.append(f"| {s} | {budget} | {n_set} | " + " | ".join(cells) + " |")
    pooled = {m: _pooled(groups, sets, m) for m in methods}
    avg = []
    for m in methods:
        per = [stats[(s, m)] for s in sets if (s, m) in stats]
        fr = [statistics.fmean(st["failure_rate"] for st in seed_stats) for seed_stats in per]
        pct = [statistics.fmean(st["wpt_pct"] for st in seed_stats) for seed_stats in per]
        avg += [_fmt(statistics.fmean(fr)), f"{statistics.fmean(pct):.2f} %", ""]
    out.append("| *Average over sets* | | | " + " | ".join(avg) + " |")
    n_all = max(p[0]["tasks"] for p, _ in pooled.values())
    cells = []
    for m in methods:
        summaries, left_out = pooled[m]
        note = f" (seeds with every set: {len(summaries)} of {len(summaries) + left_out})" if left_out else ""
        cells.append(f"{_cell(summaries, 'failure_rate')}{_short(summaries, n_all)}{note} | "
                     f"{_cell(summaries, 'wpt', 2)} | {_cell(summaries, 'end_to_end', 2)}")
    out.append(f"| *All tasks pooled* | | {n_all} | " + " | ".join(cells) + " |")
    out += ["", "### Object-selection ratio (OSR, solved tasks) and SSP", "",
            "| Set | " + " | ".join(f"{n} OSR | {n} SSP" for n in names) + " |",
            "|---|" + "---|---|" * len(methods)]
    for s in sets:
        cells = []
        for m in methods:
            st = stats.get((s, m), [])
            cells += [_cell(st, "osr"), _cell(st, "ssp")]
        out.append(f"| {s} | " + " | ".join(cells) + " |")
    out += ["", "### Which stage solved each task (all sets" + (", all seeds" if max(seeds.values()) > 1 else "")
            + ")", "", "| Stage | " + " | ".join(names) + " |", "|---|" + "---|" * len(methods)]
    totals = {m: summarize([r for s in sets for g in groups.get((s, m), {}).values() for r in g]) for m in methods}
    out.append("| Total | " + " | ".join(str(totals[m]["tasks"]) for m in methods) + " |")
    for stage in STAGES:
        counts = [totals[m]["stages"][stage] for m in methods]
        if any(counts):
            label = "Unsolved" if stage == "none" else stage.capitalize()
            out.append(f"| {label} | " + " | ".join(str(c) for c in counts) + " |")
    out += _recovery_table(sets, methods, names, groups)
    return "\n".join(out) + "\n"


def _recovery_table(sets, methods, names, groups) -> list:
    """Return the lines of the recovery table (stuck tasks, rescued, rate, relaxed-plan wait, wins), all seeds
    pooled, for the methods whose rows say when expansion got stuck; none when no method's do."""
    rows_of = {(label, m): [r for s in keys for g in groups.get((s, m), {}).values() for r in g]
               for label, keys in [(s, [s]) for s in sets] + [("*All sets*", sets)] for m in methods}
    pooled = {key: summarize(rows) for key, rows in rows_of.items()}
    shown = [m for m in methods if (pooled[("*All sets*", m)].get("stuck") or 0) > 0]
    if not shown:
        return []
    out = ["", "### Recovery: stuck tasks and how many recovery rescued (all seeds pooled)", "",
           "Cell: rescued / stuck (rescue rate); wait: mean seconds from stuck to the relaxed plan (0: it was "
           "ready); wins: Repair / Restart / Rollback.", "",
           "| Set | " + " | ".join(f"{names[methods.index(m)]} rescued | wait (s) | wins" for m in shown) + " |",
           "|---|" + "---|---|---|" * len(shown)]
    for label in [*sets, "*All sets*"]:
        cells = []
        for m in shown:
            st = pooled[(label, m)]
            if not st.get("stuck"):
                cells += ["–" if st.get("stuck") is None else "0 / 0", "–", "–"]
                continue
            cells += [f"{st['rescued']} / {st['stuck']} ({st['rescue_rate']:.2f})", _fmt(st["relax_wait"], 2),
                      " / ".join(str(st["wins"][b]) for b in ("repair", "restart", "rollback"))]
        out.append(f"| {label} | " + " | ".join(cells) + " |")
    return out


def render_beside_paper(rows: list, paper: list, paper_as: dict | None = None) -> str:
    """Return a Markdown table of our FR and WPT (seed means) beside the paper's, for the sets and methods that
    both have, with the average over those sets. ``paper_as`` maps our method labels to the paper's where they
    differ (our iflax-bind is the paper's iflax)."""
    sets, methods, groups = _grouped(rows)
    paper_as = paper_as or {}
    raw = {(p["set"], p["method"]): p for p in paper}
    theirs = {(s, m): raw[(s, paper_as.get(m, m))] for s in sets for m in methods if (s, paper_as.get(m, m)) in raw}
    sets = [s for s in sets if any((s, m) in theirs for m in methods)]
    methods = [m for m in methods if any((s, m) in theirs for s in sets)]
    if not sets:
        return ""
    ours = _seed_stats(groups)
    names = [METHOD_NAMES.get(m, m) + (f" (paper: {METHOD_NAMES.get(paper_as[m], paper_as[m])})" if m in paper_as
                                       else "") for m in methods]
    mean = lambda key, k: statistics.fmean(st[k] for st in ours[key]) if key in ours else None  # noqa: E731
    out = ["### Beside the paper (ours / paper)", "",
           "| Set | " + " | ".join(f"{n} FR | {n} WPT (s)" for n in names) + " |", "|---|" + "---|---|" * len(methods)]
    for s in sets:
        cells = []
        for m in methods:
            p = theirs.get((s, m))
            cells += [f"{_fmt(mean((s, m), 'failure_rate'))} / {_fmt(p and p['fr'])}",
                      f"{_fmt(mean((s, m), 'wpt'), 2)} / {_fmt(p and p['wpt'], 2)}"]
        out.append(f"| {s} | " + " | ".join(cells) + " |")
    cells = []
    for m in methods:
        both = [s for s in sets if (s, m) in ours and (s, m) in theirs]
        if not both:
            cells += ["–", "–"]
            continue
        cells += [f"{statistics.fmean(mean((s, m), 'failure_rate') for s in both):.3f} / "
                  f"{statistics.fmean(theirs[(s, m)]['fr'] for s in both):.3f}",
                  f"{statistics.fmean(mean((s, m), 'wpt_pct') for s in both):.1f} % / "
                  f"{statistics.fmean(100 * theirs[(s, m)]['wpt'] / theirs[(s, m)]['budget'] for s in both):.1f} %"]
    out.append("| *Average over these sets* (WPT as % of budget) | " + " | ".join(cells) + " |")
    return "\n".join(out) + "\n"


def _seed_stats(groups) -> dict:
    """Return (set, method) -> one summary per scorer seed, in seed order."""
    return {key: [summarize(g) for _, g in sorted(by_seed.items())] for key, by_seed in groups.items()}


def _pooled(groups, sets, method):
    """Return one summary per seed of ``method`` over every set's tasks, for the seeds that ran every set of the
    method (a seed missing a set would pool other tasks), and how many seeds that leaves out."""
    runs = [groups[(s, method)] for s in sets if (s, method) in groups]
    seeds = set().union(*runs)
    complete = sorted(seed for seed in seeds if all(seed in by_seed for by_seed in runs))
    pooled = [summarize([r for by_seed in runs for r in by_seed[seed]]) for seed in complete]
    return pooled, len(seeds) - len(complete)


@click.command(name="tables")
@click.argument("rows_file", metavar="RESULTS", type=click.Path(allow_dash=True))
@click.option("--paper", type=click.Path(dir_okay=False, exists=True), default=None,
              help="The paper's numbers (JSON lines: set, method, fr, wpt, budget; data/paper/results.jsonl) to set "
                   "beside ours.")
@click.option("--paper-as", "paper_as", multiple=True, metavar="OURS=THEIRS",
              help="Set our method OURS beside the paper's THEIRS (e.g. iflax-bind=iflax); repeatable.")
@click.option("--machine", type=click.Path(dir_okay=False), default=None,
              help="The machine factor `make calibrate` wrote (results/machine-factor.json), stated above the tables.")
@click.option("-o", "--output", type=click.Path(dir_okay=False), default=None)
@version_option
@tool
def main(rows_file, paper, paper_as, machine, output):
    """Render RESULTS (JSON lines from collect-results) as Markdown tables."""
    aliases = dict(pair.split("=", 1) for pair in paper_as if "=" in pair)
    if len(aliases) != len(paper_as):
        raise click.BadParameter("expected OURS=THEIRS", param_hint="--paper-as")
    rows = read_records(rows_file)
    for r in rows:
        r.setdefault("budget", None)
    text = machine_caption(machine) + render_tables(rows)
    if paper:
        beside = render_beside_paper(rows, read_records(paper), aliases)
        text += "\n" + beside if beside else ""
    emit(text, output)


if __name__ == "__main__":
    main()

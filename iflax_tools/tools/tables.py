"""`tables`: render result rows (from collect-results) as the paper's Markdown tables."""

import click

from ..cli import emit, read_records, tool
from ..metrics import STAGES, summarize

# Display names of the methods, in the paper's column order; unknown labels follow, as written.
METHOD_NAMES = {
    "lama": "LAMA", "ploi": "PLOI", "flax": "Flax", "flax3r": "Flax3R", "iflax-no3r": "iFlax w/o 3R",
    "iflax": "iFlax", **{f"iflax-RR{i}": f"iFlax (RR{i})" for i in range(1, 6)},
}


def _fmt(value, digits=3):
    return "–" if value is None else f"{value:.{digits}f}"


def _grouped(rows):
    sets, methods, groups = [], [], {}
    for r in rows:
        if r["set"] not in sets:
            sets.append(r["set"])
        if r["method"] not in methods:
            methods.append(r["method"])
        groups.setdefault((r["set"], r["method"]), []).append(r)
    order = list(METHOD_NAMES)
    methods.sort(key=lambda m: (order.index(m) if m in order else len(order), m))
    return sets, methods, groups


def render_tables(rows: list) -> str:
    """Return Markdown tables: FR/WPT per set and method, OSR/SSP, and which stage solved each task."""
    sets, methods, groups = _grouped(rows)
    stats = {key: summarize(group) for key, group in groups.items()}
    names = [METHOD_NAMES.get(m, m) for m in methods]
    out = ["### Failure rate (FR) and weighted planning time (WPT)", "",
           "| Set | Budget (s) | n | " + " | ".join(f"{n} FR | {n} WPT (s)" for n in names) + " |",
           "|---|---|---|" + "---|---|" * len(methods)]
    for s in sets:
        first = next(stats[(s, m)] for m in methods if (s, m) in stats)
        cells = []
        for m in methods:
            st = stats.get((s, m))
            cells += [_fmt(st and st["failure_rate"]), _fmt(st and st["wpt"], 2)]
        out.append(f"| {s} | {_fmt(first['budget'], 0)} | {first['tasks']} | " + " | ".join(cells) + " |")
    avg = []
    for m in methods:
        per = [stats[(s, m)] for s in sets if (s, m) in stats]
        avg += [_fmt(sum(p["failure_rate"] for p in per) / len(per)),
                f"{sum(p['wpt_pct'] for p in per) / len(per):.2f} %"]
    out.append("| *Average over sets* | | | " + " | ".join(avg) + " |")
    pooled = {m: summarize([r for s in sets for r in groups.get((s, m), [])]) for m in methods}
    n_all = max(p["tasks"] for p in pooled.values())
    out.append(f"| *All tasks pooled* | | {n_all} | " + " | ".join(
        f"{_fmt(pooled[m]['failure_rate'])} | {pooled[m]['wpt']:.2f} ({pooled[m]['wpt_pct']:.1f} %)" for m in methods) + " |")
    out += ["", "### Object-selection ratio (OSR, solved tasks) and SSP", "",
            "| Set | " + " | ".join(f"{n} OSR | {n} SSP" for n in names) + " |",
            "|---|" + "---|---|" * len(methods)]
    for s in sets:
        cells = []
        for m in methods:
            st = stats.get((s, m))
            cells += [_fmt(st and st["osr"]), _fmt(st and st["ssp"])]
        out.append(f"| {s} | " + " | ".join(cells) + " |")
    out += ["", "### Which stage solved each task (all sets)", "",
            "| Stage | " + " | ".join(names) + " |", "|---|" + "---|" * len(methods)]
    totals = {m: summarize([r for s in sets for r in groups.get((s, m), [])]) for m in methods}
    out.append("| Total | " + " | ".join(str(totals[m]["tasks"]) for m in methods) + " |")
    for stage in STAGES:
        counts = [totals[m]["stages"][stage] for m in methods]
        if any(counts):
            label = "Unsolved" if stage == "none" else stage.capitalize()
            out.append(f"| {label} | " + " | ".join(str(c) for c in counts) + " |")
    return "\n".join(out) + "\n"


@click.command(name="tables")
@click.argument("rows_file", metavar="RESULTS", type=click.Path(allow_dash=True))
@click.option("-o", "--output", type=click.Path(dir_okay=False), default=None)
@tool
def main(rows_file, output):
    """Render RESULTS (JSON lines from collect-results) as Markdown tables."""
    rows = read_records(rows_file)
    for r in rows:
        r.setdefault("budget", None)
    emit(render_tables(rows), output)


if __name__ == "__main__":
    main()

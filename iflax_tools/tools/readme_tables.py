"""`readme-tables`: regenerate the result tables of a Markdown file (the README's summary) from the rows they name.

A generated table sits between two comment lines; the first says where its rows come from and how to lay them out:

    <!-- readme-tables results/mazenamo.jsonl --methods lama,flax3r,iflax --paper-domain mazenamo -->
    | method | FR, ours / paper | ... |
    <!-- end readme-tables -->

Options inside the marker: --methods (labels, in row order), --layout mean (FR and WPT as % of the budget, the mean
over the sets; the default) or sets (one FR column per set), --paper-domain (set the paper's rows of that domain
beside ours), --paper-as OURS=THEIRS, --name LABEL=TEXT (a row's name). With several scorer seeds an FR cell is
the mean ± SD over seeds. Under each table a line gives its rows' file, tasks, seeds and the machine factor.
"""

import re
import shlex
import statistics
from pathlib import Path

import click

from ..cli import emit, parse_records, read_text, tool, version_option
from ..exitcodes import BAD_INPUT, ToolError
from ..metrics import summarize
from .tables import METHOD_NAMES, machine_factor

BLOCK = re.compile(r"^<!-- readme-tables (?P<spec>.*?) -->\n(?P<body>.*?)^<!-- end readme-tables -->$", re.M | re.S)


def _spec(text: str) -> dict:
    """Return the marker's rows file and options; a ToolError on an unknown option."""
    words = shlex.split(text)
    spec = {"rows": words[0], "layout": "mean", "methods": None, "paper_domain": None, "paper_as": {}, "name": {}}
    it = iter(words[1:])
    for word in it:
        value = next(it, None)
        key = word.lstrip("-").replace("-", "_")
        if key not in spec or value is None:
            raise ToolError(f"readme-tables: bad marker option {word!r} in {text!r}", BAD_INPUT)
        if key in ("paper_as", "name"):
            spec[key].update(pair.split("=", 1) for pair in value.split(",") if "=" in pair)
        else:
            spec[key] = value.split(",") if key == "methods" else value
    if spec["layout"] not in ("mean", "sets"):
        raise ToolError(f"readme-tables: --layout is mean or sets, not {spec['layout']!r}", BAD_INPUT)
    return spec


def _by_seed(rows: list, method: str) -> dict:
    """Return seed -> set -> the method's rows."""
    out = {}
    for r in rows:
        if r["method"] == method:
            out.setdefault(r.get("seed", 0), {}).setdefault(r["set"], []).append(r)
    return out


def _mean_sd(values: list, digits: int) -> str:
    """Return a value, or mean ± sample SD when there are several."""
    if len(values) == 1:
        return f"{values[0]:.{digits}f}"
    return f"{statistics.fmean(values):.{digits}f} ± {statistics.stdev(values):.{digits}f}"


def _ours_theirs(ours: str, theirs) -> str:
    return ours if theirs is None else f"{ours} / {theirs}"


def render_block(spec: dict, rows: list, paper: list, factor: str) -> str:
    """Return the Markdown table (and its caption line) that ``spec`` asks of ``rows``."""
    methods = spec["methods"] or list(dict.fromkeys(r["method"] for r in rows))
    sets = list(dict.fromkeys(r["set"] for r in rows if r["method"] in methods))
    theirs = {(p["set"], p["method"]): p for p in paper if p.get("domain") == spec["paper_domain"]}
    per_method = {m: _by_seed(rows, m) for m in methods}
    missing = [m for m in methods if not per_method[m]]
    if missing:
        raise ToolError(f"readme-tables: no rows of {', '.join(missing)} in {spec['rows']}", BAD_INPUT)
    if spec["layout"] == "mean":
        lines = ["| method | FR, ours / paper | WPT, % of budget, ours / paper |", "|---|---|---|"]
    else:
        lines = ["| method | " + " | ".join(sets) + " |", "|---|" + "---|" * len(sets)]
    for m in methods:
        seeds = per_method[m]
        paper_rows = {s: theirs.get((s, spec["paper_as"].get(m, m))) for s in sets}
        name = spec["name"].get(m, METHOD_NAMES.get(m, m))
        if spec["layout"] == "sets":
            cells = []
            for s in sets:
                frs = [summarize(by_set[s])["failure_rate"] for by_set in seeds.values() if s in by_set]
                p = paper_rows[s]
                cells.append("–" if not frs else _ours_theirs(_mean_sd(frs, 3), p and f"{p['fr']:.3f}"))
            lines.append(f"| {name} | " + " | ".join(cells) + " |")
            continue
        shared = [s for s in sets if all(s in by_set for by_set in seeds.values())]
        if len(shared) < len(sets):  # a method still running: its mean is over fewer sets than the others'
            name += f" ({len(shared)} of {len(sets)} sets)"
        stats = [[summarize(by_set[s]) for s in shared] for by_set in seeds.values()]
        fr = _mean_sd([statistics.fmean(st["failure_rate"] for st in seed) for seed in stats], 3)
        wpt = f"{statistics.fmean(st['wpt_pct'] for seed in stats for st in seed):.1f}"
        known = [paper_rows[s] for s in shared if paper_rows[s]]
        if len(known) == len(shared):
            fr = _ours_theirs(fr, f"{statistics.fmean(p['fr'] for p in known):.3f}")
            wpt = _ours_theirs(wpt, f"{statistics.fmean(100 * p['wpt'] / p['budget'] for p in known):.1f}")
        lines.append(f"| {name} | {fr} | {wpt} |")
    tasks = sorted({len(by_set[s]) for seeds in per_method.values() for by_set in seeds.values() for s in by_set})
    seed_counts = sorted({len(seeds) for seeds in per_method.values()})
    lines.append("")
    span = str(tasks[0]) if len(tasks) == 1 else f"{tasks[0]}–{tasks[-1]}"
    lines.append(f"*`{spec['rows']}`: {len(sets)} set{'s' if len(sets) > 1 else ''}, {span} tasks a set, "
                 f"{' or '.join(map(str, seed_counts))} scorer seed{'s' if seed_counts[-1] > 1 else ''}; "
                 f"machine factor {factor}.*")
    return "\n".join(lines) + "\n"


def regenerate(text: str, root: Path, factor: str, paper: list) -> str:
    """Return ``text`` with every generated table rebuilt from the rows its marker names (paths from ``root``), the
    ``paper``'s records beside ours."""

    def rebuild(match):
        spec = _spec(match["spec"])
        rows = parse_records(read_text(root / spec["rows"]), spec["rows"])
        body = render_block(spec, rows, paper, factor)
        return f"<!-- readme-tables {match['spec']} -->\n{body}<!-- end readme-tables -->"

    return BLOCK.sub(rebuild, text)


@click.command(name="readme-tables")
@click.argument("markdown", type=click.Path(dir_okay=False, exists=True))
@click.option("--machine", type=click.Path(dir_okay=False), default="results/machine-factor.json", show_default=True,
              help="The machine factor `make calibrate` writes; quoted under every table.")
@click.option("--paper", type=click.Path(dir_okay=False), default="data/paper/results.jsonl", show_default=True,
              help="The paper's records (JSON lines), set beside ours where a marker names --paper-domain.")
@click.option("-o", "--output", type=click.Path(dir_okay=False), default=None,
              help="Write here (- for stdout); default: rewrite MARKDOWN in place.")
@version_option
@tool
def main(markdown, machine, paper, output):
    """Rebuild MARKDOWN's generated tables from the result rows their markers name (paths from the current
    directory)."""
    text = read_text(markdown)
    records = parse_records(read_text(paper), paper) if Path(paper).is_file() else []
    emit(regenerate(text, Path.cwd(), machine_factor(machine), records), output or markdown)


if __name__ == "__main__":
    main()

"""`coverage`: how many objects each model's threshold schedule admits before a known plan's objects are all in."""

import json
from html import escape

import click

from .. import coverage
from ..cli import emit, read_records, tool, version_option
from ..exitcodes import BAD_INPUT, ToolError
from ..expansion import GAMMA, Q_MAX
from ..labels import FORMAT as LABEL_FORMAT, align_mask, check_label

COLOURS = ("#c0392b", "#2c3e50", "#27ae60", "#8e44ad", "#d35400", "#16a085", "#7f8c8d", "#2980b9")
TABLE_GRID = (0, 4, 8, 12, 16)  # grid steps shown in the table: q = 0.81, 0.53, 0.35, 0.23, 0.15


def _labels(paths) -> dict:
    """Return problem -> label record from label record files (a later record of a problem wins)."""
    out = {}
    for path in paths:
        for n, rec in enumerate(read_records(path), 1):
            if rec.get("format") != LABEL_FORMAT:
                raise ToolError(f"{path} record {n}: not a label record", BAD_INPUT)
            out[rec["problem"]] = check_label(rec, f"{path} record {n}")
    return out


def _model_rows(path, labels: dict, q_max: float, gamma: float) -> tuple:
    """Return (rows, problems without a label) for one file of scored records."""
    rows, unlabelled = [], 0
    for n, rec in enumerate(read_records(path), 1):
        if "scores" not in rec or "objects" not in rec or len(rec["scores"]) != len(rec["objects"]):
            raise ToolError(f"{path} record {n}: not a scored graph record (run score)", BAD_INPUT)
        label = labels.get(rec["problem"])
        if label is None:
            unlabelled += 1
            continue
        rows.append(coverage.problem_coverage(rec, align_mask(rec, label), q_max, gamma))
    return rows, unlabelled


def _curve(xs: list, n: int, x_max: float) -> list:
    """Return the steps of 'share of problems covered by x' as (x, y) points up to x_max."""
    pts, covered = [(0.0, 0.0)], 0
    for x in sorted(xs):
        pts.append((x, covered / n))
        covered += 1
        pts.append((x, covered / n))
    pts.append((x_max, covered / n))
    return pts


def render_svg(models: list) -> str:
    """Return an SVG of two panels: share of problems covered against objects admitted (with the oracle's
    curve dashed), and against objects admitted as a multiple of the oracle."""
    w, h, pad = 380, 260, 44
    x_abs = max(r["admitted"] for _, rows in models for r in rows)
    x_rel = 6.0
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{2 * w}" height="{h + 20 + 16 * len(models)}" '
             f'font-family="sans-serif" font-size="11">']
    panels = (("objects admitted when the plan's objects are all in", x_abs, lambda r: r["admitted"]),
              ("objects admitted / oracle (plan's objects + goal)", x_rel, lambda r: r["admitted"] / r["oracle"]))
    for k, (title, x_max, value) in enumerate(panels):
        x0, iw, ih = k * w + pad, w - pad - 12, h - 60

        def xy(x, y):
            return f"{x0 + iw * min(x, x_max) / x_max:.1f},{24 + ih * (1 - y):.1f}"

        parts += [f'<text x="{k * w + w / 2}" y="14" text-anchor="middle">{escape(title)}</text>',
                  f'<rect x="{x0}" y="24" width="{iw}" height="{ih}" fill="none" stroke="#999"/>',
                  f'<text x="{x0 - 4}" y="28" text-anchor="end">1</text>',
                  f'<text x="{x0 - 4}" y="{24 + ih}" text-anchor="end">0</text>',
                  f'<text x="{x0}" y="{38 + ih}" text-anchor="middle">0</text>',
                  f'<text x="{x0 + iw}" y="{38 + ih}" text-anchor="middle">{x_max:g}</text>',
                  f'<text x="{x0 + iw / 2}" y="{52 + ih}" text-anchor="middle">share of problems covered (y)</text>']
        if k == 0:
            oracle = [r["oracle"] for r in models[0][1]]
            pts = " ".join(xy(x, y) for x, y in _curve(oracle, len(oracle), x_max))
            parts.append(f'<polyline points="{pts}" fill="none" stroke="#999" stroke-dasharray="4 3"/>')
        for i, (name, rows) in enumerate(models):
            pts = " ".join(xy(x, y) for x, y in _curve([value(r) for r in rows], len(rows), x_max))
            parts.append(f'<polyline points="{pts}" fill="none" stroke="{COLOURS[i % len(COLOURS)]}" '
                         f'stroke-width="2"/>')
    for i, (name, rows) in enumerate(models):
        parts.append(f'<text x="10" y="{h + 14 + 16 * i}" fill="{COLOURS[i % len(COLOURS)]}">■ {escape(name)} '
                     f'({len(rows)} problems)</text>')
    parts.append(f'<text x="{w + 10}" y="{h + 14}" fill="#999">- - oracle (left panel)</text>')
    parts.append("</svg>")
    return "\n".join(parts) + "\n"


def render_table(summaries: list) -> str:
    """Return the summaries as one markdown table, one row per model."""
    grid_q = [summaries[0][1]["grid"][k]["q"] for k in TABLE_GRID if k < len(summaries[0][1]["grid"])]
    head = ["model", "n", "oracle", "admitted", "admitted/oracle (median)", "(mean)", "last rank/oracle",
            "≤ 1.5×", "≤ 2×", "full set"] + [f"R / P at q={q:.2f}" for q in grid_q]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for name, s in summaries:
        cells = [name, s["problems"], f'{s["oracle_median"]:g}', f'{s["admitted_median"]:g}',
                 f'{s["ratio_median"]:.2f}', f'{s["ratio_mean"]:.2f}', f'{s["rank_ratio_median"]:.2f}',
                 f'{s["within_1_5"]:.2f}', f'{s["within_2"]:.2f}', f'{s["full_share"]:.2f}']
        cells += [f'{s["grid"][k]["recall"]:.2f} / {s["grid"][k]["precision"]:.2f}' for k in TABLE_GRID
                  if k < len(s["grid"])]
        lines.append("| " + " | ".join(map(str, cells)) + " |")
    return "\n".join(lines) + "\n"


@click.command(name="coverage")
@click.argument("scored", nargs=-1, required=True, metavar="[NAME=]SCORED...")
@click.option("--labels", "label_files", multiple=True, required=True, type=click.Path(allow_dash=True),
              help="Label records of known plans (repeatable); a problem without one is skipped.")
@click.option("--q-max", type=float, default=Q_MAX, show_default=True, help="First score threshold.")
@click.option("--gamma", type=float, default=GAMMA, show_default=True, help="Threshold decay per step.")
@click.option("--svg", type=click.Path(dir_okay=False), default=None, help="Also draw the coverage curves here.")
@click.option("--markdown", type=click.Path(dir_okay=False), default=None, help="Also write the summary table here.")
@click.option("-o", "--output", type=click.Path(dir_okay=False), default=None)
@click.option("--best", "best", multiple=True, metavar="VAR=PREFIX",
              help="With -o: print VAR=SUFFIX on stdout for the model named PREFIXSUFFIX that covers most tightly "
                   "(median, then mean admitted/oracle), e.g. --best SHIP_EPOCH=epoch- (repeatable).")
@version_option
@tool
def main(scored, label_files, q_max, gamma, svg, markdown, output, best):
    """Measure each model's scores (a file of scored records per model, named NAME=FILE) against known plans:
    one JSON line per model (summary and one row per problem) on stdout."""
    if not 0 < gamma < 1 or not 0 < q_max <= 1:
        raise ToolError("--gamma must be in (0, 1) and --q-max in (0, 1]", BAD_INPUT)
    if best and not output:
        raise ToolError("--best prints on stdout: write the coverage rows with -o FILE", BAD_INPUT)
    choices = [_best_option(b) for b in best]
    labels = _labels(label_files)
    models = []
    for item in scored:
        name, sep, path = item.rpartition("=")
        name = name if sep else path
        rows, unlabelled = _model_rows(path, labels, q_max, gamma)
        if not rows:
            raise ToolError(f"{path}: no scored problem has a label", BAD_INPUT)
        if unlabelled:
            click.echo(f"coverage: {name}: skipped {unlabelled} problem(s) without a label", err=True)
        models.append((name, rows))
    summaries = [(name, coverage.summarize(rows)) for name, rows in models]
    if svg:
        emit(render_svg(models), svg)
    if markdown:
        emit(render_table(summaries), markdown)
    # per-problem rows leave out their threshold grid (the summary averages it): 25 cells a problem is most of the file
    emit("".join(json.dumps({"model": name, "q_max": q_max, "gamma": gamma, "summary": s,
                             "problems": [{k: v for k, v in r.items() if k != "grid"} for r in rows]},
                            sort_keys=True) + "\n" for (name, rows), (_, s) in zip(models, summaries)), output)
    if choices:
        click.echo(" ".join(f"{var}={pick}" for var, pick in
                            ((var, best_model(summaries, prefix)) for var, prefix in choices) if pick is not None))


def _best_option(text: str) -> tuple:
    var, sep, prefix = text.partition("=")
    if not sep or not var or not prefix:
        raise ToolError(f"--best wants VAR=PREFIX, got {text!r}", BAD_INPUT)
    return var, prefix


def best_model(summaries: list, prefix: str) -> str | None:
    """Return the name suffix (after ``prefix``) of the model whose scores cover most tightly: the least median,
    then mean, admitted/oracle ratio; None when no model's name starts with ``prefix``."""
    named = [(s["ratio_median"], s["ratio_mean"], name) for name, s in summaries if name.startswith(prefix)]
    return min(named)[2][len(prefix):] if named else None


if __name__ == "__main__":
    main()

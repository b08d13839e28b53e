"""`curves`: validation FR, OSR and SSP per epoch, bilevel vs offline training, as one SVG (and a table).

A series is LABEL=DIR, or LABEL=DIR1,DIR2,... for several seeds of one training: the line is then the mean over
the seeds at each epoch, with the band between the lowest and the highest seed."""

import json
from html import escape
from pathlib import Path

import click

from ..cli import emit, tool, version_option
from ..exitcodes import BAD_INPUT, ToolError
from .tables import machine_caption

PANELS = (("failure_rate", "Failure rate"), ("osr", "Object-selection ratio"), ("ssp", "SSP"))
COLOURS = ("#c0392b", "#2c3e50", "#27ae60", "#8e44ad")


def _series(paths) -> list:
    points = []
    for i, path in enumerate(paths, 1):
        data = json.loads(Path(path).read_text())
        epoch = data.get("epoch")
        points.append((int(str(epoch).rsplit("-", 1)[-1]) if epoch is not None else i, data))
    return sorted(points, key=lambda p: p[0])


def _pooled(runs: list) -> list:
    """Return [(epoch, {metric: mean, metric + "_min": ..., metric + "_max": ..., "seeds": n})] over the runs'
    points (an epoch counts the seeds that have it)."""
    by_epoch: dict = {}
    for points in runs:
        for epoch, data in points:
            by_epoch.setdefault(epoch, []).append(data)
    out = []
    for epoch in sorted(by_epoch):
        row = {"seeds": len(by_epoch[epoch])}
        for key, _ in PANELS:
            values = [d[key] for d in by_epoch[epoch] if d.get(key) is not None]
            if values:
                row.update({key: sum(values) / len(values), f"{key}_min": min(values), f"{key}_max": max(values)})
        out.append((epoch, row))
    return out


def render_table(series: list) -> str:
    """Return a markdown table: one row per epoch, each series' mean (min–max over seeds) per metric."""
    epochs = sorted({e for _, _, pts in series for e, _ in pts})
    head = ["epoch"] + [f"{label} {title}" for label, _, _ in series for _, title in PANELS]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for epoch in epochs:
        cells = [str(epoch)]
        for _, _, pts in series:
            row = dict(pts).get(epoch, {})
            for key, _ in PANELS:
                if row.get(key) is None:
                    cells.append("–")
                elif row["seeds"] > 1:
                    cells.append(f"{row[key]:.3f} ({row[key + '_min']:.3f}–{row[key + '_max']:.3f})")
                else:
                    cells.append(f"{row[key]:.3f}")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def render_svg(series: list) -> str:
    """Return an SVG with one panel per metric and one polyline per (label, colour, points) series, with the
    band between the seeds' lowest and highest values where a point pools several seeds."""
    w, h, pad = 300, 220, 40
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w * len(PANELS)}" height="{h + 30}" '
             f'font-family="sans-serif" font-size="11">']
    max_epoch = max((e for _, _, pts in series for e, _ in pts), default=1)
    for k, (key, title) in enumerate(PANELS):
        x0 = k * w
        values = [d.get(key) for _, _, pts in series for _, d in pts if d.get(key) is not None]
        top = max(values + [1e-9]) * 1.1
        parts.append(f'<text x="{x0 + w / 2}" y="14" text-anchor="middle">{escape(title)}</text>')
        parts.append(f'<rect x="{x0 + pad}" y="20" width="{w - pad - 10}" height="{h - 40}" fill="none" stroke="#999"/>')
        parts.append(f'<text x="{x0 + pad - 4}" y="24" text-anchor="end">{top:.2f}</text>')
        parts.append(f'<text x="{x0 + pad - 4}" y="{h - 20}" text-anchor="end">0</text>')
        parts.append(f'<text x="{x0 + w / 2}" y="{h - 4}" text-anchor="middle">epoch (1–{max_epoch})</text>')
        def at(e, value):
            return x0 + pad + (w - pad - 10) * (e - 1) / max(max_epoch - 1, 1), 20 + (h - 40) * (1 - value / top)

        for label, colour, pts in series:
            xy = [at(e, d[key]) for e, d in pts if d.get(key) is not None]
            band = [(e, d) for e, d in pts if d.get(key) is not None and d.get("seeds", 1) > 1]
            if band:
                outline = [at(e, d[key + "_max"]) for e, d in band] + [at(e, d[key + "_min"]) for e, d in band[::-1]]
                coords = " ".join(f"{x:.1f},{y:.1f}" for x, y in outline)
                parts.append(f'<polygon points="{coords}" fill="{colour}" fill-opacity="0.15" stroke="none"/>')
            if xy:
                coords = " ".join(f"{x:.1f},{y:.1f}" for x, y in xy)
                parts.append(f'<polyline points="{coords}" fill="none" stroke="{colour}" stroke-width="2"/>')
    for i, (label, colour, _) in enumerate(series):
        parts.append(f'<text x="{10 + 160 * i}" y="{h + 22}" fill="{colour}">■ {escape(label)}</text>')
    parts.append("</svg>")
    return "\n".join(parts) + "\n"


@click.command(name="curves")
@click.argument("series", nargs=-1, metavar="LABEL=DIR[,DIR...]...")
@click.option("-o", "--output", type=click.Path(dir_okay=False), default=None)
@click.option("--markdown", type=click.Path(dir_okay=False), default=None, help="Also write the numbers as a table.")
@click.option("--machine", type=click.Path(dir_okay=False), default=None,
              help="The machine factor `make calibrate` wrote (results/machine-factor.json), stated above the table.")
@version_option
@tool
def main(series, output, markdown, machine):
    """Plot validation summaries per epoch, one line per LABEL=DIR (DIR/epoch-NN/summary.json); several DIRs,
    comma-separated, are seeds of one training: their mean, and the band from the lowest to the highest."""
    if not series:
        raise ToolError("no series given (LABEL=DIR)", BAD_INPUT)
    lines = []
    for i, item in enumerate(series):
        label, sep, folders = item.partition("=")
        runs = []
        for folder in folders.split(",") if sep else []:
            files = sorted(Path(folder).glob("epoch-*/summary.json")) if Path(folder).is_dir() else []
            if not files:
                raise ToolError(f"no epoch-*/summary.json under {folder} ({item})", BAD_INPUT)
            runs.append(_series(files))
        if not runs:
            raise ToolError(f"not LABEL=DIR[,DIR...] with existing DIRs: {item}", BAD_INPUT)
        lines.append((label, COLOURS[i % len(COLOURS)], _pooled(runs)))
    emit(render_svg(lines), output)
    if markdown:
        emit(machine_caption(machine) + render_table(lines), markdown)


if __name__ == "__main__":
    main()

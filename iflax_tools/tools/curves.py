"""`curves`: validation FR, OSR and SSP per epoch, bilevel vs offline training, as one SVG."""

import json
from html import escape
from pathlib import Path

import click

from ..cli import emit, tool, version_option
from ..exitcodes import BAD_INPUT, ToolError

PANELS = (("failure_rate", "Failure rate"), ("osr", "Object-selection ratio"), ("ssp", "SSP"))
COLOURS = ("#c0392b", "#2c3e50", "#27ae60", "#8e44ad")


def _series(paths) -> list:
    points = []
    for i, path in enumerate(paths, 1):
        data = json.loads(Path(path).read_text())
        epoch = data.get("epoch")
        points.append((int(str(epoch).rsplit("-", 1)[-1]) if epoch is not None else i, data))
    return sorted(points, key=lambda p: p[0])


def render_svg(series: list) -> str:
    """Return an SVG with one panel per metric and one polyline per (label, colour, points) series."""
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
        for label, colour, pts in series:
            xy = [(x0 + pad + (w - pad - 10) * (e - 1) / max(max_epoch - 1, 1),
                   20 + (h - 40) * (1 - d[key] / top)) for e, d in pts if d.get(key) is not None]
            if xy:
                coords = " ".join(f"{x:.1f},{y:.1f}" for x, y in xy)
                parts.append(f'<polyline points="{coords}" fill="none" stroke="{colour}" stroke-width="2"/>')
    for i, (label, colour, _) in enumerate(series):
        parts.append(f'<text x="{10 + 160 * i}" y="{h + 22}" fill="{colour}">■ {escape(label)}</text>')
    parts.append("</svg>")
    return "\n".join(parts) + "\n"


@click.command(name="curves")
@click.argument("series", nargs=-1, metavar="LABEL=DIR...")
@click.option("-o", "--output", type=click.Path(dir_okay=False), default=None)
@version_option
@tool
def main(series, output):
    """Plot validation summaries per epoch, one line per LABEL=DIR (DIR/epoch-NN/summary.json)."""
    if not series:
        raise ToolError("no series given (LABEL=DIR)", BAD_INPUT)
    lines = []
    for i, item in enumerate(series):
        label, sep, folder = item.partition("=")
        if not sep or not Path(folder).is_dir():
            raise ToolError(f"not LABEL=DIR with an existing DIR: {item}", BAD_INPUT)
        files = sorted(Path(folder).glob("epoch-*/summary.json"))
        if not files:
            raise ToolError(f"no epoch-*/summary.json under {folder}", BAD_INPUT)
        lines.append((label, COLOURS[i % len(COLOURS)], _series(files)))
    emit(render_svg(lines), output)


if __name__ == "__main__":
    main()

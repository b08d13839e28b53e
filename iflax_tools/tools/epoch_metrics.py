"""`epoch-metrics`: one JSON line that sums up a bilevel epoch directory or a folder of plan reports."""

import json
import os
from pathlib import Path

import click

from ..cli import emit, tool
from ..exitcodes import BAD_INPUT, ToolError
from ..metrics import summarize


def _load_reports(folder: Path) -> list:
    reports = []
    for path in sorted(folder.glob("*.json")):
        try:
            reports.append(json.loads(path.read_text()))
        except json.JSONDecodeError:
            raise ToolError(f"malformed report {path}", BAD_INPUT) from None
    if not reports:
        raise ToolError(f"no reports in {folder}", BAD_INPUT)
    return reports


def _mtime(path: Path):
    return path.stat().st_mtime if path.exists() else None


def epoch_timing(epoch_dir: Path) -> dict:
    """Return wall seconds spent scoring, planning and training in an epoch, read off its files' mtimes."""
    started, scored = _mtime(epoch_dir / ".started"), _mtime(epoch_dir / "scores.jsonl")
    planned = max((p.stat().st_mtime for p in (epoch_dir / "reports").glob("*.json")), default=None)
    trained = _mtime(epoch_dir / "model.npz")
    if None in (started, scored, planned, trained):
        return {}
    return {
        "time_scoring": scored - started,
        "time_planning": planned - scored,
        "time_training": trained - planned,
        "time_total": trained - started,
    }


@click.command(name="epoch-metrics")
@click.argument("epoch_dir", required=False, type=click.Path(file_okay=False, exists=True))
@click.option("--reports", "reports_dir", type=click.Path(file_okay=False, exists=True),
              help="Summarise this folder of plan reports instead of an epoch directory.")
@click.option("--budget", type=float, default=None, help="Budget for WPT (default: each report's own).")
@click.option("-o", "--output", type=click.Path(dir_okay=False), default=None)
@tool
def main(epoch_dir, reports_dir, budget, output):
    """Print one JSON metrics line for EPOCH_DIR (reports/, train-metrics.json, timings) or --reports DIR."""
    if bool(epoch_dir) == bool(reports_dir):
        raise ToolError("give either EPOCH_DIR or --reports DIR", BAD_INPUT)
    folder = Path(reports_dir) if reports_dir else Path(epoch_dir) / "reports"
    line = summarize(_load_reports(folder), budget)
    if epoch_dir:
        epoch_dir = Path(epoch_dir)
        line["epoch"] = int(epoch_dir.name.rsplit("-", 1)[-1]) if "-" in epoch_dir.name else epoch_dir.name
        train = epoch_dir / "train-metrics.json"
        if train.exists():
            line["train"] = json.loads(train.read_text())
        line.update(epoch_timing(epoch_dir))
    else:
        line["epoch"] = os.path.basename(os.path.dirname(os.path.abspath(folder)))
    emit(json.dumps(line, sort_keys=True) + "\n", output)


if __name__ == "__main__":
    main()

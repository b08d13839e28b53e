"""`epoch-metrics`: one JSON line that sums up a bilevel epoch directory or a folder of plan reports."""

import json
import os
from pathlib import Path

import click

from ..cli import emit, parse_records, tool, version_option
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


def branch_outcomes(reports: list) -> dict:
    """Return, per recovery branch, how many stuck tasks ended each way (branch -> status -> count); in train
    mode every branch runs to its end, so these are the branches' own verdicts."""
    out = {}
    for r in reports:
        for name, b in (r.get("branches") or {}).items():
            status = ("winner" if b.get("winner") else b.get("status")) or "?"
            out.setdefault(name, {})
            out[name][status] = out[name].get(status, 0) + 1
    return out


def _masks(labels_file: Path) -> dict:
    text = labels_file.read_text()  # empty where the epoch solved nothing: no labels
    return {Path(r["problem"]).stem: {o for o, m in zip(r["objects"], r["mask"]) if m}
            for r in parse_records(text, labels_file)}


def against_offline(epoch_dir: Path, reports: list, offline_dir: Path) -> dict:
    """Return how this epoch's pseudo-labels and plans compare with the offline run's (full-problem plans) on
    the tasks both solved: mean label Jaccard, and the returned plans' evaluated states beside the offline's."""
    out = {}
    ours, theirs = epoch_dir / "labels.jsonl", offline_dir / "labels.jsonl"
    if ours.exists() and theirs.exists():
        a, b = _masks(ours), _masks(theirs)
        common = sorted(set(a) & set(b))
        if common:
            out["label_jaccard"] = sum(len(a[t] & b[t]) / max(len(a[t] | b[t]), 1) for t in common) / len(common)
            out["label_positives"] = sum(len(a[t]) for t in common)
            out["offline_positives"] = sum(len(b[t]) for t in common)
    offline = {}
    for path in (offline_dir / "reports").glob("*.json"):
        r = json.loads(path.read_text())
        if r.get("status") == "solved" and r.get("evaluated") is not None:
            offline[path.stem] = r["evaluated"]
    pairs = [(r["evaluated"], offline[Path(r["problem"]).stem]) for r in reports
             if r.get("status") == "solved" and r.get("evaluated") is not None and Path(r["problem"]).stem in offline]
    if pairs:
        out["evaluated"] = sum(p for p, _ in pairs) / len(pairs)
        out["offline_evaluated"] = sum(q for _, q in pairs) / len(pairs)
    return out


@click.command(name="epoch-metrics")
@click.argument("epoch_dir", required=False, type=click.Path(file_okay=False, exists=True))
@click.option("--reports", "reports_dir", type=click.Path(file_okay=False, exists=True),
              help="Summarise this folder of plan reports instead of an epoch directory.")
@click.option("--budget", type=float, default=None, help="Budget for WPT (default: each report's own).")
@click.option("--offline", "offline_dir", type=click.Path(file_okay=False), default=None,
              help="The offline baseline's run folder (labels.jsonl, reports/): compare this epoch's labels and "
                   "plans with its full-problem ones (skipped when the folder is absent).")
@click.option("-o", "--output", type=click.Path(dir_okay=False), default=None)
@version_option
@tool
def main(epoch_dir, reports_dir, budget, offline_dir, output):
    """Print one JSON metrics line for EPOCH_DIR (reports/, train-metrics.json, timings) or --reports DIR:
    the paper's measures, how many tasks reached 3R and how each branch ended, and with --offline the label
    overlap (Jaccard) and evaluated states against the offline baseline."""
    if bool(epoch_dir) == bool(reports_dir):
        raise ToolError("give either EPOCH_DIR or --reports DIR", BAD_INPUT)
    folder = Path(reports_dir) if reports_dir else Path(epoch_dir) / "reports"
    reports = _load_reports(folder)
    line = summarize(reports, budget)
    line["branch_outcomes"] = branch_outcomes(reports)
    # In train mode every branch runs to T2's end, so a task can be planned (and labelled) past the budget.
    line["planned"] = sum(r.get("status") == "solved" for r in reports)
    if epoch_dir and offline_dir and Path(offline_dir).is_dir():
        line.update(against_offline(Path(epoch_dir), reports, Path(offline_dir)))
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
    if output and line.get("tasks"):  # the file holds the line; say its headline where a person reads
        click.echo(f"epoch-metrics: {folder}: FR {line['failure_rate']:.3f}, WPT {line['wpt']:.2f} s, "
                   f"{line['tasks']} tasks", err=True)


if __name__ == "__main__":
    main()

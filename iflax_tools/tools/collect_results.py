"""`collect-results`: flatten evaluation reports ROOT/<set>/<method>[@sN]/<task>.json into result rows (JSON lines).

A method folder `iflax@s2` holds the reports of the method `iflax` with the scorer of seed 2; a plain `iflax`
is seed 0 (and a method without a scorer, such as LAMA, has only that).

`--keep FILE` carries over the rows of an earlier collection (the committed results file) that no report under ROOT
replaces, so a checkout that evaluates some sets adds them to the record instead of dropping the others."""

import json
from pathlib import Path

import click

from ..cli import emit, read_records, tool, version_option
from ..exitcodes import BAD_INPUT, ToolError
from ..metrics import recovery_facts

ROW_FIELDS = ("status", "stage", "wall_time", "planning_time", "scoring_time", "end_to_end_time", "budget",
              "selection_ratio", "evaluated", "ssp_evaluated_necessary", "plan_length")


def _row_key(row: dict) -> tuple:
    return row["set"], row["method"], row["seed"], row["task"]


def _kept_rows(path: Path) -> list:
    """Return the rows of an earlier collection (a ToolError naming them as the rows to keep if unreadable)."""
    try:
        return read_records(str(path))
    except ToolError as err:
        raise ToolError(f"cannot read the rows to keep: {err}", err.code) from None


def _manifest_rows(manifests: Path, set_name: str) -> dict:
    path = manifests / set_name / "manifest.json"
    if not path.exists():
        return {}
    data = json.loads(path.read_text())
    return {Path(i["file"]).stem: i for i in data.get("instances", [])}


@click.command(name="collect-results")
@click.argument("root", type=click.Path(file_okay=False, exists=True))
@click.option("--manifests", type=click.Path(file_okay=False), default=None,
              help="Folder with <set>/manifest.json, to add each task's full-problem time and level.")
@click.option("--sets", default=None,
              help="Space-separated set names to collect and keep, in table order (default: all, by name).")
@click.option("--methods", default=None, help="Space-separated method labels to collect, in table order (kept rows of "
                                               "other methods stay, after them).")
@click.option("--keep", type=click.Path(dir_okay=False), default=None,
              help="Earlier rows (JSON lines) to keep where no report under ROOT replaces them; a missing file is none.")
@click.option("-o", "--output", type=click.Path(dir_okay=False), default=None)
@version_option
@tool
def main(root, manifests, sets, methods, keep, output):
    """Write one JSON line per (set, method, task) found under ROOT."""
    keep_sets = sets.split() if sets else None
    keep_methods = methods.split() if methods else None

    def wanted(set_name, method):
        return (not keep_sets or set_name in keep_sets) and (not keep_methods or method in keep_methods)

    rows = []
    for path in sorted(Path(root).glob("*/*/*.json")):
        set_name, task = path.parent.parent.name, path.stem
        method, _, seed = path.parent.name.partition("@s")
        if not wanted(set_name, method):
            continue
        try:
            report = json.loads(path.read_text())
        except json.JSONDecodeError:
            raise ToolError(f"malformed report {path}", BAD_INPUT) from None
        row = {"set": set_name, "method": method, "seed": int(seed or 0), "task": task,
               **{k: report.get(k) for k in ROW_FIELDS}, **recovery_facts(report)}
        if manifests:
            info = _manifest_rows(Path(manifests), set_name).get(task, {})
            row["full_time"] = info.get("time", info.get("full_time"))
        rows.append(row)
    if keep and Path(keep).exists():
        found = {_row_key(r) for r in rows}
        # A kept row of a set not listed goes (its set was dropped); one of a method not listed stays (another
        # run of this collection measured it).
        rows += [r for r in _kept_rows(Path(keep))
                 if _row_key(r) not in found and (not keep_sets or r["set"] in keep_sets)]
    if not rows:
        raise ToolError(f"no reports under {root}", BAD_INPUT)
    order = {m: i for i, m in enumerate(keep_methods or [])}
    set_order = {s: i for i, s in enumerate(keep_sets or [])}
    rows.sort(key=lambda r: (set_order.get(r["set"], len(set_order)) if set_order else r["set"],
                             order.get(r["method"], len(order)), r["method"], r["seed"], r["task"]))
    emit("".join(json.dumps(r, sort_keys=True) + "\n" for r in rows), output)


if __name__ == "__main__":
    main()

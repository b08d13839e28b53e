"""`label`: a plan (Fast Downward plan file or a `plan`/`plan3r` JSON report) -> one label record."""

import json
import os

import click

from .. import exitcodes
from ..cli import budget_option, check_schedule, emit, output_option, read_input, read_records, tool, version_option
from ..exitcodes import BAD_INPUT, ToolError
from ..graph import check_graph
from ..labels import REPORT_FORMAT, label_record, source_of
from ..pddl_task import load_domain, load_task, natural_key
from ..fd_output import parse_plan


def _read_plan(path):
    """Return (steps, report or None) from a plan file or a plan report."""
    text = read_input(path)
    if not text.lstrip().startswith("{"):
        return parse_plan(text), None
    try:
        report = json.loads(text)
    except json.JSONDecodeError as err:
        raise ToolError(f"{path} is neither a plan nor a JSON report: {err.msg}", BAD_INPUT) from None
    if not isinstance(report, dict) or report.get("format") != REPORT_FORMAT:
        raise ToolError(f"{path} is not an {REPORT_FORMAT}", BAD_INPUT)
    status = report.get("status")
    if status == "invalid" or report.get("valid") is False:
        raise ToolError(f"{path}: the report's plan is invalid", exitcodes.INVALID_PLAN)
    if status != "solved" or not isinstance(report.get("plan"), list):
        raise ToolError(f"{path}: the report holds no plan (status {status})", exitcodes.UNSOLVED)
    return [" ".join(str(s).split()).lower() for s in report["plan"]], report


def _graph_for(path, problem):
    records = read_records(path)
    for n, rec in enumerate(records, 1):
        check_graph(rec, f"{path} record {n}")
    if problem:
        records = [r for r in records if r["problem"] == os.path.abspath(problem)] or records
    if len(records) != 1:
        raise ToolError(f"{path} holds {len(records)} graph records for this plan; give one", BAD_INPUT)
    return records[0]


@click.command(name="label")
@click.argument("plans", metavar="PLAN_OR_REPORT...", nargs=-1, required=True, type=click.Path(allow_dash=True))
@click.option("--graph", "graph", type=click.Path(allow_dash=True, dir_okay=False), default=None,
              help="Graph record whose objects the mask covers (else the problem is loaded).")
@click.option("--problem", type=click.Path(dir_okay=False), default=None,
              help="Problem of a bare plan file (a report names its own).")
@click.option("--domain", type=click.Path(dir_okay=False), default=None,
              help="Domain file (default: the report's, else the usual lookup).")
@click.option("--source", default=None,
              help="Label source (default: from the report; 'full-lama' for a bare plan file).")
@click.option("--skip-unsolved", is_flag=True,
              help="Skip reports that hold no plan (counted on stderr) instead of failing.")
@click.option("--needed", is_flag=True,
              help="Mark only the objects the plan needs: drop each object whose removal still leaves a sub-task "
                   "with a plan valid on the full problem (one planner call per object; source gets '+needed').")
@budget_option("With --needed: wall-clock seconds per planner call (--call-limit: the old name).", default=5.0,
               old_name="--call-limit")
@output_option
@version_option
@tool
def main(plans, graph, problem, domain, source, skip_unsolved, needed, budget, output):
    """Write one label record per PLAN_OR_REPORT ('-' for stdin): objects used as action arguments get 1."""
    check_schedule(budget)
    lines, skipped = [], 0
    for plan in plans:
        try:
            lines.append(_label_line(plan, graph, problem, domain, source, budget if needed else None))
        except ToolError as err:
            if not (skip_unsolved and err.code == exitcodes.UNSOLVED):
                raise
            skipped += 1
    if skipped:
        click.echo(f"label: skipped {skipped} of {len(plans)} reports without a plan", err=True)
    emit("".join(lines), output)


def _label_line(plan, graph, problem, domain, source, call_limit=None) -> str:
    """Return the label record (one JSON line) of one plan file or report; with ``call_limit``, of the
    objects the plan needs (planner calls of that many seconds each)."""
    steps, report = _read_plan(plan)
    if report is not None:
        problem = report.get("problem") or problem
        domain = domain or report.get("domain")
        source = source or source_of(report)
    source = source or "full-lama"
    if call_limit is not None:
        if not problem or problem == "-":
            raise ToolError("--needed plans again, so it needs the problem file (a report or --problem)", BAD_INPUT)
        from ..needed import needed_plan

        steps = needed_plan(load_task(problem, domain), steps, call_limit)
        source += "+needed"
    if graph:
        rec = _graph_for(graph, problem)
        problem, objects = rec["problem"], rec["objects"]
        dom_path = domain or rec.get("domain")
        constants = load_domain(dom_path).constants if dom_path and os.path.isfile(dom_path) else {}
    elif problem and problem != "-":
        task = load_task(problem, domain)
        problem, objects, constants = task.path, sorted(task.objects, key=natural_key), task.domain.constants
    else:
        raise ToolError("a bare plan needs --graph or --problem to know the objects", BAD_INPUT)
    return json.dumps(label_record(problem, objects, steps, source, constants), sort_keys=True) + "\n"


if __name__ == "__main__":
    main()

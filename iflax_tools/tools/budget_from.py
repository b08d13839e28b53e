"""`budget-from`: a planning budget scaled from full-problem planner times (the reports of `plan`)."""

import json
import statistics

import click

from ..cli import emit, output_option, read_input, tool, version_option
from ..exitcodes import BAD_INPUT, UNSOLVED, ToolError


@click.command(name="budget-from")
@click.argument("reports", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--factor", type=float, default=3.0, show_default=True,
              help="The budget is this many times the median wall time of the solved reports.")
@click.option("--min", "low", type=float, default=1.0, show_default=True, help="The least budget (seconds).")
@click.option("--max", "high", type=float, default=60.0, show_default=True, help="The largest budget (seconds).")
@output_option
@version_option
@tool
def main(reports, factor, low, high, output):
    """Print a budget in seconds: FACTOR x the median wall time of the REPORTS that hold a plan, within
    [MIN, MAX]."""
    if factor <= 0 or not 0 < low <= high:
        raise ToolError("--factor must be > 0 and 0 < --min <= --max", BAD_INPUT)
    times = []
    for path in reports:
        try:
            report = json.loads(read_input(path))
        except json.JSONDecodeError as err:
            raise ToolError(f"{path} is not a JSON report: {err.msg}", BAD_INPUT) from None
        if report.get("status") == "solved" and isinstance(report.get("wall_time"), (int, float)):
            times.append(report["wall_time"])
    if not times:
        raise ToolError(f"none of the {len(reports)} reports holds a plan: no time to scale", UNSOLVED)
    budget = min(max(factor * statistics.median(times), low), high)
    click.echo(f"budget-from: median {statistics.median(times):.3g} s over {len(times)} of {len(reports)} "
               f"reports: budget {budget:.3g} s", err=True)
    emit(f"{budget:.3g}\n", output)


if __name__ == "__main__":
    main()

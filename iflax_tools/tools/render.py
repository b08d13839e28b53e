"""`render`: a MazeNamo or SokoMindPlus problem as an SVG (or ASCII), with a plan and object scores on top."""

import os

import click

from ..cli import domain_option, emit, output_option, read_input, read_records, tool, version_option
from ..exitcodes import BAD_INPUT, ToolError
from ..pddl_task import load_task
from ..fd_output import parse_plan
from ..render import board_of, scores_of, to_ascii, to_svg


def _record_for(task, path) -> dict:
    """Return the scored record of ``task`` in a JSON-lines file: by problem path, or the only one."""
    records = read_records(path)
    mine = [r for r in records if r.get("problem") and os.path.abspath(r["problem"]) == task.path]
    if mine:
        return mine[0]
    if len(records) == 1 and set(records[0].get("objects") or []) <= set(task.objects):
        return records[0]
    raise ToolError(f"no scored record for {task.path} in {path}", BAD_INPUT)


@click.command(name="render")
@domain_option
@click.argument("problem", type=click.Path(allow_dash=True))
@click.option("--plan", "plan_path", type=click.Path(allow_dash=True), default=None,
              help="Plan file (sas_plan format) to draw: the robot's path and numbered push/pick/place steps.")
@click.option("--scores", "scores_path", type=click.Path(allow_dash=True), default=None,
              help="Scored graph record (JSON lines, from `score`): colour every cell and object by its score.")
@click.option("--ascii", "as_ascii", is_flag=True, help="Print a text grid instead of SVG.")
@output_option
@version_option
@tool
def main(problem, domain, plan_path, scores_path, as_ascii, output):
    """Draw PROBLEM ('-' for stdin): walls, boxes, the robot and its heading, the goal; SVG on stdout."""
    if problem == "-" and "-" in (plan_path, scores_path):
        raise ToolError("only one of PROBLEM, --plan and --scores can be stdin", BAD_INPUT)
    task = load_task(problem, domain)
    steps = parse_plan(read_input(plan_path)) if plan_path else None
    board = board_of(task, steps)
    if as_ascii:
        emit(to_ascii(board), output)
        return
    scores = scores_of(_record_for(task, scores_path)) if scores_path else None
    emit(to_svg(board, scores), output)


if __name__ == "__main__":
    main()

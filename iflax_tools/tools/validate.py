"""`validate`: VAL's verdict on a plan for the full problem."""

import click

from .. import exitcodes
from ..cli import domain_option, read_input, tool, version_option
from ..pddl_task import problem_source
from ..fd_output import parse_plan
from ..validator import validate


@click.command(name="validate")
@domain_option
@click.argument("problem", type=click.Path(allow_dash=True))
@click.argument("plan_file", metavar="PLAN", type=click.Path(allow_dash=True))
@version_option
@tool
def main(problem, plan_file, domain):
    """Exit 0 when PLAN solves PROBLEM; else exit 43 with VAL's reason on stderr."""
    if problem == "-" and plan_file == "-":
        raise exitcodes.ToolError("PROBLEM and PLAN cannot both be stdin")
    source = problem_source(problem, domain)  # VAL reads the files as they are
    steps = parse_plan(read_input(plan_file))
    verdict = validate(source.domain_path, source.for_planner(), steps)
    if not verdict.valid:
        raise exitcodes.ToolError(f"invalid plan: {verdict.reason}", exitcodes.INVALID_PLAN)
    click.echo(f"valid plan: {len(steps)} steps", err=True)


if __name__ == "__main__":
    main()

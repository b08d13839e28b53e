"""`plan2skills`: a plan of MazeNamo or containers as the ordered skills a robot executes (JSON lines)."""

import json

import click

from .. import exitcodes
from ..cli import domain_option, emit, output_option, read_input, tool, version_option
from ..fd_output import parse_plan
from ..skills import plan_skills


@click.command(name="plan2skills")
@domain_option
@click.argument("plan_file", metavar="PLAN", type=click.Path(allow_dash=True), default="-")
@click.option("--problem", type=click.Path(dir_okay=False), default=None,
              help="The problem the plan solves: the plan is validated on it first (exit 43 if VAL rejects it), "
                   "the robot's first cell is known, and every cell also gets its [row, col].")
@output_option
@version_option
@tool
def main(plan_file, problem, domain, output):
    """Write PLAN (sas_plan format, '-': stdin, e.g. from plan3r) as one JSON line per skill: skill (navigate,
    push, pick, place, sit, stand), objects, from and to (cells), heading, the plan steps it covers, and its
    stage (the manipulation of one object with the approach to it, numbered in execution order). Consecutive
    moves and turns make one navigate skill."""
    steps = parse_plan(read_input(plan_file))
    if not steps:
        raise exitcodes.ToolError("the plan has no steps", exitcodes.BAD_INPUT)
    start, size = None, None
    if problem:
        from ..pddl_task import load_task
        from ..validator import validate

        task = load_task(problem, domain)
        verdict = validate(task.domain.path, task.path, steps)
        if not verdict.valid:
            raise exitcodes.ToolError(f"invalid plan for {problem}: {verdict.reason}", exitcodes.INVALID_PLAN)
        robots = [a for a in task.init if a[0] == "rAt"]
        start = robots[0][2] if robots else None
        size = round(sum(1 for t in task.objects.values() if t == "pos") ** 0.5)
    skills = plan_skills(steps, start)
    if size:
        for skill in skills:
            for key in ("from", "to"):
                if skill.get(key):
                    skill[f"{key}_rc"] = list(divmod(int(skill[key][1:]), size))
    emit("".join(json.dumps(s, sort_keys=True) + "\n" for s in skills), output)


if __name__ == "__main__":
    main()

"""`plan`: the full-problem Fast Downward baseline, validated on the problem it solved."""

import click

from .. import exitcodes
from ..cli import domain_option, emit, engine_option, output_option, tool, write_json
from ..pddl_task import load_task
from ..planner import ALIAS, ALIASES, format_plan, plan
from ..validator import validate

STATUS_EXIT = {
    "solved": exitcodes.OK,
    "unsolvable": exitcodes.UNSOLVABLE,
    "timeout": exitcodes.TIMEOUT,
    "memout": exitcodes.OUT_OF_MEMORY,
    "error": exitcodes.PLANNER_ERROR,
}


@click.command(name="plan")
@domain_option
@click.argument("problem", type=click.Path(allow_dash=True))
@click.option("--time-limit", type=float, default=60.0, show_default=True, help="Wall-clock seconds.")
@click.option("--report", type=click.Path(dir_okay=False), default=None, help="JSON report file (default: stderr).")
@click.option("--alias", type=click.Choice(ALIASES), default=ALIAS, show_default=True,
              help="Fast Downward configuration: satisficing lama-first, or optimal A* with LM-cut.")
@click.option("--memory-limit", type=int, default=None, help="Planner memory limit in MiB (default: none).")
@engine_option
@output_option
@tool
def main(problem, domain, time_limit, report, alias, memory_limit, engine, output):
    """Plan PROBLEM ('-' for stdin) with lama-first (or --alias) on the full problem; plan on stdout."""
    if time_limit <= 0 or (memory_limit is not None and memory_limit <= 0):
        raise exitcodes.ToolError("--time-limit and --memory-limit must be > 0", exitcodes.BAD_INPUT)
    task = load_task(problem, domain)
    source = task.path if task.path != "-" else task.to_pddl()
    result = plan(task.domain.path, source, time_limit, memory_limit, engine=engine, alias=alias)
    method = "lama" if alias == ALIAS else alias
    info = {"format": "iflax-plan-report", "version": 1, "method": method, "stage": "full",
            "problem": task.path, "domain": task.domain.path, **result.to_json()}
    info["plan_length"] = len(result.plan)
    code = STATUS_EXIT[result.status]
    if result.solved:
        verdict = validate(task.domain.path, source, result.plan)
        info["valid"] = verdict.valid
        if not verdict.valid:
            info["status"], info["message"] = "invalid", verdict.reason
            code = exitcodes.INVALID_PLAN
        else:
            emit(format_plan(result.plan), output)
    write_json(info, report)
    if code != exitcodes.OK:
        raise exitcodes.ToolError(f"{info['status']}: {info.get('message') or problem}", code)


if __name__ == "__main__":
    main()

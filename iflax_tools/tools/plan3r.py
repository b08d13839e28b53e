"""`plan3r`: the whole planning pipeline (expansion + parallel 3R recovery) on a scored graph record."""

import time

import click

from .. import exitcodes
from ..cli import domain_option, emit, output_option, read_input, tool, write_json
from ..exitcodes import BAD_INPUT, ToolError
from ..expansion import GAMMA, Q_MAX
from ..pipeline import METHODS, MODES, Settings, run
from ..planner import format_plan
from ..scored import from_text

STATUS_EXIT = {"solved": exitcodes.OK, "unsolved": exitcodes.UNSOLVED, "unsolvable": exitcodes.UNSOLVABLE}
METHOD_HELP = "; ".join(f"{m.name}: {m.description}" for m in METHODS.values())


def check_schedule(budget, q_max, gamma, t1=None, t2=None):
    """Raise a ToolError (BAD_INPUT) for a non-positive budget or a threshold schedule that cannot work."""
    if not budget > 0:
        raise ToolError(f"--budget must be > 0 seconds, got {budget:g}", BAD_INPUT)
    for name, value in (("--t1", t1), ("--t2", t2)):
        if value is not None and not value > 0:
            raise ToolError(f"{name} must be > 0 seconds, got {value:g}", BAD_INPUT)
    if not 0 < q_max <= 1:
        raise ToolError(f"--q-max must be in (0, 1], got {q_max:g}", BAD_INPUT)
    if not 0 < gamma < 1:
        raise ToolError(f"--gamma must be in (0, 1), got {gamma:g}", BAD_INPUT)


@click.command(name="plan3r", help=f"""Plan a scored graph RECORD ('-': stdin) or a plain PDDL problem.

Writes the plan (sas_plan format) on stdout or -o; exit 0 only for a plan validated on the full problem,
12 when no stage found one, 11 when the full problem was proved unsolvable. Methods: {METHOD_HELP}.
Budgets: T1 = share x B (iflax 0.5, flax 1/6, ploi 1), T2 = B - T1.""")
@domain_option
@click.argument("record", type=click.Path(allow_dash=True), default="-")
@click.option("--method", type=click.Choice(list(METHODS)), default="iflax", show_default=True)
@click.option("--budget", type=float, default=60.0, show_default=True, help="Total wall-clock budget B (seconds).")
@click.option("--t1", type=float, default=None, help="Expansion budget (default: the method's share of B).")
@click.option("--t2", type=float, default=None, help="Recovery budget per branch (default: B - T1).")
@click.option("--q-max", type=float, default=Q_MAX, show_default=True, help="First score threshold.")
@click.option("--gamma", type=float, default=GAMMA, show_default=True, help="Threshold decay per step.")
@click.option("--rule", default=None, help="Relaxation rule for Repair/Restart (default: the domain's default).")
@click.option("--mode", type=click.Choice(MODES), default="deploy", show_default=True,
              help="deploy: first valid plan wins; train: all branches finish, fewest evaluated states wins.")
@click.option("--fallback-full", is_flag=True, help="When every stage fails, plan the full problem in the time left.")
@click.option("--ssp", is_flag=True, help="After success, re-plan on the plan's objects only (ssp_evaluated_necessary).")
@click.option("--report", type=click.Path(dir_okay=False), default=None, help="Write the JSON plan report here.")
@output_option
@tool
def main(record, domain, method, budget, t1, t2, q_max, gamma, rule, mode, fallback_full, ssp, report, output):
    check_schedule(budget, q_max, gamma, t1, t2)
    text = read_input(record)
    started = time.monotonic()  # after the input arrived: in a pipe, waiting for `score` is scoring time
    scored = from_text(text, record, domain)
    if rule is not None:
        from ..rules import require_rules

        require_rules(scored.task).relaxation(rule)  # an unknown rule is bad input before any planning
    settings = Settings(method, budget, t1, t2, q_max, gamma, rule, mode, fallback_full, ssp)
    log = lambda msg: click.echo(f"plan3r: {msg}", err=True)  # noqa: E731
    info = run(scored.task, scored.scores, settings, log)
    info["scoring_time"] = scored.scoring_time
    # The task's whole wall time with its share of scoring; the opt-in SSP re-plan is not part of it.
    elapsed = time.monotonic() - started - info.get("ssp_time", 0.0)
    info["wall_time"] = round(elapsed + (scored.scoring_time or 0.0), 3)
    if info["status"] == "solved":
        emit(format_plan(info["plan"]), output)
    if report:
        write_json(info, report)
    code = STATUS_EXIT[info["status"]]
    if code != exitcodes.OK:
        raise ToolError(f"{info['status']} (method {info['method']}, stage {info['stage']}): {scored.task.path}", code)


if __name__ == "__main__":
    main()

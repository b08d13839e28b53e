"""`expand`: score-guided iterative expansion alone, on a scored graph record."""

import json
import time

import click

from .. import exitcodes
from ..cli import (budget_option, cap_seconds, check_schedule, domain_option, emit, engine_option, output_option,
                   read_input, tool, version_option)
from ..exitcodes import ToolError
from ..expansion import GAMMA, Q_MAX, Context, iterative_expansion
from ..fd_output import format_plan
from ..scored import from_text

OUTCOME_EXIT = {"solved": exitcodes.OK, "stuck": exitcodes.UNSOLVED, "exhausted": exitcodes.UNSOLVED,
                "unsolvable": exitcodes.UNSOLVABLE}


@click.command(name="expand")
@domain_option
@click.argument("record", type=click.Path(allow_dash=True), default="-")
@budget_option("Wall-clock seconds for the whole expansion.")
@click.option("--q-max", type=float, default=Q_MAX, show_default=True, help="First score threshold.")
@click.option("--gamma", type=float, default=GAMMA, show_default=True, help="Threshold decay per step.")
@click.option("--call-cap", default=None, metavar="SECONDS|N%",
              help="Effort cap of one step (every set but the last), as plan3r's: a capped step moves on.")
@engine_option
@output_option
@version_option
@tool
def main(record, domain, budget, q_max, gamma, call_cap, engine, output):
    """Expand from the goal objects of a scored RECORD ('-': stdin) until a sub-task has a valid plan.

    Writes the plan (sas_plan format; exit 0), or the stuck state as JSON (current set O_n, previous set
    O_n-1, threshold q, trace; exit 12); exit 11 when even the full problem is proved unsolvable.
    """
    check_schedule(budget, q_max, gamma)
    scored = from_text(read_input(record), record, domain, require_scores=True)
    calls = []
    start = time.monotonic()
    ctx = Context(scored.task, scored.scores, on_call=calls.append, engine=engine, t0=start,
                  call_cap=cap_seconds(call_cap, budget))
    outcome = iterative_expansion(ctx, scored.task.goal_objects(), start + budget, q_max, gamma)
    if outcome.solved:
        emit(format_plan(outcome.plan, outcome.cost), output)
        return
    state = {"format": "iflax-expansion-state", "version": 1, "problem": scored.task.path,
             "domain": scored.task.domain.path, **outcome.to_json(), "calls": [c.record() for c in calls],
             "wall_time": round(time.monotonic() - start, 3)}
    emit(json.dumps(state, sort_keys=True) + "\n", output)
    raise ToolError(f"{outcome.status} after {len(outcome.trace)} sub-tasks (q={outcome.q:.4g})",
                    OUTCOME_EXIT[outcome.status])


if __name__ == "__main__":
    main()

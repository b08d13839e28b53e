"""`plan3r`: the whole planning pipeline (expansion + parallel 3R recovery) on a scored graph record."""

import time
from pathlib import Path

import click

from .. import cluster as cluster_mod, exitcodes, stream
from ..cli import (batch_options, budget_option, cap_seconds, check_jobs, check_schedule, domain_option, emit,
                   engine_option, output_option, parse_records, read_input, tool, version_option, write_json)
from ..exitcodes import BAD_INPUT, ToolError
from ..expansion import GAMMA, Q_MAX
from ..methods import METHODS, MODES, Settings
from ..pipeline import rules_for, run
from ..rules import load_rules
from ..pddl_task import read_text
from ..fd_output import REFUTERS, format_plan
from ..scored import from_record, from_text, is_record

SENT_FIELDS = ("problem", "domain", "objects", "scores", "goal_objects", "scoring_time", "score_time")
STATUS_EXIT = {"solved": exitcodes.OK, "unsolved": exitcodes.UNSOLVED, "unsolvable": exitcodes.UNSOLVABLE}
METHOD_HELP = "; ".join(f"{m.name}: {m.description}" for m in METHODS.values())


@click.command(name="plan3r", help=f"""Plan scored graph RECORDS ('-': stdin) or a plain PDDL problem.

One record: writes the plan (sas_plan format) on stdout or -o; exit 0 only for a plan validated on the full
problem, 12 when no stage found one, 11 when the full problem was proved unsolvable. Many records (a stream,
e.g. `pddl2graph *.pddl | score | plan3r --out-dir DIR`): each problem is planned with its own budget and
written to DIR/<stem>.plan (when solved) and DIR/<stem>.json (its report); a problem whose report exists is
skipped, so a rerun resumes; exit 0 when every problem is solved, else 12 (or the first input error's code).
With --cluster ADDRESS each problem of a stream is one task on a Ray cluster (see docs/tools.md, "On a cluster").
Methods: {METHOD_HELP}. Budgets: T1 = share x B (iflax 1/6, flax 1/6, ploi 1), T2 = B - T1.""")
@domain_option
@click.argument("records", type=click.Path(allow_dash=True), default="-")
@click.option("--method", type=click.Choice(list(METHODS)), default="iflax", show_default=True)
@budget_option("Total wall-clock budget B (seconds), from the input's arrival, the record's scoring_time included: "
               "no stage plans past it.")
@click.option("--t1", type=float, default=None, help="Expansion budget (default: the method's share of B).")
@click.option("--t2", type=float, default=None, help="Recovery budget per branch (default: B - T1).")
@click.option("--t1-share", type=float, default=None,
              help="T1 as a share of B, in (0, 1] (default: the method's; --t1 in seconds overrides it).")
@click.option("--early-relax/--no-early-relax", default=None,
              help="iflax: plan the relaxed problem from t = 0 in its own process, beside expansion, so that "
                   "Repair and Restart can start as soon as expansion is stuck (default: on), or only once it is.")
@click.option("--keep-stuck/--no-keep-stuck", default=None,
              help="iflax: when expansion is stuck, its running call is not stopped at T1 but goes on as Repair's "
                   "search if Repair's set is the stuck set (the relaxed plan adds nothing to it), so that search "
                   "is not started again; Restart and Rollback then leave that set to it (default: on).")
@click.option("--pause-stuck/--no-pause-stuck", default=None,
              help="iflax, the stuck call kept: when Repair's set is not the stuck set, pause that call instead of "
                   "stopping it, and let it go on as Rollback's search once Rollback's one-by-one sets reach the "
                   "stuck set, T1 of its search done (default: off).")
@click.option("--call-cap", default=None, metavar="SECONDS|N%",
              help="Effort cap of one expansion step (every set but the last): seconds, or a share of B such as "
                   "'10%'. A step that runs out of it is left as 'capped' and expansion goes on with the next set.")
@click.option("--expansion-jobs", type=int, default=1, show_default=True,
              help="Threshold steps that expansion plans at once, each in its own process (deploy: the first valid "
                   "plan wins; train: the fewest evaluated states among the steps that ran).")
@click.option("--refute", type=click.Choice(["none", *REFUTERS]), default=None,
              help="Beside each sub-task's search, a blind search that ends the call when it proves the sub-task "
                   "unsolvable or finds a plan first (a second process per call; ground and warm engines); "
                   "blind-late starts it once the search has run as long as the call's grounding took, "
                   "blind-0.5s once it has run half a second, blind-0.5s-niced the same niced by 10 "
                   "(default: none).")
@click.option("--q-max", type=float, default=Q_MAX, show_default=True, help="First score threshold.")
@click.option("--gamma", type=float, default=GAMMA, show_default=True, help="Threshold decay per step.")
@click.option("--rule", default=None, help="Relaxation rule for Repair/Restart (default: the domain's default).")
@click.option("--rules", "rules_file", type=click.Path(dir_okay=False), default=None,
              help="The rules file (relaxations and complementary rules) to plan with (default: the domain's "
                   "domains/<name>/rules.json).")
@click.option("--sketch-margin", type=int, default=None,
              help="Widen Repair's patch, the relaxed plan's objects, by the objects within N neighbour steps (the "
                   "rules file's \"neighbours\": the cells beside a relaxed path) before the complementary "
                   "closure (default: the method's; iflax 1, flax 0).")
@click.option("--restart-rules", default="", metavar="RR,RR",
              help="3R: relaxations that Restart adds, in this order, while its base (the goal's and the relaxed "
                   "plan's objects, closed) is proved to hold no plan: each one's relaxed plan joins the base "
                   "before expansion from it (default: none).")
@click.option("--mode", type=click.Choice(MODES), default="deploy", show_default=True,
              help="deploy: first valid plan wins; train: all branches finish, fewest evaluated states wins.")
@click.option("--fallback-full", is_flag=True, help="When every stage fails, plan the full problem in the time left.")
@click.option("--ssp", is_flag=True, help="After success, re-plan on the plan's objects only (ssp_evaluated_necessary).")
@click.option("--report", type=click.Path(dir_okay=False), default=None, help="Write the JSON plan report here.")
@click.option("--clock-start", type=float, default=None,
              help="Unix time at which the user's pipeline began (`date +%s.%N` before `pddl2graph`): the report "
                   "adds end_to_end_time, the wall seconds from then to the report (any --ssp re-plan left out).")
@batch_options("record of the input")
@engine_option
@output_option
@version_option
@tool
def main(records, domain, method, budget, t1, t2, t1_share, early_relax, keep_stuck, pause_stuck, call_cap,
         expansion_jobs, refute, q_max, gamma, rule, rules_file, sketch_margin, restart_rules, mode, fallback_full,
         ssp, report, clock_start, out_dir, plan_dir, jobs, cluster, quiet, engine, output):
    check_schedule(budget, q_max, gamma, t1, t2)
    if t1_share is not None and not 0 < t1_share <= 1:
        raise ToolError(f"--t1-share must be in (0, 1], got {t1_share:g}", BAD_INPUT)
    check_jobs(jobs)
    if expansion_jobs < 1:
        raise ToolError(f"--expansion-jobs must be at least 1, got {expansion_jobs}", BAD_INPUT)
    if sketch_margin is not None and sketch_margin < 0:
        raise ToolError(f"--sketch-margin must be at least 0, got {sketch_margin}", BAD_INPUT)
    text = read_input(records)
    started = time.monotonic()  # after the input arrived: in a pipe, waiting for `score` is scoring time
    settings = Settings(method=method, budget=budget, t1=t1, t2=t2, q_max=q_max, gamma=gamma, rule=rule, mode=mode,
                        fallback_full=fallback_full, ssp=ssp, engine=engine, t1_share=t1_share,
                        early_relax=early_relax, keep_stuck=keep_stuck, pause_stuck=pause_stuck,
                        call_cap=cap_seconds(call_cap, budget),
                        expansion_jobs=expansion_jobs, refute=refute,
                        sketch_margin=sketch_margin,
                        restart_rules=tuple(r for r in restart_rules.split(",") if r), rules_file=rules_file)
    if rules_file:
        load_rules(rules_file)  # a missing or malformed file is bad input before any planning
    log = lambda msg: click.echo(f"plan3r: {msg}", err=True)  # noqa: E731
    if out_dir is None:
        if plan_dir:
            raise ToolError("--plan-dir goes with --out-dir", BAD_INPUT)
        lines = len(text.strip().splitlines())
        if not is_record(text) or lines == 1:
            info, code, problem = plan_one(from_text(text, records, domain), settings, started, log)
            if info["status"] == "solved":
                emit(format_plan(info["plan"], info.get("cost")), output)
            if clock_start is not None:
                info["end_to_end_time"] = round(time.time() - clock_start - info.get("ssp_time", 0.0), 3)
            if report:
                write_json(info, report)
            if code != exitcodes.OK:
                raise ToolError(f"{info['status']} (method {info['method']}, stage {info['stage']}): {problem}", code)
            return
        raise ToolError(f"{records}: {lines} records; plan a stream with --out-dir DIR", BAD_INPUT)
    if output or report or clock_start is not None:
        raise ToolError("--out-dir writes DIR/<stem>.plan and .json: drop -o, --report and --clock-start", BAD_INPUT)
    batch = stream.Batch(parse_records(text, records), out_dir, jobs, quiet)
    if plan_dir:
        Path(plan_dir).mkdir(parents=True, exist_ok=True)
    say = log if batch.log_each else (lambda msg: None)  # a terminal's bar stands in for the lines
    solve = lambda rec: solve_record(rec, domain, settings, say)  # noqa: E731
    land = lambda rec, info: land_record(rec, info, out_dir, plan_dir, say)  # noqa: E731
    with cluster_mod.connected(cluster, jobs) as where:
        code = batch.run(solve, land, lambda rec: ship_record(rec, domain, settings), where)
    if code != exitcodes.OK:
        raise ToolError(batch.summary(), code)
    if not quiet:
        click.echo(f"plan3r: {batch.summary()}", err=True)


def plan_one(scored, settings: Settings, started: float, log) -> tuple:
    """Return (report, exit code, problem path) of planning one scored task under ``settings``."""
    names = [name for name in (settings.rule, *settings.restart_rules) if name is not None]
    rules = None
    if names:
        rules = rules_for(scored.task, settings)
        if rules is None:
            raise ToolError(f"domain '{scored.task.domain.name}' has no rules: --rule needs a rules file (--rules)",
                            exitcodes.NO_RULES)
        for name in names:
            rules.relaxation(name)  # an unknown rule is bad input before any planning
    spent = time.monotonic() - started + (scored.scoring_time or 0.0)  # the budget bounds the wall time with scoring
    info = run(scored.task, scored.scores, settings, log, rules, spent)
    info["scoring_time"] = scored.scoring_time
    info["host"] = cluster_mod.host()
    # The task's whole wall time with its share of scoring; the opt-in SSP re-plan is not part of it.
    elapsed = time.monotonic() - started - info.get("ssp_time", 0.0)
    info["wall_time"] = round(elapsed + (scored.scoring_time or 0.0), 3)
    return info, STATUS_EXIT[info["status"]], scored.task.path


def solve_record(rec: dict, domain, settings: Settings, log) -> dict:
    """Return the report of planning one record of a stream (its problem read where this runs)."""
    info, _, _ = plan_one(from_record(rec, domain), settings, time.monotonic(), log)
    return info


def ship_record(rec: dict, domain, settings: Settings) -> tuple:
    """Return (fn, args): `solve_record` as a call for a worker, with the problem and domain texts in it. The
    record is read here first, so bad input is refused before anything is sent."""
    task = from_record(rec, domain).task
    problem_text = rec.get("problem_text") or read_text(task.path)
    sent = {k: rec[k] for k in SENT_FIELDS if k in rec}  # not the graph: the worker needs only the scores
    files = (task.path, problem_text, task.domain.path, read_text(task.domain.path))
    return solve_shipped, (sent, files, settings)


def solve_shipped(rec: dict, files: tuple, settings: Settings) -> dict:
    """On a worker: return the report of `solve_record` on local copies of ``files`` (problem path and text,
    domain path and text), naming the original paths as the report would without a cluster."""
    problem_path, problem_text, domain_path, domain_text = files
    local = dict(rec, problem=cluster_mod.received(Path(problem_path).name, problem_text))
    info = solve_record(local, cluster_mod.received("domain.pddl", domain_text), settings, lambda msg: None)
    return {**info, "problem": problem_path, "domain": domain_path}


def land_record(rec: dict, info: dict, out_dir, plan_dir, log) -> int:
    """Write the problem's plan and report (`stream.write_outputs`); return its exit code."""
    stream.write_outputs(rec, info, out_dir, plan_dir)
    log(f"{stream.stem(rec)}: {info['status']} (stage {info['stage']}, {info['planning_time']:.2f} s, {info['host']})")
    return STATUS_EXIT[info["status"]]


if __name__ == "__main__":
    main()

"""`plan`: the full-problem Fast Downward baseline, validated on the problem it solved."""

import shlex
from pathlib import Path

import click

from .. import cluster as cluster_mod, exitcodes, stream
from ..cli import (batch_options, budget_option, check_jobs, domain_option, emit, engine_option, output_option, tool,
                   version_option, write_json)
from ..pddl_task import problem_source, read_text
from ..fd_output import ALIAS, Configuration, check_alias, format_plan
from ..planner import plan
from ..validator import validate

STATUS_EXIT = {
    "solved": exitcodes.OK,
    "unsolvable": exitcodes.UNSOLVABLE,
    "timeout": exitcodes.TIMEOUT,
    "memout": exitcodes.OUT_OF_MEMORY,
    "error": exitcodes.PLANNER_ERROR,
    "invalid": exitcodes.INVALID_PLAN,
}


@click.command(name="plan")
@domain_option
@click.argument("problems", nargs=-1, required=True, type=click.Path(allow_dash=True))
@budget_option("Wall-clock seconds for the planner (--time-limit: the old name).", old_name="--time-limit")
@click.option("--report", type=click.Path(dir_okay=False), default=None, help="JSON report file (default: stderr).")
@click.option("--alias", default=ALIAS, show_default=True,
              help="Fast Downward configuration: any alias of the installed driver (its --show-aliases), e.g. "
                   "seq-opt-lmcut for optimal A* with LM-cut.")
@click.option("--search", default=None, metavar="CONFIG",
              help="A search configuration of your own instead of --alias, as Fast Downward's --search takes it, "
                   "e.g. 'astar(lmcut())'.")
@click.option("--translate-options", default=None, metavar="OPTIONS",
              help="Options for Fast Downward's translator, as one string, e.g. '--invariant-generation-max-time 5'.")
@click.option("--memory-limit", type=int, default=None, help="Planner memory limit in MiB (default: none).")
@click.option("--fallback-alias", default=None, metavar="ALIAS",
              help="When the configuration runs out of time or memory, plan again with this alias and the same "
                   "budget (e.g. lama-first after seq-opt-lmcut); the report's alias says which one planned, "
                   "first_try what the first one did.")
@batch_options("PROBLEM")
@engine_option
@output_option
@version_option
@tool
def main(problems, domain, budget, report, alias, search, translate_options, memory_limit, fallback_alias, out_dir,
         plan_dir, jobs, cluster, quiet, engine, output):
    """Plan PROBLEM ('-' for stdin) with lama-first (or --alias) on the full problem; plan on stdout.
    Many PROBLEMS go with --out-dir DIR; the exit code is then 0 when all are solved, else the first failure's."""
    if budget <= 0 or (memory_limit is not None and memory_limit <= 0):
        raise exitcodes.ToolError("--budget and --memory-limit must be > 0", exitcodes.BAD_INPUT)
    check_jobs(jobs)
    if search is None:
        check_alias(alias)
    elif alias != ALIAS:
        raise exitcodes.ToolError("--search replaces --alias: give one of them", exitcodes.BAD_INPUT)
    translate = tuple(shlex.split(translate_options or ""))
    config = Configuration(alias, search, translate)
    fallback = Configuration(check_alias(fallback_alias), None, translate) if fallback_alias else None
    options = {"budget": budget, "config": config, "memory_limit": memory_limit, "engine": engine,
               "fallback": fallback}
    if out_dir is None:
        if len(problems) > 1 or plan_dir:
            raise exitcodes.ToolError("many problems and --plan-dir go with --out-dir DIR", exitcodes.BAD_INPUT)
        info = plan_problem(problem_source(problems[0], domain), options)
        if info["status"] == "solved":
            emit(format_plan(info["plan"], info.get("cost")), output)
        write_json(info, report)
        if info["status"] != "solved":
            raise exitcodes.ToolError(f"{info['status']}: {info.get('message') or problems[0]}",
                                      STATUS_EXIT[info["status"]])
        return
    if output or report or "-" in problems:
        raise exitcodes.ToolError("--out-dir writes DIR/<stem>.plan and .json from files: drop -o, --report and -",
                                  exitcodes.BAD_INPUT)
    batch = stream.Batch([{"problem": p} for p in problems], out_dir, jobs, quiet)
    if plan_dir:
        Path(plan_dir).mkdir(parents=True, exist_ok=True)
    with cluster_mod.connected(cluster, jobs) as where:
        code = batch.run(lambda rec: plan_problem(problem_source(rec["problem"], domain), options),
                         lambda rec, info: land(rec, info, out_dir, plan_dir, batch.log_each),
                         lambda rec: ship(rec, domain, options), where)
    if code != exitcodes.OK:
        raise exitcodes.ToolError(batch.summary(), code)
    if not quiet:
        click.echo(f"plan: {batch.summary()}", err=True)


def plan_problem(source, options: dict) -> dict:
    """Return the report of planning a problem (a `pddl_task.Source`: its files go to FD and VAL untouched)
    whole, with "plan" when solved and valid on it; with a fallback configuration that ran, "first_try" says what
    the first one did."""
    info = _plan_with(source, options, options["config"])
    fallback = options.get("fallback")
    if fallback is not None and info["status"] in ("timeout", "memout"):
        first = {k: info.get(k) for k in ("alias", "status", "wall_time")}
        info = {**_plan_with(source, options, fallback), "first_try": first}
    return info


def _plan_with(source, options: dict, config) -> dict:
    result = plan(source.domain_path, source.for_planner(), options["budget"], options["memory_limit"],
                  engine=options["engine"], config=config)
    method = "search" if config.search else ("lama" if config.alias == ALIAS else config.alias)
    info = {"format": "iflax-plan-report", "version": 1, "method": method, "stage": "full", **config.describe(),
            "problem": source.path, "domain": source.domain_path, "host": cluster_mod.host(), **result.to_json()}
    info["plan_length"] = len(result.plan)
    if result.solved:
        verdict = validate(source.domain_path, source.for_planner(), result.plan)
        info["valid"] = verdict.valid
        if not verdict.valid:
            info["status"], info["message"] = "invalid", verdict.reason
    return info


def ship(rec: dict, domain, options: dict) -> tuple:
    """Return (fn, args): `plan_problem` of one problem as a call for a worker, the files' texts in it."""
    source = problem_source(rec["problem"], domain)  # bad input is refused here, before anything is sent
    return plan_shipped, ((source.path, source.text, source.domain_path, read_text(source.domain_path)), options)


def plan_shipped(files: tuple, options: dict) -> dict:
    """On a worker: return the report of `plan_problem` on local copies of ``files`` (problem path and text,
    domain path and text), naming the original paths."""
    problem_path, problem_text, domain_path, domain_text = files
    local = cluster_mod.received(Path(problem_path).name, problem_text)
    info = plan_problem(problem_source(local, cluster_mod.received("domain.pddl", domain_text)), options)
    return {**info, "problem": problem_path, "domain": domain_path}


def land(rec: dict, info: dict, out_dir, plan_dir, say: bool = True) -> int:
    """Write the problem's plan and report (`stream.write_outputs`), with a line on stderr if ``say``; return its
    exit code."""
    stream.write_outputs(rec, info, out_dir, plan_dir)
    if say:
        click.echo(f"plan: {stream.stem(rec)}: {info['status']} ({info['wall_time']:.2f} s, {info['host']})", err=True)
    return STATUS_EXIT[info["status"]]


if __name__ == "__main__":
    main()

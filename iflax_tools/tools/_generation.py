"""What gen-maze, gen-containers, gen-soko and gen-logistics share: their options and the generate-then-write flow.

Not a tool (no entry in TOOLS): each generator tool adds its own options (size or preset) and checks,
and passes its builder, bands and domain to `run_generation`.
"""

from __future__ import annotations

import functools
import importlib

import click

from ..cli import cluster_option, emit, stacked, tool, version_option
from ..exitcodes import BAD_INPUT, ToolError


def generation_options(problem_files: str, level_basis: str, clock: bool = False):
    """Return a decorator adding the shared options, in this order: --level, --count, --seed, --jobs, --cluster,
    --time-scale, (--clock when ``clock``), --no-check, --max-attempts, --draws, -o/--output (as ``out_dir``)."""
    options = [
        click.option("--level", default="any", show_default=True,
                     help=f"easy|medium|hard|expert (by full-problem lama-first time; {level_basis}), any, or "
                          "all (every level from one sequence of draws; -o must contain {level})."),
        click.option("--count", type=int, default=1, show_default=True, help="How many problems."),
        click.option("--seed", type=int, default=0, show_default=True,
                     help="Base seed; same seed and options, same files."),
        click.option("--jobs", type=int, default=1, show_default=True, help="Planner checks run in parallel."),
        cluster_option,
        click.option("--time-scale", type=float, default=1.0, show_default=True,
                     help="Multiply the level bands (seconds) by this, for a faster or slower machine."),
    ]
    if clock:
        options.append(click.option(
            "--clock", type=click.Choice(["cpu", "wall"]), default="cpu", show_default=True,
            help="Bin by the planner's CPU seconds (steady on a busy machine) or by wall-clock seconds."))
    options += [
        click.option("--no-check", is_flag=True, help="Do not run the planner (only with --level any)."),
        click.option("--max-attempts", type=int, default=None,
                     help="Give up after this many draws [default: max(200, 100*count)]."),
        click.option("--draws", type=click.Path(dir_okay=False), default=None,
                     help="A JSONL log of every draw's measurement: read back instead of planning again, "
                          "appended to as draws are planned (resumes a stopped or extended generation)."),
        click.option("-o", "--output", "out_dir", type=click.Path(file_okay=False), default=None,
                     help=f"Write {problem_files} and manifest.json into this folder; "
                          "without it one problem goes to stdout."),
    ]

    return stacked(options)


def check_level(level: str) -> None:
    """Return None when ``level`` is a level name, 'any' or 'all'; else raise a ToolError (BAD_INPUT)."""
    from iflax_tools.generators import common

    choices = common.LEVELS + (common.ANY, common.ALL)
    if level not in choices:
        raise ToolError(f"unknown level '{level}' (choose from {', '.join(choices)})", BAD_INPUT)


def size_bands(table: dict, size: int, level: str):
    """Return the level bands of ``size`` from ``table`` (None if it has none, allowed only with 'any')."""
    from iflax_tools.generators import common

    check_level(level)
    bands = table.get(size)
    if level != common.ANY and bands is None:
        sizes = ", ".join(map(str, sorted(table)))
        raise ToolError(f"no level bands for size {size} (only {sizes}): use --level any", BAD_INPUT)
    return bands


def run_generation(make_instance, domain_path, domain_name: str, *, options: dict, bands, min_plan_length,
                   level: str, count: int, seed: int, jobs: int, time_scale: float, no_check: bool,
                   max_attempts, out_dir, clock: str = "cpu", any_time_limit: float = 60.0,
                   draws=None, cluster=None) -> None:
    """Generate and write the set(s) of ``out_dir`` (with ``options`` and the level in each manifest), or
    print one problem when there is no ``out_dir``; returns None. ``any_time_limit`` (seconds, before
    ``time_scale``) is the check of --level any when there are no bands; with bands, their last edge.
    ``cluster``: an address (--cluster) whose Ray cluster plans the draws."""
    from iflax_tools.generators import common

    from .. import cluster as cluster_mod

    check_level(level)
    if out_dir is None and (count != 1 or level == common.ALL):
        raise ToolError("--count > 1 and --level all need -o DIR", BAD_INPUT)
    if level == common.ALL and "{level}" not in out_dir:
        raise ToolError("--level all needs an -o path with {level} in it, e.g. -o 'test/10x10-{level}'", BAD_INPUT)
    with cluster_mod.connected(cluster if not no_check else None, jobs) as where:
        found = common.generate(
            make_instance, domain_path,
            count=count, level=level, bands=bands, min_plan_length=min_plan_length,
            time_scale=time_scale, base_seed=seed, jobs=jobs, check=not no_check,
            max_attempts=max_attempts, any_time_limit=(bands[-1] if bands else any_time_limit) * time_scale,
            clock=clock, draws=draws, cluster=where,
        )
    if out_dir is None:
        emit(found.instances[0].text)
        return
    for lv, one in (found.items() if level == common.ALL else [(level, found)]):
        common.write_set(one, out_dir.replace("{level}", lv), domain_name, options={**options, "level": lv})


def grid_generator(name: str, module_name: str, doc: str, level_basis: str):
    """Return the click command of a square-grid generator over ``iflax_tools.generators.<module_name>`` (which has
    check_size, LEVEL_BANDS, make_instance(size, seed), DOMAIN_PATH, DOMAIN_NAME, min_plan_length, ANY_TIME_LIMIT)."""

    @click.command(name=name, help=doc)
    @click.option("--size", type=int, required=True, help="Grid side n (an n x n grid, border walls included).")
    @generation_options("<domain>_problem_<i>.pddl", level_basis, clock=True)
    @version_option
    @tool
    def main(size, level, **options):
        module = importlib.import_module(f"iflax_tools.generators.{module_name}")
        module.check_size(size)
        run_generation(
            functools.partial(module.make_instance, size), module.DOMAIN_PATH, module.DOMAIN_NAME,
            options={"size": size}, bands=size_bands(module.LEVEL_BANDS, size, level),
            min_plan_length=module.min_plan_length(size), any_time_limit=module.ANY_TIME_LIMIT, level=level, **options,
        )

    return main

"""`gen-maze`: MazeNamo problems of a size and level, as a set with a manifest or one problem on stdout."""

import functools

import click

from ..cli import emit, tool
from ..exitcodes import BAD_INPUT, ToolError

LEVEL_CHOICES = ("easy", "medium", "hard", "expert", "any", "all")


@click.command(name="gen-maze")
@click.option("--size", type=int, required=True, help="Grid side n (an n x n maze, border walls included).")
@click.option("--level", default="any", show_default=True,
              help="easy|medium|hard|expert (by full-problem lama-first time; sizes 8, 10, 12, 15), any, or "
                   "all (every level from one sequence of draws; -o must contain {level}).")
@click.option("--count", type=int, default=1, show_default=True, help="How many problems.")
@click.option("--seed", type=int, default=0, show_default=True, help="Base seed; same seed and options, same files.")
@click.option("--jobs", type=int, default=1, show_default=True, help="Planner checks run in parallel.")
@click.option("--time-scale", type=float, default=1.0, show_default=True,
              help="Multiply the level bands (seconds) by this, for a faster or slower machine.")
@click.option("--clock", type=click.Choice(["cpu", "wall"]), default="cpu", show_default=True,
              help="Bin by the planner's CPU seconds (steady on a busy machine) or by wall-clock seconds.")
@click.option("--no-check", is_flag=True, help="Do not run the planner (only with --level any).")
@click.option("--max-attempts", type=int, default=None, help="Give up after this many draws [default: max(200, 100*count)].")
@click.option("-o", "--output", "out_dir", type=click.Path(file_okay=False), default=None,
              help="Write <domain>_problem_<i>.pddl and manifest.json into this folder; without it one problem goes to stdout.")
@tool
def main(size, level, count, seed, jobs, time_scale, clock, no_check, max_attempts, out_dir):
    """Generate MazeNamo problems with the published benchmark's distribution and levels."""
    from generators import common, mazenamo

    mazenamo.check_size(size)
    if level not in LEVEL_CHOICES:
        raise ToolError(f"unknown level '{level}' (choose from {', '.join(LEVEL_CHOICES)})", BAD_INPUT)
    bands = mazenamo.LEVEL_BANDS.get(size)
    if level != "any" and bands is None:
        sizes = ", ".join(map(str, sorted(mazenamo.LEVEL_BANDS)))
        raise ToolError(f"no level bands for size {size} (only {sizes}): use --level any", BAD_INPUT)
    if out_dir is None and (count != 1 or level == "all"):
        raise ToolError("--count > 1 and --level all need -o DIR", BAD_INPUT)
    if level == "all" and "{level}" not in out_dir:
        raise ToolError("--level all needs an -o path with {level} in it, e.g. -o 'test/10x10-{level}'", BAD_INPUT)
    any_limit = (bands[-1] if bands else mazenamo.ANY_TIME_LIMIT) * time_scale
    found = common.generate(
        functools.partial(mazenamo.make_instance, size), mazenamo.DOMAIN_PATH,
        count=count, level=level, bands=bands, min_plan_length=mazenamo.min_plan_length(size),
        time_scale=time_scale, base_seed=seed, jobs=jobs, check=not no_check,
        max_attempts=max_attempts, any_time_limit=any_limit, clock=clock,
    )
    if out_dir is None:
        emit(found.instances[0].text)
        return
    for lv, one in (found.items() if level == "all" else [(level, found)]):
        common.write_set(one, out_dir.replace("{level}", lv), mazenamo.DOMAIN_NAME, options={"size": size, "level": lv})


if __name__ == "__main__":
    main()

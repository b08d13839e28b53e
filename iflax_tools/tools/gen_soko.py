"""`gen-soko`: SokoMindPlus problems of a size and level, as a set with a manifest or one problem on stdout."""

import functools

import click

from ..cli import emit, tool
from ..exitcodes import BAD_INPUT, ToolError

LEVEL_CHOICES = ("easy", "medium", "hard", "expert", "any")
ANY_TIME_LIMIT = 60.0  # seconds, for --level any on a size without bands


@click.command(name="gen-soko")
@click.option("--size", type=int, required=True, help="Grid side n (an n x n grid, no outer wall ring).")
@click.option("--level", default="any", show_default=True,
              help="easy|medium|hard|expert (by full-problem lama-first time; sizes 10, 15, 18, 20) or any.")
@click.option("--count", type=int, default=1, show_default=True, help="How many problems.")
@click.option("--seed", type=int, default=0, show_default=True, help="Base seed; same seed and options, same files.")
@click.option("--jobs", type=int, default=1, show_default=True, help="Planner checks run in parallel.")
@click.option("--time-scale", type=float, default=1.0, show_default=True,
              help="Multiply the level bands (seconds) by this, for a faster or slower machine.")
@click.option("--no-check", is_flag=True, help="Do not run the planner (only with --level any).")
@click.option("--max-attempts", type=int, default=None, help="Give up after this many draws [default: max(200, 100*count)].")
@click.option("-o", "--output", "out_dir", type=click.Path(file_okay=False), default=None,
              help="Write sokomindplus_problem_<i>.pddl and manifest.json into this folder; without it one problem goes to stdout.")
@tool
def main(size, level, count, seed, jobs, time_scale, no_check, max_attempts, out_dir):
    """Generate SokoMindPlus problems with the published benchmark's distribution and levels."""
    from generators import common, sokomindplus

    if size < sokomindplus.MIN_SIZE:
        raise ToolError(f"--size must be >= {sokomindplus.MIN_SIZE}", BAD_INPUT)
    if level not in LEVEL_CHOICES:
        raise ToolError(f"unknown level '{level}' (choose from {', '.join(LEVEL_CHOICES)})", BAD_INPUT)
    bands = sokomindplus.BANDS.get(size)
    if level != "any" and bands is None:
        sizes = ", ".join(map(str, sorted(sokomindplus.BANDS)))
        raise ToolError(f"no level bands for size {size} (only {sizes}): use --level any", BAD_INPUT)
    if out_dir is None and count != 1:
        raise ToolError("--count > 1 needs -o DIR", BAD_INPUT)
    options = {"size": size}
    any_limit = (bands[-1] if bands else ANY_TIME_LIMIT) * time_scale
    found = common.generate(
        functools.partial(_make, options=options), sokomindplus.DOMAIN_PATH,
        count=count, level=level, bands=bands, min_plan_length=sokomindplus.min_plan_length(size),
        time_scale=time_scale, base_seed=seed, jobs=jobs, check=not no_check,
        max_attempts=max_attempts, any_time_limit=any_limit,
    )
    if out_dir is None:
        emit(found.instances[0].text)
        return
    common.write_set(found, out_dir, sokomindplus.DOMAIN, options={**options, "level": level})


def _make(seed, options):
    from generators import sokomindplus

    return sokomindplus.make_problem(seed, options)


if __name__ == "__main__":
    main()

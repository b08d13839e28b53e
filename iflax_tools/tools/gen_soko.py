"""`gen-soko`: SokoMindPlus problems of a size and level, as a set with a manifest or one problem on stdout."""

import functools

import click

from ..cli import tool, version_option
from ..exitcodes import BAD_INPUT, ToolError
from ._generation import generation_options, run_generation, size_bands

ANY_TIME_LIMIT = 60.0  # seconds, for --level any on a size without bands


@click.command(name="gen-soko")
@click.option("--size", type=int, required=True, help="Grid side n (an n x n grid, no outer wall ring).")
@generation_options("sokomindplus_problem_<i>.pddl", "sizes 10, 15, 18, 20")
@version_option
@tool
def main(size, level, count, seed, jobs, cluster, time_scale, no_check, max_attempts, draws, out_dir):
    """Generate SokoMindPlus problems with the published benchmark's distribution and levels."""
    from iflax_tools.generators import sokomindplus

    if size < sokomindplus.MIN_SIZE:
        raise ToolError(f"--size must be >= {sokomindplus.MIN_SIZE}", BAD_INPUT)
    bands = size_bands(sokomindplus.BANDS, size, level)
    options = {"size": size}
    run_generation(
        functools.partial(sokomindplus.make_problem, options=options), sokomindplus.DOMAIN_PATH,
        sokomindplus.DOMAIN, options=options, bands=bands, min_plan_length=sokomindplus.min_plan_length(size),
        any_time_limit=ANY_TIME_LIMIT, level=level, count=count, seed=seed, jobs=jobs,
        time_scale=time_scale, no_check=no_check, max_attempts=max_attempts, draws=draws, out_dir=out_dir,
        cluster=cluster,
    )


if __name__ == "__main__":
    main()

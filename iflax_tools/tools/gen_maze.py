"""`gen-maze`: MazeNamo problems of a size and level, as a set with a manifest or one problem on stdout."""

import functools

import click

from ..cli import tool
from ._generation import generation_options, run_generation, size_bands


@click.command(name="gen-maze")
@click.option("--size", type=int, required=True, help="Grid side n (an n x n maze, border walls included).")
@generation_options("<domain>_problem_<i>.pddl", "sizes 8, 10, 12, 15", clock=True)
@tool
def main(size, level, count, seed, jobs, time_scale, clock, no_check, max_attempts, draws, out_dir):
    """Generate MazeNamo problems with the published benchmark's distribution and levels."""
    from generators import mazenamo

    mazenamo.check_size(size)
    bands = size_bands(mazenamo.LEVEL_BANDS, size, level)
    run_generation(
        functools.partial(mazenamo.make_instance, size), mazenamo.DOMAIN_PATH, mazenamo.DOMAIN_NAME,
        options={"size": size}, bands=bands, min_plan_length=mazenamo.min_plan_length(size),
        any_time_limit=mazenamo.ANY_TIME_LIMIT, level=level, count=count, seed=seed, jobs=jobs,
        time_scale=time_scale, clock=clock, no_check=no_check, max_attempts=max_attempts, draws=draws, out_dir=out_dir,
    )


if __name__ == "__main__":
    main()

"""`gen-containers`: containers problems (MazeNamo with tall/short containers, bottles and a posture) of a size and
level, as a set with a manifest or one problem on stdout."""

import functools

import click

from ..cli import tool
from ._generation import generation_options, run_generation, size_bands


@click.command(name="gen-containers")
@click.option("--size", type=int, required=True, help="Grid side n (an n x n grid, border walls included).")
@generation_options("<domain>_problem_<i>.pddl", "MazeNamo's bands, sizes 10 and 12", clock=True)
@tool
def main(size, level, count, seed, jobs, time_scale, clock, no_check, max_attempts, draws, out_dir):
    """Generate containers problems: MazeNamo's grids, its light boxes replaced by containers and bottles."""
    from generators import containers

    containers.check_size(size)
    bands = size_bands(containers.LEVEL_BANDS, size, level)
    run_generation(
        functools.partial(containers.make_instance, size), containers.DOMAIN_PATH, containers.DOMAIN_NAME,
        options={"size": size}, bands=bands, min_plan_length=containers.min_plan_length(size),
        any_time_limit=containers.ANY_TIME_LIMIT, level=level, count=count, seed=seed, jobs=jobs,
        time_scale=time_scale, clock=clock, no_check=no_check, max_attempts=max_attempts, draws=draws, out_dir=out_dir,
    )


if __name__ == "__main__":
    main()

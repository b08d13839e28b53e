"""`gen-logistics`: LogisticsPlus problems of a preset and level, as a set with a manifest or one on stdout."""

import functools

import click

from ..cli import tool, version_option
from ..exitcodes import BAD_INPUT, ToolError
from ._generation import generation_options, run_generation


@click.command(name="gen-logistics")
@click.option("--preset", default="train", show_default=True,
              help="train (2 cities, 3-5 locations, 2-4 packages, 1-2 goals) or test (5 cities, 8-12 "
                   "locations, 6-10 packages per city, 3-5 goals).")
@generation_options("difficultlogistics_problem_<i>.pddl", "bands per preset")
@version_option
@tool
def main(preset, level, count, seed, jobs, cluster, time_scale, no_check, max_attempts, draws, out_dir):
    """Generate LogisticsPlus problems with the published benchmark's layout, by preset and level."""
    from iflax_tools.generators import logisticsplus

    if preset not in logisticsplus.PRESETS:
        raise ToolError(f"unknown preset '{preset}' (choose from {', '.join(logisticsplus.PRESETS)})", BAD_INPUT)
    options = logisticsplus.PRESETS[preset]
    run_generation(
        functools.partial(logisticsplus.make_problem, options=options), logisticsplus.DOMAIN_PATH,
        logisticsplus.DOMAIN, options={"preset": preset, **_plain(options)}, bands=logisticsplus.BANDS[preset],
        min_plan_length=logisticsplus.min_plan_length_of, level=level, count=count, seed=seed, jobs=jobs,
        time_scale=time_scale, no_check=no_check, max_attempts=max_attempts, draws=draws, out_dir=out_dir,
        cluster=cluster,
    )


def _plain(options: dict) -> dict:
    return {k: list(v) if isinstance(v, tuple) else v for k, v in options.items()}


if __name__ == "__main__":
    main()

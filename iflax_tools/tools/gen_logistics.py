"""`gen-logistics`: LogisticsPlus problems of a preset and level, as a set with a manifest or one on stdout."""

import functools

import click

from ..cli import emit, tool
from ..exitcodes import BAD_INPUT, ToolError

LEVEL_CHOICES = ("easy", "medium", "hard", "expert", "any")


@click.command(name="gen-logistics")
@click.option("--preset", default="train", show_default=True,
              help="train (2 cities, 3-5 locations, 2-4 packages, 1-2 goals) or test (5 cities, 8-12 "
                   "locations, 6-10 packages per city, 3-5 goals).")
@click.option("--level", default="any", show_default=True,
              help="easy|medium|hard|expert (by full-problem lama-first time, bands per preset) or any.")
@click.option("--count", type=int, default=1, show_default=True, help="How many problems.")
@click.option("--seed", type=int, default=0, show_default=True, help="Base seed; same seed and options, same files.")
@click.option("--jobs", type=int, default=1, show_default=True, help="Planner checks run in parallel.")
@click.option("--time-scale", type=float, default=1.0, show_default=True,
              help="Multiply the level bands (seconds) by this, for a faster or slower machine.")
@click.option("--no-check", is_flag=True, help="Do not run the planner (only with --level any).")
@click.option("--max-attempts", type=int, default=None, help="Give up after this many draws [default: max(200, 100*count)].")
@click.option("-o", "--output", "out_dir", type=click.Path(file_okay=False), default=None,
              help="Write difficultlogistics_problem_<i>.pddl and manifest.json into this folder; without it one problem goes to stdout.")
@tool
def main(preset, level, count, seed, jobs, time_scale, no_check, max_attempts, out_dir):
    """Generate LogisticsPlus problems with the published benchmark's layout, by preset and level."""
    from generators import common, logisticsplus

    if preset not in logisticsplus.PRESETS:
        raise ToolError(f"unknown preset '{preset}' (choose from {', '.join(logisticsplus.PRESETS)})", BAD_INPUT)
    if level not in LEVEL_CHOICES:
        raise ToolError(f"unknown level '{level}' (choose from {', '.join(LEVEL_CHOICES)})", BAD_INPUT)
    if out_dir is None and count != 1:
        raise ToolError("--count > 1 needs -o DIR", BAD_INPUT)
    options = logisticsplus.PRESETS[preset]
    bands = logisticsplus.BANDS[preset]
    found = common.generate(
        functools.partial(logisticsplus.make_problem, options=options), logisticsplus.DOMAIN_PATH,
        count=count, level=level, bands=bands, min_plan_length=logisticsplus.min_plan_length_of,
        time_scale=time_scale, base_seed=seed, jobs=jobs, check=not no_check,
        max_attempts=max_attempts, any_time_limit=bands[-1] * time_scale,
    )
    if out_dir is None:
        emit(found.instances[0].text)
        return
    common.write_set(found, out_dir, logisticsplus.DOMAIN,
                     options={"preset": preset, "level": level, **_plain(options)})


def _plain(options: dict) -> dict:
    return {k: list(v) if isinstance(v, tuple) else v for k, v in options.items()}


if __name__ == "__main__":
    main()

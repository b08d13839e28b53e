"""`pick-best`: the candidate whose validation summary (an `epoch-metrics` line) fails least, then plans fastest."""

import json

import click

from ..cli import emit, output_option, read_input, tool, version_option
from ..exitcodes import BAD_INPUT, ToolError


@click.command(name="pick-best")
@click.argument("candidates", metavar="NAME=SUMMARY...", nargs=-1, required=True)
@output_option
@version_option
@tool
def main(candidates, output):
    """Print the NAME whose SUMMARY (the JSON line `epoch-metrics --reports` writes) has the lowest failure rate,
    ties broken by the lower WPT, then by the order given; every candidate's FR and WPT go to stderr."""
    rows = []
    for n, item in enumerate(candidates):
        name, sep, path = item.partition("=")
        if not sep or not name or not path:
            raise ToolError(f"a candidate is NAME=SUMMARY, got '{item}'", BAD_INPUT)
        try:
            summary = json.loads(read_input(path))
            rows.append((summary["failure_rate"], summary["wpt"], n, name))
        except (json.JSONDecodeError, KeyError, TypeError):
            raise ToolError(f"{path} is not an epoch-metrics summary", BAD_INPUT) from None
    for fr, wpt, _, name in rows:
        click.echo(f"pick-best: {name}: FR {fr:.3f}, WPT {wpt:.2f} s", err=True)
    emit(f"{min(rows)[3]}\n", output)


if __name__ == "__main__":
    main()

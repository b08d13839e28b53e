"""`pddl2graph`: PDDL problems -> graph records (JSON lines), one per problem, in argument order."""

import click

from ..cli import domain_option, emit, output_option, tool
from ..graph import dumps, task_to_graph
from ..pddl_task import load_task


@click.command(name="pddl2graph")
@domain_option
@click.argument("problems", nargs=-1, required=True, type=click.Path(allow_dash=True))
@output_option
@tool
def main(problems, domain, output):
    """Write the graph record of each PROBLEM ('-' for stdin) as one JSON line."""
    lines = [dumps(task_to_graph(load_task(p, domain))) for p in problems]
    emit("".join(lines), output)


if __name__ == "__main__":
    main()

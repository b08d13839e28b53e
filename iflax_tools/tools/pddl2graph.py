"""`pddl2graph`: PDDL problems -> graph records (JSON lines), one per problem, in argument order."""

import click

from ..cli import domain_option, emit, output_option, tool, version_option
from ..graph import dumps, task_to_graph
from ..pddl_task import load_task


@click.command(name="pddl2graph")
@domain_option
@click.argument("problems", nargs=-1, type=click.Path(allow_dash=True))
@output_option
@version_option
@tool
def main(problems, domain, output):
    """Write the graph record of each PROBLEM ('-' or none: stdin) as one JSON line. A problem read from stdin
    travels in its record ("problem_text"), so the tools down the pipe plan the same problem without a file."""
    lines = []
    for p in problems or ("-",):
        task = load_task(p, domain)
        record = task_to_graph(task)
        if task.path == "-":
            record["problem_text"] = task.to_pddl()
        lines.append(dumps(record))
    emit("".join(lines), output)


if __name__ == "__main__":
    main()

"""`comp`: the closure of an object set under the problem's domain's complementary rules."""

import click

from ..cli import domain_option, emit, output_option, read_input, tool, version_option
from ..exitcodes import BAD_INPUT, ToolError
from ..pddl_task import load_task
from ..rules import comp, require_rules, sorted_names


@click.command(name="comp")
@domain_option
@click.argument("problem", type=click.Path())
@click.option("--objects", "objects_file", required=True, type=click.Path(allow_dash=True),
              help="File with object names (one per line, or whitespace-separated); '-' for stdin.")
@output_option
@version_option
@tool
def main(problem, domain, objects_file, output):
    """Write the closure of the named objects of PROBLEM, one name per line, sorted naturally."""
    task = load_task(problem, domain)
    rules = require_rules(task)
    names = read_input(objects_file).split()
    unknown = [n for n in names if task.canonical(n) not in task.objects]
    if unknown:
        raise ToolError(f"not objects of {problem}: {' '.join(unknown[:10])}", BAD_INPUT)
    emit("".join(f"{n}\n" for n in sorted_names(comp(task, names, rules))), output)


if __name__ == "__main__":
    main()

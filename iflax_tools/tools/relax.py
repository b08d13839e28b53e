"""`relax`: a problem relaxed by one of its domain's relaxation rules (domains/<name>/rules.json), as PDDL."""

import click

from ..cli import domain_option, emit, output_option, tool, version_option
from ..pddl_task import load_task
from ..rules import relax, require_rules


@click.command(name="relax")
@domain_option
@click.argument("problem", type=click.Path(allow_dash=True))
@click.option("--rule", default=None, help="Relaxation rule name (e.g. RR2); default: the domain's default rule.")
@click.option("--list", "list_rules", is_flag=True, help="List the domain's relaxation rules instead (name, description).")
@output_option
@version_option
@tool
def main(problem, domain, rule, list_rules, output):
    """Write PROBLEM ('-' for stdin) relaxed by a rule of its domain, as canonical PDDL."""
    task = load_task(problem, domain)
    rules = require_rules(task)
    if list_rules:
        lines = [f"{name}{' (default)' if name == rules.default_relaxation else ''}\t{spec.get('description', '')}"
                 for name, spec in rules.relaxations.items()]
        emit("".join(f"{ln}\n" for ln in lines), output)
        return
    emit(relax(task, rules, rule).to_pddl(), output)


if __name__ == "__main__":
    main()

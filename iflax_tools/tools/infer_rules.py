"""`infer-rules`: recovery rules (a rules file) inferred from a domain file and sample problems of it."""

import json

import click

from ..cli import emit, output_option, tool, version_option
from ..exitcodes import BAD_INPUT, ToolError
from ..pddl_task import load_domain, load_task
from ..rules import rules_from
from ..rules_inference import infer_rules


@click.command(name="infer-rules")
@click.argument("domain", type=click.Path())
@click.argument("problems", nargs=-1, type=click.Path())
@output_option
@version_option
@tool
def main(domain, problems, output):
    """Write a rules file (JSON, the format of domains/README.md) for DOMAIN, a domain file, inferred from it and
    from PROBLEMS, sample problems of it: the delete relaxation, a relaxation per kind of obstacle (the default
    where there is one), complementary pairs from the binary init facts, neighbour predicates and keep rules. Save
    it as domains/<name>/rules.json, or give it to `plan3r --rules FILE`; `plan3r` infers the same from each
    problem when its domain has no rules file."""
    dom = load_domain(domain)
    tasks = [load_task(p, domain) for p in problems]
    foreign = [t.path for t in tasks if t.domain.name != dom.name]
    if foreign:
        raise ToolError(f"{foreign[0]} is a problem of domain '{tasks[0].domain.name}', not '{dom.name}'", BAD_INPUT)
    if not tasks:
        click.echo("infer-rules: no problems given: no complementary pairs or neighbours (they are read off "
                   "the init)", err=True)
    data = infer_rules(dom.path, dom.name, tasks)
    rules_from(data, "inferred")
    emit(json.dumps(data, indent=2) + "\n", output)


if __name__ == "__main__":
    main()

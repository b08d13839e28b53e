"""`split-problems`: a folder of problems of one domain split into training and validation parts, by a seed."""

import random
import re
from pathlib import Path

import click

from ..cli import tool, version_option
from ..exitcodes import BAD_INPUT, DOMAIN_NOT_FOUND, ToolError
from ..files import atomic_write
from ..pddl_task import domain_name_of, load_domain, natural_key, read_text

_DEFINES_DOMAIN = re.compile(r"\(\s*define\s*\(\s*domain\s", re.IGNORECASE)


@click.command(name="split-problems")
@click.argument("folder", type=click.Path())
@click.option("--domain", "domain_file", required=True, type=click.Path(dir_okay=False),
              help="The domain file every problem must be of.")
@click.option("--val-share", type=float, default=0.2, show_default=True,
              help="The share of the problems held out for validation (at least one of two or more).")
@click.option("--seed", type=int, default=0, show_default=True, help="The shuffle's seed: same seed, same split.")
@click.option("-o", "--out-dir", required=True, type=click.Path(file_okay=False),
              help="Write train.txt and val.txt here: the problems' file stems, one a line, in natural order.")
@version_option
@tool
def main(folder, domain_file, val_share, seed, out_dir):
    """Split the *.pddl problems of FOLDER into a training and a validation part; refuse a folder with no
    problem or with a problem of another domain."""
    if not 0 <= val_share < 1:
        raise ToolError(f"--val-share must be in [0, 1), got {val_share:g}", BAD_INPUT)
    if not Path(folder).is_dir():
        raise ToolError(f"not a folder: {folder}", BAD_INPUT)
    domain = load_domain(domain_file)
    paths = sorted(Path(folder).glob("*.pddl"), key=lambda p: natural_key(p.stem))
    problems = [p for p in paths if not _DEFINES_DOMAIN.search(read_text(p)[:4000])]  # a domain file beside them
    if not problems:
        raise ToolError(f"no problem files (*.pddl) in {folder}", BAD_INPUT)
    for path in problems:
        name = domain_name_of(read_text(path))
        if name.lower() != domain.name.lower():
            raise ToolError(f"{path} is a problem of domain '{name}', not '{domain.name}' ({domain_file})",
                            DOMAIN_NOT_FOUND)
    stems = [p.stem for p in problems]
    shuffled = list(stems)
    random.Random(seed).shuffle(shuffled)
    n_val = max(round(val_share * len(stems)), 1 if val_share > 0 and len(stems) > 1 else 0)
    val = set(shuffled[:n_val])
    order = lambda names: "".join(f"{n}\n" for n in sorted(names, key=natural_key))  # noqa: E731
    atomic_write(Path(out_dir) / "val.txt", order(val))
    atomic_write(Path(out_dir) / "train.txt", order(set(stems) - val))
    click.echo(f"split-problems: {len(stems)} problems of '{domain.name}': {len(stems) - n_val} for training, "
               f"{n_val} for validation (seed {seed})", err=True)


if __name__ == "__main__":
    main()

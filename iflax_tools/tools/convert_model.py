"""`convert-model`: rewrite a model file (a legacy torch .pt, or an .npz) as an .npz model file, unchanged."""

import click

from ..cli import output_option, tool, version_option
from ..exitcodes import BAD_INPUT, ToolError
from ..model_file import read, write


@click.command(name="convert-model")
@click.argument("model", type=click.Path(dir_okay=False))
@output_option
@version_option
@tool
def main(model, output):
    """Write MODEL's weights, Adam state, vocabulary and history to -o FILE in the .npz model format."""
    if not output or output == "-":
        raise ToolError("needs -o FILE (a model file is binary)", BAD_INPUT)
    write(output, read(model))


if __name__ == "__main__":
    main()

"""`scene2pddl`: a robot's scene (JSON) as a containers problem, or a MazeNamo one when it holds no container
and no bottle."""

import json

import click

from ..cli import emit, output_option, read_input, tool, version_option
from ..exitcodes import BAD_INPUT, ToolError
from ..scene import parse_scene, to_pddl


@click.command(name="scene2pddl")
@click.argument("scene_file", metavar="SCENE", type=click.Path(allow_dash=True), default="-")
@click.option("--name", default=None, help="Problem name (default: the scene's \"name\", else <domain>_problem).")
@output_option
@version_option
@tool
def main(scene_file, name, output):
    """Write the PDDL problem of SCENE ('-': stdin; the schema: domains/README.md, "Scenes"). A malformed scene,
    overlapping objects, an object outside the grid, an unknown class or an unreachable goal cell is refused
    with one line and exit 40; nothing is written."""
    text = read_input(scene_file)
    try:
        data = json.loads(text)
    except json.JSONDecodeError as err:
        raise ToolError(f"{scene_file} is not JSON: {err.msg} (line {err.lineno})", BAD_INPUT) from None
    scene = parse_scene(data)
    problem = name or (data.get("name") if isinstance(data.get("name"), str) else None)
    emit(to_pddl(scene, problem), output)


if __name__ == "__main__":
    main()

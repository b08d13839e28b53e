"""comp: closure under the complementary rules, names sorted naturally, errors."""

from click.testing import CliRunner

from iflax_tools import exitcodes
from iflax_tools.tools.comp import main

from conftest import TEST_DATA, run_tool

MAZE = TEST_DATA / "lower" / "maze3x3.pddl"
TINY = TEST_DATA / "tiny" / "problem.pddl"


def test_closure_of_an_obstacle_and_a_cell(tmp_path):
    names = tmp_path / "names.txt"
    names.write_text("o2\np1\n")
    result = CliRunner().invoke(main, ["--objects", str(names), str(MAZE)])
    assert result.exit_code == 0, result.output
    assert result.output == "o1\no2\no3\np1\np3\n"


def test_objects_from_stdin_as_a_real_tool():
    proc = run_tool("comp", "--objects", "-", MAZE, input="P3 r\n")
    assert proc.returncode == 0 and proc.stdout.split() == ["o2", "o3", "p3", "r"]


def test_unknown_objects_and_missing_rules_are_errors(tmp_path):
    result = CliRunner().invoke(main, ["--objects", "-", str(MAZE)], input="o1 nowhere\n")
    assert result.exit_code == exitcodes.BAD_INPUT and "nowhere" in result.output
    result = CliRunner().invoke(main, ["--objects", "-", str(TINY)], input="r1\n")
    assert result.exit_code == exitcodes.NO_RULES

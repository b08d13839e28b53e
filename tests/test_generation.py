"""iflax_tools/tools/_generation.py: the options and flow that gen-maze, gen-soko and gen-logistics share."""

import pytest
from click.testing import CliRunner

from iflax_tools.exitcodes import BAD_INPUT
from iflax_tools.tools import gen_logistics, gen_maze, gen_soko

TOOLS = [(gen_maze.main, ["--size", "10"]), (gen_soko.main, ["--size", "10"]),
         (gen_logistics.main, ["--preset", "train"])]


@pytest.mark.parametrize("main,own", TOOLS, ids=["gen-maze", "gen-soko", "gen-logistics"])
def test_level_all_needs_an_output_pattern_with_level(main, own, tmp_path):
    runner = CliRunner()
    res = runner.invoke(main, own + ["--level", "all"])
    assert res.exit_code == BAD_INPUT and "need -o DIR" in res.output
    res = runner.invoke(main, own + ["--level", "all", "-o", str(tmp_path / "x")])
    assert res.exit_code == BAD_INPUT and "with {level} in it" in res.output
    res = runner.invoke(main, own + ["--level", "nope"])
    assert res.exit_code == BAD_INPUT and "(choose from easy, medium, hard, expert, any, all)" in res.output
    assert not (tmp_path / "x").exists()

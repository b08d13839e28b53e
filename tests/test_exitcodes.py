"""The exit-code table: one place in the code, one table in the README, FD's blocks of meaning."""

import re

from conftest import ROOT
from iflax_tools import exitcodes


def test_readme_table_matches_code():
    readme = (ROOT / "README.md").read_text()
    rows = dict(re.findall(r"^\| (\d+) \| `[A-Z_]+` \| (.+?) \|$", readme, re.M))
    assert {int(k): v for k, v in rows.items()} == exitcodes.EXIT_CODES


def test_blocks_follow_fast_downward():
    assert exitcodes.UNSOLVABLE in range(10, 20) and exitcodes.UNSOLVED in range(10, 20)
    assert exitcodes.TIMEOUT in range(20, 30) and exitcodes.OUT_OF_MEMORY in range(20, 30)
    assert exitcodes.PLANNER_ERROR in range(30, 40)
    assert all(c in range(40, 50) for c in (exitcodes.BAD_INPUT, exitcodes.DOMAIN_NOT_FOUND, exitcodes.MODEL_ERROR))


def test_the_makefiles_named_exit_codes_are_the_tools_and_no_recipe_uses_a_bare_one():
    makefiles = [ROOT / "Makefile", *sorted((ROOT / "mk").glob("*.mk"))]
    text = "\n".join(p.read_text() for p in makefiles)
    named = {name: int(code) for name, code in re.findall(r"^EXIT_([A-Z_]+) := (\d+)$", text, re.M)}
    assert named and all(getattr(exitcodes, name) == code for name, code in named.items())
    assert not re.search(r"-eq \d", text)  # every accepted code by its name

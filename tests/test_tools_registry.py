"""Every tool is registered once: TOOLS, the console scripts in pyproject.toml and the bin/ launchers agree."""

import importlib
import re

import pytest

from conftest import BIN, ROOT, run_tool
from iflax_tools.tools import TOOLS


def test_pyproject_scripts_match_registry():
    text = (ROOT / "pyproject.toml").read_text()
    scripts = dict(re.findall(r'^([a-z0-9-]+) = "iflax_tools\.tools\.([a-z0-9_]+):main"$', text, re.M))
    assert scripts == TOOLS


def test_bin_launchers_match_registry():
    links = {p.name for p in BIN.iterdir() if p.is_symlink()}
    assert links == set(TOOLS)
    assert all((BIN / name).resolve() == (BIN / "_launch").resolve() for name in links)


@pytest.mark.parametrize("name", sorted(TOOLS))
def test_every_tool_has_a_click_main_and_help(name):
    module = importlib.import_module(f"iflax_tools.tools.{TOOLS[name]}")
    assert callable(module.main)
    res = run_tool(name, "--help")
    assert res.returncode == 0 and "Usage:" in res.stdout and res.stderr == ""

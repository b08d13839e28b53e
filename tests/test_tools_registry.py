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


def test_every_tool_says_its_version():
    from click.testing import CliRunner

    from iflax_tools import __version__

    for name, module_name in sorted(TOOLS.items()):
        result = CliRunner().invoke(importlib.import_module(f"iflax_tools.tools.{module_name}").main, ["--version"],
                                    prog_name=name)
        assert result.exit_code == 0 and result.output == f"{name} {__version__}\n", (name, result.output)
    proc = run_tool("plan3r", "--version")  # and through the bin/ launcher, as a user types it
    assert proc.returncode == 0 and proc.stdout == f"plan3r {__version__}\n" and proc.stderr == ""


def test_a_launcher_without_the_venv_says_so_and_exits_127(tmp_path):
    import shutil
    import subprocess

    (tmp_path / "bin").mkdir()
    shutil.copy(BIN / "_launch", tmp_path / "bin" / "_launch")
    (tmp_path / "bin" / "plan").symlink_to("_launch")
    proc = subprocess.run([str(tmp_path / "bin" / "plan"), "--version"], capture_output=True, text=True)
    assert proc.returncode == 127 and proc.stdout == ""
    assert len(proc.stderr.strip().splitlines()) == 1 and "make install" in proc.stderr

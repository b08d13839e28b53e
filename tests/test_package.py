"""The wheel as a user installs it: a fresh venv, `pip install <wheel>` without torch and ray, the quick-start
pipeline from a folder outside the checkout, and the extras named where a tool needs one."""

import os
import shutil
import subprocess
import sys
import zipfile

import pytest

import iflax_tools

from conftest import ROOT

PIPELINE = "pddl2graph p.pddl | score | plan3r --budget 30 > plan.txt && validate p.pddl plan.txt"


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """Return (venv bin folder, a working folder outside the checkout) with the built wheel installed."""
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src"  # built from a copy of what the wheel takes: setuptools writes build/ beside its input
    (src / "data").mkdir(parents=True)
    shutil.copy(ROOT / "pyproject.toml", src)
    for part in ("iflax_tools", "generators", "domains", "data/models"):
        shutil.copytree(ROOT / part, src / part, ignore=shutil.ignore_patterns("__pycache__"))
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "--no-build-isolation", "-w",
                    str(tmp / "dist"), str(src)], check=True, capture_output=True, timeout=300)
    wheel = next((tmp / "dist").glob("iflax_tools-*.whl"))
    subprocess.run([sys.executable, "-m", "venv", str(tmp / "venv")], check=True, capture_output=True, timeout=300)
    pip = subprocess.run([str(tmp / "venv" / "bin" / "python"), "-m", "pip", "install", "--quiet", "-c",
                          str(ROOT / "constraints.txt"), str(wheel)], capture_output=True, text=True, timeout=600)
    assert pip.returncode == 0, pip.stderr[-2000:]
    work = tmp / "elsewhere"
    work.mkdir()
    shutil.copy(ROOT / "data" / "mazenamo" / "val" / "mazenamo_problem_0.pddl", work / "p.pddl")
    return tmp / "venv" / "bin", work, wheel


def _sh(installed, command):
    bin_dir, work, _ = installed
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "IFLAX_DOMAINS", "VIRTUAL_ENV")}
    env["PATH"] = f"{bin_dir}:/usr/bin:/bin"
    return subprocess.run(["bash", "-eo", "pipefail", "-c", command], cwd=work, env=env, capture_output=True,
                          text=True, timeout=600)


def test_the_wheel_carries_domains_models_and_generators_inside_the_package(installed):
    names = zipfile.ZipFile(installed[2]).namelist()
    assert "iflax_tools/domains/mazenamo/domain.pddl" in names and "iflax_tools/models/mazenamo.npz" in names
    assert "iflax_tools/generators/common.py" in names
    info = f"iflax_tools-{iflax_tools.__version__}.dist-info"  # the version CHANGELOG.md names last
    assert {n.split("/")[0] for n in names} <= {"iflax_tools", info}  # no top-level name
    metadata = zipfile.ZipFile(installed[2]).read(f"{info}/METADATA").decode()
    requires = [line for line in metadata.splitlines() if line.startswith("Requires-Dist:")]
    assert all("extra ==" in line for line in requires if line.split()[1].startswith(("torch", "ray")))


def test_the_quick_start_pipeline_runs_from_another_folder_without_torch_and_ray(installed):
    res = _sh(installed, "python -c 'import torch' 2>/dev/null && exit 3; python -c 'import ray' 2>/dev/null "
                         f"&& exit 4; {PIPELINE}")
    assert res.returncode == 0, res.stderr[-2000:]
    assert "valid plan" in res.stdout + res.stderr
    gen = _sh(installed, "gen-maze --size 6 --level any --seed 3 -o maze && plan maze/*.pddl > /dev/null")
    assert gen.returncode == 0, gen.stderr[-2000:]


@pytest.mark.parametrize("command, code, extra", [
    ("score --init --domain mazenamo -o m.npz", 2, "iflax-tools[train]"),
    ("pddl2graph p.pddl > g.jsonl && plan p.pddl --report r.json > /dev/null && label r.json > l.jsonl && "
     "train-step -m $(python -c 'from iflax_tools.files import shipped_dir; print(shipped_dir(\"models\"))')"
     "/mazenamo.npz -o n.npz g.jsonl l.jsonl", 2, "iflax-tools[train]"),
    ("pddl2graph p.pddl | score | plan3r --out-dir out --cluster local", 31, "iflax-tools[cluster]"),
])
def test_a_tool_that_needs_an_extra_names_it_in_one_line(installed, command, code, extra):
    res = _sh(installed, command)
    assert res.returncode == code and extra in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1, res.stderr

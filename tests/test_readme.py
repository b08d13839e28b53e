"""The README's commands run as written: every ```sh block, from the repository root, with bash -e."""

import os
import re
import subprocess
import sys

import pytest

from conftest import BIN, ROOT

README = (ROOT / "README.md").read_text()
BLOCKS = re.findall(r"^```sh\n(.*?)^```$", README, re.S | re.M)
PYTHON_BLOCKS = re.findall(r"^```python\n(.*?)^```$", README, re.S | re.M)


def test_the_readme_has_runnable_blocks_and_tags_every_other_one():
    assert len(BLOCKS) >= 5 and PYTHON_BLOCKS
    fences = re.findall(r"^```(\w*)$", README, re.M)
    openings = fences[0::2]
    assert all(tag in ("sh", "python", "text") for tag in openings), "an untagged block: sh or python (tested), text"


@pytest.mark.parametrize("block", BLOCKS, ids=[b.splitlines()[0][:40] for b in BLOCKS])
def test_a_readme_block_runs(block, tmp_path):
    env = {**os.environ, "PATH": f"{BIN}:{os.environ['PATH']}", "TMPDIR": str(tmp_path),
           "DEMO": str(tmp_path / "demo")}  # make demo's folder, so that the run leaves the checkout as it was
    proc = subprocess.run(["bash", "-eo", "pipefail", "-c", block], cwd=ROOT, env=env, capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]


@pytest.mark.parametrize("block", PYTHON_BLOCKS)
def test_a_readme_python_example_runs(block):
    proc = subprocess.run([sys.executable, "-c", block], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]

"""The README is a short manual in the present tense: no work diary, and short enough to read."""

import re

from conftest import ROOT

README = (ROOT / "README.md").read_text()
DIARY = re.compile(r"session|issue [0-9]|item [0-9]", re.I)


def test_the_readme_keeps_no_diary():
    hits = [f"{n}: {line}" for n, line in enumerate(README.splitlines(), 1) if DIARY.search(line)]
    assert not hits, "the README says session, issue N or item N:\n" + "\n".join(hits)


def test_the_readme_is_at_most_250_lines():
    assert len(README.splitlines()) <= 250, f"the README has {len(README.splitlines())} lines"

"""The README is a short manual in the present tense: no work diary, short enough to read, and its results are the
results files' own numbers."""

import re

from conftest import ROOT
from iflax_tools.cli import parse_records
from iflax_tools.tools.readme_tables import BLOCK, regenerate
from iflax_tools.tools.tables import machine_factor

README = (ROOT / "README.md").read_text()
DIARY = re.compile(r"session|issue [0-9]|item [0-9]", re.I)


def test_the_readme_keeps_no_diary():
    hits = [f"{n}: {line}" for n, line in enumerate(README.splitlines(), 1) if DIARY.search(line)]
    assert not hits, "the README says session, issue N or item N:\n" + "\n".join(hits)


def test_the_readme_is_at_most_250_lines():
    assert len(README.splitlines()) <= 250, f"the README has {len(README.splitlines())} lines"


def test_every_number_of_the_results_summary_is_in_the_files_it_names():
    """Each block of the README's results section (a paragraph or table, from one bold heading to the next) names
    the results/*.md files it comes from; each of its decimal numbers must be in one of them or in the paper's rows."""
    section = BLOCK.sub("", README[README.index("## Results"):README.index("## Where to read more")])
    paper = (ROOT / "data" / "paper" / "results.jsonl").read_text()
    checked = 0
    for block in re.split(r"\n(?=\*\*)", section):
        files = re.findall(r"`(results/[\w.-]+\.md)`", block)
        text = "".join((ROOT / f).read_text() for f in files)
        numbers = re.findall(r"(?<![\w.])\d+\.\d+(?![\w.])", block)
        missing = [n for n in numbers if n not in text and n not in paper]
        assert not missing, f"README numbers not in {files or 'any named results file'}: {missing}"
        checked += len(numbers)
    assert checked >= 15


def test_the_readme_tables_are_what_their_rows_files_give():
    """The generated tables (between `readme-tables` markers) are `make readme`'s output from the committed rows."""
    assert len(BLOCK.findall(README)) >= 3
    paper_path = ROOT / "data" / "paper" / "results.jsonl"
    fresh = regenerate(README, ROOT, machine_factor(ROOT / "results" / "machine-factor.json"),
                       parse_records(paper_path.read_text(), paper_path))
    stale = [n for n, (old, new) in enumerate(zip(README.splitlines(), fresh.splitlines()), 1) if old != new]
    assert fresh == README, f"README lines {stale[:5]} differ from their rows files: run make readme"

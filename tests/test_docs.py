"""The README is a short manual in the present tense: no work diary, short enough to read, and its results are the
results files' own numbers."""

import re

import pytest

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
        files = re.findall(r"`(results/[\w./-]+\.md)`", block)
        text = "".join((ROOT / f).read_text() for f in files)
        numbers = re.findall(r"(?<![\w.])\d+\.\d+(?![\w.])", block)
        missing = [n for n in numbers if n not in text and n not in paper]
        assert not missing, f"README numbers not in {files or 'any named results file'}: {missing}"
        checked += len(numbers)
    assert checked >= 15


@pytest.mark.parametrize("page", ["README.md", "docs/results.md"])
def test_the_generated_tables_are_what_their_rows_files_give(page):
    """The generated tables (between `readme-tables` markers) are `make readme`'s output from the committed rows."""
    text = (ROOT / page).read_text()
    assert len(BLOCK.findall(text)) >= 2
    paper_path = ROOT / "data" / "paper" / "results.jsonl"
    fresh = regenerate(text, ROOT, machine_factor(ROOT / "results" / "machine-factor.json"),
                       parse_records(paper_path.read_text(), paper_path))
    stale = [n for n, (old, new) in enumerate(zip(text.splitlines(), fresh.splitlines()), 1) if old != new]
    assert fresh == text, f"{page} lines {stale[:5]} differ from their rows files: run make readme"


def test_the_headline_tables_read_the_table_make_eval_writes():
    """The README's MazeNamo summary and the headline of docs/results.md are generated from results/mazenamo.jsonl,
    the rows `make eval` writes, and show its iflax: the method that plans with the default scorer."""
    for text in (README, (ROOT / "docs" / "results.md").read_text()):
        first = BLOCK.search(text)["spec"].split()
        assert first[0] == "results/mazenamo.jsonl"
        assert "iflax" in first[first.index("--methods") + 1].split(",")

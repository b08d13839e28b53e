"""`coverage`: objects the threshold schedule admits before a known plan's objects are all in."""

import json
import xml.etree.ElementTree as ET

import pytest
from click.testing import CliRunner

from conftest import TEST_DATA, assert_refused, run_tool
from iflax_tools.coverage import problem_coverage, summarize
from iflax_tools.exitcodes import BAD_INPUT
from iflax_tools.tools.coverage import main

DETOUR = TEST_DATA / "tiny" / "detour.pddl"
# g is the goal object; a plan uses a and c; the schedule (0.81, 0.9) admits a first, b at 0.81*0.9^4 = 0.531,
# c at 0.81*0.9^9 = 0.314: c comes in with the third set, after b, so 4 objects are admitted for an oracle of 3.
SCORED = {"problem": "/p", "objects": ["g", "a", "b", "c", "d"], "goal_objects": ["g"],
          "scores": [0.2, 0.9, 0.55, 0.32, 0.1]}
MASK = [0, 1, 0, 1, 0]


def test_problem_coverage_follows_the_schedule():
    row = problem_coverage(SCORED, MASK)
    assert (row["oracle"], row["admitted"], row["step"], row["last_rank"]) == (3, 4, 2, 4)
    assert row["q"] == pytest.approx(0.81 * 0.9**9, abs=1e-6) and not row["full"]
    first = row["grid"][0]  # q = 0.81: {g, a}, both needed
    assert (first["admitted"], first["precision"], first["recall"]) == (2, 1.0, pytest.approx(2 / 3, abs=1e-4))
    # a plan that needs d (score 0.1, below every threshold of the grid) is covered only by the full set
    late = problem_coverage(SCORED, [0, 1, 0, 0, 1])
    assert late["full"] and late["admitted"] == 5 and late["last_rank"] == 5


def test_summary_ratios():
    rows = [problem_coverage(SCORED, MASK), problem_coverage(SCORED, [0, 1, 0, 0, 0])]
    s = summarize(rows)
    assert s["problems"] == 2
    assert s["ratio_median"] == pytest.approx((4 / 3 + 1.0) / 2)
    assert s["within_1_5"] == 1.0 and s["full_share"] == 0.0
    assert s["grid"][0]["covered"] == 0.5  # only the second problem is covered at q = 0.81


def _files(tmp_path, scored=SCORED, mask=MASK):
    s = tmp_path / "scored.jsonl"
    s.write_text(json.dumps(scored) + "\n" + json.dumps({**scored, "problem": "/unlabelled"}) + "\n")
    lab = tmp_path / "labels.jsonl"
    lab.write_text(json.dumps({"format": "iflax-label", "version": 1, "problem": "/p", "objects": scored["objects"],
                               "mask": mask, "source": "full-lama", "plan_length": 2}) + "\n")
    return s, lab


def test_cli_writes_rows_table_and_picture(tmp_path):
    scored, labels = _files(tmp_path)
    svg, md = tmp_path / "c.svg", tmp_path / "c.md"
    result = CliRunner().invoke(main, [f"mine={scored}", str(scored), "--labels", str(labels),
                                       "--svg", str(svg), "--markdown", str(md)])
    assert result.exit_code == 0, result.output
    lines = [json.loads(x) for x in result.stdout.splitlines()]
    assert [x["model"] for x in lines] == ["mine", str(scored)]
    assert [r["problem"] for r in lines[0]["problems"]] == ["/p"]
    assert "skipped 1 problem(s) without a label" in result.stderr
    assert svg.read_text().startswith("<svg") and svg.read_text().count("<polyline") == 2 * 2 + 1
    table = md.read_text().splitlines()
    assert len(table) == 4 and table[2].startswith("| mine | 1 | 3 | 4 | 1.33 |")


def test_the_svg_is_xml_whatever_the_model_is_called(tmp_path):
    scored, labels = _files(tmp_path)
    svg = tmp_path / "c.svg"
    result = CliRunner().invoke(main, [f"R&D<x>={scored}", "--labels", str(labels), "--svg", str(svg)])
    assert result.exit_code == 0, result.output
    root = ET.fromstring(svg.read_text())
    assert any((t.text or "").startswith("■ R&D<x>") for t in root.iter("{http://www.w3.org/2000/svg}text"))


def test_cli_refuses_bad_input(tmp_path):
    scored, labels = _files(tmp_path)
    assert_refused("coverage", CliRunner().invoke(main, [str(labels), "--labels", str(labels)]), BAD_INPUT,
                   "not a scored graph record")
    other = tmp_path / "other.jsonl"
    other.write_text(json.dumps({**SCORED, "problem": "/q"}) + "\n")
    assert_refused("coverage", CliRunner().invoke(main, [str(other), "--labels", str(labels)]), BAD_INPUT,
                   "no scored problem has a label")
    wrong = tmp_path / "wrong.jsonl"
    wrong.write_text(json.dumps({**SCORED, "objects": ["g", "a", "b", "c", "e"]}) + "\n")
    assert_refused("coverage", CliRunner().invoke(main, [str(wrong), "--labels", str(labels)]), BAD_INPUT,
                   "list different objects")
    assert_refused("coverage", CliRunner().invoke(main, [str(scored), "--labels", str(scored)]), BAD_INPUT,
                   "not a label record")


def test_real_pipeline_from_plans_to_coverage(tmp_path):
    """plan (lama-first and optimal) -> label (--needed) and pddl2graph | score -> coverage, as subprocesses."""
    model = tmp_path / "m.npz"
    assert run_tool("score", "--init", "--domain", TEST_DATA / "tiny" / "domain.pddl", "-o", model).returncode == 0
    graphs = run_tool("pddl2graph", DETOUR)
    scored = run_tool("score", "-m", model, input=graphs.stdout)
    assert scored.returncode == 0, scored.stderr
    (tmp_path / "scored.jsonl").write_text(scored.stdout)
    opt = run_tool("plan", "--alias", "seq-opt-lmcut", DETOUR, "--report", tmp_path / "opt.json")
    assert opt.returncode == 0 and json.loads((tmp_path / "opt.json").read_text())["method"] == "seq-opt-lmcut"
    label = run_tool("label", tmp_path / "opt.json", "-o", tmp_path / "labels.jsonl")
    assert label.returncode == 0, label.stderr
    assert json.loads((tmp_path / "labels.jsonl").read_text())["source"] == "full-seq-opt-lmcut"
    cov = run_tool("coverage", tmp_path / "scored.jsonl", "--labels", tmp_path / "labels.jsonl")
    assert cov.returncode == 0, cov.stderr
    row = json.loads(cov.stdout)["problems"][0]
    assert row["oracle"] == 4 and 4 <= row["admitted"] <= 5  # a, bot, c, d (b is not needed)

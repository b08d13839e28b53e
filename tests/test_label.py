"""`label`: plan files and plan reports -> label records over the graph's objects."""

import json

import pytest
from click.testing import CliRunner

from conftest import TEST_DATA, assert_refused, run_tool
from iflax_tools.exitcodes import BAD_INPUT, INVALID_PLAN, UNSOLVED
from iflax_tools.graph import dumps, task_to_graph
from iflax_tools.labels import label_record, plan_arguments, source_of
from iflax_tools.pddl_task import load_task
from iflax_tools.tools.label import main

TINY = TEST_DATA / "tiny" / "problem.pddl"
OBJECTS = ["Key", "bot", "junk", "r1", "r2", "r3", "r4"]
USED = [1, 1, 0, 1, 1, 1, 0]  # junk and r4 are distractors


@pytest.fixture(scope="module")
def planned(tmp_path_factory):
    """A real `plan` run on the tiny problem: (report path, plan path)."""
    folder = tmp_path_factory.mktemp("plan")
    proc = run_tool("plan", TINY, "--report", folder / "report.json", "-o", folder / "plan.txt")
    assert proc.returncode == 0, proc.stderr
    return folder / "report.json", folder / "plan.txt"


def invoke(*args, input=None):
    return CliRunner().invoke(main, [str(a) for a in args], input=input)


def test_label_from_a_plan_report(planned):
    result = invoke(planned[0])
    assert result.exit_code == 0, result.output
    rec = json.loads(result.stdout)
    assert rec == {"format": "iflax-label", "version": 1, "problem": str(TINY), "objects": OBJECTS,
                   "mask": USED, "source": "full-lama", "plan_length": 5}


def test_bare_plan_with_problem_or_graph_and_stdin(planned, tmp_path):
    by_problem = json.loads(invoke("--problem", TINY, planned[1]).stdout)
    graph = tmp_path / "g.jsonl"
    graph.write_text(dumps(task_to_graph(load_task(TINY))))
    by_graph = json.loads(invoke("--graph", graph, "-", input=planned[1].read_text()).stdout)
    assert by_problem == by_graph
    assert by_problem["mask"] == USED and by_problem["source"] == "full-lama"


def test_source_from_report_and_override(planned, tmp_path):
    report = json.loads(planned[0].read_text())
    report.update(method="iflax", stage="restart")
    path = tmp_path / "r.json"
    path.write_text(json.dumps(report))
    assert json.loads(invoke(path).stdout)["source"] == "plan3r:restart"
    assert json.loads(invoke(path, "--source", "mine").stdout)["source"] == "mine"


def test_plan_objects_are_matched_case_insensitively():
    rec = label_record("/p", ["Key", "R1"], ["(MOVE key r1)"], "full-lama")
    assert rec["mask"] == [1, 1]
    assert plan_arguments(["(a x y)", "(b)"]) == ["x", "y"]
    assert source_of({"method": "lama", "stage": "full"}) == "full-lama"
    assert source_of({"method": "iflax", "stage": "initial"}) == "plan3r:initial"


def test_refusals(planned, tmp_path):
    report = json.loads(planned[0].read_text())
    unsolved, invalid = tmp_path / "unsolved.json", tmp_path / "invalid.json"
    unsolved.write_text(json.dumps({**report, "status": "timeout", "plan": []}))
    invalid.write_text(json.dumps({**report, "status": "invalid", "valid": False}))
    foreign = tmp_path / "foreign.json"
    foreign.write_text('{"format": "something-else"}')
    stranger = tmp_path / "stranger.txt"
    stranger.write_text("(move bot r1 r9)\n")
    assert_refused("label", invoke(unsolved), UNSOLVED, "no plan")
    assert_refused("label", invoke(invalid), INVALID_PLAN, "invalid")
    assert_refused("label", invoke(foreign), BAD_INPUT, "not an iflax-plan-report")
    assert_refused("label", invoke(planned[1]), BAD_INPUT, "--graph or --problem")
    assert_refused("label", invoke("--problem", TINY, stranger), BAD_INPUT, "'r9'")
    assert_refused("label", invoke("--problem", TINY, "-", input="move bot r1\n"), BAD_INPUT, "malformed plan line")
    assert_refused("label", invoke("--problem", TINY, "-", input=""), BAD_INPUT, "empty")


def test_real_subprocess_to_file(planned, tmp_path):
    proc = run_tool("label", planned[0], "-o", tmp_path / "l.jsonl")
    assert proc.returncode == 0 and proc.stdout == ""
    assert json.loads((tmp_path / "l.jsonl").read_text())["mask"] == USED


def test_many_reports_skip_unsolved(tmp_path):
    """Several reports in one call: solved ones give label lines, unsolved ones are skipped and counted."""
    from iflax_tools.tools.label import main as label_cmd

    dom = str(TEST_DATA / "pigeons-domain.pddl")
    good = {"format": "iflax-plan-report", "version": 1, "status": "solved", "stage": "expansion", "method": "iflax",
            "problem": str(TEST_DATA / "pigeons-3.pddl"), "domain": dom,
            "plan": ["(place b0 h0)", "(place b1 h1)", "(place b2 h2)"]}
    bad = dict(good, status="unsolved", plan=[])
    (tmp_path / "a.json").write_text(json.dumps(good))
    (tmp_path / "b.json").write_text(json.dumps(bad))
    res = CliRunner().invoke(label_cmd, ["--skip-unsolved", str(tmp_path / "a.json"), str(tmp_path / "b.json")])
    assert res.exit_code == 0, res.output
    (line,) = [json.loads(x) for x in res.stdout.splitlines()]
    assert line["source"] == "plan3r:expansion" and sum(line["mask"]) == 6
    assert "skipped 1 of 2" in res.stderr
    res = CliRunner().invoke(label_cmd, [str(tmp_path / "a.json"), str(tmp_path / "b.json")])
    assert res.exit_code == 12


def test_needed_drops_an_object_the_plan_could_do_without(tmp_path):
    """A plan that goes a -> b -> a -> c -> d names b; without b the sub-task still has a plan (a -> c -> d)."""
    detour = TEST_DATA / "tiny" / "detour.pddl"
    plan = tmp_path / "detour.plan"
    plan.write_text("(move bot a b)\n(move bot b a)\n(move bot a c)\n(move bot c d)\n")
    plain = json.loads(invoke("--problem", detour, plan).stdout)
    needed = invoke("--needed", "--problem", detour, plan)
    assert needed.exit_code == 0, needed.output
    rec = json.loads(needed.stdout)
    assert plain["objects"] == rec["objects"] == ["a", "b", "bot", "c", "d"]
    assert plain["mask"] == [1, 1, 1, 1, 1] and rec["mask"] == [1, 0, 1, 1, 1]
    assert rec["source"] == "full-lama+needed" and rec["plan_length"] == 2
    assert_refused("label", invoke("--needed", "--graph", tmp_path / "none.jsonl", "-", input=plan.read_text()),
                   BAD_INPUT, "--needed plans again, so it needs the problem file")

"""expand: the plan on success, the stuck state as JSON otherwise, and a record without scores."""

import json

from click.testing import CliRunner

from iflax_tools import exitcodes, planner
from iflax_tools.pddl_task import load_task
from iflax_tools.planner import parse_plan
from iflax_tools.tools.expand import main
from iflax_tools.validator import validate

from conftest import ROOT, TEST_DATA, run_tool
from lower_records import plan_based_record, uniform_record

MAZE = TEST_DATA / "lower" / "maze3x3.pddl"
BIG = ROOT / "data" / "mazenamo" / "test" / "12x12-medium" / "mazenamo_problem_0.pddl"


def test_perfect_scores_give_a_valid_plan(tmp_path):
    rec, _ = plan_based_record(MAZE)
    proc = run_tool("expand", "-", input=json.dumps(rec) + "\n")
    assert proc.returncode == 0, proc.stderr
    assert validate(rec["domain"], rec["problem"], parse_plan(proc.stdout)).valid


def test_stuck_state_is_json_with_both_sets_and_exit_12(tmp_path):
    rec = tmp_path / "rec.json"
    uniform_record(BIG, 0.5, rec)
    # The first call in a process loads the translator's modules (0.08 s here, later ones 0.002 s): pay it once,
    # then measure the stuck state. No engine grounds and searches this 12x12 maze in 0.05 s.
    CliRunner().invoke(main, [str(rec), "--budget", "0.05"])
    result = CliRunner().invoke(main, [str(rec), "--budget", "0.05"])
    assert result.exit_code == exitcodes.UNSOLVED
    state = json.loads(result.stdout.splitlines()[0])
    assert state["format"] == "iflax-expansion-state" and state["status"] == "stuck"
    # the goal objects alone (q = 0.81) are refuted by relaxed reachability at once; the next set,
    # every object at 0.5, cannot be planned in 0.05 s: stuck there, with the goal objects as O_n-1
    assert state["trace"][0]["status"] == "unsolvable" and state["trace"][-1]["status"] == "timeout"
    assert set(state["previous"]) == load_task(BIG).goal_objects() and len(state["current"]) > 2
    assert state["q"] < 0.81
    assert [c["status"] for c in state["calls"]] == [t["status"] for t in state["trace"]]
    assert all(set(planner.SPLIT) <= set(c) and c["start"] >= 0 for c in state["calls"])


def test_record_without_scores_is_bad_input(tmp_path):
    rec = tmp_path / "rec.json"
    rec.write_text(json.dumps({"problem": str(MAZE), "objects": ["r"]}) + "\n")
    out = tmp_path / "plan"
    result = CliRunner().invoke(main, [str(rec), "-o", str(out)])
    assert result.exit_code == exitcodes.BAD_INPUT and "no scores" in result.output and not out.exists()
    result = CliRunner().invoke(main, ["-"], input=MAZE.read_text())
    assert result.exit_code == exitcodes.BAD_INPUT and "not a scored graph record" in result.output


def test_non_positive_budget_is_bad_input(tmp_path):
    rec = tmp_path / "rec.json"
    uniform_record(MAZE, 0.5, rec)
    result = CliRunner().invoke(main, [str(rec), "--budget", "0"])
    assert result.exit_code == exitcodes.BAD_INPUT and "--budget must be > 0" in result.output

"""VAL: valid plans pass; corrupted plans, wrong goals and junk fail."""

from conftest import TEST_DATA
from iflax_tools.planner import plan
from iflax_tools.validator import validate

PIGEONS = TEST_DATA / "pigeons-domain.pddl"
PROBLEM = TEST_DATA / "pigeons-3.pddl"


def test_valid_plan_accepted():
    steps = plan(PIGEONS, PROBLEM, 10).plan
    assert validate(PIGEONS, PROBLEM, steps).valid


def test_corrupted_plans_rejected():
    steps = plan(PIGEONS, PROBLEM, 10).plan
    short = validate(PIGEONS, PROBLEM, steps[:-1])
    assert not short.valid and "goal" in short.reason.lower()
    doubled = validate(PIGEONS, PROBLEM, [steps[0], steps[0]] + steps[1:])
    assert not doubled.valid
    assert not validate(PIGEONS, PROBLEM, ["(fly b0 h0)"]).valid
    assert not validate(PIGEONS, PROBLEM, []).valid

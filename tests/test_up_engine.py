"""The unified-planning engine: OneshotPlanner(name="iflax") on a problem built in Python and on a MazeNamo
problem read by unified-planning, each plan checked by VAL on the problem's PDDL. Real planner, real model."""

import pytest

from conftest import ROOT, run_tool

up = pytest.importorskip("unified_planning.shortcuts")
from unified_planning.engines import PlanGenerationResultStatus as Status  # noqa: E402
from unified_planning.io import PDDLReader, PDDLWriter  # noqa: E402

from iflax_tools import up_engine  # noqa: E402

MAZE = ROOT / "data" / "mazenamo" / "val" / "mazenamo_problem_0.pddl"
MAZE_DOMAIN = ROOT / "domains" / "mazenamo" / "domain.pddl"


def corridor(n: int = 6):
    """Return a UP problem built in Python: a robot walks a corridor of n rooms, opening the doors on its way."""
    room = up.UserType("room")
    at = up.Fluent("at", up.BoolType(), r=room)
    link = up.Fluent("link", up.BoolType(), a=room, b=room)
    open_ = up.Fluent("opened", up.BoolType(), a=room, b=room)
    move = up.InstantaneousAction("move", a=room, b=room)
    a, b = move.parameters
    move.add_precondition(at(a))
    move.add_precondition(link(a, b))
    move.add_precondition(open_(a, b))
    move.add_effect(at(a), False)
    move.add_effect(at(b), True)
    door = up.InstantaneousAction("open_door", a=room, b=room)
    a, b = door.parameters
    door.add_precondition(at(a))
    door.add_precondition(link(a, b))
    door.add_precondition(up.Not(open_(a, b)))
    door.add_effect(open_(a, b), True)
    problem = up.Problem("corridor")
    for f in (at, link, open_):
        problem.add_fluent(f, default_initial_value=False)
    problem.add_actions([move, door])
    rooms = [up.Object(f"r{i}", room) for i in range(n)]
    problem.add_objects(rooms)
    problem.set_initial_value(at(rooms[0]), True)
    for x, y in zip(rooms, rooms[1:]):
        problem.set_initial_value(link(x, y), True)
    problem.add_goal(at(rooms[-1]))
    return problem


def _valid_on(problem, plan, tmp_path, domain=None, problem_file=None):
    """Return VAL's verdict (the validate tool) on the plan, on the given files or the problem's written PDDL."""
    writer = PDDLWriter(problem)
    if domain is None:
        domain, problem_file = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
        writer.write_domain(str(domain))
        writer.write_problem(str(problem_file))
    (tmp_path / "plan.txt").write_text(writer.get_plan(plan))
    return run_tool("validate", "--domain", domain, problem_file, tmp_path / "plan.txt")


@pytest.fixture(autouse=True)
def registered():
    up_engine.register()


def test_a_problem_built_in_python_is_solved_and_val_valid(tmp_path):
    problem = corridor()
    with up.OneshotPlanner(name="iflax", params={"budget": 20}) as planner:
        result = planner.solve(problem)
    assert result.status == Status.SOLVED_SATISFICING and result.engine_name == "iflax"
    assert len(result.plan.actions) == 10  # five doors opened, five moves
    verdict = _valid_on(problem, result.plan, tmp_path)
    assert verdict.returncode == 0, verdict.stderr


def test_a_mazenamo_problem_through_unified_planning_is_scored_and_planned_by_iflax(tmp_path):
    problem = PDDLReader().parse_problem(str(MAZE_DOMAIN), str(MAZE))
    assert up_engine.IflaxEngine.supports(problem.kind)
    with up.OneshotPlanner(name="iflax", params={"domain": "mazenamo", "budget": 30}) as planner:
        result = planner.solve(problem)
    assert result.status == Status.SOLVED_SATISFICING, [m.message for m in result.log_messages]
    verdict = _valid_on(problem, result.plan, tmp_path, MAZE_DOMAIN, MAZE)  # on the original files
    assert verdict.returncode == 0, verdict.stderr
    assert "score" not in " ".join(m.message for m in result.log_messages)  # scored, with no complaint


def test_an_unsupported_problem_is_refused_by_kind():
    problem = corridor()
    problem.add_quality_metric(up.MinimizeMakespan())
    assert not up_engine.IflaxEngine.supports(problem.kind)

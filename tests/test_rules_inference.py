"""Recovery rules inferred from a domain (`infer-rules`, `rules_inference`) and the delete-relaxed plan that is their
default relaxation: on the classic corpus and a generated maze, the rules parse, Comp keeps the goal's objects and
each relaxation keeps the goal reachable; the relaxed plan is a plan of the delete relaxation. Real files, the real
planner where a plan is asked for."""

import json
import time

import pytest

from iflax_tools import exitcodes, reachability
from iflax_tools.expansion import Context
from iflax_tools.pddl_task import load_task
from iflax_tools.recovery import relaxed_plan_objects, sketch_set
from iflax_tools.rules import load_rules, relax
from iflax_tools.rules_inference import infer_rules

from conftest import TEST_DATA, run_tool

CLASSIC = sorted(p for p in (TEST_DATA / "classic").iterdir() if p.is_dir())


def inferred(tmp_path, domain, *problems):
    out = tmp_path / "rules.json"
    proc = run_tool("infer-rules", domain, *problems, "-o", out)
    assert proc.returncode == 0, proc.stderr
    return load_rules(out), json.loads(out.read_text())


def check_delete_relaxed_plan(task, actions):
    """Each action's positive preconditions hold in the init or are added by another chosen action, and the init
    with every chosen action's adds holds the goal: a plan of the delete relaxation, in some order."""
    domain = reachability.domain_relaxation(task.domain.path)
    schemas = {s.name.lower(): s for s in domain.schemas}
    init = {tuple(map(str.lower, a)) for a in task.init}
    reached = set(init)
    for name, args in actions:
        binding = dict(zip((v for v, _ in schemas[name].params), args))
        reached |= set(reachability._ground(schemas[name].adds, binding))
    for name, args in actions:
        binding = dict(zip((v for v, _ in schemas[name].params), args))
        assert set(reachability._ground(schemas[name].pre, binding)) <= reached
    assert {tuple(map(str.lower, a)) for a in task.goal} <= reached


@pytest.mark.parametrize("case", CLASSIC, ids=lambda p: p.name)
def test_inferred_rules_parse_keep_the_goal_and_its_reachability(case, tmp_path):
    rules, data = inferred(tmp_path, case / "domain.pddl", case / "problem.pddl")
    assert data["inferred"] is True and rules.default_relaxation == "DR"  # no obstacles in the corpus
    task = load_task(case / "problem.pddl", case / "domain.pddl")
    closed = sketch_set(task, rules, [])
    assert task.goal_objects() <= closed
    for name in rules.relaxations:
        # A domain the delete relaxation cannot read (action costs) gets no verdict: its relaxed plan comes from
        # the planner on the relaxed task instead.
        verdict, actions = reachability.relaxed_plan(relax(task, rules, name))
        assert verdict is (None if case.name == "gripper-costs" else reachability.REACHABLE)
        if verdict:
            check_delete_relaxed_plan(task, actions)
        objects = relaxed_plan_objects(Context(task, {}, rules), name, time.monotonic() + 60)
        assert objects is not None and set(objects) <= set(task.objects)


def test_a_generated_maze_gets_mazenamos_pairs_and_grid_neighbours(tmp_path):
    proc = run_tool("gen-maze", "--size", "6", "--level", "any", "--no-check", "--seed", "3", "-o", tmp_path / "m")
    assert proc.returncode == 0, proc.stderr
    maze = sorted((tmp_path / "m").glob("*.pddl"))[0]
    rules, data = inferred(tmp_path, TEST_DATA.parent.parent / "domains" / "mazenamo" / "domain.pddl", maze)
    pairs = {r["pair"]: r["direction"] for r in data["complementary"] if "pair" in r}
    assert pairs.get("oAt") == "both"  # one obstacle a cell: the cell kept brings what blocks it
    assert set(data["neighbours"]) == {"upTo", "downTo", "leftTo", "rightTo"}  # chains, so never a closure
    task = load_task(maze)
    verdict, actions = reachability.relaxed_plan(task)
    assert verdict is reachability.REACHABLE and actions
    check_delete_relaxed_plan(task, actions)


def test_a_mazes_light_obstacles_are_the_default_relaxation_and_their_cells_empty(tmp_path):
    """The light obstacles can be pushed and lifted, the heavy ones only pushed, the walls never moved: the kind the
    most actions move is removed by default; the cells it held become empty and the heavy box under it clear."""
    proc = run_tool("gen-maze", "--size", "8", "--level", "any", "--no-check", "--seed", "4", "--count", "3", "-o",
                    tmp_path / "m")
    assert proc.returncode == 0, proc.stderr
    mazes = sorted((tmp_path / "m").glob("*.pddl"))
    rules, data = inferred(tmp_path, TEST_DATA.parent.parent / "domains" / "mazenamo" / "domain.pddl", *mazes)
    assert rules.default_relaxation == "RM1" and set(data["relaxations"]) == {"DR", "RM1", "RM2"}
    assert data["relaxations"]["RM1"]["steps"][0]["select"]["has"] == ["isLight", "isMoveable"]
    solvable = [t for t in map(load_task, mazes) if reachability.goal_reachable(t)]  # unchecked draws
    assert solvable
    for task in solvable:
        relaxed = relax(task, rules)
        light = {a[1] for a in task.init if a[0] == "isLight"} - task.goal_objects()
        assert light and set(relaxed.objects) == set(task.objects) - light
        freed = {a[2] for a in task.init if a[0] == "oAt" and a[1] in light}
        still = {a[2] for a in relaxed.init if a[0] == "oAt"}
        assert {("posEmpty", p) for p in freed - still} <= relaxed.init
        assert {("clear", a[2]) for a in task.init if a[0] == "upon" and a[1] in light} <= relaxed.init
        assert reachability.goal_reachable(relaxed) is True
        for name in rules.relaxations:  # RM2 never strands a light box on a removed heavy one
            assert reachability.goal_reachable(relax(task, rules, name)) is True


def test_sokoban_boxes_off_the_goal_are_removed_and_the_relaxed_task_planned(tmp_path):
    proc = run_tool("gen-soko", "--size", "8", "--level", "any", "--seed", "2", "--count", "1", "-o", tmp_path / "s")
    assert proc.returncode == 0, proc.stderr
    problem = sorted((tmp_path / "s").glob("*.pddl"))[0]
    rules, _ = inferred(tmp_path, TEST_DATA.parent.parent / "domains" / "sokomindplus" / "domain.pddl", problem)
    task = load_task(problem)
    boxes = {a[1] for a in task.init if a[0] == "isBox"}
    relaxed = relax(task, rules)
    assert set(relaxed.objects) == set(task.objects) - (boxes - task.goal_objects())
    objects = relaxed_plan_objects(Context(task, {}, rules), None, time.monotonic() + 60)
    assert objects and set(objects) <= set(relaxed.objects)


def test_one_way_facts_and_what_opens_them_are_kept(tmp_path):
    """LogisticsPlus's hubs are locked (deleted, never added), and only the unlocking action needs key-package."""
    domain = TEST_DATA.parent.parent / "domains" / "logisticsplus" / "domain.pddl"
    proc = run_tool("gen-logistics", "--preset", "train", "--level", "any", "--no-check", "--count", "4",
                    "--seed", "5", "-o", tmp_path / "lp")
    assert proc.returncode == 0, proc.stderr
    problems = sorted((tmp_path / "lp").glob("*.pddl"))
    data = infer_rules(str(domain), "difficultlogistics", [load_task(p) for p in problems])
    keeps = {r["keep"]["has"][0] for r in data["complementary"] if "keep" in r}
    assert keeps == {"locked", "key-package"}
    pairs = {r["pair"]: r["direction"] for r in data["complementary"] if "pair" in r}
    assert pairs["at"] == "forward" and pairs["on"] == "both"  # many things a place; one package on another
    assert "road" not in pairs  # a static chain between locations is never a closure


def test_the_delete_relaxed_relaxation_makes_no_planner_call(tmp_path):
    task = load_task(TEST_DATA / "tiny" / "problem.pddl")
    rules, _ = inferred(tmp_path, task.domain.path, task.path)
    calls = []
    ctx = Context(task, {}, rules, on_call=calls.append)
    objects = relaxed_plan_objects(ctx, None, float("inf"))
    assert objects is not None and task.goal_objects() <= set(sketch_set(task, rules, objects))
    assert [c.message.split(":")[0] for c in calls] == ["delete-relaxed"] and calls[0].split == {}


def test_infer_rules_refuses_a_problem_of_another_domain(tmp_path):
    case = CLASSIC[0]
    other = CLASSIC[1] / "problem.pddl"
    proc = run_tool("infer-rules", case / "domain.pddl", other, "-o", tmp_path / "r.json")
    assert proc.returncode == exitcodes.DOMAIN_NOT_FOUND and proc.stdout == ""
    assert len(proc.stderr.strip().splitlines()) == 1 and not (tmp_path / "r.json").exists()

"""The rules engine: each MazeNamo relaxation, goal protection, rewrites, Comp closure, malformed rule files."""

import json

import pytest

from iflax_tools.exitcodes import BAD_INPUT, NO_RULES, ToolError
from iflax_tools.pddl_task import DOMAINS_DIR, load_task
from iflax_tools.rules import comp, find_rules, load_rules, relax, require_rules, select, widen

from conftest import TEST_DATA

MAZE = TEST_DATA / "lower" / "maze3x3.pddl"
TINY = TEST_DATA / "tiny" / "problem.pddl"


@pytest.fixture(scope="module")
def task():
    return load_task(MAZE, DOMAINS_DIR / "mazenamo" / "domain.pddl")


@pytest.fixture(scope="module")
def rules(task):
    return require_rules(task)


def empty_cells(t):
    return {a[1] for a in t.init if a[0] == "posEmpty"}


def rules_file(tmp_path, relaxations=None, complementary=None):
    path = tmp_path / "rules.json"
    path.write_text(json.dumps({"format": "iflax-rules", "version": 1, "domain": "mazenamo",
                                "relaxations": relaxations or {}, "complementary": complementary or []}))
    return load_rules(path)


def test_mazenamo_declares_rr1_to_rr5_with_rr1_default(rules):
    assert list(rules.relaxations) == ["RR1", "RR2", "RR3", "RR4", "RR5"]
    assert rules.default_relaxation == "RR1"
    assert rules.relaxation(None)[0] == "RR1" and rules.relaxation("rr3")[0] == "RR3"


def test_rr1_removes_light_obstacles_and_frees_only_emptied_cells(task, rules):
    t = relax(task, rules, "RR1")
    assert set(task.objects) - set(t.objects) == {"o1", "o2"}
    assert empty_cells(t) == empty_cells(task) | {"p1"}  # p3 still holds heavy o3
    assert ("clear", "o3") in t.init  # o2 was stacked on it
    assert not any("o1" in a or "o2" in a for a in t.init)
    assert t.goal == task.goal


def test_rr2_removes_every_movable_obstacle(task, rules):
    t = relax(task, rules, "RR2")
    assert set(task.objects) - set(t.objects) == {"o1", "o2", "o3"}
    assert empty_cells(t) == empty_cells(task) | {"p1", "p3"}


def test_rr3_removes_heavy_obstacles_and_grounds_what_stood_on_them(task, rules):
    t = relax(task, rules, "RR3")
    assert set(task.objects) - set(t.objects) == {"o3"}
    assert empty_cells(t) == empty_cells(task)  # light o2 still occupies p3
    assert ("onGround", "o2") in t.init


def test_rr4_makes_every_movable_obstacle_light(task, rules):
    t = relax(task, rules, "RR4")
    assert set(t.objects) == set(task.objects)
    assert not any(a[0] == "isHeavy" for a in t.init)
    assert {a[1] for a in t.init if a[0] == "isLight"} == {"o1", "o2", "o3"}


def test_rr5_removes_every_obstacle_off_the_frame(task, rules):
    t = relax(task, rules, "RR5")
    assert set(task.objects) - set(t.objects) == {"o1", "o2", "o3", "o4"}  # o8 sits on the frame
    assert empty_cells(t) == empty_cells(task) | {"p1", "p3", "p4"}


def test_relaxed_problems_are_plannable_pddl(task, rules):
    from iflax_tools.planner import plan

    result = plan(task.domain.path, relax(task, rules).to_pddl(), 30)
    assert result.solved and result.plan == ["(moveforwardwhenright r p0 p1)", "(moveforwardwhenright r p1 p2)"]


def test_goal_objects_are_never_removed(task, tmp_path):
    r = rules_file(tmp_path, {"ALL": {"steps": [{"op": "remove", "select": {}}]}})
    t = relax(task, r, "ALL")
    assert set(t.objects) == {"r", "p2"} == task.goal_objects()


def test_rewrite_with_where_also_unless_and_keep_atom(task, tmp_path):
    r = rules_file(tmp_path, {"X": {"steps": [
        {"op": "rewrite", "match": ["oAt", "?o", "?p"], "also": [["isMoveable", "?o"]],
         "unless": [["upon", "?o", "?below"]], "where": {"?o": {"has": ["isLight"]}},
         "delete": False, "add": [["posempty", "?p"]]}]}})
    t = relax(task, r, "X")
    assert empty_cells(t) == empty_cells(task) | {"p1"}  # o2 is light but stacked: excluded by unless
    assert ("posEmpty", "p1") in t.init  # the domain's spelling, whatever the rule wrote
    assert ("oAt", "o1", "p1") in t.init  # delete: false


def test_selectors(task):
    assert select(task, {"type": "obstacle", "lacks": ["isMoveable"]}) == {"o4", "o8"}
    assert select(task, {"has": [{"pred": "upon", "arg": 2}]}) == {"o3"}
    assert select(task, {"goal": True}) == {"r", "p2"}
    assert select(task, {"names": ["O1", "p3"]}) == {"o1", "p3"}
    assert select(task, {"via": {"pred": "oAt", "arg": 1, "other": 2, "select": {"names": ["p3"]}}}) == {"o2", "o3"}


def test_comp_pairs_obstacles_and_their_cells_both_ways(task, rules):
    assert comp(task, {"o1"}, rules) == {"o1", "p1"}
    assert comp(task, {"p3"}, rules) == {"p3", "o2", "o3"}
    assert comp(task, {"o2"}, rules) == {"o2", "p3", "o3"}  # through p3, the closure is transitive
    assert comp(task, {"r", "p0", "p2"}, rules) == {"r", "p0", "p2"}  # empty cells pull nothing in
    assert comp(task, {"o2"}, None) == {"o2"}


def test_comp_forward_pairs_and_always_keep(task, tmp_path):
    r = rules_file(tmp_path, complementary=[{"pair": "oAt", "args": [1, 2], "direction": "forward"},
                                            {"keep": {"has": ["isHeavy"]}}])
    assert comp(task, {"p1"}, r) == {"p1", "o3", "p3"}  # p1 pulls nothing; o3 always kept, pulls p3
    assert comp(task, {"o1"}, r) == {"o1", "p1", "o3", "p3"}


def test_widen_adds_the_cells_within_n_neighbour_steps(task, rules):
    # the 3x3 grid: p0 p1 p2 / p3 p4 p5 / p6 p7 p8
    assert widen(task, {"p0"}, rules, 1) == {"p0", "p1", "p3"}
    assert widen(task, {"p0"}, rules, 2) == {"p0", "p1", "p3", "p2", "p4", "p6"}
    assert widen(task, {"p4", "r"}, rules, 1) == {"r", "p4", "p1", "p3", "p5", "p7"}  # r is no cell: it pulls none
    assert widen(task, {"p0"}, rules, 0) == widen(task, {"p0"}, None, 3) == {"p0"}


def test_a_domain_without_rules_file_has_no_rules():
    tiny = load_task(TINY)
    assert find_rules(tiny) is None
    with pytest.raises(ToolError) as err:
        require_rules(tiny)
    assert err.value.code == NO_RULES


@pytest.mark.parametrize("data, message", [
    ({"format": "other"}, "iflax-rules"),
    ({"format": "iflax-rules", "relaxations": {"A": {"steps": [{"op": "explode"}]}}}, "step op"),
    ({"format": "iflax-rules", "relaxations": {"A": {"steps": [{"op": "remove", "select": {"colour": 1}}]}}},
     "unknown selector keys"),
    ({"format": "iflax-rules", "complementary": [{"pair": "oAt", "args": [0, 1]}]}, "positions"),
    ({"format": "iflax-rules", "relaxations": {}, "default_relaxation": "RR9"}, "default_relaxation"),
    ({"format": "iflax-rules", "neighbours": "upTo"}, "neighbours"),
])
def test_malformed_rules_files_are_bad_input(tmp_path, data, message):
    path = tmp_path / "rules.json"
    path.write_text(json.dumps(data))
    with pytest.raises(ToolError) as err:
        load_rules(path)
    assert err.value.code == BAD_INPUT and message in str(err.value)


def test_unknown_rule_name_lists_the_known_ones(rules):
    with pytest.raises(ToolError) as err:
        rules.relaxation("RR9")
    assert err.value.code == BAD_INPUT and "RR1, RR2, RR3, RR4, RR5" in str(err.value)

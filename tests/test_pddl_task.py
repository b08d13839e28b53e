"""The task layer: loading, domain lookup, restriction and canonical PDDL, on tiny and published files."""

import random

import pytest

from conftest import TEST_DATA, published_domain, published_problems, requires_shared
from iflax_tools import exitcodes
from iflax_tools.exitcodes import ToolError
from iflax_tools.pddl_task import find_domain, load_domain, load_task, natural_key, parse_task
from iflax_tools.planner import plan

PIGEONS = TEST_DATA / "pigeons-domain.pddl"


def test_load_tiny_task():
    task = load_task(TEST_DATA / "pigeons-3.pddl", PIGEONS)
    assert task.domain.name == "pigeons"
    assert task.objects == {"b0": "pigeon", "b1": "pigeon", "b2": "pigeon", "h0": "hole", "h1": "hole", "h2": "hole"}
    assert ("free", "h1") in task.init and ("unplaced", "b2") in task.init
    assert task.goal_objects() == {"b0", "b1", "b2"}
    assert task.domain.predicates == {"unplaced": 1, "placed": 1, "free": 1, "in": 2}


def test_restrict_keeps_goal_objects_and_atoms_over_kept_objects():
    task = load_task(TEST_DATA / "pigeons-3.pddl", PIGEONS)
    sub = task.restrict({"h0"})
    assert set(sub.objects) == {"b0", "b1", "b2", "h0"}
    assert ("free", "h0") in sub.init and ("free", "h1") not in sub.init
    assert sub.goal == task.goal


def test_to_pddl_is_canonical_and_round_trips():
    task = load_task(TEST_DATA / "pigeons-3.pddl", PIGEONS)
    text = task.to_pddl()
    again = parse_task(text, task.domain)
    assert again.objects == task.objects and again.init == task.init and again.goal == task.goal
    assert again.to_pddl() == text


def test_natural_key_orders_numbers():
    assert sorted(["p10", "p2", "o1", "p1"], key=natural_key) == ["o1", "p1", "p2", "p10"]


def test_domain_lookup_beside_problem(tmp_path):
    (tmp_path / "domain.pddl").write_text(PIGEONS.read_text())
    prob = tmp_path / "p.pddl"
    prob.write_text((TEST_DATA / "pigeons-3.pddl").read_text())
    assert find_domain(str(prob), prob.read_text()) == str(tmp_path / "domain.pddl")
    assert load_task(prob).domain.name == "pigeons"


@pytest.mark.parametrize(
    "text,code",
    [
        ("(define (problem x) (:domain pigeons) (:objects a - pigeon) (:init (unplaced a)", exitcodes.BAD_INPUT),
        ("(define (problem x) (:domain nosuchdomain) (:objects) (:init) (:goal (and)))", exitcodes.DOMAIN_NOT_FOUND),
        ("   \n", exitcodes.BAD_INPUT),
    ],
    ids=["malformed", "unknown-domain", "empty"],
)
def test_bad_problems_raise_tool_errors(tmp_path, text, code):
    prob = tmp_path / "p.pddl"
    prob.write_text(text)
    domain = PIGEONS if code == exitcodes.BAD_INPUT else None
    with pytest.raises(ToolError) as err:
        load_task(prob, domain)
    assert err.value.code == code and "\n" not in str(err.value)


def test_missing_domain_file_is_domain_not_found():
    with pytest.raises(ToolError) as err:
        load_domain("/nonexistent/domain.pddl")
    assert err.value.code == exitcodes.DOMAIN_NOT_FOUND


@requires_shared
@pytest.mark.parametrize(
    "domain,split",
    [("mazenamo", "mazenamo/8x8_train"), ("mazenamo", "mazenamo/10x10_train"),
     ("sokomindplus", "sokomindplus/train"), ("difficultlogistics", "difficultlogistics/train")],
)
def test_published_domains_and_problem_sample_load(domain, split):
    dom = published_domain(domain)
    problems = published_problems(split)
    assert len(problems) == 200
    for prob in random.Random(0).sample(problems, 5):
        task = load_task(prob, dom)
        assert task.objects and task.init and task.goal
        assert task.goal_objects() <= set(task.objects)


@requires_shared
def test_logistics_negative_precondition_under_strips_loads():
    dom = load_domain(published_domain("difficultlogistics"))
    assert dom.name == "difficultlogistics" and not dom.typed
    assert "locked" in dom.predicates


@requires_shared
@pytest.mark.parametrize("domain,split", [("mazenamo", "mazenamo/8x8_train"), ("sokomindplus", "sokomindplus/train"),
                                          ("difficultlogistics", "difficultlogistics/train")])
def test_restricted_published_task_is_accepted_by_fast_downward(domain, split):
    task = load_task(published_problems(split)[0], published_domain(domain))
    sub = task.restrict(set())
    assert set(sub.objects) == task.goal_objects()
    result = plan(task.domain.path, sub.to_pddl(), 20)
    # Pruned to its goal objects, the task usually loses what it needs: FD must still parse it.
    assert result.status in ("solved", "unsolvable"), result.message

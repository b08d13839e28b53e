"""domains/sokomindplus/domain.pddl and its rules (two-way VAL compatibility: test_published_domains.py)."""

from conftest import published_domain, published_problems, requires_shared
from iflax_tools.pddl_task import DOMAINS_DIR, load_domain, load_task
from iflax_tools.planner import plan
from iflax_tools.validator import validate

OURS = DOMAINS_DIR / "sokomindplus" / "domain.pddl"


def test_vocabulary_matches_the_issue():
    dom = load_domain(OURS)
    assert dom.name == "sokomindplus"
    assert dom.types == ("obj", "pos", "robot")
    assert dom.predicates == {"rAt": 2, "oAt": 2, "upTo": 2, "downTo": 2, "leftTo": 2, "rightTo": 2,
                              "isBox": 1, "posEmpty": 1}


def test_a_push_into_a_box_is_invalid():
    # r p0 | b0 p1 | b1 p2 in a row: pushing b0 right needs p2 empty.
    text = """(define (problem line) (:domain sokomindplus)
      (:objects r - robot b0 b1 - obj p0 p1 p2 p3 - pos)
      (:init (rAt r p0) (oAt b0 p1) (isBox b0) (oAt b1 p2) (isBox b1) (posEmpty p0) (posEmpty p3)
             (rightTo p1 p0) (leftTo p0 p1) (rightTo p2 p1) (leftTo p1 p2) (rightTo p3 p2) (leftTo p2 p3))
      (:goal (and (oAt b0 p2))))"""
    assert not validate(OURS, text, ["(pushboxwhenright r b0 p0 p1 p2)"]).valid
    res = plan(OURS, text, 30)
    assert res.status == "unsolvable"  # boxes block each other and there is no pulling


# ---------------------------------------------------------------- rules.json


def _rules():
    from iflax_tools.rules import load_rules

    return load_rules(DOMAINS_DIR / "sokomindplus" / "rules.json")


@requires_shared
def test_relaxation_removes_non_goal_boxes_and_stays_solvable():
    from iflax_tools.rules import relax

    task = load_task(published_problems("sokomindplus/train")[5])
    relaxed = relax(task, _rules())
    goal_boxes = {a[1] for a in task.goal}
    assert {o for o, t in relaxed.objects.items() if t == "obj"} == goal_boxes
    freed = {a[2] for a in task.init if a[0] == "oAt" and a[1] not in goal_boxes}
    assert all(("posEmpty", p) in relaxed.init for p in freed)
    assert not any(a[0] in ("oAt", "isBox") and a[1] not in goal_boxes for a in relaxed.init)
    text = relaxed.to_pddl()
    res = plan(OURS, text, 30)
    assert res.solved and validate(OURS, text, res.plan).valid
    assert validate(published_domain("sokomindplus"), text, res.plan).valid


def test_comp_pairs_boxes_and_their_cells():
    from iflax_tools.pddl_task import parse_task
    from iflax_tools.rules import comp

    from iflax_tools.generators.sokomindplus import make_problem, layout

    task = parse_task(make_problem(3, {"size": 6}), load_domain(OURS))
    grid = layout(3, {"size": 6})
    b0 = grid["boxes"][0]
    assert comp(task, ["b0"], _rules()) == {"b0", f"p{b0}"}
    assert comp(task, [f"p{b0}"], _rules()) == {"b0", f"p{b0}"}
    assert comp(task, [f"p{grid['robot']}"], _rules()) == {f"p{grid['robot']}"}

"""domains/mazenamo/domain.pddl: the published vocabulary and its rules (two-way VAL compatibility with the
published domain: test_published_domains.py)."""

from conftest import published_domain, requires_shared
from iflax_tools.pddl_task import DOMAINS_DIR, load_domain
from iflax_tools.planner import plan
from iflax_tools.validator import validate

OURS = DOMAINS_DIR / "mazenamo" / "domain.pddl"
FAMILIES = ("TurnLeft", "TurnRight", "MoveForward", "PushObstacle", "PickUpFromGround",
            "PickUpFromObstacle", "PlaceOnGround", "PlaceOnObstacle")
HEADINGS = ("Up", "Down", "Left", "Right")

PREDICATES = {"upon": 2, "onGround": 1, "clear": 1, "holding": 2, "handempty": 0, "dirIsUp": 1,
              "dirIsDown": 1, "dirIsLeft": 1, "dirIsRight": 1, "rAt": 2, "oAt": 2, "upTo": 2,
              "downTo": 2, "leftTo": 2, "rightTo": 2, "isHeavy": 1, "isLight": 1, "isMoveable": 1,
              "posEmpty": 1}


def action_names(path):
    import re

    return re.findall(r"\(:action\s+(\S+)", open(path).read())


def test_vocabulary_matches_the_issue():
    dom = load_domain(OURS)
    assert dom.name == "mazenamo"
    assert dom.types == ("obstacle", "pos", "robot")
    assert dom.predicates == PREDICATES
    assert sorted(action_names(OURS)) == sorted(f + "When" + h for f in FAMILIES for h in HEADINGS)


@requires_shared
def test_signatures_match_the_published_domain():
    from iflax_tools.reachability import domain_relaxation  # reads the action schemas (FD's lisp reader)

    def signatures(path):
        return {a.name: [t for _, t in a.params] for a in domain_relaxation(str(path)).schemas}

    assert signatures(OURS) == signatures(published_domain("mazenamo"))
    assert load_domain(OURS).predicates == load_domain(published_domain("mazenamo")).predicates


# A corridor p0..p4 left to right; robot r at p0 facing right.
def corridor(cells, goal):
    """Return a 1x5 problem: ``cells`` maps a cell index to 'wall' | 'heavy' | 'light'."""
    objs, init = ["r - robot"], ["(rAt r p0)", "(handempty)", "(dirIsRight r)"]
    for i in range(5):
        objs.append(f"p{i} - pos")
        kind = cells.get(i)
        if kind:
            objs.append(f"o{i} - obstacle")
            init.append(f"(oAt o{i} p{i})")
            if kind != "wall":
                init += [f"(is{kind.title()} o{i})", f"(isMoveable o{i})", f"(onGround o{i})", f"(clear o{i})"]
        else:
            init.append(f"(posEmpty p{i})")
        if i < 4:
            init += [f"(leftTo p{i} p{i + 1})", f"(rightTo p{i + 1} p{i})"]
    return (f"(define (problem corridor) (:domain mazenamo) (:objects {' '.join(objs)}) "
            f"(:init {' '.join(init)}) (:goal (and {goal})))")


def test_walls_do_not_move_and_boxes_do():
    wall = corridor({1: "wall"}, "(rAt r p2)")
    assert not validate(OURS, wall, ["(pushobstaclewhenright r o1 p0 p1 p2)"]).valid
    assert plan(OURS, wall, 30).status == "unsolvable"
    heavy = corridor({1: "heavy"}, "(oAt o1 p3)")
    steps = ["(pushobstaclewhenright r o1 p0 p1 p2)", "(pushobstaclewhenright r o1 p1 p2 p3)"]
    assert validate(OURS, heavy, steps).valid


def test_light_boxes_stack_only_on_heavy_ones():
    # r | light o1 | heavy o2 | light o3 ... : lift o1 and put it on o2; then o2 cannot be pushed.
    text = corridor({1: "light", 2: "heavy", 3: "light"}, "(upon o1 o2)")
    steps = ["(pickupfromgroundwhenright r o1 p0 p1)", "(moveforwardwhenright r p0 p1)",
             "(placeonobstaclewhenright r o1 o2 p1 p2)"]
    assert validate(OURS, text, steps).valid
    onto_light = corridor({1: "light", 2: "light"}, "(upon o1 o2)")
    assert plan(OURS, onto_light, 30).status == "unsolvable"
    push_stack = steps + ["(pushobstaclewhenright r o2 p1 p2 p3)"]
    assert not validate(OURS, corridor({1: "light", 2: "heavy"}, "(oAt o2 p3)"), push_stack).valid


def test_turning_is_a_quarter_turn():
    text = corridor({}, "(dirIsLeft r)")
    assert validate(OURS, text, ["(turnleftwhenright r)", "(turnleftwhenup r)"]).valid
    assert validate(OURS, text, ["(turnrightwhenright r)", "(turnrightwhendown r)"]).valid
    assert not validate(OURS, text, ["(turnleftwhenright r)"]).valid

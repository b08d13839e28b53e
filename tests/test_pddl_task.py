"""The task layer: loading, domain lookup, restriction and canonical PDDL, on tiny and published files."""

import random
import subprocess
import sys

import pytest

from conftest import ROOT, TEST_DATA, published_domain, published_problems, requires_shared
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


# The reader: our own s-expression parser, no PDDL library.

NESTED_DOMAIN = """; types under types, constants of every kind, parameters of (either ...) types
(DEFINE (DOMAIN Nested)   ; keywords in any case, names as written
  (:requirements :strips :typing)
  (:types rover lander - vehicle vehicle Cell - object)
  (:constants base - Cell HQ - (either vehicle Cell) free-k)
  (:predicates (rAt ?v - vehicle ?c - Cell) (linked ?a ?b - Cell) (busy ?x - (either rover lander) ?y) (noon))
  (:action go :parameters (?v - vehicle ?a ?b - Cell)
    :precondition (and (rAt ?v ?a) (linked ?a ?b)) :effect (and (rAt ?v ?b) (not (rAt ?v ?a)))))
"""


def write_domain(tmp_path, text=NESTED_DOMAIN):
    """Return the path of a domain file holding ``text``."""
    path = tmp_path / "domain.pddl"
    path.write_text(text)
    return path


def test_reader_reads_nested_typed_lists_and_keeps_case(tmp_path):
    dom = load_domain(write_domain(tmp_path))
    assert dom.name == "Nested" and dom.typed
    assert dom.types == ("Cell", "lander", "rover", "vehicle")  # declared names; the parent "object" is not one
    assert list(dom.predicates.items()) == [("rAt", 2), ("linked", 2), ("busy", 2), ("noon", 0)]
    assert dom.constants == {"base": "Cell", "HQ": "Cell", "free-k": "object"}  # (either ...): first sorted tag


def test_untyped_domain_has_the_object_type(tmp_path):
    dom = load_domain(write_domain(tmp_path, "(define (domain flat) (:predicates (On ?x ?y) (clear ?x)))"))
    assert dom.types == ("object",) and not dom.typed and dom.predicates == {"On": 2, "clear": 1}


def test_reader_drops_comments_keeps_case_and_ignores_requirements_and_metric():
    text = """; a ( paren in a comment
(define (problem Mixed-1) ;; trailing comment )
  (:DOMAIN PIGEONS)
  (:requirements :strips)
  (:objects b10 B2 - pigeon h0 - hole);no space before the comment
  (:INIT (unplaced b10) (unplaced B2) (free h0)) ; (free h1)
  (:goal (placed b10))
  (:metric minimize (total-cost)))
"""
    task = parse_task(text, load_domain(PIGEONS))
    assert task.name == "Mixed-1"
    assert list(task.objects.items()) == [("B2", "pigeon"), ("b10", "pigeon"), ("h0", "hole")]
    assert task.init == {("unplaced", "b10"), ("unplaced", "B2"), ("free", "h0")}
    assert task.goal == (("placed", "b10"),)


def test_atom_arguments_take_the_declared_spelling_of_their_object():
    text = ("(define (problem c) (:domain pigeons) (:objects Bird - pigeon h0 - hole)"
            " (:init (unplaced BIRD) (free H0)) (:goal (and (placed bird) (placed Bird))))")
    task = parse_task(text, load_domain(PIGEONS))
    assert task.init == {("unplaced", "Bird"), ("free", "h0")}
    assert task.goal == (("placed", "Bird"),) and task.goal_objects() == {"Bird"}


def test_goal_conjunctions_are_flattened_in_order_without_repeats():
    text = ("(define (problem g) (:domain pigeons) (:objects a b c - pigeon) (:init)"
            " (:goal (and (placed c) (and (placed a) (and)) (placed c) (placed b))))")
    assert parse_task(text, load_domain(PIGEONS)).goal == (("placed", "c"), ("placed", "a"), ("placed", "b"))


def problem(objects="a - pigeon h - hole", init="(free h)", goal="(and (placed a))", extra=""):
    """Return a pigeons problem text made of the given section bodies."""
    return (f"(define (problem x) (:domain pigeons) (:objects {objects}) (:init {init}) (:goal {goal}){extra})")


@pytest.mark.parametrize(
    "text,words",
    [
        (problem()[:-1], "'(' never closed"),
        (problem() + ")", "closes nothing"),
        (problem() + " (define (problem y))", "one (define ...) form"),
        ("(define (domain x) (:objects) (:init) (:goal (and)))", "expected (define (problem NAME)"),
        ("(define (problem x) (:objects) (:init) (:goal (and)))", "no (:domain ...)"),
        ("(define (problem x) (:domain) (:objects) (:init) (:goal (and)))", "(:domain ...) takes one name"),
        ("(define (problem x) (:domain pigeons) :objects a (:init) (:goal (and)))", "unknown section ':objects'"),
        (problem(extra=" (:constraints (placed a))"), "unknown section '(:constraints (placed a))'"),
        (problem(extra=" (:init)"), "repeated section (:init ...)"),
        (problem(objects="a - "), "'-' with no type after it"),
        (problem(objects="- pigeon"), "'-' with no object before it"),
        (problem(objects="a (b) - pigeon"), "object '(b)' is not a name"),
        (problem(objects="a - pigeon A - pigeon"), "duplicate object 'a'"),
        (problem(objects="a - pigeon 7h - hole"), "object '7h' is not a name"),
        ("(define (problem x) (:domain pigeons) (:objects a - pigeon) (:goal (and)))", "no (:init ...)"),
        (problem(init="free h"), "init atom 'free' is not an atom"),
        (problem(init="(not (free h))"), "the init uses '(not (free h))'"),
        (problem(init="(= (total-cost) a)"), "the init uses '(= (total-cost) a)'"),
        (problem(init="(at 5 (free h))"), "the init uses '(at 5 (free h))'"),
        (problem(init="()"), "init atom '()' is not an atom"),
        (problem(goal="(and (placed ?a))"), "goal atom '(placed ?a)' is not an atom"),
        (problem(goal="(placed a) (placed b)"), "(:goal ...) takes one formula, got 2"),
        (problem(goal="(and (not (or (placed a))))"), "the goal uses 'not'"),
        (problem(goal="(or (placed a))"), "the goal uses 'or'"),
        (problem(goal="(and (= a a))"), "the goal uses '='"),
        (problem(goal="placed"), "goal 'placed' is not a formula"),
    ],
)
def test_malformed_problems_are_one_line_bad_input(text, words):
    with pytest.raises(ToolError) as err:
        parse_task(text, load_domain(PIGEONS), "p.pddl")
    message = str(err.value)
    assert err.value.code == exitcodes.BAD_INPUT and "\n" not in message, message
    assert words in message, message


@pytest.mark.parametrize(
    "text,words",
    [
        ("(define (domain d) (:predicates (p ?x))", "'(' never closed"),
        ("(define (domain d) (:predicates p))", "predicate 'p' is not (name ?var ...)"),
        ("(define (domain d) (:predicates (p x)))", "parameter 'x' is not a name"),
        ("(define (domain d) (:predicates (p ?x -)))", "'-' with no type after it"),
        ("(define (domain d) (:predicates (p ?x) (p ?y ?z)))", "duplicate predicate 'p'"),
        ("(define (domain d) (:types a A))", "duplicate type 'A'"),
        ("(define (domain d) (:constants k - (either)))", "type '(either)' is not a name"),
        ("(define (domain d) (:axiom x))", "unknown section '(:axiom x)'"),
        ("(define (problem d) (:predicates))", "expected (define (domain NAME)"),
    ],
)
def test_malformed_domains_are_one_line_bad_input(tmp_path, text, words):
    with pytest.raises(ToolError) as err:
        load_domain(write_domain(tmp_path, text))
    message = str(err.value)
    assert err.value.code == exitcodes.BAD_INPUT and "\n" not in message, message
    assert words in message and message.startswith("malformed domain "), message


def test_loading_a_task_imports_no_pddl_library():
    code = ("import sys; from iflax_tools.pddl_task import load_task; load_task(sys.argv[1], sys.argv[2]);"
            " print(sorted(m for m in ('pddl', 'lark') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code, str(TEST_DATA / "pigeons-3.pddl"), str(PIGEONS)],
                         capture_output=True, text=True, cwd=ROOT, check=True)
    assert out.stdout.strip() == "[]"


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


def test_costs_metric_and_negative_goals_are_read_restricted_and_written_back():
    text = problem(init="(= (total-cost) 0) (= (dist a h) 7)", goal="(and (placed a) (not (free h)))",
                   extra=" (:metric minimize (total-cost))")
    task = parse_task(text, load_domain(PIGEONS), "p.pddl")
    assert task.numeric == ((("total-cost",), "0"), (("dist", "a", "h"), "7"))
    assert task.metric == ("minimize", ("total-cost",))
    assert task.negative_goal == (("free", "h"),) and "h" in task.goal_objects()
    sub = task.restrict(set())
    assert sub.numeric == task.numeric  # a and h are goal objects: kept, and their values with them
    written = parse_task(task.to_pddl(), load_domain(PIGEONS), "w.pddl")
    assert (written.numeric, written.negative_goal, written.metric) == (task.numeric, task.negative_goal, task.metric)

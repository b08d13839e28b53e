"""Our own grounder (`grounder`, the `ground` engine): what it encodes, what it leaves to the translator, and that
its SAS tasks plan as the translator's do. Real search binary, real VAL; the agreement corpus over all three
domains is in test_warm_engine.py."""

import time

import pytest

from conftest import ROOT, TEST_DATA
from iflax_tools import grounder, planner, reachability, warm_engine
from iflax_tools.pddl_task import load_task, natural_key
from iflax_tools.validator import validate

BUDGET = 20.0


def _task(tmp_path, domain_text: str, problem_text: str):
    domain = tmp_path / "domain.pddl"
    domain.write_text(domain_text)
    problem = tmp_path / "problem.pddl"
    problem.write_text(problem_text)
    return load_task(problem, domain=domain)


def _plan_both(task) -> tuple:
    return tuple(planner.plan(task.domain.path, task, BUDGET, engine=e) for e in ("warm", "ground"))


# Objects stand on places (one place each: a many-valued variable). `zap` deletes an `at` atom that is not in
# its precondition, which the translator encodes as a conditional effect to "none of those"; `mark` has a
# negative precondition on the same variable, which the translator multiplies out.
PLACES = """(define (domain places)
  (:requirements :strips :typing :negative-preconditions)
  (:types thing place)
  (:predicates (at ?t - thing ?p - place) (free ?p - place) (wand) (road ?a ?b - place) (marked ?p - place))
  (:action go :parameters (?t - thing ?a ?b - place)
    :precondition (and (at ?t ?a) (road ?a ?b) (free ?b))
    :effect (and (at ?t ?b) (not (at ?t ?a)) (free ?a) (not (free ?b))))
  (:action zap :parameters (?t - thing ?p - place)
    :precondition (and (wand))
    :effect (and (not (at ?t ?p)) (free ?p)))
  %s)"""
MARK = """(:action mark :parameters (?t - thing ?p - place) :precondition (and (not (at ?t ?p))) :effect (marked ?p))"""
PROBLEM = """(define (problem p) (:domain places)
  (:objects box ball - thing a b c - place)
  (:init (at box a) (at ball c) (free b) (road a b) (road b a) (road b c) (road c b) (wand))
  (:goal (and %s)))"""


def test_a_delete_outside_the_precondition_is_a_conditional_effect(tmp_path):
    task = _task(tmp_path, PLACES % "", PROBLEM % "(free a) (free c) (at box b)")
    encoded = grounder.encode(task.domain.path, task)
    assert encoded is not None and encoded.sas
    assert any(line.startswith("1 ") and line.split()[-2] == "-1" for line in encoded.sas.splitlines())
    warm, ground = _plan_both(task)
    assert ground.grounder == "iflax" and ground.status == warm.status == "solved"
    assert validate(task.domain.path, task.to_pddl(), ground.plan).valid


def test_a_negative_precondition_on_a_many_valued_variable_is_left_to_the_translator(tmp_path):
    task = _task(tmp_path, PLACES % MARK, PROBLEM % "(marked b) (marked a)")
    assert grounder.encode(task.domain.path, task) is None
    warm, ground = _plan_both(task)
    assert ground.grounder == "translator" and ground.status == warm.status == "solved"
    assert validate(task.domain.path, task.to_pddl(), ground.plan).valid


def test_an_unreachable_goal_is_refuted_by_the_grounder(tmp_path):
    cut_off = PROBLEM.replace("(road a b) (road b a) (road b c) (road c b) (wand)", "")
    task = _task(tmp_path, PLACES % "", cut_off % "(at ball a)")
    encoded = grounder.encode(task.domain.path, task)
    assert encoded is not None and encoded.sas is None and "unreachable" in encoded.message


@pytest.mark.parametrize("name, ours", [("gripper-costs", False), ("lights-negative", False),
                                        ("depot-constants", None)])
def test_classic_constructs_are_grounded_here_or_by_the_translator(name, ours):
    """Action costs and negative goals go to the translator; what the grounder takes plans validly either way."""
    domain = TEST_DATA / "classic" / name / "domain.pddl"
    problem = TEST_DATA / "classic" / name / "problem.pddl"
    task = load_task(problem, domain=domain)
    if ours is False:
        assert grounder.encode(str(domain), task) is None
    result = planner.plan(domain, str(problem), BUDGET, engine="ground")
    assert result.solved and result.grounder in ("iflax", "translator")
    assert ours is not False or result.grounder == "translator"
    assert validate(domain, str(problem), result.plan).valid


def test_a_full_maze_is_grounded_here_with_the_translators_size():
    """On a whole published-style maze the SAS task has the translator's operators and plans alike."""
    problem = sorted((ROOT / "data" / "mazenamo" / "train").glob("*.pddl"))[0]
    task = load_task(problem)
    warm, ground = _plan_both(task)
    assert ground.grounder == "iflax" and warm.solved and ground.solved
    assert ground.operators == warm.operators and ground.variables == warm.variables
    assert ground.plan == warm.plan and ground.evaluated == warm.evaluated  # the same SAS task: the same search
    assert validate(task.domain.path, str(problem), ground.plan).valid


def test_the_fixpoint_collects_every_action_the_goal_check_would_fire():
    problem = sorted((ROOT / "data" / "sokomindplus" / "train").glob("*.pddl"))[0]
    task = load_task(problem)
    explored = reachability.explore(task)
    assert explored.reachable is reachability.goal_reachable(task) is True
    assert explored.actions and all(isinstance(a, tuple) and len(a) == 2 for a in explored.actions)
    names = {reachability.domain_relaxation(task.domain.path).schemas[i].name for i, _ in explored.actions}
    assert len(names) > 1


@pytest.mark.parametrize("split", ["mazenamo/train", "sokomindplus/train", "logisticsplus/train"])
def test_the_sas_task_is_the_translators_byte_for_byte(split, tmp_path):
    """The same variables in the same order (the translator's causal-graph order, unreached values and unimportant
    variables gone), operators and mutex groups: the search that follows is the translator's, state for state."""
    for problem in sorted((ROOT / "data" / split).glob("*.pddl"))[:2]:
        task = load_task(problem)
        # "given": the fixpoint and FD's invariants found in this process before the fork, as `plan` does;
        # "continued": the fixpoint continued from that of a sub-task on half the objects
        explored = reachability.explore(task)
        grounder.preload(task.domain.path, task, explored)
        half = reachability.explore(task.restrict(sorted(task.objects, key=natural_key)[::2]))
        continued = reachability.explore(task, previous=half)
        assert continued.continued
        for name, ground, given in (("translator", False, None), ("ours", True, None), ("given", True, explored),
                                    ("continued", True, continued)):
            sas = tmp_path / f"{name}.sas"
            verdict = warm_engine.translate(task.domain.path, task, str(sas), time.monotonic() + 120, ground=ground,
                                            explored=given)
            assert verdict["status"] == "translated", verdict
            assert verdict["grounder"] == ("iflax" if ground else "translator")
        translator = (tmp_path / "translator.sas").read_text()
        assert (tmp_path / "ours.sas").read_text() == translator, problem.name
        assert (tmp_path / "given.sas").read_text() == translator, problem.name
        assert (tmp_path / "continued.sas").read_text() == translator, problem.name


def _nested(task, steps: int) -> list:
    """Return ``steps`` nested sub-tasks of a task, the last the task itself: its objects in name order."""
    names = sorted(task.objects, key=natural_key)
    return [task.restrict(names[: len(names) * (k + 1) // steps]) for k in range(steps)]


@pytest.mark.parametrize("split", ["mazenamo/train", "sokomindplus/train", "logisticsplus/train"])
def test_a_continued_fixpoint_is_the_one_found_from_scratch(split):
    """Continued from step to step of a schedule of nested sub-tasks, then one object at a time (as Rollback adds
    them), the fixpoint has every fact and ground action that a fresh one has, and no more."""
    task = load_task(sorted((ROOT / "data" / split).glob("*.pddl"))[0])
    chain = _nested(task, 4)[:3]
    base = sorted(chain[-1].objects, key=natural_key)
    added = sorted(set(task.objects) - set(base), key=natural_key)[:4]
    chain += [task.restrict(base + added[: k + 1]) for k in range(len(added))] + [task]
    previous = None
    for sub in chain:
        fresh = reachability.explore(sub)
        continued = reachability.explore(sub, previous=previous)
        assert continued.continued is (previous is not None)
        assert (continued.reachable, continued.facts, continued.actions) == (fresh.reachable, fresh.facts,
                                                                             fresh.actions)
        previous = continued
    assert previous.actions


def test_a_fixpoint_is_continued_only_into_a_task_that_contains_its_own():
    task = load_task(sorted((ROOT / "data" / "mazenamo" / "train").glob("*.pddl"))[0])
    small, large = _nested(task, 3)[1:]
    other = sorted(set(large.objects) - set(small.objects), key=natural_key)[0]
    # a task without one of the previous task's objects, or of its initial atoms: found from scratch
    for previous, sub in ((large, small), (small, large.replace(init=large.init - {next(iter(small.init))}))):
        found = reachability.explore(sub, previous=reachability.explore(previous))
        assert not found.continued and found.facts == reachability.explore(sub).facts
    # a fixpoint, once continued, describes the larger task: it is not continued again
    first = reachability.explore(small)
    reachability.explore(task.restrict(list(small.objects) + [other]), previous=first)
    assert not reachability.explore(large, previous=first).continued


# Two things in a corridor a - b - c cannot pass each other: relaxed reachable, no plan. Every parameter is bound
# by a precondition, so a sub-task's fixpoint continues into a larger one's.
CORRIDOR = """(define (domain corridor)
  (:requirements :strips :typing)
  (:types thing place)
  (:predicates (at ?t - thing ?p - place) (free ?p - place) (road ?a ?b - place))
  (:action go :parameters (?t - thing ?a ?b - place)
    :precondition (and (at ?t ?a) (road ?a ?b) (free ?b))
    :effect (and (at ?t ?b) (not (at ?t ?a)) (free ?a) (not (free ?b)))))"""
SWAP = """(define (problem swap) (:domain corridor)
  (:objects box ball - thing a b c %s - place)
  (:init (at box a) (at ball b) (free c) (road a b) (road b a) (road b c) (road c b) %s)
  (:goal (and (at box c) (at ball a))))"""


def test_an_added_object_that_changes_no_ground_action_keeps_the_verdict_of_the_search(tmp_path):
    """A Rollback or Restart step that adds an object no action reaches: the SAS task is one this process already
    searched to the end, so that search's proof stands; where the object opens a way, the search runs again."""
    task = _task(tmp_path, CORRIDOR, SWAP % ("d", "(road d d)"))
    small = task.restrict(["box", "ball", "a", "b", "c"])
    first = planner.plan(task.domain.path, small, BUDGET, engine="ground")
    assert first.status == "unsolvable" and first.proof is None and first.evaluated > 0  # the search's proof
    again = planner.plan(task.domain.path, task, BUDGET, engine="ground")
    assert again.status == "unsolvable" and again.proof == warm_engine.UNCHANGED and again.evaluated == 0
    assert again.fd_exit_code == first.fd_exit_code
    with warm_engine.from_scratch():
        searched = planner.plan(task.domain.path, task, BUDGET, engine="ground")
    assert searched.status == "unsolvable" and searched.proof is None
    # a siding d off b lets the ball step aside: a new ground action, a new search, a plan
    wider = _task(tmp_path, CORRIDOR, SWAP % ("d", "(free d) (road b d) (road d b)"))
    planner.plan(wider.domain.path, wider.restrict(["box", "ball", "a", "b", "c"]), BUDGET, engine="ground")
    solved = planner.plan(wider.domain.path, wider, BUDGET, engine="ground")
    assert solved.solved and validate(wider.domain.path, wider.to_pddl(), solved.plan).valid

"""Score-guided expansion: the threshold schedule, Rollback's order, and both loops on a hand-made maze."""

import time

import pytest

from iflax_tools.expansion import LINEAR_REFUTED, Context, incremental_expansion, iterative_expansion, plan_objects, rollback_order, threshold_schedule
from iflax_tools.pddl_task import DOMAINS_DIR, load_task

from conftest import ROOT, TEST_DATA

MAZE = TEST_DATA / "lower" / "maze3x3.pddl"
SCORES = {"a": 0.9, "b": 0.85, "c": 0.5, "d": 0.3, "e": 0.0, "f": 0.81}
OBJECTS = ["g", "a", "b", "c", "d", "e", "f"]


@pytest.fixture(scope="module")
def task():
    return load_task(MAZE, DOMAINS_DIR / "mazenamo" / "domain.pddl")


def test_schedule_starts_at_q_max_and_every_later_step_admits_something():
    steps = threshold_schedule(SCORES, {"g"}, OBJECTS)
    assert steps[0] == (0.81, frozenset({"g", "a", "b", "f"}))  # p >= q: f at exactly 0.81 is in
    qs = [q for q, _ in steps]
    assert qs == sorted(qs, reverse=True) and len(set(qs)) == len(qs)
    for (_, before), (_, after) in zip(steps, steps[1:]):
        assert before < after  # strictly larger: at least one new object per step
    assert [sorted(b - a) for (_, a), (_, b) in zip(steps, steps[1:])] == [["c"], ["d"], ["e"]]
    assert steps[1][0] == pytest.approx(0.81 * 0.9**5)  # the first decayed threshold <= 0.5
    assert steps[-1] == (0.0, frozenset(OBJECTS))  # a zero score enters only with the full set


def test_schedule_admits_the_first_threshold_even_when_it_adds_nothing():
    steps = threshold_schedule({"a": 0.1}, {"g"}, ["g", "a"])
    assert steps == [(0.81, frozenset({"g"})), (pytest.approx(0.81 * 0.9**20), frozenset({"g", "a"}))]


def test_schedule_with_everything_above_q_max_is_one_step():
    assert threshold_schedule({o: 0.99 for o in OBJECTS}, {"g"}, OBJECTS) == [(0.81, frozenset(OBJECTS))]


def test_schedule_follows_q_max_and_gamma():
    steps = threshold_schedule(SCORES, {"g"}, OBJECTS, q_max=0.95, gamma=0.5)
    assert [round(q, 4) for q, _ in steps] == [0.95, 0.475, 0.2375, 0.0]
    assert steps[0][1] == {"g"}


def test_rollback_order_is_score_descending_then_natural_name():
    scores = {"p10": 0.5, "p2": 0.5, "o1": 0.9, "p1": 0.1}
    assert rollback_order(scores, {"p1"}, ["p1", "p10", "p2", "o1", "z"]) == ["o1", "p2", "p10", "z"]


def test_expansion_solves_at_once_with_perfect_scores(task):
    scores = {o: 1.0 for o in ("r", "p0", "p1", "p2", "o1")}
    out = iterative_expansion(Context(task, scores), task.goal_objects(), time.monotonic() + 60)
    assert out.solved and out.n == 0 and [s["status"] for s in out.trace] == ["solved"]
    assert set(out.objects) == {"r", "p0", "p1", "p2", "o1"}
    assert plan_objects(task, out.plan) <= set(out.objects)
    assert out.evaluated is not None


def test_expansion_grows_past_an_unsolvable_sub_task(task):
    # Without o1 its cell p1 is neither empty nor passable, so the first sub-task has no plan.
    scores = {"r": 1.0, "p0": 0.9, "p1": 0.9, "o1": 0.5}
    calls = []
    ctx = Context(task, scores, on_call=calls.append)
    out = iterative_expansion(ctx, task.goal_objects(), time.monotonic() + 60)
    assert [s["status"] for s in out.trace] == ["unsolvable", "solved"]
    assert [c.n_objects for c in calls] == [4, 5]
    assert out.q == pytest.approx(0.81 * 0.9**5) and out.solved


def test_expansion_with_no_time_is_stuck_with_its_sets(task):
    scores = {"p0": 0.9, "p1": 0.5}
    out = iterative_expansion(Context(task, scores), task.goal_objects(), time.monotonic())
    assert out.status == "stuck" and out.n == 0 and out.q == 0.81
    assert out.current == ["p0", "p2", "r"] and out.previous == ["p2", "r"] and not out.previous_planned


def test_expansion_times_out_into_stuck():
    big = load_task(ROOT / "data" / "mazenamo" / "test" / "12x12-medium" / "mazenamo_problem_0.pddl")
    # every object at once: the first call grounds the whole maze (no engine does that in 0.05 s), where a first
    # set of the goal's two objects could be refuted only after the deadline on a busy machine, with no call timed out
    scores = {o: 1.0 for o in big.objects}
    out = iterative_expansion(Context(big, scores), big.goal_objects(), time.monotonic() + 0.05)
    assert out.status == "stuck" and out.trace and out.trace[-1]["status"] == "timeout"


def test_incremental_expansion_adds_one_object_at_a_time_in_score_order(task):
    scores = {"p0": 0.9, "p1": 0.8, "o1": 0.7, "p3": 0.6}
    out = incremental_expansion(Context(task, scores), {"r", "p2"}, time.monotonic() + 60, try_start=False)
    assert [s["added"] for s in out.trace] == ["p0", "p1", "o1"]
    assert [s["status"] for s in out.trace] == ["unsolvable", "unsolvable", "solved"]
    assert out.solved and set(out.objects) == {"r", "p0", "p1", "p2", "o1"}


def test_rollback_plans_first_the_smallest_set_whose_relaxation_reaches_the_goal():
    from iflax_tools.reachability import goal_reachable

    big = load_task(ROOT / "data" / "mazenamo" / "test" / "12x12-medium" / "mazenamo_problem_0.pddl")
    start = big.goal_objects()
    calls = []
    out = incremental_expansion(Context(big, {}, on_call=calls.append), start, time.monotonic() + 60)
    assert out.solved
    order = rollback_order({}, start, big.objects)
    refuted = [c for c in calls if c.proof == "reachability"]
    assert len(refuted) == LINEAR_REFUTED  # one at a time, then a look-ahead past the rest
    assert out.trace[LINEAR_REFUTED]["status"] == "unreachable"
    first = calls[LINEAR_REFUTED]
    size = first.n_objects - len(start)  # the first set planned next: start and that many objects of Rollback's order
    assert goal_reachable(big.restrict(frozenset(start).union(order[:size]))) is True
    assert goal_reachable(big.restrict(frozenset(start).union(order[:size - 1]))) is False
    assert out.trace[LINEAR_REFUTED]["passed_over"] == size - LINEAR_REFUTED  # start was the first refuted set


def test_a_set_another_branch_searches_is_not_planned_twice(task):
    scores = {"r": 1.0, "p0": 0.9, "p1": 0.9, "o1": 0.5}
    first = frozenset({"r", "p0", "p1", "p2"})  # the first step's set (unsolvable without o1)
    calls = []
    out = iterative_expansion(Context(task, scores, on_call=calls.append), task.goal_objects(),
                              time.monotonic() + 60, skip=first.__eq__)
    assert out.solved and [c.n_objects for c in calls] == [5]  # straight to the next step
    calls.clear()
    order = {"p0": 0.9, "p1": 0.8, "o1": 0.7, "p3": 0.6}
    held = {"r", "p2", "p0", "p1", "o1"}  # the set Rollback would solve on
    out = incremental_expansion(Context(task, order, on_call=calls.append), {"r", "p2"}, time.monotonic() + 60,
                                try_start=False, skip=held.__eq__)
    assert [s["status"] for s in out.trace][:3] == ["unsolvable", "unsolvable", "skipped"]
    assert 5 not in [c.n_objects for c in calls]


def test_full_set_unsolvable_ends_expansion_as_unsolvable(tmp_path, task):
    blocked = MAZE.read_text().replace("(posEmpty p2)", "").replace("(oAt o1 p1)", "(oAt o1 p2)")
    path = tmp_path / "blocked.pddl"
    path.write_text(blocked.replace("(isLight o1)", ""))  # a heavy o1 on p2: nothing can free the goal
    t = load_task(path, DOMAINS_DIR / "mazenamo" / "domain.pddl")
    out = iterative_expansion(Context(t, {"p0": 0.9}), t.goal_objects(), time.monotonic() + 60)
    assert out.status == "unsolvable" and out.trace[-1]["n_objects"] == len(t.objects)

"""domains/logisticsplus/domain.pddl and its rules (two-way VAL compatibility with the published
difficultlogistics: test_published_domains.py)."""

import re

from conftest import ROOT, published_domain, published_problems, requires_shared
from iflax_tools.pddl_task import DOMAINS_DIR, load_domain, load_task
from iflax_tools.planner import plan
from iflax_tools.validator import validate

OURS = DOMAINS_DIR / "logisticsplus" / "domain.pddl"


def test_vocabulary_and_requirements():
    dom = load_domain(OURS)
    assert dom.name == "difficultlogistics"  # the published problems' (:domain) name
    assert not dom.typed
    assert set(dom.predicates) == {
        "OBJ", "TRUCK", "AIRPLANE", "LOCATION", "CITY", "AIRPORT", "at", "in", "in-city", "road",
        "air-link", "on-ground", "on", "clear", "ground-free", "slot-free", "locked", "switch-for",
        "key-package"}
    text = OURS.read_text()
    assert re.search(r"\(:requirements :strips :negative-preconditions\)", text)


LOCKED = """(define (problem locked) (:domain difficultlogistics)
  (:objects p k t l1 l2 l3 c)
  (:init (OBJ p) (OBJ k) (TRUCK t) (LOCATION l1) (LOCATION l2) (LOCATION l3) (CITY c)
         (in-city l1 c) (in-city l2 c) (in-city l3 c) (road l1 l2) (road l2 l1) (road l1 l3) (road l3 l1)
         (at t l1) (slot-free t) (at p l2) (on-ground p) (clear p) (ground-free l3)
         (locked l2) (switch-for l3 l2) %s)
  (:goal (and (at p l1))))"""


def test_driving_into_a_locked_hub_needs_a_key_at_its_panel():
    assert not validate(OURS, LOCKED % "(key-package k) (at k l1) (on-ground k) (clear k)",
                        ["(drive-truck t l1 l2 c)"]).valid
    with_key = plan(OURS, LOCKED % "(key-package k) (at k l1) (on-ground k) (clear k)", 30)
    assert with_key.solved and any(s.startswith("(activate-switch k t l3 l2") for s in with_key.plan)
    assert plan(OURS, LOCKED % "(at k l1) (on-ground k) (clear k)", 30).status == "unsolvable"


# ---------------------------------------------------------------- rules.json


def _rules():
    from iflax_tools.rules import load_rules

    return load_rules(DOMAINS_DIR / "logisticsplus" / "rules.json")


@requires_shared
def test_rr1_unlocks_every_hub():
    from iflax_tools.rules import relax

    task = load_task(published_problems("difficultlogistics/train")[10])
    assert any(a[0] == "locked" for a in task.init)
    relaxed = relax(task, _rules(), "RR1")
    assert relaxed.init == frozenset(a for a in task.init if a[0] != "locked")
    text = relaxed.to_pddl()
    res = plan(OURS, text, 30)
    assert res.solved and validate(published_domain("difficultlogistics"), text, res.plan).valid


@requires_shared
def test_second_relaxation_keeps_goal_packages_on_the_ground():
    from iflax_tools.rules import relax

    task = load_task(published_problems("difficultlogistics/train")[0])
    relaxed = relax(task, _rules(), "RR2")
    goal_pkgs = {a[1] for a in task.goal}
    assert {a[1] for a in relaxed.init if a[0] == "OBJ"} == goal_pkgs
    assert not any(a[0] in ("on", "locked") for a in relaxed.init)
    assert {a[1] for a in relaxed.init if a[0] == "on-ground"} == goal_pkgs
    assert {a[1] for a in relaxed.init if a[0] == "clear"} == goal_pkgs
    at = {a[1]: a[2] for a in relaxed.init if a[0] == "at"}
    locations = {a[1] for a in relaxed.init if a[0] == "LOCATION"}
    assert {a[1] for a in relaxed.init if a[0] == "ground-free"} == locations - {at[p] for p in goal_pkgs}
    text = relaxed.to_pddl()
    res = plan(OURS, text, 30)
    assert res.solved and validate(OURS, text, res.plan).valid


def test_comp_pairs_arguments_and_keeps_hubs_and_keys():
    from iflax_tools.pddl_task import parse_task
    from iflax_tools.rules import comp

    task = parse_task(LOCKED % "(key-package k) (at k l1) (on-ground k) (clear k)", load_domain(OURS))
    # l2 is locked and k a key: always kept; k pulls its place l1, the places their city c, l2 its panel l3; `at`
    # runs forward only, so a kept place does not pull what stands on it (p at l2, the truck t at l1)
    assert comp(task, [], _rules()) == {"k", "l2", "l1", "l3", "c"}
    nokey = parse_task(LOCKED.replace("(locked l2) (switch-for l3 l2) ", "") % "", load_domain(OURS))
    assert comp(nokey, ["t"], _rules()) == {"t", "l1", "c"}


def test_second_relaxation_sets_a_goal_package_on_a_dropped_one_on_the_ground():
    from iflax_tools.pddl_task import parse_task
    from iflax_tools.rules import relax

    # p (goal) stands on q (not a goal): dropping q must leave p on the ground, not floating
    stacked = LOCKED.replace("(at p l2) (on-ground p) (clear p)",
                             "(at p l2) (on p q) (clear p) (OBJ q) (at q l2) (on-ground q)")
    task = parse_task(stacked.replace("(:objects p k", "(:objects p q k") % "", load_domain(OURS))
    relaxed = relax(task, _rules(), "RR2")
    assert "q" not in relaxed.objects
    assert {("on-ground", "p"), ("clear", "p")} <= relaxed.init and not any(a[0] == "on" for a in relaxed.init)
    text = relaxed.to_pddl()
    res = plan(OURS, text, 30)
    assert res.solved and validate(OURS, text, res.plan).valid


@requires_shared
def test_the_default_relaxation_reads_a_relaxed_plan_off_the_delete_relaxation():
    """DR: no steps, so the relaxed task is the task; its relaxed plan's objects come with no planner call and,
    closed under Comp with the goal's, hold the locked hubs and the key packages that open them."""
    from iflax_tools.expansion import Context
    from iflax_tools.recovery import relaxed_plan_objects, sketch_set
    from iflax_tools.rules import relax

    task = load_task(published_problems("difficultlogistics/train")[10])
    rules = _rules()
    assert rules.default_relaxation == "DR" and relax(task, rules).init == task.init
    calls = []
    sketch = relaxed_plan_objects(Context(task, {}, rules, on_call=calls.append), None, float("inf"))
    assert sketch and [c.message.split(":")[0] for c in calls] == ["delete-relaxed"]
    base = sketch_set(task, rules, sketch)
    assert {a[1] for a in task.init if a[0] in ("locked", "key-package")} <= base and task.goal_objects() <= base
    assert len(base) < len(task.objects)


def test_the_delete_relaxed_plan_goes_through_the_lock_it_needs():
    """A validation problem whose goal lies behind a locked hub: the relaxed plan reads `(not (locked ?to))` as a
    fact that only activate-switch adds, so it fetches the key (from another city, by plane), and Restart's base
    holds those objects; with negative preconditions dropped, it drove straight through the lock."""
    from iflax_tools import reachability
    from iflax_tools.recovery import sketch_set

    task = load_task(ROOT / "data" / "logisticsplus" / "valtest" / "difficultlogistics_problem_15.pddl")
    verdict, actions = reachability.relaxed_plan(task)
    assert verdict is reachability.REACHABLE
    assert ("activate-switch", ("pkg2_1", "truck1_1", "l1_9", "l1_6")) in actions
    objects = {a for _, args in actions for a in args}
    planes = {args[0] for name, args in actions if name == "fly-airplane"}  # which plane flies depends on set order
    assert planes and {"pkg2_1", "l2_7", "l1_5"} | planes <= sketch_set(task, _rules(), objects)
    assert reachability.domain_relaxation(task.domain.path, negations=True).negated == (("locked", 1),)

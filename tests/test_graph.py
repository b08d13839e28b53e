"""The graph layer: exact features of a hand-made problem, the n-ary edge rule, round trips, published domains."""

import json
import subprocess
import sys

import pytest

from conftest import ROOT, TEST_DATA, published_domain, published_problems, requires_shared
from iflax_tools.exitcodes import BAD_INPUT, ToolError
from iflax_tools.graph import check_graph, dumps, task_to_graph, vocabulary
from iflax_tools.pddl_task import load_domain, load_task

TINY = TEST_DATA / "tiny" / "problem.pddl"


@pytest.fixture(scope="module")
def tiny():
    return task_to_graph(load_task(TINY))


def named_edges(rec):
    names = rec["vocabulary"]["edge_features"]
    return {
        (rec["objects"][s], rec["objects"][r]): {names[i] for i, bit in enumerate(row) if bit}
        for s, r, row in zip(rec["senders"], rec["receivers"], rec["edge_features"])
    }


def test_vocabulary_comes_from_the_domain_sorted():
    vocab = vocabulary(load_domain(TEST_DATA / "tiny" / "domain.pddl"))
    assert vocab["types"] == ["agent", "item", "room"]
    assert vocab["node_features"] == [
        "type:agent", "type:item", "type:room", "init:lit", "init:open", "goal:lit", "goal:open"]
    assert vocab["graph_features"] == ["init:free", "goal:free"]
    assert vocab["edge_features"][:4] == ["at:init:forward", "at:init:reverse", "at:goal:forward", "at:goal:reverse"]
    assert len(vocab["edge_features"]) == 5 * 4  # at, between, carrying, door, in


def test_header_and_objects(tiny):
    assert tiny["format"] == "iflax-graph" and tiny["version"] == 1
    assert tiny["domain_name"] == "tiny"
    assert tiny["problem"] == str(TINY) and tiny["domain"] == str(TEST_DATA / "tiny" / "domain.pddl")
    assert tiny["objects"] == ["Key", "bot", "junk", "r1", "r2", "r3", "r4"]
    assert tiny["types"] == ["item", "agent", "item", "room", "room", "room", "room"]
    assert tiny["goal_objects"] == ["Key", "r3"]


def test_node_features_exactly(tiny):
    assert tiny["node_features"] == [
        [0, 1, 0, 0, 0, 0, 0],  # Key: item
        [1, 0, 0, 0, 0, 0, 0],  # bot: agent
        [0, 1, 0, 0, 0, 0, 0],  # junk: item
        [0, 0, 1, 1, 0, 0, 0],  # r1: room, lit in init
        [0, 0, 1, 0, 1, 0, 0],  # r2: room, open in init
        [0, 0, 1, 0, 0, 1, 0],  # r3: room, lit in the goal
        [0, 0, 1, 0, 0, 0, 0],  # r4: room
    ]
    assert tiny["graph_features"] == [1, 0]  # (free) in init, not in the goal


def both_ways(a, b, relation):
    """Return the expected edge pair of one unmerged fact: a -> b 'forward' and b -> a 'reverse'."""
    return {(a, b): {f"{relation}:forward"}, (b, a): {f"{relation}:reverse"}}


def test_edges_exactly_with_merging_and_the_ternary_rule(tiny):
    assert named_edges(tiny) == {
        **both_ways("Key", "r2", "in:init"),
        **both_ways("Key", "r3", "in:goal"),
        **both_ways("bot", "r1", "at:init"),
        **both_ways("junk", "r4", "in:init"),
        # (door r1 r2), (door r2 r1) and (between r1 r2 r4) merge into one edge per ordered pair
        ("r1", "r2"): {"door:init:forward", "door:init:reverse", "between:init:forward"},
        ("r2", "r1"): {"door:init:forward", "door:init:reverse", "between:init:reverse"},
        **both_ways("r2", "r3", "door:init"),
        **both_ways("r1", "r4", "between:init"),
        **both_ways("r2", "r4", "between:init"),
    }
    pairs = list(zip(tiny["senders"], tiny["receivers"]))
    assert pairs == sorted(pairs) and len(set(pairs)) == len(pairs)
    # one raw vector, to pin the column layout too
    r1, r2 = tiny["objects"].index("r1"), tiny["objects"].index("r2")
    row = tiny["edge_features"][pairs.index((r1, r2))]
    assert row == [0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0]


def test_round_trip_is_identical(tiny):
    line = dumps(tiny)
    again = dumps(json.loads(line))
    assert again == line
    assert dumps(task_to_graph(load_task(TINY))) == line  # deterministic across calls
    assert check_graph(json.loads(line)) == tiny


def test_output_does_not_depend_on_hash_seed():
    code = ("import sys; from iflax_tools.graph import dumps, task_to_graph; "
            "from iflax_tools.pddl_task import load_task; sys.stdout.write(dumps(task_to_graph(load_task(sys.argv[1]))))")
    outs = {
        subprocess.run([sys.executable, "-c", code, str(TINY)], capture_output=True, text=True, cwd=ROOT,
                       env={"PYTHONHASHSEED": seed, "PATH": "/usr/bin:/bin"}, check=True).stdout
        for seed in ("1", "2", "3")
    }
    assert len(outs) == 1


@pytest.mark.parametrize("change, message", [
    ({"format": "iflax-label"}, "not a graph record"),
    ({"version": 2}, "version 2 unsupported"),
    ({"senders": [0, 99] * 8}, "inconsistent sizes"),
    ({"node_features": [[0]]}, "inconsistent sizes"),
])
def test_check_graph_rejects_malformed_records(tiny, change, message):
    with pytest.raises(ToolError, match=message) as err:
        check_graph({**tiny, **change})
    assert err.value.code == BAD_INPUT


def test_missing_field_is_named(tiny):
    rec = dict(tiny)
    del rec["senders"]
    with pytest.raises(ToolError, match="lacks senders"):
        check_graph(rec)


@requires_shared
@pytest.mark.parametrize("name, split", [
    ("mazenamo", "mazenamo/8x8_train"),
    ("sokomindplus", "sokomindplus/train"),
    ("difficultlogistics", "difficultlogistics/train"),
])
def test_published_domains(name, split):
    problem = published_problems(split)[0]
    rec = task_to_graph(load_task(problem, published_domain(name)))
    check_graph(rec)
    assert rec["objects"] and len(rec["senders"]) > 0
    assert all(any(row) for row in rec["node_features"]) or name == "difficultlogistics"
    assert dumps(json.loads(dumps(rec))) == dumps(rec)


@requires_shared
def test_untyped_logistics_type_predicates_are_unary_features():
    problem = published_problems("difficultlogistics/train")[0]
    rec = task_to_graph(load_task(problem, published_domain("difficultlogistics")))
    vocab = rec["vocabulary"]
    assert vocab["types"] == ["object"] and set(rec["types"]) == {"object"}
    col = vocab["node_features"].index("init:TRUCK")
    trucks = [o for o, row in zip(rec["objects"], rec["node_features"]) if row[col]]
    assert trucks and all(t.startswith("truck") for t in trucks)
    assert all(row[vocab["node_features"].index("type:object")] == 1 for row in rec["node_features"])


@requires_shared
def test_mazenamo_layout_matches_across_problems():
    dom = published_domain("mazenamo")
    a, b = (task_to_graph(load_task(p, dom)) for p in published_problems("mazenamo/8x8_train")[:2])
    assert a["vocabulary"] == b["vocabulary"]
    assert a["vocabulary"]["graph_features"] == ["init:handempty", "goal:handempty"]
    goal = a["goal_objects"]
    assert "r" in goal and len(goal) == 2


FERRY_LIKE = """(define (domain hops)
  (:predicates (loc ?l) (at ?l) (not-eq ?a ?b))
  (:action hop :parameters (?a ?b) :precondition (and (at ?a) (not-eq ?a ?b)) :effect (and (at ?b) (not (at ?a)))))
"""


def hops_problem(tmp_path, n: int, drop_one: bool = False):
    locs = [f"l{i}" for i in range(n)]
    pairs = [(a, b) for a in locs for b in locs if a != b][1 if drop_one else 0:]
    (tmp_path / "domain.pddl").write_text(FERRY_LIKE)
    problem = tmp_path / f"p{n}.pddl"
    problem.write_text(f"(define (problem p{n}) (:domain hops) (:objects {' '.join(locs)}) (:init (at l0) "
                       + " ".join(f"(loc {x})" for x in locs) + " " + " ".join(f"(not-eq {a} {b})" for a, b in pairs)
                       + f") (:goal (at l{n - 1})))")
    return load_task(problem, tmp_path / "domain.pddl")


def test_an_inequality_between_every_two_objects_adds_no_edge(tmp_path):
    """`not-eq` between every two of 6 locations tells no location from another: no edge; one pair short of
    that, or between 4 locations only, it is a relation like any other."""
    edge_preds = lambda rec: {name.split(":")[0] for names in named_edges(rec).values() for name in names}
    assert edge_preds(task_to_graph(hops_problem(tmp_path, 6))) == set()
    assert edge_preds(task_to_graph(hops_problem(tmp_path, 6, drop_one=True))) == {"not-eq"}
    assert edge_preds(task_to_graph(hops_problem(tmp_path, 4))) == {"not-eq"}

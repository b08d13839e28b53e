"""Task -> graph record: the relational graph of the paper, with a feature layout fixed by the domain file.

No torch here: `pddl2graph` runs once per task and must stay fast to start.

Layout (every problem of a domain gets the same one, whatever its objects):
- node features = one-hot object type ⊕ multi-hot unary predicates true in init ⊕ multi-hot unary
  predicates required by the goal; an object whose type the domain does not declare gets no type bit;
- edges: every init or goal atom over objects o_1..o_n (n >= 2) adds, for each argument pair i < j,
  the edge o_i -> o_j with bit (pred, init|goal, forward) and o_j -> o_i with bit (pred, init|goal,
  reverse). Edges between the same ordered pair are merged into one edge whose feature is the OR of
  their bits (a multigraph written as one edge per ordered pair); edges are sorted by (sender, receiver).
  Arguments that are domain constants are not nodes and add no edge; an atom with a repeated object
  gives a self-loop. A binary init relation that holds between every two distinct objects of those it relates,
  at least `CLIQUE_MIN` of them (inequality: `not-eq` between every two locations), adds no edge: it tells none of
  them from another, and its edges would swamp every other message a node gets;
- graph features = multi-hot over 0-ary predicates true in init ⊕ required by the goal.
Predicates and types are sorted by name (the parser does not keep file order).
"""

from __future__ import annotations

import json

from .exitcodes import BAD_INPUT, ToolError
from .pddl_task import Domain, Task, natural_key

FORMAT = "iflax-graph"
VERSION = 1
SOURCES = ("init", "goal")
DIRECTIONS = ("forward", "reverse")

CLIQUE_MIN = 5  # objects a relation must join, every two, to be dropped as telling them apart from nothing

REQUIRED_FIELDS = (
    "domain_name", "domain", "problem", "objects", "types", "goal_objects", "vocabulary",
    "node_features", "senders", "receivers", "edge_features", "graph_features",
)


def vocabulary(domain: Domain) -> dict:
    """Return the feature vocabulary of a domain: the name of every node, edge and graph feature column."""
    preds = sorted(domain.predicates)
    unary = [p for p in preds if domain.predicates[p] == 1]
    nary = [p for p in preds if domain.predicates[p] >= 2]
    nullary = [p for p in preds if domain.predicates[p] == 0]
    types = list(domain.types)
    return {
        "types": types,
        "node_features": [f"type:{t}" for t in types]
        + [f"{s}:{p}" for s in SOURCES for p in unary],
        "edge_features": [f"{p}:{s}:{d}" for p in nary for s in SOURCES for d in DIRECTIONS],
        "graph_features": [f"{s}:{p}" for s in SOURCES for p in nullary],
    }


def complete_relations(task: Task) -> set:
    """Return the binary predicates whose init atoms join every two distinct objects among those they name (at
    least `CLIQUE_MIN` objects)."""
    pairs: dict = {}
    for atom in task.init:
        if len(atom) == 3 and atom[1] != atom[2]:
            pairs.setdefault(atom[0], set()).add(atom[1:])
    out = set()
    for pred, held in pairs.items():
        named = {o for pair in held for o in pair}
        if len(named) >= CLIQUE_MIN and len(held) == len(named) * (len(named) - 1):
            out.add(pred)
    return out


def task_to_graph(task: Task) -> dict:
    """Return the graph record of a task (plain JSON types, deterministic)."""
    vocab = vocabulary(task.domain)
    node_col = {name: i for i, name in enumerate(vocab["node_features"])}
    edge_col = {name: i for i, name in enumerate(vocab["edge_features"])}
    graph_col = {name: i for i, name in enumerate(vocab["graph_features"])}
    objects = sorted(task.objects, key=natural_key)
    index = {o: i for i, o in enumerate(objects)}

    nodes = [[0] * len(node_col) for _ in objects]
    for o in objects:
        col = node_col.get(f"type:{task.objects[o]}")
        if col is not None:
            nodes[index[o]][col] = 1
    graph = [0] * len(graph_col)
    edges: dict = {}  # (sender, receiver) -> set of edge feature columns
    uninformative = complete_relations(task)

    for source, atoms in (("init", task.init), ("goal", task.goal)):
        for atom in atoms:
            pred, args = atom[0], atom[1:]
            if source == "init" and pred in uninformative:
                continue
            if not args:
                col = graph_col.get(f"{source}:{pred}")
                if col is not None:
                    graph[col] = 1
                continue
            if len(args) == 1:
                col = node_col.get(f"{source}:{pred}")
                if col is not None and args[0] in index:
                    nodes[index[args[0]]][col] = 1
                continue
            fwd = edge_col.get(f"{pred}:{source}:forward")
            rev = edge_col.get(f"{pred}:{source}:reverse")
            if fwd is None:
                continue
            for i in range(len(args)):
                for j in range(i + 1, len(args)):
                    a, b = args[i], args[j]
                    if a not in index or b not in index:
                        continue
                    edges.setdefault((index[a], index[b]), set()).add(fwd)
                    edges.setdefault((index[b], index[a]), set()).add(rev)

    pairs = sorted(edges)
    width = len(edge_col)
    edge_features = []
    for pair in pairs:
        row = [0] * width
        for col in edges[pair]:
            row[col] = 1
        edge_features.append(row)
    return {
        "format": FORMAT,
        "version": VERSION,
        "domain_name": task.domain.name,
        "domain": task.domain.path,
        "problem": task.path,
        "objects": objects,
        "types": [task.objects[o] for o in objects],
        "goal_objects": sorted(task.goal_objects(), key=natural_key),
        "vocabulary": vocab,
        "node_features": nodes,
        "senders": [s for s, _ in pairs],
        "receivers": [r for _, r in pairs],
        "edge_features": edge_features,
        "graph_features": graph,
    }


def dumps(record: dict) -> str:
    """Return a record as one canonical JSON line (sorted keys, compact), newline included."""
    return json.dumps(record, sort_keys=True, separators=(",", ":")) + "\n"


def check_graph(record: dict, where: str = "record") -> dict:
    """Return the record if it is a well-formed graph record; a ToolError (BAD_INPUT) otherwise."""
    fmt, version = record.get("format"), record.get("version")
    if fmt != FORMAT:
        raise ToolError(f"{where}: not a graph record (format {fmt!r}, expected '{FORMAT}')", BAD_INPUT)
    if version != VERSION:
        raise ToolError(f"{where}: graph record version {version!r} unsupported (expected {VERSION})", BAD_INPUT)
    missing = [k for k in REQUIRED_FIELDS if k not in record]
    if missing:
        raise ToolError(f"{where}: graph record lacks {', '.join(missing)}", BAD_INPUT)
    n, vocab = len(record["objects"]), record["vocabulary"]
    try:
        widths = len(vocab["node_features"]), len(vocab["edge_features"]), len(vocab["graph_features"])
    except (TypeError, KeyError):
        raise ToolError(f"{where}: graph record has a malformed vocabulary", BAD_INPUT) from None
    m = len(record["senders"])
    ok = (
        len(record["node_features"]) == n
        and all(len(row) == widths[0] for row in record["node_features"])
        and len(record["receivers"]) == m
        and len(record["edge_features"]) == m
        and all(len(row) == widths[1] for row in record["edge_features"])
        and len(record["graph_features"]) == widths[2]
        and all(isinstance(i, int) and 0 <= i < n for i in record["senders"] + record["receivers"])
    )
    if not ok:
        raise ToolError(f"{where}: graph record of {record.get('problem')} has inconsistent sizes", BAD_INPUT)
    return record

"""Recovery rules inferred from a domain file and sample problems, for a domain that ships no ``rules.json``.

What is inferred (the rules file's format, `rules.py`), and why:

- **The relaxation ``DR``** (the default): no steps, and its relaxed plan is read off the delete relaxation of the
  whole task (``"plan": "delete-relaxed"``), so Repair and Restart get a base in milliseconds without grounding the
  full task. It never loses the goal: a task whose goal the delete relaxation cannot reach is unsolvable.
- **Complementary pairs** from the binary predicates of the init: for ``(P a b)``, a kept ⇒ b kept ("forward")
  when every a has one b in every sample init (P is a function of a: a thing's place, a hub's panel), and b kept ⇒
  a kept ("backward") when every b has one a (a slot that holds one thing: the thing in it is what blocks or
  frees it). A static relation that chains objects (some object is a first argument and a second one: roads,
  grid adjacency) would close a set over the whole map: it is no pair; where each object has few partners
  (at most `NEIGHBOUR_DEGREE`) it becomes a ``neighbours`` predicate, which only `widen` follows, a bounded
  number of steps.
- **Keep rules** for the unary facts that actions delete and never add (a lock that only opens): the objects
  they name are always kept, since a sub-task without them would have nothing to undo; and so are the objects of
  the static unary facts that only the actions undoing them require (the keys). The delete relaxation ignores
  locks, so no relaxed plan names what opens them.
"""

from __future__ import annotations

from collections import defaultdict

from . import reachability

DEFAULT_RELAXATION = "DR"
NEIGHBOUR_DEGREE = 8  # partners an object may have, at most, along a neighbour predicate


def _effect_atoms(effect, out_add: set, out_del: set) -> None:
    """Collect the predicate names an effect adds and deletes (conditions of `when` and quantifiers skipped)."""
    if not effect or not isinstance(effect, list):
        return
    head = effect[0]
    if head == "and":
        for part in effect[1:]:
            _effect_atoms(part, out_add, out_del)
    elif head == "not":
        if isinstance(effect[1], list) and effect[1]:
            out_del.add(str(effect[1][0]).lower())
    elif head == "when":
        _effect_atoms(effect[2], out_add, out_del)
    elif head == "forall":
        _effect_atoms(effect[2], out_add, out_del)
    elif head not in ("increase", "decrease", "assign", "scale-up", "scale-down"):
        out_add.add(str(head).lower())


def _actions(domain_path: str) -> list:
    """Return (static-or-not unary precondition predicates, added, deleted) of each action of a domain file."""
    out = []
    for entry in reachability.parsed_domain(domain_path)[2:]:
        if entry and entry[0] == ":action":
            fields = dict(zip(entry[2::2], entry[3::2]))
            added, deleted = set(), set()
            _effect_atoms(fields.get(":effect"), added, deleted)
            unary = {str(a[0]).lower() for a in reachability.positive_conjuncts(fields.get(":precondition"))
                     if len(a) == 2}
            out.append((unary, added, deleted))
    return out


def infer_rules(domain_path: str, domain_name: str, problems: list) -> dict:
    """Return a rules file's content (a dict in `rules.py`'s format) inferred from a domain file and sample
    problems (`Task`s of it, at least one)."""
    actions = _actions(domain_path)
    added = set().union(*(a for _, a, _ in actions))
    deleted = set().union(*(d for _, _, d in actions))
    changed = added | deleted
    spelling = {a[0].lower(): a[0] for t in problems for a in t.init}
    static_unary = {a[0].lower() for t in problems for a in t.init if len(a) == 2} - changed
    functional, inverse, chained, degree, seen = (defaultdict(lambda: True), defaultdict(lambda: True),
                                                  defaultdict(bool), defaultdict(int), set())
    for task in problems:
        images, preimages = defaultdict(set), defaultdict(set)  # (predicate, object) -> its seconds / its firsts
        for atom in task.init:
            if len(atom) == 3:
                pred = atom[0].lower()
                seen.add(pred)
                images[(pred, atom[1])].add(atom[2])
                preimages[(pred, atom[2])].add(atom[1])
        for key, values in images.items():
            functional[key[0]] &= len(values) == 1
            chained[key[0]] |= key in preimages  # an object both first and second: a chain
        for key, values in preimages.items():
            inverse[key[0]] &= len(values) == 1
        for key in images.keys() | preimages.keys():
            degree[key[0]] = max(degree[key[0]], len(images.get(key, set()) | preimages.get(key, set())))
    complementary, neighbours = [], []
    for pred in sorted(seen):
        if pred not in changed and chained[pred]:
            if degree[pred] <= NEIGHBOUR_DEGREE:
                neighbours.append(spelling[pred])
            continue
        direction = {(True, True): "both", (True, False): "forward", (False, True): "backward"}.get(
            (functional[pred], inverse[pred]))
        if direction is not None:
            complementary.append({"pair": spelling[pred], "args": [1, 2], "direction": direction})
    in_init = {a[0].lower() for t in problems for a in t.init if len(a) == 2}
    one_way = (deleted - added) & in_init
    openers = [unary for unary, _, dels in actions if dels & one_way]
    others = set().union(*(unary for unary, _, dels in actions if not dels & one_way))
    keys = (set().union(*openers) & static_unary) - others if openers else set()
    complementary += [{"keep": {"has": [spelling[p]]}} for p in sorted(one_way | keys)]
    return {
        "format": "iflax-rules", "version": 1, "domain": domain_name, "inferred": True,
        "default_relaxation": DEFAULT_RELAXATION,
        "relaxations": {DEFAULT_RELAXATION: {
            "description": "the delete relaxation of the whole task: a relaxed plan read off it, no planner call",
            "steps": [], "plan": "delete-relaxed"}},
        "complementary": complementary,
        "neighbours": neighbours,
    }

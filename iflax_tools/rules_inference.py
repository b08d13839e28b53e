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

from . import reachability, rules as rules_mod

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


def _action_fields(parsed: list) -> list:
    """Return (keyword -> body, parameter -> type) of each action of a parsed domain."""
    out = []
    for entry in parsed:
        if entry and entry[0] == ":action":
            fields = dict(zip(entry[2::2], entry[3::2]))
            out.append((fields, dict(reachability._typed_list(fields.get(":parameters", [])))))
    return out


def _actions(domain_path: str) -> list:
    """Return (static-or-not unary precondition predicates, added, deleted) of each action of a domain file."""
    out = []
    for fields, _ in _action_fields(reachability.parsed_domain(domain_path)):
        added, deleted = set(), set()
        _effect_atoms(fields.get(":effect"), added, deleted)
        unary = {str(a[0]).lower() for a in reachability.positive_conjuncts(fields.get(":precondition"))
                 if len(a) == 2}
        out.append((unary, added, deleted))
    return out


def _try_adds(effect, deleted: bool = False) -> list:
    try:
        return reachability._adds(effect, deleted)
    except reachability._Unsupported:
        return []


def _supertypes(parsed: list) -> dict:
    """Return each declared type's ancestors, itself included (``object`` is everyone's)."""
    parent = {}
    for entry in parsed:
        if entry and entry[0] == ":types":
            parent = {name: typ for name, typ in reachability._typed_list(entry[1:]) if isinstance(typ, str)}
    def up(t, seen=()):
        return {t, "object"} | (up(parent[t], seen + (t,)) if t in parent and t not in seen else set())
    return defaultdict(lambda: {"object"}, {t: up(t) for t in set(parent) | set(parent.values())})


def _related(a: str, b: str, ancestors: dict) -> bool:
    return a in ancestors[b] or b in ancestors[a]


def _movers(parsed: list, static_unary: set) -> list:
    """Return one (type, static unary needs, frees) per action parameter whose leaving adds a unary fact:
    frees lists (deleted predicate, the parameter's position in it, the other position, the added predicate, the
    other argument's type)."""
    out = []
    for fields, types in _action_fields(parsed):
        pre = reachability.positive_conjuncts(fields.get(":precondition"))
        adds = _try_adds(fields.get(":effect"))
        frees = defaultdict(list)
        for atom in _try_adds(fields.get(":effect"), deleted=True):
            if len(atom) != 3 or not all(a in types for a in atom[1:]):
                continue
            for i in (1, 2):
                o, y = atom[i], atom[3 - i]
                frees[o] += [(atom[0], i, 3 - i, q[0], types[y]) for q in adds if len(q) == 2 and q[1] == y]
        for o, found in frees.items():
            if found:
                needs = frozenset(a[0] for a in pre if len(a) == 2 and a[1] == o and a[0] in static_unary)
                out.append((types[o], needs, found))
    return out


def _obstacle_relaxations(parsed: list, static_unary: set, spelling: dict, problems: list) -> tuple:
    """Return ({name: relaxation}, the default's name or None): one relaxation per kind of obstacle (module
    docstring), the kinds most actions move first."""
    ancestors = _supertypes(parsed)
    movers = _movers(parsed, static_unary)
    needed_by = defaultdict(set)  # unary predicate -> the parameter types of each action that needs it
    for fields, types in _action_fields(parsed):
        for a in reachability.positive_conjuncts(fields.get(":precondition")):
            if len(a) == 2:
                needed_by[a[0]].add(frozenset(types.values()))

    def blocks(typ, q):  # some action that needs q moves no object of typ's kind
        return any(not any(_related(typ, t, ancestors) for t in types) for types in needed_by[q])

    same_kind = {}  # binary predicate -> its two argument types
    for entry in parsed:
        if entry and entry[0] == ":predicates":
            for form in entry[1:]:
                args = reachability._typed_list(form[1:])
                if len(args) == 2:
                    same_kind[form[0]] = [t for _, t in args]
    kinds = {(typ, needs) for typ, needs, frees in movers if any(blocks(typ, f[3]) for f in frees)}
    ranked = []
    for typ, needs in kinds:
        moving = [m for m in movers if m[0] in ancestors[typ] and m[1] <= needs]
        frees = sorted({f for m in moving for f in m[2]})
        ranked.append((-len(moving), len(needs), typ, sorted(needs), frees))
    relaxations, default = {}, None
    for n, (_, _, typ, needs, frees) in enumerate(sorted(ranked), 1):
        on_remove = [{"match": [spelling.get(p, p)] + ["?o" if k == i else "?y" for k in (1, 2)],
                      "unless": [[spelling.get(p, p)] + ["?other" if k == i else "?y" for k in (1, 2)]],
                      "add": [[spelling.get(q, q), "?y"]]} for p, i, _, q, _ in frees]
        lacks = sorted((p, j) for p, types in same_kind.items() if all(_related(t, typ, ancestors) for t in types)
                       for j in (1, 2) if not any(f[0] == p and f[1] == j for f in frees))
        select = {"type": sorted(t for t in _types_in(problems) if typ in ancestors[t.lower()]) or [typ],
                  "goal": False, "has": [spelling.get(q, q) for q in needs]}
        if lacks:  # never strand what rests on a removed obstacle
            select["lacks"] = [{"pred": spelling.get(p, p), "arg": j} for p, j in lacks]
        name = f"RM{n}"
        relaxations[name] = {
            "description": f"remove the non-goal {typ} objects{' with ' + ', '.join(select['has']) if needs else ''}; "
                           f"what their leaving adds ({', '.join(sorted({a['add'][0][0] for a in on_remove}))}) "
                           "is added",
            "steps": [{"op": "remove", "select": select, "on_remove": on_remove}]}
        if default is None and problems and _helps(relaxations[name], problems, spelling):
            default = name
    return relaxations, default


def _types_in(problems: list) -> set:
    return {t for task in problems for t in task.objects.values()}


def _helps(relaxation: dict, problems: list, spelling: dict) -> bool:
    """Return whether a relaxation removes objects of some sample problem and leaves the goal reachable (in the
    delete relaxation) in each one where it was."""
    rules = rules_mod.rules_from({"relaxations": {"R": relaxation}}, "inferred")
    relaxed = [rules_mod.relax(t, rules, "R") for t in problems]
    return (any(len(r.objects) < len(t.objects) for r, t in zip(relaxed, problems))
            and all(reachability.goal_reachable(r) is not False or reachability.goal_reachable(t) is False
                    for r, t in zip(relaxed, problems)))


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
    spelling.update({p.lower(): p for t in problems[:1] for p in t.domain.predicates})
    try:
        obstacles, default = _obstacle_relaxations(reachability.parsed_domain(domain_path), static_unary, spelling,
                                                   problems)
    except reachability._Unsupported:  # either-types: no obstacle relaxation, the delete relaxation stands
        obstacles, default = {}, None
    return {
        "format": "iflax-rules", "version": 1, "domain": domain_name, "inferred": True,
        "default_relaxation": default or DEFAULT_RELAXATION,
        "relaxations": {DEFAULT_RELAXATION: {
            "description": "the delete relaxation of the whole task: a relaxed plan read off it, no planner call",
            "steps": [], "plan": "delete-relaxed"}, **obstacles},
        "complementary": complementary,
        "neighbours": neighbours,
    }

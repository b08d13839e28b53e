"""The generic engine for a domain's relaxation and complementary rules, read from ``domains/<name>/rules.json``.

This layer knows nothing of the planner, torch or click: it turns a `Task` into a relaxed `Task`
(`relax`) and closes object sets (`comp`). A domain adds rules by adding a JSON file, not code.

The rules file
--------------
::

    {
      "format": "iflax-rules", "version": 1, "domain": "mazenamo",
      "default_relaxation": "RR1",
      "relaxations": {
        "RR1": {"description": "remove all light obstacles", "steps": [STEP, ...]},
        ...
      },
      "complementary": [COMP_RULE, ...],
      "neighbours": ["upTo", "leftTo"]
    }

A relaxation is a list of steps applied in order to the problem's objects and init atoms; the goal is never
touched and **goal objects (and domain constants) are never removed**. Step kinds (key ``op``):

``remove``  ``{"op": "remove", "select": SELECTOR, "on_remove": [REWRITE, ...]}``
    Removes the objects that match the selector, and every init atom that names one of them. Each
    ``on_remove`` rewrite is matched against the init atoms *before* the removal, and only matches that
    bind at least one removed object count; its ``unless`` patterns are checked *after* the removal. This is
    how a freed cell becomes empty: ``{"match": ["oAt", "?o", "?p"], "unless": [["oAt", "?other", "?p"]],
    "add": [["posEmpty", "?p"]]}``. Atoms that still name a removed object are not added.

``rewrite`` ``{"op": "rewrite", "match": PATTERN, "also": [PATTERN...], "unless": [PATTERN...],
    "where": {"?var": SELECTOR}, "delete": true, "add": [PATTERN...]}``
    For every way to match ``match`` (and each ``also`` pattern) against the init atoms such that no
    ``unless`` pattern matches and each ``where`` variable's object matches its selector: delete the atom
    matched by ``match`` (unless ``"delete": false``) and add the ``add`` atoms. All matches are found on the
    init as it was before the step, so a rewrite does not feed on itself. Examples: drop every
    ``(locked ?l)`` with ``{"op": "rewrite", "match": ["locked", "?l"]}``; turn heavy into light with
    ``{"match": ["isHeavy", "?o"], "add": [["isLight", "?o"]]}``; unstack goal packages with
    ``{"match": ["on", "?x", "?y"], "where": {"?x": {"goal": true}}, "add": [["on-ground", "?x"], ["clear", "?y"]]}``.

PATTERN is a list ``[predicate, term, ...]``; a term starting with ``?`` is a variable, anything else a fixed
object name. Variables in ``unless`` that are bound nowhere else match anything.

SELECTOR (every given key must hold; ``{}`` matches every object)::

    {"type": "obstacle" | ["t1", "t2"],          # the object's declared type (untyped domains: "object")
     "has": ["isLight", {"pred": "switch-for", "arg": 2}],   # some init atom names it at that argument
     "lacks": ["isMoveable"],                    # no init atom names it so
     "names": ["o1", "o2"],                      # explicit names (case-insensitive)
     "goal": true | false,                       # it is / is not a goal object
     "via": {"pred": "oAt", "arg": 1, "other": 2, "select": SELECTOR}}
                                  # some init atom names it at `arg` and, at `other`, an object matching SELECTOR

``"has": "isLight"`` is short for ``{"pred": "isLight", "arg": 1}`` (arguments count from 1).

COMP_RULE, the complementary rules that `comp` closes object sets under:

``{"pair": "oAt", "args": [1, 2], "direction": "both"}``
    For every init atom ``(oAt a b)``: a kept ⇒ b kept (``"forward"``), b kept ⇒ a kept (``"backward"``), or
    both (the default). ``args`` may name any two argument positions of the predicate.
``{"keep": SELECTOR}``
    Objects matching the selector are always in the closure (e.g. locked hubs and key packages).

``neighbours`` names the predicates whose init atoms join two neighbouring objects (grid cells): `widen` adds
the objects within N such steps of a set, either way. 3R's ``--sketch-margin N`` widens Repair's patch (the
relaxed plan's objects) so: a relaxed path through a removed obstacle's cell says nothing of where it can go.

Predicate names are matched case-insensitively (PDDL is); added atoms take the domain's spelling.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from .exitcodes import BAD_INPUT, NO_RULES, ToolError
from .pddl_task import Task, domains_dir_for, natural_key

RULES_FILE = "rules.json"
STEP_OPS = ("remove", "rewrite")
DELETE_RELAXED = "delete-relaxed"  # a relaxation's "plan": its relaxed plan read off the delete relaxation
RELAXED_PLANS = ("planner", DELETE_RELAXED)
SELECTOR_KEYS = ("type", "has", "lacks", "names", "goal", "via")
DIRECTIONS = ("both", "forward", "backward")


@dataclass(frozen=True)
class Rules:
    """A domain's relaxations (name -> spec) and complementary rules, as read from its rules file."""

    domain: str
    path: str
    relaxations: dict  # name -> {"description": str, "steps": [step, ...]}, in file order
    default_relaxation: str | None
    complementary: tuple = field(default_factory=tuple)
    neighbours: tuple = ()  # predicates whose init atoms join neighbouring objects (`widen`)

    def delete_relaxed(self, name: str | None) -> bool:
        """Return whether a relaxation (the default one for None) reads its relaxed plan off the delete relaxation."""
        return self.relaxation(name)[1].get("plan") == DELETE_RELAXED

    def relaxation(self, name: str | None) -> tuple:
        """Return (name, spec) of a relaxation, the default one for None; a ToolError for an unknown name."""
        name = name or self.default_relaxation
        if not self.relaxations or name is None:
            raise ToolError(f"domain '{self.domain}' declares no relaxation rules ({self.path})", NO_RULES)
        for known in self.relaxations:
            if known.lower() == name.lower():
                return known, self.relaxations[known]
        raise ToolError(
            f"unknown relaxation rule '{name}' for domain '{self.domain}'; known: {', '.join(self.relaxations)}",
            BAD_INPUT,
        )


def rules_path(domain_name: str) -> Path:
    """Return where the rules file of a domain lives (it may not exist)."""
    return domains_dir_for(domain_name) / RULES_FILE


def find_rules(task_or_domain_name) -> Rules | None:
    """Return the rules of a task's domain (or a domain name), or None when the domain has no rules file."""
    name = task_or_domain_name.domain.name if isinstance(task_or_domain_name, Task) else str(task_or_domain_name)
    path = rules_path(name)
    if not path.is_file():
        return None
    return load_rules(path)


def load_rules(path) -> Rules:
    """Return the rules in a rules file; a ToolError (BAD_INPUT) when it is malformed."""
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as err:
        raise ToolError(f"malformed rules file {path}: {err}", BAD_INPUT) from None
    bad = _problem_in(data)
    if bad:
        raise ToolError(f"malformed rules file {path}: {bad}", BAD_INPUT)
    return rules_from(data, str(path), path.parent.name)


def rules_from(data: dict, source: str, domain: str = "") -> Rules:
    """Return the rules of a well-formed rules file's content; ``source`` names where they came from."""
    relaxations = dict(data.get("relaxations", {}))
    default = data.get("default_relaxation") or (next(iter(relaxations)) if relaxations else None)
    return Rules(str(data.get("domain", domain)), source, relaxations, default,
                 tuple(data.get("complementary", [])), tuple(data.get("neighbours", [])))


def require_rules(task: Task) -> Rules:
    """Return the rules of a task's domain; a ToolError (NO_RULES) when it has none."""
    rules = find_rules(task)
    if rules is None:
        raise ToolError(f"domain '{task.domain.name}' has no rules: no {rules_path(task.domain.name)}", NO_RULES)
    return rules


# ---------------------------------------------------------------- checking a rules file


def _problem_in(data) -> str:
    """Return a description of the first problem in a parsed rules file, or '' when it is well formed."""
    if not isinstance(data, dict) or data.get("format") != "iflax-rules":
        return 'not an object with "format": "iflax-rules"'
    relax = data.get("relaxations", {})
    if not isinstance(relax, dict):
        return '"relaxations" must be an object'
    for name, spec in relax.items():
        if not isinstance(spec, dict) or not isinstance(spec.get("steps"), list):
            return f'relaxation {name} needs a "steps" list'
        if spec.get("plan", "planner") not in RELAXED_PLANS:
            return f'relaxation {name}: "plan" must be one of {", ".join(RELAXED_PLANS)}'
        for step in spec["steps"]:
            if not isinstance(step, dict) or step.get("op") not in STEP_OPS:
                return f"relaxation {name}: step op must be one of {', '.join(STEP_OPS)}: {step}"
            problem = _selector_problem(step.get("select", {})) or "".join(
                _selector_problem(s) for s in step.get("where", {}).values() if isinstance(s, dict)
            )
            if problem:
                return f"relaxation {name}: {problem}"
            for pattern in [step.get("match")] * (step["op"] == "rewrite") + step.get("add", []):
                if not _is_pattern(pattern):
                    return f"relaxation {name}: bad pattern {pattern}"
    default = data.get("default_relaxation")
    if default is not None and default not in relax:
        return f"default_relaxation {default} is not a relaxation"
    for rule in data.get("complementary", []):
        if not isinstance(rule, dict):
            return f"complementary rule must be an object: {rule}"
        if "pair" in rule:
            args = rule.get("args", [1, 2])
            if not (isinstance(args, list) and len(args) == 2 and all(isinstance(a, int) and a >= 1 for a in args)):
                return f"pair rule args must be two positions >= 1: {rule}"
            if rule.get("direction", "both") not in DIRECTIONS:
                return f"pair rule direction must be one of {', '.join(DIRECTIONS)}: {rule}"
        elif "keep" in rule:
            problem = _selector_problem(rule["keep"])
            if problem:
                return problem
        else:
            return f'complementary rule needs "pair" or "keep": {rule}'
    neighbours = data.get("neighbours", [])
    if not (isinstance(neighbours, list) and all(isinstance(n, str) for n in neighbours)):
        return f'"neighbours" must be a list of predicate names: {neighbours}'
    return ""


def _selector_problem(sel) -> str:
    if not isinstance(sel, dict):
        return f"selector must be an object: {sel}"
    unknown = set(sel) - set(SELECTOR_KEYS)
    if unknown:
        return f"unknown selector keys {sorted(unknown)}"
    for via in _as_list(sel.get("via")):
        if not isinstance(via, dict) or "pred" not in via:
            return f'"via" needs an object with "pred": {via}'
        problem = _selector_problem(via.get("select", {}))
        if problem:
            return problem
    return ""


def _is_pattern(p) -> bool:
    return isinstance(p, list) and len(p) >= 1 and all(isinstance(x, str) for x in p)


# ---------------------------------------------------------------- selectors and patterns


class _Index:
    """Init atoms indexed by lower-case predicate, for selectors and pattern matching."""

    def __init__(self, init):
        self.by_pred: dict = {}
        for atom in init:
            self.by_pred.setdefault(atom[0].lower(), []).append(atom)

    def atoms(self, pred: str) -> list:
        return self.by_pred.get(pred.lower(), [])

    def holds(self, pred: str, arg: int, obj: str) -> bool:
        return any(len(a) > arg and a[arg] == obj for a in self.atoms(pred))


def _has_terms(sel_entry) -> tuple:
    if isinstance(sel_entry, str):
        return sel_entry, 1
    return sel_entry["pred"], int(sel_entry.get("arg", 1))


def select(task: Task, selector: dict, index: _Index | None = None) -> set:
    """Return the task's objects that match a selector (see the module docstring)."""
    index = index or _Index(task.init)
    goal = task.goal_objects()
    types = selector.get("type")
    types = {types} if isinstance(types, str) else set(types or ())
    names = {n.lower() for n in selector.get("names", ())}
    out = set()
    for obj, typ in task.objects.items():
        if types and typ not in types:
            continue
        if names and obj.lower() not in names:
            continue
        if "goal" in selector and (obj in goal) != bool(selector["goal"]):
            continue
        if not all(index.holds(*_has_terms(h), obj) for h in _as_list(selector.get("has"))):
            continue
        if any(index.holds(*_has_terms(h), obj) for h in _as_list(selector.get("lacks"))):
            continue
        out.add(obj)
    for via in _as_list(selector.get("via")):
        targets = select(task, via.get("select", {}), index)
        i, j = int(via.get("arg", 1)), int(via.get("other", 2))
        out &= {a[i] for a in index.atoms(via["pred"]) if len(a) > max(i, j) and a[j] in targets}
    return out


def _as_list(x) -> list:
    return [] if x is None else ([x] if isinstance(x, (str, dict)) else list(x))


def _unify(pattern, atom, binding: dict) -> dict | None:
    if len(pattern) != len(atom) or pattern[0].lower() != atom[0].lower():
        return None
    b = dict(binding)
    for term, value in zip(pattern[1:], atom[1:]):
        if term.startswith("?"):
            if b.setdefault(term, value) != value:
                return None
        elif term.lower() != value.lower():
            return None
    return b


def _matches(patterns: list, index: _Index, binding: dict):
    """Yield every extension of ``binding`` that matches all ``patterns`` against the indexed atoms."""
    if not patterns:
        yield binding
        return
    first, rest = patterns[0], patterns[1:]
    for atom in index.atoms(first[0]):
        b = _unify(first, atom, binding)
        if b is not None:
            yield from _matches(rest, index, b)


def _any_match(patterns: list, index: _Index, binding: dict) -> bool:
    """Return True when some pattern list (an `unless`) matches; an empty list never does."""
    return bool(patterns) and next(_matches(patterns, index, binding), None) is not None


def _instantiate(pattern, binding: dict, spelling: dict) -> tuple:
    pred = spelling.get(pattern[0].lower(), pattern[0])
    return (pred,) + tuple(binding.get(t, t) if t.startswith("?") else t for t in pattern[1:])


# ---------------------------------------------------------------- relaxation


def relax(task: Task, rules: Rules, name: str | None = None) -> Task:
    """Return the task relaxed by the named relaxation (the domain's default for None)."""
    _, spec = rules.relaxation(name)
    spelling = {p.lower(): p for p in task.domain.predicates}
    for step in spec["steps"]:
        task = _remove(task, step, spelling) if step["op"] == "remove" else _rewrite(task, step, spelling)
    return task


def _removable(task: Task, objs: set) -> set:
    return objs - task.goal_objects() - set(task.domain.constants)


def _remove(task: Task, step: dict, spelling: dict) -> Task:
    before = _Index(task.init)
    gone = _removable(task, select(task, step.get("select", {}), before))
    kept = {o: t for o, t in task.objects.items() if o not in gone}
    init = {a for a in task.init if not any(x in gone for x in a[1:])}
    after = _Index(init)
    added = set()
    for rw in step.get("on_remove", []):
        for b in _matches([rw["match"]], before, {}):
            if not any(v in gone for v in b.values()):
                continue
            if _any_match(rw.get("unless", []), after, b):
                continue
            for pattern in rw.get("add", []):
                atom = _instantiate(pattern, b, spelling)
                if not any(x in gone for x in atom[1:]):
                    added.add(atom)
    return task.replace(objects=kept, init=init | added)


def _rewrite(task: Task, step: dict, spelling: dict) -> Task:
    index = _Index(task.init)
    where = step.get("where", {})
    selected = {var: select(task, sel, index) for var, sel in where.items()}
    delete, add = set(), set()
    for atom in index.atoms(step["match"][0]):
        first = _unify(step["match"], atom, {})
        if first is None:
            continue
        for b in _matches(step.get("also", []), index, first):
            if any(b.get(var) not in objs for var, objs in selected.items()):
                continue
            if _any_match(step.get("unless", []), index, b):
                continue
            if step.get("delete", True):
                delete.add(atom)
            add.update(_instantiate(p, b, spelling) for p in step.get("add", []))
    return task.replace(init=(set(task.init) - delete) | add)


# ---------------------------------------------------------------- complementary closure


def comp(task: Task, objects, rules: Rules | None) -> set:
    """Return the closure of ``objects`` (names, matched case-insensitively) under the complementary rules."""
    closed = {task.canonical(o) for o in objects}
    if rules is None:
        return closed
    index = _Index(task.init)
    edges: dict = {}  # object -> objects it pulls in
    for rule in rules.complementary:
        if "keep" in rule:
            closed |= select(task, rule["keep"], index)
            continue
        i, j = rule.get("args", [1, 2])
        direction = rule.get("direction", "both")
        for atom in index.atoms(rule["pair"]):
            if len(atom) <= max(i, j):
                continue
            a, b = atom[i], atom[j]
            if direction in ("both", "forward"):
                edges.setdefault(a, set()).add(b)
            if direction in ("both", "backward"):
                edges.setdefault(b, set()).add(a)
    frontier = list(closed)
    while frontier:
        for nxt in edges.get(frontier.pop(), ()):
            if nxt not in closed and nxt in task.objects:
                closed.add(nxt)
                frontier.append(nxt)
    return closed


def widen(task: Task, objects, rules: Rules | None, hops: int) -> set:
    """Return ``objects`` with every object within ``hops`` steps of them along the rules' neighbour predicates."""
    out = {task.canonical(o) for o in objects}
    if rules is None or not rules.neighbours or hops <= 0:
        return out
    index = _Index(task.init)
    near: dict = {}
    for pred in rules.neighbours:
        for atom in index.atoms(pred):
            if len(atom) == 3:
                near.setdefault(atom[1], set()).add(atom[2])
                near.setdefault(atom[2], set()).add(atom[1])
    ring = set(out)
    for _ in range(hops):
        ring = {n for o in ring for n in near.get(o, ()) if n in task.objects} - out
        out |= ring
    return out


def sorted_names(names) -> list:
    """Return object names sorted naturally (p2 before p10)."""
    return sorted(names, key=natural_key)

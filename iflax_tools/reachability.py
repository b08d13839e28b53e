"""Relaxed reachability: is a task's goal reachable when actions never delete? Decided without grounding.

A sound filter for sub-tasks: "unreachable" proves the task unsolvable (delete relaxation), so the planner
need not be called. What the check cannot reason about counts as satisfiable: negative and equality
preconditions, disjunctions, quantifiers and conditions of conditional effects. A domain whose add effects
it cannot read (quantified effects, `either` types) gets no verdict (None) and the planner decides.

Facts spread from the initial state: each new fact triggers the action schemas with a precondition on its
predicate, those are joined against the facts reached so far, and their add effects are queued. The sub-tasks of
one expansion schedule (or of Rollback) are nested, and so are their fixpoints: a larger sub-task's fixpoint
continues the smaller one's (`explore`'s ``previous``), spreading only from what the new objects and atoms add.
"""

from __future__ import annotations

import os
import time
from collections import defaultdict, deque
from dataclasses import dataclass, field
from functools import lru_cache
from itertools import product

REACHABLE, UNREACHABLE = True, False
_CHECK_EVERY = 512  # facts between deadline checks
NOT = "!"  # the prefix of a negated fluent's facts (`relaxed_plan`'s compilation of negative preconditions)
NEGATED_FACTS_MAX = 200_000  # negated facts a task may need (objects ** arity per predicate) for that compilation


@dataclass(frozen=True)
class Schema:
    """An action schema as the relaxation sees it: typed parameters, positive preconditions, add effects."""

    name: str
    params: tuple  # ((variable, type), ...)
    pre: tuple  # ((predicate, term, ...), ...) positive atoms only
    adds: tuple  # ((predicate, term, ...), ...)


@dataclass(frozen=True)
class RelaxedDomain:
    """The schemas and the type hierarchy (type -> its supertypes, itself included) of a domain."""

    schemas: tuple
    supertypes: dict
    constants: dict  # name -> type
    triggers: dict  # predicate -> [_Trigger]: the schemas a new fact of that predicate may enable
    closed: bool  # every parameter of every schema appears in one of its preconditions
    negated: tuple = ()  # (predicate, arity) of the fluents whose negations are compiled in (`negations=True`)


class _Unsupported(Exception):
    pass


def _typed_list(items: list) -> list:
    """Return [(name, type)] of a PDDL typed list (untyped names are of type object)."""
    out, pending = [], []
    it = iter(items)
    for item in it:
        if item == "-":
            typ = next(it)
            if not isinstance(typ, str):
                raise _Unsupported("either types")
            out += [(name, typ) for name in pending]
            pending = []
        else:
            pending.append(item)
    return out + [(name, "object") for name in pending]


def positive_conjuncts(condition) -> list:
    """Return the positive atoms a condition requires; what it cannot read is dropped (counts as true)."""
    if not condition:
        return []
    head = condition[0]
    if head == "and":
        return [a for part in condition[1:] for a in positive_conjuncts(part)]
    if head in ("not", "or", "imply", "exists", "forall", "="):
        return []
    return [tuple(condition)]


def _adds(effect, deleted: bool = False) -> list:
    """Return the atoms an effect adds (``deleted``: those it deletes)."""
    if not effect:
        return []
    head = effect[0]
    if head == "and":
        return [a for part in effect[1:] for a in _adds(part, deleted)]
    if head == "not":
        return [tuple(effect[1])] if deleted else []
    if head == "when":
        return _adds(effect[2], deleted)  # the condition is dropped: more reachable, never less
    if head in ("forall", "increase", "decrease", "assign", "scale-up", "scale-down"):
        raise _Unsupported(head)
    return [] if deleted else [tuple(effect)]


def _negative_conjuncts(condition) -> list:
    """Return the atoms a condition requires false (its top-level conjunction's negated atoms)."""
    if not condition:
        return []
    if condition[0] == "and":
        return [a for part in condition[1:] for a in _negative_conjuncts(part)]
    if condition[0] == "not" and isinstance(condition[1], list) and condition[1] and condition[1][0] != "=":
        return [tuple(condition[1])]
    return []


def _schema(entry: list, negated: set = frozenset()) -> Schema:
    """Return an action's schema; with ``negated`` (fluent predicates), its negative preconditions on them become
    NOT-prefixed preconditions and its deletes of them NOT-prefixed adds."""
    fields = dict(zip(entry[2::2], entry[3::2]))
    params = tuple(_typed_list(fields.get(":parameters", [])))
    pre, adds = positive_conjuncts(fields.get(":precondition")), _adds(fields.get(":effect"))
    if negated:
        pre += [(NOT + a[0],) + a[1:] for a in _negative_conjuncts(fields.get(":precondition")) if a[0] in negated]
        adds += [(NOT + a[0],) + a[1:] for a in _adds(fields.get(":effect"), deleted=True) if a[0] in negated]
    return Schema(entry[1], params, tuple(pre), tuple(adds))


def relaxed_domain(domain_lists: list, negations: bool = False) -> RelaxedDomain | None:
    """Return the relaxation of a parsed domain (the translator's nested lists), or None when unsupported. With
    ``negations``, a negative precondition on a fluent counts (as a NOT-prefixed fact, true where the init lacks the
    atom and added by every action that deletes it) instead of being dropped: still an over-approximation, so a
    relaxed plan then goes through what undoes a lock rather than past it."""
    parents, constants, entries = {}, {}, []
    try:
        for entry in domain_lists[2:]:
            if entry[0] == ":types":
                parents.update(_typed_list(entry[1:]))
            elif entry[0] == ":constants":
                constants.update(_typed_list(entry[1:]))
            elif entry[0] == ":action":
                entries.append(entry)
            elif entry[0] == ":derived":
                raise _Unsupported("derived predicates")
        fields = [dict(zip(entry[2::2], entry[3::2])) for entry in entries]
        negated = {}
        if negations:
            fluents = {a[0] for f in fields for a in _adds(f.get(":effect")) + _adds(f.get(":effect"), deleted=True)}
            negated = {a[0]: len(a) - 1 for f in fields for a in _negative_conjuncts(f.get(":precondition"))
                       if a[0] in fluents}
        schemas = [_schema(entry, set(negated)) for entry in entries]
    except (_Unsupported, StopIteration, IndexError, TypeError):
        return None
    supertypes = {}
    for typ in set(parents) | set(parents.values()) | {"object"}:
        chain, t = [typ], typ
        while t in parents and parents[t] not in chain:
            t = parents[t]
            chain.append(t)
        supertypes[typ] = frozenset(chain + ["object"])
    triggers = defaultdict(list)
    for index, schema in enumerate(schemas):
        for trigger in _triggers(schema, index):
            triggers[trigger.first[0]].append(trigger)
    closed = all({v for v, _ in s.params} <= {t for atom in s.pre for t in atom[1:]} for s in schemas)
    return RelaxedDomain(tuple(schemas), supertypes, constants, dict(triggers), closed, tuple(sorted(negated.items())))


@lru_cache(maxsize=32)
def _parsed(path: str, mtime: float) -> list:
    from fast_downward.translate.pddl_parser.pddl_file import parse_pddl_file

    return parse_pddl_file("domain", path)


@lru_cache(maxsize=32)
def _relaxed(path: str, mtime: float, negations: bool = False) -> RelaxedDomain | None:
    return relaxed_domain(_parsed(path, mtime), negations)


def parsed_domain(domain_path: str) -> list:
    """Return a domain file as the translator's lisp reader gives it (nested lists), read once per process."""
    path = os.path.abspath(domain_path)
    return _parsed(path, os.path.getmtime(path))


def domain_relaxation(domain_path: str, negations: bool = False) -> RelaxedDomain | None:
    """Return the relaxation of a domain file (parsed once per process; ``negations``: see `relaxed_domain`), or
    None when unsupported."""
    path = os.path.abspath(domain_path)
    return _relaxed(path, os.path.getmtime(path), negations)


def goal_reachable(task, deadline: float | None = None) -> bool | None:
    """Return False when the task's goal is unreachable in the delete relaxation, True when it is
    reachable, None when the domain is unsupported or the deadline (time.monotonic) came first."""
    domain = domain_relaxation(task.domain.path)
    if domain is None:
        return None
    return _spread(task, domain, deadline, True, _Fixpoint(domain, {}, set()), *_lowered(task, domain))[0]


def relaxed_plan(task, deadline: float | None = None) -> tuple:
    """Return (verdict, actions): a plan of the delete relaxation as ground actions ``(schema name, arguments)``
    (lower-case), found by spreading facts until the goal holds and chaining back from the goal through each fact's
    first achiever; verdict is REACHABLE with the plan, UNREACHABLE with none, or None (no plan) when the domain is
    unsupported or the deadline (time.monotonic) came first. No grounding, no search: milliseconds where a planner
    call on the same task grounds it whole."""
    domain = domain_relaxation(task.domain.path, negations=True)
    if domain is not None and sum(len(task.objects) ** k for _, k in domain.negated) > NEGATED_FACTS_MAX:
        domain = domain_relaxation(task.domain.path)  # too many negated facts: negative preconditions dropped
    if domain is None:
        return None, []
    objects, init = _lowered(task, domain)
    init = init | _negated_init(domain, objects, init)
    supports: dict = {}
    verdict = _spread(task, domain, deadline, True, _Fixpoint(domain, {}, set()), objects, init, supports)[0]
    if verdict is not REACHABLE:
        return verdict, []
    chosen, seen = {}, set()
    needed = [tuple(map(str.lower, atom)) for atom in task.goal]
    while needed:
        fact = needed.pop()
        if fact in seen or fact in init:
            continue
        seen.add(fact)
        index, args = supports[fact]
        if (index, args) in chosen:
            continue
        schema = domain.schemas[index]
        binding = {v: a for (v, _), a in zip(schema.params, args)}
        chosen[(index, args)] = (schema.name.lower(), args)
        needed += _ground(schema.pre, binding)
    return REACHABLE, list(chosen.values())


@dataclass
class Explored:
    """The whole relaxed fixpoint of a task: every reachable fact, and every ground action whose
    positive preconditions are all reachable (schema index, arguments in parameter order)."""

    reachable: bool  # the goal is among the facts
    facts: set
    actions: set
    state: object = field(default=None, repr=False, compare=False)  # _Fixpoint: what a larger task continues from
    continued: bool = False  # found by continuing a smaller task's fixpoint (`explore`'s ``previous``)


@dataclass
class _Fixpoint:
    """A finished fixpoint's working state: its objects, initial atoms, facts, their indexes and ground actions."""

    domain: RelaxedDomain
    objects: dict  # name -> type, constants included
    init: set
    facts: set = field(default_factory=set)
    actions: set = field(default_factory=set)
    by_pred: dict = field(default_factory=lambda: defaultdict(list))
    by_arg: dict = field(default_factory=lambda: defaultdict(list))
    by_type: dict = field(default_factory=lambda: defaultdict(list))
    is_of: dict = field(default_factory=lambda: defaultdict(set))


def explore(task, deadline: float | None = None, previous: Explored | None = None) -> Explored | None:
    """Return the full relaxed fixpoint of a task (facts and ground actions), or None when the domain is
    unsupported or the deadline (time.monotonic) came first.

    ``previous``: the fixpoint of a smaller task (a subset of this one's objects, of the same types, and of its
    initial atoms: an earlier step of one expansion schedule). Its fixpoint is then continued rather than found
    again, and its sets grow in place: afterwards ``previous`` describes no task and cannot be continued again."""
    domain = domain_relaxation(task.domain.path)
    if domain is None:
        return None
    objects, init = _lowered(task, domain)
    state = previous.state if previous is not None else None
    continued = state is not None and _continues(state, domain, objects, init)
    if continued:
        previous.state = None
    else:
        state = _Fixpoint(domain, {}, set())
    reached = _spread(task, domain, deadline, False, state, objects, init)[0]
    return None if reached is None else Explored(reached, state.facts, state.actions, state, continued)


def _negated_init(domain: RelaxedDomain, objects: dict, init: set) -> set:
    """Return the NOT-prefixed facts that hold initially: each negated fluent's atoms over the objects that the init
    lacks."""
    out = set()
    for pred, arity in domain.negated:
        for args in product(objects, repeat=arity):
            if (pred, *args) not in init:
                out.add((NOT + pred, *args))
    return out


def _continues(state: _Fixpoint, domain: RelaxedDomain, objects: dict, init: set) -> bool:
    """Return True when a fixpoint found for ``state``'s task may be continued into one of this task: the
    same domain, no fewer objects (of the same types) or initial atoms, and every parameter of every schema
    bound by a precondition (else a new object would bind with old facts only, which the new facts never
    trigger)."""
    return (state.domain is domain and domain.closed and state.init <= init
            and all(objects.get(o) == t for o, t in state.objects.items()))


def _lowered(task, domain: RelaxedDomain) -> tuple:
    """Return a task's objects with the domain's constants ({name: type}) and its initial atoms, lower-cased."""
    low = str.lower
    objects = {low(o): low(t) for o, t in task.objects.items()}
    objects.update({low(c): low(t) for c, t in domain.constants.items()})
    return objects, {tuple(map(low, atom)) for atom in task.init}


def _spread(task, domain: RelaxedDomain, deadline, stop_at_goal: bool, state: _Fixpoint, objects: dict,
            init: set, supports: dict | None = None) -> tuple:
    """Return (goal reached: True/False, None at the deadline; the facts; the ground actions found), spreading
    from ``state``: a finished fixpoint of a smaller task, or a new one. ``supports``, when given, gets each
    reached fact's first achiever, (schema index, arguments)."""
    fresh = not state.objects
    facts, by_pred, by_arg, by_type, is_of, actions = (state.facts, state.by_pred, state.by_arg, state.by_type,
                                                       state.is_of, state.actions)
    for obj, typ in objects.items():
        if obj not in state.objects:
            for sup in domain.supertypes.get(typ, (typ, "object")):
                by_type[sup].append(obj)
                is_of[sup].add(obj)
    state.objects.update(objects)
    state.init |= init
    goal = {tuple(map(str.lower, atom)) for atom in task.goal}
    queue = deque(atom for atom in init if atom not in facts)
    if fresh:
        for index, schema in enumerate(domain.schemas):
            if not schema.pre:
                for binding in _complete(schema, {}, by_type):
                    args = tuple(binding[v] for v, _ in schema.params)
                    actions.add((index, args))
                    for added in _ground(schema.adds, binding):
                        queue.append(added)
                        if supports is not None:
                            supports.setdefault(added, (index, args))
    missing = len(goal - facts)
    if missing == 0 and stop_at_goal:
        return REACHABLE, facts, actions
    count = 0
    while queue:
        fact = queue.popleft()
        if fact in facts:
            continue
        facts.add(fact)
        pred = fact[0]
        by_pred[pred].append(fact)
        for pos in range(1, len(fact)):
            by_arg[(pred, pos, fact[pos])].append(fact)
        if fact in goal:
            missing -= 1
            if missing == 0 and stop_at_goal:
                return REACHABLE, facts, actions
        count += 1
        if deadline is not None and count % _CHECK_EVERY == 0 and time.monotonic() > deadline:
            return None, facts, actions
        for trigger in domain.triggers.get(pred, ()):
            for args in trigger.join(fact, facts, by_pred, by_arg, is_of, by_type):
                if not stop_at_goal:
                    actions.add((trigger.index, args))
                for added in trigger.adds(args):
                    if added not in facts:
                        queue.append(added)
                        if supports is not None and added not in supports:
                            supports[added] = (trigger.index, args)
    return (REACHABLE if missing == 0 else UNREACHABLE), facts, actions


@dataclass(frozen=True)
class _Trigger:
    """A schema woken by a new fact of its precondition ``first``; ``steps`` are the other atoms in join order."""

    schema: Schema
    index: int  # the schema's position in RelaxedDomain.schemas
    first: tuple
    steps: tuple
    join: object  # (fact, facts, by_pred, by_arg, is_of, by_type) -> yields argument tuples
    adds: object  # argument tuple -> the add effects, ground


def _triggers(schema: Schema, index: int) -> list:
    """Return one trigger per precondition atom, the others ordered so each shares bound variables."""
    out, adds = [], _compiled_adds(schema)
    for i, first in enumerate(schema.pre):
        bound = {t for t in first[1:] if t[0] == "?"}
        rest, steps = list(schema.pre[:i] + schema.pre[i + 1:]), []
        while rest:
            nxt = max(rest, key=lambda a: sum(1 for t in a[1:] if t[0] != "?" or t in bound) - 0.01 * len(a))
            rest.remove(nxt)
            steps.append(nxt)
            bound |= {t for t in nxt[1:] if t[0] == "?"}
        out.append(_Trigger(schema, index, first, tuple(steps), _compiled_join(schema, first, steps), adds))
    return out


def _compiled_join(schema: Schema, first: tuple, steps: list):
    """Return the join of ``first`` with ``steps`` as a generated Python function: nested loops over the fact
    indexes with the checks inlined, yielding each binding as the schema's argument tuple (the fixpoint's hot loop)."""
    params = [v for v, _ in schema.params]
    types = dict(schema.params)
    local = {v: f"b{i}" for i, v in enumerate(params)}
    lines = ["def join(fact, facts, by_pred, by_arg, is_of, by_type):"]
    type_sets = sorted({t for t in types.values() if t != "object"})
    lines += [f"    t{i} = is_of.get({t!r}, ())" for i, t in enumerate(type_sets)]
    type_var = {t: f"t{i}" for i, t in enumerate(type_sets)}
    term = lambda t: local[t] if t in local else repr(t)  # noqa: E731
    bound: set = set()

    def bind(fact_name: str, atom: tuple, indent: str, skip: str) -> list:
        out = []
        for pos, t in enumerate(atom[1:], 1):
            if t in local and t not in bound:
                out.append(f"{indent}{local[t]} = {fact_name}[{pos}]")
                if types.get(t, "object") != "object":
                    out.append(f"{indent}if {local[t]} not in {type_var[types[t]]}: {skip}")
                bound.add(t)
            else:
                out.append(f"{indent}if {fact_name}[{pos}] != {term(t)}: {skip}")
        return out

    lines += bind("fact", first, "    ", "return")
    indent = "    "
    for k, atom in enumerate(steps):
        if all(t not in local or t in bound for t in atom[1:]):
            lines.append(f"{indent}if ({', '.join([repr(atom[0])] + [term(t) for t in atom[1:]])},) not in facts: "
                         + ("continue" if indent != "    " else "return"))
            continue
        known = [(pos, t) for pos, t in enumerate(atom[1:], 1) if t not in local or t in bound]
        name = f"f{k}"
        if known:
            pos, t = known[0]
            lines.append(f"{indent}for {name} in by_arg.get(({atom[0]!r}, {pos}, {term(t)}), ()):")
        else:
            lines.append(f"{indent}for {name} in by_pred.get({atom[0]!r}, ()):")
        indent += "    "
        lines += bind(name, atom, indent, "continue")
    for v in params:
        if v not in bound:
            lines.append(f"{indent}for {local[v]} in by_type.get({types.get(v, 'object')!r}, ()):")
            indent += "    "
    lines.append(f"{indent}yield ({', '.join(local[v] for v in params)},)")
    return _define("\n".join(lines), "join")


def _compiled_adds(schema: Schema):
    """Return a function from the schema's argument tuple to its ground add effects."""
    index = {v: i for i, (v, _) in enumerate(schema.params)}
    term = lambda t: f"a[{index[t]}]" if t in index else repr(t)  # noqa: E731
    atoms = ", ".join(f"({', '.join([repr(atom[0])] + [term(t) for t in atom[1:]])},)" for atom in schema.adds)
    return _define(f"def adds(a):\n    return ({atoms}{',' if schema.adds else ''})", "adds")


def _define(source: str, name: str):
    namespace: dict = {}
    exec(compile(source, f"<reachability {name}>", "exec"), namespace)  # noqa: S102 - our own generated code
    return namespace[name]


def _complete(schema: Schema, binding: dict, by_type: dict):
    """Yield the binding extended over parameters no precondition binds (each object of their type)."""
    free = [(v, t) for v, t in schema.params if v not in binding]
    if not free:
        yield binding
        return
    var, typ = free[0]
    for obj in by_type.get(typ, ()):
        yield from _complete(schema, {**binding, var: obj}, by_type)


def _ground(atoms: tuple, binding: dict) -> list:
    return [(a[0], *(binding.get(t, t) for t in a[1:])) for a in atoms]

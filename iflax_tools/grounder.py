"""Our own grounding of a STRIPS task into Fast Downward's SAS format, for FD's search binary.

FD's translator grounds through a Python datalog program and then encodes, simplifies and writes the task
through heavy objects: on a 126-object MazeNamo sub-task that is 18.6 s for a search of 0.22 s. Here the
ground actions are those of the project's own relaxed fixpoint (`reachability.explore`), the variables are
FD's own mutex groups (its invariant synthesis, then its greedy cover, called as library functions), and
the operators are encoded from precompiled atom templates, as the translator encodes them: a delete of an
atom not in the precondition becomes a conditional "none of those" (unconditional on a binary variable),
an add wins over a delete on the same variable, no-ops and operators whose preconditions violate a mutex group
are dropped. Then, as the translator's last steps do, the values that no transition reaches (in each variable's
domain transition graph) go, the variables take the order of FD's causal graph, and those that no goal depends on
go: the SAS file is the translator's, byte for byte (tests/test_grounder.py), so the search is the same.

FD's invariants depend on a task only through the pairs of action parameters that no ground action has equal (its
synthesis adds an inequality precondition for each): they are found once per process for each such set
(`invariants`). The warm engine finds a sub-task's fixpoint and its invariants in its own process before it forks
the grounding child (`preload`), so the calls of one expansion schedule find them once.

A negative precondition is encoded as the translator does: dropped where a positive one ensures it, the
other value of a binary variable, and a static one decides whether the action exists. What this grounder does
not encode gets no SAS task (`encode` returns None) and the translator decides: a negative precondition on a
many-valued variable (the translator multiplies it out), equality, conditional or quantified effects, derived
predicates, negative goals, action costs.
"""

from __future__ import annotations

import contextlib
import io
import os
from collections import defaultdict
from dataclasses import dataclass
from functools import lru_cache

from . import reachability
from .sas_task import NONE, SasTask, Unsolvable, pruned, sas_text, variable_order

UNSUPPORTED = None


@dataclass(frozen=True)
class _Domain:
    """A domain as this grounder uses it, read and compiled once per process: the translator's normalized task
    (what invariant synthesis reads; its ``init`` is set per task), the action templates, the fluent predicates and
    one generated operator encoder per template."""

    parsed: object
    templates: list
    fluent: frozenset
    encoders: list
    may_equal: list  # per template: the parameter pairs (i, j) whose types share objects


def prepare(domain_path: str) -> _Domain | None:
    """Return the domain read and compiled for grounding (once per process), or None when it is outside this
    grounder's fragment."""
    path = os.path.abspath(domain_path)
    return _prepared(path, os.path.getmtime(path))


@lru_cache(maxsize=8)
def _prepared(path: str, mtime: float) -> _Domain | None:
    from fast_downward.translate import normalize, options
    from fast_downward.translate.pddl_parser import parsing_functions

    relaxed = reachability.domain_relaxation(path)
    if relaxed is None:
        return UNSUPPORTED
    if options.options is None:
        options.set_options([path, "problem.pddl"])
    domain = reachability.parsed_domain(path)
    empty = ["define", ["problem", "empty"], [":domain", domain[1][1]], [":objects"], [":init"], [":goal", ["and"]]]
    try:
        parsed = parsing_functions.parse_task(domain, empty)
        normalize.normalize(parsed)
    except Exception:  # noqa: BLE001 - what the translator's parser refuses, the translator itself reports
        return UNSUPPORTED
    templates = _templates(parsed, relaxed.schemas)
    if templates is UNSUPPORTED:
        return UNSUPPORTED
    fluent = frozenset(t[0] for tpl in templates for t in tpl.adds + tpl.dels)
    sup = relaxed.supertypes
    shared = lambda a, b: a in sup.get(b, {b, "object"}) or b in sup.get(a, {a, "object"})  # noqa: E731
    may_equal = [[(i, j) for i, (_, a) in enumerate(schema.params) for j, (_, b) in enumerate(schema.params)
                  if i < j and shared(a, b)] for schema in relaxed.schemas]
    return _Domain(parsed, templates, fluent, [_compiled_operator(t, fluent) for t in templates], may_equal)


@dataclass(frozen=True)
class _Template:
    """One action schema, its atoms precompiled: (predicate, ((True, parameter index) | (False, constant), ...))."""

    name: str
    pre: tuple
    neg: tuple  # negative preconditions
    adds: tuple
    dels: tuple


def _atom_template(atom, index: dict) -> tuple:
    return (atom.predicate, tuple((True, index[a]) if a in index else (False, a) for a in atom.args))


def _templates(task, schemas: tuple) -> list | None:
    """Return the schemas' templates in `schemas`' order, or None when one is outside this grounder's fragment."""
    from fast_downward.translate import pddl

    # derived predicates: the relaxation (`reachability.relaxed_domain`) refuses them before this is called
    by_name = {action.name: action for action in task.actions}
    out = []
    for schema in schemas:
        action = by_name.get(schema.name)
        if action is None or len(action.parameters) != len(schema.params):
            return UNSUPPORTED
        index = {p.name: i for i, p in enumerate(action.parameters)}
        if [p.name for p in action.parameters] != [v for v, _ in schema.params]:
            return UNSUPPORTED
        pre = _parts(action.precondition)
        if pre is UNSUPPORTED or any(a.predicate == "=" for a in pre):
            return UNSUPPORTED
        adds, dels = [], []
        for effect in action.effects:
            if effect.parameters or not isinstance(effect.condition, pddl.Truth):
                return UNSUPPORTED
            (dels if effect.literal.negated else adds).append(_atom_template(effect.literal.positive(), index))
        out.append(_Template(action.name, tuple(_atom_template(a, index) for a in pre if not a.negated),
                             tuple(_atom_template(a.positive(), index) for a in pre if a.negated),
                             tuple(adds), tuple(dels)))
    return out


def _parts(condition) -> list | None:
    """Return the literals of a conjunction (a lone literal, or Truth), or None for anything else."""
    from fast_downward.translate import pddl

    if isinstance(condition, pddl.Truth):
        return []
    if isinstance(condition, pddl.Literal):
        return [condition]
    if isinstance(condition, pddl.Conjunction) and all(isinstance(p, pddl.Literal) for p in condition.parts):
        return list(condition.parts)
    return UNSUPPORTED


class Disjunctive(Exception):
    """A negative precondition on a many-valued variable: the translator multiplies it out; here it decides."""


@dataclass
class Encoded:
    """A SAS task as text, with its size, or the grounder's own verdict that no plan exists."""

    sas: str | None  # None: unsolvable (``message`` says why)
    message: str
    size: dict


def encode(domain_path: str, task, deadline: float | None = None, explored=None) -> Encoded | None:
    """Return the SAS encoding of a Task, None when it is outside this grounder's fragment or the deadline
    (time.monotonic) came first; ``explored``: the task's relaxed fixpoint, when the caller has it."""
    from fast_downward.translate import pddl

    domain = prepare(domain_path)
    if domain is UNSUPPORTED or task.negative_goal or task.metric is not None:
        return UNSUPPORTED
    if explored is None:
        explored = reachability.explore(task, deadline)
    if explored is None:
        return UNSUPPORTED
    if not explored.reachable:
        return Encoded(None, "the goal is unreachable in the delete relaxation", {"operators": 0})
    atoms = {fact for fact in explored.facts if fact[0] in domain.fluent}
    init = {tuple(map(str.lower, a)) for a in task.init}
    domain.parsed.init = [pddl.Atom(a[0], a[1:]) for a in init]
    groups, mutex_groups = _fact_groups(domain, explored.actions, atoms)
    try:
        return _sas(task, domain, init, explored.actions, atoms, groups, mutex_groups)
    except Disjunctive:
        return UNSUPPORTED


def preload(domain_path: str, task, explored) -> None:
    """Find in this process what `encode` of the task will look up and can keep (FD's lifted invariants), so that a
    child forked after this inherits it."""
    domain = prepare(domain_path)
    if domain is not UNSUPPORTED and not task.negative_goal and task.metric is None:
        invariants(domain, explored.actions)


def _fact_groups(domain: _Domain, actions, atoms: set) -> tuple:
    """Return (the chosen variables, all mutex groups), each a list of atom tuples, from FD's invariants (its
    greedy cover run on our atom tuples)."""
    from fast_downward.translate import fact_groups, invariant_finder

    lifted = list(invariant_finder.useful_groups(invariants(domain, actions), domain.parsed.init))
    index = defaultdict(list)  # (predicate, position of ?X, the other arguments) -> atoms
    for atom in atoms:
        for pos in range(1, len(atom)):
            index[(atom[0], pos, atom[1:pos] + atom[pos + 1:])].append(atom)
    instantiated = []
    for group in lifted:
        members = []
        for fact in group:
            key = (fact.predicate, *fact.args)
            if "?X" in fact.args:
                pos = fact.args.index("?X") + 1
                members += index.get((key[0], pos, key[1:pos] + key[pos + 1:]), ())
            elif key in atoms:
                members.append(key)
        instantiated.append(members)
    instantiated = sorted(sorted(g) for g in instantiated)
    mutex_groups = [g for g in instantiated if len(g) > 1]
    with contextlib.redirect_stdout(io.StringIO()):  # it prints how many facts no group covers
        chosen = sorted(sorted(g) for g in fact_groups.choose_groups(instantiated, set(atoms), set()))
    return chosen, mutex_groups


_INVARIANTS = {}  # (domain, the action parameters never equal) -> FD's lifted invariants
_LAST = {}  # "actions": the ground actions last asked about, "invariants": theirs (`preload`'s, in a forked child)


def invariants(domain: _Domain, actions) -> list:
    """Return FD's lifted invariants for these ground actions (schema index, arguments), found once per process
    for each set of parameter pairs that no action has equal: the only thing of the task they depend on (FD's
    invariant synthesis adds an inequality precondition for each such pair)."""
    from fast_downward.translate import invariant_finder

    # The key costs a pass over every ground action: not twice for one task. A continued fixpoint grows its set
    # in place (`reachability.explore`), so the set's size tells its tasks apart.
    if _LAST.get("actions") is actions and _LAST.get("size") == len(actions):
        return _LAST["invariants"]
    may_equal = domain.may_equal
    equal = {(index, i, j) for index, args in actions for i, j in may_equal[index] if args[i] == args[j]}
    key = (domain.parsed, frozenset(equal))  # domain.parsed: one object per domain and process (`prepare`)
    if key not in _INVARIANTS:
        by_schema = defaultdict(list)
        for index, args in actions:
            by_schema[index].append(args)
        by_name = {action.name: action for action in domain.parsed.actions}
        params = defaultdict(list)
        for index, found in by_schema.items():
            params[by_name[domain.templates[index].name]] = found
        with contextlib.redirect_stdout(io.StringIO()):  # FD prints its progress; a tool's stdout is its artifact
            _INVARIANTS[key] = list(invariant_finder.find_invariants(domain.parsed, params))
    _LAST.update(actions=actions, size=len(actions), invariants=_INVARIANTS[key])
    return _INVARIANTS[key]


def _sas(task, domain: _Domain, init_atoms: set, actions, atoms: set, groups: list, mutex_groups: list) -> Encoded:
    fact_of = {}  # atom -> (variable, value)
    for var, group in enumerate(groups):
        for val, atom in enumerate(group):
            fact_of[atom] = (var, val)
    ranges = [len(g) + 1 for g in groups]  # the last value: the atom's negation, or "none of those"
    init = [r - 1 for r in ranges]
    for atom in init_atoms:
        fact = fact_of.get(atom)
        if fact is not None:
            init[fact[0]] = fact[1]
    goal = {}
    for atom in task.goal:
        atom = tuple(map(str.lower, atom))
        fact = fact_of.get(atom)
        if fact is None:
            if atom in init_atoms:
                continue
            return Encoded(None, f"the goal atom {atom} is never true", {"operators": 0})
        if goal.get(fact[0], fact[1]) != fact[1]:
            return Encoded(None, "the goal violates a mutex", {"operators": 0})
        goal[fact[0]] = fact[1]
    clashes = _mutex_clashes(domain, [g for g in mutex_groups if len({fact_of[a][0] for a in g}) > 1])
    operators = []
    for index, args in actions:
        if clashes[index] and any(clash(args) for clash in clashes[index]):
            continue
        op = domain.encoders[index](args, fact_of, ranges, init_atoms)
        if op is not None:
            operators.append(op)
    # The translator's operators come sorted by name, and lama-first's lazy search breaks its ties in operator
    # order: on a SokoMindPlus sub-task our (schema, arguments) order made it evaluate 29,185 states, not 4,262.
    operators.sort(key=lambda op: op[0])
    mutexes = [sorted(fact_of[a] for a in group) for group in mutex_groups]
    sas = SasTask(_value_names(groups), init, goal, operators, mutexes)
    try:
        sas = pruned(sas)
    except Unsolvable as verdict:
        return Encoded(None, str(verdict), {"operators": 0})
    if not sas.goal:
        sas = SasTask([["Atom dummy(val1)", "Atom dummy(val2)"]], [0], {0: 0}, [], [])  # the translator's trivial task
    order = variable_order(sas)
    text, n_operators = sas_text(sas, order)
    size = {"atoms": len(atoms), "variables": len(order), "facts": sum(len(sas.names[v]) for v in order),
            "operators": n_operators}
    return Encoded(text, "", size)


def _mutex_clashes(domain: _Domain, mutex_groups: list) -> list:
    """Return per action template the tests (arguments -> bool) that two of its preconditions are atoms of one of
    the mutex groups (those over several variables: within one, the encoder sees the clash): the translator drops
    such an operator even where its variables do not show it."""
    groups_of = defaultdict(set)  # atom -> the mutex groups it is in
    together = set()  # predicate pairs that share a group
    for gid, group in enumerate(mutex_groups):
        predicates = {atom[0] for atom in group}
        together.update((p, q) for p in predicates for q in predicates)
        for atom in group:
            groups_of[atom].add(gid)

    def clash(first, second):
        def test(args):
            x, y = _ground(first, args), _ground(second, args)
            return x != y and not groups_of.get(x, set()).isdisjoint(groups_of.get(y, ()))
        return test

    out = []
    for template in domain.templates:
        pre = [tpl for tpl in template.pre if tpl[0] in domain.fluent]
        out.append([clash(pre[i], pre[j]) for i in range(len(pre)) for j in range(i + 1, len(pre))
                    if (pre[i][0], pre[j][0]) in together])
    return out


def _ground(template: tuple, args: tuple) -> tuple:
    """Return an atom template (see `_Template`) ground with an action's arguments."""
    return (template[0], *[args[x] if param else x for param, x in template[1]])


def _value_names(groups: list) -> list:
    """Return each variable's value names as the translator writes them."""
    from fast_downward.translate import pddl

    names = []
    for group in groups:
        values = [str(pddl.Atom(a[0], a[1:])) for a in group]
        values.append(str(pddl.NegatedAtom(group[0][0], group[0][1:])) if len(group) == 1 else NONE)
        names.append(values)
    return names


def _compiled_operator(template: _Template, fluent: set):
    """Return the template's encoder as a generated function (arguments, fact_of, ranges, static init) -> (name,
    prevail {var: val}, [(var, pre, post, effect condition)]), or None for a no-op or an operator whose precondition
    violates a mutex within a variable. Static preconditions are left out: the fixpoint only produced actions where
    they hold."""
    atom = lambda tpl: "(" + ", ".join([repr(tpl[0])] + [f"a[{x}]" if p else repr(x) for p, x in tpl[1]]) + ",)"  # noqa: E731
    lines = ["def encode(a, F, R, I):", "    cond = {}"]
    pre_var = {}  # a fluent precondition's template -> the local name of its variable
    for k, tpl in enumerate(template.pre):
        if tpl[0] in fluent and tpl not in pre_var:
            pre_var[tpl] = f"v{k}"
            lines += [f"    v{k}, x = F[{atom(tpl)}]", f"    if cond.setdefault(v{k}, x) != x: return None"]
    for tpl in template.neg:  # after the positive ones, which may already ensure them (as the translator does)
        if tpl[0] not in fluent:
            lines.append(f"    if {atom(tpl)} in I: return None")
            continue
        lines += [f"    f = F.get({atom(tpl)})",
                  "    if f is not None:",  # else the atom is never true
                  "        v, x = f",
                  "        if v in cond:",
                  "            if cond[v] == x: return None",
                  "        elif R[v] == 2: cond[v] = 1 - x",
                  "        else: raise Disjunctive(v)"]
    lines.append("    posts = {}")
    for tpl in template.adds:
        lines += [f"    v, x = F[{atom(tpl)}]", "    if posts.setdefault(v, x) != x: return None"]
    lines.append("    conditional = []")
    for tpl in template.dels:
        if tpl in pre_var:  # the precondition holds it: the variable goes to "none of those" unless an add wins
            v = pre_var[tpl]
            lines.append(f"    if {v} not in posts: posts[{v}] = R[{v}] - 1")
            continue
        lines += [f"    f = F.get({atom(tpl)})",
                  "    if f is not None and f[0] not in posts:",  # the add wins
                  "        v, x = f",
                  "        if v in cond:",
                  "            if cond[v] == x: posts[v] = R[v] - 1",
                  "        elif R[v] == 2: posts[v] = 1",  # deleting a binary atom: its negation, whatever it was
                  "        else: conditional.append((v, -1, R[v] - 1, ((v, x),)))"]
    lines += ["    effects = [(v, cond.pop(v, -1), p, ()) for v, p in posts.items() if cond.get(v, -1) != p]",
              "    if not effects and not conditional: return None",
              f"    return ' '.join(({template.name!r}, *a)), cond, effects + conditional"]
    namespace: dict = {"Disjunctive": Disjunctive}
    exec(compile("\n".join(lines), f"<grounder {template.name}>", "exec"), namespace)  # noqa: S102 - generated here
    return namespace["encode"]

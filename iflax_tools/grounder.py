"""Our own grounding of a STRIPS task into Fast Downward's SAS format, for FD's search binary.

FD's translator grounds through a Python datalog program and then encodes, simplifies and writes the task
through heavy objects: on a 126-object MazeNamo sub-task that is 18.6 s for a search of 0.22 s. Here the
ground actions are those of the project's own relaxed fixpoint (`reachability.explore`), the variables are
FD's own mutex groups (its invariant synthesis, then its greedy cover, called as library functions), and
the operators are encoded from precompiled atom templates, as the translator encodes them: a delete of an
atom not in the precondition becomes a conditional "none of those" (unconditional on a binary variable),
an add wins over a delete on the same variable, no-ops are dropped, and variables that no goal depends on
(through the causal graph) are made inert (no effect changes them; the translator removes them).

A negative precondition is encoded as the translator does: dropped where a positive one ensures it, the
other value of a binary variable, and a static one decides whether the action exists. What this grounder does
not encode gets no SAS task (`encode` returns None) and the translator decides: a negative precondition on a
many-valued variable (the translator multiplies it out), equality, conditional or quantified effects, derived
predicates, negative goals, action costs.
"""

from __future__ import annotations

import os
from collections import defaultdict
from dataclasses import dataclass
from functools import lru_cache

from . import reachability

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
    return _Domain(parsed, templates, fluent, [_compiled_operator(t, fluent) for t in templates])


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


def encode(domain_path: str, task, deadline: float | None = None) -> Encoded | None:
    """Return the SAS encoding of a Task, None when it is outside this grounder's fragment or the deadline
    (time.monotonic) came first."""
    from fast_downward.translate import pddl

    domain = prepare(domain_path)
    if domain is UNSUPPORTED or task.negative_goal or task.metric is not None:
        return UNSUPPORTED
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


def _fact_groups(domain: _Domain, actions, atoms: set) -> tuple:
    """Return (the chosen variables, all mutex groups), each a list of atom tuples, from FD's invariants (its
    greedy cover run on our atom tuples)."""
    from fast_downward.translate import fact_groups, invariant_finder

    by_action = {action.name: action for action in domain.parsed.actions}
    params = defaultdict(list)
    for index, args in actions:
        params[by_action[domain.templates[index].name]].append(args)
    lifted = invariant_finder.get_groups(domain.parsed, params)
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
    chosen = sorted(sorted(g) for g in fact_groups.choose_groups(instantiated, set(atoms), set()))
    return chosen, mutex_groups


def _sas(task, domain: _Domain, init_atoms: set, actions, atoms: set, groups: list, mutex_groups: list) -> Encoded:
    fact_of = {}  # atom -> (variable, value)
    for var, group in enumerate(groups):
        for val, atom in enumerate(group):
            fact_of[atom] = (var, val)
    ranges = [len(g) + 1 for g in groups]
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
    operators, none_set = [], set()
    for index, args in actions:
        op = domain.encoders[index](args, fact_of, ranges, init_atoms, none_set)
        if op is not None:
            operators.append(op)
    # The translator's operators come sorted by name, and lama-first's lazy search breaks its ties in operator
    # order: on a SokoMindPlus sub-task our (schema, arguments) order made it evaluate 29,185 states, not 4,262.
    operators.sort(key=lambda op: op[0])
    keep = _relevant(goal, operators)
    return _write(groups, ranges, init, goal, operators, keep, mutex_groups, fact_of, len(atoms), none_set)


def _compiled_operator(template: _Template, fluent: set):
    """Return the template's encoder as a generated function (arguments, fact_of, ranges, static init, the set of
    variables some effect sets to "none of those") -> (name, prevail {var: val}, [(var, pre, post, effect
    condition)]), or None for a no-op or an operator whose precondition violates a mutex. Static preconditions are
    left out: the fixpoint only produced actions where they hold."""
    atom = lambda tpl: "(" + ", ".join([repr(tpl[0])] + [f"a[{x}]" if p else repr(x) for p, x in tpl[1]]) + ",)"  # noqa: E731
    lines = ["def encode(a, F, R, I, N):", "    cond = {}"]
    for tpl in template.pre:
        if tpl[0] in fluent:
            lines += [f"    v, x = F[{atom(tpl)}]", "    if cond.setdefault(v, x) != x: return None"]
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
        lines += [f"    f = F.get({atom(tpl)})",
                  "    if f is not None and f[0] not in posts:",  # the add wins
                  "        v, x = f",
                  "        if v in cond:",
                  "            if cond[v] == x: posts[v] = R[v] - 1; N.add(v)",
                  "        elif R[v] == 2: posts[v] = 1",  # deleting a binary atom: its negation, whatever it was
                  "        else: conditional.append((v, -1, R[v] - 1, ((v, x),))); N.add(v)"]
    lines += ["    effects = [(v, cond.pop(v, -1), p, ()) for v, p in posts.items() if cond.get(v, -1) != p]",
              "    if not effects and not conditional: return None",
              f"    return ' '.join(({template.name!r}, *a)), cond, effects + conditional"]
    namespace: dict = {"Disjunctive": Disjunctive}
    exec(compile("\n".join(lines), f"<grounder {template.name}>", "exec"), namespace)  # noqa: S102 - generated here
    return namespace["encode"]


def _relevant(goal: dict, operators: list) -> set:
    """Return the variables that the goal depends on through the causal graph (FD's unimportant-variable
    filter): goal variables, and the condition variables of every operator with an effect on a relevant one."""
    needs = defaultdict(set)  # variable -> the variables its changes depend on
    for _, prevail, effects in operators:
        conditions = set(prevail).union(var for var, pre, _, _ in effects if pre != -1)
        for var, _, _, ec in effects:
            needs[var] |= conditions
            needs[var].update(c for c, _ in ec)
    relevant, todo = set(goal), list(goal)
    while todo:
        for var in needs.get(todo.pop(), ()):
            if var not in relevant:
                relevant.add(var)
                todo.append(var)
    return relevant


def _write(groups, ranges, init, goal, operators, keep, mutex_groups, fact_of, n_atoms, none_set) -> Encoded:
    """Return the SAS text. A variable that no goal depends on stays, inert: its effects are dropped (and operators
    left without effects), so that no operator need be renumbered."""
    from fast_downward.translate import pddl

    removed = set(range(len(groups))) - keep
    kept_ops = operators
    if removed:
        kept_ops = []
        for op in operators:
            if any(e[0] in removed for e in op[2]):
                effects = [e for e in op[2] if e[0] not in removed]
                if not effects:
                    continue
                op = (op[0], op[1], effects)
            kept_ops.append(op)
    none_reached = none_set | {var for var in range(len(groups)) if init[var] == ranges[var] - 1}
    out = ["begin_version\n3\nend_version\nbegin_metric\n0\nend_metric\n", f"{len(groups)}\n"]
    sizes = []
    for var, group in enumerate(groups):
        names = [str(pddl.Atom(a[0], a[1:])) for a in group]
        if len(group) == 1:
            names.append(str(pddl.NegatedAtom(group[0][0], group[0][1:])))
        elif var in none_reached:
            names.append("<none of those>")
        sizes.append(len(names))
        out.append(f"begin_variable\nvar{var}\n-1\n{len(names)}\n" + "\n".join(names) + "\nend_variable\n")
    mutexes = []
    for group in mutex_groups:
        facts = [fact_of[a] for a in group]
        if len({v for v, _ in facts}) > 1:
            mutexes.append(f"begin_mutex_group\n{len(facts)}\n" + "".join(f"{v} {x}\n" for v, x in facts)
                           + "end_mutex_group\n")
    out.append(f"{len(mutexes)}\n")
    out += mutexes
    out.append("begin_state\n" + "".join(f"{value}\n" for value in init) + "end_state\n")
    out.append(f"begin_goal\n{len(goal)}\n" + "".join(f"{v} {x}\n" for v, x in sorted(goal.items()))
               + "end_goal\n")
    out.append(f"{len(kept_ops)}\n")
    for name, prevail, effects in kept_ops:
        text = [f"begin_operator\n{name}\n{len(prevail)}\n"]
        text += ["%d %d\n" % fact for fact in sorted(prevail.items())]
        text.append(f"{len(effects)}\n")
        for var, pre, post, ec in sorted(effects):
            text.append(f"{len(ec)} " + "".join("%d %d " % c for c in ec) + f"{var} {pre} {post}\n" if ec
                        else f"0 {var} {pre} {post}\n")
        text.append("1\nend_operator\n")
        out.append("".join(text))
    out.append("0\n")
    size = {"atoms": n_atoms, "variables": len(groups), "facts": sum(sizes), "operators": len(kept_ops)}
    return Encoded("".join(out), "", size)

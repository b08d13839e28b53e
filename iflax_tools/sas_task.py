"""A SAS task in the making, finished as FD's translator finishes one: unreached values pruned (`pruned`), the
causal graph's variable order without the variables no goal depends on (`variable_order`), and the SAS file text
(`sas_text`). Our grounder (`grounder`) builds the task; the result is the translator's file, byte for byte."""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass


@dataclass
class SasTask:
    """A SAS task in the making: value names per variable, the initial values, the goal {var: value}, the
    operators (name, prevail {var: value}, [(var, pre, post, effect condition pairs)]) and the mutex groups."""

    names: list
    init: list
    goal: dict
    operators: list
    mutexes: list


class Unsolvable(Exception):
    """The task has no plan: its goal needs a value that no transition reaches."""


NONE = "<none of those>"
_FALSE, _TRUE = -2, -3  # a value never reached; the one value of a variable that never changes


def pruned(sas: SasTask) -> SasTask:
    """Return the task without the values that no transition reaches from the initial one (in its variable's
    domain transition graph), as the translator's `simplify` does, and so without the operators that need one and
    the effects that can no longer fire or change anything. A variable left with one value is true: no condition,
    effect or goal mentions it any more, and `variable_order` leaves it out; the variables keep their numbers
    until then."""
    n = len(sas.names)
    # Operators share most of their effects: each distinct one is looked at once. An effect condition here is only
    # ever the effect's own variable's value (a delete outside the precondition), and such an effect has no
    # precondition on its variable.
    effects_seen = {e for _, _, effects in sas.operators for e in effects}
    arcs = [defaultdict(set) for _ in range(n)]  # var -> pre -> posts
    anywhere = [set() for _ in range(n)]  # posts reached from every value
    for var, pre, post, cond in effects_seen:
        pre = cond[0][1] if cond else pre
        (anywhere[var] if pre == -1 else arcs[var][pre]).add(post)
    new_val, touched = [], set()
    for var in range(n):
        reached, todo = {sas.init[var], *anywhere[var]}, [sas.init[var], *anywhere[var]]
        while todo:
            for post in arcs[var].get(todo.pop(), ()):
                if post not in reached:
                    reached.add(post)
                    todo.append(post)
        size = len(sas.names[var])
        if len(reached) == 1:
            new_val.append([_TRUE if v in reached else _FALSE for v in range(size)])
            touched.add(var)
            continue
        counter = iter(range(size))
        new_val.append([next(counter) if v in reached else _FALSE for v in range(size)])
        # An unreached "none of those" is in no operator (a condition is on an atom, and an effect to it is reached
        # when its own condition is), so only a variable with another value gone makes operators change.
        if new_val[var][:-1] != list(range(size - 1)) or (len(reached) < size and sas.names[var][-1] != NONE):
            touched.add(var)

    def pairs(items):  # None: a pair is false
        out = []
        for var, val in items:
            x = new_val[var][val]
            if x == _FALSE:
                return None
            if x != _TRUE:
                out.append((var, x))
        return out

    # each distinct effect renumbered: (var, pre or -1, post, cond), or None when it can no longer fire or change
    # anything
    renumbered = {}
    for e in effects_seen:
        var, pre, post, cond = e
        if var not in touched:
            renumbered[e] = e
            continue
        x, p, c = new_val[var][post], -1 if pre == -1 else new_val[var][pre], pairs(cond)
        renumbered[e] = None if x == _TRUE or p == x or c is None else (var, p, x, tuple(c))
    goal = pairs(sorted(sas.goal.items()))
    if goal is None:
        raise Unsolvable("the goal needs a value that no transition reaches")
    operators = []
    for op in sas.operators:
        name, prevail, effects = op
        new_effects = [renumbered[e] for e in effects]
        if new_effects == effects and touched.isdisjoint(prevail):
            operators.append(op)
            continue
        conditions = pairs([*prevail.items(), *((v, pre) for v, pre, _, _ in effects if pre != -1)])
        if conditions is None:
            continue
        new_effects = [e for e in new_effects if e is not None]
        if new_effects:
            changed = {e[0] for e in new_effects}
            operators.append((name, {v: x for v, x in conditions if v not in changed}, new_effects))
    mutexes = []
    for group in sas.mutexes:
        facts = [(v, new_val[v][x]) for v, x in group if new_val[v][x] >= 0]
        if len(facts) >= 2:
            mutexes.append(facts)
    names = [[names[v] for v, x in enumerate(m) if x >= 0] for m, names in zip(new_val, sas.names)]
    return SasTask(names, [m[x] for m, x in zip(new_val, sas.init)], dict(goal), operators, mutexes)


def _causal_graph(sas: SasTask):
    """Return FD's causal graph (`variable_order.CausalGraph`) of the task: an edge from each condition variable
    of an operator to each of its effect variables, weighted by the number of such operators."""
    from collections import Counter
    from types import SimpleNamespace

    from fast_downward.translate import variable_order

    # Many operators have the same condition and effect variables: the edges are counted once per such shape. An
    # effect condition is on the effect's own variable (see `pruned`), which gives no edge.
    shapes = Counter([(tuple(prevail), tuple([(e[0], e[1] != -1) for e in effects]))
                      for _, prevail, effects in sas.operators])
    edges = Counter()
    for (prevail, effects), count in shapes.items():
        sources = (*prevail, *[v for v, has_pre in effects if has_pre])
        for target, _ in effects:
            for source in sources:
                if source != target:
                    edges[source, target] += count

    class Graph(variable_order.CausalGraph):
        def weight_graph_from_ops(self, operators):
            for (source, target), weight in edges.items():
                self.weighted_graph[source][target] = weight
                self.predecessor_graph[target].add(source)

    view = SimpleNamespace(operators=(), axioms=(), variables=SimpleNamespace(ranges=[len(v) for v in sas.names]),
                           goal=SimpleNamespace(pairs=sorted(sas.goal.items())))
    return Graph(view), view


def variable_order(sas: SasTask) -> list:
    """Return the translator's variable order (its causal graph's), without the variables that no goal depends
    on."""
    graph, view = _causal_graph(sas)
    necessary = graph.calculate_important_vars(view.goal)
    return [var for var in graph.get_ordering() if necessary[var]]


def sas_text(sas: SasTask, order: list) -> tuple:
    """Return the task in FD's SAS file format with its variables in ``order`` (the others dropped, and the
    operators left without effects), as the translator writes it, and the number of operators written."""
    new = {var: i for i, var in enumerate(order)}
    out = ["begin_version\n3\nend_version\nbegin_metric\n0\nend_metric\n", f"{len(order)}\n"]
    for i, var in enumerate(order):
        names = sas.names[var]
        out.append(f"begin_variable\nvar{i}\n-1\n{len(names)}\n" + "\n".join(names) + "\nend_variable\n")
    mutexes = [facts for facts in ([(new[v], x) for v, x in group if v in new] for group in sas.mutexes)
               if len({v for v, _ in facts}) > 1]
    out.append(f"{len(mutexes)}\n")
    for facts in mutexes:
        out.append(f"begin_mutex_group\n{len(facts)}\n" + "".join(f"{v} {x}\n" for v, x in facts)
                   + "end_mutex_group\n")
    out.append("begin_state\n" + "".join(f"{sas.init[var]}\n" for var in order) + "end_state\n")
    goal = sorted((new[v], x) for v, x in sas.goal.items() if v in new)
    out.append(f"begin_goal\n{len(goal)}\n" + "".join(f"{v} {x}\n" for v, x in goal) + "end_goal\n")
    # Each distinct effect and condition is written once (None: its variable is dropped); an effect condition is on
    # the effect's own variable (see `pruned`), so it stays wherever the effect does. Effects and conditions are
    # listed in the old variables' order, as the translator leaves them.
    effect_text, pair_text = {}, {}
    operators = []
    for name, prevail, effects in sas.operators:
        text = []
        for effect in sorted(effects):
            line = effect_text.get(effect, False)
            if line is False:
                v, pre, post, cond = effect
                line = effect_text[effect] = (f"{len(cond)} " + "".join(f"{new[c]} {x} " for c, x in cond)
                                              + f"{new[v]} {pre} {post}\n") if v in new else None
            if line is not None:
                text.append(line)
        if text:
            conditions = []
            for pair in sorted(prevail.items()):
                line = pair_text.get(pair, False)
                if line is False:
                    line = pair_text[pair] = f"{new[pair[0]]} {pair[1]}\n" if pair[0] in new else None
                if line is not None:
                    conditions.append(line)
            operators.append(f"begin_operator\n{name}\n{len(conditions)}\n{''.join(conditions)}{len(text)}\n"
                             f"{''.join(text)}1\nend_operator\n")
    out.append(f"{len(operators)}\n")
    out += operators
    out.append("0\n")
    return "".join(out), len(operators)

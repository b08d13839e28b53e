"""Score-guided iterative expansion and its one-by-one variant (Rollback), over sub-tasks of a full task.

Every plan found on a sub-task is validated on the full problem before it counts. This module takes scores,
not models (no torch), and starts no process itself: planner and validator calls go through `Context.attempt`.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field

from . import planner, reachability
from .pddl_task import Task, natural_key
from .validator import validate
from .warm_engine import REACHABILITY

Q_MAX = 0.81  # first threshold (the reference implementation's)
GAMMA = 0.9  # threshold decay per expansion step

# What an attempt's outcome means for the expansion loop.
CAPPED = "capped"  # the call ran out of its own effort cap (Context.call_cap), not of the budget
EXPAND = ("unsolvable", "invalid", "error", CAPPED)  # go on with a larger set
STUCK = ("timeout", "memout")  # the budget is spent: recovery's turn


@dataclass
class Attempt:
    """One planner call on a sub-task, its verdict on the full problem, and what it cost."""

    branch: str
    n_objects: int
    status: str  # solved (and valid on the full problem) / invalid / unsolvable / timeout / memout / error
    time: float
    evaluated: int | None = None
    q: float | None = None
    plan: list = field(default_factory=list)
    objects: list = field(default_factory=list)
    message: str = ""
    proof: str | None = None  # how an unsolvable verdict was reached (planner.PlanResult.proof)
    start: float | None = None  # seconds from the run's start (Context.t0) to the call's start
    split: dict = field(default_factory=dict)  # planner.PlanResult.split(): translate/search time, grounded size
    cost: str | None = None  # the plan file's cost trailer (planner.PlanResult.cost) when solved

    @property
    def solved(self) -> bool:
        """Return True when the call found a plan that is valid on the full problem."""
        return self.status == "solved"

    def record(self) -> dict:
        """Return the call as the report lists it (no plan, no object list; the split's fields inline)."""
        d = asdict(self)
        d.pop("plan")
        d.pop("objects")
        d.update(d.pop("split"))
        return d


@dataclass
class Context:
    """The full task, its scores and rules, and a callback that sees every planner call as it ends."""

    task: Task
    scores: dict  # object name -> score in [0, 1]; a missing object counts as 0
    given_rules: object = None  # rules.Rules, None, or a callable that returns them (see `rules`)
    on_call: object = None  # callable(Attempt) or None
    source: str = ""  # the full problem for VAL: its path, or its PDDL text
    engine: str | None = None  # planner engine (planner.ENGINES); None: planner.DEFAULT_ENGINE
    t0: float = field(default_factory=time.monotonic)  # the run's start: calls record their start from it
    call_cap: float | None = None  # seconds one expansion step may take before expansion moves on (None: no cap)
    refute: str | None = None  # a refuter run beside each call (planner.REFUTERS), or None
    repair_continues: object = None  # 3R: an Event, set once Repair is the stuck call kept running (or None)
    stuck_held: object = None  # 3R: an Event, set while the kept stuck call waits for Rollback to reach its set
    _last_restricted: tuple | None = field(default=None, repr=False)  # (objects, sub-task) of the last `restrict`

    def __post_init__(self):
        if not self.source:
            self.source = self.task.path if self.task.path and self.task.path != "-" else self.task.to_pddl()

    @property
    def rules(self):
        """Return the run's rules (rules.Rules or None). Given as a callable, they are made on first use only: a run
        that expansion solves never reads or infers them."""
        if callable(self.given_rules):
            self.given_rules = self.given_rules()
        return self.given_rules

    def restrict(self, objects) -> Task:
        """Return the sub-task on ``objects``; the last one is kept, so that a call forked after it was made (an
        expansion step, `recovery.parallel_expansion`) does not make it again."""
        key = frozenset(objects)
        if self._last_restricted is None or self._last_restricted[0] != key:
            self._last_restricted = key, self.task.restrict(key)
        return self._last_restricted[1]

    def score(self, obj: str) -> float:
        """Return an object's score (0 when the record gave none)."""
        return float(self.scores.get(obj, 0.0))

    def attempt(self, objects, deadline: float, branch: str, q: float | None = None, capped: bool = False) -> Attempt:
        """Return the outcome of planning the sub-task on ``objects`` until ``deadline`` (time.monotonic); with
        ``capped``, for at most ``call_cap`` seconds, and a call that runs out of those ends 'capped'."""
        sub = self.restrict(objects)
        names = sorted(sub.objects, key=natural_key)
        start = time.monotonic()
        cap_end = start + self.call_cap if capped and self.call_cap else deadline
        result = planner.plan(self.task.domain.path, sub, min(deadline, cap_end) - start, engine=self.engine,
                              config=planner.Configuration(refute=self.refute))
        status, message = result.status, result.message
        if status == planner.TIMEOUT and cap_end < deadline:
            status, message = CAPPED, f"stopped at the {self.call_cap:g} s call cap"
        if result.solved:
            verdict = validate(self.task.domain.path, self.source, result.plan)
            if not verdict.valid:
                status, message = "invalid", verdict.reason
        out = Attempt(branch, len(names), status, round(time.monotonic() - start, 3), result.evaluated, q,
                      result.plan if status == "solved" else [], names, message, result.proof,
                      round(start - self.t0, 3), result.split(), result.cost if status == "solved" else None)
        if self.on_call:
            self.on_call(out)
        return out


@dataclass
class Outcome:
    """How an expansion run ended: solved (plan, objects), stuck (current/previous sets, q), or exhausted."""

    status: str  # solved / stuck / unsolvable (even the full set has no plan) / exhausted
    branch: str
    plan: list = field(default_factory=list)
    objects: list = field(default_factory=list)  # the set that was solved
    evaluated: int | None = None  # of the winning call
    current: list = field(default_factory=list)  # O_n when stuck
    previous: list = field(default_factory=list)  # O_{n-1} when stuck (the base set when n = 0)
    q: float | None = None
    n: int = 0
    previous_planned: bool = False  # whether O_{n-1} was already planned (so Rollback need not retry it)
    trace: list = field(default_factory=list)  # one dict per step: n, q, n_objects, status, time
    cost: str | None = None  # the winning call's cost trailer (Attempt.cost)

    @property
    def solved(self) -> bool:
        """Return True when a valid plan was found."""
        return self.status == "solved"

    def to_json(self) -> dict:
        """Return the outcome as plain JSON types."""
        return asdict(self)


def threshold_schedule(scores: dict, base, objects, q_max: float = Q_MAX, gamma: float = GAMMA) -> list:
    """Return the expansion steps [(q, frozenset O_n)]: q_max first, then γ-decayed thresholds that admit
    at least one new object, and last the full object set (q = 0) when the thresholds never reach it."""
    objects = set(objects)
    base = frozenset(base) & objects if objects else frozenset(base)
    current = base | {o for o in objects if scores.get(o, 0.0) >= q_max}
    steps = [(q_max, frozenset(current))]
    positive = [scores.get(o, 0.0) for o in objects - current if scores.get(o, 0.0) > 0]
    if positive:
        lowest = min(positive)
        k = 1
        while len(current) < len(objects):
            q = q_max * gamma**k
            new = {o for o in objects - current if scores.get(o, 0.0) >= q}
            if new:
                current = current | new
                steps.append((q, frozenset(current)))
            if q < lowest:
                break
            k += 1
    if len(current) < len(objects):
        steps.append((0.0, frozenset(objects)))
    return steps


def rollback_order(scores: dict, start, objects) -> list:
    """Return the objects outside ``start`` in the order Rollback adds them: score descending, then name."""
    rest = set(objects) - set(start)
    return sorted(rest, key=lambda o: (-scores.get(o, 0.0), natural_key(o)))


SKIPPED = "skipped"  # a set that another branch's search holds: not planned a second time, expansion goes on
HANDED = "handed"  # Rollback reached a set whose search is held for it (the stuck call): that search is its own


def iterative_expansion(ctx: Context, base, deadline: float, q_max: float = Q_MAX, gamma: float = GAMMA,
                        branch: str = "expansion", skip=None) -> Outcome:
    """Return the outcome of score-guided expansion from ``base``: each step planned with the time left, except a
    set ``skip`` (a predicate on a frozenset of objects) says another search holds."""
    steps = threshold_schedule(ctx.scores, base, ctx.task.objects, q_max, gamma)
    if skip is not None:
        steps = [s for s in steps if not skip(s[1])]
    trace = []
    previous, previous_planned = frozenset(base), False
    for n, (q, objs) in enumerate(steps):
        if time.monotonic() >= deadline:
            return Outcome("stuck", branch, current=_names(objs), previous=_names(previous), q=q, n=n,
                           previous_planned=previous_planned, trace=trace)
        a = ctx.attempt(objs, deadline, branch, q, capped=n < len(steps) - 1)  # the last (largest) set: no cap
        trace.append({"n": n, "q": round(q, 6), "n_objects": a.n_objects, "status": a.status, "time": a.time})
        if a.solved:
            return Outcome("solved", branch, a.plan, a.objects, a.evaluated, q=q, n=n, trace=trace, cost=a.cost)
        if a.status in STUCK:
            return Outcome("stuck", branch, current=_names(objs), previous=_names(previous), q=q, n=n,
                           previous_planned=previous_planned, trace=trace)
        previous, previous_planned = objs, True
    return Outcome("unsolvable" if trace and trace[-1]["status"] == "unsolvable" else "exhausted", branch,
                   q=steps[-1][0] if steps else None, n=len(steps) - 1, trace=trace)


def incremental_expansion(ctx: Context, start, deadline: float, try_start: bool = True,
                          branch: str = "rollback", skip=None, handover=None) -> Outcome:
    """Return the outcome of adding the objects outside ``start`` one at a time in descending score order; a set
    that ``skip`` (a predicate on a set of objects, asked just before its call) says another search holds is
    passed over, and at one whose search ``handover`` (the same kind of predicate) says is held for this branch,
    the outcome is `HANDED`: that search goes on as this set's call, to the deadline as the call would. Once
    relaxed reachability has refuted `LINEAR_REFUTED` sets in a row, the sets up to the first whose delete
    relaxation reaches the goal are passed over (`first_reachable`): each would be refuted the same way, one
    call apiece. (A short run of refuted sets costs less one call at a time: each call continues the last one's
    relaxed fixpoint, where `first_reachable` makes each of its own afresh.)"""
    current = set(start)
    order = rollback_order(ctx.scores, current, ctx.task.objects)
    queue = ([None] if try_start else []) + order
    trace = []
    n, refuted = 0, 0
    while n < len(queue):
        obj = queue[n]
        if obj is not None:
            current.add(obj)
        if time.monotonic() >= deadline:
            return Outcome("stuck", branch, current=_names(current), n=n, trace=trace)
        if skip is not None and skip(current):
            trace.append({"n": n, "added": obj, "n_objects": len(current), "status": SKIPPED, "time": 0.0})
            n += 1
            continue
        if handover is not None and handover(current):
            trace.append({"n": n, "added": obj, "n_objects": len(current), "status": HANDED, "time": 0.0})
            return Outcome(HANDED, branch, current=_names(current), n=n, trace=trace)
        a = ctx.attempt(current, deadline, branch, ctx.score(obj) if obj else None, capped=n < len(queue) - 1)
        trace.append({"n": n, "added": obj, "n_objects": a.n_objects, "status": a.status, "time": a.time})
        if a.solved:
            return Outcome("solved", branch, a.plan, a.objects, a.evaluated, n=n, trace=trace, cost=a.cost)
        if a.status in STUCK:
            return Outcome("stuck", branch, current=_names(current), n=n, trace=trace)
        refuted = refuted + 1 if a.proof == REACHABILITY else 0
        if refuted >= LINEAR_REFUTED and n + 1 < len(queue):
            began = time.monotonic()
            ahead = first_reachable(ctx, current, queue[n + 1:], deadline)
            if ahead > 1:  # queue[n + 1 : n + ahead] all refuted: the next call adds them at once
                current.update(queue[n + 1:n + ahead])
                trace.append({"n": n + 1, "passed_over": ahead - 1, "n_objects": len(current),
                              "status": UNREACHABLE_SPAN, "time": round(time.monotonic() - began, 3)})
                n += ahead - 1
        n += 1
    return Outcome("unsolvable" if trace and trace[-1]["status"] == "unsolvable" else "exhausted", branch,
                   n=len(queue), trace=trace)


LINEAR_REFUTED = 4  # refuted sets in a row after which Rollback looks ahead for the first reachable one
UNREACHABLE_SPAN = "unreachable"  # a Rollback trace entry for the sets passed over by `first_reachable`


def first_reachable(ctx: Context, current: set, more: list, deadline: float) -> int:
    """Return how many of ``more`` (added in order to the refuted set ``current``) the first set whose delete
    relaxation reaches the goal takes: found by doubling the look-ahead, then bisecting the last step, since adding
    objects never makes the goal unreachable (the relaxation without negative preconditions only gains facts and
    actions); 1 where it cannot tell (an unsupported domain, the deadline), and len(more) where even all of them
    leave the goal unreachable."""
    def reaches(k):
        return reachability.goal_reachable(ctx.task.restrict(frozenset(current).union(more[:k])), deadline)

    lo, hi = 0, 1  # the set with lo more is refuted; hi: the next look-ahead, then the first set reached
    while True:
        verdict = reaches(hi)
        if verdict is None:
            return lo + 1
        if verdict:
            break
        if hi == len(more):
            return hi
        lo, hi = hi, min(2 * hi, len(more))
    while hi - lo > 1:
        mid = (lo + hi) // 2
        verdict = reaches(mid)
        if verdict is None:
            return lo + 1
        lo, hi = (lo, mid) if verdict else (mid, hi)
    return hi


def plan_objects(task: Task, steps: list) -> set:
    """Return the task's objects that a plan's actions name (constants excluded)."""
    out = set()
    for step in steps:
        for arg in step.strip("()").split()[1:]:
            name = task.canonical(arg)
            if name in task.objects:
                out.add(name)
    return out


def _names(objs) -> list:
    return sorted(objs, key=natural_key)

"""LogisticsPlus instances (the published "difficultlogistics"): cities of roads, airports, package stacks,
locked hubs with switch panels, and key packages, written in the published release's layout.

``make_problem(seed, options)`` is a pure function of its arguments; ``options`` is a preset name's table
(`PRESETS`) or any dict of the same keys. Per city: a random spanning tree of two-way roads plus
``extra_roads`` random draws of a location pair (a new pair becomes a two-way road); one airport; one truck per
city (``trucks``); packages ``pkg{c}_{i}`` in stacks of up to ``max_stack``. Air links: a random chain over the
cities, both directions, plus every other pair with p = ``air_extra_p``. Goals: ``goals`` packages, at least
one the bottom of a stack with something on it, sent to another city with p = ``cross_p``, else to another
location of their own city. Per city, with p = ``lock_p``, one location on the truck's road path to a place
the goals need is locked, with a switch panel that the truck reaches without crossing it. ``keys`` packages,
drawn among all, are key packages. Solvability, levels and plan length are judged by `generators.common`.
"""

from __future__ import annotations

import random
from collections import deque

from iflax_tools.pddl_task import DOMAINS_DIR

DOMAIN = "difficultlogistics"  # the name inside the domain file and the problems (see domains/README)
DOMAIN_PATH = DOMAINS_DIR / "logisticsplus" / "domain.pddl"
PROBLEM_NAME = "difficultlogistics_problem"

# Ranges are inclusive (lo, hi). train: the published training split's sizes; test: the paper's larger set.
PRESETS = {
    "train": {"cities": 2, "locations": (3, 5), "packages": (2, 4), "trucks": 1, "airplanes": 2,
              "goals": (1, 2), "max_stack": 2, "cross_p": 0.3, "air_extra_p": 0.5, "extra_roads": 1,
              "lock_p": 0.25, "keys": 2},
    "test": {"cities": 5, "locations": (8, 12), "packages": (6, 10), "trucks": 1, "airplanes": 2,
             "goals": (3, 5), "max_stack": 3, "cross_p": 0.3, "air_extra_p": 0.5, "extra_roads": 1,
             "lock_p": 0.25, "keys": 2},
}

# Level edges in seconds of full-problem lama-first time, per preset. Chosen from measurements on a 2-core
# machine: 20 train instances took 0.17-0.59 s (FD's start-up is ~0.15 s), so train is easy below 1 s; a test
# instance took 65 s, 52 s of it in FD's translator (untyped grounding over ~40 packages and ~50 locations),
# so the test bands sit far above the 30 s budget, which full-problem lama-first rarely meets there.
BANDS = {
    "train": (0.05, 1, 3, 10, 30),
    "test": (5, 60, 120, 240, 600),
}

TEST_BUDGET = 30  # seconds, the paper's LogisticsPlus test budget


def min_plan_length(goals: int) -> int:
    """Return the shortest accepted plan for a problem with ``goals`` goal atoms: max(5, 5·goals)."""
    return max(5, 5 * goals)


def min_plan_length_of(text: str) -> int:
    """Return `min_plan_length` for the goal atoms of a problem text in this layout."""
    return min_plan_length(text.split("(:goal", 1)[1].count("(at "))


def _path(adj: dict, start: str, target: str, blocked=None) -> list | None:
    """Return a shortest road path start..target avoiding ``blocked`` (BFS), or None."""
    prev, todo = {start: None}, deque([start])
    while todo:
        u = todo.popleft()
        if u == target:
            out = []
            while u is not None:
                out.append(u)
                u = prev[u]
            return out[::-1]
        for v in adj[u]:
            if v not in prev and v != blocked:
                prev[v] = u
                todo.append(v)
    return None


def layout(seed: int, options: dict) -> dict:
    """Return a random instance as plain data (cities, roads, stacks, goals, locks, keys) from ``seed``."""
    rng = random.Random(seed)
    while True:  # redraw until some goal package is the bottom of a real stack
        inst = _draw(rng, options)
        if inst is not None:
            return inst


def _draw(rng: random.Random, o: dict) -> dict | None:
    cities = [f"city{c}" for c in range(1, o["cities"] + 1)]
    locs, roads, adj, airport, trucks, stacks, packages = {}, [], {}, {}, {}, [], {}
    for c in range(1, o["cities"] + 1):
        ls = [f"l{c}_{i}" for i in range(1, rng.randint(*o["locations"]) + 1)]
        locs[c] = ls
        order = ls[:]
        rng.shuffle(order)
        pairs = [(order[i], order[rng.randrange(i)]) for i in range(1, len(order))]  # random tree
        have = {frozenset(p) for p in pairs}
        for _ in range(o["extra_roads"]):
            a, b = rng.sample(ls, 2) if len(ls) > 1 else (None, None)
            if a is not None and frozenset((a, b)) not in have:
                have.add(frozenset((a, b)))
                pairs.append((a, b))
        for a, b in pairs:
            roads += [(a, b), (b, a)]
        for l in ls:
            adj[l] = sorted({b for a, b in roads if a == l}, key=_key)
        airport[c] = rng.choice(ls)
        trucks[c] = [(f"truck{c}_{i}", rng.choice(ls)) for i in range(1, o["trucks"] + 1)]
        pk = [f"pkg{c}_{i}" for i in range(1, rng.randint(*o["packages"]) + 1)]
        packages[c] = pk
        shuffled = pk[:]
        rng.shuffle(shuffled)
        while shuffled:  # cut the shuffled packages into stacks, each on a random location
            h = min(rng.randint(1, o["max_stack"]), len(shuffled))
            stacks.append((rng.choice(ls), shuffled[:h]))  # bottom first
            shuffled = shuffled[h:]
    all_pkgs = [p for c in packages for p in packages[c]]
    where = {p: l for l, s in stacks for p in s}
    city_of = {l: c for c in locs for l in locs[c]}
    bottoms = [s[0] for _, s in stacks if len(s) > 1]
    if not bottoms:
        return None
    g = min(rng.randint(*o["goals"]), len(all_pkgs))
    first = rng.choice(bottoms)
    goal_pkgs = [first] + rng.sample([p for p in all_pkgs if p != first], g - 1)
    goals = []
    for p in goal_pkgs:
        home = city_of[where[p]]
        others = [c for c in locs if c != home]
        if others and rng.random() < o["cross_p"]:
            dest = rng.choice(locs[rng.choice(others)])
        else:
            choices = [l for l in locs[home] if l != where[p]]
            if not choices:
                return None
            dest = rng.choice(choices)
        goals.append((p, dest))
    chain = list(locs)
    rng.shuffle(chain)
    links = [(chain[i], chain[i + 1]) for i in range(len(chain) - 1)]
    linked = {frozenset(p) for p in links}
    for i, a in enumerate(sorted(locs)):
        for b in sorted(locs)[i + 1:]:
            if frozenset((a, b)) not in linked and rng.random() < o["air_extra_p"]:
                links.append((a, b))
    air = []
    for a, b in links:
        air += [(airport[a], airport[b]), (airport[b], airport[a])]
    planes = [(f"plane{i}", airport[rng.choice(list(locs))]) for i in range(1, o["airplanes"] + 1)]
    locked, switches = [], []
    for c in locs:
        if rng.random() >= o["lock_p"]:
            continue
        start = trucks[c][0][1]
        needs = {where[p] for p, _ in goals if city_of[where[p]] == c} | {d for _, d in goals if city_of[d] == c}
        if any(city_of[where[p]] != city_of[d] for p, d in goals):
            needs.add(airport[c])
        on_paths = sorted({l for t in needs for l in (_path(adj, start, t) or [])[1:]}, key=_key)
        truck_cells = {l for _, l in trucks[c]}
        hubs = [l for l in on_paths if l not in truck_cells]
        if not hubs:
            continue
        hub = rng.choice(hubs)
        panels = [l for l in locs[c] if l != hub and _path(adj, start, l, blocked=hub) is not None]
        locked.append(hub)
        switches.append((rng.choice(panels), hub))
    keys = rng.sample(all_pkgs, min(o["keys"], len(all_pkgs)))
    return {"cities": cities, "locs": locs, "packages": packages, "airport": airport, "trucks": trucks,
            "planes": planes, "roads": _shuffled(rng, roads), "air": air, "stacks": stacks, "goals": goals,
            "locked": locked, "switches": switches, "keys": keys}


def _shuffled(rng: random.Random, items: list) -> list:
    items = items[:]
    rng.shuffle(items)
    return items


def render(inst: dict) -> str:
    """Return the problem PDDL of an instance, in the published release's layout and atom order."""
    pk = [p for c in inst["packages"] for p in inst["packages"][c]]
    tr = [t for c in inst["trucks"] for t, _ in inst["trucks"][c]]
    pl = [p for p, _ in inst["planes"]]
    ls = [l for c in inst["locs"] for l in inst["locs"][c]]
    ground = {s[0] for _, s in inst["stacks"]}
    ground_locs = {l for l, _ in inst["stacks"]}
    tops = sorted((s[-1] for _, s in inst["stacks"]), key=_key)
    atoms = [f"OBJ {p}" for p in pk] + [f"TRUCK {t}" for t in tr] + [f"AIRPLANE {p}" for p in pl]
    atoms += [f"LOCATION {l}" for l in ls] + [f"CITY {c}" for c in inst["cities"]]
    atoms += [f"AIRPORT {inst['airport'][c]}" for c in inst["locs"]]
    atoms += [f"key-package {k}" for k in inst["keys"]]
    atoms += [f"ground-free {l}" for l in ls if l not in ground_locs]
    atoms += [f"locked {l}" for l in inst["locked"]] + [f"switch-for {p} {l}" for p, l in inst["switches"]]
    atoms += [f"in-city {l} city{c}" for c in inst["locs"] for l in inst["locs"][c]]
    atoms += [f"road {a} {b}" for a, b in inst["roads"]] + [f"air-link {a} {b}" for a, b in inst["air"]]
    atoms += [f"at {t} {l}" for c in inst["trucks"] for t, l in inst["trucks"][c]]
    atoms += [f"at {p} {l}" for p, l in inst["planes"]]
    atoms += [f"at {p} {l}" for l, s in inst["stacks"] for p in s]
    for _, s in inst["stacks"]:
        atoms += [f"on-ground {s[0]}"] + [f"on {s[i]} {s[i - 1]}" for i in range(1, len(s))]
    atoms += [f"clear {p}" for p in tops] + [f"slot-free {v}" for v in tr + pl]
    assert len(ground) == len(inst["stacks"])
    lines = [f"(define (problem {PROBLEM_NAME})", f"  (:domain {DOMAIN})", "  (:objects",
             f"  {' '.join(pk)} ; packages", f"  {' '.join(tr)} ; trucks", f"  {' '.join(pl)} ; airplanes",
             f"  {' '.join(ls)} ; locations", f"  {' '.join(inst['cities'])} ; cities", "  )", "  (:init"]
    lines += [f"  ({a})" for a in atoms]
    lines += ["  )", "  (:goal", "    (and"] + [f"      (at {p} {l})" for p, l in inst["goals"]]
    lines += ["    )", "  )", ")"]
    return "\n".join(lines) + "\n"


def _key(name: str) -> tuple:
    head, _, tail = name.rpartition("_")
    return (head, int(tail)) if tail.isdigit() else (name, 0)


def options_for(preset: str, **overrides) -> dict:
    """Return the options of a preset with ``overrides`` applied; KeyError for an unknown preset."""
    return {**PRESETS[preset], **overrides}


def make_problem(seed: int, options) -> str:
    """Return the PDDL text of the LogisticsPlus instance of ``seed`` (options: a preset name or its dict)."""
    opts = PRESETS[options] if isinstance(options, str) else options
    return render(layout(seed, opts))

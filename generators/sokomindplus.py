"""SokoMindPlus instances: random grids with walls and boxes, 1-2 goal boxes, as the published release lays them out.

``make_problem(seed, options)`` is a pure function of its arguments. A grid has no outer wall ring; each cell
is a wall with probability ``wall_p``; the box count is drawn from ``[floor(box_min·n²), floor(box_max·n²)]``
and 1-2 boxes (``goal_boxes``) get distinct free goal cells. Cells are ``p{y*n+x}``; wall cells stay ``pos``
objects with no adjacency and no ``posEmpty``. The robot's cell is ``posEmpty`` (as the domain expects).
Solvability, levels and plan length are judged later by `generators.common.generate`.
"""

from __future__ import annotations

import math
import random
import re

from iflax_tools.pddl_task import DOMAINS_DIR

DOMAIN = "sokomindplus"
DOMAIN_PATH = DOMAINS_DIR / DOMAIN / "domain.pddl"
PROBLEM_NAME = "sokomindplus_problem"
MIN_SIZE = 3

DEFAULTS = {"size": 10, "wall_p": 0.2, "box_min": 0.06, "box_max": 0.20, "goal_boxes": (1, 2)}

# Level edges in seconds of full-problem lama-first time: [easy, medium, hard, expert) per size (the issue).
BANDS = {
    10: (0.05, 1, 3, 5, 15),
    15: (0.1, 2, 6, 10, 30),
    18: (3, 10, 25, 40, 120),
    20: (10, 30, 60, 120, 300),
}

# Paper setting: train on easy 10x10; test sizes with their planning budgets (seconds).
TEST_BUDGETS = {15: 10, 18: 40, 20: 60}

# (predicate, dy, dx, opposite): the neighbour in that direction and the inverse relation.
DIRECTIONS = (("upTo", -1, 0, "downTo"), ("downTo", 1, 0, "upTo"),
              ("leftTo", 0, -1, "rightTo"), ("rightTo", 0, 1, "leftTo"))


def min_plan_length(size: int) -> int:
    """Return the shortest accepted plan for a size: 0.1·n² steps, rounded up."""
    return math.ceil(0.1 * size * size - 1e-9)


def box_range(size: int, options: dict | None = None) -> tuple:
    """Return the inclusive (min, max) number of boxes for a size."""
    o = {**DEFAULTS, **(options or {})}
    cells = size * size
    return int(math.floor(o["box_min"] * cells + 1e-9)), int(math.floor(o["box_max"] * cells + 1e-9))


def layout(seed: int, options: dict | None = None) -> dict:
    """Return a random grid: ``size``, ``walls`` (set of cells), ``robot`` cell, ``boxes`` (cells, b0 first)
    and ``goals`` ([(box index, cell)] in goal order), drawn from ``random.Random(seed)``."""
    o = {**DEFAULTS, **(options or {})}
    n = int(o["size"])
    rng = random.Random(seed)
    lo, hi = box_range(n, o)
    g_lo, g_hi = o["goal_boxes"]
    while True:  # redraw until robot, boxes and goal cells fit on the free cells
        walls = {c for c in range(n * n) if rng.random() < o["wall_p"]}
        free = [c for c in range(n * n) if c not in walls]
        k = rng.randint(lo, hi)
        g = rng.randint(g_lo, g_hi)
        if len(free) < 1 + k + g or k < g:
            continue
        placed = rng.sample(free, 1 + k)
        robot, boxes = placed[0], placed[1:]
        rest = [c for c in free if c not in placed]
        goal_boxes = rng.sample(range(k), g)
        cells = rng.sample(rest, g)
        return {"size": n, "walls": walls, "robot": robot, "boxes": boxes, "goals": list(zip(goal_boxes, cells))}


def render(grid: dict) -> str:
    """Return the problem PDDL of a grid, in the published release's layout (objects, init and goal order)."""
    n, walls, boxes = grid["size"], grid["walls"], grid["boxes"]
    occupied = set(boxes)
    lines = [f"(define (problem {PROBLEM_NAME})", f"  (:domain {DOMAIN})", "  (:objects", "        r - robot"]
    lines += [f"        b{i} - obj" for i in range(len(boxes))]
    lines += [f"        p{c} - pos" for c in range(n * n)]
    lines += ["  )", "  (:init", f"        (rAt r p{grid['robot']})"]
    for i, c in enumerate(boxes):
        lines += [f"        (oAt b{i} p{c})", f"        (isBox b{i})"]
    lines += [f"        (posEmpty p{c})" for c in range(n * n) if c not in walls and c not in occupied]
    for c in range(n * n):
        if c in walls:
            continue
        y, x = divmod(c, n)
        for pred, dy, dx, opposite in DIRECTIONS:
            ny, nx = y + dy, x + dx
            nb = ny * n + nx
            if 0 <= ny < n and 0 <= nx < n and nb not in walls:
                lines += [f"        ({pred} p{nb} p{c})", f"        ({opposite} p{c} p{nb})"]
    lines += ["  )", "  (:goal", "        (and"]
    lines += [f"          (oAt b{i} p{c})" for i, c in grid["goals"]]
    lines += ["        )", "  )", ")"]
    return "\n".join(lines) + "\n"


def make_problem(seed: int, options: dict | None = None) -> str:
    """Return the PDDL text of the SokoMindPlus instance of ``seed`` (options: see DEFAULTS)."""
    return render(layout(seed, options))


def parse_grid(text: str) -> dict:
    """Return the grid (as `layout` returns it) of a SokoMindPlus problem in this layout; walls are the cells
    that are neither posEmpty nor under a box."""
    n = math.isqrt(len(re.findall(r"\bp\d+ - pos\b", text)))
    init = text.split("(:init", 1)[1].split("(:goal", 1)[0]
    goal = text.split("(:goal", 1)[1]
    robot = int(re.search(r"\(rAt r p(\d+)\)", init).group(1))
    boxes = [int(c) for _, c in sorted((int(b), c) for b, c in re.findall(r"\(oAt b(\d+) p(\d+)\)", init))]
    empty = {int(c) for c in re.findall(r"\(posEmpty p(\d+)\)", init)}
    walls = set(range(n * n)) - empty - set(boxes)
    goals = [(int(b), int(c)) for b, c in re.findall(r"\(oAt b(\d+) p(\d+)\)", goal)]
    return {"size": n, "walls": walls, "robot": robot, "boxes": boxes, "goals": goals}

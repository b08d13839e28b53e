"""MazeNamo instances with the published benchmark's names and file layout.

An n x n grid with a border of walls; every interior cell is independently a wall, a heavy box, a
light box or empty (CELL_PROBABILITIES); the robot stands on a random empty cell with a random
heading and the goal ``(rAt r p_g)`` is another random empty cell. Positions are ``p{row*n+col}``
(row 0 at the top), obstacles ``o{index+1}`` after their cell, the robot ``r``.

The probabilities reproduce the published 8x8 easy set's make-up; the published 10x10 training set
holds more boxes and fewer walls (see docs/experiments.md, "What the published levels mean on this machine").
"""

from __future__ import annotations

import math
import random

from iflax_tools.exitcodes import BAD_INPUT, ToolError
from iflax_tools.pddl_task import DOMAINS_DIR
from iflax_tools.scene import adjacency_facts

DOMAIN_NAME = "mazenamo"
DOMAIN_PATH = DOMAINS_DIR / "mazenamo" / "domain.pddl"
MIN_SIZE, MAX_SIZE = 4, 60  # 4: the smallest grid with two free interior cells for robot and goal

WALL, HEAVY, LIGHT, EMPTY = "wall", "heavy", "light", "empty"
CELL_PROBABILITIES = ((WALL, 0.20), (HEAVY, 0.10), (LIGHT, 0.15))  # the rest: EMPTY
HEADINGS = ("Up", "Down", "Left", "Right")

# Level edges in seconds of full-problem lama-first wall time: easy, medium, hard, expert are
# [e0,e1), [e1,e2), [e2,e3), [e3,e4) (the benchmark's definition, measured on its authors' machine).
LEVEL_BANDS = {
    8: (0.1, 1, 2, 5, 10),
    10: (0.1, 2, 6, 10, 30),
    12: (3, 10, 25, 40, 120),
    15: (10, 30, 60, 120, 300),
}
ANY_TIME_LIMIT = 60.0  # the solvability check of --level any on sizes without bands


def min_plan_length(size: int) -> int:
    """Return the shortest plan a kept instance may have: 0.1 * n^2 steps, rounded up."""
    return math.ceil(size * size / 10)


def check_size(size: int) -> None:
    """Raise a ToolError unless ``size`` is a grid size we can generate."""
    if not MIN_SIZE <= size <= MAX_SIZE:
        raise ToolError(f"--size must be between {MIN_SIZE} and {MAX_SIZE}, got {size}", BAD_INPUT)


def draw_grid(size: int, rng: random.Random, probabilities=CELL_PROBABILITIES) -> list:
    """Return the cell kinds of one grid, row by row (a flat list of n*n kinds): border walls, and each interior
    cell a kind of ``probabilities`` ((kind, p), ...; the rest EMPTY)."""
    cells = []
    for row in range(size):
        for col in range(size):
            if row in (0, size - 1) or col in (0, size - 1):
                cells.append(WALL)
                continue
            u, kind, acc = rng.random(), EMPTY, 0.0
            for k, p in probabilities:
                acc += p
                if u < acc:
                    kind = k
                    break
            cells.append(kind)
    return cells


def make_layout(size: int, seed: int) -> tuple:
    """Return (cells, robot cell, heading, goal cell) for ``seed``; grids with < 2 free cells are redrawn."""
    check_size(size)
    rng = random.Random(seed)
    while True:
        cells = draw_grid(size, rng)
        free = [i for i, k in enumerate(cells) if k == EMPTY]
        if len(free) >= 2:
            robot, goal = rng.sample(free, 2)
            return cells, robot, rng.choice(HEADINGS), goal


def to_pddl(size: int, cells: list, robot: int, heading: str, goal: int) -> str:
    """Return the problem text in the published layout: facts grouped by cell, tab-indented."""
    objects, facts = ["r - robot"], [f"(rAt r p{robot})", "(handempty)", f"(dirIs{heading} r)"]
    for i, kind in enumerate(cells):
        objects.append(f"p{i} - pos")
        if kind != EMPTY:
            o = f"o{i + 1}"
            objects.append(f"{o} - obstacle")
            facts.append(f"(oAt {o} p{i})")
            if kind != WALL:
                facts += [f"(is{'Heavy' if kind == HEAVY else 'Light'} {o})", f"(isMoveable {o})",
                          f"(onGround {o})", f"(clear {o})"]
        else:
            facts.append(f"(posEmpty p{i})")
        facts += adjacency_facts(i, size)
    lines = ["(define (problem mazenamo_problem)", f"    (:domain {DOMAIN_NAME})", "    (:objects"]
    lines += [f"\t\t{o}" for o in objects]
    lines += ["    )", "    (:init"]
    lines += [f"\t\t{f}" for f in facts]
    lines += ["    )", "    (:goal", f"\t\t(rAt r p{goal})", "    )", "    )"]
    return "\n".join(lines) + "\n"


def make_instance(size: int, seed: int) -> str:
    """Return the PDDL text of the MazeNamo problem of ``size`` drawn from ``seed``."""
    return to_pddl(size, *make_layout(size, seed))

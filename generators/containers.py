"""Containers instances: MazeNamo's grids with its light boxes replaced by tall and short containers and bottles.

An n x n grid with a border of walls; every interior cell is independently a wall, a heavy box, a tall container,
a short container, a bottle or empty (CELL_PROBABILITIES: MazeNamo's make-up, its 15 % light boxes split over the
three pickable classes); a heavy box carries a bottle with probability BOTTLE_ON_BOX. The robot stands on a random
empty cell with a random heading, standing, and the goal is another random empty cell (the paper's simulated
tasks: "robot navigation to a target location"). Objects are ``o{cell+1}`` after their cell (a bottle on a box
``o{cell+1}t``), as MazeNamo names them; the problem is written by `iflax_tools.scene.to_pddl`.
"""

from __future__ import annotations

import random

from iflax_tools.generators import mazenamo
from iflax_tools.pddl_task import DOMAINS_DIR
from iflax_tools.scene import BOTTLE, HEADINGS, HEAVY, SHORT, TALL, Scene, Thing, to_pddl

DOMAIN_NAME = "containers"
DOMAIN_PATH = DOMAINS_DIR / "containers" / "domain.pddl"
SIZES = (8, 10, 12)  # 8: the training set (easy 8x8, as MazeNamo's); 10 and 12: the test sets
WALL, EMPTY = mazenamo.WALL, mazenamo.EMPTY
CELL_PROBABILITIES = ((WALL, 0.20), (HEAVY, 0.10), (TALL, 0.06), (SHORT, 0.05), (BOTTLE, 0.04))
BOTTLE_ON_BOX = 0.2
# Levels by full-problem lama-first time, MazeNamo's bands of the same size (the same budgets apply).
LEVEL_BANDS = {size: mazenamo.LEVEL_BANDS[size] for size in SIZES}
ANY_TIME_LIMIT = mazenamo.ANY_TIME_LIMIT
check_size = mazenamo.check_size
min_plan_length = mazenamo.min_plan_length


def make_scene(size: int, seed: int) -> Scene:
    """Return the scene of the containers instance of ``size`` drawn from ``seed``."""
    check_size(size)
    rng = random.Random(seed)
    while True:
        cells = mazenamo.draw_grid(size, rng, CELL_PROBABILITIES)
        free = [i for i, k in enumerate(cells) if k == EMPTY]
        if len(free) >= 2:
            break
    things = []
    for i, kind in enumerate(cells):
        if kind in (WALL, EMPTY):
            continue
        things.append(Thing(f"o{i + 1}", kind, i))
        if kind == HEAVY and rng.random() < BOTTLE_ON_BOX:
            things.append(Thing(f"o{i + 1}t", BOTTLE, i, on=f"o{i + 1}"))
    robot, goal = rng.sample(free, 2)
    walls = {i for i, k in enumerate(cells) if k == WALL}
    return Scene(size, walls, things, robot, rng.choice(HEADINGS), "standing", {"robot_at": goal})


def make_instance(size: int, seed: int) -> str:
    """Return the PDDL text of the containers problem of ``size`` drawn from ``seed``."""
    return to_pddl(make_scene(size, seed), "containers_problem")

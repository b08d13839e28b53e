"""A robot's scene as the planner sees it: a square grid of cells with walls, boxes, containers and bottles.

`parse_scene(data)` checks a scene read from JSON (the schema is in domains/README.md, "Scenes") and returns a
`Scene`; `to_pddl(scene)` writes its containers problem, or its MazeNamo problem when it holds no container and
no bottle. gen-containers builds its instances through the same `Scene`, so a generated problem and a scene's
problem use the same names and facts. Cells are [row, col], row 0 at the top; position objects are p{row*n+col}.
"""

from __future__ import annotations

import re
from collections import deque
from dataclasses import dataclass, field

from .exitcodes import BAD_INPUT, ToolError
from .grid_kinds import BOTTLE, FACTS, HEAVY, SHORT, TALL

FORMAT = "iflax-scene"
VERSION = 1
CLASSES = (HEAVY, TALL, SHORT, BOTTLE)  # object classes; walls come as cells or rectangles
SUPPORTS = (HEAVY, TALL, SHORT)  # what a bottle may stand on
CONTAINER_CLASSES = (TALL, SHORT, BOTTLE)  # their presence makes the problem a containers one
HEADINGS = ("up", "down", "left", "right")
POSTURES = ("standing", "sitting")
NAME_RE = re.compile(r"[A-Za-z][A-Za-z0-9_-]*")
RESERVED_RE = re.compile(r"(p\d+|o\d+|r)")  # the names of cells, walls and the robot


@dataclass
class Thing:
    """A movable object of a scene: its name, class, cell and (bottles only) the support it stands on."""

    name: str
    cls: str
    cell: int
    on: str | None = None


@dataclass
class Scene:
    """A checked scene: grid size n, wall cells, things, the robot and the goal."""

    size: int
    walls: set
    things: list
    robot: int
    heading: str = "up"
    posture: str = "standing"
    goal: dict = field(default_factory=dict)  # {"robot_at": cell} | {"object": name, "at": cell} | {"object", "on"}
    wall_names: dict = field(default_factory=dict)  # cell -> name (default o{cell+1})

    @property
    def domain(self) -> str:
        """Return the domain the scene's problem is written in: containers, or mazenamo without containers and bottles."""
        return "containers" if any(t.cls in CONTAINER_CLASSES for t in self.things) else "mazenamo"


def _fail(message: str):
    raise ToolError(message, BAD_INPUT)


def _cell(value, n: int, what: str) -> int:
    if (not isinstance(value, list) or len(value) != 2
            or not all(isinstance(v, int) and not isinstance(v, bool) for v in value)):
        _fail(f"{what}: a cell is [row, col] (two integers), got {value!r}")
    row, col = value
    if not (0 <= row < n and 0 <= col < n):
        _fail(f"{what}: cell [{row}, {col}] is outside the {n}x{n} grid")
    return row * n + col


def _wall_cells(entry, n: int, where: str) -> list:
    """Return the cells of one "walls" entry: a cell [row, col] or a rectangle {"from": cell, "to": cell}."""
    if isinstance(entry, dict):
        if set(entry) != {"from", "to"}:
            _fail(f"{where}: a wall rectangle is {{\"from\": [row, col], \"to\": [row, col]}}")
        a, b = _cell(entry["from"], n, where), _cell(entry["to"], n, where)
        (r0, c0), (r1, c1) = divmod(a, n), divmod(b, n)
        return [r * n + c for r in range(min(r0, r1), max(r0, r1) + 1) for c in range(min(c0, c1), max(c0, c1) + 1)]
    return [_cell(entry, n, where)]


def parse_scene(data) -> Scene:
    """Return the Scene of a scene JSON object; a ToolError (BAD_INPUT, one line) for anything it cannot be."""
    if not isinstance(data, dict):
        _fail("a scene is a JSON object")
    if data.get("format", FORMAT) != FORMAT or data.get("version", VERSION) != VERSION:
        _fail(f"not an {FORMAT} scene of version {VERSION}")
    n = data.get("size")
    if not isinstance(n, int) or isinstance(n, bool) or not 3 <= n <= 60:
        _fail(f"\"size\" must be an integer grid side between 3 and 60, got {n!r}")
    unknown = set(data) - {"format", "version", "size", "border", "walls", "objects", "robot", "goal", "name"}
    if unknown:
        _fail(f"unknown scene field(s): {', '.join(sorted(unknown))}")
    walls = set()
    if data.get("border", True):
        walls |= {i for i in range(n * n) if i // n in (0, n - 1) or i % n in (0, n - 1)}
    for k, entry in enumerate(data.get("walls", [])):
        walls.update(_wall_cells(entry, n, f"walls[{k}]"))
    things, by_name, ground = [], {}, {}
    objects = data.get("objects", [])
    if not isinstance(objects, list):
        _fail("\"objects\" must be a list")
    for k, obj in enumerate(objects):
        where = f"objects[{k}]"
        if not isinstance(obj, dict):
            _fail(f"{where} must be an object")
        name, cls = obj.get("name"), obj.get("class")
        if not isinstance(name, str) or not NAME_RE.fullmatch(name) or RESERVED_RE.fullmatch(name):
            _fail(f"{where}: \"name\" must be a PDDL name (a letter, then letters, digits, - or _), "
                  f"not a cell or robot name; got {name!r}")
        if name in by_name:
            _fail(f"{where}: two objects are named '{name}'")
        if cls not in CLASSES:
            _fail(f"{where} ({name}): unknown class {cls!r} (choose from {', '.join(CLASSES)}; walls go in \"walls\")")
        if ("cell" in obj) == ("on" in obj):
            _fail(f"{where} ({name}): give exactly one of \"cell\" and \"on\"")
        if "on" in obj and cls != BOTTLE:
            _fail(f"{where} ({name}): only a bottle can stand on another object, not a {cls}")
        thing = Thing(name, cls, -1, obj.get("on"))
        if thing.on is None:
            thing.cell = _cell(obj["cell"], n, f"{where} ({name})")
            if thing.cell in walls:
                _fail(f"{where} ({name}) overlaps a wall at {list(divmod(thing.cell, n))}")
            if thing.cell in ground:
                _fail(f"{where} ({name}) overlaps {ground[thing.cell]} at {list(divmod(thing.cell, n))}")
            ground[thing.cell] = name
        things.append(thing)
        by_name[name] = thing
    tops = {}
    for thing in things:
        if thing.on is None:
            continue
        below = by_name.get(thing.on)
        if below is None:
            _fail(f"{thing.name} stands on '{thing.on}', which is not an object of the scene")
        if below.cls not in SUPPORTS or below.on is not None:
            _fail(f"{thing.name} stands on {below.name}, a {below.cls}: a bottle stands on a box or a container on the ground")
        if below.name in tops:
            _fail(f"{thing.name} and {tops[below.name]} both stand on {below.name}")
        tops[below.name] = thing.name
        thing.cell = below.cell
    robot = data.get("robot")
    if not isinstance(robot, dict) or "cell" not in robot:
        _fail("\"robot\" must be an object with a \"cell\"")
    rcell = _cell(robot["cell"], n, "robot")
    if rcell in walls or rcell in ground:
        _fail(f"robot at {list(divmod(rcell, n))} overlaps {'a wall' if rcell in walls else ground[rcell]}")
    heading, posture = robot.get("heading", "up"), robot.get("posture", "standing")
    if heading not in HEADINGS:
        _fail(f"robot heading {heading!r} is not one of {', '.join(HEADINGS)}")
    if posture not in POSTURES:
        _fail(f"robot posture {posture!r} is not one of {', '.join(POSTURES)}")
    scene = Scene(n, walls, things, rcell, heading, posture, _goal(data.get("goal"), n, by_name))
    _check_reachable(scene, by_name)
    return scene


def _goal(goal, n: int, by_name: dict) -> dict:
    if not isinstance(goal, dict) or not goal:
        _fail("\"goal\" must be {\"robot_at\": cell}, {\"object\": name, \"at\": cell} or {\"object\": name, \"on\": name}")
    if set(goal) == {"robot_at"}:
        return {"robot_at": _cell(goal["robot_at"], n, "goal")}
    if set(goal) not in ({"object", "at"}, {"object", "on"}):
        _fail("\"goal\" must be {\"robot_at\": cell}, {\"object\": name, \"at\": cell} or {\"object\": name, \"on\": name}")
    thing = by_name.get(goal["object"])
    if thing is None:
        _fail(f"goal object {goal['object']!r} is not an object of the scene")
    if "at" in goal:
        return {"object": thing.name, "at": _cell(goal["at"], n, "goal")}
    target = by_name.get(goal["on"])
    if target is None:
        _fail(f"goal support {goal['on']!r} is not an object of the scene")
    if thing.cls != BOTTLE or target.cls not in SUPPORTS or target.on is not None:
        _fail(f"goal {thing.name} on {target.name}: only a bottle goes on another object (a box or a container)")
    return {"object": thing.name, "on": target.name}


def _check_reachable(scene: Scene, by_name: dict) -> None:
    """Fail unless the goal's cell lies in the robot's room: connected to it through non-wall cells (movable
    objects can be moved out of the way, walls cannot)."""
    n, goal = scene.size, scene.goal
    cell = goal.get("robot_at", goal.get("at"))
    if cell is None:
        cell = by_name[goal["on"]].cell
    if cell in scene.walls:
        _fail(f"goal cell {list(divmod(cell, n))} is a wall")
    seen, todo = {scene.robot}, deque([scene.robot])
    while todo:
        r, c = divmod(todo.popleft(), n)
        for rr, cc in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)):
            nxt = rr * n + cc
            if 0 <= rr < n and 0 <= cc < n and nxt not in seen and nxt not in scene.walls:
                seen.add(nxt)
                todo.append(nxt)
    if cell not in seen:
        _fail(f"goal cell {list(divmod(cell, n))} is unreachable: walls close it off from the robot")


def adjacency_facts(i: int, n: int) -> list:
    """Return the MazeNamo-style neighbour facts of cell ``i`` of an n x n grid: (upTo a b) when a is above b, etc."""
    row, col = divmod(i, n)
    facts = []
    if row < n - 1:
        facts.append(f"(upTo p{i} p{i + n})")
    if row > 0:
        facts.append(f"(downTo p{i} p{i - n})")
    if col < n - 1:
        facts.append(f"(leftTo p{i} p{i + 1})")
    if col > 0:
        facts.append(f"(rightTo p{i} p{i - 1})")
    return facts


def to_pddl(scene: Scene, problem_name: str | None = None) -> str:
    """Return the problem text of a scene, in the MazeNamo layout (facts grouped by cell, tab-indented)."""
    n, domain = scene.size, scene.domain
    maze = domain == "mazenamo"
    heading = scene.heading.capitalize()
    objects = ["r - robot"]
    facts = [f"(rAt r p{scene.robot})", "(handempty)", f"(dirIs{heading} r)"]
    if not maze:
        facts.append(f"({scene.posture} r)")
    at: dict = {}
    for t in scene.things:
        at.setdefault(t.cell, []).append(t)
    topped = {t.on for t in scene.things if t.on}
    for i in range(n * n):
        objects.append(f"p{i} - pos")
        if i in scene.walls:
            w = scene.wall_names.get(i, f"o{i + 1}")
            objects.append(f"{w} - obstacle")
            facts.append(f"(oAt {w} p{i})")
        for t in sorted(at.get(i, []), key=lambda t: t.on is not None):  # the bottom object first
            objects.append(f"{t.name} - obstacle")
            facts.append(f"(oAt {t.name} p{i})")
            facts += [f"({p} {t.name})" for p in (("isHeavy", "isMoveable") if maze else FACTS[t.cls])]
            facts.append(f"(upon {t.name} {t.on})" if t.on else f"(onGround {t.name})")
            if t.name not in topped:
                facts.append(f"(clear {t.name})")
        if i not in scene.walls and i not in at:
            facts.append(f"(posEmpty p{i})")
        facts += adjacency_facts(i, n)
    goal = scene.goal
    if "robot_at" in goal:
        goal_atom = f"(rAt r p{goal['robot_at']})"
    elif "at" in goal:
        goal_atom = f"(oAt {goal['object']} p{goal['at']})"
    else:
        goal_atom = f"(upon {goal['object']} {goal['on']})"
    lines = [f"(define (problem {problem_name or domain + '_problem'})", f"    (:domain {domain})", "    (:objects"]
    lines += [f"\t\t{o}" for o in objects]
    lines += ["    )", "    (:init"]
    lines += [f"\t\t{f}" for f in facts]
    lines += ["    )", "    (:goal", f"\t\t{goal_atom}", "    )", "    )"]
    return "\n".join(lines) + "\n"

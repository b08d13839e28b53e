"""Pictures of grid problems (MazeNamo, containers, SokoMindPlus): an SVG or an ASCII grid, with a plan's path and
its manipulation stages numbered in execution order (`iflax_tools.skills`), as the paper's figures do.

`board_of(task, steps)` reads the initial state into a `Board` (cell kinds, robot, goals) and traces a plan
over it; `to_svg(board, scores)` and `to_ascii(board)` draw it. Positions are ``p{row*n+col}`` with
row 0 at the top, n = sqrt(number of positions). A cell is a wall when a non-moveable obstacle stands on
it (MazeNamo) or when it is neither posEmpty nor occupied (SokoMindPlus).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from html import escape

from .exitcodes import BAD_INPUT, ToolError
from .grid_kinds import BOTTLE, BOX, EMPTY, HEAVY, KIND_PREDICATES, LIGHT, SHORT, TALL, WALL
from .skills import ACTION_RE, TURNS, plan_skills

GRID_DOMAINS = ("mazenamo", "containers", "sokomindplus")
HEADING_PREDICATES = {"dirIsUp": "up", "dirIsDown": "down", "dirIsLeft": "left", "dirIsRight": "right"}

# How a plan step moves things, by action family (the name without When<Dir>), lower-case as FD writes it:
# robot = argument index of the robot's new cell; event = (kind, object arg, cell arg).
TRACE = {
    "moveforward": {"robot": 2},
    "pushobstacle": {"robot": 3, "event": ("push", 1, 4)},
    "pushbox": {"robot": 3, "event": ("push", 1, 4)},
    "pickupfromground": {"event": ("pick", 1, 3)},
    "pickuptallfromground": {"event": ("pick", 1, 3)},
    "pickupshortfromground": {"event": ("pick", 1, 3)},
    "sitdown": {"posture": "sitting"},
    "standup": {"posture": "standing"},
    "pickupfromobstacle": {"event": ("pick", 1, 4)},
    "placeonground": {"event": ("place", 1, 3)},
    "placeonobstacle": {"event": ("place", 1, 4)},
    "turnleft": {"turn": "left"},
    "turnright": {"turn": "right"},
}
ASCII = {WALL: "#", HEAVY: "H", LIGHT: "l", BOX: "B", EMPTY: ".", TALL: "T", SHORT: "s", BOTTLE: "b"}
ASCII_ROBOT = {"up": "^", "down": "v", "left": "<", "right": ">", None: "R"}
ASCII_STACK, ASCII_GOAL, ASCII_BOX_GOAL, ASCII_BOX_ON_GOAL, ASCII_PATH = "&", "G", "x", "*", "+"
ASCII_LEGEND = ("# wall  H heavy  l light  & light on heavy  B box  ^v<> robot (R: no heading)  "
                "G robot goal  x box goal  * box on its goal  + plan path")
ASCII_LEGEND_CONTAINERS = ("# wall  H heavy box  T tall container  s short container  b bottle  & bottle on a box or "
                           "container  ^v<> robot  G robot goal  x object goal  + plan path")

CELL = 32  # SVG pixels per cell
COLOURS = {WALL: "#3b3b3b", HEAVY: "#8c5a2b", LIGHT: "#e8b04a", BOX: "#c98b3c", EMPTY: "#ffffff",
           TALL: "#2a7f9e", SHORT: "#7fc6dc", BOTTLE: "#d64f8c",
           "grid": "#d0d0d0", "robot": "#1f5fbf", "goal": "#2e9d3a", "path": "#1f5fbf", "step": "#c0392b",
           "used": "#7b2cbf"}
STEP_COLOURS = {"push": "#c0392b", "pick": "#8e44ad", "place": "#16a085"}
# Stage badges cycle through these, so consecutive stages differ in colour.
STAGE_COLOURS = ("#c0392b", "#8e44ad", "#16a085", "#d35400", "#2c3e50", "#27ae60", "#b7950b", "#1f618d")
SCORE_LOW, SCORE_HIGH = (255, 247, 236), (179, 0, 0)  # white-orange to dark red


@dataclass
class Board:
    """A grid problem's initial state, goals and (optionally) a traced plan, ready to draw."""

    domain: str
    name: str
    n: int
    kinds: list  # per cell index: WALL | HEAVY | LIGHT | BOX | EMPTY (the bottom object)
    stacked: dict  # cell -> kind of the object on top of the bottom one
    objects_at: dict  # cell -> [object names], bottom first
    robot: int | None
    robot_name: str | None
    heading: str | None
    robot_goal: int | None
    box_goals: dict  # cell -> box name
    posture: str | None = None  # containers: standing | sitting
    path: list = field(default_factory=list)  # robot cells along the plan, start included
    events: list = field(default_factory=list)  # (plan step number, kind, object, from cell, to cell, stage)
    final_robot: int | None = None
    final_heading: str | None = None
    final_posture: str | None = None
    used: set = field(default_factory=set)  # objects named by the plan's steps

    def pos(self, cell: int) -> str:
        """Return the position object's name of a cell index."""
        return f"p{cell}"


def _cell_of(name: str, n: int) -> int:
    m = re.fullmatch(r"p(\d+)", name)
    if not m or int(m.group(1)) >= n * n:
        raise ToolError(f"position '{name}' is not p<row*n+col> of a {n}x{n} grid", BAD_INPUT)
    return int(m.group(1))


def board_of(task, steps=None) -> Board:
    """Return the board of a MazeNamo or SokoMindPlus task, with ``steps`` (plan lines) traced; ToolError else."""
    dom = task.domain.name.lower()
    if dom not in GRID_DOMAINS:
        raise ToolError(f"render draws grid domains ({', '.join(GRID_DOMAINS)}), not '{task.domain.name}'",
                        BAD_INPUT)
    positions = [o for o, t in task.objects.items() if t == "pos"]
    n = math.isqrt(len(positions))
    if n < 1 or n * n != len(positions):
        raise ToolError(f"{len(positions)} positions do not form a square grid", BAD_INPUT)
    facts: dict = {}
    for atom in task.init:
        facts.setdefault(atom[0], []).append(atom[1:])
    kind_of = {o[0]: kind for pred, kind in KIND_PREDICATES for o in facts.get(pred, [])}
    at = {o: _cell_of(p, n) for o, p in facts.get("oAt", [])}
    below = {top: under for top, under in facts.get("upon", [])}
    kinds, stacked, objects_at = [EMPTY] * (n * n), {}, {}
    for obj in sorted(at, key=lambda o: o in below):  # bottom objects first
        cell = at[obj]
        objects_at.setdefault(cell, []).append(obj)
        kind = kind_of.get(obj, WALL)
        if obj in below:
            stacked[cell] = kind
        else:
            kinds[cell] = kind
    robots = facts.get("rAt", [])
    robot_name, robot = (robots[0][0], _cell_of(robots[0][1], n)) if robots else (None, None)
    empty = {_cell_of(p[0], n) for p in facts.get("posEmpty", [])}
    for cell in range(n * n):  # SokoMindPlus: walls are cells nobody occupies and that are not empty
        if kinds[cell] == EMPTY and cell not in empty and cell not in objects_at and cell != robot:
            kinds[cell] = WALL
    heading = next((HEADING_PREDICATES[p] for p in HEADING_PREDICATES if facts.get(p)), None)
    robot_goal, box_goals = None, {}
    for atom in task.goal:
        if atom[0] == "rAt":
            robot_goal = _cell_of(atom[2], n)
        elif atom[0] == "oAt":
            box_goals[_cell_of(atom[2], n)] = atom[1]
        elif atom[0] == "upon" and atom[2] in at:
            box_goals[at[atom[2]]] = f"{atom[1]} on {atom[2]}"
    posture = next((p for p in ("standing", "sitting") if facts.get(p)), None)
    board = Board(dom, task.name, n, kinds, stacked, objects_at, robot, robot_name, heading, robot_goal,
                  box_goals, posture)
    if steps:
        _trace(board, task, steps)
    return board


def _trace(board: Board, task, steps) -> None:
    """Follow the plan: the robot's cells, its heading and posture, and the push/pick/place events with the
    stage each belongs to."""
    stage_of = {}
    if board.domain != "sokomindplus":
        for skill in plan_skills(list(steps)):
            stage_of.update({number: skill["stage"] for number in skill["steps"]})
    cell, heading, posture = board.robot, board.heading, board.posture
    board.path = [cell]
    for number, line in enumerate(steps, 1):
        words = line.strip("()").split()
        if not words:
            raise ToolError(f"empty plan step {number}", BAD_INPUT)
        args = [task.canonical(a) for a in words[1:]]
        unknown = [a for a in args if a not in task.objects]
        if unknown:
            raise ToolError(f"plan step {number} names unknown object '{unknown[0]}'", BAD_INPUT)
        board.used.update(args)
        m = ACTION_RE.match(words[0].lower())
        rule = TRACE.get(m.group(1) if m else words[0].lower())
        if rule is None:
            raise ToolError(f"plan step {number}: unknown action '{words[0]}' for {board.domain}", BAD_INPUT)
        try:
            if "turn" in rule and heading:
                heading = TURNS[rule["turn"]][heading]
            posture = rule.get("posture", posture)
            if "event" in rule:
                kind, obj, to = rule["event"]
                board.events.append((number, kind, args[obj], cell, _cell_of(args[to], board.n),
                                     stage_of.get(number, number)))
            if "robot" in rule:
                cell = _cell_of(args[rule["robot"]], board.n)
                board.path.append(cell)
        except IndexError:
            raise ToolError(f"plan step {number} has too few arguments: {line}", BAD_INPUT) from None
    board.final_robot, board.final_heading, board.final_posture = cell, heading, posture


# ---------------------------------------------------------------- ASCII


def ascii_chars(board: Board) -> list:
    """Return the grid as rows of one character per cell (see ASCII_LEGEND)."""
    rows = []
    on_path = set(board.path)
    for r in range(board.n):
        row = []
        for c in range(board.n):
            cell = r * board.n + c
            kind = board.kinds[cell]
            ch = ASCII_STACK if cell in board.stacked else ASCII[kind]
            if cell == board.robot:
                ch = ASCII_ROBOT[board.heading]
            elif cell == board.robot_goal:
                ch = ASCII_GOAL
            elif cell in board.box_goals:
                ch = ASCII_BOX_ON_GOAL if kind == BOX else ASCII_BOX_GOAL
            elif kind == EMPTY and cell in on_path:
                ch = ASCII_PATH
            row.append(ch)
        rows.append(row)
    return rows


def to_ascii(board: Board) -> str:
    """Return the grid (cells separated by spaces), a legend line, and the numbered plan steps if traced."""
    lines = [" ".join(row) for row in ascii_chars(board)]
    lines.append(ASCII_LEGEND_CONTAINERS if board.domain == "containers" else ASCII_LEGEND)
    if board.posture:
        lines.append(f"robot {board.posture}" + (f", {board.final_posture} at the end" if board.path else ""))
    if board.path:
        lines.append(f"plan: {len(board.path) - 1} moves, {len(board.events)} push/pick/place steps, "
                     f"{len({e[5] for e in board.events})} stages")
        for number, kind, obj, frm, to, stage in board.events:
            lines.append(f"  stage {stage:>2}, step {number:>3}: {kind} {obj} at {board.pos(to)} "
                         f"(robot at {board.pos(frm)})")
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------- SVG


def score_colour(value: float) -> str:
    """Return the hex colour of a score in [0, 1] on the white-to-red scale."""
    t = min(1.0, max(0.0, value))
    r, g, b = (round(lo + (hi - lo) * t) for lo, hi in zip(SCORE_LOW, SCORE_HIGH))
    return f"#{r:02x}{g:02x}{b:02x}"


def normalise_scores(scores: dict) -> dict:
    """Return scores mapped into [0, 1]: unchanged when already there, min-max scaled otherwise."""
    if not scores:
        return {}
    lo, hi = min(scores.values()), max(scores.values())
    if lo >= 0 and hi <= 1:
        return dict(scores)
    span = (hi - lo) or 1.0
    return {k: (v - lo) / span for k, v in scores.items()}


def _centre(board: Board, cell: int) -> tuple:
    r, c = divmod(cell, board.n)
    return c * CELL + CELL / 2, r * CELL + CELL / 2


def _title(text: str) -> str:
    return f"<title>{escape(text)}</title>"


def _robot_shape(board: Board, cell: int, heading, cls: str, opacity: float = 1.0) -> str:
    x, y = _centre(board, cell)
    k = CELL * 0.36
    if heading is None:
        return (f'<circle class="{cls}" cx="{x:g}" cy="{y:g}" r="{k:g}" fill="{COLOURS["robot"]}" '
                f'opacity="{opacity:g}"/>')
    tip = {"up": (0, -1), "down": (0, 1), "left": (-1, 0), "right": (1, 0)}[heading]
    px, py = -tip[1], tip[0]  # perpendicular
    pts = [(x + tip[0] * k, y + tip[1] * k), (x - tip[0] * k + px * k * 0.8, y - tip[1] * k + py * k * 0.8),
           (x - tip[0] * k - px * k * 0.8, y - tip[1] * k - py * k * 0.8)]
    points = " ".join(f"{a:.1f},{b:.1f}" for a, b in pts)
    return (f'<polygon class="{cls}" points="{points}" fill="{COLOURS["robot"]}" opacity="{opacity:g}">'
            f'{_title(f"{board.robot_name} facing {heading}")}</polygon>')


def to_svg(board: Board, scores: dict | None = None) -> str:
    """Return the board as a standalone SVG; with ``scores`` (object -> score) cells and objects are coloured."""
    n, size = board.n, board.n * CELL
    scored = normalise_scores(scores) if scores is not None else None
    legend_h = legend_height(board, scored is not None)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{size}" height="{size + legend_h}" '
           f'viewBox="0 0 {size} {size + legend_h}" font-family="sans-serif">',
           _title(f"{board.domain} {board.name}: {n}x{n}")]
    out.append('<g class="cells">')
    for cell in range(n * n):
        r, c = divmod(cell, n)
        fill = COLOURS[EMPTY] if scored is None else score_colour(scored.get(board.pos(cell), 0.0))
        tip = board.pos(cell) + (f": {scored.get(board.pos(cell), 0.0):.3f}" if scored is not None else "")
        out.append(f'<rect class="cell" x="{c * CELL}" y="{r * CELL}" width="{CELL}" height="{CELL}" '
                   f'fill="{fill}" stroke="{COLOURS["grid"]}">{_title(tip)}</rect>')
    out.append("</g>")
    out.append('<g class="objects">')
    for cell in range(n * n):
        for depth, obj in enumerate(board.objects_at.get(cell, [])):
            kind = board.kinds[cell] if depth == 0 else board.stacked[cell]
            out.append(_object_shape(board, cell, obj, kind, depth, scored))
        if board.kinds[cell] == WALL and cell not in board.objects_at:  # SokoMindPlus walls: no object
            r, c = divmod(cell, n)
            out.append(f'<rect class="wall" x="{c * CELL}" y="{r * CELL}" width="{CELL}" height="{CELL}" '
                       f'fill="{COLOURS[WALL]}"/>')
    out.append("</g>")
    out.extend(_goal_shapes(board))
    if board.path:
        out.extend(_plan_shapes(board))
    if board.robot is not None:
        out.append(_robot_shape(board, board.robot, board.heading, "robot"))
    out.append(_legend(board, size, scored is not None))
    out.append("</svg>")
    return "\n".join(out) + "\n"


def _object_shape(board: Board, cell: int, obj: str, kind: str, depth: int, scored) -> str:
    r, c = divmod(cell, board.n)
    inset = min(11, {WALL: 0, HEAVY: 3, LIGHT: 7, BOX: 4, TALL: 5, SHORT: 8, BOTTLE: 10}[kind] + depth * 5)
    if scored is not None:
        inset = max(inset, 4) + depth * 2  # leave the cell's own score colour visible around the object
    x, y, w = c * CELL + inset, r * CELL + inset, CELL - 2 * inset
    cls = {WALL: WALL, BOX: BOX}.get(kind, f"box {kind}")
    fill = COLOURS[kind] if scored is None else score_colour(scored.get(obj, 0.0))
    stroke = COLOURS[kind] if scored is not None else "#000000"
    width = 3 if scored is not None else (0 if kind == WALL else 1)
    if obj in board.used and scored is not None:
        cls, stroke, width = cls + " used", COLOURS["used"], 3
    tip = f"{obj} ({kind})" + (f": {scored.get(obj, 0.0):.3f}" if scored is not None else "")
    return (f'<rect class="{cls}" x="{x}" y="{y}" width="{w}" height="{w}" fill="{fill}" stroke="{stroke}" '
            f'stroke-width="{width}">{_title(tip)}</rect>')


def _goal_shapes(board: Board) -> list:
    shapes = []
    if board.robot_goal is not None:
        x, y = _centre(board, board.robot_goal)
        shapes.append(f'<circle class="goal" cx="{x:g}" cy="{y:g}" r="{CELL * 0.3:g}" fill="none" '
                      f'stroke="{COLOURS["goal"]}" stroke-width="3">{_title("goal: robot here")}</circle>')
    for cell, box in sorted(board.box_goals.items()):
        x, y = _centre(board, cell)
        d = CELL * 0.25
        shapes.append(f'<path class="goal" d="M{x - d:g},{y - d:g} L{x + d:g},{y + d:g} M{x + d:g},{y - d:g} '
                      f'L{x - d:g},{y + d:g}" stroke="{COLOURS["goal"]}" stroke-width="3">'
                      f'{_title(f"goal: {box} here")}</path>')
    return shapes


def _plan_shapes(board: Board) -> list:
    pts = " ".join(f"{x:g},{y:g}" for x, y in (_centre(board, c) for c in board.path))
    shapes = [f'<polyline class="path" points="{pts}" fill="none" stroke="{COLOURS["path"]}" '
              f'stroke-width="3" stroke-linejoin="round" stroke-linecap="round" opacity="0.6"/>']
    if board.final_robot is not None and board.final_robot != board.robot:
        shapes.append(_robot_shape(board, board.final_robot, board.final_heading, "robot-final", 0.45))
    staged = board.domain != "sokomindplus"
    for number, kind, obj, frm, to, stage in board.events:
        x, y = _centre(board, to)
        x0, y0 = _centre(board, frm)
        # the badge sits between the robot and the target cell, so steps on one cell stay apart
        bx, by = (x + x0) / 2, (y + y0) / 2
        colour = STAGE_COLOURS[(stage - 1) % len(STAGE_COLOURS)] if staged else STEP_COLOURS[kind]
        label = stage if staged else number
        shapes.append(f'<g class="step {kind}">{_title(f"stage {stage}, step {number}: {kind} {obj}")}'
                      f'<circle cx="{bx:g}" cy="{by:g}" r="8" fill="{colour}"/>'
                      f'<text x="{bx:g}" y="{by + 3.5:g}" font-size="10" text-anchor="middle" '
                      f'fill="#ffffff">{label}</text></g>')
    return shapes


def _legend(board: Board, top: int, scored: bool) -> str:
    parts = ["walls dark", "heavy brown", "light yellow", "goal green", "path blue",
             "numbers: stages in execution order (one object each)"]
    if board.domain == "containers":
        parts = ["walls dark", "heavy boxes brown", "tall containers blue", "short containers light blue",
                 "bottles pink", "goal green", "path blue", "numbers: stages in execution order",
                 f"robot {board.posture or 'standing'}"]
    if board.domain == "sokomindplus":
        parts = ["walls dark", "boxes", "box goals ×", "path blue", "push steps red"]
    if scored:
        parts = ["score: white 0 to red 1", "purple outline: used by the plan"]
    width = max(20, board.n * CELL // 6)  # characters per line at font-size 10
    lines, line = [], ""
    for part in parts:
        if line and len(line) + 3 + len(part) > width:
            lines.append(line)
            line = part
        else:
            line = f"{line} · {part}" if line else part
    lines.append(line)
    spans = "".join(f'<tspan x="4" dy="{0 if i == 0 else 12}">{escape(t)}</tspan>' for i, t in enumerate(lines))
    return f'<text class="legend" x="4" y="{top + 13}" font-size="10" fill="#333333">{spans}</text>'


def legend_height(board: Board, scored: bool) -> int:
    """Return the pixels below the grid that the legend needs."""
    return 8 + 12 * _legend(board, 0, scored).count("<tspan")


def scores_of(record: dict) -> dict:
    """Return object -> score of a scored graph record; a ToolError when it is not one."""
    objects, scores = record.get("objects"), record.get("scores")
    if not isinstance(objects, list) or not isinstance(scores, list):
        raise ToolError("scored record needs 'objects' and 'scores' lists (run score first)", BAD_INPUT)
    if len(objects) != len(scores):
        raise ToolError(f"scored record has {len(objects)} objects but {len(scores)} scores", BAD_INPUT)
    try:
        return {str(o): float(s) for o, s in zip(objects, scores)}
    except (TypeError, ValueError):
        raise ToolError("scored record has a non-numeric score", BAD_INPUT) from None

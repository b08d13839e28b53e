"""A plan of the grid domains (MazeNamo, containers) as the skills a robot executes, grouped into stages.

`plan_skills(steps)` reads plan steps (sas_plan lines) and returns the ordered skills: consecutive moves and
turns merge into one ``navigate`` (from a cell to a cell, ending with a heading); every push, pick, place, sit
and stand is one skill. A **stage** is what the paper's figures number and colour: the manipulation of one
object (its consecutive pushes, or its pick and place), with the navigation and posture changes that lead up to
it; the navigation after the last manipulation is a stage of its own. Positions stay PDDL names (p{row*n+col}).
"""

from __future__ import annotations

import re

from .exitcodes import BAD_INPUT, ToolError

ACTION_RE = re.compile(r"^(\w+?)when(up|down|left|right)$")  # a family and the heading it is for
TURNS = {"left": {"up": "left", "left": "down", "down": "right", "right": "up"},
         "right": {"up": "right", "right": "down", "down": "left", "left": "up"}}

# Action family -> (skill, object argument indices, robot cell before, robot cell after, object from, object to);
# indices into the step's arguments, None where the family has none.
FAMILIES = {
    "moveforward": ("navigate", (), 1, 2, None, None),
    "pushobstacle": ("push", (1,), 2, 3, 3, 4),
    "pushbox": ("push", (1,), 2, 3, 3, 4),
    "pickupfromground": ("pick", (1,), 2, 2, 3, None),
    "pickuptallfromground": ("pick", (1,), 2, 2, 3, None),
    "pickupshortfromground": ("pick", (1,), 2, 2, 3, None),
    "pickupfromobstacle": ("pick", (1, 2), 3, 3, 4, None),
    "placeonground": ("place", (1,), 2, 2, None, 3),
    "placeonobstacle": ("place", (1, 2), 3, 3, None, 4),
}
POSTURE = {"sitdown": "sit", "standup": "stand"}


def parse_step(line: str, number: int) -> tuple:
    """Return (family, heading or None, arguments) of one plan step; a ToolError for one we cannot read."""
    words = line.strip().strip("()").lower().split()
    if not words:
        raise ToolError(f"plan step {number} is empty", BAD_INPUT)
    m = ACTION_RE.match(words[0])
    family, heading = (m.group(1), m.group(2)) if m else (words[0], None)
    if family not in FAMILIES and family not in POSTURE and family not in ("turnleft", "turnright"):
        raise ToolError(f"plan step {number}: '{words[0]}' is not an action of MazeNamo or containers", BAD_INPUT)
    return family, heading, words[1:]


def plan_skills(steps: list, start: str | None = None) -> list:
    """Return the skills of plan ``steps`` (strings), in order, each a dict: skill, objects, from, to (cells:
    the robot's for navigate, the object's for push/pick/place, the robot's own for sit/stand), heading (the
    robot's at the end), steps (the plan step numbers it covers) and stage. ``start``: the robot's first cell,
    for the skills before its first move (None: unknown)."""
    skills, nav, cell = [], None, start
    for number, line in enumerate(steps, 1):
        family, heading, args = parse_step(line, number)
        try:
            if family in ("turnleft", "turnright"):
                if nav is None:
                    nav = {"skill": "navigate", "objects": [], "from": cell, "to": cell, "steps": []}
                nav["heading"] = TURNS[family[len("turn"):]][heading]
                nav["steps"].append(number)
                continue
            if family in POSTURE:
                nav = _flush(skills, nav)
                skills.append({"skill": POSTURE[family], "objects": [], "from": cell, "to": cell,
                               "steps": [number]})
                continue
            skill, objs, robot_from, robot_to, obj_from, obj_to = FAMILIES[family]
            if skill == "navigate":
                if nav is None:
                    nav = {"skill": "navigate", "objects": [], "from": args[robot_from], "steps": []}
                nav["from"] = nav["from"] or args[robot_from]
                nav["to"] = cell = args[robot_to]
                nav["heading"] = heading
                nav["steps"].append(number)
                continue
            nav = _flush(skills, nav)
            skills.append({"skill": skill, "objects": [args[i] for i in objs],
                           "from": args[obj_from] if obj_from is not None else None,
                           "to": args[obj_to] if obj_to is not None else None,
                           "robot_from": args[robot_from], "robot_to": args[robot_to], "heading": heading,
                           "steps": [number]})
            cell = args[robot_to]
        except IndexError:
            raise ToolError(f"plan step {number} has too few arguments: {line.strip()}", BAD_INPUT) from None
    _flush(skills, nav)
    _number_stages(skills)
    return skills


def _flush(skills: list, nav):
    if nav is not None:
        skills.append(nav)
    return None


def _number_stages(skills: list) -> None:
    """Set each skill's stage: a new stage begins with the first manipulation of another object than the last
    stage's, and the skills before a manipulation belong to its stage."""
    stage, current, pending = 0, None, []
    for skill in skills:
        if skill["skill"] in ("push", "pick", "place"):
            obj = skill["objects"][0]
            if obj != current or stage == 0:
                stage, current = stage + 1, obj
            for waiting in pending:
                waiting["stage"] = stage
            pending = []
            skill["stage"] = stage
        else:
            pending.append(skill)
    for waiting in pending:  # the way to the goal after the last manipulation
        waiting["stage"] = stage + 1 if stage else 1

"""Read what `expand` and `plan3r` plan: a scored graph record (JSON line) or a plain PDDL problem.

Of a record only ``problem``, ``domain``, ``objects``, ``scores`` and ``goal_objects`` are used
(plus ``scoring_time`` when present); the task itself is re-read from the problem path, or parsed from the
record's ``problem_text`` when `pddl2graph` read the problem from stdin.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass

from .exitcodes import BAD_INPUT, ToolError
from .pddl_task import Task, load_task, task_of_text


@dataclass
class Scored:
    """A task with its object scores (None for a plain problem) and the record's scoring time."""

    task: Task
    scores: dict | None
    scoring_time: float | None = None
    record: dict | None = None


def is_record(text: str) -> bool:
    """Return True when the input looks like a JSON record rather than PDDL."""
    return text.lstrip().startswith("{")


def from_text(text: str, where: str, domain=None, require_scores: bool = False) -> Scored:
    """Return the scored task of an input text (a record, or PDDL when ``require_scores`` is False)."""
    if not is_record(text):
        if require_scores:
            raise ToolError(f"{where} is not a scored graph record (run pddl2graph | score first)", BAD_INPUT)
        return Scored(task_of_text(text, where, domain), None)
    lines = [ln for ln in text.splitlines() if ln.strip()]
    if len(lines) != 1:
        raise ToolError(f"{where}: expected one record, got {len(lines)} lines", BAD_INPUT)
    try:
        rec = json.loads(lines[0])
    except json.JSONDecodeError as err:
        raise ToolError(f"{where} is not JSON: {err.msg}", BAD_INPUT) from None
    return from_record(rec, domain, require_scores)


def from_record(rec: dict, domain=None, require_scores: bool = False) -> Scored:
    """Return the scored task of a graph record; a ToolError for a malformed or score-less one."""
    if not isinstance(rec, dict) or not isinstance(rec.get("problem"), str) or not rec["problem"]:
        raise ToolError('record has no "problem" field naming a file', BAD_INPUT)
    text = rec.get("problem_text")
    if isinstance(text, str) and text.strip():
        task = task_of_text(text, rec["problem"], domain or rec.get("domain"))
    else:
        task = load_task(rec["problem"], domain or rec.get("domain"))
    if "scores" not in rec:
        if require_scores:
            raise ToolError("record has no scores: run it through 'score' first", BAD_INPUT)
        return Scored(task, None, None, rec)
    objects, scores = rec.get("objects"), rec["scores"]
    if not isinstance(objects, list) or not isinstance(scores, list) or len(objects) != len(scores):
        raise ToolError('record "objects" and "scores" must be lists of the same length', BAD_INPUT)
    out = {}
    for name, p in zip(objects, scores):
        if not isinstance(p, (int, float)) or isinstance(p, bool) or not math.isfinite(p):
            raise ToolError(f"record score of {name} is not a number: {p!r}", BAD_INPUT)
        canon = task.canonical(str(name))
        if canon not in task.objects:
            raise ToolError(f"record object {name} is not in {task.path}", BAD_INPUT)
        out[canon] = float(p)
    timing = rec.get("scoring_time", rec.get("score_time"))
    return Scored(task, out, float(timing) if isinstance(timing, (int, float)) else None, rec)

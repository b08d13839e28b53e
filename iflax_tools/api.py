"""The toolchain as a library: what `pddl2graph | score | plan3r` does, as Python calls on the same code.

    from iflax_tools import api

    task = api.load("problem.pddl")                 # the domain found as the tools find it (or domain=PATH)
    scores = api.score(task)                        # the shipped model of the task's domain (or model=PATH)
    report = api.plan(task, scores, budget=30)      # iflax by default; method="lama" | "ploi" | "flax"
    report["status"], report["plan"]                # the plan report plan3r writes, as a dict

Errors are `ToolError` (its ``code`` is the tool's exit code, `exitcodes.EXIT_CODES` says what it means).
Every plan a report calls solved was validated by VAL on the full, original problem.
"""

from __future__ import annotations

from pathlib import Path

from . import model_file
from .exitcodes import MODEL_ERROR, ToolError
from .graph import task_to_graph
from .inference import score_records
from .pddl_task import Task, load_task
from .methods import METHODS, Settings
from .pipeline import run

__all__ = ["load", "graph", "score", "plan", "METHODS", "Task", "ToolError"]


def load(problem, domain=None) -> Task:
    """Return the task of a problem file (a path; ``domain``: its domain file, else found as the tools do)."""
    return load_task(str(problem), str(domain) if domain is not None else None)


def graph(task: Task) -> dict:
    """Return the task's relational graph record (what `pddl2graph` writes for it)."""
    return task_to_graph(task)


def default_model(task: Task) -> Path:
    """Return the shipped model file of the task's domain (it may not exist for a domain without one)."""
    return model_file.default_path(task.domain.name)


def score(task: Task, model=None) -> dict:
    """Return object -> score in [0, 1] for every object of the task, by ``model`` (a model file; default: the
    shipped model of its domain), as `score` computes them (numpy, no torch)."""
    path = Path(model) if model is not None else default_model(task)
    if not path.is_file():
        raise ToolError(f"no model file {path} (give model=PATH)", MODEL_ERROR)
    loaded = model_file.read(path)
    records, _ = model_file.inputs_for(loaded, [graph(task)], str(task.path))
    (values,) = score_records(loaded, records)
    return {task.canonical(name): float(v) for name, v in zip(records[0]["objects"], values)}


def plan(task: Task, scores: dict | None = None, method: str = "iflax", budget: float = 60.0, **settings) -> dict:
    """Return the plan report of planning ``task`` by ``method`` within ``budget`` seconds, as `plan3r` writes it
    (status, stage, plan, objects, calls, times); without ``scores`` the full problem is planned with lama.
    ``settings`` are the other fields of `pipeline.Settings` (t1_share, early_relax, call_cap, mode, rule, ...)."""
    if method not in METHODS:
        raise ToolError(f"unknown method '{method}' (one of {', '.join(METHODS)})")
    return run(task, scores, Settings(method=method, budget=budget, **settings))

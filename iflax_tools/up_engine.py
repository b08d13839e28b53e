"""A unified-planning engine that plans through the toolchain: `OneshotPlanner(name="iflax")`.

    import unified_planning.shortcuts as up
    from iflax_tools import up_engine

    up_engine.register()                                   # adds "iflax" to the environment's engine factory
    with up.OneshotPlanner(name="iflax", params={"model": "m.npz", "domain": "mazenamo"}) as planner:
        result = planner.solve(problem)

The problem is written as PDDL (unified-planning's own writer), planned by `pddl2graph | score | plan3r` (the
tools, as a user runs them) and the plan read back. Parameters: ``domain`` names the iflax domain whose model,
rules and vocabulary the problem uses (its PDDL domain is renamed to it; unified-planning calls it
"<problem name>-domain"); ``model`` is a model file (default: the shipped model of ``domain``); without either,
or when ``method`` is "lama", the full problem is planned with lama-first. ``budget`` is seconds (the solve
call's ``timeout`` overrides it). Every plan returned was validated by VAL on the full problem.
Needs the `up` extra (unified-planning).
"""

from __future__ import annotations

import re
import shlex
import sys
from pathlib import Path

import unified_planning as up
from unified_planning.engines import PlanGenerationResultStatus as Status
from unified_planning.engines.pddl_planner import PDDLPlanner
from unified_planning.model import ProblemKind

from .exitcodes import TIMEOUT, UNSOLVABLE, UNSOLVED
from . import model_file

NAME = "iflax"


def register(environment=None) -> None:
    """Add the "iflax" engine to ``environment``'s factory (default: the global one); returns None."""
    factory = (environment or up.environment.get_environment()).factory
    if NAME not in factory.engines:
        factory.add_engine(NAME, __name__, "IflaxEngine")


def _tool(name: str) -> str:
    return f"{shlex.quote(sys.executable)} -m iflax_tools.tools {name}"


class IflaxEngine(PDDLPlanner):
    """iFlax (or PLOI, Flax, LAMA) on a unified-planning problem, through the toolchain's own tools."""

    def __init__(self, model: str | None = None, domain: str | None = None, method: str = "iflax",
                 budget: float = 60.0):
        PDDLPlanner.__init__(self, needs_requirements=True)
        self._domain, self._method, self._budget = domain, method, float(budget)
        default = model_file.default_path(domain) if domain else None
        self._model = model or (str(default) if default is not None and default.is_file() else None)

    @property
    def name(self) -> str:
        return NAME

    def _get_cmd(self, domain_filename: str, problem_filename: str, plan_filename: str) -> list:
        if self._domain:
            _rename_domain(domain_filename, problem_filename, self._domain)
        q = shlex.quote
        budget = self._budget
        plan3r = f"{_tool('plan3r')} --domain {q(domain_filename)} --budget {budget:g} -o {q(plan_filename)}"
        if self._model is None or self._method == "lama":
            script = f"{plan3r} --method lama {q(problem_filename)}"
        else:
            script = (f"{_tool('pddl2graph')} --domain {q(domain_filename)} {q(problem_filename)} | "
                      f"{_tool('score')} -m {q(self._model)} | {plan3r} --method {q(self._method)}")
        return ["bash", "-o", "pipefail", "-c", script]

    def _result_status(self, problem, plan, retval: int, log_messages=None) -> Status:
        if plan is not None and retval == 0:
            return Status.SOLVED_SATISFICING
        if retval == UNSOLVABLE:
            return Status.UNSOLVABLE_PROVEN
        return Status.UNSOLVABLE_INCOMPLETELY if retval in (UNSOLVED, TIMEOUT) else Status.INTERNAL_ERROR

    @staticmethod
    def supported_kind() -> ProblemKind:
        """Return what the tools' PDDL reader and Fast Downward both take: typed STRIPS with negative
        preconditions and equality."""
        kind = ProblemKind(version=2)
        kind.set_problem_class("ACTION_BASED")
        kind.set_typing("FLAT_TYPING")
        kind.set_typing("HIERARCHICAL_TYPING")
        kind.set_conditions_kind("NEGATIVE_CONDITIONS")
        kind.set_conditions_kind("EQUALITIES")
        kind.set_quality_metrics("PLAN_LENGTH")
        return kind

    @staticmethod
    def supports(problem_kind: ProblemKind) -> bool:
        return problem_kind <= IflaxEngine.supported_kind()

    @staticmethod
    def satisfies(optimality_guarantee) -> bool:
        return optimality_guarantee == up.engines.OptimalityGuarantee.SATISFICING


def _rename_domain(domain_file: str, problem_file: str, name: str) -> None:
    """Give the written domain the iflax domain's name, in the domain file and in the problem's (:domain ...)."""
    for path, keyword in ((domain_file, "domain"), (problem_file, ":domain")):
        text = Path(path).read_text()
        renamed = re.sub(rf"\(\s*{keyword}\s+[^\s()]+\s*\)", f"({keyword} {name})", text, count=1, flags=re.IGNORECASE)
        Path(path).write_text(renamed)

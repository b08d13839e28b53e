"""Fast Downward's vocabulary as data, and the reading of what it printed: exit codes, aliases, results, plans.

Both engines (`planner`'s driver, `warm_engine`) and the validator share these; nothing here starts a process.
"""

from __future__ import annotations

import functools
import importlib
import importlib.util
import re
import sys
from dataclasses import asdict, dataclass, field
from pathlib import Path

from .exitcodes import ToolError
from .files import package_file

SOLVED, UNSOLVABLE, TIMEOUT, MEMOUT, ERROR = "solved", "unsolvable", "timeout", "memout", "error"

# Fast Downward driver exit code -> our status (driver/returncodes.py). 11 and 12 both mean
# "this task has no plan" for us: lama-first prunes nothing that makes it incomplete here.
FD_STATUS = {
    0: SOLVED, 1: SOLVED, 2: SOLVED, 3: SOLVED,
    10: UNSOLVABLE, 11: UNSOLVABLE, 12: UNSOLVABLE,
    20: MEMOUT, 21: TIMEOUT, 22: MEMOUT, 23: TIMEOUT, 24: MEMOUT,
}  # 30-37 and anything else: ERROR

ALIAS = "lama-first"
# Refuters: complete searches that cost microseconds per state, run beside the configuration on the same SAS task
# (a sub-task's state space is often small enough to exhaust before lama-first's heuristics have looked at it):
# name -> (search, when it starts: once the main search has run this many times the call's grounding time, and at
# least this many seconds, and the niceness it runs at above the call's). A late one leaves the second core alone on
# the calls whose search is short, which are most; one that waits half a second never starts on the calls of a
# budget under a second; a niced one takes only the CPU that the searches beside it leave (3R runs three).
REFUTERS = {"blind": ("astar(blind())", 0.0, 0.0, 0), "blind-late": ("astar(blind())", 1.0, 0.0, 0),
            "blind-0.5s": ("astar(blind())", 0.0, 0.5, 0), "blind-0.5s-niced": ("astar(blind())", 0.0, 0.5, 10)}
REFUTER_MEMORY_MB = 2048  # the refuter's own memory limit: running out of it ends the refuter, not the call


def fast_downward_driver() -> str:
    """Return the path of the bundled fast-downward.py, located without importing up_fast_downward."""
    return package_file("up_fast_downward", "downward/fast-downward.py", "Fast Downward", "driver")


@functools.lru_cache(maxsize=None)
def driver_aliases() -> dict:
    """Return the installed driver's alias table: alias name -> tuple of search arguments."""
    driver_dir = Path(fast_downward_driver()).parent / "driver"
    name = "iflax_fd_driver"  # a private name: the driver package calls itself plain `driver`
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, driver_dir / "__init__.py",
                                                      submodule_search_locations=[str(driver_dir)])
        sys.modules[name] = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(sys.modules[name])
    return {k: tuple(v) for k, v in importlib.import_module(f"{name}.aliases").ALIASES.items()}


@dataclass(frozen=True)
class Configuration:
    """What Fast Downward runs: a driver alias (lama-first unless told), or a search configuration of one's own
    (``search``, e.g. "astar(lmcut())"), and options for the translator (``translate``)."""

    alias: str = ALIAS
    search: str | None = None
    translate: tuple = ()
    refute: str | None = None  # a cheap complete search run beside it (REFUTERS), which ends a call only by
    # proving the task unsolvable or by a plan; None: none


    def search_args(self) -> tuple:
        """Return the search binary's arguments: the alias's from the driver's table, or --search SEARCH."""
        return ("--search", self.search) if self.search else driver_aliases()[self.alias]

    def driver_args(self, domain: str, problem: str) -> list:
        """Return the same configuration, with the input files, as arguments of the fast-downward.py driver."""
        out = ([] if self.search else ["--alias", self.alias]) + [domain, problem]
        out += ["--translate-options", *self.translate] if self.translate else []
        return out + (["--search-options", "--search", self.search] if self.search else [])

    def describe(self) -> dict:
        """Return the configuration as report fields: alias (None with a search of one's own), search,
        translate_options."""
        return {"alias": None if self.search else self.alias, "search": self.search,
                "translate_options": list(self.translate)}


def check_alias(alias: str) -> str:
    """Return ``alias`` when the installed driver has it; a ToolError naming the ones it has otherwise."""
    known = driver_aliases()
    if alias not in known:
        raise ToolError(f"unknown planner configuration '{alias}' (the installed Fast Downward has: "
                        f"{', '.join(sorted(known))})")
    return alias


# The per-call time split and grounded size that every report's planner calls carry.
SPLIT = ("translate_time", "search_time", "atoms", "variables", "facts", "operators", "grounder")
# The translator's own log lines for the grounded size (the driver prints all four; the warm engine's child
# reads the SAS task's sizes directly and only the atoms from its log).
SIZE_PATTERNS = {"atoms": r"(\d+) relevant atoms", "variables": r"Translator variables: (\d+)",
                 "facts": r"Translator facts: (\d+)", "operators": r"Translator operators: (\d+)"}


def grounded_size(log: str) -> dict:
    """Return the grounded size that a translator log states (field -> int; absent lines give no entry)."""
    out = {}
    for key, pattern in SIZE_PATTERNS.items():
        value = number(pattern, log)
        if value is not None:
            out[key] = value
    return out


@dataclass
class PlanResult:
    """What one planner call did: status, plan lines and search statistics."""

    status: str
    plan: list = field(default_factory=list)  # ["(action arg ...)", ...], lower-case as FD writes them
    evaluated: int | None = None
    expanded: int | None = None
    wall_time: float = 0.0
    translate_time: float | None = None
    search_time: float | None = None
    fd_exit_code: int | None = None
    message: str = ""
    # for unsolvable: "reachability" (relaxed exploration), "translator", "grounder", "unchanged" (the same ground
    # task as the last call, which had no plan), a refuter's ("blind search") or None (search)
    proof: str | None = None
    engine: str = ""
    cost: str | None = None  # the plan file's own trailer, e.g. "; cost = 12 (general cost)"
    # The grounded size: the translator's relevant atoms, and the SAS task's variables, facts and operators.
    atoms: int | None = None
    variables: int | None = None
    facts: int | None = None
    operators: int | None = None
    grounder: str | None = None  # who wrote the SAS task: "translator" (FD's) or "iflax" (`grounder`)

    @property
    def solved(self) -> bool:
        """Return True when a plan was found."""
        return self.status == SOLVED

    def split(self) -> dict:
        """Return where the call's time went and what it grounded (`SPLIT`'s fields; None where not reached)."""
        return {k: getattr(self, k) for k in SPLIT}

    def to_json(self) -> dict:
        """Return the result as plain JSON types."""
        return asdict(self)


def number(pattern: str, text: str, cast=int):
    """Return the last match of ``pattern``'s group in ``text`` as ``cast`` (None when there is none)."""
    found = re.findall(pattern, text)
    return cast(found[-1]) if found else None


def result_from_output(code: int, out: str, plan_file: str, wall: float, translate_time=None,
                       size: dict | None = None) -> PlanResult:
    """Return the PlanResult of a finished FD run (driver or search binary): status, plan, statistics;
    ``size`` is the grounded size when the output does not state it (the search binary's)."""
    status = FD_STATUS.get(code, ERROR)
    steps, cost = best_plan(plan_file) if status == SOLVED else (None, None)
    if status == SOLVED and steps is None:
        status = ERROR
    message = ""
    if status == ERROR:
        tail = [ln for ln in out.strip().splitlines() if ln.strip()][-3:]
        message = f"Fast Downward exit code {code}: " + " | ".join(tail)[:300]
    return PlanResult(
        status,
        steps or [],
        cost=cost,
        evaluated=number(r"Evaluated (\d+) state", out),
        expanded=number(r"Expanded (\d+) state", out),
        wall_time=wall,
        translate_time=translate_time,
        search_time=number(r"Search time: ([\d.]+)s", out, float),
        fd_exit_code=code,
        message=message,
        **{**grounded_size(out), **(size or {})},
    )


def best_plan(plan_file: str) -> tuple:
    """Return (action lines, cost trailer) of the plan FD wrote to ``plan_file``, or for an anytime configuration
    (lama, seq-sat-*) of its last and best numbered one ``plan_file.N``; (None, None) when it wrote none."""
    path = Path(plan_file)
    if not path.is_file():
        numbered = [p for p in path.parent.glob(path.name + ".*") if p.suffix[1:].isdigit()]
        if not numbered:
            return None, None
        path = max(numbered, key=lambda p: int(p.suffix[1:]))
    lines = [ln.strip() for ln in path.read_text().splitlines()]
    costs = [ln for ln in lines if ln.startswith("; cost =")]
    return [ln for ln in lines if ln.startswith("(")], (costs[-1] if costs else None)


def stopped_at_deadline(plan_file: str, wall: float, time_limit: float, **fields) -> PlanResult:
    """Return the result of a run killed at its deadline: timeout, or solved when an anytime configuration had
    written a plan by then (its last one)."""
    steps, cost = best_plan(plan_file)
    if steps is None:
        return PlanResult(TIMEOUT, wall_time=wall, message=f"killed at the {time_limit:g} s deadline", **fields)
    return PlanResult(SOLVED, steps, cost=cost, wall_time=wall,
                      message="stopped at the deadline: the anytime search's last plan", **fields)


def format_plan(steps: list, cost: str | None = None) -> str:
    """Return a plan in Fast Downward's sas_plan format, with FD's own cost trailer ``cost`` when given (a task
    with action costs: "; cost = N (general cost)"), else the unit-cost one."""
    return "".join(f"{s}\n" for s in steps) + (cost or f"; cost = {len(steps)} (unit cost)") + "\n"


def parse_plan(text: str) -> list:
    """Return the action lines of a sas_plan text (comments and blank lines dropped)."""
    steps = []
    for line in text.splitlines():
        line = line.split(";", 1)[0].strip()
        if line:
            if not (line.startswith("(") and line.endswith(")")):
                raise ToolError(f"malformed plan line: {line[:80]}")
            steps.append(" ".join(line.split()).lower())
    return steps

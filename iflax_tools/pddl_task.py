"""PDDL tasks: load a domain and problem, restrict a task to an object subset, write canonical PDDL.

This layer knows nothing of the planner, torch or click. Atoms are plain tuples
``(predicate, arg1, ...)`` with names as written in the files.
"""

from __future__ import annotations

import os
import re
import threading
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from .exitcodes import BAD_INPUT, DOMAIN_NOT_FOUND, ToolError

Atom = tuple  # (predicate, *object names)

PACKAGE_ROOT = Path(__file__).resolve().parent.parent
DOMAINS_DIR = Path(os.environ.get("IFLAX_DOMAINS", PACKAGE_ROOT / "domains"))

# Published benchmark names that our domain folders answer to.
DOMAIN_ALIASES = {"difficultlogistics": "logisticsplus"}

_DOMAIN_NAME_RE = re.compile(r"\(\s*:domain\s+([^\s()]+)\s*\)", re.IGNORECASE)


@dataclass(frozen=True)
class Domain:
    """What the rest of the toolchain needs of a domain file: its vocabulary, not its actions."""

    name: str
    path: str
    types: tuple  # declared type names, sorted; ("object",) for an untyped domain
    predicates: dict  # name -> arity, in file order
    constants: dict  # name -> type

    @property
    def typed(self) -> bool:
        """Return True when the domain declares types."""
        return self.types != ("object",)


@dataclass(frozen=True)
class Task:
    """A grounded problem over a domain: objects with types, init atoms and goal atoms."""

    domain: Domain
    name: str
    objects: dict  # name -> type, in problem order
    init: frozenset  # of Atom
    goal: tuple  # of Atom, a conjunction
    path: str = ""
    _lower: dict = field(default=None, compare=False, repr=False)

    def goal_objects(self) -> set:
        """Return the problem objects named in the goal (constants excluded)."""
        return {a for atom in self.goal for a in atom[1:] if a in self.objects}

    def canonical(self, name: str) -> str:
        """Return the object's name as the problem spells it, matching case-insensitively (FD lowercases)."""
        if name in self.objects:
            return name
        lower = self._lower
        if lower is None:
            lower = {o.lower(): o for o in self.objects}
            object.__setattr__(self, "_lower", lower)
        return lower.get(name.lower(), name)

    def restrict(self, keep) -> "Task":
        """Return the sub-task with objects ``keep`` plus the goal objects, and the init atoms over them."""
        kept = {self.canonical(o) for o in keep} | self.goal_objects()
        allowed = kept | set(self.domain.constants)
        objects = {o: t for o, t in self.objects.items() if o in kept}
        init = frozenset(a for a in self.init if all(x in allowed for x in a[1:]))
        return Task(self.domain, self.name, objects, init, self.goal, self.path)

    def replace(self, objects=None, init=None) -> "Task":
        """Return a copy with new objects and/or init atoms (the goal stays)."""
        return Task(
            self.domain,
            self.name,
            dict(self.objects if objects is None else objects),
            frozenset(self.init if init is None else init),
            self.goal,
            self.path,
        )

    def to_pddl(self) -> str:
        """Return the problem as canonical PDDL: objects grouped by type, atoms sorted naturally."""
        lines = [f"(define (problem {self.name})", f"  (:domain {self.domain.name})", "  (:objects"]
        by_type: dict = {}
        for obj, typ in self.objects.items():
            by_type.setdefault(typ, []).append(obj)
        for typ in sorted(by_type):
            names = " ".join(sorted(by_type[typ], key=natural_key))
            lines.append(f"    {names} - {typ}" if self.domain.typed else f"    {names}")
        lines.append("  )")
        lines.append("  (:init")
        lines.extend(f"    {format_atom(a)}" for a in sorted(self.init, key=atom_key))
        lines.append("  )")
        goal = " ".join(format_atom(a) for a in sorted(self.goal, key=atom_key))
        lines.append(f"  (:goal (and {goal}))")
        lines.append(")")
        return "\n".join(lines) + "\n"


def natural_key(name: str) -> tuple:
    """Return a sort key that orders p2 before p10."""
    return tuple(int(t) if t.isdigit() else t for t in re.split(r"(\d+)", name))


def atom_key(atom: Atom) -> tuple:
    """Return a natural sort key for an atom."""
    return tuple(natural_key(x) for x in atom)


def format_atom(atom: Atom) -> str:
    """Return ``(pred a b)`` for an atom tuple."""
    return "(" + " ".join(atom) + ")"


def _parse_error(what: str, path: str, err: Exception) -> ToolError:
    first = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
    return ToolError(f"malformed {what} {path}: {first[:200]}", BAD_INPUT)


@lru_cache(maxsize=32)
def _load_domain_cached(path: str, mtime: float) -> Domain:
    from pddl import parse_domain  # imported lazily: it builds a lark parser

    try:
        d = parse_domain(path)
    except Exception as err:  # the parser raises lark and pddl errors of many kinds
        raise _parse_error("domain", path, err) from None
    types = tuple(sorted(str(t) for t in d.types)) or ("object",)
    predicates = {str(p.name): p.arity for p in d.predicates}
    constants = {str(c.name): _type_of(c) for c in d.constants}
    return Domain(str(d.name), path, types, predicates, constants)


def load_domain(path) -> Domain:
    """Return the parsed domain at ``path``; a ToolError when it is missing or malformed."""
    path = str(path)
    if not os.path.isfile(path):
        raise ToolError(f"domain file not found: {path}", DOMAIN_NOT_FOUND)
    return _load_domain_cached(os.path.abspath(path), os.path.getmtime(path))


def _type_of(term) -> str:
    tags = sorted(str(t) for t in term.type_tags)
    return tags[0] if tags else "object"


def _goal_atoms(goal, path: str) -> tuple:
    from pddl.logic.base import And
    from pddl.logic.predicates import Predicate

    parts = goal.operands if isinstance(goal, And) else (goal,)
    atoms = []
    for part in parts:
        if not isinstance(part, Predicate):
            raise ToolError(f"unsupported goal in {path}: only conjunctions of atoms", BAD_INPUT)
        atoms.append((str(part.name),) + tuple(str(t.name) for t in part.terms))
    return tuple(atoms)


def domain_name_of(problem_text: str) -> str:
    """Return the name in the problem's ``(:domain name)``; a ToolError when absent."""
    m = _DOMAIN_NAME_RE.search(problem_text)
    if not m:
        raise ToolError("malformed problem: no (:domain ...) declaration", BAD_INPUT)
    return m.group(1)


def domains_dir_for(name: str) -> Path:
    """Return ``domains/<name>/`` for a domain name or one of its published aliases."""
    return DOMAINS_DIR / DOMAIN_ALIASES.get(name.lower(), name.lower())


def find_domain(problem_path, problem_text: str, domain=None) -> str:
    """Return the domain file for a problem: ``domain`` if given, else domains/<name>/, else beside it."""
    if domain:
        if not os.path.isfile(domain):
            raise ToolError(f"domain file not found: {domain}", DOMAIN_NOT_FOUND)
        return str(domain)
    name = domain_name_of(problem_text)
    shipped = domains_dir_for(name) / "domain.pddl"
    if shipped.is_file():
        return str(shipped)
    if problem_path and problem_path != "-":
        beside = Path(problem_path).resolve().parent / "domain.pddl"
        if beside.is_file():
            return str(beside)
    raise ToolError(
        f"unknown domain '{name}': no {shipped} and no domain.pddl beside the problem; pass --domain",
        DOMAIN_NOT_FOUND,
    )


# Building the pddl problem parser compiles a lark grammar (~40 ms, as long as parsing a 10x10 maze): one per
# thread, not one per problem. Per thread because its transformer holds state during a parse; between parses
# that state is only the last problem's objects, replaced by the next problem's (:objects ...).
_parsers = threading.local()


def _problem_parser():
    parser = getattr(_parsers, "problem", None)
    if parser is None:
        from pddl.parser.problem import ProblemParser

        parser = _parsers.problem = ProblemParser()
    return parser


def parse_task(problem_text: str, domain: Domain, path: str = "<stdin>") -> Task:
    """Return the task that ``problem_text`` states over ``domain``; a ToolError when malformed."""
    if not problem_text.strip():
        raise ToolError(f"empty problem: {path}", BAD_INPUT)
    try:
        p = _problem_parser()(problem_text)
    except Exception as err:
        raise _parse_error("problem", path, err) from None
    if str(p.domain_name).lower() != domain.name.lower():
        raise ToolError(
            f"problem {path} is for domain '{p.domain_name}', not '{domain.name}'", DOMAIN_NOT_FOUND
        )
    objects = {str(o.name): _type_of(o) for o in sorted(p.objects, key=lambda o: natural_key(str(o.name)))}
    init = frozenset((str(a.name),) + tuple(str(t.name) for t in a.terms) for a in p.init)
    return Task(domain, str(p.name), objects, init, _goal_atoms(p.goal, path), path)


def read_text(path) -> str:
    """Return a file's text, or stdin's for ``-``; a ToolError when unreadable."""
    import sys

    if str(path) == "-":
        return sys.stdin.read()
    try:
        return Path(path).read_text()
    except OSError as err:
        raise ToolError(f"cannot read {path}: {err.strerror}", BAD_INPUT) from None


def load_task(problem_path, domain=None) -> Task:
    """Return the task of a problem file (``-`` for stdin), finding its domain as `find_domain` does."""
    text = read_text(problem_path)
    if not text.strip():
        raise ToolError(f"empty problem: {'stdin' if str(problem_path) == '-' else problem_path}", BAD_INPUT)
    dom = load_domain(find_domain(str(problem_path), text, domain))
    path = str(problem_path) if str(problem_path) == "-" else os.path.abspath(problem_path)
    return parse_task(text, dom, path)

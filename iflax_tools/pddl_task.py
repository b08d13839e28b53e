"""PDDL tasks: load a domain and problem, restrict a task to an object subset, write canonical PDDL.

This layer knows nothing of the planner, torch or click. Atoms are plain tuples
``(predicate, arg1, ...)``: predicates as written in the files, arguments as their objects are declared
(PDDL names ignore case). Files are read by a small s-expression reader of our own, not a PDDL library
(importing one and building its parser cost more than the parse); of a domain it reads the vocabulary
and skips the actions.
"""

from __future__ import annotations

import os
import re
from collections import defaultdict
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from .exitcodes import BAD_INPUT, DOMAIN_NOT_FOUND, ToolError
from .files import shipped_dir

Atom = tuple  # (predicate, *object names)

DOMAINS_DIR = Path(os.environ.get("IFLAX_DOMAINS", shipped_dir("domains")))

_DOMAIN_NAME_RE = re.compile(r"\(\s*:domain\s+([^\s()]+)\s*\)", re.IGNORECASE)
_DEFINE_DOMAIN_RE = re.compile(r"\(\s*define\s*\(\s*domain\s+([^\s()]+)\s*\)", re.IGNORECASE)
_COMMENT_RE = re.compile(r";[^\n]*")  # a domain folder answers to the name its domain.pddl defines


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
    """A grounded problem over a domain: objects with types, init atoms and goal atoms, and what Fast Downward
    reads beyond them, carried through restriction and writing: numeric init values (action costs'
    ``(= (total-cost) 0)``), negative goal literals and the ``:metric``."""

    domain: Domain
    name: str
    objects: dict  # name -> type, in problem order
    init: frozenset  # of Atom
    goal: tuple  # of Atom, a conjunction (with negative_goal)
    path: str = ""
    numeric: tuple = ()  # ((function, *args), value text), e.g. (("total-cost",), "0")
    negative_goal: tuple = ()  # of Atom: goal literals (not atom)
    metric: tuple | None = None  # the :metric section as nested lists, e.g. ("minimize", ("total-cost",))
    _lower: dict = field(default=None, compare=False, repr=False)
    _by_object: dict = field(default=None, compare=False, repr=False)  # first object argument -> its init atoms

    def goal_objects(self) -> set:
        """Return the problem objects named in the goal, negative literals too (constants excluded)."""
        return {a for atom in (*self.goal, *self.negative_goal) for a in atom[1:] if a in self.objects}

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
        by_object = self._atoms_by_object()
        # an atom over kept objects only is filed under one of them (or under None: no object argument); where
        # those are most of the init, one pass over it is quicker
        filed = [by_object.get(o, ()) for o in (*kept, None)]
        candidates = (a for atoms in filed for a in atoms) if 2 * sum(map(len, filed)) < len(self.init) else self.init
        init = frozenset(a for a in candidates if all(x in allowed for x in a[1:]))
        return self.replace(objects, init)

    def _atoms_by_object(self) -> dict:
        by_object = self._by_object
        if by_object is None:
            by_object, objects = defaultdict(list), self.objects
            for atom in self.init:
                if len(atom) > 1 and atom[1] in objects:  # the common case, without a generator
                    by_object[atom[1]].append(atom)
                else:
                    by_object[next((x for x in atom[2:] if x in objects), None)].append(atom)
            object.__setattr__(self, "_by_object", by_object)
        return by_object

    def replace(self, objects=None, init=None) -> "Task":
        """Return a copy with new objects and/or init atoms (the goal stays; numeric values over objects no
        longer in the task are dropped with them)."""
        objects = dict(self.objects if objects is None else objects)
        allowed = set(objects) | set(self.domain.constants)
        numeric = tuple(n for n in self.numeric if all(x in allowed for x in n[0][1:]))
        return Task(self.domain, self.name, objects, frozenset(self.init if init is None else init), self.goal,
                    self.path, numeric, self.negative_goal, self.metric)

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
        lines.extend(f"    (= {format_atom(f)} {value})" for f, value in self.numeric)
        lines.append("  )")
        goal = [format_atom(a) for a in sorted(self.goal, key=atom_key)]
        goal += [f"(not {format_atom(a)})" for a in sorted(self.negative_goal, key=atom_key)]
        lines.append(f"  (:goal (and {' '.join(goal)}))")
        if self.metric is not None:
            lines.append(f"  (:metric {' '.join(map(_text, self.metric))})")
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


_COMMENT_RE = re.compile(r";[^\n]*")  # a domain folder answers to the name its domain.pddl defines
# A list with no list inside (most of a problem: its init atoms) is read in one match; else a parenthesis or a word.
_TOKEN_RE = re.compile(r"(\([^()]*\))|([()])|([^\s();]+)")
_NAME_RE = re.compile(r"[A-Za-z][-_A-Za-z0-9]*\Z")
_NAMES_RE = re.compile(r"[A-Za-z][-_A-Za-z0-9]*(?: [A-Za-z][-_A-Za-z0-9]*)*\Z")
_VARIABLE_RE = re.compile(r"\?[A-Za-z][-_A-Za-z0-9]*\Z")
# Heads of goal formulas other than ``and``: words, not predicates, so the goal is not a conjunction of atoms.
_LOGIC_WORDS = {"not", "or", "imply", "exists", "forall", "when", "either", "oneof"}
_DOMAIN_SECTIONS = {":requirements", ":types", ":constants", ":predicates", ":functions", ":action", ":derived"}
_PROBLEM_SECTIONS = {":domain", ":requirements", ":objects", ":init", ":goal", ":metric"}
_IGNORED_SECTIONS = {":requirements", ":functions", ":action", ":derived"}
_NUMBER_RE = re.compile(r"-?\d+(\.\d+)?$")


def _parse_error(what: str, path: str, reason: str) -> ToolError:
    """Return the BAD_INPUT error for a malformed ``what`` (domain or problem) at ``path``."""
    return ToolError(f"malformed {what} {path}: {reason[:200]}", BAD_INPUT)


def _text(form) -> str:
    """Return a form (nested lists or tuples of atoms) as PDDL text."""
    return form if isinstance(form, str) else "(" + " ".join(map(_text, form)) + ")"


def _frozen(form):
    """Return a form with its lists as tuples (hashable, for a frozen Task)."""
    return form if isinstance(form, str) else tuple(map(_frozen, form))


def _show(form) -> str:
    """Return a form as PDDL text for an error message, cut to 60 characters."""
    text = _text(form)
    return text if len(text) <= 60 else text[:57] + "..."


def _read_form(text: str, what: str, path: str) -> list:
    """Return the one top-level form of ``text`` as nested lists of atoms, ``;`` comments dropped."""
    stack = [[]]
    for flat, paren, word in _TOKEN_RE.findall(_COMMENT_RE.sub("", text)):
        if flat:
            stack[-1].append(flat[1:-1].split())
        elif paren == "(":
            stack.append([])
        elif paren:
            if len(stack) == 1:
                raise _parse_error(what, path, "unbalanced parentheses: a ')' closes nothing")
            done = stack.pop()
            stack[-1].append(done)
        else:
            stack[-1].append(word)
    if len(stack) > 1:
        raise _parse_error(what, path, f"unbalanced parentheses: {len(stack) - 1} '(' never closed")
    forms = stack[0]
    if len(forms) != 1 or not isinstance(forms[0], list):
        raise _parse_error(what, path, "expected one (define ...) form and nothing else")
    return forms[0]


def _head(form):
    """Return a list form's first atom lowercased (keywords are case-insensitive); None for anything else."""
    return form[0].lower() if isinstance(form, list) and form and isinstance(form[0], str) else None


def _name(token, what: str, path: str, role: str, pattern=_NAME_RE) -> str:
    """Return ``token`` when it is a name (or, with ``_VARIABLE_RE``, a ``?variable``), as written."""
    if not isinstance(token, str) or not pattern.match(token):
        raise _parse_error(what, path, f"{role} '{_show(token)}' is not a name")
    return token


def _define(form: list, kind: str, known: set | None, path: str) -> tuple:
    """Return the name in ``(define (KIND name) ...)`` and its sections, keyword -> body (ignored ones dropped);
    ``known`` None takes any section (the planner reads them)."""
    if _head(form) != "define" or len(form) < 2 or _head(form[1]) != kind or len(form[1]) != 2:
        raise _parse_error(kind, path, f"expected (define ({kind} NAME) ...)")
    name = _name(form[1][1], kind, path, f"{kind} name")
    sections: dict = {}
    for section in form[2:]:
        key = _head(section)
        if known is not None and key not in known:
            raise _parse_error(kind, path, f"unknown section '{_show(section)}'")
        if key in sections:
            raise _parse_error(kind, path, f"repeated section ({key} ...)")
        if key not in _IGNORED_SECTIONS:
            sections[key] = section[1:]
    return name, sections


def _type_tag(token, what: str, path: str) -> str:
    """Return the type after a ``-``: the name, or the first sorted tag of ``(either t ...)``."""
    if _head(token) == "either" and len(token) > 1:
        return sorted(_name(t, what, path, "type") for t in token[1:])[0]
    return _name(token, what, path, "type")


def _typed_list(items: list, what: str, path: str, role: str, pattern=_NAME_RE) -> list:
    """Return ``[(name, type), ...]`` for ``a b - t c``; names left untyped get "object"."""
    pairs, pending = [], []
    tokens = iter(items)
    for token in tokens:
        if token != "-":
            pending.append(_name(token, what, path, role, pattern))
            continue
        if not pending:
            raise _parse_error(what, path, f"'-' with no {role} before it")
        tag = next(tokens, None)
        if tag is None:
            raise _parse_error(what, path, f"'-' with no type after it in the {role}s")
        typ = _type_tag(tag, what, path)
        pairs.extend((n, typ) for n in pending)
        pending = []
    return pairs + [(n, "object") for n in pending]


def _unique(pairs: list, what: str, path: str, role: str) -> dict:
    """Return the pairs as a dict, in order; a ToolError when two names differ at most by case."""
    seen = set()
    for name, _ in pairs:
        if name.lower() in seen:
            raise _parse_error(what, path, f"duplicate {role} {name!r}")
        seen.add(name.lower())
    return dict(pairs)


def _predicate(form, path: str) -> tuple:
    """Return ``(name, arity)`` for a skeleton ``(name ?x ?y - t ...)``."""
    if not isinstance(form, list) or not form:
        raise _parse_error("domain", path, f"predicate '{_show(form)}' is not (name ?var ...)")
    name = _name(form[0], "domain", path, "predicate")
    return name, len(_typed_list(form[1:], "domain", path, "parameter", _VARIABLE_RE))


def _parse_domain(text: str, path: str) -> Domain:
    """Return the domain that ``text`` (the file at ``path``) declares; a ToolError when malformed."""
    name, sections = _define(_read_form(text, "domain", path), "domain", _DOMAIN_SECTIONS, path)
    types = _typed_list(sections.get(":types", []), "domain", path, "type")
    constants = _typed_list(sections.get(":constants", []), "domain", path, "constant")
    predicates = [_predicate(form, path) for form in sections.get(":predicates", [])]
    return Domain(
        name,
        path,
        tuple(sorted(_unique(types, "domain", path, "type"))) or ("object",),
        _unique(predicates, "domain", path, "predicate"),
        _unique(constants, "domain", path, "constant"),
    )


@lru_cache(maxsize=32)
def _load_domain_cached(path: str, mtime: float) -> Domain:
    """Return the parsed domain file at absolute ``path`` (``mtime`` keys the cache)."""
    return _parse_domain(read_text(path), path)


def load_domain(path) -> Domain:
    """Return the parsed domain at ``path``; a ToolError when it is missing or malformed."""
    path = str(path)
    if not os.path.isfile(path):
        raise ToolError(f"domain file not found: {path}", DOMAIN_NOT_FOUND)
    return _load_domain_cached(os.path.abspath(path), os.path.getmtime(path))


def domain_name_of(problem_text: str) -> str:
    """Return the name in the problem's ``(:domain name)``; a ToolError when absent."""
    m = _DOMAIN_NAME_RE.search(problem_text)
    if not m:
        raise ToolError("malformed problem: no (:domain ...) declaration", BAD_INPUT)
    return m.group(1)


def domains_dir_for(name: str) -> Path:
    """Return ``domains/<name>/`` for a domain name, else the folder of domains/ whose domain.pddl defines that
    domain (LogisticsPlus's file keeps the published name difficultlogistics; a user's domains/<folder>/ may hold
    any name), else ``domains/<name>/`` (which then does not exist)."""
    direct = DOMAINS_DIR / name.lower()
    if direct.is_dir():
        return direct
    return _defined_in(DOMAINS_DIR, name.lower()) or direct


@lru_cache(maxsize=None)
def _defined_in(domains_dir: Path, name: str) -> Path | None:
    for path in sorted(domains_dir.glob("*/domain.pddl")):
        head = path.read_text(errors="replace")[:4000]
        m = _DEFINE_DOMAIN_RE.search(_COMMENT_RE.sub("", head))
        if m and m.group(1).lower() == name:
            return path.parent
    return None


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


def _names_text(form) -> str | None:
    """Return a form's names joined by spaces when it is a non-empty list of names (one match), else None."""
    if isinstance(form, list) and form:
        try:
            text = " ".join(form)
        except TypeError:  # a nested form
            return None
        if _NAMES_RE.match(text):
            return text
    return None


def _names_only(form) -> bool:
    """Return whether a form is a non-empty list of names."""
    return _names_text(form) is not None


def _atom(form, path: str, role: str) -> Atom:
    """Return ``(pred a b)`` as the tuple of its names; a ToolError when it is not a list of names."""
    if not _names_only(form):
        raise _parse_error("problem", path, f"{role} '{_show(form)}' is not an atom (a list of names)")
    return tuple(form)


def _declared(atom: Atom, spelling: dict) -> Atom:
    """Return the atom with each argument spelled as its object or constant is declared (names ignore case)."""
    return (atom[0], *[spelling.get(a.lower(), a) for a in atom[1:]])


def _conjuncts(goal, path: str):
    """Yield (positive?, atom) for the literals of a goal conjunction, nested ``and`` flattened; a ToolError
    naming any other formula (the pruned pipeline restricts conjunctions of literals only)."""
    head = _head(goal)
    if head == "and":
        for part in goal[1:]:
            yield from _conjuncts(part, path)
    elif head == "not" and len(goal) == 2 and _head(goal[1]) not in _LOGIC_WORDS | {"and"}:
        yield False, _atom(goal[1], path, "negative goal atom")
    elif not isinstance(goal, list) or not goal:
        raise _parse_error("problem", path, f"goal '{_show(goal)}' is not a formula")
    elif head is None or head in _LOGIC_WORDS or not _NAME_RE.match(goal[0]):
        construct = goal[0] if head is None else head
        raise ToolError(f"{path}: the goal uses '{construct}' ({_show(goal)}): the pruned pipeline reads "
                        "conjunctions of literals; plan this problem whole with `plan`", BAD_INPUT)
    else:
        yield True, _atom(goal, path, "goal atom")


def _plain_atoms(forms: list, spelling: dict) -> tuple:
    """Return (the atoms of the :init entries that are lists of names, declared spelling; the other entries),
    the common case read with one match an entry (a large problem has tens of thousands)."""
    atoms, others = [], []
    lower_case = all(k == v for k, v in spelling.items())  # every name declared in lower case
    for form in forms:
        text = _names_text(form)
        if text is not None and form[0].lower() != "not":  # ("=" is no name)
            atoms.append(tuple(form) if lower_case and text.islower() else _declared(form, spelling))
        else:
            others.append(form)
    return atoms, others


def _init_fact(form, path: str, spelling: dict):
    """Return ('atom', Atom) or ('numeric', ((function, *args), value)) for one :init entry."""
    head = _head(form)
    if head == "=" and len(form) == 3 and isinstance(form[2], str) and _NUMBER_RE.match(form[2]):
        return "numeric", (_declared(_atom(form[1], path, "numeric fluent"), spelling), form[2])
    timed = head == "at" and len(form) == 3 and isinstance(form[1], str) and _NUMBER_RE.match(form[1])
    if head in ("=", "not") or timed:
        raise ToolError(f"{path}: the init uses '{_show(form)}': the pruned pipeline reads atoms and numeric "
                        "values (= (f ...) N); plan this problem whole with `plan`", BAD_INPUT)
    return "atom", _declared(_atom(form, path, "init atom"), spelling)


def _section(sections: dict, key: str, path: str) -> list:
    """Return the body of a required problem section; a ToolError when the problem lacks it."""
    if key not in sections:
        raise _parse_error("problem", path, f"no ({key} ...) section")
    return sections[key]


def _check_domain(sections: dict, domain: Domain, path: str) -> None:
    """Raise a ToolError unless the problem's ``(:domain name)`` names ``domain`` (ignoring case)."""
    declared = _section(sections, ":domain", path)
    if len(declared) != 1:
        raise _parse_error("problem", path, "(:domain ...) takes one name")
    name = _name(declared[0], "problem", path, "domain name")
    if name.lower() != domain.name.lower():
        raise ToolError(f"problem {path} is for domain '{name}', not '{domain.name}'", DOMAIN_NOT_FOUND)


def parse_task(problem_text: str, domain: Domain, path: str = "<stdin>") -> Task:
    """Return the task that ``problem_text`` states over ``domain``; a ToolError when malformed."""
    if not problem_text.strip():
        raise ToolError(f"empty problem: {path}", BAD_INPUT)
    name, sections = _define(_read_form(problem_text, "problem", path), "problem", _PROBLEM_SECTIONS, path)
    _check_domain(sections, domain, path)
    pairs = _typed_list(sections.get(":objects", []), "problem", path, "object")
    objects = _unique(sorted(pairs, key=lambda pair: natural_key(pair[0])), "problem", path, "object")
    spelling = {n.lower(): n for n in (*domain.constants, *objects)}
    atoms, others = _plain_atoms(_section(sections, ":init", path), spelling)
    facts = [_init_fact(f, path, spelling) for f in others]
    init = frozenset(atoms + [value for kind, value in facts if kind == "atom"])
    numeric = tuple(value for kind, value in facts if kind == "numeric")
    formulas = _section(sections, ":goal", path)
    if len(formulas) != 1:
        raise _parse_error("problem", path, f"(:goal ...) takes one formula, got {len(formulas)}")
    literals = [(positive, _declared(a, spelling)) for positive, a in _conjuncts(formulas[0], path)]
    goal = tuple(dict.fromkeys(a for positive, a in literals if positive))
    negative = tuple(dict.fromkeys(a for positive, a in literals if not positive))
    metric = _frozen(sections[":metric"]) if ":metric" in sections else None
    return Task(domain, name, objects, init, goal, path, numeric, negative, metric)


def read_text(path) -> str:
    """Return a file's text, or stdin's for ``-``; a ToolError when unreadable."""
    import sys

    if str(path) == "-":
        return sys.stdin.read()
    try:
        return Path(path).read_text()
    except OSError as err:
        raise ToolError(f"cannot read {path}: {err.strerror}", BAD_INPUT) from None


@dataclass(frozen=True)
class Source:
    """A problem as Fast Downward and VAL take it, untouched: its path ("-" for stdin), text and domain file."""

    path: str
    text: str
    domain_path: str

    def for_planner(self):
        """Return what the planner and VAL read: the file's path, or the text itself when it came on stdin."""
        return self.path if self.path != "-" else self.text


def problem_source(problem_path, domain=None) -> Source:
    """Return a problem file as it is, with its domain found as `find_domain` does: only its outline (one
    ``(define (problem NAME) ...)`` form with a ``(:domain NAME)``) is read here; the rest is the planner's to
    read, so every construct Fast Downward accepts passes. A ToolError (BAD_INPUT) for an empty or unbalanced one."""
    text = read_text(problem_path)
    path = "-" if str(problem_path) == "-" else os.path.abspath(problem_path)
    if not text.strip():
        raise ToolError(f"empty problem: {'stdin' if path == '-' else path}", BAD_INPUT)
    _, sections = _define(_read_form(text, "problem", path), "problem", None, path)
    _section(sections, ":domain", path)
    return Source(path, text, find_domain(path, text, domain))


def task_of_text(text: str, path: str, domain=None) -> Task:
    """Return the task that a problem's text states, its domain found as `find_domain` does for ``path``."""
    return parse_task(text, load_domain(find_domain(path, text, domain)), path)


def load_task(problem_path, domain=None) -> Task:
    """Return the task of a problem file (``-`` for stdin), finding its domain as `find_domain` does."""
    text = read_text(problem_path)
    if not text.strip():
        raise ToolError(f"empty problem: {'stdin' if str(problem_path) == '-' else problem_path}", BAD_INPUT)
    path = str(problem_path) if str(problem_path) == "-" else os.path.abspath(problem_path)
    return task_of_text(text, path, domain)

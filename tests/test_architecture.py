"""docs/ARCHITECTURE.md's layer table, held against the code's own imports."""

import ast
import re

from conftest import ROOT

PACKAGE = ROOT / "iflax_tools"
NOT_MODULES = {"__init__", "__version__", "tools.__init__", "tools.__main__"}


def _layers() -> list:
    """Return the layer table's rows in order: (layer name, module names such as 'planner' or 'tools.*')."""
    rows = []
    for line in (ROOT / "docs" / "ARCHITECTURE.md").read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        names = re.findall(r"`([\w/*]+)\.py`", cells[1]) if line.startswith("|") and len(cells) > 1 else []
        if names:
            rows.append((cells[0], {n.replace("/", ".") for n in names}))
    return rows


def _row(module: str, layers: list) -> int:
    for i, (_, modules) in enumerate(layers):
        if module in modules or (module.startswith("tools.") and "tools.*" in modules):
            return i
    raise AssertionError(f"{module} is in no row of docs/ARCHITECTURE.md's layer table")


def _modules(package) -> dict:
    """Return module name ('planner', 'tools.plan3r') -> the package modules it imports."""
    out = {}
    for path in package.rglob("*.py"):
        name = ".".join(path.relative_to(package).with_suffix("").parts)
        here, deps = name.split(".")[:-1], set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.level:
                base = here[: len(here) - node.level + 1]
                names = [node.module] if node.module else [a.name for a in node.names]
                deps.update(".".join([*base, n.split(".")[0]]) for n in names)
        out[name] = deps - NOT_MODULES
    return {m: deps for m, deps in out.items() if m not in NOT_MODULES}


def upward_arrows(package, layers) -> list:
    """Return 'module -> dependency' for every import of a module in a lower row than its own."""
    return [f"{m} -> {d}" for m, deps in sorted(_modules(package).items()) for d in sorted(deps)
            if _row(d, layers) > _row(m, layers)]


def test_every_module_is_in_one_layer_and_no_import_runs_back_up():
    layers = _layers()
    assert [name for name, _ in layers] == ["base", "PDDL", "planner", "tasks as data", "model", "pipeline",
                                            "batches", "tools"]
    listed = [m for _, modules in layers for m in modules]
    assert len(listed) == len(set(listed)), "a module is in two rows"
    assert set(listed) - {"tools.*"} <= set(_modules(PACKAGE)), "the table names a module that does not exist"
    assert upward_arrows(PACKAGE, layers) == []


def test_an_import_that_runs_back_up_is_found(tmp_path):
    (tmp_path / "planner.py").write_text("from . import files\n")
    (tmp_path / "files.py").write_text("from .planner import plan\n")
    assert upward_arrows(tmp_path, _layers()) == ["files -> planner"]

"""The package's layering: imports point down only, and no module is over 700 lines.

Every module of ``pendulab`` belongs to one layer (see ``pendulab/__init__.py``).
A module may import from its own layer or from layers below it; the
subpackages of different physical systems never import each other; and the
import graph has no cycles. The imports are read from the source with
:mod:`ast`, so the test sees function-level imports too (but not those under
``if TYPE_CHECKING:``, which never run).
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "pendulab"

#: Layer of each top-level module or subpackage, bottom first.
LAYERS = {
    # generic building blocks
    "data": 0,
    "signals": 0,
    "second_order": 0,
    "metrics": 0,
    "delay": 0,
    "controllers": 0,
    "sensors": 0,
    "plotting": 0,
    "display": 0,
    "notation": 0,
    "published": 0,
    "environment": 0,
    "_lazy": 0,
    # generic methods
    "identification": 1,
    "simulation": 1,
    "fractional": 1,
    "design": 1,
    # one subpackage per physical system
    "servo_pendulum": 2,
    "cartpole": 2,
    # the book as coursework: handouts, the errata page; and the command line
    "handouts": 3,
    "errata": 3,
    "cli": 3,
    "__main__": 3,
}
SYSTEMS = {"servo_pendulum", "cartpole"}


def _modules() -> dict[str, Path]:
    modules = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
        if parts[-1] == "__init__":
            parts = parts[:-1]
        modules[".".join(parts)] = path
    return modules


def _imports(name: str, path: Path) -> set[str]:
    """The ``pendulab`` modules that ``name`` imports, as absolute names."""
    is_package = path.name == "__init__.py"
    package = name if is_package else name.rsplit(".", 1)[0]
    found = set()
    tree = ast.parse(path.read_text())
    # Imports under "if TYPE_CHECKING:" serve annotations only and never run.
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and getattr(node.test, "id", None) == "TYPE_CHECKING":
            node.body = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.split(".")[0] == "pendulab")
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            if module.split(".")[0] != "pendulab":
                continue
            # "from . import x" imports the submodule x; "from .m import f" the module m.
            submodules = {f"{module}.{a.name}" for a in node.names} & set(MODULES)
            found.update(submodules or {module})
    return {m for m in found if m != name}


MODULES = _modules()
GRAPH = {name: _imports(name, path) for name, path in MODULES.items()}


def _unit(module: str) -> str | None:
    """The top-level module or subpackage ``x`` of ``pendulab.x.y``; None for the root."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else None


def test_every_module_has_a_layer():
    units = {_unit(m) for m in MODULES} - {None}
    assert units <= set(LAYERS), f"modules without a layer: {sorted(units - set(LAYERS))}"


@pytest.mark.parametrize("name", sorted(MODULES))
def test_imports_point_down(name):
    source = _unit(name)
    if source is None:
        # The package root imports nothing from its modules (importing pendulab stays cheap).
        assert not GRAPH[name], f"pendulab/__init__.py imports {sorted(GRAPH[name])}"
        return
    for target in GRAPH[name]:
        unit = _unit(target)
        if unit is None or unit == source:
            continue
        assert LAYERS[unit] <= LAYERS[source], (
            f"{name} (layer {LAYERS[source]}) imports {target} (layer {LAYERS[unit]})"
        )
        assert not (unit in SYSTEMS and source in SYSTEMS), (
            f"{name} imports another system: {target}"
        )


def test_no_import_cycles():
    state: dict[str, int] = {}

    def visit(node, trail):
        state[node] = 1
        for nxt in GRAPH.get(node, ()):
            if nxt not in GRAPH:
                continue
            if state.get(nxt) == 1:
                cycle = trail[trail.index(nxt) :] + [nxt] if nxt in trail else [node, nxt]
                pytest.fail("import cycle: " + " -> ".join(cycle))
            if state.get(nxt) is None:
                visit(nxt, trail + [nxt])
        state[node] = 2

    for name in GRAPH:
        if state.get(name) is None:
            visit(name, [name])


def test_the_checker_sees_an_upward_import(tmp_path):
    """The rule above must be able to fail: an upward import in a scratch module is caught."""
    scratch = tmp_path / "signals.py"
    scratch.write_text("from .servo_pendulum import models\nfrom . import cli\n")
    found = _imports("pendulab.signals", scratch)
    assert {"pendulab.servo_pendulum.models", "pendulab.cli"} <= found
    assert any(LAYERS[_unit(t)] > LAYERS["signals"] for t in found)


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_module_is_over_700_lines(name):
    lines = MODULES[name].read_text().count("\n")
    assert lines <= 700, f"{MODULES[name]} has {lines} lines"

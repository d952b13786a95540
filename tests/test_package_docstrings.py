"""Every public function and method of pendulab has a numpydoc docstring with its sections.

Public means listed in a module's ``__all__`` (and defined there), plus the
public methods of public classes. A function that takes arguments needs a
``Parameters`` section, one that returns something a ``Returns`` section, and
a class with fields an ``Attributes`` or ``Parameters`` section. Properties
are attributes and need only a summary line. ``ruff``'s pydocstyle rules
check the formatting; this test checks that the sections exist.
"""

from __future__ import annotations

import dataclasses
import importlib
import inspect
import pkgutil

import pytest

import pendulab


def _public_objects():
    for info in pkgutil.walk_packages(pendulab.__path__, "pendulab."):
        if info.name.endswith("__main__"):
            continue
        module = importlib.import_module(info.name)
        for name in getattr(module, "__all__", []):
            obj = getattr(module, name)
            if getattr(obj, "__module__", None) != module.__name__:
                continue  # re-exported or a constant
            if inspect.isfunction(obj):
                yield f"{module.__name__}.{name}", obj
            elif inspect.isclass(obj):
                yield f"{module.__name__}.{name}", obj
                for attr, member in vars(obj).items():
                    if attr.startswith("_") or not inspect.isfunction(member):
                        continue
                    yield f"{module.__name__}.{name}.{attr}", member


OBJECTS = dict(_public_objects())


def _needs_parameters(function) -> bool:
    signature = inspect.signature(function)
    return any(
        p.name not in ("self", "cls") and p.kind not in (p.VAR_POSITIONAL,)
        for p in signature.parameters.values()
    )


def _returns_something(function) -> bool:
    annotation = inspect.signature(function).return_annotation
    return annotation not in (None, "None", inspect.Signature.empty)


def _section(doc: str, title: str) -> bool:
    lines = [line.strip() for line in doc.splitlines()]
    return any(a == title and set(b) == {"-"} for a, b in zip(lines, lines[1:], strict=False))


def test_there_are_public_objects():
    assert len(OBJECTS) > 100


@pytest.mark.parametrize("name", sorted(OBJECTS))
def test_numpydoc_sections(name):
    obj = OBJECTS[name]
    doc = inspect.getdoc(obj) or ""
    assert doc.strip(), f"{name} has no docstring"
    if inspect.isclass(obj):
        if dataclasses.is_dataclass(obj) and dataclasses.fields(obj):
            assert _section(doc, "Attributes") or _section(doc, "Parameters"), (
                f"{name}: no Attributes section"
            )
        return
    if _needs_parameters(obj):
        assert _section(doc, "Parameters"), f"{name}: no Parameters section"
    if _returns_something(obj):
        assert _section(doc, "Returns") or _section(doc, "Yields"), f"{name}: no Returns section"

"""Names of a package loaded from its submodules on first use (PEP 562), as ``lazy_loader`` does.

A package that lists where each public name lives imports nothing at import time; the first
``package.name`` imports the one submodule that defines it. The command line relies on it: one
cart-pole run does not import sympy, pandas or the other subpackages.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable, Iterable, Mapping

__all__ = ["attach"]


def attach(
    package: str,
    sources: Mapping[str, str],
    submodules: Iterable[str] = (),
    public: Iterable[str] = (),
) -> tuple[Callable[[str], object], Callable[[], list[str]]]:
    """The ``__getattr__`` and ``__dir__`` of a package whose names load on first use.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    sources : mapping of str to str
        ``name -> submodule`` (relative to the package) that defines it.
    submodules : iterable of str
        Submodules that are public names of the package themselves.
    public : iterable of str
        The package's ``__all__``, listed by ``dir()``.

    Returns
    -------
    __getattr__ : callable
        Imports the submodule that defines a name on its first access (and keeps the value in
        the package); an unknown name raises :class:`AttributeError`.
    __dir__ : callable
        The package's names, loaded or not.
    """
    sources = dict(sources)
    submodules = frozenset(submodules)
    names = frozenset(public) | set(sources) | submodules

    def __getattr__(name: str) -> object:
        if name in submodules:
            return importlib.import_module(f"{package}.{name}")
        if name in sources:
            value = getattr(importlib.import_module(f"{package}.{sources[name]}"), name)
            setattr(sys.modules[package], name, value)
            return value
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def __dir__() -> list[str]:
        return sorted(set(vars(sys.modules[package])) | names)

    return __getattr__, __dir__

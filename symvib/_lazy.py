"""Names of a package loaded on first use (PEP 562 ``__getattr__``).

``symvib``, :mod:`symvib.checking` and :mod:`symvib.exercises` keep their heavy
modules (matplotlib, the checker's worker, the exercise templates) out of
``import symvib``: each lists where its names live and gets its module-level
``__getattr__`` and ``__dir__`` from :func:`lazy`.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable, Iterable, Mapping

__all__ = ["lazy"]


def lazy(package: str, homes: Mapping[str, str], names: Iterable[str],
         modules: Iterable[str] = ()) -> tuple[Callable, Callable]:
    """Return the ``__getattr__`` and ``__dir__`` of the package named ``package``.

    A name of ``homes`` is read from the submodule ``homes[name]`` on first use
    and kept in the package; a name of ``modules`` is that submodule itself;
    ``__dir__`` lists the package's names and ``names`` (its ``__all__``).

    Examples
    --------
    >>> import symvib.checking
    >>> symvib.checking.check.__module__
    'symvib.checking.checker'
    >>> symvib.checking.nope
    Traceback (most recent call last):
    ...
    AttributeError: module 'symvib.checking' has no attribute 'nope'
    """
    namespace = sys.modules[package].__dict__
    homes, names, modules = dict(homes), tuple(names), frozenset(modules)

    def __getattr__(name: str):
        if name in modules:
            return importlib.import_module(f".{name}", package)
        if name in homes:
            value = getattr(importlib.import_module(f".{homes[name]}", package), name)
            namespace[name] = value
            return value
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def __dir__():
        return sorted(set(namespace) | set(names))

    return __getattr__, __dir__

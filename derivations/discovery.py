"""Discovery of the modules of a subpackage: catalog chapters, model contexts, example reproductions.

A new chapter is one module dropped into :mod:`hapticsym.derivations.catalog` (and its model into
:mod:`hapticsym.derivations.models`); nothing lists modules by hand.  Modules whose name starts with
an underscore are helpers, not members.
"""

from __future__ import annotations

import importlib
import pkgutil
import re
from types import ModuleType

__all__ = ["submodule_names", "import_submodules"]


def _natural_key(name: str) -> tuple:
    """``ch2 < ch10``: digit runs compare as numbers."""
    return tuple(int(t) if t.isdigit() else t for t in re.split(r"(\d+)", name))


def submodule_names(package: str, *, exclude: tuple[str, ...] = ()) -> list[str]:
    """List the public modules of ``package`` (dotted name), in natural order (``ch2`` before ``ch10``).

    Parameters
    ----------
    package : str
        Dotted name of an importable package, e.g. ``"hapticsym.derivations.catalog"``.
    exclude : tuple of str, optional
        Module names (without the package prefix) to leave out.

    Returns
    -------
    list of str
        Fully qualified module names.

    Examples
    --------
    >>> submodule_names("hapticsym.derivations.catalog")[:2]
    ['hapticsym.derivations.catalog.ch2', 'hapticsym.derivations.catalog.ch3']
    """
    pkg = importlib.import_module(package)
    names = [m.name for m in pkgutil.iter_modules(pkg.__path__)
             if not m.name.startswith("_") and m.name not in exclude]
    return [f"{package}.{n}" for n in sorted(names, key=_natural_key)]


def import_submodules(package: str, *, exclude: tuple[str, ...] = ()) -> list[ModuleType]:
    """Import every public module of ``package`` (see :func:`submodule_names`) and return them.

    Parameters
    ----------
    package : str
        Dotted name of an importable package.
    exclude : tuple of str, optional
        Module names (without the package prefix) to leave out.

    Returns
    -------
    list of module
        The imported modules, in natural order.
    """
    return [importlib.import_module(n) for n in submodule_names(package, exclude=exclude)]

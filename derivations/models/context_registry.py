"""Registry of model contexts by name; each model module registers its builder.

Builders run on first use only (``get_context``), so importing the package does
no derivation work.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache

from hapticsym.derivations.discovery import import_submodules
from hapticsym.derivations.errors import RegistryError
from hapticsym.derivations.models.context import Context

__all__ = ["register_context", "get_context", "context_names"]

_BUILDERS: dict[str, Callable[[], Context]] = {}

# every module of this package may define contexts; all are imported on first lookup (discovered)
_MODELS_PACKAGE = __package__


def register_context(name: str) -> Callable[[Callable[[], Context]], Callable[[], Context]]:
    """Register the decorated builder as the constructor of context ``name``.

    Use as ``@register_context("haptic")`` on a function of no arguments returning a :class:`Context`.

    Parameters
    ----------
    name : str
        The context's name.

    Returns
    -------
    callable
        The decorator; it returns the builder unchanged.

    Raises
    ------
    RegistryError
        From the decorator, when another builder is registered under ``name``.
    """

    def deco(builder: Callable[[], Context]) -> Callable[[], Context]:
        if name in _BUILDERS and _BUILDERS[name] is not builder:
            raise RegistryError(f"context {name!r} is registered twice")
        _BUILDERS[name] = builder
        return builder

    return deco


def _load_models() -> None:
    import_submodules(_MODELS_PACKAGE)


def context_names() -> list[str]:
    """List the names of the registered contexts (every model module is imported first).

    Returns
    -------
    list of str
        The names, sorted.
    """
    _load_models()
    return sorted(_BUILDERS)


@cache
def get_context(name: str) -> Context:
    """Return the context called ``name`` (built once).

    Parameters
    ----------
    name : str
        A registered name (:func:`context_names`).

    Returns
    -------
    Context
        The context (the same object on every call).

    Raises
    ------
    RegistryError
        If no model registers that name.
    """
    _load_models()
    try:
        builder = _BUILDERS[name]
    except KeyError:
        raise RegistryError(f"no model context named {name!r}; known: {sorted(_BUILDERS)}") from None
    return builder()

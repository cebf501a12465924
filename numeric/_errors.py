"""The package's error and warning types, imported on first use.

:mod:`hapticsym.derivations.errors` is reached through the ``hapticsym.derivations`` package, whose
import brings in sympy (about 0.5 s).  The kernels raise errors only on bad input, so they look the
types up here lazily (PEP 562 module ``__getattr__``): ``import hapticsym.numeric`` stays free of
sympy, and every error raised is still the one class of :mod:`hapticsym.derivations.errors`.
"""

from __future__ import annotations

__all__: list[str] = []


def __getattr__(name: str) -> type:
    from hapticsym.derivations import errors

    try:
        return getattr(errors, name)
    except AttributeError:
        raise AttributeError(f"hapticsym.derivations.errors has no {name!r}") from None

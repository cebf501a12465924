"""Specification bounds of inequalities: typed values instead of tagged tuples.

An :class:`~hapticsym.derivations.statements.forms.Inequality` holds for every admissible choice of
the bounds its specifications name.  A :class:`Spec` is one of four kinds (:class:`SpecKind`):

==========  ==================================================  =================================
kind        states                                              constructor
==========  ==================================================  =================================
upper       ``|q(jw)| <= M`` (the class of (3.5))               :func:`upper` ``(M, q)``
lower       ``|q(jw)| >= eps`` (the class (4.14))               :func:`lower` ``(eps, q)``
equal       ``|q(jw)| = a`` ((5.23) and (5.25))                 :func:`equal` ``(a, q)``
worst       ``sup_{|X(jw)| <= m} |Q(jw)| <= eps``                :func:`worst` ``(eps, Q, X, m)``
            (Proposition 6.2.1)
==========  ==================================================  =================================

:func:`as_spec` reads the tagged tuples authors write, ``(M, q)``, ``(eps, q, "lower")``,
``(a, q, "equal")`` and ``(eps, Q, "worst", X, m)``.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

import sympy as sp

from hapticsym.derivations.errors import InvalidArgument, InvalidValue, format_value

__all__ = ["SpecKind", "Spec", "upper", "lower", "equal", "worst", "as_spec"]


class SpecKind(StrEnum):
    """What a specification states about the magnitude of its quantity on the jw axis."""

    UPPER = "upper"
    LOWER = "lower"
    EQUAL = "equal"
    WORST = "worst"


_KINDS = tuple(k.value for k in SpecKind)


@dataclass(frozen=True)
class Spec:
    """One specification bound of an inequality.

    Parameters
    ----------
    bound : sympy.Basic
        The bound symbol (``M_S``, ``epsilon``, ``a``).
    quantity : sympy.Basic
        The quantity whose magnitude is bounded (``S``, ``R_d``, ``Z_E``).
    kind : SpecKind or str, optional
        Upper bound (default), lower bound, exact magnitude or worst case over a class.
    over : sympy.Basic, optional
        For a worst case only: the quantity ``X`` ranging over the class ``|X(jw)| <= radius``.
    radius : sympy.Basic, optional
        For a worst case only: the radius ``m`` of that class.

    Raises
    ------
    InvalidValue
        If ``kind`` is not a :class:`SpecKind`, or ``over`` and ``radius`` are not both given for a
        worst case and both absent otherwise.

    Examples
    --------
    >>> import sympy as sp
    >>> M_S, S = sp.symbols("M_S S")
    >>> Spec(M_S, S)
    Spec(bound=M_S, quantity=S, kind=<SpecKind.UPPER: 'upper'>, over=None, radius=None)
    """

    bound: sp.Basic
    quantity: sp.Basic
    kind: SpecKind = SpecKind.UPPER
    over: sp.Basic | None = None
    radius: sp.Basic | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.kind, str) or self.kind not in _KINDS:
            raise InvalidValue(f"a specification's kind is one of {_KINDS}, got {self.kind!r}")
        object.__setattr__(self, "kind", SpecKind(self.kind))
        worst_case = self.kind is SpecKind.WORST
        if worst_case and (self.over is None or self.radius is None):
            raise InvalidValue(f"a worst-case specification names the class it ranges over (over=X, radius=m), "
                               f"got over={self.over!r}, radius={format_value(self.radius)}", radius=self.radius)
        if not worst_case and (self.over is not None or self.radius is not None):
            raise InvalidValue(f"only a worst-case specification ranges over a class, got a {self.kind} bound with "
                               f"over={self.over!r}, radius={format_value(self.radius)}", radius=self.radius)


def upper(bound: sp.Basic, quantity: sp.Basic) -> Spec:
    """``|quantity(jw)| <= bound``.

    Parameters
    ----------
    bound : sympy.Basic
        The bound ``M``.
    quantity : sympy.Basic
        The bounded quantity ``q``.

    Returns
    -------
    Spec
    """
    return Spec(bound, quantity, SpecKind.UPPER)


def lower(bound: sp.Basic, quantity: sp.Basic) -> Spec:
    """``|quantity(jw)| >= bound`` (the class (4.14)).

    Parameters
    ----------
    bound : sympy.Basic
        The bound ``eps``.
    quantity : sympy.Basic
        The bounded quantity ``q``.

    Returns
    -------
    Spec
    """
    return Spec(bound, quantity, SpecKind.LOWER)


def equal(bound: sp.Basic, quantity: sp.Basic) -> Spec:
    """``|quantity(jw)| = bound`` ((5.23), (5.25)); an exact magnitude is an upper and a lower bound.

    Parameters
    ----------
    bound : sympy.Basic
        The magnitude ``a``.
    quantity : sympy.Basic
        The quantity ``q``.

    Returns
    -------
    Spec
    """
    return Spec(bound, quantity, SpecKind.EQUAL)


def worst(bound: sp.Basic, quantity: sp.Basic, over: sp.Basic, radius: sp.Basic) -> Spec:
    """``sup_{|over(jw)| <= radius} |quantity(jw)| <= bound`` (Proposition 6.2.1).

    Parameters
    ----------
    bound : sympy.Basic
        The bound ``eps`` on the worst case.
    quantity : sympy.Basic
        The quantity ``Q``.
    over : sympy.Basic
        The quantity ``X`` ranging over the class.
    radius : sympy.Basic
        The radius ``m`` of the class ``|X(jw)| <= m``.

    Returns
    -------
    Spec
    """
    return Spec(bound, quantity, SpecKind.WORST, over, radius)


def as_spec(entry: Spec | tuple) -> Spec:
    """A specification from a :class:`Spec` or an author's tagged tuple.

    Parameters
    ----------
    entry : Spec or tuple
        A :class:`Spec` (returned as it is), ``(M, q)``, ``(M, q, kind)`` with ``kind`` one of
        ``"upper"``, ``"lower"``, ``"equal"``, or ``(eps, Q, "worst", X, m)``.

    Returns
    -------
    Spec

    Raises
    ------
    InvalidArgument
        If ``entry`` is neither a :class:`Spec` nor a tuple.
    InvalidValue
        If the tuple has none of those shapes (the message names it).

    Examples
    --------
    >>> import sympy as sp
    >>> eps, R_d = sp.symbols("epsilon R_d")
    >>> as_spec((eps, R_d, "lower")) == lower(eps, R_d)
    True
    """
    if isinstance(entry, Spec):
        return entry
    if not isinstance(entry, tuple):
        raise InvalidArgument(f"a specification is a Spec or a tuple, got {type(entry).__name__} "
                              f"{format_value(entry)}", entry=entry)
    shapes = "(M, q), (M, q, 'upper' | 'lower' | 'equal') or (eps, Q, 'worst', X, m)"
    tag = entry[2] if len(entry) > 2 else SpecKind.UPPER
    if isinstance(tag, str) and tag in _KINDS:
        if len(entry) in (2, 3) and tag != SpecKind.WORST:
            return Spec(entry[0], entry[1], SpecKind(tag))
        if len(entry) == 5 and tag == SpecKind.WORST:
            bound, quantity, _, over, radius = entry
            return worst(bound, quantity, over, radius)
    raise InvalidValue(f"a specification is {shapes}, got {format_value(entry)}", entry=entry)

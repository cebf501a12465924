"""Statement forms: what a record asserts, in the text's own symbols.

A record keeps two forms of the same type: the one *printed* in the
dissertation and the one *derived* from the model.  The checkers in
:mod:`hapticsym.checks` decide whether a form holds for the model.

=================  ==========================================================
form               asserts
=================  ==========================================================
:class:`Identity`      ``lhs = rhs`` as rational functions (scalar or matrix)
:class:`Inequality`    a magnitude inequality on the jw axis, for every choice of
                       specification bounds ``M`` with ``|q(jw)| <= M``
:class:`Limit`         ``lim_{var -> point} expr = value``
:class:`Equivalence`   ``left <=> right`` (two conditions, equalities or signs)
:class:`ValueClaim`    a number stated in the prose (a damping ratio, a frequency)
:class:`PoleLocation`  with a controller law, closed-loop maps have their poles in
                       the open left half plane
=================  ==========================================================

``given`` substitutes primitives or quantities before anything is checked
(``P := 1/s**2`` in an example, ``K := C`` for a stated sign convention).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import sympy as sp

__all__ = [
    "Identity", "Inequality", "Limit", "Equivalence", "ValueClaim", "PoleLocation",
    "Form", "given_pairs",
]


def given_pairs(given: Mapping | None) -> tuple:
    """Normalize a substitution mapping to a hashable, ordered tuple of pairs."""
    if not given:
        return ()
    if isinstance(given, tuple):
        return given
    return tuple((sp.sympify(k), sp.sympify(v)) for k, v in given.items())


@dataclass(frozen=True)
class Identity:
    """``lhs = rhs``, exactly, for every value of the primitives."""

    lhs: sp.Basic
    rhs: sp.Basic
    given: tuple = ()

    @property
    def given_map(self) -> dict:
        return dict(self.given)

    def expressions(self) -> tuple[sp.Basic, ...]:
        return (self.lhs, self.rhs)


@dataclass(frozen=True)
class Inequality:
    """``lhs rel rhs`` on the jw axis, for every admissible choice of the bounds.

    ``specs`` pairs each bound symbol with the quantity it bounds
    (``(M_Theta, Theta)`` means ``|Theta(jw)| <= M_Theta``).  ``rel`` is ``">="``
    or ``"<="``.
    """

    lhs: sp.Basic
    rel: str
    rhs: sp.Basic
    specs: tuple = ()
    given: tuple = ()

    def __post_init__(self) -> None:
        if self.rel not in (">=", "<="):
            raise ValueError(f"rel must be '>=' or '<=', got {self.rel!r}")

    @property
    def given_map(self) -> dict:
        return dict(self.given)

    @property
    def spec_map(self) -> dict:
        return dict(self.specs)

    def slack(self) -> sp.Basic:
        """The expression that must be non-negative: ``lhs - rhs`` or ``rhs - lhs``."""
        return self.lhs - self.rhs if self.rel == ">=" else self.rhs - self.lhs

    def expressions(self) -> tuple[sp.Basic, ...]:
        return (self.lhs, self.rhs)


@dataclass(frozen=True)
class Limit:
    """``lim_{var -> point} expr = value``.

    ``var`` is a primitive, ``omega`` (then ``s = j omega``), or an expression
    in quantities (``Theta_c/Theta_o``); in the last case ``via`` names the
    primitive that moves to make ``var`` approach ``point``.  ``value = zoo``
    states that ``|expr|`` grows without bound.
    """

    expr: sp.Basic
    var: sp.Basic
    point: sp.Basic
    value: sp.Basic
    via: sp.Symbol | None = None
    given: tuple = ()

    @property
    def given_map(self) -> dict:
        return dict(self.given)

    def expressions(self) -> tuple[sp.Basic, ...]:
        return (self.expr, self.value)


@dataclass(frozen=True)
class Equivalence:
    """``left <=> right``, two conditions (``Eq``, ``Ne``, ``>=``, ``<=``) on the model.

    ``coordinates`` lists the symbols in which both conditions are written for
    the exact test (quantities stay symbols, everything else is resolved);
    ``on_axis`` evaluates them at ``s = j omega``.  ``via`` names a primitive
    solved numerically to reach the boundary of an equality condition.
    ``nonzero`` lists expressions assumed nonzero (from the hypotheses).
    """

    left: sp.Basic
    right: sp.Basic
    coordinates: tuple = ()
    on_axis: bool = False
    via: sp.Symbol | None = None
    nonzero: tuple = ()
    given: tuple = ()

    @property
    def given_map(self) -> dict:
        return dict(self.given)

    def expressions(self) -> tuple[sp.Basic, ...]:
        return (self.left, self.right)


@dataclass(frozen=True)
class ValueClaim:
    """A number stated in the prose, e.g. the damping ratio of a transfer function.

    ``measure`` is one of ``"damping_ratio"``, ``"natural_frequency"``,
    ``"resonant_frequency"`` (any of natural, damped-natural or peak-magnitude
    frequency), ``"peak_frequency"``; ``of`` is the transfer function in ``s``;
    ``value`` the number as printed and ``tolerance`` half a unit of its last
    printed digit.
    """

    measure: str
    of: sp.Basic
    value: sp.Basic
    tolerance: sp.Basic
    unit: str = ""

    def expressions(self) -> tuple[sp.Basic, ...]:
        return (self.of, self.value)


@dataclass(frozen=True)
class PoleLocation:
    """With ``controller := law``, every map in ``maps`` has its poles in the OLHP."""

    controller: sp.Symbol
    law: sp.Basic
    maps: tuple = field(default_factory=tuple)

    def expressions(self) -> tuple[sp.Basic, ...]:
        return (self.law,) + tuple(self.maps)


Form = Identity | Inequality | Limit | Equivalence | ValueClaim | PoleLocation

"""Validation of what an author declares, at the moment it is declared, with the author's file and line.

:mod:`~hapticsym.derivations.statements.authoring` calls these checks when a model, a context or a
record is declared, so that a malformed declaration is refused at import of the user's module
(``hapticsym check --module`` exits 2 with the one message) instead of breaking a checker later:

* :func:`form_problem` -- the printed form is made of sympy expressions of the right kind
  (no ``None``, no equation where an expression is expected), and a limit's point is a number or
  ``+-oo``; every record of the built-in catalog passes it;
* :func:`undeclared_symbols` -- the symbols of a record's printed form that its context does not
  declare (a user record may use none: its counterexamples could not name them);
* :func:`equation_problem` -- a term of a model's equation free of its signals and inputs (an
  undeclared signal or input, usually);
* :func:`user_frame` and :func:`located` -- the first frame outside hapticsym (the user's call), and
  an error whose message starts with that ``file:line`` and whose traceback ends there, as Python's
  warnings point at the caller with ``stacklevel``.
"""

from __future__ import annotations

import sys
import types

import sympy as sp

from hapticsym.derivations.errors import HapticsymError, format_value
from hapticsym.derivations.models.context import Context
from hapticsym.derivations.statements.forms import Equivalence, Inequality, IntegralClaim, LimitClaim
from hapticsym.derivations.symbols import omega, s

__all__ = ["form_problem", "undeclared_symbols", "equation_problem", "user_frame", "located"]

_PACKAGE = __name__.split(".")[0]


def user_frame() -> types.FrameType | None:
    """The innermost frame of the call stack outside the hapticsym package (the user's call).

    Returns
    -------
    frame or None
        The frame (import machinery skipped), or None when every frame is hapticsym's.
    """
    frame = sys._getframe(1)
    while frame is not None:
        name = frame.f_globals.get("__name__", "")
        ours = name == _PACKAGE or name.startswith(_PACKAGE + ".")
        if not ours and not name.startswith("importlib") and not frame.f_code.co_filename.startswith("<frozen"):
            return frame
        frame = frame.f_back
    return None


def located(exc: HapticsymError, frame: types.FrameType | None) -> HapticsymError:
    """``exc`` again, its message prefixed with the frame's ``file:line:`` and its traceback ending there.

    Parameters
    ----------
    exc : HapticsymError
        The error of a declaration.
    frame : frame or None
        The user's frame (:func:`user_frame`); None returns ``exc`` unchanged.

    Returns
    -------
    HapticsymError
        A new error of the same type (``located`` set, the exact values of ``exc.values`` kept), to be
        raised ``from None``.
    """
    if frame is None or getattr(exc, "located", False):
        return exc
    where = f"{frame.f_code.co_filename}:{frame.f_lineno}"
    out = type(exc)(f"{where}: {exc}", **getattr(exc, "values", {}))   # the exact values stay attributes
    out.located = True
    return out.with_traceback(types.TracebackType(None, frame, frame.f_lasti, frame.f_lineno))


def _expression_problem(what: str, value: object, relation: bool = False) -> str:
    if relation:
        if isinstance(value, (sp.core.relational.Relational, sp.logic.boolalg.Boolean)):
            return ""
        return f"{what} is {value!r} ({type(value).__name__}); expected a condition (sympy.Eq, Ne, >=, <=)"
    if isinstance(value, (sp.Expr, sp.MatrixBase)):
        return ""
    return f"{what} is {value!r} ({type(value).__name__}); expected a sympy expression"


def _limit_problem(form: LimitClaim) -> str:
    for v in form.variables:
        if not isinstance(v, sp.Expr):
            return f"the limit variable {v!r} ({type(v).__name__}) is not a sympy expression"
    point = form.point
    if not isinstance(point, sp.Expr) or point.free_symbols or not (point.is_number or point in (sp.oo, -sp.oo)):
        return (f"the limit point is {point!r} ({type(point).__name__}); expected a number, sympy.oo or -sympy.oo "
                f"(a string such as 'infinity' is read as a new symbol)")
    if form.via is not None and not isinstance(form.via, sp.Symbol):
        return f"via is {form.via!r} ({type(form.via).__name__}); expected the Symbol of a primitive"
    return ""


def form_problem(form: object) -> str:
    """Say what is malformed in a printed form ("" when nothing is); nothing is derived.

    Parameters
    ----------
    form : Form
        A printed form (:mod:`~hapticsym.derivations.statements.forms`).

    Returns
    -------
    str
        The first problem found, naming the part and the value: an expression that is None, a
        number or an equation where a sympy expression is expected (a condition, for
        :class:`~hapticsym.derivations.statements.forms.Equivalence`), a limit point that is not
        a number or ``+-oo``; or ``""``.

    Examples
    --------
    >>> import sympy as sp
    >>> from hapticsym.derivations.statements.forms import IdentityClaim
    >>> R, P = sp.symbols("R P")
    >>> form_problem(IdentityClaim(sp.Eq(R, P), None))
    'the left-hand side is Eq(R, P) (Equality); expected a sympy expression'
    >>> form_problem(IdentityClaim(R, P))
    ''
    """
    names = {"IdentityClaim": ("the left-hand side", "the right-hand side"),
             "Inequality": ("the left-hand side", "the right-hand side"),
             "IntegralClaim": ("the left-hand side", "the right-hand side"),
             "LimitClaim": ("the expression", "the value"),
             "Equivalence": ("the left condition", "the right condition")}
    parts = names.get(type(form).__name__, ())
    for i, value in enumerate(form.expressions()):
        what = parts[i] if i < len(parts) else f"expression {i + 1} of the {type(form).__name__}"
        problem = _expression_problem(what, value, relation=isinstance(form, Equivalence))
        if problem:
            return problem
    return _limit_problem(form) if isinstance(form, LimitClaim) else ""


def _free(value: object) -> set:
    return set(getattr(value, "free_symbols", set()))


def undeclared_symbols(form: object, context: Context) -> list[sp.Symbol]:
    """The symbols of a printed form that ``context`` does not declare, in sorted order.

    Declared are the context's primitives and quantities, ``s`` and ``omega``, and the bounds a
    form introduces itself (an Inequality's specification bounds, an IntegralClaim's parameters).

    Parameters
    ----------
    form : Form
        A well-formed printed form (:func:`form_problem` returns ``""``).
    context : Context
        The record's context.

    Returns
    -------
    list of Symbol
        The undeclared symbols (empty when every symbol is declared).
    """
    used: set = set().union(*(_free(e) for e in form.expressions()))
    for key, value in getattr(form, "given", ()) or ():
        used |= _free(key) | _free(value)
    if isinstance(form, LimitClaim):
        used |= set().union(*(_free(v) for v in form.variables)) | _free(form.via)
    declared = set(context.symbols) | {s, omega}
    if isinstance(form, Inequality):
        for spec in form.specs:
            declared |= _free(spec.bound) | _free(getattr(spec, "radius", None))
    if isinstance(form, IntegralClaim):
        declared |= {p[0] for p in form.parameters}
    return sorted(used - declared, key=sp.default_sort_key)


def equation_problem(equation: sp.Equality, signals: list, inputs: list) -> str:
    """Say whether a signal equation has a term free of the signals and inputs ("" when it has none).

    Parameters
    ----------
    equation : sympy.Eq
        One equation of a model.
    signals, inputs : list of Symbol
        The model's signals and inputs.

    Returns
    -------
    str
        ``"the term z is free of ..."`` naming the term and its symbols (an undeclared signal or input,
        usually), or ``""``.

    Examples
    --------
    >>> import sympy as sp
    >>> x, u, z, E = sp.symbols("x u z E")
    >>> equation_problem(sp.Eq(x, E*u + z), [x], [u])
    'the term z is free of the signals [x] and inputs [u] (is z an undeclared signal or input?)'
    """
    expr = equation.rhs - equation.lhs
    rest = sp.cancel(sp.together(expr.subs({v: 0 for v in [*signals, *inputs]}, simultaneous=True)))
    if rest == 0:
        return ""
    names = ", ".join(map(str, sorted(rest.free_symbols, key=sp.default_sort_key)))
    hint = f" (is {names} an undeclared signal or input?)" if names else " (a constant term)"
    return f"the term {format_value(rest)} is free of the signals {list(signals)} and inputs {list(inputs)}{hint}"

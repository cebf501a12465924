"""Your own models and identities, declared outside the package and checked by the same machinery.

The built-in catalog is made of three pieces, and so are your records:

1. a block diagram written as signal equations, a
   :class:`~hapticsym.derivations.models.signals.SignalModel` (:func:`model`);
2. a :class:`~hapticsym.derivations.models.context.Context` saying what each symbol
   means -- a response solved from the equations (:func:`response`), a
   definition (:func:`definition`), the solution of an equation
   (:func:`solution`) or another name (:func:`alias`) -- registered under a name
   (:func:`context`);
3. :class:`~hapticsym.derivations.statements.record.Record` objects with a printed form,
   registered with :func:`~hapticsym.derivations.statements.registry.register`
   (:func:`identity`, :func:`limit`, or :func:`claim` for any form).  The
   derived form is computed from the model by the same recipes as the catalog's.

This module only builds and validates those objects; it defines no class of
its own.  Check the records of a module with
``hapticsym check --module my_pkg.my_identities`` or ``pytest --hapticsym-module
my_pkg.my_identities`` (see :mod:`hapticsym.checks.pytest_plugin`);
:func:`~hapticsym.derivations.statements.loading.load_module` (in :mod:`.loading`, offered here too) is
what both call.  Keys and labels are unique across the
built-in catalog and every loaded module, so prefix your keys
(``my_lab.coupler_admittance``) and number your labels your own way.

Conventions are yours to state (``conventions=``); ``s`` is the Laplace variable
(``sympy.Symbol("s")``) and frequencies are ``s = j omega`` with
:data:`hapticsym.derivations.symbols.omega` (a positive symbol: import it).

Examples
--------
A spring-damper coupler ``u = (k + b s)(y - x)`` between a device ``y = P(f - u)``
and an environment ``x = E u``; the user feels ``R = y/f``:

>>> import sympy as sp
>>> from hapticsym.derivations import authoring
>>> y, u, x, f, s = sp.symbols("y u x f s")
>>> P, E, k, b, R = sp.symbols("P E k b R")
>>> with authoring.scratch():  # undo the registrations when the block ends (notebooks, doctests)
...     loop = authoring.model("doc_coupler", [sp.Eq(y, P*(f - u)), sp.Eq(u, (k + b*s)*(y - x)), sp.Eq(x, E*u)],
...                       signals=[y, u, x], inputs=[f])
...     ctx = authoring.context("doc.coupler", {R: authoring.response(loop, y, f)})
...     rec = authoring.identity("doc.admittance", "(D.1)", 1/R, 1/P + 1/(E + 1/(k + b*s)), context="doc.coupler")
...     print(ctx.primitives, rec.kind, rec.derived.rhs)
(E, P, b, k) identity (E*b*s + E*k + P*b*s + P*k + 1)/(P*(E*b*s + E*k + 1))
"""

from __future__ import annotations

import functools
import re
from collections.abc import Callable, Iterable, Mapping

import sympy as sp

from hapticsym.derivations.errors import HapticsymError, InvalidArgument, InvalidValue, RegistryError, format_value
from hapticsym.derivations.models import context_registry
from hapticsym.derivations.models.context import Alias, Context, Definition, QuantitySpec, Response, Solution
from hapticsym.derivations.models.signals import SignalModel
from hapticsym.derivations.statements import registry
from hapticsym.derivations.statements.declarations import (
    equation_problem,
    form_problem,
    located,
    undeclared_symbols,
    user_frame,
)
from hapticsym.derivations.statements.forms import (
    Equivalence,
    Form,
    IdentityClaim,
    Inequality,
    LimitClaim,
    PoleLocation,
    ValueClaim,
    given_pairs,
)
from hapticsym.derivations.statements.loading import load_module, missing_derivation, scratch, select_records
from hapticsym.derivations.statements.record import Hypothesis, Kind, KnownErratum, Record
from hapticsym.derivations.symbols import omega, s

#: missing_derivation, load_module, select_records and scratch are defined in
#: :mod:`hapticsym.derivations.statements.loading` and offered here too, so that one module is all an author needs
__all__ = [
    "model", "response", "definition", "solution", "alias", "context",
    "identity", "limit", "claim", "missing_derivation", "load_module", "select_records", "scratch",
]

_KEY = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z0-9_]+)*")

_KINDS = {IdentityClaim: Kind.IDENTITY, LimitClaim: Kind.LIMIT, Inequality: Kind.INEQUALITY,
          Equivalence: Kind.CONDITION, ValueClaim: Kind.CLAIM, PoleLocation: Kind.PROPOSITION}


def _caller() -> str:
    stack = registry._calling_modules()
    return stack[0] if stack else "?"


def _declaration(func: Callable) -> Callable:
    """Raise the errors of a declaration with the user's ``file:line`` first (the call in the user's module)."""
    @functools.wraps(func)
    def declare(*args: object, **kwargs: object) -> object:
        try:
            return func(*args, **kwargs)
        except HapticsymError as exc:
            raise located(exc, user_frame()) from None
    return declare


def _check_name(value: object, what: str) -> str:
    if not isinstance(value, str) or not value.strip():
        raise InvalidArgument(f"{what} must be a non-empty string, got {value!r}")
    return value


# ---------------------------------------------------------------- models and contexts
@_declaration
def model(name: str, equations: Iterable, signals: Iterable[sp.Symbol], inputs: Iterable[sp.Symbol]) -> SignalModel:
    """Write a block diagram as linear signal equations (a :class:`~hapticsym.derivations.models.signals.SignalModel`).

    Parameters
    ----------
    name : str
        Short name used in messages.
    equations : iterable of sympy.Eq or (lhs, rhs) pairs
        One equation per signal, linear in the signals and inputs; every other
        symbol is a block (a transfer function, or ``s``).
    signals : iterable of Symbol
        The unknowns (internal signals and outputs).
    inputs : iterable of Symbol
        The exogenous inputs.

    Returns
    -------
    SignalModel
        The model; its blocks are the symbols of the equations that are neither signals nor inputs.

    Raises
    ------
    InvalidArgument
        If an equation is not an equation (``sp.Eq(y, y)`` evaluates to ``True``),
        a signal or input is not a symbol, or the numbers of equations and signals differ.
    InvalidValue
        If an equation has a term free of the signals and inputs (an undeclared signal or input:
        the message names the term and its symbols).

    Every error of a declaration starts with the ``file:line`` of the call in your module.

    Examples
    --------
    >>> import sympy as sp
    >>> y, u, f, P, C = sp.symbols("y u f P C")
    >>> loop = model("loop", [(y, P*(f + u)), (u, -C*y)], signals=[y, u], inputs=[f])
    >>> sp.factor(loop.response(y, f))
    P/(C*P + 1)
    """
    _check_name(name, "model name")
    eqs = []
    for i, e in enumerate(equations):
        if isinstance(e, tuple) and len(e) == 2:
            e = sp.Eq(sp.sympify(e[0]), sp.sympify(e[1]), evaluate=False)
        if not isinstance(e, sp.Equality):
            raise InvalidArgument(f"model {name!r}: equation {i + 1} is {e!r}, expected sympy.Eq(lhs, rhs) "
                                  f"or a (lhs, rhs) pair")
        eqs.append(e)
    sigs, ins = list(signals), list(inputs)
    for x, what in [(x, "signal") for x in sigs] + [(x, "input") for x in ins]:
        if not isinstance(x, sp.Symbol):
            raise InvalidArgument(f"model {name!r}: {what} {x!r} is not a sympy Symbol")
    built = SignalModel(name, eqs, sigs, ins)  # refuses as many equations as signals first
    for i, e in enumerate(eqs):
        problem = equation_problem(e, sigs, ins)
        if problem:
            raise InvalidValue(f"model {name!r}: equation {i + 1} ({format_value(e.lhs)} = {format_value(e.rhs)}): "
                               f"{problem}", equation=e)
    return built


@_declaration
def response(model: SignalModel, output: sp.Symbol, input: sp.Symbol) -> Response:
    """Mean "the transfer function from ``input`` to ``output`` of ``model``" (other inputs zero).

    Parameters
    ----------
    model : SignalModel
        The block diagram (:func:`model`).
    output : Symbol
        One of its signals.
    input : Symbol
        One of its inputs.

    Returns
    -------
    Response
        The meaning, for a quantity of :func:`context`.

    Raises
    ------
    InvalidArgument
        If ``model`` is not a SignalModel, ``output`` not one of its signals or ``input`` not one of its inputs.

    Examples
    --------
    >>> import sympy as sp
    >>> y, f, P = sp.symbols("y f P")
    >>> response(model("open", [(y, P*f)], [y], [f]), y, f).origin
    'response y/f of open'
    """
    if not isinstance(model, SignalModel):
        raise InvalidArgument(f"response() takes a SignalModel (see model()), got {type(model).__name__}")
    for x, seq, what in ((output, model.signals, "signal"), (input, model.inputs, "input")):
        if x not in seq:
            raise InvalidArgument(f"{x!r} is not a {what} of model {model.name!r}; expected one of {list(seq)}")
    return Response(model, output, input)


@_declaration
def definition(expr: sp.Basic, label: str = "") -> Definition:
    """Mean "``symbol := expr``", with ``expr`` written in other symbols of the context.

    Parameters
    ----------
    expr : sympy expression
        The defining expression.
    label : str
        Where your text defines it (``"(2.5)"``), shown by ``hapticsym show``.

    Returns
    -------
    Definition
        The meaning, for a quantity of :func:`context`.

    Examples
    --------
    >>> import sympy as sp
    >>> R, R_d = sp.symbols("R R_d")
    >>> definition((R - R_d)/R_d, "my distortion").origin
    'definition my distortion'
    """
    return Definition(sp.sympify(expr), label)


@_declaration
def solution(equation: sp.Basic, unknown: sp.Symbol, label: str = "") -> Solution:
    """Mean "the unique value of ``unknown`` for which ``equation`` holds".

    Parameters
    ----------
    equation : sympy Eq
        The equation, in symbols of the context.
    unknown : Symbol
        The symbol to solve for; the equation must have exactly one solution.
    label : str
        Where your text states it.

    Returns
    -------
    Solution
        The meaning, for a quantity of :func:`context`.

    Raises
    ------
    InvalidArgument
        If ``equation`` is not a sympy equation or ``unknown`` not a symbol.

    Examples
    --------
    >>> import sympy as sp
    >>> Theta, C = sp.symbols("Theta C")
    >>> solution(sp.Eq(Theta, 0), C, "zero distortion").unknown
    C
    """
    if not isinstance(equation, sp.Equality):
        raise InvalidArgument(f"solution() takes sympy.Eq(lhs, rhs), got {format_value(equation)}", equation=equation)
    if not isinstance(unknown, sp.Symbol):
        raise InvalidArgument(f"solution(): the unknown must be a Symbol, got {unknown!r}")
    return Solution(equation, unknown, label)


@_declaration
def alias(target: sp.Symbol) -> Alias:
    """Mean "another name for ``target``".

    Parameters
    ----------
    target : Symbol
        The symbol (a quantity or primitive of the context) the new name stands for.

    Returns
    -------
    Alias
        The meaning, for a quantity of :func:`context`.

    Raises
    ------
    InvalidArgument
        If ``target`` is not a Symbol.

    Examples
    --------
    >>> import sympy as sp
    >>> alias(sp.Symbol("Theta")).origin
    'alias of Theta'
    """
    if not isinstance(target, sp.Symbol):
        raise InvalidArgument(f"alias() takes a Symbol, got {target!r}")
    return Alias(target)


@_declaration
def context(name: str, quantities: Mapping[sp.Symbol, QuantitySpec], *, primitives: Iterable[sp.Symbol] | None = None,
            description: str = "") -> Context:
    """Build a :class:`~hapticsym.derivations.models.context.Context` and register it under ``name``.

    Parameters
    ----------
    name : str
        The name records refer to (``context=name``); prefix it with your package
        (``"my_lab.coupler"``): the built-in names are taken.
    quantities : mapping Symbol -> Response, Definition, Solution or Alias
        What each derived symbol means (see :func:`response`, :func:`definition`, ...).
    primitives : iterable of Symbol, optional
        The independent transfer functions.  Default: the blocks of the models of the
        responses, except ``s``, ``omega`` and the quantities.  The randomized checker
        draws a random transfer function for each primitive.
    description : str
        One line naming the model and its conventions.

    Returns
    -------
    Context
        The registered context.

    Raises
    ------
    RegistryError
        If the name is already registered (the message names both modules).
    InvalidArgument
        If a quantity's meaning is not a Response, Definition, Solution or Alias.

    Examples
    --------
    >>> import sympy as sp
    >>> y, f, P, R = sp.symbols("y f P R")
    >>> with scratch():
    ...     ctx = context("doc.open_loop", {R: response(model("open", [(y, P*f)], [y], [f]), y, f)})
    ...     ctx.expr(R), ctx.primitives
    (P, (P,))
    """
    _check_name(name, "context name")
    quantities = dict(quantities)
    for sym, spec in quantities.items():
        if not isinstance(sym, sp.Symbol):
            raise InvalidArgument(f"context {name!r}: quantity {sym!r} is not a Symbol")
        if not isinstance(spec, (Response, Definition, Solution, Alias)):
            raise InvalidArgument(f"context {name!r}: the meaning of {sym} is {spec!r}; use response(), "
                                  f"definition(), solution() or alias()")
    if primitives is None:
        blocks: set = set()
        for spec in quantities.values():
            if isinstance(spec, Response):
                blocks |= set(spec.model.blocks)
        primitives = sorted(blocks - set(quantities) - {s, omega}, key=sp.default_sort_key)
    ctx = Context(name, primitives, quantities, description)
    here = _caller()
    known = context_registry.context_names()  # loads the built-in models first
    if name in known:
        raise RegistryError(f"context {name!r} (module {here!r}) is already registered; choose another name "
                            f"(prefix it with your package)")

    def build() -> Context:
        return ctx

    context_registry.register_context(name)(build)
    return ctx


# ---------------------------------------------------------------- records
def _checked_claim_arguments(key: object, label: object, form: object, hypotheses: Iterable, erratum: object,
                             context: object) -> tuple[str, tuple]:
    """Validate the arguments of :func:`claim`: ``("record KEY (module M)"`` for its messages, the hypotheses)."""
    here = _caller()
    _check_name(key, "record key")
    if not _KEY.fullmatch(key):
        raise InvalidValue(f"record key {key!r} (module {here!r}) is not dotted identifiers like 'my_lab.name'")
    _check_name(label, f"label of record {key!r}")
    where = f"record {key!r} (module {here!r})"
    if not isinstance(form, Form):
        raise InvalidArgument(f"{where}: the printed form is {form!r}; expected IdentityClaim, Inequality, LimitClaim, "
                              f"Equivalence, ValueClaim or PoleLocation")
    problem = form_problem(form)
    if problem:
        raise InvalidArgument(f"{where}: {problem}")
    hyps = tuple(hypotheses)
    for h in hyps:
        if not isinstance(h, Hypothesis):
            raise InvalidArgument(f"{where}: hypothesis {h!r} is not a hapticsym.derivations.Hypothesis")
    if erratum is not None and not isinstance(erratum, KnownErratum):
        raise InvalidArgument(f"{where}: erratum must be a KnownErratum, got {erratum!r}")
    if not isinstance(context, str) or context not in context_registry.context_names():
        raise RegistryError(f"{where}: no model context named {context!r}; register it with "
                            f"hapticsym.derivations.authoring.context() first "
                            f"(known: {context_registry.context_names()})")
    ctx = context_registry.get_context(context)
    unknown = undeclared_symbols(form, ctx)
    if unknown:
        names = ", ".join(map(str, unknown))
        raise InvalidValue(f"{where}: {names} {'is' if len(unknown) == 1 else 'are'} not declared by context "
                           f"{context!r} (primitives: {', '.join(map(str, ctx.primitives)) or 'none'}; quantities: "
                           f"{', '.join(map(str, ctx.quantities)) or 'none'}); declare "
                           f"{'it' if len(unknown) == 1 else 'them'} in context(..., primitives=[...]) "
                           f"or as a quantity")
    return where, hyps


@_declaration
def claim(key: str, label: str, form: Form, *, context: str, kind: Kind | str | None = None, statement: str = "",
          hypotheses: Iterable[Hypothesis] = (), conventions: Iterable[str] = (), recipe: object | None = None,
          part: str | None = None, source: str = "", erratum: KnownErratum | None = None, note: str = "",
          section: str = "", chapter: int = 0, register: bool = True) -> Record:
    """Build a :class:`~hapticsym.derivations.statements.record.Record` with any printed form, validate it, register it.

    Parameters
    ----------
    key : str
        Stable identifier, dotted (``"my_lab.coupler_admittance"``); unique across every loaded module.
    label : str
        How your text names it (``"(1)"``, ``"Eq. 4"``); unique with ``part``.
    form : IdentityClaim, Inequality, LimitClaim, Equivalence, ValueClaim or PoleLocation
        The form as you state it (the *printed* form).
    context : str
        Name of a registered context (:func:`context`).
    kind : Kind or str, optional
        Default from the form (identity, inequality, limit, condition, claim, proposition).
    statement : str
        One line in words (default: the form).
    hypotheses : iterable of Hypothesis
        The hypotheses under which you state it.
    conventions : iterable of str
        The sign conventions in force.
    recipe : object with ``derive(record)``, optional
        How the derived form is computed; needed for inequalities and pole locations (e.g.
        :class:`~hapticsym.derivations.recipes.bounds.TriangleBound`,
        :class:`~hapticsym.derivations.recipes.derive.SolveLaw`), default by form otherwise.
    part : str, optional
        Distinguishes several claims under one label.
    source : str
        Your text's LaTeX or prose for the item.
    erratum : KnownErratum, optional
        Declares that the printed form is expected not to hold.
    note : str
        What a reader should know that the verdict does not say.
    section : str
        Section of your text.
    chapter : int
        Chapter of your text (0 by default).
    register : bool
        Register the record (default); False only builds it.

    Returns
    -------
    Record
        The record (registered unless ``register`` is False).

    Raises
    ------
    InvalidArgument
        If the form is not a form, or a hypothesis not a Hypothesis.
    InvalidValue
        If the key is malformed, or the record would have no derived form.
    RegistryError
        If the context is not registered.
    DuplicateRecordError
        If the key or the (label, part) pair is taken (the message names both modules).

    Examples
    --------
    >>> import sympy as sp
    >>> from hapticsym.derivations.symbols import S, T
    >>> claim("doc.s_plus_t", "(D.2)", IdentityClaim(S + T, sp.Integer(1)), context="haptic", register=False).kind
    <Kind.IDENTITY: 'identity'>
    """
    where, hyps = _checked_claim_arguments(key, label, form, hypotheses, erratum, context)
    kind = Kind(kind) if kind is not None else _KINDS.get(type(form), Kind.CLAIM)
    rec = Record(key=key, label=label, chapter=chapter, kind=kind, statement=statement or _describe(form),
                 context=context, printed=form, recipe=recipe, part=part, hypotheses=hyps,
                 conventions=tuple(conventions), source=source, erratum=erratum, section=section, note=note)
    problem = missing_derivation(rec)
    if problem:
        raise InvalidValue(f"{where}: {problem}")
    return registry.register(rec) if register else rec


@_declaration
def identity(key: str, label: str, lhs: sp.Basic, rhs: sp.Basic, *, context: str,
             given: Mapping | None = None, **options: object) -> Record:
    """Declare and register the identity ``lhs = rhs`` (an :class:`~.forms.IdentityClaim`).

    The derived form writes ``lhs`` in the symbols of ``rhs``, eliminating the
    other primitives of the model.

    Parameters
    ----------
    key : str
        Stable dotted identifier, as for :func:`claim`.
    label : str
        How your text numbers it.
    lhs, rhs : sympy expression
        The two sides as printed, in symbols of the context.
    context : str
        Name of a registered context.
    given : mapping, optional
        Substitutions of primitives or quantities applied first (``{P: 1/s**2}``).
    **options : object
        Other keyword arguments of :func:`claim` (``hypotheses``, ``erratum``, ``register``, ...).

    Returns
    -------
    Record
        The record, as :func:`claim` returns it.

    Raises
    ------
    InvalidValue, RegistryError, DuplicateRecordError
        As for :func:`claim`.

    Examples
    --------
    >>> from hapticsym.derivations.symbols import S, T
    >>> identity("doc.s_plus_t", "(D.3)", S + T, 1, context="haptic", register=False).derived.rhs
    1
    """
    form = IdentityClaim(sp.sympify(lhs), sp.sympify(rhs), given_pairs(given))
    return claim(key, label, form, context=context, **options)


@_declaration
def limit(key: str, label: str, expr: sp.Basic, var: sp.Basic, point: sp.Basic, value: sp.Basic, *,
          context: str, via: sp.Symbol | None = None, given: Mapping | None = None, **options: object) -> Record:
    """Declare and register ``lim_{var -> point} expr = value`` (a :class:`~.forms.LimitClaim`).

    Parameters
    ----------
    key : str
        Stable dotted identifier, as for :func:`claim`.
    label : str
        How your text numbers it.
    expr : sympy expression
        The quantity whose limit is taken.
    var : sympy expression
        What tends to ``point``: a primitive, or a quantity (then ``via`` names the primitive that moves).
    point : sympy expression
        Where ``var`` tends (``sympy.oo``, ``0``, ...).
    value : sympy expression
        The limit as printed; ``sympy.zoo`` states that ``|expr|`` grows without bound.
    context : str
        Name of a registered context.
    via : Symbol, optional
        The primitive that moves when ``var`` is a quantity.
    given : mapping, optional
        Substitutions of primitives or quantities applied first.
    **options : object
        Other keyword arguments of :func:`claim`.

    Returns
    -------
    Record
        The record, as :func:`claim` returns it.

    Raises
    ------
    InvalidValue, RegistryError, DuplicateRecordError
        As for :func:`claim`.

    Examples
    --------
    >>> import sympy as sp
    >>> from hapticsym.derivations.symbols import P, R_d, Theta_o
    >>> limit("doc.theta_o", "(D.4)", Theta_o, R_d, sp.oo, -1, context="haptic", register=False).derived.value
    -1
    """
    if isinstance(point, str):
        raise InvalidValue(f"record {key!r}: the limit point is the string {point!r}; expected a number, "
                           f"sympy.oo or -sympy.oo")
    form = LimitClaim(sp.sympify(expr), sp.sympify(var), sp.sympify(point), sp.sympify(value), via, given_pairs(given))
    return claim(key, label, form, context=context, **options)


def _describe(form: Form) -> str:
    if isinstance(form, IdentityClaim):
        return f"{sp.sstr(form.lhs)} = {sp.sstr(form.rhs)}"
    if isinstance(form, LimitClaim):
        return f"{sp.sstr(form.expr)} -> {sp.sstr(form.value)} as {form.var} -> {form.point}"
    return type(form).__name__

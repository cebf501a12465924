"""Exact arithmetic on rational functions: the zero test, limits, real coordinates.

Truth is never decided with ``==`` on sympy expressions nor with
``simplify(d) == 0``.  An identity ``lhs = rhs`` between rational functions
holds exactly when the numerator of ``lhs - rhs``, brought over a common
denominator, is the zero polynomial (and the denominator is not).

Three routes decide it:

* ``"flint"`` (default of :func:`is_identically_zero`, fastest): multivariate polynomials of FLINT
  (:func:`~hapticsym.derivations.algebra.flint_backend.flint_is_zero`: least common denominators by
  exact gcds and divisions, ``I`` reduced modulo ``i^2 + 1``); an expression with a radical or ``pi``
  goes to the symengine route.
* ``"symengine"`` (fast): ``as_numer_denom`` combines nested fractions
  and ``expand`` multiplies out the numerator in C++.
* ``"sympy"`` (reference): ``together`` then ``expand`` of the numerator.

All are exact (integer and rational coefficients, ``I`` allowed); tests show
they agree on every identity of the catalog.  Floats are converted to the
rational numbers they print as before any test.
"""

from __future__ import annotations

from collections.abc import Iterable

import sympy as sp

from hapticsym.derivations.algebra.flint_backend import flint_cancel, flint_is_zero
from hapticsym.derivations.errors import DerivationError, InvalidValue, NonRationalError, format_value

__all__ = [
    "as_exact",
    "PI40",
    "polynomials",
    "require_rational",
    "is_rational",
    "is_identically_zero",
    "cancel",
    "numerator",
    "rational_limit",
    "joint_limit",
    "is_infinite",
    "real_coordinates",
    "squared_modulus",
]


#: pi to 40 digits, as a rational: data given in Hz (a break frequency ``1/(2 pi f)``) stays rational,
#: so exact root isolation, Routh arrays and the passivity test apply; the relative change (1e-40) is far
#: below any printed digit.  Used by the Section 4.4, 7.2 and 8.4 data.
PI40 = sp.Rational(str(sp.N(sp.pi, 40)))


def as_exact(expr: sp.Basic) -> sp.Basic:
    """Replace every Float in ``expr`` by the Rational it prints as (``0.1`` -> ``1/10``).

    Parameters
    ----------
    expr : sympy expression or number
        Any expression (sympified first).

    Returns
    -------
    sympy expression
        ``expr`` with its floats exact (``expr`` itself when it has none).

    Examples
    --------
    >>> s = sp.Symbol("s")
    >>> as_exact(0.1 * s + 2.5)
    s/10 + 5/2
    """
    expr = sp.sympify(expr)
    floats = expr.atoms(sp.Float)
    if not floats:
        return expr
    return expr.xreplace({x: sp.Rational(str(x)) for x in floats})


def _offending(expr: sp.Basic, variables: frozenset[sp.Symbol] | None) -> sp.Basic | None:
    """Return a sub-expression that makes ``expr`` non-rational, or None."""
    if expr.is_Number or expr is sp.I or expr.is_Symbol:
        return None
    if expr.is_Add or expr.is_Mul:
        for arg in expr.args:
            bad = _offending(arg, variables)
            if bad is not None:
                return bad
        return None
    if expr.is_Pow:
        base, exp = expr.args
        bad = _offending(base, variables)
        if bad is not None:
            return bad
        if exp.is_Integer:
            return None
        depends = base.free_symbols if variables is None else base.free_symbols & variables
        if exp.free_symbols or depends:
            return expr
        return None  # a constant such as sqrt(2)
    # any function of a variable (Abs, re, exp, Derivative, ...)
    depends = expr.free_symbols if variables is None else expr.free_symbols & variables
    return expr if depends else None


def is_rational(expr: sp.Basic, variables: Iterable[sp.Symbol] | None = None) -> bool:
    """Tell whether ``expr`` is a rational function of ``variables``.

    Parameters
    ----------
    expr : sympy expression
        The expression (floats are read as the rationals they print as).
    variables : iterable of Symbol, optional
        The variables; default all the symbols of ``expr``.  Other symbols may enter in any way
        (``sqrt(a)`` is a constant coefficient when ``a`` is not a variable).

    Returns
    -------
    bool
        True when only sums, products and integer powers of the variables occur.

    Examples
    --------
    >>> s, a = sp.symbols("s a")
    >>> is_rational(1 / (s + sp.sqrt(a)), [s]), is_rational(sp.sqrt(s))
    (True, False)
    """
    vs = None if variables is None else frozenset(variables)
    return _offending(as_exact(expr), vs) is None


def require_rational(expr: sp.Basic, what: str = "expression",
                     variables: Iterable[sp.Symbol] | None = None) -> sp.Basic:
    """Return ``expr`` with floats made exact, or raise :class:`NonRationalError`.

    Parameters
    ----------
    expr : sympy expression
        The expression to check.
    what : str
        What ``expr`` is, for the error message (``"R"``, ``"the lhs"``).
    variables : iterable of Symbol, optional
        The variables in which ``expr`` must be rational (default: all its symbols), as for
        :func:`is_rational`.

    Returns
    -------
    sympy expression
        ``expr`` sympified, with its floats exact.

    Raises
    ------
    NonRationalError
        If ``expr`` contains a non-rational operation of a variable; the
        message names the offending sub-expression.
    """
    expr = as_exact(sp.sympify(expr))
    vs = None if variables is None else frozenset(variables)
    bad = _offending(expr, vs)
    if bad is not None:
        raise NonRationalError(
            f"{what} {format_value(expr)} is not a rational function: it contains {format_value(bad)}",
            expr=expr, offending=bad)
    return expr


def numerator(expr: sp.Basic, method: str = "symengine") -> sp.Basic:
    """Expand the numerator of ``expr`` over a common denominator.

    Parameters
    ----------
    expr : sympy expression
        A rational function of its symbols.
    method : {"symengine", "sympy"}
        Route that combines the fractions and expands (both exact): symengine's ``as_numer_denom``
        and ``expand`` in C++, or sympy's ``together`` and ``expand`` (the reference).

    Returns
    -------
    sympy expression
        The expanded numerator (``0`` exactly when ``expr`` is identically zero).

    Raises
    ------
    NonRationalError
        If ``expr`` is not rational.
    DerivationError
        If ``expr`` contains ``zoo``, ``nan`` or ``oo``, or its common denominator is identically zero
        (the expression is undefined).
    InvalidValue
        If ``method`` is neither ``"symengine"`` nor ``"sympy"``.

    Examples
    --------
    >>> x = sp.Symbol("x")
    >>> numerator(1 / x - 1 / (x + 1))
    1
    """
    expr = require_rational(expr)
    if expr.has(sp.zoo, sp.nan, sp.oo):
        raise DerivationError(f"{format_value(expr)} is undefined (a division by zero)", expr=expr)
    if method == "symengine":
        import symengine as se

        num, den = se.sympify(expr).as_numer_denom()
        if se.expand(den) == 0:
            raise DerivationError(f"the denominator of {format_value(expr)} is identically zero", expr=expr)
        return sp.sympify(se.expand(num))
    if method == "sympy":
        num, den = sp.together(expr).as_numer_denom()
        if sp.expand(den) == 0:
            raise DerivationError(f"the denominator of {format_value(expr)} is identically zero", expr=expr)
        return sp.expand(num)
    raise InvalidValue(f"unknown zero-test method {method!r}; expected 'symengine' or 'sympy'")


def polynomials(expr: sp.Basic, var: sp.Symbol) -> tuple[sp.Poly, sp.Poly]:
    """``(N, D)``: coprime numerator and denominator polynomials in ``var`` of a rational ``expr`` (exact).

    Parameters
    ----------
    expr : sympy expression
        Rational in ``var`` (floats are made exact); other symbols may appear in the coefficients.
    var : Symbol
        The polynomial variable.

    Returns
    -------
    (Poly, Poly)
        Numerator and denominator after cancellation of common factors.

    Raises
    ------
    DerivationError
        If ``expr`` is not a rational function of ``var``.

    Examples
    --------
    >>> s = sp.Symbol("s")
    >>> polynomials(0.5/(s**2 + s), s)
    (Poly(1, s, domain='ZZ'), Poly(2*s**2 + 2*s, s, domain='ZZ'))
    """
    e = as_exact(sp.sympify(expr))
    num, den = sp.fraction(cancel(e, together=True))
    try:
        return sp.Poly(num, var), sp.Poly(den, var)
    except sp.PolynomialError as exc:
        raise DerivationError(f"{format_value(e)} is not a rational function of {var}: {exc}", expr=e) from None


def cancel(expr, together: bool = False) -> sp.Basic:
    """``sympy.cancel(expr)`` (or of ``sympy.together(expr)``), the same expression, computed in FLINT where it applies.

    A rational function with rational coefficients is cancelled by
    :func:`~hapticsym.derivations.algebra.flint_backend.flint_cancel` (exact multivariate gcds, no
    expansion of the nested expression, the result identical to sympy's); anything else (floats,
    ``I``, radicals, functions, matrices) by ``sympy.cancel``.  The FLINT result depends on the
    rational function only, not on how it is written, so it is also ``sympy.cancel(sympy.together(expr))``
    and ``together`` is then skipped.

    Parameters
    ----------
    expr : sympy expression or number
        The expression to cancel.
    together : bool
        Bring ``expr`` over a common denominator (``sympy.together``) before ``sympy.cancel`` on the
        sympy route.

    Returns
    -------
    sympy expression
        ``sympy.cancel(expr)``, or ``sympy.cancel(sympy.together(expr))`` when ``together``.

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> cancel((x**2 - y**2) / (x - y)), cancel(sp.sqrt(2) * (x**2 - 1) / (x + 1))
    (x + y, sqrt(2)*x - sqrt(2))
    """
    expr = sp.sympify(expr)
    out = flint_cancel(expr)
    if out is not None:
        return out
    return sp.cancel(sp.together(expr) if together else expr)


def is_identically_zero(expr: sp.Basic, method: str = "flint") -> bool:
    """Decide exactly whether the rational function ``expr`` is identically zero.

    Parameters
    ----------
    expr : sympy expression
        A rational function of its symbols (complex coefficients allowed).
    method : {"flint", "symengine", "sympy"}
        Route of the decision (all exact): FLINT's multivariate polynomials (an expression with a
        radical or ``pi`` is decided by symengine), or the numerator expanded by symengine or sympy.

    Returns
    -------
    bool
        True when the numerator of ``expr`` over a common denominator is the zero polynomial.

    Raises
    ------
    NonRationalError
        If ``expr`` is not rational.
    DerivationError
        If ``expr`` is undefined (its common denominator is identically zero).
    InvalidValue
        If ``method`` is not one of the three routes.

    Examples
    --------
    >>> import sympy as sp
    >>> P, C = sp.symbols("P C")
    >>> is_identically_zero(1/(1 + P*C) + P*C/(1 + P*C) - 1)
    True
    >>> is_identically_zero(1/(1 + P*C) - P*C/(1 + P*C) - 1)
    False
    """
    if method == "flint":
        expr = require_rational(expr)
        if expr.has(sp.zoo, sp.nan, sp.oo):
            raise DerivationError(f"{format_value(expr)} is undefined (a division by zero)", expr=expr)
        decided = flint_is_zero(expr)
        if decided is not None:
            return decided
        method = "symengine"
    return numerator(expr, method) == 0


def is_infinite(value: sp.Basic) -> bool:
    """Tell whether ``value`` is one of sympy's infinities (``oo``, ``-oo``, ``zoo``).

    Parameters
    ----------
    value : sympy expression
        A limit or a value.

    Returns
    -------
    bool
        True for ``oo``, ``-oo`` and ``zoo``.

    Examples
    --------
    >>> is_infinite(sp.zoo), is_infinite(sp.Integer(3))
    (True, False)
    """
    return value in (sp.oo, -sp.oo, sp.zoo)


def rational_limit(expr: sp.Basic, var: sp.Symbol, point: sp.Basic) -> sp.Basic:
    """Exact limit of a rational function of ``var`` (other symbols are generic parameters).

    At infinity the limit follows from the degrees and leading coefficients of
    numerator and denominator; at a finite point from the cancelled fraction.
    An unbounded limit is returned as ``zoo`` (complex infinity): the magnitude
    grows without bound.

    Parameters
    ----------
    expr : sympy expression
        Rational in ``var``; the coefficients may be rational functions of other symbols.
    var : Symbol
        The variable that tends to ``point``.
    point : sympy number, ``sp.oo`` or ``-sp.oo``
        Where ``var`` tends.

    Returns
    -------
    sympy expression
        The limit, or ``zoo`` when it is infinite.

    Raises
    ------
    NonRationalError
        If ``expr`` is not rational in ``var``.
    DerivationError
        If the denominator of ``expr`` is identically zero.

    Examples
    --------
    >>> import sympy as sp
    >>> x, a = sp.symbols("x a")
    >>> rational_limit((a*x**2 + 1)/(x**2 + x), x, sp.oo)
    a
    >>> rational_limit(1/x, x, 0)
    zoo
    """
    expr = require_rational(expr, variables=[var])
    # no cancellation needed: a common factor shifts the degrees and lowest orders of both sides alike
    num, den = sp.fraction(sp.together(expr))
    pn = sp.Poly(num, var)
    pd = sp.Poly(den, var)
    if pd.is_zero:
        raise DerivationError(f"the denominator of {format_value(expr)} is identically zero", expr=expr)
    if pn.is_zero:
        return sp.Integer(0)
    if point in (sp.oo, -sp.oo):
        dn, dd = pn.degree(), pd.degree()
        if dn < dd:
            return sp.Integer(0)
        if dn > dd:
            return sp.zoo
        return cancel(pn.LC() / pd.LC())
    # finite point: shift and read the lowest-order coefficients (a series in var - point)
    h = sp.Dummy("h")
    qn = sp.Poly(pn.as_expr().subs(var, point + h), h)
    qd = sp.Poly(pd.as_expr().subs(var, point + h), h)
    on = min(m[0] for m in qn.monoms())
    od = min(m[0] for m in qd.monoms())
    if on > od:
        return sp.Integer(0)
    if on < od:
        return sp.zoo
    return cancel(qn.coeff_monomial(h**on) / qd.coeff_monomial(h**od))


def joint_limit(expr: sp.Basic, variables: Iterable[sp.Symbol], point: sp.Basic) -> sp.Basic:
    """Exact limit of a rational function as several variables approach ``point`` together.

    Each variable is written ``x = 1/h`` (``point = oo``) or ``x = point + h`` and the
    function becomes a rational function ``N(h)/D(h)``.  If ``D(0)`` is not identically
    zero the function is continuous at ``h = 0``: the limit exists along every path and
    equals ``N(0)/D(0)``.  Otherwise the point is irregular and the limit may depend on the
    path; that is reported, not guessed.

    Parameters
    ----------
    expr : sympy expression
        Rational in ``variables``; other symbols are generic parameters.
    variables : iterable of Symbol
        The variables that tend to ``point`` together (one variable: :func:`rational_limit`).
    point : sympy number or ``sp.oo``
        Where they tend.

    Returns
    -------
    sympy expression
        The limit; ``zoo`` when ``D(0) = 0`` but ``N(0) != 0`` along every path (only for one variable).

    Raises
    ------
    NonRationalError
        If ``expr`` is not rational in ``variables``.
    DerivationError
        If the point is irregular for two or more variables.

    Examples
    --------
    >>> import sympy as sp
    >>> x, y, b = sp.symbols("x y b")
    >>> joint_limit(x*y/(1 + b*(x + y) + x*y), (x, y), sp.oo)
    1
    """
    variables = tuple(variables)
    if len(variables) == 1:
        return rational_limit(expr, variables[0], point)
    expr = require_rational(expr, variables=list(variables))
    hs = [sp.Dummy(f"h{i}") for i in range(len(variables))]
    if point in (sp.oo, -sp.oo):
        sub = {x: (1 if point == sp.oo else -1) / h for x, h in zip(variables, hs)}
    else:
        sub = {x: point + h for x, h in zip(variables, hs)}
    num, den = sp.fraction(cancel(expr.xreplace(sub), together=True))
    at0 = dict.fromkeys(hs, 0)
    d0 = cancel(den.xreplace(at0))
    if d0 == 0:
        raise DerivationError(
            f"joint limit of {format_value(expr)} as {', '.join(map(str, variables))} -> {format_value(point)}: "
            "the point is irregular (the denominator vanishes there), so the limit may depend on the path",
            expr=expr, point=point)
    return cancel(num.xreplace(at0) / d0)


def squared_modulus(expr: sp.Basic) -> sp.Basic:
    """``|expr|^2`` as ``expr * conjugate(expr)``, expanded, for an expression in real symbols (no Abs, no sqrt).

    Parameters
    ----------
    expr : sympy expression
        An expression whose symbols are declared real (``conjugate`` then acts on ``I`` only).

    Returns
    -------
    sympy expression
        The expanded product.

    Examples
    --------
    >>> x = sp.Symbol("x", real=True)
    >>> squared_modulus(1 + sp.I * x)
    x**2 + 1
    """
    return sp.expand(expr * sp.conjugate(expr))


def real_coordinates(expr: sp.Basic, complex_symbols: Iterable[sp.Symbol]) -> tuple[sp.Basic, dict]:
    """Rewrite ``expr`` in real coordinates ``x = x_re + j x_im`` of the given complex symbols.

    ``re``, ``im``, ``conjugate`` and even powers of ``Abs`` become rational
    functions of the real coordinates, so sign and magnitude statements can be
    decided with the exact zero test.

    Parameters
    ----------
    expr : sympy expression
        An expression in the complex symbols (and others), with ``re``, ``im``, ``conjugate``, ``Abs``.
    complex_symbols : iterable of Symbol
        The symbols to split; ``x`` becomes ``x_re + I*x_im`` with real ``x_re``, ``x_im``.

    Returns
    -------
    (expression, mapping)
        The rewritten expression and the mapping symbol -> ``x_re + I*x_im``.

    Examples
    --------
    >>> z = sp.Symbol("z")
    >>> expr, mapping = real_coordinates(sp.Abs(z)**2, [z])
    >>> sp.expand(expr)
    z_im**2 + z_re**2
    """
    mapping = {}
    for x in complex_symbols:
        re_ = sp.Symbol(f"{x.name}_re", real=True)
        im_ = sp.Symbol(f"{x.name}_im", real=True)
        mapping[x] = re_ + sp.I * im_
    out = sp.sympify(expr).xreplace(mapping)
    # Abs(e)**(2k) -> (e*conj(e))**k ; re/im via conjugate
    def _abs_pow(e: sp.Basic) -> sp.Basic:
        if e.is_Pow and isinstance(e.base, sp.Abs) and e.exp.is_Integer and e.exp % 2 == 0:
            inner = e.base.args[0]
            return (inner * sp.conjugate(inner)) ** (e.exp // 2)
        return e
    out = out.replace(lambda e: e.is_Pow and isinstance(e.base, sp.Abs), _abs_pow)
    out = out.replace(lambda e: isinstance(e, sp.re), lambda e: (e.args[0] + sp.conjugate(e.args[0])) / 2)
    out = out.replace(lambda e: isinstance(e, sp.im),
                      lambda e: (e.args[0] - sp.conjugate(e.args[0])) / (2 * sp.I))
    return out, mapping

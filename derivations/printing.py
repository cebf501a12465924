"""LaTeX printing, in one place: symbols rendered as the dissertation writes them.

:class:`HapticLatexPrinter` subclasses sympy's ``LatexPrinter``; the text's
notation (``R_d``, ``\\Theta_c``, ``T_{zw}``, ``K^C``, ``j`` for the imaginary
unit, ``\\operatorname{Re}[\\,]``) comes from printer methods, never from string
edits of sympy's output.  :func:`latex_form` renders a whole statement form.
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.latex import LatexPrinter

from .forms import Equivalence, Identity, Inequality, Limit, PoleLocation, ValueClaim

__all__ = ["HapticLatexPrinter", "latex", "latex_form", "SYMBOL_LATEX"]

#: LaTeX of the text's symbols (names not listed use sympy's default rendering).
SYMBOL_LATEX = {
    "R_d": "R_d", "y_d": "y_d", "y_n": "y_n",
    "Theta": r"\Theta", "Theta_c": r"\Theta_c", "Theta_o": r"\Theta_o",
    "Gamma": r"\Gamma", "T_zw": "T_{zw}",
    "G_zw": "G_{zw}", "G_zu": "G_{zu}", "G_yw": "G_{yw}", "G_yu": "G_{yu}",
    "K^C": "K^C", "M_Theta": r"M_\Theta", "M_S": "M_S", "M_T": "M_T",
    "omega": r"\omega", "omega_c": r"\omega_c", "zeta": r"\zeta",
    "U_F": "U_F", "S_K": "S_K", "C_0": "C_0",
    "N_P": "N_P", "D_P": "D_P", "N_R": "N_R", "D_R": "D_R",
}

_MEASURE_LATEX = {
    "damping_ratio": r"\zeta",
    "natural_frequency": r"\omega_n",
    "resonant_frequency": r"\omega_r",
    "peak_frequency": r"\omega_{\mathrm{peak}}",
}


class HapticLatexPrinter(LatexPrinter):
    """sympy ``LatexPrinter`` with the dissertation's notation.

    Examples
    --------
    >>> import sympy as sp
    >>> R_d, P = sp.symbols("R_d P")
    >>> HapticLatexPrinter().doprint(sp.Abs(P/R_d))
    '\\\\left|\\\\frac{P}{R_d}\\\\right|'
    """

    def __init__(self, settings: dict | None = None) -> None:
        base = {"imaginary_unit": "j", "mat_str": "bmatrix", "mat_delim": "", "full_prec": False}
        base.update(settings or {})
        super().__init__(base)

    def _print_Symbol(self, expr: sp.Symbol, style: str = "plain") -> str:
        name = SYMBOL_LATEX.get(expr.name)
        if name is not None:
            return name
        return super()._print_Symbol(expr, style=style)

    def _print_Dummy(self, expr: sp.Dummy) -> str:
        return self._print_Symbol(sp.Symbol(expr.name))

    def _print_Abs(self, expr: sp.Abs, exp: str | None = None) -> str:
        tex = r"\left|" + self._print(expr.args[0]) + r"\right|"
        return f"{tex}^{{{exp}}}" if exp is not None else tex

    def _print_re(self, expr: sp.re, exp: str | None = None) -> str:
        tex = r"\operatorname{Re}\left[" + self._print(expr.args[0]) + r"\right]"
        return f"{tex}^{{{exp}}}" if exp is not None else tex

    def _print_im(self, expr: sp.im, exp: str | None = None) -> str:
        tex = r"\operatorname{Im}\left[" + self._print(expr.args[0]) + r"\right]"
        return f"{tex}^{{{exp}}}" if exp is not None else tex

    def _print_Derivative(self, expr: sp.Derivative) -> str:
        (var, count), = expr.variable_count
        inner = self._print(expr.expr)
        if count == 1:
            return rf"\frac{{d{inner}}}{{d{self._print(var)}}}"
        return rf"\frac{{d^{{{count}}}{inner}}}{{d{self._print(var)}^{{{count}}}}}"

    def _print_ComplexInfinity(self, expr) -> str:
        return r"\infty"


def latex(expr: sp.Basic, **settings) -> str:
    """LaTeX of a sympy expression in the dissertation's notation."""
    return HapticLatexPrinter(settings).doprint(expr)


def _given_suffix(given: tuple) -> str:
    if not given:
        return ""
    parts = [f"{latex(k)} = {latex(v)}" for k, v in given]
    return r", \quad \text{with } " + ", ".join(parts)


def _limit_var(var: sp.Basic) -> str:
    return latex(var)


def latex_form(form: object) -> str:
    """LaTeX of a statement form (see :mod:`hapticsym.derivations.forms`).

    Examples
    --------
    >>> import sympy as sp
    >>> from hapticsym.derivations.forms import Identity
    >>> S, T = sp.symbols("S T")
    >>> latex_form(Identity(S + T, sp.Integer(1)))
    'S + T = 1'
    """
    if isinstance(form, Identity):
        return f"{latex(form.lhs)} = {latex(form.rhs)}{_given_suffix(form.given)}"
    if isinstance(form, Inequality):
        rel = r"\geq" if form.rel == ">=" else r"\leq"
        return f"{latex(form.lhs)} {rel} {latex(form.rhs)}{_given_suffix(form.given)}"
    if isinstance(form, Limit):
        point = r"\infty" if form.point == sp.oo else latex(form.point)
        value = r"\infty" if form.value in (sp.oo, sp.zoo) else latex(form.value)
        lhs = latex(form.expr)
        if form.value in (sp.oo, sp.zoo):
            lhs = r"\left|" + lhs + r"\right|"
        return (rf"\lim_{{{_limit_var(form.var)} \rightarrow {point}}} {lhs} = {value}"
                f"{_given_suffix(form.given)}")
    if isinstance(form, Equivalence):
        return f"{latex(form.left)} \\iff {latex(form.right)}{_given_suffix(form.given)}"
    if isinstance(form, ValueClaim):
        sym = _MEASURE_LATEX.get(form.measure, rf"\mathrm{{{form.measure}}}")
        value = latex(form.value) if not form.value.is_Float else str(form.value)
        unit = rf"\ \mathrm{{{form.unit}}}" if form.unit else ""
        return rf"{sym}\left({latex(form.of)}\right) = {value}{unit}"
    if isinstance(form, PoleLocation):
        maps = ", ".join(latex(m) for m in form.maps)
        return (rf"{latex(form.controller)} = {latex(form.law)} \implies "
                rf"\text{{poles of }} {maps} \text{{ in the OLHP}}")
    raise TypeError(f"no LaTeX rendering for {type(form).__name__}")

r"""LaTeX printing, in one place: symbols rendered as the dissertation writes them.

:class:`HapticLatexPrinter` subclasses sympy's ``LatexPrinter``; the text's
notation (``R_d``, ``\Theta_c``, ``T_{zw}``, ``K^C``, ``j`` for the imaginary
unit, ``\operatorname{Re}[\,]``) comes from printer methods, never from string
edits of sympy's output.  :func:`latex_form` renders a whole statement form.

Text beside the formulas goes through :func:`latex_escape` (plain text for
pdflatex with the default fonts), and :func:`renders_in_amsmath` decides
statically whether a piece of the text's own LaTeX can be set in an
``equation*`` of an amsmath document (see :mod:`hapticsym.checks.publish`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import singledispatch

import sympy as sp
from sympy.printing.latex import LatexPrinter

from hapticsym.derivations.errors import InvalidArgument
from hapticsym.derivations.statements.forms import (
    Equivalence,
    Form,
    FrequencyClaim,
    IdentityClaim,
    Inequality,
    IntegralClaim,
    LimitClaim,
    PoleLocation,
    StepClaim,
    ValueClaim,
)
from hapticsym.derivations.statements.measures import MEASURES, VALUE_MEASURES, TexPieces

__all__ = [
    "HapticLatexPrinter", "latex", "latex_form", "text_form", "latex_escape", "renders_in_amsmath", "SYMBOL_LATEX",
]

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
    "V_11": "V_{11}", "V_12": "V_{12}", "V_21": "V_{21}", "V_22": "V_{22}",
    "H_11": "H_{11}", "H_12": "H_{12}", "H_21": "H_{21}", "H_22": "H_{22}",
    "f_e": "f_e", "y'_d": "y'_d", "tau": r"\tau", "epsilon": r"\varepsilon", "F": "F",
    # Chapters 5-6
    "x_m": "x_m", "x_s": "x_s", "u_m": "u_m", "u_s": "u_s", "f_h": "f_h", "f_h^*": "f_h^*", "f_e^*": "f_e^*",
    "u'_m": "u'_m", "u'_s": "u'_s", "P_m": "P_m", "P_s": "P_s", "P_h": "P_h", "P_e": "P_e",
    "C_m": "C_m", "C_s": "C_s", "C_1": "C_1", "C_4": "C_4", "C'_m": "C'_m", "C'_s": "C'_s",
    "T_m": "T_m", "T_s": "T_s", "T_se": "T_{se}", "T_mh": "T_{mh}", "T_ms": "T_{ms}",
    "Theta_h": r"\Theta_h", "Theta_e": r"\Theta_e", "Theta^*": r"\Theta^*", "Phi_h": r"\Phi_h", "Phi_e": r"\Phi_e",
    "Theta_h^oo": r"\lim_{|T_{ms}| \rightarrow \infty} \Theta_h", "P_e/T_ms": r"\frac{P_e}{T_{ms}}",
    "x_m/f_h": "x_m/f_h", "x_m/f_e^*": "x_m/f_e^*", "x_s/f_h": "x_s/f_h", "x_s/f_e^*": "x_s/f_e^*",
    "x_m/f_h^*": "x_m/f_h^*", "x_s/f_h^*": "x_s/f_h^*", "x_m/f_e^*|h": "x_m/f_e^*", "x_s/f_e^*|h": "x_s/f_e^*",
    "a_l": "a_l", "a_u": "a_u", "J_m": "J_m", "J_s": "J_s", "z_Theta": r"z_\Theta", "z_Phi": r"z_\Phi",
    **{f"T_ff{i}{j}": f"T_{{ff,{i}{j}}}" for i in (1, 2) for j in (1, 2)},
    **{f"T'_ff{i}{j}": f"T'_{{ff,{i}{j}}}" for i in (1, 2) for j in (1, 2)},
    **{f"S_{i}{j}": f"S_{{{i}{j}}}" for i in (1, 2) for j in (1, 2)},
    **{f"S^*_{i}{j}": f"S^*_{{{i}{j}}}" for i in (1, 2) for j in (1, 2)},
}

_LONG_RATIONAL_DIGITS = 24


class HapticLatexPrinter(LatexPrinter):
    r"""sympy ``LatexPrinter`` with the dissertation's notation.

    Examples
    --------
    >>> import sympy as sp
    >>> R_d, P = sp.symbols("R_d P")
    >>> HapticLatexPrinter().doprint(sp.Abs(P/R_d))
    '\\left|\\frac{P}{R_d}\\right|'
    """

    def __init__(self, settings: dict | None = None) -> None:
        base = {"imaginary_unit": "j", "mat_str": "bmatrix", "mat_delim": "", "full_prec": False}
        base.update(settings or {})
        super().__init__(base)

    def doprint(self, expr) -> str:
        """LaTeX of ``expr``; rationals with more than 24 digits print to 12 significant digits.

        Such rationals only come from data (the 40-digit pi of Section 4.4); the exact
        values stay in the records and in the JSON output.

        Parameters
        ----------
        expr : Basic or MatrixBase or object
            What to print (anything sympy's printer accepts).

        Returns
        -------
        str
            The LaTeX, in the dissertation's notation.
        """
        if isinstance(expr, (sp.Basic, sp.MatrixBase)):
            long = {r: sp.Float(r, 12) for r in expr.atoms(sp.Rational)
                    if len(str(abs(r.p))) + len(str(r.q)) > _LONG_RATIONAL_DIGITS}
            if long:
                expr = expr.xreplace(long)
        return super().doprint(expr)

    def _print_Symbol(self, expr: sp.Symbol, style: str = "plain") -> str:
        name = SYMBOL_LATEX.get(expr.name)
        if name is not None:
            return name
        return super()._print_Symbol(expr, style=style)

    def _print_Identity(self, expr: sp.Identity) -> str:
        return "I"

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

    def _print_Phase(self, expr) -> str:
        return rf"\arg {self._print(expr.args[0])}"

    def _print_ORHPZeroSum(self, expr) -> str:
        # the text's names: zeta_i for the ORHP zeros of Theta (7.5), z_i otherwise (7.2)
        root = r"\zeta" if str(expr.args[0]) == "Theta" else "z"
        return rf"\sum_{{i}} \operatorname{{Re}} {root}_i\left[{self._print(expr.args[0])}\right]"

    def _print_AxisSup(self, expr) -> str:
        f, lo, hi = (self._print(a) for a in expr.args)
        return rf"\sup_{{{lo} \leq \omega \leq {hi}}} \left({f}\right)"

    def _print_ORHPPoleSum(self, expr) -> str:
        return rf"\sum_{{i}} \operatorname{{Re}} p_i\left[{self._print(expr.args[0])}\right]"

    def _print_ComplexInfinity(self, expr) -> str:
        return r"\infty"


def latex(expr: sp.Basic, **settings) -> str:
    """LaTeX of a sympy expression in the dissertation's notation.

    Parameters
    ----------
    expr : Basic
        The expression (or matrix).
    **settings : object
        Settings of sympy's ``LatexPrinter`` (e.g. ``mul_symbol``), over the defaults of
        :class:`HapticLatexPrinter`.

    Returns
    -------
    str
        The LaTeX.

    Examples
    --------
    >>> import sympy as sp
    >>> latex(sp.Symbol("R_d"))
    'R_d'
    """
    return HapticLatexPrinter(settings).doprint(expr)


def _given_suffix(given: tuple) -> str:
    if not given:
        return ""
    parts = [f"{latex(k)} = {latex(v)}" for k, v in given]
    return r", \quad \text{with } " + ", ".join(parts)


def _given_inline(given: tuple) -> str:
    if not given:
        return ""
    return r"\,\big|_{" + ", ".join(f"{latex(k)} = {latex(v)}" for k, v in given) + "}"


def _hz(x) -> str:
    return r"\infty" if x is None else latex(sp.sympify(x))


def _latex_frequency(form) -> str:
    """LaTeX of a frequency claim: the pieces rendered here, set by its measure's template.

    The templates are the table of :mod:`hapticsym.derivations.statements.measures`.
    """
    lo, hi = form.band
    val = form.value
    pieces = TexPieces(
        magnitude=r"\left|" + latex(form.quantity) + r"(j\omega)\right|",
        relation={"<": "<", ">": ">", "approx": r"\approx", "==": "=", "in": r"\in"}[form.relation],
        band=rf"f \in [{_hz(lo or 0)}, {_hz(hi)}]\ \mathrm{{Hz}}",
        at=_hz(lo),
        value=(r"\left[" + ", ".join(latex(sp.sympify(v)) for v in val) + r"\right]"
               if isinstance(val, tuple) else latex(sp.sympify(val))),
        quantity=latex(form.quantity),
        level=latex(form.level),
        other=latex(form.other[0]) if form.other else "",
        other_given=_given_inline(form.other[1]) if form.other else "",
        negation="" if form.value else r"\text{not }",
        versus_other=form.relation != "==",
    )
    return MEASURES[form.measure].template(pieces) + _given_suffix(form.given)


def _limit_var(var: sp.Basic) -> str:
    return latex(var)


def latex_form(form: Form) -> str:
    r"""LaTeX of a statement form (see :mod:`hapticsym.derivations.statements.forms`).

    Parameters
    ----------
    form : Form
        Any statement form (:class:`~hapticsym.derivations.statements.forms.IdentityClaim`,
        :class:`~hapticsym.derivations.statements.forms.Inequality`, ...).

    Returns
    -------
    str
        The LaTeX of the whole statement, with its substitutions (``\quad \text{with } ...``).

    Examples
    --------
    >>> import sympy as sp
    >>> from hapticsym.derivations.statements.forms import IdentityClaim
    >>> S, T = sp.symbols("S T")
    >>> latex_form(IdentityClaim(S + T, sp.Integer(1)))
    'S + T = 1'
    """
    if isinstance(form, IdentityClaim):
        return f"{latex(form.lhs)} = {latex(form.rhs)}{_given_suffix(form.given)}"
    if isinstance(form, Inequality):
        rel = r"\geq" if form.rel == ">=" else r"\leq"
        return f"{latex(form.lhs)} {rel} {latex(form.rhs)}{_given_suffix(form.given)}"
    if isinstance(form, LimitClaim):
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
        sym = VALUE_MEASURES[form.measure].symbol
        value = latex(form.value)  # floats as printed: 1.05, not 1.05000000000000
        unit = rf"\ \mathrm{{{form.unit}}}" if form.unit else ""
        return rf"{sym}\left({latex(form.of)}\right) = {value}{unit}"
    if isinstance(form, FrequencyClaim):
        return _latex_frequency(form)
    if isinstance(form, StepClaim):
        def dev(pair):
            (q1, g1), (q2, g2) = pair
            return (rf"\max_t \left|y\left[{latex(q1)}{_given_inline(g1)}\right] - "
                    rf"y\left[{latex(q2)}{_given_inline(g2)}\right]\right|")
        rel = "<" if form.relation == "<" else ">"
        rhs = dev(form.second) if isinstance(form.second, tuple) else latex(sp.sympify(form.second))
        return f"{dev(form.first)} {rel} {rhs}"
    if isinstance(form, IntegralClaim):
        rel = {"==": "=", ">=": r"\geq", "<=": r"\leq"}[form.rel]
        return f"{latex(form.lhs)} {rel} {latex(form.rhs)}{_given_suffix(form.given)}"
    if isinstance(form, PoleLocation):
        maps = ", ".join(latex(m) for m in form.maps)
        return (rf"{latex(form.controller)} = {latex(form.law)} \implies "
                rf"\text{{poles of }} {maps} \text{{ in the OLHP}}")
    raise InvalidArgument(f"no LaTeX rendering for {type(form).__name__}")


# --- plain-text one-liners ----------------------------------------------------------------------------

def _text_where(given: tuple) -> str:
    return (" with " + ", ".join(f"{k} := {sp.sstr(v)}" for k, v in given)) if given else ""


@singledispatch
def _text(form: object) -> str:
    raise InvalidArgument(f"no text rendering for {type(form).__name__}")


@_text.register
def _text_identity(form: IdentityClaim) -> str:
    return f"{sp.sstr(form.lhs)} = {sp.sstr(form.rhs)}{_text_where(form.given)}"


@_text.register
def _text_inequality(form: Inequality) -> str:
    return f"{sp.sstr(form.lhs)} {form.rel} {sp.sstr(form.rhs)}{_text_where(form.given)}"


@_text.register
def _text_limit(form: LimitClaim) -> str:
    st = sp.sstr
    return f"{st(form.expr)} -> {st(form.value)} as {st(form.var)} -> {st(form.point)}{_text_where(form.given)}"


@_text.register
def _text_equivalence(form: Equivalence) -> str:
    return f"{sp.sstr(form.left)} <=> {sp.sstr(form.right)}{_text_where(form.given)}"


@_text.register
def _text_value(form: ValueClaim) -> str:
    return f"{form.measure} of {sp.sstr(form.of)} = {sp.sstr(form.value)}"


@_text.register
def _text_pole_location(form: PoleLocation) -> str:
    return f"{form.controller} := {sp.sstr(form.law)} makes {', '.join(map(sp.sstr, form.maps))} stable"


@_text.register
def _text_integral(form: IntegralClaim) -> str:
    return f"{sp.sstr(form.lhs)} {form.rel} {sp.sstr(form.rhs)}{_text_where(form.given)}"


@_text.register
def _text_frequency(form: FrequencyClaim) -> str:
    st = sp.sstr
    lo, hi = form.band
    val = form.value
    value = "[" + ", ".join(st(v) for v in val) + "]" if isinstance(val, tuple) else st(val)
    other = st(form.other[0]) + _text_where(form.other[1]) if form.other else ""
    quantity = st(form.quantity) if getattr(form.quantity, "is_Atom", False) else f"({st(form.quantity)})"
    pieces = {
        "quantity": quantity, "relation": form.relation, "value": value,
        "band": f"[{st(lo or 0)}, {'oo' if hi is None else st(hi)}] Hz", "at": st(lo), "level": st(form.level),
        "compared": f"that of {other}" if form.relation != "==" else value,
        "negation": "" if form.value else "not ",
    }
    tolerance = f" (tolerance {st(form.tolerance)})" if form.tolerance != 0 else ""
    return MEASURES[form.measure].text.format(**pieces) + tolerance + _text_where(form.given)


@_text.register
def _text_step(form: StepClaim) -> str:
    def deviation(pair: tuple) -> str:
        (q1, g1), (q2, g2) = pair
        return f"step deviation({sp.sstr(q1)}{_text_where(g1)}; {sp.sstr(q2)}{_text_where(g2)})"

    rhs = deviation(form.second) if isinstance(form.second, tuple) else sp.sstr(form.second)
    return f"{deviation(form.first)} {form.relation} {rhs} for t in [0, {sp.sstr(form.horizon)}] s"


def text_form(form: Form) -> str:
    """A one-line plain-text rendering of a statement form (for listings, e.g. of mutants).

    Expressions are in sympy's string form; ``with k := v, ...`` lists the substitutions.  A
    frequency claim is worded by its measure's row of
    :data:`~hapticsym.derivations.statements.measures.MEASURES`.

    Parameters
    ----------
    form : Form
        Any statement form of :mod:`hapticsym.derivations.statements.forms`.

    Returns
    -------
    str

    Raises
    ------
    InvalidArgument
        If ``form`` is not a statement form.

    Examples
    --------
    >>> import sympy as sp
    >>> from hapticsym.derivations.statements.forms import FrequencyClaim, IdentityClaim
    >>> text_form(IdentityClaim(sp.Symbol("S") + sp.Symbol("T"), sp.Integer(1)))
    'S + T = 1'
    >>> text_form(FrequencyClaim(sp.Symbol("S"), "band", "<", 2, band=(None, 10)))
    '|S(jw)| < 2 for all f in [0, 10] Hz'
    """
    return _text(form)


# --- plain text and the text's own LaTeX -------------------------------------------------------------

_TEXT_ESCAPES = {
    "\\": r"\textbackslash{}", "{": r"\{", "}": r"\}", "$": r"\$", "&": r"\&", "#": r"\#", "%": r"\%",
    "_": r"\_", "^": r"\textasciicircum{}", "~": r"\textasciitilde{}",
    # not in the OT1 text fonts: typeset as math symbols
    "<": r"\ensuremath{<}", ">": r"\ensuremath{>}", "|": r"\ensuremath{|}",
    "…": r"\ldots{}", "–": "--", "—": "---", "‘": "`", "’": "'", "“": "``", "”": "''",
    "±": r"\ensuremath{\pm}", "×": r"\ensuremath{\times}", "≤": r"\ensuremath{\leq}", "≥": r"\ensuremath{\geq}",
    "≠": r"\ensuremath{\neq}", "→": r"\ensuremath{\rightarrow}", "∞": r"\ensuremath{\infty}",
    "Θ": r"\ensuremath{\Theta}", "Γ": r"\ensuremath{\Gamma}", "Φ": r"\ensuremath{\Phi}",
    "ω": r"\ensuremath{\omega}", "ζ": r"\ensuremath{\zeta}", "ε": r"\ensuremath{\varepsilon}",
    "δ": r"\ensuremath{\delta}", "τ": r"\ensuremath{\tau}", "γ": r"\ensuremath{\gamma}", "π": r"\ensuremath{\pi}",
}


def latex_escape(text: str) -> str:
    r"""Escape plain text for a LaTeX text-mode paragraph (OT1 fonts, pdflatex).

    Every character special to TeX is replaced by the command that prints it;
    ``<``, ``>`` and ``|`` (absent from the OT1 text fonts) and the Greek
    letters and symbols the notes use are set as math symbols.

    Parameters
    ----------
    text : str
        Plain text (a statement, a note, a counterexample).

    Returns
    -------
    str
        LaTeX that typesets ``text`` verbatim.

    Raises
    ------
    InvalidArgument
        If ``text`` is not a string.

    Examples
    --------
    >>> latex_escape("|S(jw)| <= M_S, 50% & R_d^-1")
    '\\ensuremath{|}S(jw)\\ensuremath{|} \\ensuremath{<}= M\\_S, 50\\% \\& R\\_d\\textasciicircum{}-1'
    """
    if not isinstance(text, str):
        raise InvalidArgument(f"latex_escape() takes a str, got {type(text).__name__} {text!r}")
    return "".join(_TEXT_ESCAPES.get(ch, ch) for ch in text)


#: control words that amsmath + amssymb define in math mode (the set the text's equations draw on)
AMSMATH_COMMANDS = frozenset("""
    alpha beta gamma delta epsilon varepsilon zeta eta theta vartheta iota kappa lambda mu nu xi pi varpi
    rho varrho sigma varsigma tau upsilon phi varphi chi psi omega
    Gamma Delta Theta Lambda Xi Pi Sigma Upsilon Phi Psi Omega
    frac dfrac tfrac sqrt left right big Big bigg Bigg bigl bigr Bigl Bigr quad qquad text mathrm mathbf mathit
    mathcal mathbb operatorname boldsymbol displaystyle textstyle
    triangleq leq geq le ge neq ne ll gg approx sim simeq equiv propto rightarrow leftarrow to Rightarrow
    Leftarrow leftrightarrow implies iff mapsto infty forall exists in notin subset subseteq cup cap setminus
    emptyset sum prod int oint lim limsup liminf sup inf max min log ln exp sin cos tan arg det deg
    cdot cdots ldots dots vdots ddots times pm mp partial nabla angle prime ast star circ bullet colon mid
    vert Vert lvert rvert lVert rVert langle rangle hat bar tilde dot ddot vec overline underline overset
    underset stackrel begin end tag notag nonumber Re Im
""".split())

#: environments allowed inside an equation
AMSMATH_ENVIRONMENTS = frozenset(("bmatrix", "pmatrix", "vmatrix", "Vmatrix", "matrix", "smallmatrix",
                                  "aligned", "gathered", "cases"))

_TOKEN = re.compile(r"\\(?:[A-Za-z]+|.)|[{}&$%#]|\\\Z", re.DOTALL)
_ENV_ARG = re.compile(r"\s*\{([A-Za-z*]+)\}")
_SPACING = frozenset((r"\/", r"\,", r"\;", r"\:", r"\!", "\\ ", r"\{", r"\}", r"\|"))


@dataclass
class _MathScan:
    """The state of :func:`renders_in_amsmath` along the tokens of ``tex``."""

    tex: str
    depth: int = 0  # open braces
    envs: list = field(default_factory=list)  # open environments
    lefts: int = 0  # open \left
    tags: int = 0
    pos: int = 0  # the end of the last environment name read

    def accepts(self, m: re.Match) -> bool:
        """Whether the token ``m`` may stand here (and the state after it)."""
        tok = m.group(0)
        if tok in ("$", "%", "#"):
            return False
        if tok == "{":
            self.depth += 1
            return True
        if tok == "}":
            self.depth -= 1
            return self.depth >= 0
        if tok in ("&", "\\\\"):  # a column or a row break: only inside an environment
            return bool(self.envs)
        if tok.startswith("\\") and tok[1:].isalpha():
            return self._command(tok[1:], m.end())
        return not tok.startswith("\\") or tok in _SPACING

    def _command(self, name: str, end: int) -> bool:
        if name not in AMSMATH_COMMANDS:
            return False
        if name in ("begin", "end"):
            return self._environment(name, end)
        if name == "left":
            self.lefts += 1
        elif name == "right":
            self.lefts -= 1
            return self.lefts >= 0
        elif name == "tag":
            self.tags += 1
            return not self.envs and self.tags <= 1
        return True

    def _environment(self, name: str, end: int) -> bool:
        arg = _ENV_ARG.match(self.tex, end)
        if arg is None or arg.group(1) not in AMSMATH_ENVIRONMENTS:
            return False
        self.pos = arg.end()
        if name == "begin":
            self.envs.append(arg.group(1))
            return True
        return bool(self.envs) and self.envs.pop() == arg.group(1)


def renders_in_amsmath(tex: str) -> bool:
    r"""Whether ``tex`` compiles inside an ``equation*`` of a document with amsmath and amssymb.

    A static test, so a document can show the text's own LaTeX rendered when
    it is safe and verbatim otherwise: only the control words of
    :data:`AMSMATH_COMMANDS`, balanced braces, ``\left``/``\right`` pairs and
    environments of :data:`AMSMATH_ENVIRONMENTS`, ``&`` only inside an
    environment, ``\tag`` only outside, and none of ``$ % #``.

    Parameters
    ----------
    tex : str
        Math-mode LaTeX.

    Returns
    -------
    bool

    Examples
    --------
    >>> renders_in_amsmath(r"R \triangleq \frac{P}{1 + PC}. \quad (2.4)")
    True
    >>> renders_in_amsmath(r"\frac{P}{R_d")
    False
    >>> renders_in_amsmath(r"\mycommand{x}")
    False
    """
    if not isinstance(tex, str) or not tex.strip():
        return False
    scan = _MathScan(tex)
    for m in _TOKEN.finditer(tex):
        if m.start() < scan.pos:  # inside an environment name already consumed
            continue
        if not scan.accepts(m):
            return False
    return scan.depth == 0 and not scan.envs and scan.lefts == 0

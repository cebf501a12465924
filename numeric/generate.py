"""Generator of :mod:`hapticsym.numeric._generated_kernels` from the verified derivations.

Each kernel is one expression the checks verify: a quantity of a model context resolved in its
primitives (``get_context("haptic").expr(Theta)``, the solved response and the definition (2.5)), or
the derived form of a catalog record (the bound (3.8) as the triangle-inequality calculus derives
it, the distortion (4.12) as :func:`~hapticsym.derivations.recipes.derive.express` eliminates the coupler).
Nothing is typed in here except which expression feeds which kernel.

The expressions are printed by :class:`KernelPrinter`, a sympy ``PythonCodePrinter`` restricted to
``+ - * /``, integer powers (written as products) and ``abs``: the printed code refers to no module
at all (the ``modules=`` mapping of the code is empty), so one body serves numpy arrays, Python and
numpy scalars and numba (which compiles it into a ufunc).  Common subexpressions are shared with
``sympy.cse``.  Each kernel also records its expression as a string (exact rationals), from which
the parametric route (:mod:`hapticsym.numeric.rational`) rebuilds the closed loop exactly without
deriving anything, and, for complex kernels, the denominator (to tell a closed-loop pole from an
overflow).

``hapticsym kernels`` writes the module; ``hapticsym kernels --check`` compares the module on disk
with what the current derivations produce and fails on any difference.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from hapticsym.derivations.errors import DerivationError

__all__ = ["magnitude_args", "KernelSpec", "KernelPrinter", "SPECS", "generate_source", "generated_path",
           "write_kernels", "check_kernels"]

MODULE_NAME = "_generated_kernels.py"


@dataclass(frozen=True)
class KernelSpec:
    """One generated kernel.

    Parameters
    ----------
    name : str
        Python name of the kernel in the generated module.
    label : str
        The dissertation's equation label(s), e.g. ``"(2.5)"``.
    summary : str
        One line: what the kernel computes.
    args : tuple of (python name, sympy Symbol)
        Arguments, in order, and the symbols of the expression they stand for.
    source : callable returning (expression, provenance)
        Computes the verified expression (in the symbols of ``args``) and says where it comes from.
    real_args : tuple of str
        Arguments that are real numbers (bounds), the others are complex frequency responses.
    real_output : bool
        The kernel returns a real number (a magnitude bound).
    meanings : tuple of (python name, str)
        What an argument stands for in this kernel's docstring, where it differs from
        :data:`ARGUMENTS` (``epsilon`` of (4.14) is not ``epsilon`` of Proposition 6.2.1).
    """

    name: str
    label: str
    summary: str
    args: tuple
    source: Callable[[], tuple[sp.Basic, str]] = field(compare=False)
    real_args: tuple = ()
    real_output: bool = False
    meanings: tuple = ()


#: what each kernel argument stands for (the generated docstrings' Parameters sections)
ARGUMENTS = {
    "P": "Device P(jw) (2.1).",
    "C": "Controller C(jw), in negative feedback u = -C(y + n) (2.2).",
    "R_d": "Virtual environment R_d(jw) (2.3).",
    "M_Theta": "Specification |Theta(jw)| <= M_Theta (Section 3.2), 0 <= M_Theta < 1.",
    "M_S": "Specification |S(jw)| <= M_S (Section 3.2).",
    "M_T": "Specification |T(jw)| <= M_T (Section 3.2), 0 <= M_T < 1 for the lower bound.",
    "H11": "Hybrid matrix entry y/f (4.4).",
    "H12": "Hybrid matrix entry y/y'_d (4.4).",
    "H21": "Hybrid matrix entry f_e/f (4.4).",
    "H22": "Hybrid matrix entry f_e/y'_d (4.4).",
    "epsilon": "Lower bound on |R_d(jw)| of the class (4.14), positive.",
    "P_m": "Master P_m(jw) (5.1).",
    "P_s": "Slave P_s(jw) (5.2).",
    "C_m": "Controller entry C_m (5.5), positive feedback u = C x.",
    "C_4": "Controller entry C_4 (5.5).",
    "C_1": "Controller entry C_1 (5.5).",
    "C_s": "Controller entry C_s (5.5).",
    "T_m": "Shaped master T_m (5.7).",
    "T_s": "Shaped slave T_s (5.8).",
    "A": "Motion scaling A of the virtual coupler (5.9).",
    "B": "Gain B of the virtual coupler (5.9).",
    "P_e": "Environment P_e (5.4).",
    "P_h": "Operator P_h (5.3).",
    "m": "Largest environment magnitude |P_e(jw)| <= m of the class (Proposition 6.2.1), positive.",
}


class KernelPrinter(PythonCodePrinter):
    """Python code of a rational expression using arithmetic and ``abs`` only.

    Integer powers are written as products (``x*x``, ``1/(x*x*x)``), which numpy and numba
    evaluate faster and at least as accurately as ``x**n`` for complex ``x``.

    Parameters
    ----------
    names : dict of sympy.Symbol to str
        The Python name printed for each symbol (others print as their sympy name).

    Raises
    ------
    DerivationError
        On printing a non-integer power.
    """

    def __init__(self, names: dict[sp.Symbol, str]) -> None:
        super().__init__({"standard": "python3", "fully_qualified_modules": False})
        self._names = names

    def _print_Symbol(self, expr: sp.Symbol) -> str:
        return self._names.get(expr, expr.name)

    def _print_Abs(self, expr: sp.Abs) -> str:
        return f"abs({self._print(expr.args[0])})"

    def _print_Pow(self, expr: sp.Pow, rational: bool = False) -> str:
        b, e = expr.base, expr.exp
        if not e.is_Integer:
            raise DerivationError(f"kernel printer: non-integer power {expr}")
        n = int(e)
        base = self.parenthesize(b, 100)
        prod = "*".join([base] * abs(n))
        if n > 0:
            return prod if n == 1 else f"({prod})"
        return f"1/{base}" if n == -1 else f"1/({prod})"

    def _print_Integer(self, expr: sp.Integer) -> str:
        return str(int(expr))


class LoopPrinter(KernelPrinter):
    """:class:`KernelPrinter` for the point loops: every division printed as ``_quotient(a, b, careful)``.

    The generated module defines ``_quotient(a, b, careful)`` as ``a / b``; under numba it is
    overloaded by a complex division in real arithmetic (:mod:`hapticsym.numeric._loops_numba`).

    Parameters
    ----------
    names : dict of sympy.Symbol to str
        The Python name printed for each symbol (others print as their sympy name).

    Raises
    ------
    DerivationError
        On printing a non-integer power.
    """

    def _print_Mul(self, expr: sp.Mul) -> str:
        num, den = [], []
        for f in sp.Mul.make_args(expr):
            if f.is_Pow and f.exp.is_Integer and f.exp < 0:
                den.append(sp.Pow(f.base, -f.exp))
            elif f.is_Rational and f.q != 1:
                num.append(sp.Integer(f.p))
                den.append(sp.Integer(f.q))
            else:
                num.append(f)
        if not den:
            return super()._print_Mul(expr)
        return f"_quotient({self._print(sp.Mul(*num))}, {self._print(sp.Mul(*den))}, careful)"

    def _print_Pow(self, expr: sp.Pow, rational: bool = False) -> str:
        if expr.exp.is_Integer and expr.exp < 0:
            return f"_quotient(1.0, {self._print(sp.Pow(expr.base, -expr.exp))}, careful)"
        return super()._print_Pow(expr, rational)


_ALLOWED = (sp.Add, sp.Mul, sp.Pow, sp.Symbol, sp.Rational, sp.Abs)


def _require_printable(name: str, expr: sp.Basic) -> None:
    for node in sp.preorder_traversal(expr):
        if not isinstance(node, _ALLOWED) and not (isinstance(node, sp.Number) and node.is_Rational):
            raise DerivationError(f"kernel {name!r}: the expression contains {node!r} ({type(node).__name__}), "
                                  "which a generated kernel cannot evaluate; expected a rational function")
        if isinstance(node, sp.Pow) and not node.exp.is_Integer:
            raise DerivationError(f"kernel {name!r}: non-integer power {node}")


# ---------------------------------------------------------------- the expressions
def _quantity(context: str, symbol_name: str) -> Callable[[], tuple[sp.Basic, str]]:
    def source() -> tuple[sp.Basic, str]:
        from hapticsym.derivations.models.context_registry import get_context

        ctx = get_context(context)
        sym = next(q for q in ctx.quantities if q.name == symbol_name)
        return ctx.expr(sym), f"context {context!r}: {symbol_name} ({ctx.origin(sym)}) resolved in the primitives"
    return source


def _record(key: str, side: str = "rhs") -> Callable[[], tuple[sp.Basic, str]]:
    def source() -> tuple[sp.Basic, str]:
        from hapticsym.derivations.statements.registry import get, records

        records()
        rec = get(key)
        derived = rec.derived
        if derived is None:  # pragma: no cover - the catalog gives every listed record a derived form
            raise DerivationError(f"record {key!r} has no derived form")
        expr = getattr(derived, side)
        given = dict(getattr(derived, "given", ()))
        return expr, f"record {key!r} {rec.label}: {side} of the derived form ({type(derived).__name__})" + (
            f", given {', '.join(f'{k} = {v}' for k, v in given.items())}" if given else "")
    return source


def _haptic_args(*names: str) -> tuple:
    """``((name, Symbol(name)), ...)``: arguments named as their symbols."""
    return tuple((n, sp.Symbol(n)) for n in names)


def _specs() -> tuple[KernelSpec, ...]:
    from hapticsym.derivations.models.coupler import H11, H12, H21, H22, epsilon
    from hapticsym.derivations.symbols import M_S, M_T, M_Theta, P, R_d

    H = (("H11", H11), ("H12", H12), ("H21", H21), ("H22", H22))
    out = [
        KernelSpec("rendered_environment", "(2.4)", "rendered environment R = y/f of the haptic loop",
                   _haptic_args("P", "C"), _quantity("haptic", "R")),
        KernelSpec("distortion", "(2.5)", "distortion Theta = (R - R_d)/R_d",
                   _haptic_args("P", "C", "R_d"), _quantity("haptic", "Theta")),
        KernelSpec("sensitivity", "(2.13)", "Bode sensitivity S = 1/(1 + PC)",
                   _haptic_args("P", "C"), _quantity("haptic", "S")),
        KernelSpec("complementary_sensitivity", "(2.16)", "complementary sensitivity T = PC/(1 + PC)",
                   _haptic_args("P", "C"), _quantity("haptic", "T")),
        KernelSpec("open_loop_distortion", "(3.14)", "open-loop distortion Theta_o = (P - R_d)/R_d",
                   _haptic_args("P", "R_d"), _quantity("haptic", "Theta_o")),
        KernelSpec("tradeoff_severity", "(3.12)", "tradeoff severity Gamma of the haptic model-matching plant",
                   _haptic_args("P", "R_d"), _quantity("haptic", "Gamma")),
        KernelSpec("environment_upper_bound_s", "(3.8)", "upper bound on |R_d| from |Theta| <= M_Theta, |S| <= M_S",
                   (("P", P), ("M_Theta", M_Theta), ("M_S", M_S)), _record("haptic.environment_upper_bound_s"),
                   real_args=("M_Theta", "M_S"), real_output=True),
        KernelSpec("environment_upper_bound_t", "(3.10)", "upper bound on |R_d| from |Theta| <= M_Theta, |T| <= M_T",
                   (("P", P), ("M_Theta", M_Theta), ("M_T", M_T)), _record("haptic.environment_upper_bound_t"),
                   real_args=("M_Theta", "M_T"), real_output=True),
        KernelSpec("environment_lower_bound_t", "(3.11)", "lower bound on |R_d| from |Theta| <= M_Theta, |T| <= M_T",
                   (("P", P), ("M_Theta", M_Theta), ("M_T", M_T)), _record("haptic.environment_lower_bound_t"),
                   real_args=("M_Theta", "M_T"), real_output=True),
        KernelSpec("coupler_distortion", "(4.12)", "distortion Theta_c of the coupled loop from the hybrid matrix",
                   (*H, ("R_d", R_d)), _record("coupler.distortion")),
        KernelSpec("cancellation_coupler_distortion", "(4.13)", "distortion Theta_c of a coupler with H22 = 0",
                   (*H[:3], ("R_d", R_d)), _record("coupler.cancellation_distortion")),
        KernelSpec("coupler_distortion_bound", "(4.15)",
                   "bound on |Theta_c| of a cancellation coupler over |R_d| >= epsilon",
                   (*H[:3], ("epsilon", epsilon)), _record("coupler.distortion_bound"),
                   real_args=("epsilon",), real_output=True),
    ]
    out.extend(_teleoperation_specs())
    return tuple(out)


def _teleoperation_specs() -> list[KernelSpec]:
    """Kernels of Chapters 5-6 from the contexts ``teleop_hardware`` and ``teleoperator``."""
    from hapticsym.derivations.models import teleoperation as tp

    def args(*names: str) -> tuple:
        return tuple((n, getattr(tp, n)) for n in names)

    hw = args("P_m", "P_s", "C_m", "C_4", "C_1", "C_s")
    design = args("T_m", "T_s", "A", "B")
    out = []
    for i in (1, 2):
        for j in (1, 2):
            e = f"{i}{j}"
            out += [
                KernelSpec(f"free_free_{e}", "(6.3)", f"free-free dynamics T_ff[{e}] of the hardware loop",
                           hw, _quantity("teleop_hardware", f"T_ff{e}")),
                KernelSpec(f"output_sensitivity_{e}", "(6.1)", f"output sensitivity S[{e}] of the hardware loop",
                           hw, _quantity("teleop_hardware", f"S_{e}")),
                KernelSpec(f"teleoperator_free_free_{e}", "(6.5)",
                           f"free-free dynamics T_ff[{e}] in the design parameters", design,
                           _quantity("teleoperator", f"T_ff{e}")),
                KernelSpec(f"teleoperator_sensitivity_{e}", "(6.6)",
                           f"output sensitivity S[{e}] in the design parameters", (*design, *args("P_m", "P_s")),
                           _quantity("teleoperator", f"S_{e}")),
                KernelSpec(f"s_star_{e}", "(6.7)", f"S*[{e}], the sensitivity as B -> oo",
                           args("T_m", "T_s", "A", "P_m", "P_s"), _quantity("teleoperator", f"S^*_{e}")),
            ]
    out += [
        KernelSpec("transparency_h", "(5.11), (5.16)", "distortion Theta_h of the teleoperator (response to f_h)",
                   args("T_m", "T_s", "P_e", "B", "A"), _quantity("teleoperator", "Theta_h")),
        KernelSpec("transparency_e", "(5.12), (5.17)", "distortion Theta_e of the teleoperator (response to f_e^*)",
                   args("T_m", "T_s", "P_e", "B", "A"), _quantity("teleoperator", "Theta_e")),
        KernelSpec("tracking_h", "(5.15), (5.30)", "tracking error Phi_h = (x_m - x_s)/f_h^*",
                   args("T_m", "T_s", "P_h", "P_e", "B", "A"), _quantity("teleoperator", "Phi_h")),
        KernelSpec("tracking_e", "(5.15), (5.31)", "tracking error Phi_e = (x_m - x_s)/f_e^*",
                   args("T_m", "T_s", "P_h", "P_e", "B", "A"), _quantity("teleoperator", "Phi_e")),
        KernelSpec("theta_star", "(5.20)", "Theta*, the limit of Theta_h and Theta_e as |B| -> oo (A = 1)",
                   args("T_m", "T_s", "P_e"), _quantity("teleoperator", "Theta^*")),
        KernelSpec("rigid_coupling", "(5.22)", "rigidly coupled shaped master and slave T_ms = T_m T_s/(T_m + T_s)",
                   args("T_m", "T_s"), _quantity("teleoperator", "T_ms")),
    ]
    for i, j, device in ((1, 1, "P_m"), (1, 2, "P_s"), (2, 1, "P_m"), (2, 2, "P_s")):
        out.append(KernelSpec(f"sensitivity_bound_{i}{j}", "(6.8)",
                              f"Proposition 6.2.1: lower bound on |S*[{i}{j}]| for |Theta*| <= epsilon over |P_e| <= m",
                              ((device, getattr(tp, device)), ("m", sp.Symbol("m")), ("epsilon", sp.Symbol("epsilon"))),
                              _record(f"tradeoff.prop621_{i}{j}"), real_args=("m", "epsilon"), real_output=True,
                              meanings=(("epsilon", "Distortion specification |Theta*(jw)| <= epsilon "
                                                    "(Proposition 6.2.1), positive."),)))
    return out


SPECS: tuple[KernelSpec, ...] = ()


def specs() -> tuple[KernelSpec, ...]:
    """The kernel specifications (built on first use: they import the derivations).

    Returns
    -------
    tuple of KernelSpec
        In the order of the generated module.
    """
    global SPECS
    if not SPECS:
        SPECS = _specs()
    return SPECS


# ---------------------------------------------------------------- printing the module
_HEADER = '''"""Numeric kernels generated from the verified derivations -- DO NOT EDIT.

Written by ``hapticsym kernels`` (:mod:`hapticsym.numeric.generate`); ``hapticsym kernels --check``
fails when this file differs from what the current derivations produce.  Each function is the
expression a check verifies, printed with arithmetic and ``abs`` only: it evaluates numpy arrays,
Python scalars, and compiles with numba.  ``KERNELS`` holds, per kernel, its arguments, the
dissertation's label, where the expression comes from, the expression itself (exact, as sympy
reads it back), the complex arguments it reads only as ``|x|`` (``magnitude_args``: a magnitude is
their right input), for complex kernels the name of the function computing its denominator, and the
name of its point loop ``<kernel>__loop(args..., out, careful)``: the same expression at every point of
1-D arrays, every division written ``_quotient(a, b, careful)`` (numba overloads it), returning the number of
non-finite values (numba compiles it releasing the GIL, so ranges of a large array run on several
threads, cached on disk, in hapticsym.numeric._loops_numba).

Public, validated and documented wrappers: :mod:`hapticsym.numeric.kernels`.
"""

# ruff: noqa: E501
'''


def _docstring(spec: KernelSpec, first: str, denominator: bool = False) -> list[str]:
    """The numpydoc docstring of a generated function (of the kernel ``spec``, or of its denominator)."""
    meanings = {**ARGUMENTS, **dict(spec.meanings)}
    kind = {True: "float or numpy.ndarray", False: "complex or numpy.ndarray"}
    lines = [first, "", "Parameters", "----------"]
    for py, _symbol in spec.args:
        lines += [f"{py} : {kind[py in spec.real_args]}", f"    {meanings[py]}"]
    lines += ["", "Returns", "-------", kind[spec.real_output and not denominator]]
    if denominator:
        return [*lines, "    Zero where the kernel has a pole (a vanishing closed-loop denominator)."]
    return [*lines, "    The value at the arguments' points, broadcast (arithmetic only: validated wrappers are",
            "    in hapticsym.numeric.kernels).", "", "Raises", "------", "ZeroDivisionError",
            "    With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan)."]


def _function(name: str, args: list[str], expr: sp.Basic, names: dict, doc: list[str]) -> list[str]:
    """The source lines of one generated function: ``sympy.cse`` temporaries, then the return."""
    printer = KernelPrinter(names)
    subs, (body,) = sp.cse(expr, symbols=sp.numbered_symbols("_x"), optimizations=None, order="canonical")
    lines = [f"def {name}({', '.join(args)}):", f'    """{doc[0]}']
    lines += [f"    {line}".rstrip() for line in doc[1:]]
    lines.append('    """')
    for sym, val in subs:
        lines.append(f"    {sym.name} = {printer.doprint(val)}")
    lines.append(f"    return {printer.doprint(body)}")
    return lines


_QUOTIENT = '''def _quotient(a, b, careful):
    """The quotient ``a / b`` of the point loops (``<kernel>__loop``).

    Parameters
    ----------
    a : complex or float
        Dividend.
    b : complex or float
        Divisor.
    careful : bool
        Under numba: divide by Smith's algorithm where ``|a|^2`` or ``|b|^2`` is far from 1 (True),
        or give NaN there (False: the fast pass; the caller redoes it carefully).  Ignored here.

    Returns
    -------
    complex or float
        ``a / b``; under numba a complex division in real arithmetic (hapticsym.numeric._loops_numba).

    Raises
    ------
    ZeroDivisionError
        With Python scalars where ``b`` is zero (numba gives inf or nan there).
    """
    return a / b'''


def _loop_docstring(spec: KernelSpec) -> list[str]:
    """The docstring of the point loop of the kernel ``spec``."""
    meanings = {**ARGUMENTS, **dict(spec.meanings)}
    lines = [f"{spec.summary[0].upper()}{spec.summary[1:]} {spec.label}, point by point into ``out``.", "",
             "Parameters", "----------"]
    for py, _symbol in spec.args:
        kind = "float" if py in spec.real_args else "complex"
        lines += [f"{py} : numpy.ndarray", f"    1-D {kind} array of the length of ``out``: {meanings[py]}"]
    kind = "float64" if spec.real_output else "complex128"
    lines += ["out : numpy.ndarray", f"    1-D {kind} array written with the values.", "careful : bool",
              "    Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),",
              "    True for the careful one.", "", "Returns", "-------",
              "int", "    The number of points whose value is not finite (NaN or inf): the caller diagnoses them."]
    return lines


def _loop(spec: KernelSpec, args: list[str], expr: sp.Basic, names: dict) -> list[str]:
    """The lines of ``<kernel>__loop(args..., out, careful)``: the expression at every point, counting NaN/inf."""
    local = {sym: f"{py}_i" for sym, py in names.items()}
    printer = LoopPrinter(local)
    subs, (body,) = sp.cse(expr, symbols=sp.numbered_symbols("_x"), optimizations=None, order="canonical")
    doc = _loop_docstring(spec)
    lines = [f"def {spec.name}__loop({', '.join([*args, 'out', 'careful'])}):", f'    """{doc[0]}']
    lines += [f"    {line}".rstrip() for line in doc[1:]]
    lines += ['    """', "    bad = 0", "    for i in range(out.size):"]
    used = {names[sym] for sym in expr.free_symbols}
    lines += [f"        {py}_i = {py}[i]" for py in args if py in used]
    lines += [f"        {sym.name} = {printer.doprint(val)}" for sym, val in subs]
    lines.append(f"        _v = {printer.doprint(body)}")
    lines.append("        out[i] = _v")
    lines.append("        _z = _v" if spec.real_output else "        _z = _v.real + _v.imag")
    lines += ["        bad += not (_z - _z == 0)", "    return bad"]
    return lines


def generate_source() -> str:
    """The text of the generated module, computed from the current derivations.

    Returns
    -------
    str

    Raises
    ------
    DerivationError
        If an expression is not a rational function of its arguments (with ``abs``) or uses a
        symbol that is not an argument.
    """
    blocks: list[str] = [_HEADER.rstrip("\n"), "", f"SYMPY_VERSION = {sp.__version__!r}", "", "", _QUOTIENT, ""]
    meta: list[str] = []
    for spec in specs():
        expr, provenance = spec.source()
        expr = sp.sympify(expr)
        by_name = {sym.name: py for py, sym in spec.args}
        names = {sym: by_name[sym.name] for sym in expr.free_symbols if sym.name in by_name}
        names.update({sym: py for py, sym in spec.args if sym.name not in {x.name for x in names}})
        extra = expr.free_symbols - set(names)
        if extra:
            raise DerivationError(f"kernel {spec.name!r}: expression {expr} uses {sorted(map(str, extra))}, "
                                  f"not among the arguments {[a for a, _ in spec.args]}")
        _require_printable(spec.name, expr)
        py_expr = expr.xreplace({sym: sp.Symbol(py) for sym, py in names.items()})
        args = [py for py, _ in spec.args]
        doc = _docstring(spec, f"{spec.summary[0].upper()}{spec.summary[1:]} {spec.label}.")
        blocks.append("")
        blocks.extend(_function(spec.name, args, expr, names, doc))
        den_name = None
        if not spec.real_output:
            _num, den = sp.fraction(sp.cancel(sp.together(expr)))
            if den.free_symbols:
                den_name = f"{spec.name}__den"
                blocks.append("")
                blocks.append("")
                blocks.extend(_function(den_name, args, den, names,
                                        _docstring(spec, f"Denominator of {spec.name} {spec.label}.", True)))
        blocks += ["", ""]
        blocks.extend(_loop(spec, args, expr, names))
        blocks.append("")
        meta.append(f"    {spec.name!r}: {{\n"
                    f"        'args': {tuple(args)!r},\n"
                    f"        'label': {spec.label!r},\n"
                    f"        'summary': {spec.summary!r},\n"
                    f"        'source': {provenance!r},\n"
                    f"        'expr': {sp.sstr(py_expr, order='lex')!r},\n"
                    f"        'real_args': {tuple(spec.real_args)!r},\n"
                    f"        'magnitude_args': {magnitude_args(py_expr, args, spec.real_args)!r},\n"
                    f"        'real_output': {spec.real_output!r},\n"
                    f"        'den': {den_name!r},\n"
                    f"        'loop': {spec.name + '__loop'!r},\n"
                    f"    }},")
    blocks.append("")
    blocks.append("KERNELS = {")
    blocks.extend(meta)
    blocks.append("}")
    return "\n".join(blocks) + "\n"


def magnitude_args(expr: sp.Basic, args: list[str], real_args: tuple = ()) -> tuple[str, ...]:
    """The complex arguments that enter ``expr`` only as ``Abs(x)`` (not in ``|H12 H21 - 1|``): magnitudes suffice.

    The bounds (3.8)-(3.11), (6.8), ``|H11|`` of (4.15); the evaluation takes real arrays for them
    (:mod:`hapticsym.numeric._evaluate`).

    Parameters
    ----------
    expr : sympy.Basic
        The kernel's expression in the Python names of its arguments.
    args : list of str
        The arguments, in order.
    real_args : tuple of str, optional
        The real (bound) arguments, left out.

    Returns
    -------
    tuple of str
        Those arguments, in order.

    Examples
    --------
    >>> P, C, e = sp.symbols("P C epsilon")
    >>> magnitude_args(sp.Abs(P) / e + sp.Abs(C * e - 1), ["P", "C", "epsilon"], ("epsilon",))
    ('P',)
    """
    present = {str(x) for x in expr.free_symbols}
    bare = expr.replace(lambda e: isinstance(e, sp.Abs) and e.args[0].is_Symbol, lambda e: sp.Dummy())
    outside = {str(x) for x in bare.free_symbols}
    return tuple(a for a in args if a not in real_args and a in present and a not in outside)


def generated_path() -> Path:
    """Where the generated module lives (beside this file).

    Returns
    -------
    pathlib.Path
    """
    return Path(__file__).with_name(MODULE_NAME)


def write_kernels(path: str | Path | None = None) -> Path:
    """Regenerate the module (``hapticsym kernels``).

    Parameters
    ----------
    path : str or pathlib.Path, optional
        Where to write (default :func:`generated_path`).

    Returns
    -------
    pathlib.Path
        The path written.

    Raises
    ------
    DerivationError
        As :func:`generate_source`.
    OSError
        The file cannot be written.
    """
    out = Path(path) if path is not None else generated_path()
    out.write_text(generate_source(), encoding="utf-8")
    return out


def check_kernels(path: str | Path | None = None) -> list[str]:
    """The unified diff between the module on disk and the regenerated text (``hapticsym kernels --check``).

    Parameters
    ----------
    path : str or pathlib.Path, optional
        The module to compare (default :func:`generated_path`); a missing file differs entirely.

    Returns
    -------
    list of str
        The diff's lines; empty when the module is current.

    Raises
    ------
    DerivationError
        As :func:`generate_source`.
    """
    p = Path(path) if path is not None else generated_path()
    current = p.read_text(encoding="utf-8") if p.exists() else ""
    fresh = generate_source()
    if current == fresh:
        return []
    return list(difflib.unified_diff(current.splitlines(), fresh.splitlines(), str(p), "regenerated",
                                     lineterm="", n=1))

"""Reference routes for the numeric kernels: 50-digit mpmath, and closed loops built with python-control.

* :func:`mp_reference` evaluates a kernel's expression (``KERNELS[name]["expr"]``, read back by
  sympy and lambdified with ``modules="mpmath"``) at 50 digits, at the very float inputs the kernel
  received, and :func:`rounding_scale` gives the size of the rounding error any float evaluation of
  that rational expression may make (the terms of numerator and denominator in absolute value:
  ``|N|_abs/|D| + |N| |D|_abs/|D|^2``).  A kernel passes when ``|k - ref| <= 64 eps (|ref| + scale)``:
  a bound on rounding, far below what any wrong formula produces.
* the ``*_control`` builders close the loops with python-control (``feedback``, TF algebra) from
  the signal equations, without the derivations: the independent route.
"""

from __future__ import annotations

from functools import cache

import control as ct
import mpmath
import numpy as np
import sympy as sp

from hapticsym.numeric._generated_kernels import KERNELS

EPS = np.finfo(float).eps
MP_DPS = 50


@cache
def kernel_expr(name: str) -> tuple[tuple[sp.Symbol, ...], sp.Basic]:
    meta = KERNELS[name]
    args = tuple(sp.Symbol(a) for a in meta["args"])
    return args, sp.sympify(meta["expr"], locals={a.name: a for a in args})


@cache
def _mp_function(name: str, expr_text: str | None = None):
    args, expr = kernel_expr(name)
    if expr_text is not None:
        expr = sp.sympify(expr_text, locals={a.name: a for a in args})
    return sp.lambdify(args, expr, modules="mpmath")


def _absolute(poly_expr: sp.Basic, gens: list, absgens: list) -> sp.Basic:
    """The polynomial with every term in absolute value, in the absolute values of its generators."""
    if not poly_expr.free_symbols & set(gens):
        return sp.Abs(poly_expr)
    p = sp.Poly(sp.expand(poly_expr), *gens)
    return sp.Add(*(sp.Abs(c) * sp.Mul(*(x**k for x, k in zip(absgens, m))) for m, c in p.terms()))


@cache
def _abs_parts(name: str, module: str = "mpmath"):
    """A function of the args giving N, D, |N|_abs, |D|_abs (Abs(g) atoms count as generators of size |g|_abs)."""
    args, expr = kernel_expr(name)
    atoms = sorted(expr.atoms(sp.Abs), key=sp.default_sort_key)
    reps = {a: sp.Symbol(f"_abs{i}") for i, a in enumerate(atoms)}
    e = expr.xreplace(reps)
    num, den = sp.fraction(sp.together(e))
    gens = [*args, *reps.values()]
    absgens = [sp.Symbol(f"abs_{g.name}", nonnegative=True) for g in gens]
    absargs = absgens[:len(args)]
    # value of an Abs atom: |g|; its size: the absolute-term sum of g
    atom_sizes = [_absolute(sp.fraction(sp.together(a.args[0]))[0], list(args), absargs) for a in atoms]
    f = sp.lambdify([*args, *absargs, *reps.values(), *absgens[len(args):]],
                    [num, den, _absolute(num, gens, absgens), _absolute(den, gens, absgens)], modules=module)
    atom_value = sp.lambdify(args, list(atoms), modules=module)
    atom_size = sp.lambdify(absargs, atom_sizes, modules=module)

    def parts(*values):
        absvals = [abs(v) for v in values]
        av = [abs(x) for x in atom_value(*values)] if atoms else []
        asz = list(atom_size(*absvals)) if atoms else []
        return f(*values, *absvals, *av, *asz)

    return parts


def mp_reference(name: str, values: list[complex], expr_text: str | None = None) -> complex:
    """The kernel's expression at 50 digits at the given float inputs (exactly converted); inf at a pole."""
    with mpmath.workdps(MP_DPS):
        try:
            return complex(_mp_function(name, expr_text)(*(mpmath.mpc(v) for v in values)))
        except ZeroDivisionError:
            return complex(np.inf, 0)


def rounding_scale(name: str, values: list[complex]) -> float:
    """``|N|_abs/|D| + |N| |D|_abs/|D|^2``: the size of the rounding error of a float evaluation."""
    with mpmath.workdps(MP_DPS):
        mv = [mpmath.mpc(v) for v in values]
        n, d, na, da = _abs_parts(name)(*mv)
        if d == 0:
            return float("inf")
        return float(na / abs(d) + abs(n) * da / abs(d) ** 2)


def rounding_scale_array(name: str, arrays: list[np.ndarray]) -> np.ndarray:
    """:func:`rounding_scale` in float arithmetic, elementwise (for large arrays)."""
    with np.errstate(all="ignore"):
        n, d, na, da = _abs_parts(name, "numpy")(*arrays)
        return np.abs(na / np.abs(d) + np.abs(n) * da / np.abs(d) ** 2)


def normalized_error(value: complex, ref: complex, scale: float) -> float:
    """``|value - ref| / (64 eps (|ref| + scale))``: at most 1 for a correct float evaluation."""
    return abs(complex(value) - ref) / (64 * EPS * (abs(ref) + scale))


def control_tf(tf) -> ct.TransferFunction:
    """A RationalTF (exact Fractions) as a float python-control TransferFunction."""
    return ct.tf([float(c) for c in tf.num], [float(c) for c in tf.den])


def at(sys, w: float) -> complex:
    return complex(np.asarray(sys(1j * w)).ravel()[0])


# ---------------------------------------------------------------- python-control routes (signal equations)
def haptic_control(name: str, P, C, R_d):
    """The haptic loop y = P(f + u), u = -C y, y_d = R_d f closed by python-control."""
    R = ct.feedback(P, C)                        # y/f with negative feedback u = -C y
    if name == "rendered_environment":
        return R
    if name == "distortion":
        return (R - R_d) / R_d
    if name == "sensitivity":
        return ct.feedback(ct.tf(1, 1), P * C)
    if name == "complementary_sensitivity":
        return ct.feedback(P * C, ct.tf(1, 1))
    if name == "open_loop_distortion":
        return (P - R_d) / R_d
    if name == "tradeoff_severity":
        # Fig. 2.3: z = R_d^-1 (y - y_d), y = P(f + u), y_d = R_d f; Gamma = G_zu G_yw/(G_zw G_yu) (3.12)
        G_zw, G_zu, G_yw, G_yu = (P - R_d) / R_d, P / R_d, P, P
        return (G_zu * G_yw) / (G_zw * G_yu)
    raise KeyError(name)


def coupler_control(P, V11, V12, V21, V22, R_d):
    """Fig. 4.1 with python-control: the hybrid matrix and the distortion of the closed loop.

    ``u = V11 y + V12 y'_d`` enters with a plus sign: positive feedback (``sign=1``).
    """
    H11 = ct.feedback(P, V11, sign=1)            # y/f, environment removed
    H12 = H11 * V12                              # y/y'_d
    H21 = V21 * H11                              # f_e/f
    H22 = V22 + V21 * H11 * V12                  # f_e/y'_d
    env = ct.feedback(R_d, V22, sign=1)          # y'_d/(V21 y) through the environment loop
    U_Y = V11 + V12 * env * V21                  # u/y
    R = ct.feedback(P, U_Y, sign=1)
    return (H11, H12, H21, H22), (R - R_d) / R_d

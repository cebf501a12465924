"""Foreign inputs of the derivations (issue 16, items 9, 10, 12): each bad input with its expected error."""

import pickle

import control as ct
import pytest
import sympy as sp
from sympy.physics import control as spc

from hapticsym.derivations.errors import InvalidArgument, WrongSymbolError
from hapticsym.derivations.symbols import s
from hapticsym.derivations.validation import as_transfer_function, exact_number, read_foreign

z = sp.Symbol("z")
s_pos = sp.Symbol("s", positive=True)
s_real = sp.Symbol("s", real=True)
k = sp.Symbol("k")
k_pos = sp.Symbol("k", positive=True)
BINARY_005 = sp.Rational(0.05)

READ = [
    ("tf([1],[0.05,0.8,0]) -> decimals", ct.tf([1], [0.05, 0.8, 0]), {}, 1 / (s**2 / 20 + 4 * s / 5)),
    ("tf([1],[0.05,0.8,0]) exact=True -> binary", ct.tf([1], [0.05, 0.8, 0]), {"exact": True},
     1 / (BINARY_005 * s**2 + sp.Rational(0.8) * s)),
    ("tf([0.1],[1,0.3]) -> 1/10 / (s + 3/10)", ct.tf([0.1], [1, 0.3]), {},
     sp.Rational(1, 10) / (s + sp.Rational(3, 10))),
    ("ss 2 states -> C(sI-A)^-1 B + D exactly", ct.ss([[0, 1], [-2, -3]], [[0], [1]], [[1, 0]], [[0.5]]), {},
     sp.Rational(1, 2) + 1 / (s**2 + 3 * s + 2)),
    ("ss static gain 2 -> 2", ct.ss([], [], [], [[2]]), {}, sp.Integer(2)),
    ("ss A=0.1 decimals -> 1/(s - 1/10)", ct.ss([[0.1]], [[1]], [[1]], [[0]]), {}, 1 / (s - sp.Rational(1, 10))),
    ("sympy.physics.control TF in z -> in s", spc.TransferFunction(1, z + 1, z), {}, 1 / (s + 1)),
    ("sympy.physics.control Series -> product", spc.Series(spc.TransferFunction(1, z + 1, z),
                                                          spc.TransferFunction(1, z, z)), {}, 1 / (s * (s + 1))),
    ("(num, den) = (1, [1, 0.5]) -> 1/(s + 1/2)", (1, [1, 0.5]), {}, 1 / (s + sp.Rational(1, 2))),
    ("(num, den) = ([2, 0], (1, 2, 1)) -> 2s/(s+1)^2", ([2, 0], (1, 2, 1)), {}, 2 * s / (s + 1) ** 2),
    ("1/s_positive -> 1/s (namesake of var)", 1 / s_pos, {}, 1 / s),
    ("s_real/(s_real + 1) -> s/(s + 1)", s_real / (s_real + 1), {}, s / (s + 1)),
]


@pytest.mark.parametrize(("given", "kwargs", "expected"), [r[1:] for r in READ], ids=[r[0] for r in READ])
def test_foreign_inputs_are_read_exactly(given, kwargs, expected):
    got = as_transfer_function(given, "P", **kwargs)
    assert sp.cancel(got - expected) == 0
    assert got.free_symbols <= {s}


def test_decimal_reading_has_no_long_integers():
    got = as_transfer_function(ct.tf([1], [0.05, 0.8, 0]), "P")
    assert max(abs(r.q) for r in got.atoms(sp.Rational)) <= 20


BAD = [
    ("tf MIMO 2x1 -> SISO expected", ct.tf([[[1]], [[1]]], [[[1, 1]], [[1, 2]]]), InvalidArgument, "SISO"),
    ("tf discrete dt=0.1 -> continuous-time expected", ct.tf([1], [1, 1], 0.1), InvalidArgument, "continuous-time"),
    ("ss MIMO 1x2 -> SISO expected", ct.ss([[-1]], [[1, 1]], [[1]], [[0, 0]]), InvalidArgument, "SISO"),
    ("ss discrete -> continuous-time expected", ct.ss([[0.5]], [[1]], [[1]], [[0]], 1), InvalidArgument,
     "continuous-time"),
    ("frd -> not a rational system", ct.frd([1, 2], [1, 2]), InvalidArgument, "not a rational system"),
    ("sympy TransferFunctionMatrix -> not SISO",
     spc.TransferFunctionMatrix([[spc.TransferFunction(1, z + 1, z)], [spc.TransferFunction(1, z + 2, z)]]),
     InvalidArgument, "not a SISO"),
    ("(1, [0, 0]) -> zero denominator", (1, [0, 0]), InvalidArgument, "zero denominator"),
    ("('a', 'b') -> num must be a sequence", ("a", "b"), InvalidArgument, "num must be a sequence"),
    ("(1, [1, nan]) -> den not finite", (1, [1, float("nan")]), InvalidArgument, "not finite"),
    ("(1, []) -> den empty", (1, []), InvalidArgument, "empty"),
    ("(1, [1, k]) -> den coefficient not a number", (1, [1, k]), InvalidArgument, "not a number"),
    ("s and s_positive together -> assumptions named", s / (s_pos + 1), WrongSymbolError, "assumptions"),
]


@pytest.mark.parametrize(("given", "error", "words"), [r[1:] for r in BAD], ids=[r[0] for r in BAD])
def test_bad_foreign_inputs_raise_the_package_errors(given, error, words):
    with pytest.raises(error, match=words):
        as_transfer_function(given, "P")


def test_parameter_namesake_is_not_identified_and_the_message_says_why():
    with pytest.raises(WrongSymbolError, match=r"positive=True vs none") as info:
        as_transfer_function(k_pos / (s + 1), "P", parameters=[k])
    assert info.value.symbols == frozenset({k_pos})


def test_the_error_keeps_the_exact_expression_through_pickling():
    with pytest.raises(WrongSymbolError) as info:
        as_transfer_function(z / (s + 1), "P")
    again = pickle.loads(pickle.dumps(info.value))
    assert again.expr == z / (s + 1) and str(again) == str(info.value)


def test_read_foreign_leaves_other_values_to_sympify():
    assert read_foreign("1/s") is None and read_foreign(s) is None and read_foreign((1, 2, 3)) is None


EXACT = [("0.05 exact -> binary", 0.05, True, BINARY_005), ("0.05 decimal -> 1/20", 0.05, False, sp.Rational(1, 20)),
         ("1e-20 decimal -> 1/10^20", 1e-20, False, sp.Rational(1, 10**20)),
         ("0.1+0.2 decimal (15 digits) -> 3/10", 0.1 + 0.2, False, sp.Rational(3, 10)),
         ("(0.5+0.1j) decimal -> 1/2 + I/10", 0.5 + 0.1j, False, sp.Rational(1, 2) + sp.I / 10)]


@pytest.mark.parametrize(("x", "exact", "expected"), [r[1:] for r in EXACT], ids=[r[0] for r in EXACT])
def test_exact_number_reads_floats_as_binary_or_decimal(x, exact, expected):
    got = exact_number(x, exact)
    assert got == expected
    assert abs(complex(got) - x) <= 5e-15 * abs(x)

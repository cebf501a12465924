"""Numbers in messages (issue 16, item 13): shown to 6 significant digits, exact in the exception's attributes."""

import pickle
from fractions import Fraction

import numpy as np
import pytest
import sympy as sp

from hapticsym.derivations.errors import (
    HapticsymError,
    HypothesisViolation,
    ImproperTransferFunctionError,
    UnknownRecordError,
    format_value,
)
from hapticsym.derivations.examples.section_4_4 import PI40
from hapticsym.derivations.symbols import s
from hapticsym.derivations.validation import as_transfer_function

BINARY_005 = sp.Rational(0.05)

SHOWN = [
    ("int 42 -> 42", 42, "42"),
    ("int 12345678 -> 1.23457e+07", 12345678, "1.23457e+07"),
    ("bool True -> True", True, "True"),
    ("float 2/3 -> 0.666667", 2 / 3, "0.666667"),
    ("complex -> 6 digits each part", 1 / 3 + 2j / 3, "0.333333+0.666667j"),
    ("Fraction 1/3 stays", Fraction(1, 3), "1/3"),
    ("Fraction binary 0.05 -> 0.05", Fraction(0.05), "0.05"),
    ("numpy float64 -> 6 digits", np.float64(np.pi), "3.14159"),
    ("sympy 31/40 stays", sp.Rational(31, 40), "31/40"),
    ("sympy binary 0.05 -> 0.0500000", BINARY_005, "0.0500000"),
    ("sympy PI40 -> 3.14159", PI40, "3.14159"),
    ("expression with PI40 tau", 1 / (s / (2 * PI40 * 185) + 1), "1/(0.000860297*s + 1)"),
    ("matrix entries shortened", sp.Matrix([[sp.Rational(1, 3), BINARY_005]]), "Matrix([[1/3, 0.0500000]])"),
    ("other objects by str", "P", "P"),
]


@pytest.mark.parametrize(("value", "text"), [r[1:] for r in SHOWN], ids=[r[0] for r in SHOWN])
def test_format_value_shows_long_numbers_to_6_digits(value, text):
    assert format_value(value) == text


def test_digits_are_a_parameter():
    assert format_value(2 / 3, digits=3) == "0.667"


def test_values_are_kept_exact_as_attributes_and_survive_pickling():
    err = HypothesisViolation("V11 = 0.05 is not stable", V11=BINARY_005)
    assert err.V11 == BINARY_005 and err.values == {"V11": BINARY_005}
    again = pickle.loads(pickle.dumps(err))
    assert again.V11 == BINARY_005 and str(again) == "V11 = 0.05 is not stable"


def test_errors_without_values_behave_as_before():
    assert HapticsymError("m").values == {} and str(HapticsymError("m")) == "m"
    assert str(UnknownRecordError("no record 'x'")) == "no record 'x'"


def test_a_message_quotes_the_pi40_tau_shortly_and_keeps_it_exactly():
    improper = s**2 / (s / (2 * PI40 * 185) + 1)
    with pytest.raises(ImproperTransferFunctionError) as info:
        as_transfer_function(improper, "V11", proper=True)
    message = str(info.value)
    assert "0.000860297" in message and max(len(w) for w in message.split()) < 40
    assert sp.cancel(info.value.expr - improper) == 0 and info.value.relative_degree == -1

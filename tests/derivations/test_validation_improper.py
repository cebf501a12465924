"""The one rule on improper transfer functions (issue 16 item 3): ``as_block`` for inputs, ``improper_result`` for
derived controllers; the same proper blocks as the numeric kernels."""

from __future__ import annotations

import re
import warnings

import pytest
import sympy as sp

from hapticsym.derivations.errors import (
    HapticsymWarning,
    ImproperControllerWarning,
    ImproperTransferFunctionError,
    InvalidValue,
)
from hapticsym.derivations.symbols import s
from hapticsym.derivations.validation import PROPER_BLOCKS, as_block, as_transfer_function, improper_result


def test_the_proper_blocks_are_those_of_the_numeric_kernels():
    from hapticsym.numeric.rational import PROPER_BLOCKS as NUMERIC

    assert PROPER_BLOCKS == NUMERIC


# (id: name and value passed, expected: the exact result or the words of ImproperTransferFunctionError)
BLOCKS = [
    ("P=s+3 (device) refused", "P", s + 3, "P = s + 3 has relative degree -1"),
    ("R_d=s**2/(s+1) (environment) refused", "R_d", s**2 / (s + 1), "relative degree -1"),
    ("T_m=(num, den) s^2/1 refused", "T_m", ([1, 0, 0], [1]), "T_m = s**2"),
    ("P_e=1 biproper accepted", "P_e", 1, sp.Integer(1)),
    ("P=0 (zero function) accepted", "P", 0, sp.Integer(0)),
    ("C=s+3 (controller) accepted", "C", s + 3, s + 3),
    ("B=10 s+150 (coupler) accepted", "B", 10 * s + 150, 10 * s + 150),
    ("C_m=-3s/10 accepted", "C_m", -3 * s / 10, -3 * s / 10),
]


@pytest.mark.parametrize(("name", "value", "expected"), [b[1:] for b in BLOCKS], ids=[b[0] for b in BLOCKS])
def test_as_block_refuses_improper_hardware_only(name, value, expected):
    if isinstance(expected, str):
        with pytest.raises(ImproperTransferFunctionError, match=re.escape(expected)):
            as_block(value, name)
    else:
        assert sp.cancel(as_block(value, name) - expected) == 0


def test_the_zero_function_is_proper_and_strictly_proper():
    assert as_transfer_function(0, "P", proper=True) == 0
    assert as_transfer_function(s - s, "P", strictly_proper=True) == 0


# (id, expr, policy, expected: a result (no warning), a warning class, or an exception class)
RESULTS = [
    ("proper 10/(s+1), warn: returned, no warning", 10 / (s + 1), "warn", 10 / (s + 1)),
    ("biproper (s+1)/(s+2), raise: returned", (s + 1) / (s + 2), "raise", (s + 1) / (s + 2)),
    ("constant 5, raise: returned", sp.Integer(5), "raise", sp.Integer(5)),
    ("zero, raise: returned", sp.Integer(0), "raise", sp.Integer(0)),
    ("-s^2+10, warn: ImproperControllerWarning", 10 - s**2, "warn", ImproperControllerWarning),
    ("-s^2+10, raise: ImproperTransferFunctionError", 10 - s**2, "raise", ImproperTransferFunctionError),
    ("-s^2+10, ignore: returned silently", 10 - s**2, "ignore", 10 - s**2),
    ("policy 'error' (not numpy's word here): InvalidValue", 1 / s, "error", InvalidValue),
]


@pytest.mark.parametrize(("expr", "policy", "expected"), [r[1:] for r in RESULTS], ids=[r[0] for r in RESULTS])
def test_improper_result(expr, policy, expected):
    if expected is ImproperControllerWarning:
        with pytest.warns(ImproperControllerWarning, match=r"C = 10 - s\*\*2 is improper \(relative degree -2\)"):
            assert improper_result(expr, "C", policy) == expr
    elif isinstance(expected, type):
        with pytest.raises(expected, match=r"relative degree -2|not one of"):
            improper_result(expr, "C", policy)
    else:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            assert improper_result(expr, "C", policy) == expected


def test_the_warning_is_a_user_warning_of_the_package_and_keeps_the_values():
    assert issubclass(ImproperControllerWarning, HapticsymWarning)
    assert issubclass(ImproperControllerWarning, UserWarning)
    assert not issubclass(ImproperControllerWarning, RuntimeWarning)      # not turned into an error by the suite
    with pytest.warns(ImproperControllerWarning) as record:
        improper_result(s**3 / (s + 1), "K", note="see the text")
    w = record[0].message
    assert w.relative_degree == -2 and w.values["expr"] == s**3 / (s + 1) and "see the text" in str(w)

"""Numeric messages show exact inputs to 6 significant digits; the exact values stay in the attributes.

Issue 16, item 13: a block or a number given exactly (the Section 4.4 ``tau`` carries ``pi`` to 40
digits) used to be quoted in full.  Each row triggers one message of :mod:`hapticsym.numeric` and
asserts no run of more than 8 significant digits in it while the attribute keeps the exact value.
"""

from __future__ import annotations

import re
from fractions import Fraction

import numpy as np
import pytest
import sympy as sp

from hapticsym.derivations.errors import HapticsymError
from hapticsym.derivations.examples.section_4_4 import F44, TAU44
from hapticsym.derivations.symbols import s
from hapticsym.numeric import validation as V
from hapticsym.numeric.rational import rational_kernel

#: a run of more than 8 significant digits (leading zeros, as in 0.000860297, are not significant)
LONG = re.compile(r"[1-9]\d{8,}")
TAU_F = Fraction(int(TAU44.p), int(TAU44.q))
k = sp.Symbol("k")

CASES = [
    pytest.param(lambda: V.as_array([TAU_F, TAU_F], "P"), "value", [TAU_F, TAU_F], id="as_array-object-dtype"),
    pytest.param(lambda: V.real_number(k * TAU44, "eps"), "value", k * TAU44, id="real_number-symbolic"),
    pytest.param(lambda: V.positive_number(TAU_F, "epsilon"), "value", TAU_F, id="positive_number-fraction"),
    pytest.param(lambda: rational_kernel("sensitivity", P=(TAU44 * s**2 + 1) / (s + 1), C=F44), "expr",
                 (TAU44 * s**2 + 1) / (s + 1), id="rational_kernel-improper-block"),
    pytest.param(lambda: rational_kernel("sensitivity", P=sp.sqrt(2) * TAU44 / (s + 1), C=F44), "expr",
                 sp.sqrt(2) * TAU44 / (s + 1), id="rational_kernel-irrational-coefficients"),
]


@pytest.mark.parametrize("call, attribute, exact", CASES)
def test_message_is_short_and_the_value_exact(call, attribute, exact):
    with pytest.raises(HapticsymError) as info:
        call()
    err = info.value
    assert not LONG.search(str(err)), str(err)
    value = err.values[attribute]
    assert LONG.search(str(value)), value  # unrounded
    if isinstance(exact, sp.Basic):
        assert sp.simplify(value - exact) == 0
    else:
        assert value == exact


def test_floats_and_strings_keep_their_repr():
    with pytest.raises(HapticsymError, match=r"got '1'"):
        V.positive_number("1", "epsilon")
    with pytest.raises(HapticsymError, match=r"\(float64, \[1\.0, 2\.0\]\)"):
        V.complex_response(np.array([1.0, 2.0]), "P")

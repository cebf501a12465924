"""Validation helpers: bad values get specific errors that name them."""

from __future__ import annotations

import pytest
import sympy as sp

from hapticsym.derivations.errors import (
    HapticsymError,
    ImproperTransferFunctionError,
    InvalidArgument,
    InvalidSeedError,
    InvalidValue,
    NonRationalError,
    WrongSymbolError,
)
from hapticsym.derivations.validation import (
    as_transfer_function,
    exact_number,
    relative_degree,
    validate_positive_int,
    validate_seed,
)

s = sp.Symbol("s")


@pytest.mark.parametrize(("value", "kwargs", "error", "message"), [
    (sp.sqrt(s), {}, NonRationalError, "sqrt|s\\*\\*"),
    (sp.Abs(s), {}, NonRationalError, "Abs"),
    (1 / sp.Symbol("x"), {}, WrongSymbolError, "x"),
    (s**2 / (s + 1), {"proper": True}, ImproperTransferFunctionError, "relative degree -1"),
    (1 / (s + 1) + 1, {"strictly_proper": True}, ImproperTransferFunctionError, "strictly proper"),
    ("garbage((", {}, InvalidArgument, "garbage"),
    (True, {}, InvalidArgument, "True"),
    (sp.zoo, {}, InvalidArgument, "finite"),
], ids=[
    "sqrt(s)", "Abs(s)", "1/x-wrong-symbol", "improper-s^2/(s+1)-proper", "biproper-strictly_proper",
    "unparsable-garbage", "bool-True", "complex-infinity",
])
def test_as_transfer_function_rejects(value, kwargs, error, message):
    with pytest.raises(error, match=message):
        as_transfer_function(value, "P", **kwargs)


def test_errors_inherit_builtins():
    assert issubclass(NonRationalError, ValueError)
    assert issubclass(InvalidArgument, TypeError)
    assert issubclass(InvalidSeedError, HapticsymError)


def test_as_transfer_function_accepts_parameters_and_floats():
    k = sp.Symbol("k")
    assert as_transfer_function(k / (s + 1), parameters=[k]) == k / (s + 1)
    assert as_transfer_function(0.5 / s) == 1 / (2 * s)
    assert relative_degree(1 / (s**2 + 1)) == 2


@pytest.mark.parametrize("bad", ["abc", "-1", -1, 1.5, True, None, ""], ids=[
    "str-abc", "str-minus-1", "int-minus-1", "float-1.5", "bool-True", "None", "empty-str"])
def test_validate_seed_rejects(bad):
    with pytest.raises(InvalidSeedError, match="seed"):
        validate_seed(bad)


def test_validate_seed_and_counts_accept():
    assert validate_seed("42") == 42
    assert validate_positive_int("7", "--max-examples") == 7
    with pytest.raises(InvalidValue, match="--max-examples"):
        validate_positive_int("0", "--max-examples")


def test_exact_number():
    assert exact_number(0.5) == sp.Rational(1, 2)
    with pytest.raises(InvalidArgument):
        exact_number(float("nan"))

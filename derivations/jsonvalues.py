"""How the JSON documents of hapticsym write a number: decided once, here (``docs/json-report.md``).

A base module of :mod:`hapticsym.derivations` (it imports only the errors), so the check report
(:mod:`hapticsym.checks`) and the example reproductions (:mod:`hapticsym.numeric.examples`) write numbers
alike without importing each other.

* a finite real number is a JSON number (``1.5``; an integer stays an integer);
* a non-finite real is a string, the spelling Python's :func:`float` and pandas' ``to_numeric`` read back:
  ``"inf"``, ``"-inf"``, ``"nan"`` -- never ``null`` (which means *missing*), never the bare
  ``Infinity``/``NaN`` of :func:`json.dumps` (not JSON: ``jq`` and strict parsers refuse it);
* a complex number is the object ``{"re": real, "im": real}``, each part written as above (a complex
  value with a zero imaginary part stays an object: the type of a value does not depend on the draw);
* a vector (a list of values) is a JSON array of them.

:func:`encode_number` writes one value, :func:`decode_number` reads it back (``float``, ``complex``,
or a list of them): ``decode_number(encode_number(x)) == x`` for every Python or mpmath number ``x``
(to double precision; ``nan`` reads back as ``nan``).
"""

from __future__ import annotations

import math
import numbers

from hapticsym.derivations.errors import InvalidArgument, InvalidValue

__all__ = ["encode_number", "decode_number", "NON_FINITE"]

#: the strings that stand for the non-finite reals (what :func:`float` reads back)
NON_FINITE = {"inf": math.inf, "-inf": -math.inf, "nan": math.nan}


def _encode_real(x: float) -> float | int | str:
    if isinstance(x, int):
        return x
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return x


def encode_number(x: object) -> float | int | str | dict | list:
    """Write a number as JSON data (see the module docstring for the encoding).

    Parameters
    ----------
    x : number or list
        A Python, numpy or mpmath real or complex number, or a list (tuple) of them (nested lists too).

    Returns
    -------
    float, int, str, dict or list
        A JSON number, ``"inf"``/``"-inf"``/``"nan"``, ``{"re": ..., "im": ...}``, or a list of them.

    Raises
    ------
    InvalidArgument
        If ``x`` is not a number (a boolean is not one) nor a list of numbers.
    """
    if isinstance(x, list | tuple):
        return [encode_number(v) for v in x]
    if isinstance(x, bool) or x is None:
        raise InvalidArgument(f"not a number to write as JSON: {x!r}")
    if isinstance(x, numbers.Integral):
        return int(x)
    if isinstance(x, numbers.Real):
        return _encode_real(float(x))
    if isinstance(x, numbers.Complex):
        z = complex(x)
        return {"re": _encode_real(z.real), "im": _encode_real(z.imag)}
    try:  # mpmath's mpf/mpc are not registered with the numbers ABCs
        import mpmath

        if isinstance(x, mpmath.mpc):
            z = complex(x)
            return {"re": _encode_real(z.real), "im": _encode_real(z.imag)}
        if isinstance(x, mpmath.mpf):
            return _encode_real(float(x))
    except ImportError:  # pragma: no cover - mpmath is a dependency
        pass
    raise InvalidArgument(f"not a number to write as JSON: {x!r} ({type(x).__name__})")


def _decode_real(data: object) -> float | int:
    if isinstance(data, bool):
        raise InvalidValue(f"not the JSON of a real number: {data!r}")
    if isinstance(data, int | float):
        return data
    if isinstance(data, str) and data in NON_FINITE:
        return NON_FINITE[data]
    raise InvalidValue(f"not the JSON of a real number (a number, or one of {', '.join(NON_FINITE)}): {data!r:.80}")


def decode_number(data: object) -> float | int | complex | list:
    """Read back a number written by :func:`encode_number`.

    Parameters
    ----------
    data : object
        Parsed JSON: a number, ``"inf"``/``"-inf"``/``"nan"``, ``{"re": ..., "im": ...}``, or a list of them.

    Returns
    -------
    float, int, complex or list
        The value (a list for an array).

    Raises
    ------
    InvalidValue
        If ``data`` is none of these (``null`` is not a number: a missing value is the reader's business).
    """
    if isinstance(data, list):
        return [decode_number(v) for v in data]
    if isinstance(data, dict):
        if set(data) != {"re", "im"}:
            raise InvalidValue(f"not the JSON of a complex number (the keys re and im): {data!r:.80}")
        return complex(_decode_real(data["re"]), _decode_real(data["im"]))
    return _decode_real(data)

"""Reproductions of the dissertation's worked examples: numbers as JSON, figures as PNG.

``hapticsym examples --chapter N --out DIR`` calls :func:`run_examples`.  Each
chapter's reproduction is a module of this package (discovered), whose function is registered with
:func:`example`; it
computes the example's numbers from the derived (verified) closed-loop
expressions, writes the figures, and returns a dict in which every number the text states sits
beside the computed one.

Each number is an entry (:func:`~hapticsym.numeric.examples._registry.entry`) under a stable snake_case
identifier, its prose in ``"description"``.  The JSON is strict (``docs/json-report.md``): a complex
number is ``{"re": ..., "im": ...}``, an infinite or undefined real the string ``"inf"``, ``"-inf"`` or
``"nan"`` (never ``null``, which means *missing*, nor the bare ``Infinity`` that is not JSON).
"""

from __future__ import annotations

import json
import numbers
from pathlib import Path

import numpy as np

from hapticsym.derivations.discovery import import_submodules
from hapticsym.derivations.errors import InvalidValue
from hapticsym.derivations.jsonvalues import encode_number
from hapticsym.numeric.examples._registry import EXAMPLES, example

__all__ = ["example", "run_examples", "chapters", "json_data"]


def json_data(obj: object) -> object:
    """``obj`` as strict JSON data: complex as ``{"re", "im"}``, non-finite reals as ``"inf"``/``"-inf"``/``"nan"``.

    Every number by :func:`hapticsym.derivations.jsonvalues.encode_number`, the encoding of the check
    report too (``docs/json-report.md``).

    Parameters
    ----------
    obj : object
        Nested dicts, lists and tuples of strings, booleans, None and (Python or numpy) numbers.

    Returns
    -------
    object
        The same tree, in which every number is a JSON number or one of the forms above.

    Raises
    ------
    InvalidValue
        If a leaf is of any other type (named, with its type).
    """
    if isinstance(obj, dict):
        return {str(k): json_data(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [json_data(v) for v in obj]
    if obj is None or isinstance(obj, str | bool):
        return obj
    if isinstance(obj, np.bool_):
        return bool(obj)
    if isinstance(obj, numbers.Number):
        return encode_number(obj)
    raise InvalidValue(f"an example's number is not JSON data: {obj!r:.80} ({type(obj).__name__})")


def _load() -> None:
    """Import every reproduction module of this package (discovered: a new chapter is one new module)."""
    import_submodules(__name__)


def chapters() -> list[int]:
    """Chapters with a reproduction.

    Returns
    -------
    list of int
        Sorted.
    """
    _load()
    return sorted(EXAMPLES)


def run_examples(chapter: int, out: str | Path) -> dict:
    """Reproduce the examples of ``chapter`` into the folder ``out`` (created if needed).

    Parameters
    ----------
    chapter : int
        A chapter of :func:`chapters`.
    out : str or pathlib.Path
        The folder for ``chapter<N>.json`` and the figures.

    Returns
    -------
    dict
        The JSON content written (:func:`json_data` of the reproduction's dict).

    Raises
    ------
    InvalidValue
        If the chapter has no reproduction.
    """
    _load()
    if chapter not in EXAMPLES:
        raise InvalidValue(f"no example reproduction for chapter {chapter!r}; available: {sorted(EXAMPLES)}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    data = json_data(EXAMPLES[chapter](out))
    (out / f"chapter{chapter}.json").write_text(json.dumps(data, indent=2, allow_nan=False) + "\n", encoding="utf-8")
    return data

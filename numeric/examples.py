"""Reproductions of the dissertation's worked examples: numbers as JSON, figures as PNG.

``hapticsym examples --chapter N --out DIR`` calls :func:`run_examples`.  Each
chapter's reproduction is a function registered with :func:`example`; it
computes the example's numbers from the derived (verified) closed-loop
expressions, writes the figures, and returns a JSON-serializable dict in which
every number the text states sits beside the computed one.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

from hapticsym.derivations.errors import InvalidValue

__all__ = ["example", "run_examples", "chapters"]

_EXAMPLES: dict[int, Callable[[Path], dict]] = {}


def example(chapter: int) -> Callable:
    """Register the reproduction of a chapter's examples."""

    def deco(fn: Callable[[Path], dict]) -> Callable[[Path], dict]:
        _EXAMPLES[chapter] = fn
        return fn

    return deco


def _load() -> None:
    from . import ch4_example, ch7_example, ch8_example, ch56_example  # noqa: F401  (register chapters 4-8)


def chapters() -> list[int]:
    """Chapters with a reproduction."""
    _load()
    return sorted(_EXAMPLES)


def run_examples(chapter: int, out: str | Path) -> dict:
    """Reproduce the examples of ``chapter`` into the folder ``out`` (created if needed).

    Writes ``chapter<N>.json`` and the figures; returns the JSON content.

    Raises
    ------
    InvalidValue
        If the chapter has no reproduction.
    """
    _load()
    if chapter not in _EXAMPLES:
        raise InvalidValue(f"no example reproduction for chapter {chapter!r}; available: {sorted(_EXAMPLES)}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    data = _EXAMPLES[chapter](out)
    (out / f"chapter{chapter}.json").write_text(json.dumps(data, indent=2) + "\n", encoding="utf-8")
    return data

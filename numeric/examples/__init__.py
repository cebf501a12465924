"""Reproductions of the dissertation's worked examples: numbers as JSON, figures as PNG.

``hapticsym examples --chapter N --out DIR`` calls :func:`run_examples`.  Each
chapter's reproduction is a module of this package (discovered), whose function is registered with
:func:`example`; it
computes the example's numbers from the derived (verified) closed-loop
expressions, writes the figures, and returns a JSON-serializable dict in which
every number the text states sits beside the computed one.
"""

from __future__ import annotations

import json
from pathlib import Path

from hapticsym.derivations.discovery import import_submodules
from hapticsym.derivations.errors import InvalidValue
from hapticsym.numeric.examples._registry import EXAMPLES, example

__all__ = ["example", "run_examples", "chapters"]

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
        The JSON content written.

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
    data = EXAMPLES[chapter](out)
    (out / f"chapter{chapter}.json").write_text(json.dumps(data, indent=2) + "\n", encoding="utf-8")
    return data

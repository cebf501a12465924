"""The registry of example reproductions: a chapter's reproduction registers itself with :func:`example`."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

__all__ = ["example", "EXAMPLES"]

#: chapter -> reproduction (writes figures into a folder, returns the JSON-serializable numbers)
EXAMPLES: dict[int, Callable[[Path], dict]] = {}


def example(chapter: int) -> Callable:
    """Register the reproduction of a chapter's examples.

    Parameters
    ----------
    chapter : int
        The dissertation's chapter number.

    Returns
    -------
    callable
        A decorator that registers the reproduction and returns it unchanged.
    """

    def deco(fn: Callable[[Path], dict]) -> Callable[[Path], dict]:
        EXAMPLES[chapter] = fn
        return fn

    return deco

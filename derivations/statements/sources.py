"""The dissertation's own LaTeX of each numbered equation, kept verbatim.

``data/equations.tsv`` holds every ``$$...$$`` block of the text, keyed by its
equation number, exactly as it appears in the source.  Records look their
source up by label, so the transcription into sympy can be compared with it.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

__all__ = ["equation_sources", "equation_source"]


@lru_cache(maxsize=1)
def equation_sources() -> dict[str, str]:
    """Mapping ``"(2.11)" -> "T_{zw} = \\Theta. \\quad (2.11)"`` for every numbered equation."""
    text = resources.files(__package__).joinpath("data/equations.tsv").read_text(encoding="utf-8")
    out = {}
    for line in text.splitlines():
        if not line or line.startswith("#"):
            continue
        label, latex = line.split("\t", 1)
        out[label] = latex
    return out


def equation_source(label: str) -> str | None:
    """LaTeX source of the equation numbered ``label`` (``"(3.9)"``), or None."""
    return equation_sources().get(label)

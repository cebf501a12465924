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
    r"""Read the LaTeX of every numbered equation: ``"(2.11)" -> "T_{zw} = \Theta. \quad (2.11)"``.

    Returns
    -------
    dict of str to str
        Equation number (with parentheses) -> its ``$$...$$`` block as in the source (read once).
    """
    text = resources.files(__package__).joinpath("data/equations.tsv").read_text(encoding="utf-8")
    out = {}
    for line in text.splitlines():
        if not line or line.startswith("#"):
            continue
        label, latex = line.split("\t", 1)
        out[label] = latex
    return out


def equation_source(label: str) -> str | None:
    """Look up the LaTeX source of the equation numbered ``label``.

    Parameters
    ----------
    label : str
        An equation number with its parentheses (``"(3.9)"``).

    Returns
    -------
    str or None
        The LaTeX as printed; None when the text has no equation with that number.

    Examples
    --------
    >>> equation_source("(2.11)") is not None, equation_source("(99.1)")
    (True, None)
    """
    return equation_sources().get(label)

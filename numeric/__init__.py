"""hapticsym.numeric: fast numeric kernels generated from the verified derivations.

It imports from :mod:`hapticsym.derivations` and :mod:`hapticsym.checks` only.  The generated
kernels are planned (issue "Verified numeric kernels"); present: the example reproductions
(:mod:`~hapticsym.numeric.examples`) and the Chapter 7-8 tools (:mod:`~hapticsym.numeric.tradeoffs`).
"""

__all__: list[str] = []

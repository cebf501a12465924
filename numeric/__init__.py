"""hapticsym.numeric: fast numeric kernels generated from the verified derivations.

This layer is planned (issue "Verified numeric kernels"); it imports from
:mod:`hapticsym.derivations` and :mod:`hapticsym.checks` only.  It is empty for now.
"""

__all__: list[str] = []

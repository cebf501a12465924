"""Exception types of hapticsym.

Every error the package raises on purpose derives from :class:`HapticsymError`.
Each child also inherits the builtin exception a Python user would expect
(``ValueError`` for a bad value, ``TypeError`` for a bad type, ``KeyError`` for
an unknown key), so ``except ValueError`` keeps working for callers that do not
know hapticsym.  Messages name the offending value and what was expected.

The types live in the lowest layer (``hapticsym.derivations``) because checks, numeric and the
command line all build on it and every layer raises them.
"""

from __future__ import annotations

__all__ = [
    "HapticsymError",
    "CyclicDefinition",
    "NoGainCrossover",
    "InvalidArgument",
    "InvalidValue",
    "InvalidTransferFunction",
    "NonRationalError",
    "WrongSymbolError",
    "ImproperTransferFunctionError",
    "HypothesisViolation",
    "DerivationError",
    "RegistryError",
    "DuplicateRecordError",
    "UnknownRecordError",
    "PatternError",
    "InvalidSeedError",
    "CheckError",
    "QuadratureError",
    "ShapeMismatchError",
    "NumericalError",
    "HapticsymWarning",
    "PoleOnAxisWarning",
]


class HapticsymError(Exception):
    """Root of every exception raised on purpose by hapticsym."""


class InvalidArgument(HapticsymError, TypeError):
    """An argument has the wrong type (for example a string where a transfer function is needed)."""


class InvalidValue(HapticsymError, ValueError):
    """An argument has the right type but an unusable value (a negative count, an empty array)."""


class InvalidTransferFunction(HapticsymError, ValueError):
    """A transfer function argument cannot be used (root of the transfer-function errors)."""


class NonRationalError(InvalidTransferFunction):
    """An expression is not a rational function (it contains exp, sqrt, Abs, ... of a variable)."""


class WrongSymbolError(InvalidTransferFunction):
    """A transfer function depends on a symbol other than the Laplace variable it should use."""


class ImproperTransferFunctionError(InvalidTransferFunction):
    """A transfer function is improper (numerator degree above denominator degree) where a proper one is required."""


class HypothesisViolation(HapticsymError, ValueError):
    """The hypotheses under which a result is stated do not hold for the given data."""


class DerivationError(HapticsymError, RuntimeError):
    """A derivation could not be carried out (an elimination without a unique solution, ...)."""


class CyclicDefinition(DerivationError):
    """A quantity is defined, through substitutions, in terms of itself (``K := S_K`` with ``S_K`` in ``K``)."""


class NoGainCrossover(DerivationError):
    """A phase margin was asked of a loop whose ``|L(j w)|`` never crosses 1."""


class RegistryError(HapticsymError, ValueError):
    """The record catalog was used incorrectly."""


class DuplicateRecordError(RegistryError):
    """A record key, or a (label, part) pair, is registered twice."""


class UnknownRecordError(RegistryError, KeyError):
    """No record has the requested key."""

    def __str__(self) -> str:  # KeyError quotes its argument; keep the message readable
        return str(self.args[0]) if self.args else ""


class PatternError(HapticsymError, ValueError):
    """A ``--only`` pattern matches no record key or label."""


class InvalidSeedError(HapticsymError, ValueError):
    """A random seed is not a non-negative integer."""


class CheckError(HapticsymError, RuntimeError):
    """A checker could not run on a record (for example it has no form to check)."""


class QuadratureError(HapticsymError, ArithmeticError):
    """A numerical quadrature did not converge to the required tolerance (the message gives the estimate)."""


class ShapeMismatchError(InvalidValue):
    """Array arguments of a numeric kernel have shapes that do not broadcast together (the message gives them)."""


class NumericalError(HapticsymError, ArithmeticError):
    """A floating-point evaluation overflowed or lost all accuracy (the message names where)."""


class HapticsymWarning(UserWarning):
    """Root of the warnings hapticsym issues."""


class PoleOnAxisWarning(HapticsymWarning, RuntimeWarning):
    """A frequency response was evaluated at a pole on the imaginary axis; the value there is ``inf``."""

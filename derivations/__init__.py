"""hapticsym.derivations: the models as signal equations, and the identities derived from them.

The lowest layer of the package (data flows derivations -> checks -> numeric).
It holds the error types, the record type and the catalog, the block-diagram
models (:mod:`.haptic`, :mod:`.general_config`), the exact tools
(:mod:`.rational`, :mod:`.polynomials`, :mod:`.lft`) and the LaTeX printer.

Conventions (Chapter 2 of the dissertation): device ``y = P(f + u)``,
controller ``u = -C(y + n)`` (negative feedback), virtual environment
``y_d = R_d f``; the general control configuration closes with ``u = K y``.
"""

from . import symbols, user
from .errors import (
    CheckError,
    DerivationError,
    DuplicateRecordError,
    HapticsymError,
    HypothesisViolation,
    ImproperTransferFunctionError,
    InvalidArgument,
    InvalidSeedError,
    InvalidTransferFunction,
    InvalidValue,
    NonRationalError,
    PatternError,
    RegistryError,
    UnknownRecordError,
    WrongSymbolError,
)
from .forms import Equivalence, Identity, Inequality, Limit, PoleLocation, ValueClaim
from .haptic import (
    cancellation_controller,
    complementary_sensitivity,
    distortion,
    generalized_plant_haptic,
    open_loop_distortion,
    rendered_environment,
    sensitivity,
    tradeoff_severity,
)
from .lft import generalized_plant, lft
from .passivity import is_passive
from .polynomials import is_hurwitz
from .printing import latex, latex_form
from .rational import is_identically_zero, rational_limit
from .record import Hypothesis, Kind, KnownErratum, Record, TFClass
from .registry import get, records, register, select
from .user import load_module
from .validation import as_transfer_function

__all__ = [
    "is_passive",
    "symbols", "user",
    # errors
    "HapticsymError", "InvalidArgument", "InvalidValue", "InvalidTransferFunction", "NonRationalError",
    "WrongSymbolError", "ImproperTransferFunctionError", "HypothesisViolation", "DerivationError",
    "RegistryError", "DuplicateRecordError", "UnknownRecordError", "PatternError", "InvalidSeedError",
    "CheckError",
    # records and forms
    "Record", "Kind", "Hypothesis", "KnownErratum", "TFClass",
    "Identity", "Inequality", "Limit", "Equivalence", "ValueClaim", "PoleLocation",
    "register", "records", "get", "select", "load_module",
    # haptic rendering, Chapters 2-3
    "rendered_environment", "distortion", "open_loop_distortion", "sensitivity", "complementary_sensitivity",
    "tradeoff_severity", "cancellation_controller", "generalized_plant_haptic",
    # tools
    "lft", "generalized_plant", "is_identically_zero", "rational_limit", "is_hurwitz", "as_transfer_function",
    "latex", "latex_form",
]

"""The one layout of 2x2 arguments and results of the numeric layer (re-exported by :mod:`.validation`).

A 2x2 quantity at many points (the controller ``C = [[C_m, C_4], [C_1, C_s]]`` (5.5), ``T_ff`` (6.3),
``S`` (6.1), the bound (6.8), ...) is an array of shape ``(2, 2, ...)``: the matrix indices first, the
points (frequencies, batches) after them.  This is python-control's layout of MIMO frequency
responses, ``(outputs, inputs, frequencies)`` (``FrequencyResponseData.frdata``, ``freqresp``), and
what ``np.array([[C_m, C_4], [C_1, C_s]])`` builds from four response arrays.  numpy's stacks of
matrices, ``(..., 2, 2)`` (``numpy.linalg``), are accepted and returned on request:
``layout="trailing"``.

The layout is never guessed from the shape.  With ``layout=None`` (the default, the leading layout),
an array that is not ``(2, 2, ...)`` is refused with a message naming ``layout="trailing"``, and an
array that reads both ways -- ``(2, 2, 2)``, whose matrix axes could be the first two or the last two
-- is refused unless ``layout`` says which (numpy refuses ambiguous input the same way rather than
picking one reading, e.g. ``numpy.einsum`` without subscripts).  A python-control
``FrequencyResponseData`` carries its own layout and is read as such.  Nested rows whose entries do not
stack into one array (``[[C_m, 0], [0, C_s]]`` with arrays ``C_m``, ``C_s``) are the matrix written
out, read by rows whatever the layout.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, TypeAlias

import numpy as np

from hapticsym.numeric import _errors as _E

if TYPE_CHECKING:  # pragma: no cover - names for the annotations only
    from typing import Literal

__all__ = ["MatrixLayout", "MATRIX_LAYOUTS", "matrix_layout", "is_frd", "frd_data", "matrix_entries",
           "matrix_result"]

#: the ``layout=`` keyword: ``"leading"`` (2, 2, ...) -- the default --, ``"trailing"`` (..., 2, 2), or None
MatrixLayout: TypeAlias = "Literal['leading', 'trailing'] | None"
#: the layouts by name: the matrix axes first (python-control) or last (numpy.linalg)
MATRIX_LAYOUTS = {"leading": "(2, 2, ...)", "trailing": "(..., 2, 2)"}


def matrix_layout(layout: object) -> str:
    """The validated ``layout=`` keyword: ``"leading"`` (also for None) or ``"trailing"``.

    Parameters
    ----------
    layout : object
        ``None``, ``"leading"`` or ``"trailing"``.

    Returns
    -------
    str

    Raises
    ------
    InvalidValue
        Any other value.

    Examples
    --------
    >>> matrix_layout(None)
    'leading'
    """
    if layout is None:
        return "leading"
    if not isinstance(layout, str) or layout not in MATRIX_LAYOUTS:
        raise _E.InvalidValue(f"layout = {layout!r}; expected 'leading' {MATRIX_LAYOUTS['leading']} (the default, "
                              f"python-control's) or 'trailing' {MATRIX_LAYOUTS['trailing']} (numpy's stacks)")
    return layout


def is_frd(x: object) -> bool:
    """True if ``x`` is a python-control ``FrequencyResponseData`` (checked without importing control).

    Parameters
    ----------
    x : object
        Any value.

    Returns
    -------
    bool
    """
    return type(x).__module__.split(".")[0] == "control" and any(
        c.__name__ == "FrequencyResponseData" for c in type(x).__mro__)


def frd_data(sys: object, name: str) -> tuple[np.ndarray, np.ndarray]:
    """The data ``(outputs, inputs, frequencies)`` and the frequencies (rad/s) of FRD data.

    Parameters
    ----------
    sys : control.FrequencyResponseData
        The data.
    name : str
        Its name in messages.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Complex data of shape ``(noutputs, ninputs, n)`` and the ``n`` frequencies.

    Raises
    ------
    InvalidValue
        NaN in the data.
    """
    data = getattr(sys, "frdata", None)
    data = np.asarray(sys.fresp if data is None else data, dtype=np.complex128)   # python-control < 0.10.1: fresp
    if np.isnan(data).any():
        raise _E.InvalidValue(f"{name}: the FRD data are NaN at w = {float(sys.omega[np.isnan(data).any((0, 1))][0])!r}"
                              " rad/s")
    return data, np.asarray(sys.omega, dtype=np.float64)


def matrix_entries(C: object, name: str, what: str, layout: MatrixLayout = None) -> list:
    """``[C_11, C_12, C_21, C_22]`` of a 2x2 argument, read in the documented layout.

    Parameters
    ----------
    C : object
        The 2x2 argument: an array of shape ``(2, 2, ...)`` (or ``(..., 2, 2)`` with
        ``layout="trailing"``), a python-control ``FrequencyResponseData`` with 2 outputs and 2 inputs,
        or nested rows ``[[C_11, C_12], [C_21, C_22]]``.
    name : str
        Its name in messages (``"C"``).
    what : str
        What it is, for messages (``"the controller [[C_m, C_4], [C_1, C_s]] (5.5)"``).
    layout : {None, "leading", "trailing"}, optional
        Where the matrix axes of an array are (see the module); None is ``"leading"`` but refuses an
        array that also reads as ``"trailing"``.

    Returns
    -------
    list
        The four entries (arrays or values, not yet validated as numbers).

    Raises
    ------
    InvalidArgument
        Not 2x2; an array not in the layout; an array that reads both ways and no ``layout``.
    InvalidValue
        A bad ``layout``; NaN FRD data.

    Examples
    --------
    >>> [e.tolist() for e in matrix_entries([[-1, 1], [2, -3]], "C", "the controller")]
    [-1, 1, 2, -3]
    >>> [e.tolist() for e in matrix_entries(np.arange(12).reshape(2, 2, 3), "C", "the controller")]
    [[0, 1, 2], [3, 4, 5], [6, 7, 8], [9, 10, 11]]
    """
    explicit = layout is not None
    layout = matrix_layout(layout)
    if is_frd(C):
        data, _ = frd_data(C, name)
        if data.shape[:2] != (2, 2):
            raise _E.InvalidArgument(f"{name} is FRD data with {data.shape[0]} output(s) and {data.shape[1]} "
                                     f"input(s); expected {what}, 2 outputs and 2 inputs")
        return [data[0, 0], data[0, 1], data[1, 0], data[1, 1]]
    try:
        a = np.asarray(C)
    except (TypeError, ValueError):        # nested rows of arrays that do not stack: the matrix written out
        a = None
    if a is None or (a.dtype.kind == "O" and a.ndim < 2):
        return _rows(C, name, what)
    return _array_entries(a, name, what, layout, explicit)


def _rows(C: object, name: str, what: str) -> list:
    """The entries of nested rows ``[[C_11, C_12], [C_21, C_22]]``, or :class:`InvalidArgument`."""
    try:
        rows = [list(r) for r in C]  # type: ignore[union-attr]
    except TypeError:
        rows = None
    if rows is None or len(rows) != 2 or any(len(r) != 2 for r in rows):
        raise _E.InvalidArgument(f"{name} must be {what}: nested rows, or an array of shape (2, 2, ...), got "
                                 f"{type(C).__name__} {C!r:.80}")
    return [rows[0][0], rows[0][1], rows[1][0], rows[1][1]]


def _array_entries(a: np.ndarray, name: str, what: str, layout: str, explicit: bool) -> list:
    """The entries of an array in ``layout``; refusals name the shape and the other layout."""
    leading = a.ndim >= 2 and a.shape[:2] == (2, 2)
    trailing = a.ndim >= 2 and a.shape[-2:] == (2, 2)
    if not (leading or trailing):
        raise _E.InvalidArgument(f"{name} must be {what}: an array of shape (2, 2, ...) (python-control's "
                                 f"(outputs, inputs, frequencies)) or nested rows, got shape {a.shape}")
    if not explicit and leading and trailing and a.ndim > 2:
        raise _E.InvalidArgument(f"{name} has shape {a.shape}, which reads both as (2, 2, ...) -- the documented "
                                 "layout, python-control's (outputs, inputs, frequencies) -- and as a stack of "
                                 "matrices (..., 2, 2): pass layout='leading' or layout='trailing'")
    if layout == "leading" and not leading:
        raise _E.InvalidArgument(f"{name} has shape {a.shape}, not (2, 2, ...): 2x2 arguments have the matrix axes "
                                 "first (python-control's (outputs, inputs, frequencies)); for a stack of matrices "
                                 "(..., 2, 2) pass layout='trailing'")
    if layout == "trailing" and not trailing:
        raise _E.InvalidArgument(f"{name} has shape {a.shape}, not (..., 2, 2) as layout='trailing' says")
    if layout == "leading":
        return [a[0, 0], a[0, 1], a[1, 0], a[1, 1]]
    return [a[..., 0, 0], a[..., 0, 1], a[..., 1, 0], a[..., 1, 1]]


def matrix_result(entries: list, layout: MatrixLayout = None) -> np.ndarray:
    """The 2x2 result from its four entries ``[X_11, X_12, X_21, X_22]``, in ``layout``.

    Parameters
    ----------
    entries : list of array_like
        The entries, of shapes that broadcast.
    layout : {None, "leading", "trailing"}, optional
        ``(2, 2) + shape`` (None, ``"leading"``) or ``shape + (2, 2)`` (``"trailing"``).

    Returns
    -------
    numpy.ndarray
        Of the entries' common dtype.

    Raises
    ------
    InvalidValue
        A bad ``layout``.
    ShapeMismatchError
        Entries whose shapes do not broadcast.

    Examples
    --------
    >>> matrix_result([np.zeros(3), np.ones(3), np.ones(3), np.zeros(3)]).shape
    (2, 2, 3)
    """
    layout = matrix_layout(layout)
    arrays = [np.asarray(x) for x in entries]
    try:
        shape = np.broadcast_shapes(*(x.shape for x in arrays))
    except ValueError:
        raise _E.ShapeMismatchError("the entries (1,1), (1,2), (2,1), (2,2) have shapes "
                                    f"{', '.join(str(x.shape) for x in arrays)}, which do not broadcast") from None
    out = np.empty((2, 2) + shape if layout == "leading" else shape + (2, 2), dtype=np.result_type(*arrays))
    for x, (i, j) in zip(arrays, ((0, 0), (0, 1), (1, 0), (1, 1))):
        if layout == "leading":
            out[i, j] = x
        else:
            out[..., i, j] = x
    return out

"""Plots on the numeric kernels (matplotlib): Bode plots against specifications, the feasible band of Fig. 3.3.

* :func:`bode_specifications` -- magnitude and phase of ``Theta`` (2.5), ``S`` (2.13), ``T`` (2.16) and
  ``Gamma`` (3.12) of a haptic loop, with the specification bounds ``M_Theta``, ``M_S``, ``M_T``;
* :func:`feasible_band` -- the bounds (3.8), (3.10), (3.11) on ``|R_d(jw)|`` and the band between them
  (Fig. 3.3), optionally with a candidate environment.

Blocks are any system :func:`~hapticsym.numeric.freqresp` reads (or arrays already evaluated on
``w``); frequencies ``w`` are rad/s, drawn in ``"Hz"`` (``w/2 pi``, the unit of Section 4.4) or
``"rad/s"``.  Each function returns the matplotlib ``Figure`` and draws into ``ax`` when given.
Importing this module imports matplotlib (it is not imported by ``hapticsym.numeric``).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from hapticsym.numeric import _errors as _E
from hapticsym.numeric.kernels import (
    complementary_sensitivity,
    distortion,
    feasible_environment_bounds,
    sensitivity,
    tradeoff_severity,
)
from hapticsym.numeric.responses import freqresp
from hapticsym.numeric.validation import as_frequencies, bound_on_grid

if TYPE_CHECKING:  # pragma: no cover - names for the annotations only
    from matplotlib.axes import Axes
    from numpy.typing import ArrayLike

    from hapticsym.numeric.validation import FrequencyResponseLike

__all__ = ["bode_specifications", "feasible_band", "frequency_axis"]

_UNITS = {"Hz": 1 / (2 * np.pi), "rad/s": 1.0}


def frequency_axis(w: ArrayLike, units: str = "Hz") -> tuple[np.ndarray, np.ndarray, str]:
    """``(w, x, label)``: validated positive frequencies (rad/s), the plotted values and the axis label.

    Parameters
    ----------
    w : array_like, real
        Positive, strictly increasing, 1-D frequencies in rad/s.
    units : {"Hz", "rad/s"}, optional
        Unit of the plotted axis.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray, str)
        The frequencies (rad/s), the plotted values (``w/2 pi`` for Hz) and the axis label.

    Raises
    ------
    InvalidValue
        Units other than ``"Hz"`` and ``"rad/s"``; frequencies that are not positive (log axis),
        not 1-D or not increasing.

    Examples
    --------
    >>> frequency_axis([2 * np.pi], "Hz")[1:]
    (array([1.]), 'Frequency (Hz)')
    """
    if units not in _UNITS:
        raise _E.InvalidValue(f"units {units!r}: expected 'Hz' or 'rad/s'")
    wa = as_frequencies(w, one_dimensional=True, positive=True)
    return wa, wa * _UNITS[units], f"Frequency ({units})"


def _response(x: FrequencyResponseLike, w: np.ndarray, name: str) -> np.ndarray:
    """``x`` on ``w``: a float or complex array of the grid's shape as given, anything else by freqresp."""
    if isinstance(x, np.ndarray) and x.shape == w.shape and x.dtype.kind in "fc":
        return x.astype(np.complex128)
    return freqresp(x, w, name=name)


def bode_specifications(P: FrequencyResponseLike, C: FrequencyResponseLike, R_d: FrequencyResponseLike,
                        w: ArrayLike, *, M_Theta: ArrayLike | None = None, M_S: ArrayLike | None = None,
                        M_T: ArrayLike | None = None, units: str = "Hz", ax: np.ndarray | None = None) -> Figure:
    """Bode plot of ``Theta``, ``S``, ``T`` and ``Gamma`` of the haptic loop against their specifications.

    Parameters
    ----------
    P : FrequencyResponseLike
        Device (2.1): anything :func:`~hapticsym.numeric.freqresp` reads, or the complex response
        on ``w``.
    C : FrequencyResponseLike
        Controller (2.2), in negative feedback.
    R_d : FrequencyResponseLike
        Virtual environment (2.3).
    w : array_like, real
        Positive, increasing frequencies in rad/s.
    M_Theta : array_like, real, optional
        Specification ``|Theta| <= M_Theta`` (a scalar or one value per frequency), drawn dashed.
    M_S : array_like, real, optional
        Specification ``|S| <= M_S``.
    M_T : array_like, real, optional
        Specification ``|T| <= M_T``.
    units : {"Hz", "rad/s"}, optional
        Unit of the frequency axis.
    ax : numpy.ndarray of two matplotlib Axes, optional
        Magnitude and phase axes to draw into.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into.

    Raises
    ------
    InvalidValue
        Bad units, frequencies or bounds.
    InvalidArgument
        A block :func:`~hapticsym.numeric.freqresp` does not read.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = bode_specifications((1, [1, 0, 0]), 10, (1, [1, 0.5, 10]), np.logspace(-1, 2, 50), M_S=2)
    >>> [a.get_xlabel() for a in fig.axes], fig.axes[0].get_ylabel()
    (['', 'Frequency (Hz)'], 'Magnitude')
    """
    wa, x, xlabel = frequency_axis(w, units)
    p, c, r = (_response(v, wa, n) for v, n in ((P, "P"), (C, "C"), (R_d, "R_d")))
    curves = {"|Theta| (2.5)": distortion(p, c, r), "|S| (2.13)": sensitivity(p, c),
              "|T| (2.16)": complementary_sensitivity(p, c), "|Gamma| (3.12)": tradeoff_severity(p, r)}
    if ax is None:
        fig, ax = plt.subplots(2, 1, figsize=(7, 6.5), sharex=True)
    else:
        fig = ax[0].figure
    mag, ph = ax
    colors = {}
    for label, v in curves.items():
        (line,) = mag.loglog(x, np.abs(v), label=label)
        colors[label] = line.get_color()
        ph.semilogx(x, np.degrees(np.angle(v)), color=line.get_color(), label=label)
    for spec, key, label in ((M_Theta, "|Theta| (2.5)", "M_Theta"), (M_S, "|S| (2.13)", "M_S"),
                             (M_T, "|T| (2.16)", "M_T")):
        bound = bound_on_grid(spec, wa, label)
        if bound is not None:
            mag.loglog(x, bound, "--", color=colors[key], label=f"{label} (specification)")
    mag.set_ylabel("Magnitude")
    mag.set_title("Haptic loop: distortion, sensitivities and tradeoff severity")
    mag.grid(True, which="both", alpha=0.3)
    mag.legend(fontsize=8)
    ph.set_ylabel("Phase (deg)")
    ph.set_xlabel(xlabel)
    ph.grid(True, which="both", alpha=0.3)
    return fig


def feasible_band(P: FrequencyResponseLike, w: ArrayLike, M_Theta: ArrayLike, M_S: ArrayLike, M_T: ArrayLike, *,
                  R_d: FrequencyResponseLike | None = None, units: str = "Hz", ax: Axes | None = None,
                  extra: Mapping[str, FrequencyResponseLike] | None = None) -> Figure:
    """The feasible band of ``|R_d(jw)|`` (Fig. 3.3): upper bounds (3.8), (3.10), lower bound (3.11).

    Parameters
    ----------
    P : FrequencyResponseLike
        The device (2.1): a system or its complex response on ``w``.
    w : array_like, real
        Positive, increasing frequencies in rad/s.
    M_Theta : array_like, real
        Specification on ``|Theta|`` (see :func:`~hapticsym.numeric.feasible_environment_bounds`).
    M_S : array_like, real
        Specification on ``|S|``.
    M_T : array_like, real
        Specification on ``|T|``.
    R_d : FrequencyResponseLike, optional
        A candidate virtual environment, drawn over the band.
    units : {"Hz", "rad/s"}, optional
        Unit of the frequency axis.
    ax : matplotlib.axes.Axes, optional
        The axes to draw into.
    extra : mapping of str to FrequencyResponseLike, optional
        More magnitude curves to draw, by label.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn into.

    Raises
    ------
    InvalidValue
        Bad units, frequencies or bounds.
    InvalidArgument
        A system :func:`~hapticsym.numeric.freqresp` does not read.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = feasible_band((1, [1, 0, 0]), np.logspace(-1, 1, 30), 0.5, 3, 0.5, units="rad/s")
    >>> fig.axes[0].get_xlabel(), fig.axes[0].get_ylabel()
    ('Frequency (rad/s)', '|R_d(jw)|')
    """
    wa, x, xlabel = frequency_axis(w, units)
    p = _response(P, wa, "P")
    b = feasible_environment_bounds(p, M_Theta, M_S, M_T)
    if ax is None:
        fig, ax = plt.subplots(figsize=(7, 4.5))
    else:
        fig = ax.figure
    ax.loglog(x, np.abs(p), color="0.5", lw=1, label="|P|")
    ax.loglog(x, b.upper_s, "-", label="upper bound (3.8), from M_Theta and M_S")
    ax.loglog(x, b.upper_t, "-.", label="upper bound (3.10), from M_Theta and M_T")
    ax.loglog(x, b.lower_t, "--", label="lower bound (3.11), from M_Theta and M_T")
    upper = np.where(np.isfinite(b.upper), b.upper, np.nan)
    ax.fill_between(x, b.lower_t, upper, where=b.feasible, alpha=0.15, label="feasible |R_d|")
    if R_d is not None:
        ax.loglog(x, np.abs(_response(R_d, wa, "R_d")), "k", lw=2, label="|R_d|")
    for label, sys_ in (extra or {}).items():
        ax.loglog(x, np.abs(_response(sys_, wa, label)), label=label)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("|R_d(jw)|")
    ax.set_title("Feasible virtual environments (Fig. 3.3)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return fig

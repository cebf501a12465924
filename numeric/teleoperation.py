"""Teleoperation tools on frequency responses (Chapters 5-6): the transparency diagram of
Section 5.5.2 and the sensitivity bound of Proposition 6.2.1.

Arguments are complex frequency-response arrays on a common frequency grid ``w`` (rad/s), or
transfer functions in ``s`` (sympy, python-control) evaluated on it.  The closed-loop maps
(``Theta_h``, ``T_ms``, the bound (6.8)) are the generated kernels of :mod:`hapticsym.numeric`
(:mod:`~hapticsym.numeric.teleop_kernels`), the expressions the checks verify; systems are evaluated
by :func:`~hapticsym.numeric.freqresp`.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from hapticsym.derivations.errors import InvalidValue, PoleOnAxisWarning
from hapticsym.numeric.kernels import evaluate_kernel
from hapticsym.numeric.responses import freqresp
from hapticsym.numeric.teleop_kernels import rigid_coupling as _rigid_coupling
from hapticsym.numeric.teleop_kernels import sensitivity_bound

__all__ = ["on_grid", "rigid_coupling", "worst_case_distortion", "TransparencyDiagram", "transparency_diagram",
           "sensitivity_lower_bound"]


def _frequencies(w) -> np.ndarray:
    w = np.asarray(w, dtype=float)
    if w.ndim != 1 or w.size == 0:
        raise InvalidValue(f"w must be a non-empty 1-D array of frequencies in rad/s, got shape {w.shape}")
    if not np.all(np.isfinite(w)) or np.any(w <= 0):
        raise InvalidValue("w must hold finite, positive frequencies (rad/s)")
    return w


def on_grid(x: object, w: np.ndarray, name: str) -> np.ndarray:
    """The frequency response of ``x`` on ``w``: an array of matching length is taken as given.

    Raises
    ------
    InvalidValue
        If an array's length differs from ``len(w)`` or it holds NaN/inf.
    """
    w = _frequencies(w)
    if isinstance(x, (np.ndarray, list, tuple)):
        a = np.asarray(x, dtype=complex)
        if a.shape != w.shape:
            raise InvalidValue(f"{name} has {a.shape} values for {w.shape} frequencies: the arrays must match")
    elif isinstance(x, (int, float, complex)) and not isinstance(x, bool):
        a = np.full(w.shape, complex(x))
    else:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", PoleOnAxisWarning)      # a pole is reported below
            a = freqresp(x, w, name=name)
    if not np.all(np.isfinite(a)):
        bad = w[~np.isfinite(a)][:3]
        raise InvalidValue(f"{name} is not finite at w = {bad} rad/s (a pole on the jw axis or NaN data)")
    return a


def rigid_coupling(T_m: np.ndarray, T_s: np.ndarray) -> np.ndarray:
    """``T_ms = T_m T_s/(T_m + T_s)`` (5.22), the rigidly coupled shaped master and slave (generated kernel)."""
    return _rigid_coupling(T_m, T_s)


def worst_case_distortion(T_m: np.ndarray, T_s: np.ndarray, B: np.ndarray, magnitudes: np.ndarray,
                          phases: int = 720) -> np.ndarray:
    """``max over the phase of P_e`` of ``|Theta_h|`` for ``|P_e| = M``, at each frequency (Section 5.5.2).

    Parameters
    ----------
    T_m, T_s, B : complex arrays of shape (n,)
    magnitudes : real array of shape (k,)
        The magnitudes ``M`` of ``P_e``.
    phases : int
        Number of equally spaced phases searched (the maximum is refined by a parabola through
        the best sample and its neighbours).

    Returns
    -------
    ndarray of shape (n, k)
    """
    mags = np.asarray(magnitudes, dtype=float)
    if mags.ndim != 1 or mags.size == 0 or np.any(~np.isfinite(mags)) or np.any(mags <= 0):
        raise InvalidValue("magnitudes must be a non-empty 1-D array of positive numbers")
    if phases < 8:
        raise InvalidValue(f"phases must be at least 8, got {phases}")
    phi = np.linspace(0, 2 * np.pi, phases, endpoint=False)
    out = np.empty((T_m.size, mags.size))
    for i in range(T_m.size):
        Pe = mags[:, None] * np.exp(1j * phi)[None, :]
        mag = np.abs(evaluate_kernel("transparency_h", T_m[i], T_s[i], Pe, B[i], 1))
        j = np.argmax(mag, axis=1)
        y0, y1, y2 = (mag[np.arange(mags.size), (j + d) % phases] for d in (-1, 0, 1))
        denom = y0 - 2 * y1 + y2
        with np.errstate(divide="ignore", invalid="ignore"):
            shift = np.where(denom < 0, 0.5 * (y0 - y2) / denom, 0.0)
        out[i] = np.maximum(y1, y1 - 0.25 * (y0 - y2) * shift)
    return out


@dataclass(frozen=True)
class TransparencyDiagram:
    """The transparency diagram of Section 5.5.2 (Figs. 5.7-5.8).

    ``half_T_ms = (1/2)|T_ms|`` and ``inverse_B = |1/B|`` are the asymptotes of the unity
    worst-case distortion contour (Propositions 5.4.1-5.4.2); ``worst[i, k]`` is the worst
    ``|Theta_h|`` over the phase of ``P_e`` at ``w[i]`` for ``|P_e| = magnitudes[k]``.
    """

    w: np.ndarray
    half_T_ms: np.ndarray
    inverse_B: np.ndarray
    P_e: np.ndarray | None
    magnitudes: np.ndarray
    worst: np.ndarray

    def plot(self, ax=None, levels=(0.1, 0.5, 1, 2), hz: bool = True, label: str = ""):
        """Draw the diagram (matplotlib): asymptotes, |P_e|, and the worst-case contours."""
        import matplotlib.pyplot as plt

        ax = ax or plt.gca()
        x = self.w / (2 * np.pi) if hz else self.w
        ax.loglog(x, self.half_T_ms, "b-", label=f"(1/2)|T_ms| {label}".strip())
        ax.loglog(x, self.inverse_B, "k--", label="|1/B|")
        if self.P_e is not None:
            ax.loglog(x, np.abs(self.P_e), "r-", lw=2, label="|P_e|")
        cs = ax.contour(x, self.magnitudes, self.worst.T, levels=list(levels), colors="0.5", linewidths=0.8)
        ax.clabel(cs, fmt="%g", fontsize=7)
        ax.set_xlabel("frequency (Hz)" if hz else "frequency (rad/s)")
        ax.set_ylabel("magnitude (rad/N-m)")
        ax.legend(fontsize=7)
        return ax


def transparency_diagram(T_m: object, T_s: object, B: object, P_e: object, w: object,
                         magnitudes: object | None = None, phases: int = 720) -> TransparencyDiagram:
    """The transparency diagram of a teleoperator (Section 5.5.2).

    Parameters
    ----------
    T_m, T_s, B : transfer functions or frequency-response arrays on ``w``
        Shaped master and slave (5.7)-(5.8) and coupler gain.
    P_e : transfer function, array on ``w``, or None
        The environment drawn on the diagram (not needed for the contours).
    w : 1-D array of frequencies in rad/s
    magnitudes : array of |P_e| values for the contours (default: 80 points spanning the curves)
    phases : number of phases of P_e searched for the worst case

    Returns
    -------
    TransparencyDiagram

    Raises
    ------
    InvalidValue
        Empty, non-positive or NaN frequencies, or arrays that do not match ``w``.

    Examples
    --------
    >>> import numpy as np, sympy as sp
    >>> s = sp.Symbol("s")
    >>> d = transparency_diagram(1/s**2, 1/s**2, 100, None, np.array([1.0, 10.0]))
    >>> np.round(d.half_T_ms, 4).tolist(), d.inverse_B.tolist()
    ([0.25, 0.0025], [0.01, 0.01])
    """
    w = _frequencies(w)
    Tm, Ts, Bv = (on_grid(x, w, n) for x, n in ((T_m, "T_m"), (T_s, "T_s"), (B, "B")))
    Pe = None if P_e is None else on_grid(P_e, w, "P_e")
    half = 0.5 * np.abs(rigid_coupling(Tm, Ts))
    invb = 1 / np.abs(Bv)
    if magnitudes is None:
        curves = [half, invb] + ([np.abs(Pe)] if Pe is not None else [])
        lo = min(c.min() for c in curves) / 10
        hi = max(c.max() for c in curves) * 10
        magnitudes = np.logspace(np.log10(lo), np.log10(hi), 80)
    mags = np.asarray(magnitudes, dtype=float)
    return TransparencyDiagram(w, half, invb, Pe, mags, worst_case_distortion(Tm, Ts, Bv, mags, phases))


def sensitivity_lower_bound(P_m: object, P_s: object, m: object, epsilon: float, w: object) -> np.ndarray:
    """The lower bound (6.8) of Proposition 6.2.1 on ``|S^*(jw)|``, element-wise.

    If ``|Theta^*(jw)| <= epsilon`` for every environment with ``|P_e(jw)| <= m(w)``, then
    ``|S^*_ij| >= m (1 + epsilon)/epsilon |1/P_j|`` (``P_1 = P_m``, ``P_2 = P_s``).

    Parameters
    ----------
    P_m, P_s : transfer functions or arrays on ``w``
    m : positive number, array on ``w``, or transfer function (then ``m = |m(jw)|``, e.g. the nominal ``P_e``)
    epsilon : positive number
    w : 1-D array of frequencies (rad/s)

    Returns
    -------
    ndarray of shape (2, 2, n)

    Examples
    --------
    >>> import numpy as np, sympy as sp
    >>> s = sp.Symbol("s")
    >>> sensitivity_lower_bound(1/s, 1/(2*s), 1.0, 0.5, np.array([1.0]))[:, :, 0].tolist()
    [[3.0, 6.0], [3.0, 6.0]]
    """
    if not isinstance(epsilon, (int, float)) or isinstance(epsilon, bool) or not np.isfinite(epsilon) or epsilon <= 0:
        raise InvalidValue(f"epsilon must be a positive number, got {epsilon!r}")
    w = _frequencies(w)
    Pm, Ps = on_grid(P_m, w, "P_m"), on_grid(P_s, w, "P_s")
    mm = np.abs(on_grid(m, w, "m"))
    if np.any(mm <= 0):
        raise InvalidValue("m must be positive at every frequency")
    return np.moveaxis(sensitivity_bound(Pm, Ps, mm, float(epsilon)), 0, -1)     # (n, 2, 2) -> (2, 2, n)

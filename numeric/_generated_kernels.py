"""Numeric kernels generated from the verified derivations -- DO NOT EDIT.

Written by ``hapticsym kernels`` (:mod:`hapticsym.numeric.generate`); ``hapticsym kernels --check``
fails when this file differs from what the current derivations produce.  Each function is the
expression a check verifies, printed with arithmetic and ``abs`` only: it evaluates numpy arrays,
Python scalars, and compiles with numba.  ``KERNELS`` holds, per kernel, its arguments, the
dissertation's label, where the expression comes from, the expression itself (exact, as sympy
reads it back), the complex arguments it reads only as ``|x|`` (``magnitude_args``: a magnitude is
their right input), for complex kernels the name of the function computing its denominator, and the
name of its point loop ``<kernel>__loop(args..., out, careful)``: the same expression at every point of
1-D arrays, every division written ``_quotient(a, b, careful)`` (numba overloads it), returning the number of
non-finite values (numba compiles it releasing the GIL, so ranges of a large array run on several
threads, cached on disk, in hapticsym.numeric._loops_numba).

Public, validated and documented wrappers: :mod:`hapticsym.numeric.kernels`.
"""

# ruff: noqa: E501

SYMPY_VERSION = '1.14.0'


def _quotient(a, b, careful):
    """The quotient ``a / b`` of the point loops (``<kernel>__loop``).

    Parameters
    ----------
    a : complex or float
        Dividend.
    b : complex or float
        Divisor.
    careful : bool
        Under numba: divide by Smith's algorithm where ``|a|^2`` or ``|b|^2`` is far from 1 (True),
        or give NaN there (False: the fast pass; the caller redoes it carefully).  Ignored here.

    Returns
    -------
    complex or float
        ``a / b``; under numba a complex division in real arithmetic (hapticsym.numeric._loops_numba).

    Raises
    ------
    ZeroDivisionError
        With Python scalars where ``b`` is zero (numba gives inf or nan there).
    """
    return a / b


def rendered_environment(P, C):
    """Rendered environment R = y/f of the haptic loop (2.4).

    Parameters
    ----------
    P : complex or numpy.ndarray
        Device P(jw) (2.1).
    C : complex or numpy.ndarray
        Controller C(jw), in negative feedback u = -C(y + n) (2.2).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    return P/(C*P + 1)


def rendered_environment__den(P, C):
    """Denominator of rendered_environment (2.4).

    Parameters
    ----------
    P : complex or numpy.ndarray
        Device P(jw) (2.1).
    C : complex or numpy.ndarray
        Controller C(jw), in negative feedback u = -C(y + n) (2.2).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    return C*P + 1


def rendered_environment__loop(P, C, out, careful):
    """Rendered environment R = y/f of the haptic loop (2.4), point by point into ``out``.

    Parameters
    ----------
    P : numpy.ndarray
        1-D complex array of the length of ``out``: Device P(jw) (2.1).
    C : numpy.ndarray
        1-D complex array of the length of ``out``: Controller C(jw), in negative feedback u = -C(y + n) (2.2).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_i = P[i]
        C_i = C[i]
        _v = _quotient(P_i, C_i*P_i + 1, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def distortion(P, C, R_d):
    """Distortion Theta = (R - R_d)/R_d (2.5).

    Parameters
    ----------
    P : complex or numpy.ndarray
        Device P(jw) (2.1).
    C : complex or numpy.ndarray
        Controller C(jw), in negative feedback u = -C(y + n) (2.2).
    R_d : complex or numpy.ndarray
        Virtual environment R_d(jw) (2.3).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = C*P*R_d + R_d
    return (P - _x0)/_x0


def distortion__den(P, C, R_d):
    """Denominator of distortion (2.5).

    Parameters
    ----------
    P : complex or numpy.ndarray
        Device P(jw) (2.1).
    C : complex or numpy.ndarray
        Controller C(jw), in negative feedback u = -C(y + n) (2.2).
    R_d : complex or numpy.ndarray
        Virtual environment R_d(jw) (2.3).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    return C*P*R_d + R_d


def distortion__loop(P, C, R_d, out, careful):
    """Distortion Theta = (R - R_d)/R_d (2.5), point by point into ``out``.

    Parameters
    ----------
    P : numpy.ndarray
        1-D complex array of the length of ``out``: Device P(jw) (2.1).
    C : numpy.ndarray
        1-D complex array of the length of ``out``: Controller C(jw), in negative feedback u = -C(y + n) (2.2).
    R_d : numpy.ndarray
        1-D complex array of the length of ``out``: Virtual environment R_d(jw) (2.3).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_i = P[i]
        C_i = C[i]
        R_d_i = R_d[i]
        _x0 = C_i*P_i*R_d_i + R_d_i
        _v = _quotient(P_i - _x0, _x0, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def sensitivity(P, C):
    """Bode sensitivity S = 1/(1 + PC) (2.13).

    Parameters
    ----------
    P : complex or numpy.ndarray
        Device P(jw) (2.1).
    C : complex or numpy.ndarray
        Controller C(jw), in negative feedback u = -C(y + n) (2.2).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    return 1/(C*P + 1)


def sensitivity__den(P, C):
    """Denominator of sensitivity (2.13).

    Parameters
    ----------
    P : complex or numpy.ndarray
        Device P(jw) (2.1).
    C : complex or numpy.ndarray
        Controller C(jw), in negative feedback u = -C(y + n) (2.2).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    return C*P + 1


def sensitivity__loop(P, C, out, careful):
    """Bode sensitivity S = 1/(1 + PC) (2.13), point by point into ``out``.

    Parameters
    ----------
    P : numpy.ndarray
        1-D complex array of the length of ``out``: Device P(jw) (2.1).
    C : numpy.ndarray
        1-D complex array of the length of ``out``: Controller C(jw), in negative feedback u = -C(y + n) (2.2).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_i = P[i]
        C_i = C[i]
        _v = _quotient(1.0, C_i*P_i + 1, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def complementary_sensitivity(P, C):
    """Complementary sensitivity T = PC/(1 + PC) (2.16).

    Parameters
    ----------
    P : complex or numpy.ndarray
        Device P(jw) (2.1).
    C : complex or numpy.ndarray
        Controller C(jw), in negative feedback u = -C(y + n) (2.2).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = C*P
    return _x0/(_x0 + 1)


def complementary_sensitivity__den(P, C):
    """Denominator of complementary_sensitivity (2.16).

    Parameters
    ----------
    P : complex or numpy.ndarray
        Device P(jw) (2.1).
    C : complex or numpy.ndarray
        Controller C(jw), in negative feedback u = -C(y + n) (2.2).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    return C*P + 1


def complementary_sensitivity__loop(P, C, out, careful):
    """Complementary sensitivity T = PC/(1 + PC) (2.16), point by point into ``out``.

    Parameters
    ----------
    P : numpy.ndarray
        1-D complex array of the length of ``out``: Device P(jw) (2.1).
    C : numpy.ndarray
        1-D complex array of the length of ``out``: Controller C(jw), in negative feedback u = -C(y + n) (2.2).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_i = P[i]
        C_i = C[i]
        _x0 = C_i*P_i
        _v = _quotient(_x0, _x0 + 1, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def open_loop_distortion(P, R_d):
    """Open-loop distortion Theta_o = (P - R_d)/R_d (3.14).

    Parameters
    ----------
    P : complex or numpy.ndarray
        Device P(jw) (2.1).
    R_d : complex or numpy.ndarray
        Virtual environment R_d(jw) (2.3).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    return (P - R_d)/R_d


def open_loop_distortion__den(P, R_d):
    """Denominator of open_loop_distortion (3.14).

    Parameters
    ----------
    P : complex or numpy.ndarray
        Device P(jw) (2.1).
    R_d : complex or numpy.ndarray
        Virtual environment R_d(jw) (2.3).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    return R_d


def open_loop_distortion__loop(P, R_d, out, careful):
    """Open-loop distortion Theta_o = (P - R_d)/R_d (3.14), point by point into ``out``.

    Parameters
    ----------
    P : numpy.ndarray
        1-D complex array of the length of ``out``: Device P(jw) (2.1).
    R_d : numpy.ndarray
        1-D complex array of the length of ``out``: Virtual environment R_d(jw) (2.3).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_i = P[i]
        R_d_i = R_d[i]
        _v = _quotient(P_i - R_d_i, R_d_i, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def tradeoff_severity(P, R_d):
    """Tradeoff severity Gamma of the haptic model-matching plant (3.12).

    Parameters
    ----------
    P : complex or numpy.ndarray
        Device P(jw) (2.1).
    R_d : complex or numpy.ndarray
        Virtual environment R_d(jw) (2.3).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    return P/(P - R_d)


def tradeoff_severity__den(P, R_d):
    """Denominator of tradeoff_severity (3.12).

    Parameters
    ----------
    P : complex or numpy.ndarray
        Device P(jw) (2.1).
    R_d : complex or numpy.ndarray
        Virtual environment R_d(jw) (2.3).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    return P - R_d


def tradeoff_severity__loop(P, R_d, out, careful):
    """Tradeoff severity Gamma of the haptic model-matching plant (3.12), point by point into ``out``.

    Parameters
    ----------
    P : numpy.ndarray
        1-D complex array of the length of ``out``: Device P(jw) (2.1).
    R_d : numpy.ndarray
        1-D complex array of the length of ``out``: Virtual environment R_d(jw) (2.3).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_i = P[i]
        R_d_i = R_d[i]
        _v = _quotient(P_i, P_i - R_d_i, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def environment_upper_bound_s(P, M_Theta, M_S):
    """Upper bound on |R_d| from |Theta| <= M_Theta, |S| <= M_S (3.8).

    Parameters
    ----------
    P : complex or numpy.ndarray
        Device P(jw) (2.1).
    M_Theta : float or numpy.ndarray
        Specification |Theta(jw)| <= M_Theta (Section 3.2), 0 <= M_Theta < 1.
    M_S : float or numpy.ndarray
        Specification |S(jw)| <= M_S (Section 3.2).

    Returns
    -------
    float or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    return M_S*abs(P)/(1 - M_Theta)


def environment_upper_bound_s__loop(P, M_Theta, M_S, out, careful):
    """Upper bound on |R_d| from |Theta| <= M_Theta, |S| <= M_S (3.8), point by point into ``out``.

    Parameters
    ----------
    P : numpy.ndarray
        1-D complex array of the length of ``out``: Device P(jw) (2.1).
    M_Theta : numpy.ndarray
        1-D float array of the length of ``out``: Specification |Theta(jw)| <= M_Theta (Section 3.2), 0 <= M_Theta < 1.
    M_S : numpy.ndarray
        1-D float array of the length of ``out``: Specification |S(jw)| <= M_S (Section 3.2).
    out : numpy.ndarray
        1-D float64 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_i = P[i]
        M_Theta_i = M_Theta[i]
        M_S_i = M_S[i]
        _v = _quotient(M_S_i*abs(P_i), 1 - M_Theta_i, careful)
        out[i] = _v
        _z = _v
        bad += not (_z - _z == 0)
    return bad


def environment_upper_bound_t(P, M_Theta, M_T):
    """Upper bound on |R_d| from |Theta| <= M_Theta, |T| <= M_T (3.10).

    Parameters
    ----------
    P : complex or numpy.ndarray
        Device P(jw) (2.1).
    M_Theta : float or numpy.ndarray
        Specification |Theta(jw)| <= M_Theta (Section 3.2), 0 <= M_Theta < 1.
    M_T : float or numpy.ndarray
        Specification |T(jw)| <= M_T (Section 3.2), 0 <= M_T < 1 for the lower bound.

    Returns
    -------
    float or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = abs(P)
    return (M_T*_x0 + _x0)/(1 - M_Theta)


def environment_upper_bound_t__loop(P, M_Theta, M_T, out, careful):
    """Upper bound on |R_d| from |Theta| <= M_Theta, |T| <= M_T (3.10), point by point into ``out``.

    Parameters
    ----------
    P : numpy.ndarray
        1-D complex array of the length of ``out``: Device P(jw) (2.1).
    M_Theta : numpy.ndarray
        1-D float array of the length of ``out``: Specification |Theta(jw)| <= M_Theta (Section 3.2), 0 <= M_Theta < 1.
    M_T : numpy.ndarray
        1-D float array of the length of ``out``: Specification |T(jw)| <= M_T (Section 3.2), 0 <= M_T < 1 for the lower bound.
    out : numpy.ndarray
        1-D float64 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_i = P[i]
        M_Theta_i = M_Theta[i]
        M_T_i = M_T[i]
        _x0 = abs(P_i)
        _v = _quotient(M_T_i*_x0 + _x0, 1 - M_Theta_i, careful)
        out[i] = _v
        _z = _v
        bad += not (_z - _z == 0)
    return bad


def environment_lower_bound_t(P, M_Theta, M_T):
    """Lower bound on |R_d| from |Theta| <= M_Theta, |T| <= M_T (3.11).

    Parameters
    ----------
    P : complex or numpy.ndarray
        Device P(jw) (2.1).
    M_Theta : float or numpy.ndarray
        Specification |Theta(jw)| <= M_Theta (Section 3.2), 0 <= M_Theta < 1.
    M_T : float or numpy.ndarray
        Specification |T(jw)| <= M_T (Section 3.2), 0 <= M_T < 1 for the lower bound.

    Returns
    -------
    float or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = abs(P)
    return (-M_T*_x0 + _x0)/(M_Theta + 1)


def environment_lower_bound_t__loop(P, M_Theta, M_T, out, careful):
    """Lower bound on |R_d| from |Theta| <= M_Theta, |T| <= M_T (3.11), point by point into ``out``.

    Parameters
    ----------
    P : numpy.ndarray
        1-D complex array of the length of ``out``: Device P(jw) (2.1).
    M_Theta : numpy.ndarray
        1-D float array of the length of ``out``: Specification |Theta(jw)| <= M_Theta (Section 3.2), 0 <= M_Theta < 1.
    M_T : numpy.ndarray
        1-D float array of the length of ``out``: Specification |T(jw)| <= M_T (Section 3.2), 0 <= M_T < 1 for the lower bound.
    out : numpy.ndarray
        1-D float64 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_i = P[i]
        M_Theta_i = M_Theta[i]
        M_T_i = M_T[i]
        _x0 = abs(P_i)
        _v = _quotient(-M_T_i*_x0 + _x0, M_Theta_i + 1, careful)
        out[i] = _v
        _z = _v
        bad += not (_z - _z == 0)
    return bad


def coupler_distortion(H11, H12, H21, H22, R_d):
    """Distortion Theta_c of the coupled loop from the hybrid matrix (4.12).

    Parameters
    ----------
    H11 : complex or numpy.ndarray
        Hybrid matrix entry y/f (4.4).
    H12 : complex or numpy.ndarray
        Hybrid matrix entry y/y'_d (4.4).
    H21 : complex or numpy.ndarray
        Hybrid matrix entry f_e/f (4.4).
    H22 : complex or numpy.ndarray
        Hybrid matrix entry f_e/y'_d (4.4).
    R_d : complex or numpy.ndarray
        Virtual environment R_d(jw) (2.3).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = H22*(R_d*R_d) - R_d
    return (H11*H22*R_d - H11 - H12*H21*R_d - _x0)/_x0


def coupler_distortion__den(H11, H12, H21, H22, R_d):
    """Denominator of coupler_distortion (4.12).

    Parameters
    ----------
    H11 : complex or numpy.ndarray
        Hybrid matrix entry y/f (4.4).
    H12 : complex or numpy.ndarray
        Hybrid matrix entry y/y'_d (4.4).
    H21 : complex or numpy.ndarray
        Hybrid matrix entry f_e/f (4.4).
    H22 : complex or numpy.ndarray
        Hybrid matrix entry f_e/y'_d (4.4).
    R_d : complex or numpy.ndarray
        Virtual environment R_d(jw) (2.3).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    return H22*(R_d*R_d) - R_d


def coupler_distortion__loop(H11, H12, H21, H22, R_d, out, careful):
    """Distortion Theta_c of the coupled loop from the hybrid matrix (4.12), point by point into ``out``.

    Parameters
    ----------
    H11 : numpy.ndarray
        1-D complex array of the length of ``out``: Hybrid matrix entry y/f (4.4).
    H12 : numpy.ndarray
        1-D complex array of the length of ``out``: Hybrid matrix entry y/y'_d (4.4).
    H21 : numpy.ndarray
        1-D complex array of the length of ``out``: Hybrid matrix entry f_e/f (4.4).
    H22 : numpy.ndarray
        1-D complex array of the length of ``out``: Hybrid matrix entry f_e/y'_d (4.4).
    R_d : numpy.ndarray
        1-D complex array of the length of ``out``: Virtual environment R_d(jw) (2.3).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        H11_i = H11[i]
        H12_i = H12[i]
        H21_i = H21[i]
        H22_i = H22[i]
        R_d_i = R_d[i]
        _x0 = H22_i*(R_d_i*R_d_i) - R_d_i
        _v = _quotient(H11_i*H22_i*R_d_i - H11_i - H12_i*H21_i*R_d_i - _x0, _x0, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def cancellation_coupler_distortion(H11, H12, H21, R_d):
    """Distortion Theta_c of a coupler with H22 = 0 (4.13).

    Parameters
    ----------
    H11 : complex or numpy.ndarray
        Hybrid matrix entry y/f (4.4).
    H12 : complex or numpy.ndarray
        Hybrid matrix entry y/y'_d (4.4).
    H21 : complex or numpy.ndarray
        Hybrid matrix entry f_e/f (4.4).
    R_d : complex or numpy.ndarray
        Virtual environment R_d(jw) (2.3).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    return H11/R_d + H12*H21 - 1


def cancellation_coupler_distortion__den(H11, H12, H21, R_d):
    """Denominator of cancellation_coupler_distortion (4.13).

    Parameters
    ----------
    H11 : complex or numpy.ndarray
        Hybrid matrix entry y/f (4.4).
    H12 : complex or numpy.ndarray
        Hybrid matrix entry y/y'_d (4.4).
    H21 : complex or numpy.ndarray
        Hybrid matrix entry f_e/f (4.4).
    R_d : complex or numpy.ndarray
        Virtual environment R_d(jw) (2.3).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    return R_d


def cancellation_coupler_distortion__loop(H11, H12, H21, R_d, out, careful):
    """Distortion Theta_c of a coupler with H22 = 0 (4.13), point by point into ``out``.

    Parameters
    ----------
    H11 : numpy.ndarray
        1-D complex array of the length of ``out``: Hybrid matrix entry y/f (4.4).
    H12 : numpy.ndarray
        1-D complex array of the length of ``out``: Hybrid matrix entry y/y'_d (4.4).
    H21 : numpy.ndarray
        1-D complex array of the length of ``out``: Hybrid matrix entry f_e/f (4.4).
    R_d : numpy.ndarray
        1-D complex array of the length of ``out``: Virtual environment R_d(jw) (2.3).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        H11_i = H11[i]
        H12_i = H12[i]
        H21_i = H21[i]
        R_d_i = R_d[i]
        _v = _quotient(H11_i, R_d_i, careful) + H12_i*H21_i - 1
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def coupler_distortion_bound(H11, H12, H21, epsilon):
    """Bound on |Theta_c| of a cancellation coupler over |R_d| >= epsilon (4.15).

    Parameters
    ----------
    H11 : complex or numpy.ndarray
        Hybrid matrix entry y/f (4.4).
    H12 : complex or numpy.ndarray
        Hybrid matrix entry y/y'_d (4.4).
    H21 : complex or numpy.ndarray
        Hybrid matrix entry f_e/f (4.4).
    epsilon : float or numpy.ndarray
        Lower bound on |R_d(jw)| of the class (4.14), positive.

    Returns
    -------
    float or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    return abs(H12*H21 - 1) + abs(H11)/epsilon


def coupler_distortion_bound__loop(H11, H12, H21, epsilon, out, careful):
    """Bound on |Theta_c| of a cancellation coupler over |R_d| >= epsilon (4.15), point by point into ``out``.

    Parameters
    ----------
    H11 : numpy.ndarray
        1-D complex array of the length of ``out``: Hybrid matrix entry y/f (4.4).
    H12 : numpy.ndarray
        1-D complex array of the length of ``out``: Hybrid matrix entry y/y'_d (4.4).
    H21 : numpy.ndarray
        1-D complex array of the length of ``out``: Hybrid matrix entry f_e/f (4.4).
    epsilon : numpy.ndarray
        1-D float array of the length of ``out``: Lower bound on |R_d(jw)| of the class (4.14), positive.
    out : numpy.ndarray
        1-D float64 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        H11_i = H11[i]
        H12_i = H12[i]
        H21_i = H21[i]
        epsilon_i = epsilon[i]
        _v = abs(H12_i*H21_i - 1) + _quotient(abs(H11_i), epsilon_i, careful)
        out[i] = _v
        _z = _v
        bad += not (_z - _z == 0)
    return bad


def free_free_11(P_m, P_s, C_m, C_4, C_1, C_s):
    """Free-free dynamics T_ff[11] of the hardware loop (6.3).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    C_m : complex or numpy.ndarray
        Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : complex or numpy.ndarray
        Controller entry C_4 (5.5).
    C_1 : complex or numpy.ndarray
        Controller entry C_1 (5.5).
    C_s : complex or numpy.ndarray
        Controller entry C_s (5.5).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = C_s*P_s
    _x1 = C_m*P_m
    return (P_m*_x0 - P_m)/(C_1*C_4*P_m*P_s - _x0*_x1 + _x0 + _x1 - 1)


def free_free_11__den(P_m, P_s, C_m, C_4, C_1, C_s):
    """Denominator of free_free_11 (6.3).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    C_m : complex or numpy.ndarray
        Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : complex or numpy.ndarray
        Controller entry C_4 (5.5).
    C_1 : complex or numpy.ndarray
        Controller entry C_1 (5.5).
    C_s : complex or numpy.ndarray
        Controller entry C_s (5.5).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = C_m*P_m
    _x1 = C_s*P_s
    return C_1*C_4*P_m*P_s - _x0*_x1 + _x0 + _x1 - 1


def free_free_11__loop(P_m, P_s, C_m, C_4, C_1, C_s, out, careful):
    """Free-free dynamics T_ff[11] of the hardware loop (6.3), point by point into ``out``.

    Parameters
    ----------
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    C_m : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_4 (5.5).
    C_1 : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_1 (5.5).
    C_s : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_s (5.5).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_m_i = P_m[i]
        P_s_i = P_s[i]
        C_m_i = C_m[i]
        C_4_i = C_4[i]
        C_1_i = C_1[i]
        C_s_i = C_s[i]
        _x0 = C_s_i*P_s_i
        _x1 = C_m_i*P_m_i
        _v = _quotient(P_m_i*_x0 - P_m_i, C_1_i*C_4_i*P_m_i*P_s_i - _x0*_x1 + _x0 + _x1 - 1, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def output_sensitivity_11(P_m, P_s, C_m, C_4, C_1, C_s):
    """Output sensitivity S[11] of the hardware loop (6.1).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    C_m : complex or numpy.ndarray
        Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : complex or numpy.ndarray
        Controller entry C_4 (5.5).
    C_1 : complex or numpy.ndarray
        Controller entry C_1 (5.5).
    C_s : complex or numpy.ndarray
        Controller entry C_s (5.5).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = C_s*P_s
    _x1 = _x0 - 1
    _x2 = C_m*P_m
    return _x1/(C_1*C_4*P_m*P_s - _x0*_x2 + _x1 + _x2)


def output_sensitivity_11__den(P_m, P_s, C_m, C_4, C_1, C_s):
    """Denominator of output_sensitivity_11 (6.1).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    C_m : complex or numpy.ndarray
        Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : complex or numpy.ndarray
        Controller entry C_4 (5.5).
    C_1 : complex or numpy.ndarray
        Controller entry C_1 (5.5).
    C_s : complex or numpy.ndarray
        Controller entry C_s (5.5).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = C_m*P_m
    _x1 = C_s*P_s
    return C_1*C_4*P_m*P_s - _x0*_x1 + _x0 + _x1 - 1


def output_sensitivity_11__loop(P_m, P_s, C_m, C_4, C_1, C_s, out, careful):
    """Output sensitivity S[11] of the hardware loop (6.1), point by point into ``out``.

    Parameters
    ----------
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    C_m : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_4 (5.5).
    C_1 : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_1 (5.5).
    C_s : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_s (5.5).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_m_i = P_m[i]
        P_s_i = P_s[i]
        C_m_i = C_m[i]
        C_4_i = C_4[i]
        C_1_i = C_1[i]
        C_s_i = C_s[i]
        _x0 = C_s_i*P_s_i
        _x1 = _x0 - 1
        _x2 = C_m_i*P_m_i
        _v = _quotient(_x1, C_1_i*C_4_i*P_m_i*P_s_i - _x0*_x2 + _x1 + _x2, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def teleoperator_free_free_11(T_m, T_s, A, B):
    """Free-free dynamics T_ff[11] in the design parameters (6.5).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = B*T_m
    return (T_m + T_s*_x0)/(B*T_s + _x0 + 1)


def teleoperator_free_free_11__den(T_m, T_s, A, B):
    """Denominator of teleoperator_free_free_11 (6.5).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    return B*T_m + B*T_s + 1


def teleoperator_free_free_11__loop(T_m, T_s, A, B, out, careful):
    """Free-free dynamics T_ff[11] in the design parameters (6.5), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    A : numpy.ndarray
        1-D complex array of the length of ``out``: Motion scaling A of the virtual coupler (5.9).
    B : numpy.ndarray
        1-D complex array of the length of ``out``: Gain B of the virtual coupler (5.9).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        B_i = B[i]
        _x0 = B_i*T_m_i
        _v = _quotient(T_m_i + T_s_i*_x0, B_i*T_s_i + _x0 + 1, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def teleoperator_sensitivity_11(T_m, T_s, A, B, P_m, P_s):
    """Output sensitivity S[11] in the design parameters (6.6).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = B*P_m
    return (B*T_m*T_s + T_m)/(P_m + T_m*_x0 + T_s*_x0)


def teleoperator_sensitivity_11__den(T_m, T_s, A, B, P_m, P_s):
    """Denominator of teleoperator_sensitivity_11 (6.6).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = B*P_m
    return P_m + T_m*_x0 + T_s*_x0


def teleoperator_sensitivity_11__loop(T_m, T_s, A, B, P_m, P_s, out, careful):
    """Output sensitivity S[11] in the design parameters (6.6), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    A : numpy.ndarray
        1-D complex array of the length of ``out``: Motion scaling A of the virtual coupler (5.9).
    B : numpy.ndarray
        1-D complex array of the length of ``out``: Gain B of the virtual coupler (5.9).
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        B_i = B[i]
        P_m_i = P_m[i]
        _x0 = B_i*P_m_i
        _v = _quotient(B_i*T_m_i*T_s_i + T_m_i, P_m_i + T_m_i*_x0 + T_s_i*_x0, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def s_star_11(T_m, T_s, A, P_m, P_s):
    """S*[11], the sensitivity as B -> oo (6.7).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    return T_m*T_s/(P_m*T_m + P_m*T_s)


def s_star_11__den(T_m, T_s, A, P_m, P_s):
    """Denominator of s_star_11 (6.7).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    return P_m*T_m + P_m*T_s


def s_star_11__loop(T_m, T_s, A, P_m, P_s, out, careful):
    """S*[11], the sensitivity as B -> oo (6.7), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    A : numpy.ndarray
        1-D complex array of the length of ``out``: Motion scaling A of the virtual coupler (5.9).
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        P_m_i = P_m[i]
        _v = _quotient(T_m_i*T_s_i, P_m_i*T_m_i + P_m_i*T_s_i, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def free_free_12(P_m, P_s, C_m, C_4, C_1, C_s):
    """Free-free dynamics T_ff[12] of the hardware loop (6.3).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    C_m : complex or numpy.ndarray
        Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : complex or numpy.ndarray
        Controller entry C_4 (5.5).
    C_1 : complex or numpy.ndarray
        Controller entry C_1 (5.5).
    C_s : complex or numpy.ndarray
        Controller entry C_s (5.5).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = C_m*P_m
    _x1 = C_s*P_s
    _x2 = C_4*P_m*P_s
    return -_x2/(C_1*_x2 - _x0*_x1 + _x0 + _x1 - 1)


def free_free_12__den(P_m, P_s, C_m, C_4, C_1, C_s):
    """Denominator of free_free_12 (6.3).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    C_m : complex or numpy.ndarray
        Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : complex or numpy.ndarray
        Controller entry C_4 (5.5).
    C_1 : complex or numpy.ndarray
        Controller entry C_1 (5.5).
    C_s : complex or numpy.ndarray
        Controller entry C_s (5.5).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = C_m*P_m
    _x1 = C_s*P_s
    return C_1*C_4*P_m*P_s - _x0*_x1 + _x0 + _x1 - 1


def free_free_12__loop(P_m, P_s, C_m, C_4, C_1, C_s, out, careful):
    """Free-free dynamics T_ff[12] of the hardware loop (6.3), point by point into ``out``.

    Parameters
    ----------
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    C_m : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_4 (5.5).
    C_1 : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_1 (5.5).
    C_s : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_s (5.5).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_m_i = P_m[i]
        P_s_i = P_s[i]
        C_m_i = C_m[i]
        C_4_i = C_4[i]
        C_1_i = C_1[i]
        C_s_i = C_s[i]
        _x0 = C_m_i*P_m_i
        _x1 = C_s_i*P_s_i
        _x2 = C_4_i*P_m_i*P_s_i
        _v = _quotient(-_x2, C_1_i*_x2 - _x0*_x1 + _x0 + _x1 - 1, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def output_sensitivity_12(P_m, P_s, C_m, C_4, C_1, C_s):
    """Output sensitivity S[12] of the hardware loop (6.1).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    C_m : complex or numpy.ndarray
        Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : complex or numpy.ndarray
        Controller entry C_4 (5.5).
    C_1 : complex or numpy.ndarray
        Controller entry C_1 (5.5).
    C_s : complex or numpy.ndarray
        Controller entry C_s (5.5).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = C_m*P_m
    _x1 = C_s*P_s
    _x2 = C_4*P_m
    return -_x2/(C_1*P_s*_x2 - _x0*_x1 + _x0 + _x1 - 1)


def output_sensitivity_12__den(P_m, P_s, C_m, C_4, C_1, C_s):
    """Denominator of output_sensitivity_12 (6.1).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    C_m : complex or numpy.ndarray
        Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : complex or numpy.ndarray
        Controller entry C_4 (5.5).
    C_1 : complex or numpy.ndarray
        Controller entry C_1 (5.5).
    C_s : complex or numpy.ndarray
        Controller entry C_s (5.5).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = C_m*P_m
    _x1 = C_s*P_s
    return C_1*C_4*P_m*P_s - _x0*_x1 + _x0 + _x1 - 1


def output_sensitivity_12__loop(P_m, P_s, C_m, C_4, C_1, C_s, out, careful):
    """Output sensitivity S[12] of the hardware loop (6.1), point by point into ``out``.

    Parameters
    ----------
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    C_m : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_4 (5.5).
    C_1 : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_1 (5.5).
    C_s : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_s (5.5).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_m_i = P_m[i]
        P_s_i = P_s[i]
        C_m_i = C_m[i]
        C_4_i = C_4[i]
        C_1_i = C_1[i]
        C_s_i = C_s[i]
        _x0 = C_m_i*P_m_i
        _x1 = C_s_i*P_s_i
        _x2 = C_4_i*P_m_i
        _v = _quotient(-_x2, C_1_i*P_s_i*_x2 - _x0*_x1 + _x0 + _x1 - 1, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def teleoperator_free_free_12(T_m, T_s, A, B):
    """Free-free dynamics T_ff[12] in the design parameters (6.5).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = B*T_m
    return A*T_s*_x0/(B*T_s + _x0 + 1)


def teleoperator_free_free_12__den(T_m, T_s, A, B):
    """Denominator of teleoperator_free_free_12 (6.5).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    return B*T_m + B*T_s + 1


def teleoperator_free_free_12__loop(T_m, T_s, A, B, out, careful):
    """Free-free dynamics T_ff[12] in the design parameters (6.5), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    A : numpy.ndarray
        1-D complex array of the length of ``out``: Motion scaling A of the virtual coupler (5.9).
    B : numpy.ndarray
        1-D complex array of the length of ``out``: Gain B of the virtual coupler (5.9).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        A_i = A[i]
        B_i = B[i]
        _x0 = B_i*T_m_i
        _v = _quotient(A_i*T_s_i*_x0, B_i*T_s_i + _x0 + 1, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def teleoperator_sensitivity_12(T_m, T_s, A, B, P_m, P_s):
    """Output sensitivity S[12] in the design parameters (6.6).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = B*P_s
    return A*B*T_m*T_s/(P_s + T_m*_x0 + T_s*_x0)


def teleoperator_sensitivity_12__den(T_m, T_s, A, B, P_m, P_s):
    """Denominator of teleoperator_sensitivity_12 (6.6).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = B*P_s
    return P_s + T_m*_x0 + T_s*_x0


def teleoperator_sensitivity_12__loop(T_m, T_s, A, B, P_m, P_s, out, careful):
    """Output sensitivity S[12] in the design parameters (6.6), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    A : numpy.ndarray
        1-D complex array of the length of ``out``: Motion scaling A of the virtual coupler (5.9).
    B : numpy.ndarray
        1-D complex array of the length of ``out``: Gain B of the virtual coupler (5.9).
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        A_i = A[i]
        B_i = B[i]
        P_s_i = P_s[i]
        _x0 = B_i*P_s_i
        _v = _quotient(A_i*B_i*T_m_i*T_s_i, P_s_i + T_m_i*_x0 + T_s_i*_x0, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def s_star_12(T_m, T_s, A, P_m, P_s):
    """S*[12], the sensitivity as B -> oo (6.7).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    return A*T_m*T_s/(P_s*T_m + P_s*T_s)


def s_star_12__den(T_m, T_s, A, P_m, P_s):
    """Denominator of s_star_12 (6.7).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    return P_s*T_m + P_s*T_s


def s_star_12__loop(T_m, T_s, A, P_m, P_s, out, careful):
    """S*[12], the sensitivity as B -> oo (6.7), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    A : numpy.ndarray
        1-D complex array of the length of ``out``: Motion scaling A of the virtual coupler (5.9).
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        A_i = A[i]
        P_s_i = P_s[i]
        _v = _quotient(A_i*T_m_i*T_s_i, P_s_i*T_m_i + P_s_i*T_s_i, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def free_free_21(P_m, P_s, C_m, C_4, C_1, C_s):
    """Free-free dynamics T_ff[21] of the hardware loop (6.3).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    C_m : complex or numpy.ndarray
        Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : complex or numpy.ndarray
        Controller entry C_4 (5.5).
    C_1 : complex or numpy.ndarray
        Controller entry C_1 (5.5).
    C_s : complex or numpy.ndarray
        Controller entry C_s (5.5).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = C_m*P_m
    _x1 = C_s*P_s
    _x2 = C_1*P_m*P_s
    return -_x2/(C_4*_x2 - _x0*_x1 + _x0 + _x1 - 1)


def free_free_21__den(P_m, P_s, C_m, C_4, C_1, C_s):
    """Denominator of free_free_21 (6.3).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    C_m : complex or numpy.ndarray
        Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : complex or numpy.ndarray
        Controller entry C_4 (5.5).
    C_1 : complex or numpy.ndarray
        Controller entry C_1 (5.5).
    C_s : complex or numpy.ndarray
        Controller entry C_s (5.5).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = C_m*P_m
    _x1 = C_s*P_s
    return C_1*C_4*P_m*P_s - _x0*_x1 + _x0 + _x1 - 1


def free_free_21__loop(P_m, P_s, C_m, C_4, C_1, C_s, out, careful):
    """Free-free dynamics T_ff[21] of the hardware loop (6.3), point by point into ``out``.

    Parameters
    ----------
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    C_m : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_4 (5.5).
    C_1 : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_1 (5.5).
    C_s : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_s (5.5).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_m_i = P_m[i]
        P_s_i = P_s[i]
        C_m_i = C_m[i]
        C_4_i = C_4[i]
        C_1_i = C_1[i]
        C_s_i = C_s[i]
        _x0 = C_m_i*P_m_i
        _x1 = C_s_i*P_s_i
        _x2 = C_1_i*P_m_i*P_s_i
        _v = _quotient(-_x2, C_4_i*_x2 - _x0*_x1 + _x0 + _x1 - 1, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def output_sensitivity_21(P_m, P_s, C_m, C_4, C_1, C_s):
    """Output sensitivity S[21] of the hardware loop (6.1).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    C_m : complex or numpy.ndarray
        Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : complex or numpy.ndarray
        Controller entry C_4 (5.5).
    C_1 : complex or numpy.ndarray
        Controller entry C_1 (5.5).
    C_s : complex or numpy.ndarray
        Controller entry C_s (5.5).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = C_m*P_m
    _x1 = C_s*P_s
    _x2 = C_1*P_s
    return -_x2/(C_4*P_m*_x2 - _x0*_x1 + _x0 + _x1 - 1)


def output_sensitivity_21__den(P_m, P_s, C_m, C_4, C_1, C_s):
    """Denominator of output_sensitivity_21 (6.1).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    C_m : complex or numpy.ndarray
        Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : complex or numpy.ndarray
        Controller entry C_4 (5.5).
    C_1 : complex or numpy.ndarray
        Controller entry C_1 (5.5).
    C_s : complex or numpy.ndarray
        Controller entry C_s (5.5).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = C_m*P_m
    _x1 = C_s*P_s
    return C_1*C_4*P_m*P_s - _x0*_x1 + _x0 + _x1 - 1


def output_sensitivity_21__loop(P_m, P_s, C_m, C_4, C_1, C_s, out, careful):
    """Output sensitivity S[21] of the hardware loop (6.1), point by point into ``out``.

    Parameters
    ----------
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    C_m : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_4 (5.5).
    C_1 : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_1 (5.5).
    C_s : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_s (5.5).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_m_i = P_m[i]
        P_s_i = P_s[i]
        C_m_i = C_m[i]
        C_4_i = C_4[i]
        C_1_i = C_1[i]
        C_s_i = C_s[i]
        _x0 = C_m_i*P_m_i
        _x1 = C_s_i*P_s_i
        _x2 = C_1_i*P_s_i
        _v = _quotient(-_x2, C_4_i*P_m_i*_x2 - _x0*_x1 + _x0 + _x1 - 1, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def teleoperator_free_free_21(T_m, T_s, A, B):
    """Free-free dynamics T_ff[21] in the design parameters (6.5).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = A*B
    return B*T_m*T_s/(A + T_m*_x0 + T_s*_x0)


def teleoperator_free_free_21__den(T_m, T_s, A, B):
    """Denominator of teleoperator_free_free_21 (6.5).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = A*B
    return A + T_m*_x0 + T_s*_x0


def teleoperator_free_free_21__loop(T_m, T_s, A, B, out, careful):
    """Free-free dynamics T_ff[21] in the design parameters (6.5), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    A : numpy.ndarray
        1-D complex array of the length of ``out``: Motion scaling A of the virtual coupler (5.9).
    B : numpy.ndarray
        1-D complex array of the length of ``out``: Gain B of the virtual coupler (5.9).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        A_i = A[i]
        B_i = B[i]
        _x0 = A_i*B_i
        _v = _quotient(B_i*T_m_i*T_s_i, A_i + T_m_i*_x0 + T_s_i*_x0, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def teleoperator_sensitivity_21(T_m, T_s, A, B, P_m, P_s):
    """Output sensitivity S[21] in the design parameters (6.6).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = A*P_m
    _x1 = B*_x0
    return B*T_m*T_s/(T_m*_x1 + T_s*_x1 + _x0)


def teleoperator_sensitivity_21__den(T_m, T_s, A, B, P_m, P_s):
    """Denominator of teleoperator_sensitivity_21 (6.6).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = A*P_m
    _x1 = B*_x0
    return T_m*_x1 + T_s*_x1 + _x0


def teleoperator_sensitivity_21__loop(T_m, T_s, A, B, P_m, P_s, out, careful):
    """Output sensitivity S[21] in the design parameters (6.6), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    A : numpy.ndarray
        1-D complex array of the length of ``out``: Motion scaling A of the virtual coupler (5.9).
    B : numpy.ndarray
        1-D complex array of the length of ``out``: Gain B of the virtual coupler (5.9).
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        A_i = A[i]
        B_i = B[i]
        P_m_i = P_m[i]
        _x0 = A_i*P_m_i
        _x1 = B_i*_x0
        _v = _quotient(B_i*T_m_i*T_s_i, T_m_i*_x1 + T_s_i*_x1 + _x0, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def s_star_21(T_m, T_s, A, P_m, P_s):
    """S*[21], the sensitivity as B -> oo (6.7).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = A*P_m
    return T_m*T_s/(T_m*_x0 + T_s*_x0)


def s_star_21__den(T_m, T_s, A, P_m, P_s):
    """Denominator of s_star_21 (6.7).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = A*P_m
    return T_m*_x0 + T_s*_x0


def s_star_21__loop(T_m, T_s, A, P_m, P_s, out, careful):
    """S*[21], the sensitivity as B -> oo (6.7), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    A : numpy.ndarray
        1-D complex array of the length of ``out``: Motion scaling A of the virtual coupler (5.9).
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        A_i = A[i]
        P_m_i = P_m[i]
        _x0 = A_i*P_m_i
        _v = _quotient(T_m_i*T_s_i, T_m_i*_x0 + T_s_i*_x0, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def free_free_22(P_m, P_s, C_m, C_4, C_1, C_s):
    """Free-free dynamics T_ff[22] of the hardware loop (6.3).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    C_m : complex or numpy.ndarray
        Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : complex or numpy.ndarray
        Controller entry C_4 (5.5).
    C_1 : complex or numpy.ndarray
        Controller entry C_1 (5.5).
    C_s : complex or numpy.ndarray
        Controller entry C_s (5.5).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = C_m*P_m
    _x1 = C_s*P_s
    return (P_s*_x0 - P_s)/(C_1*C_4*P_m*P_s - _x0*_x1 + _x0 + _x1 - 1)


def free_free_22__den(P_m, P_s, C_m, C_4, C_1, C_s):
    """Denominator of free_free_22 (6.3).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    C_m : complex or numpy.ndarray
        Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : complex or numpy.ndarray
        Controller entry C_4 (5.5).
    C_1 : complex or numpy.ndarray
        Controller entry C_1 (5.5).
    C_s : complex or numpy.ndarray
        Controller entry C_s (5.5).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = C_m*P_m
    _x1 = C_s*P_s
    return C_1*C_4*P_m*P_s - _x0*_x1 + _x0 + _x1 - 1


def free_free_22__loop(P_m, P_s, C_m, C_4, C_1, C_s, out, careful):
    """Free-free dynamics T_ff[22] of the hardware loop (6.3), point by point into ``out``.

    Parameters
    ----------
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    C_m : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_4 (5.5).
    C_1 : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_1 (5.5).
    C_s : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_s (5.5).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_m_i = P_m[i]
        P_s_i = P_s[i]
        C_m_i = C_m[i]
        C_4_i = C_4[i]
        C_1_i = C_1[i]
        C_s_i = C_s[i]
        _x0 = C_m_i*P_m_i
        _x1 = C_s_i*P_s_i
        _v = _quotient(P_s_i*_x0 - P_s_i, C_1_i*C_4_i*P_m_i*P_s_i - _x0*_x1 + _x0 + _x1 - 1, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def output_sensitivity_22(P_m, P_s, C_m, C_4, C_1, C_s):
    """Output sensitivity S[22] of the hardware loop (6.1).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    C_m : complex or numpy.ndarray
        Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : complex or numpy.ndarray
        Controller entry C_4 (5.5).
    C_1 : complex or numpy.ndarray
        Controller entry C_1 (5.5).
    C_s : complex or numpy.ndarray
        Controller entry C_s (5.5).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = C_m*P_m
    _x1 = _x0 - 1
    _x2 = C_s*P_s
    return _x1/(C_1*C_4*P_m*P_s - _x0*_x2 + _x1 + _x2)


def output_sensitivity_22__den(P_m, P_s, C_m, C_4, C_1, C_s):
    """Denominator of output_sensitivity_22 (6.1).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    C_m : complex or numpy.ndarray
        Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : complex or numpy.ndarray
        Controller entry C_4 (5.5).
    C_1 : complex or numpy.ndarray
        Controller entry C_1 (5.5).
    C_s : complex or numpy.ndarray
        Controller entry C_s (5.5).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = C_m*P_m
    _x1 = C_s*P_s
    return C_1*C_4*P_m*P_s - _x0*_x1 + _x0 + _x1 - 1


def output_sensitivity_22__loop(P_m, P_s, C_m, C_4, C_1, C_s, out, careful):
    """Output sensitivity S[22] of the hardware loop (6.1), point by point into ``out``.

    Parameters
    ----------
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    C_m : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_m (5.5), positive feedback u = C x.
    C_4 : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_4 (5.5).
    C_1 : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_1 (5.5).
    C_s : numpy.ndarray
        1-D complex array of the length of ``out``: Controller entry C_s (5.5).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_m_i = P_m[i]
        P_s_i = P_s[i]
        C_m_i = C_m[i]
        C_4_i = C_4[i]
        C_1_i = C_1[i]
        C_s_i = C_s[i]
        _x0 = C_m_i*P_m_i
        _x1 = _x0 - 1
        _x2 = C_s_i*P_s_i
        _v = _quotient(_x1, C_1_i*C_4_i*P_m_i*P_s_i - _x0*_x2 + _x1 + _x2, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def teleoperator_free_free_22(T_m, T_s, A, B):
    """Free-free dynamics T_ff[22] in the design parameters (6.5).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = B*T_m
    return (T_s*_x0 + T_s)/(B*T_s + _x0 + 1)


def teleoperator_free_free_22__den(T_m, T_s, A, B):
    """Denominator of teleoperator_free_free_22 (6.5).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    return B*T_m + B*T_s + 1


def teleoperator_free_free_22__loop(T_m, T_s, A, B, out, careful):
    """Free-free dynamics T_ff[22] in the design parameters (6.5), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    A : numpy.ndarray
        1-D complex array of the length of ``out``: Motion scaling A of the virtual coupler (5.9).
    B : numpy.ndarray
        1-D complex array of the length of ``out``: Gain B of the virtual coupler (5.9).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        B_i = B[i]
        _x0 = B_i*T_m_i
        _v = _quotient(T_s_i*_x0 + T_s_i, B_i*T_s_i + _x0 + 1, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def teleoperator_sensitivity_22(T_m, T_s, A, B, P_m, P_s):
    """Output sensitivity S[22] in the design parameters (6.6).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = B*P_s
    return (B*T_m*T_s + T_s)/(P_s + T_m*_x0 + T_s*_x0)


def teleoperator_sensitivity_22__den(T_m, T_s, A, B, P_m, P_s):
    """Denominator of teleoperator_sensitivity_22 (6.6).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = B*P_s
    return P_s + T_m*_x0 + T_s*_x0


def teleoperator_sensitivity_22__loop(T_m, T_s, A, B, P_m, P_s, out, careful):
    """Output sensitivity S[22] in the design parameters (6.6), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    A : numpy.ndarray
        1-D complex array of the length of ``out``: Motion scaling A of the virtual coupler (5.9).
    B : numpy.ndarray
        1-D complex array of the length of ``out``: Gain B of the virtual coupler (5.9).
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        B_i = B[i]
        P_s_i = P_s[i]
        _x0 = B_i*P_s_i
        _v = _quotient(B_i*T_m_i*T_s_i + T_s_i, P_s_i + T_m_i*_x0 + T_s_i*_x0, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def s_star_22(T_m, T_s, A, P_m, P_s):
    """S*[22], the sensitivity as B -> oo (6.7).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    return T_m*T_s/(P_s*T_m + P_s*T_s)


def s_star_22__den(T_m, T_s, A, P_m, P_s):
    """Denominator of s_star_22 (6.7).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    return P_s*T_m + P_s*T_s


def s_star_22__loop(T_m, T_s, A, P_m, P_s, out, careful):
    """S*[22], the sensitivity as B -> oo (6.7), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    A : numpy.ndarray
        1-D complex array of the length of ``out``: Motion scaling A of the virtual coupler (5.9).
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        P_s_i = P_s[i]
        _v = _quotient(T_m_i*T_s_i, P_s_i*T_m_i + P_s_i*T_s_i, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def transparency_h(T_m, T_s, P_e, B, A):
    """Distortion Theta_h of the teleoperator (response to f_h) (5.11), (5.16).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    P_e : complex or numpy.ndarray
        Environment P_e (5.4).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = P_e*T_s
    _x1 = (P_e*P_e)
    _x2 = B*_x1
    _x3 = T_m*_x2 + T_s*_x2 + _x0 + _x1
    return (P_e*T_m + T_m*T_s - _x3)/(B*T_m*_x0 + _x3)


def transparency_h__den(T_m, T_s, P_e, B, A):
    """Denominator of transparency_h (5.11), (5.16).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    P_e : complex or numpy.ndarray
        Environment P_e (5.4).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = (P_e*P_e)
    _x1 = P_e*T_s
    _x2 = B*_x0
    return B*T_m*_x1 + T_m*_x2 + T_s*_x2 + _x0 + _x1


def transparency_h__loop(T_m, T_s, P_e, B, A, out, careful):
    """Distortion Theta_h of the teleoperator (response to f_h) (5.11), (5.16), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    P_e : numpy.ndarray
        1-D complex array of the length of ``out``: Environment P_e (5.4).
    B : numpy.ndarray
        1-D complex array of the length of ``out``: Gain B of the virtual coupler (5.9).
    A : numpy.ndarray
        1-D complex array of the length of ``out``: Motion scaling A of the virtual coupler (5.9).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        P_e_i = P_e[i]
        B_i = B[i]
        _x0 = P_e_i*T_s_i
        _x1 = (P_e_i*P_e_i)
        _x2 = B_i*_x1
        _x3 = T_m_i*_x2 + T_s_i*_x2 + _x0 + _x1
        _v = _quotient(P_e_i*T_m_i + T_m_i*T_s_i - _x3, B_i*T_m_i*_x0 + _x3, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def transparency_e(T_m, T_s, P_e, B, A):
    """Distortion Theta_e of the teleoperator (response to f_e^*) (5.12), (5.17).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    P_e : complex or numpy.ndarray
        Environment P_e (5.4).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = B*P_e
    _x1 = B*T_m*T_s + P_e + T_m*_x0 + T_s*_x0 + T_s
    return (A*B*T_m*T_s - _x1)/_x1


def transparency_e__den(T_m, T_s, P_e, B, A):
    """Denominator of transparency_e (5.12), (5.17).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    P_e : complex or numpy.ndarray
        Environment P_e (5.4).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = B*P_e
    return B*T_m*T_s + P_e + T_m*_x0 + T_s*_x0 + T_s


def transparency_e__loop(T_m, T_s, P_e, B, A, out, careful):
    """Distortion Theta_e of the teleoperator (response to f_e^*) (5.12), (5.17), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    P_e : numpy.ndarray
        1-D complex array of the length of ``out``: Environment P_e (5.4).
    B : numpy.ndarray
        1-D complex array of the length of ``out``: Gain B of the virtual coupler (5.9).
    A : numpy.ndarray
        1-D complex array of the length of ``out``: Motion scaling A of the virtual coupler (5.9).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        P_e_i = P_e[i]
        B_i = B[i]
        A_i = A[i]
        _x0 = B_i*P_e_i
        _x1 = B_i*T_m_i*T_s_i + P_e_i + T_m_i*_x0 + T_s_i*_x0 + T_s_i
        _v = _quotient(A_i*B_i*T_m_i*T_s_i - _x1, _x1, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def tracking_h(T_m, T_s, P_h, P_e, B, A):
    """Tracking error Phi_h = (x_m - x_s)/f_h^* (5.15), (5.30).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    P_h : complex or numpy.ndarray
        Operator P_h (5.3).
    P_e : complex or numpy.ndarray
        Environment P_e (5.4).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = A*P_e
    _x1 = P_h*_x0
    _x2 = T_m*_x1
    _x3 = A*T_s
    _x4 = P_h*_x3
    _x5 = T_m*_x4
    _x6 = B*T_s
    _x7 = B*_x2
    _x8 = T_m*_x0
    return (-P_e*P_h*T_m*_x6 + T_s*_x7 + _x2 + _x5)/(B*_x5 + T_m*_x3 + _x1*_x6 + _x1 + _x4 + _x6*_x8 + _x7 + _x8)


def tracking_h__den(T_m, T_s, P_h, P_e, B, A):
    """Denominator of tracking_h (5.15), (5.30).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    P_h : complex or numpy.ndarray
        Operator P_h (5.3).
    P_e : complex or numpy.ndarray
        Environment P_e (5.4).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = A*P_e
    _x1 = P_h*_x0
    _x2 = T_m*_x0
    _x3 = A*T_s
    _x4 = P_h*_x3
    _x5 = B*_x1
    return B*T_m*_x4 + B*T_s*_x2 + T_m*_x3 + T_m*_x5 + T_s*_x5 + _x1 + _x2 + _x4


def tracking_h__loop(T_m, T_s, P_h, P_e, B, A, out, careful):
    """Tracking error Phi_h = (x_m - x_s)/f_h^* (5.15), (5.30), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    P_h : numpy.ndarray
        1-D complex array of the length of ``out``: Operator P_h (5.3).
    P_e : numpy.ndarray
        1-D complex array of the length of ``out``: Environment P_e (5.4).
    B : numpy.ndarray
        1-D complex array of the length of ``out``: Gain B of the virtual coupler (5.9).
    A : numpy.ndarray
        1-D complex array of the length of ``out``: Motion scaling A of the virtual coupler (5.9).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        P_h_i = P_h[i]
        P_e_i = P_e[i]
        B_i = B[i]
        A_i = A[i]
        _x0 = A_i*P_e_i
        _x1 = P_h_i*_x0
        _x2 = T_m_i*_x1
        _x3 = A_i*T_s_i
        _x4 = P_h_i*_x3
        _x5 = T_m_i*_x4
        _x6 = B_i*T_s_i
        _x7 = B_i*_x2
        _x8 = T_m_i*_x0
        _v = _quotient(-P_e_i*P_h_i*T_m_i*_x6 + T_s_i*_x7 + _x2 + _x5, B_i*_x5 + T_m_i*_x3 + _x1*_x6 + _x1 + _x4 + _x6*_x8 + _x7 + _x8, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def tracking_e(T_m, T_s, P_h, P_e, B, A):
    """Tracking error Phi_e = (x_m - x_s)/f_e^* (5.15), (5.31).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    P_h : complex or numpy.ndarray
        Operator P_h (5.3).
    P_e : complex or numpy.ndarray
        Environment P_e (5.4).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = P_e*P_h
    _x1 = T_s*_x0
    _x2 = P_e*T_m
    _x3 = T_s*_x2
    _x4 = T_m*T_s
    _x5 = P_h*T_s
    _x6 = B*T_m
    return (A*B*P_e*P_h*T_m*T_s - B*_x0*_x4 - _x1 - _x3)/(B*_x1 + B*_x3 + _x0*_x6 + _x0 + _x2 + _x4 + _x5*_x6 + _x5)


def tracking_e__den(T_m, T_s, P_h, P_e, B, A):
    """Denominator of tracking_e (5.15), (5.31).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    P_h : complex or numpy.ndarray
        Operator P_h (5.3).
    P_e : complex or numpy.ndarray
        Environment P_e (5.4).
    B : complex or numpy.ndarray
        Gain B of the virtual coupler (5.9).
    A : complex or numpy.ndarray
        Motion scaling A of the virtual coupler (5.9).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    _x0 = P_e*P_h
    _x1 = P_e*T_m
    _x2 = P_h*T_s
    _x3 = B*_x0
    return B*T_m*_x2 + B*T_s*_x1 + T_m*T_s + T_m*_x3 + T_s*_x3 + _x0 + _x1 + _x2


def tracking_e__loop(T_m, T_s, P_h, P_e, B, A, out, careful):
    """Tracking error Phi_e = (x_m - x_s)/f_e^* (5.15), (5.31), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    P_h : numpy.ndarray
        1-D complex array of the length of ``out``: Operator P_h (5.3).
    P_e : numpy.ndarray
        1-D complex array of the length of ``out``: Environment P_e (5.4).
    B : numpy.ndarray
        1-D complex array of the length of ``out``: Gain B of the virtual coupler (5.9).
    A : numpy.ndarray
        1-D complex array of the length of ``out``: Motion scaling A of the virtual coupler (5.9).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        P_h_i = P_h[i]
        P_e_i = P_e[i]
        B_i = B[i]
        A_i = A[i]
        _x0 = P_e_i*P_h_i
        _x1 = T_s_i*_x0
        _x2 = P_e_i*T_m_i
        _x3 = T_s_i*_x2
        _x4 = T_m_i*T_s_i
        _x5 = P_h_i*T_s_i
        _x6 = B_i*T_m_i
        _v = _quotient(A_i*B_i*P_e_i*P_h_i*T_m_i*T_s_i - B_i*_x0*_x4 - _x1 - _x3, B_i*_x1 + B_i*_x3 + _x0*_x6 + _x0 + _x2 + _x4 + _x5*_x6 + _x5, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def theta_star(T_m, T_s, P_e):
    """Theta*, the limit of Theta_h and Theta_e as |B| -> oo (A = 1) (5.20).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    P_e : complex or numpy.ndarray
        Environment P_e (5.4).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    _x0 = P_e*T_m + P_e*T_s
    return -_x0/(T_m*T_s + _x0)


def theta_star__den(T_m, T_s, P_e):
    """Denominator of theta_star (5.20).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).
    P_e : complex or numpy.ndarray
        Environment P_e (5.4).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    return P_e*T_m + P_e*T_s + T_m*T_s


def theta_star__loop(T_m, T_s, P_e, out, careful):
    """Theta*, the limit of Theta_h and Theta_e as |B| -> oo (A = 1) (5.20), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    P_e : numpy.ndarray
        1-D complex array of the length of ``out``: Environment P_e (5.4).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        P_e_i = P_e[i]
        _x0 = P_e_i*T_m_i + P_e_i*T_s_i
        _v = _quotient(-_x0, T_m_i*T_s_i + _x0, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def rigid_coupling(T_m, T_s):
    """Rigidly coupled shaped master and slave T_ms = T_m T_s/(T_m + T_s) (5.22).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).

    Returns
    -------
    complex or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    return T_m*T_s/(T_m + T_s)


def rigid_coupling__den(T_m, T_s):
    """Denominator of rigid_coupling (5.22).

    Parameters
    ----------
    T_m : complex or numpy.ndarray
        Shaped master T_m (5.7).
    T_s : complex or numpy.ndarray
        Shaped slave T_s (5.8).

    Returns
    -------
    complex or numpy.ndarray
        Zero where the kernel has a pole (a vanishing closed-loop denominator).
    """
    return T_m + T_s


def rigid_coupling__loop(T_m, T_s, out, careful):
    """Rigidly coupled shaped master and slave T_ms = T_m T_s/(T_m + T_s) (5.22), point by point into ``out``.

    Parameters
    ----------
    T_m : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped master T_m (5.7).
    T_s : numpy.ndarray
        1-D complex array of the length of ``out``: Shaped slave T_s (5.8).
    out : numpy.ndarray
        1-D complex128 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        T_m_i = T_m[i]
        T_s_i = T_s[i]
        _v = _quotient(T_m_i*T_s_i, T_m_i + T_s_i, careful)
        out[i] = _v
        _z = _v.real + _v.imag
        bad += not (_z - _z == 0)
    return bad


def sensitivity_bound_11(P_m, m, epsilon):
    """Proposition 6.2.1: lower bound on |S*[11]| for |Theta*| <= epsilon over |P_e| <= m (6.8).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    m : float or numpy.ndarray
        Largest environment magnitude |P_e(jw)| <= m of the class (Proposition 6.2.1), positive.
    epsilon : float or numpy.ndarray
        Distortion specification |Theta*(jw)| <= epsilon (Proposition 6.2.1), positive.

    Returns
    -------
    float or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    return (epsilon*m + m)/(epsilon*abs(P_m))


def sensitivity_bound_11__loop(P_m, m, epsilon, out, careful):
    """Proposition 6.2.1: lower bound on |S*[11]| for |Theta*| <= epsilon over |P_e| <= m (6.8), point by point into ``out``.

    Parameters
    ----------
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    m : numpy.ndarray
        1-D float array of the length of ``out``: Largest environment magnitude |P_e(jw)| <= m of the class (Proposition 6.2.1), positive.
    epsilon : numpy.ndarray
        1-D float array of the length of ``out``: Distortion specification |Theta*(jw)| <= epsilon (Proposition 6.2.1), positive.
    out : numpy.ndarray
        1-D float64 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_m_i = P_m[i]
        m_i = m[i]
        epsilon_i = epsilon[i]
        _v = _quotient(epsilon_i*m_i + m_i, epsilon_i*abs(P_m_i), careful)
        out[i] = _v
        _z = _v
        bad += not (_z - _z == 0)
    return bad


def sensitivity_bound_12(P_s, m, epsilon):
    """Proposition 6.2.1: lower bound on |S*[12]| for |Theta*| <= epsilon over |P_e| <= m (6.8).

    Parameters
    ----------
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    m : float or numpy.ndarray
        Largest environment magnitude |P_e(jw)| <= m of the class (Proposition 6.2.1), positive.
    epsilon : float or numpy.ndarray
        Distortion specification |Theta*(jw)| <= epsilon (Proposition 6.2.1), positive.

    Returns
    -------
    float or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    return (epsilon*m + m)/(epsilon*abs(P_s))


def sensitivity_bound_12__loop(P_s, m, epsilon, out, careful):
    """Proposition 6.2.1: lower bound on |S*[12]| for |Theta*| <= epsilon over |P_e| <= m (6.8), point by point into ``out``.

    Parameters
    ----------
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    m : numpy.ndarray
        1-D float array of the length of ``out``: Largest environment magnitude |P_e(jw)| <= m of the class (Proposition 6.2.1), positive.
    epsilon : numpy.ndarray
        1-D float array of the length of ``out``: Distortion specification |Theta*(jw)| <= epsilon (Proposition 6.2.1), positive.
    out : numpy.ndarray
        1-D float64 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_s_i = P_s[i]
        m_i = m[i]
        epsilon_i = epsilon[i]
        _v = _quotient(epsilon_i*m_i + m_i, epsilon_i*abs(P_s_i), careful)
        out[i] = _v
        _z = _v
        bad += not (_z - _z == 0)
    return bad


def sensitivity_bound_21(P_m, m, epsilon):
    """Proposition 6.2.1: lower bound on |S*[21]| for |Theta*| <= epsilon over |P_e| <= m (6.8).

    Parameters
    ----------
    P_m : complex or numpy.ndarray
        Master P_m(jw) (5.1).
    m : float or numpy.ndarray
        Largest environment magnitude |P_e(jw)| <= m of the class (Proposition 6.2.1), positive.
    epsilon : float or numpy.ndarray
        Distortion specification |Theta*(jw)| <= epsilon (Proposition 6.2.1), positive.

    Returns
    -------
    float or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    return (epsilon*m + m)/(epsilon*abs(P_m))


def sensitivity_bound_21__loop(P_m, m, epsilon, out, careful):
    """Proposition 6.2.1: lower bound on |S*[21]| for |Theta*| <= epsilon over |P_e| <= m (6.8), point by point into ``out``.

    Parameters
    ----------
    P_m : numpy.ndarray
        1-D complex array of the length of ``out``: Master P_m(jw) (5.1).
    m : numpy.ndarray
        1-D float array of the length of ``out``: Largest environment magnitude |P_e(jw)| <= m of the class (Proposition 6.2.1), positive.
    epsilon : numpy.ndarray
        1-D float array of the length of ``out``: Distortion specification |Theta*(jw)| <= epsilon (Proposition 6.2.1), positive.
    out : numpy.ndarray
        1-D float64 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_m_i = P_m[i]
        m_i = m[i]
        epsilon_i = epsilon[i]
        _v = _quotient(epsilon_i*m_i + m_i, epsilon_i*abs(P_m_i), careful)
        out[i] = _v
        _z = _v
        bad += not (_z - _z == 0)
    return bad


def sensitivity_bound_22(P_s, m, epsilon):
    """Proposition 6.2.1: lower bound on |S*[22]| for |Theta*| <= epsilon over |P_e| <= m (6.8).

    Parameters
    ----------
    P_s : complex or numpy.ndarray
        Slave P_s(jw) (5.2).
    m : float or numpy.ndarray
        Largest environment magnitude |P_e(jw)| <= m of the class (Proposition 6.2.1), positive.
    epsilon : float or numpy.ndarray
        Distortion specification |Theta*(jw)| <= epsilon (Proposition 6.2.1), positive.

    Returns
    -------
    float or numpy.ndarray
        The value at the arguments' points, broadcast (arithmetic only: validated wrappers are
        in hapticsym.numeric.kernels).

    Raises
    ------
    ZeroDivisionError
        With Python or numba scalars where a denominator vanishes (numpy arrays give inf or nan).
    """
    return (epsilon*m + m)/(epsilon*abs(P_s))


def sensitivity_bound_22__loop(P_s, m, epsilon, out, careful):
    """Proposition 6.2.1: lower bound on |S*[22]| for |Theta*| <= epsilon over |P_e| <= m (6.8), point by point into ``out``.

    Parameters
    ----------
    P_s : numpy.ndarray
        1-D complex array of the length of ``out``: Slave P_s(jw) (5.2).
    m : numpy.ndarray
        1-D float array of the length of ``out``: Largest environment magnitude |P_e(jw)| <= m of the class (Proposition 6.2.1), positive.
    epsilon : numpy.ndarray
        1-D float array of the length of ``out``: Distortion specification |Theta*(jw)| <= epsilon (Proposition 6.2.1), positive.
    out : numpy.ndarray
        1-D float64 array written with the values.
    careful : bool
        Passed to every ``_quotient``: False for the fast pass (NaN where a quotient needs care),
        True for the careful one.

    Returns
    -------
    int
        The number of points whose value is not finite (NaN or inf): the caller diagnoses them.
    """
    bad = 0
    for i in range(out.size):
        P_s_i = P_s[i]
        m_i = m[i]
        epsilon_i = epsilon[i]
        _v = _quotient(epsilon_i*m_i + m_i, epsilon_i*abs(P_s_i), careful)
        out[i] = _v
        _z = _v
        bad += not (_z - _z == 0)
    return bad


KERNELS = {
    'rendered_environment': {
        'args': ('P', 'C'),
        'label': '(2.4)',
        'summary': 'rendered environment R = y/f of the haptic loop',
        'source': "context 'haptic': R (response y/f of haptic_loop) resolved in the primitives",
        'expr': 'P/(C*P + 1)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'rendered_environment__den',
        'loop': 'rendered_environment__loop',
    },
    'distortion': {
        'args': ('P', 'C', 'R_d'),
        'label': '(2.5)',
        'summary': 'distortion Theta = (R - R_d)/R_d',
        'source': "context 'haptic': Theta (definition (2.5)) resolved in the primitives",
        'expr': '(-C*P*R_d + P - R_d)/(C*P*R_d + R_d)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'distortion__den',
        'loop': 'distortion__loop',
    },
    'sensitivity': {
        'args': ('P', 'C'),
        'label': '(2.13)',
        'summary': 'Bode sensitivity S = 1/(1 + PC)',
        'source': "context 'haptic': S (definition (2.13)) resolved in the primitives",
        'expr': '1/(C*P + 1)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'sensitivity__den',
        'loop': 'sensitivity__loop',
    },
    'complementary_sensitivity': {
        'args': ('P', 'C'),
        'label': '(2.16)',
        'summary': 'complementary sensitivity T = PC/(1 + PC)',
        'source': "context 'haptic': T (definition (2.16)) resolved in the primitives",
        'expr': 'C*P/(C*P + 1)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'complementary_sensitivity__den',
        'loop': 'complementary_sensitivity__loop',
    },
    'open_loop_distortion': {
        'args': ('P', 'R_d'),
        'label': '(3.14)',
        'summary': 'open-loop distortion Theta_o = (P - R_d)/R_d',
        'source': "context 'haptic': Theta_o (definition (3.14)) resolved in the primitives",
        'expr': '(P - R_d)/R_d',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'open_loop_distortion__den',
        'loop': 'open_loop_distortion__loop',
    },
    'tradeoff_severity': {
        'args': ('P', 'R_d'),
        'label': '(3.12)',
        'summary': 'tradeoff severity Gamma of the haptic model-matching plant',
        'source': "context 'haptic': Gamma (definition (3.12)) resolved in the primitives",
        'expr': 'P/(P - R_d)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'tradeoff_severity__den',
        'loop': 'tradeoff_severity__loop',
    },
    'environment_upper_bound_s': {
        'args': ('P', 'M_Theta', 'M_S'),
        'label': '(3.8)',
        'summary': 'upper bound on |R_d| from |Theta| <= M_Theta, |S| <= M_S',
        'source': "record 'haptic.environment_upper_bound_s' (3.8): rhs of the derived form (Inequality)",
        'expr': 'M_S*Abs(P)/(-M_Theta + 1)',
        'real_args': ('M_Theta', 'M_S'),
        'magnitude_args': ('P',),
        'real_output': True,
        'den': None,
        'loop': 'environment_upper_bound_s__loop',
    },
    'environment_upper_bound_t': {
        'args': ('P', 'M_Theta', 'M_T'),
        'label': '(3.10)',
        'summary': 'upper bound on |R_d| from |Theta| <= M_Theta, |T| <= M_T',
        'source': "record 'haptic.environment_upper_bound_t' (3.10): rhs of the derived form (Inequality)",
        'expr': '(M_T*Abs(P) + Abs(P))/(-M_Theta + 1)',
        'real_args': ('M_Theta', 'M_T'),
        'magnitude_args': ('P',),
        'real_output': True,
        'den': None,
        'loop': 'environment_upper_bound_t__loop',
    },
    'environment_lower_bound_t': {
        'args': ('P', 'M_Theta', 'M_T'),
        'label': '(3.11)',
        'summary': 'lower bound on |R_d| from |Theta| <= M_Theta, |T| <= M_T',
        'source': "record 'haptic.environment_lower_bound_t' (3.11): rhs of the derived form (Inequality)",
        'expr': '(-M_T*Abs(P) + Abs(P))/(M_Theta + 1)',
        'real_args': ('M_Theta', 'M_T'),
        'magnitude_args': ('P',),
        'real_output': True,
        'den': None,
        'loop': 'environment_lower_bound_t__loop',
    },
    'coupler_distortion': {
        'args': ('H11', 'H12', 'H21', 'H22', 'R_d'),
        'label': '(4.12)',
        'summary': 'distortion Theta_c of the coupled loop from the hybrid matrix',
        'source': "record 'coupler.distortion' (4.12): rhs of the derived form (IdentityClaim)",
        'expr': '(H11*H22*R_d - H11 - H12*H21*R_d - H22*R_d**2 + R_d)/(H22*R_d**2 - R_d)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'coupler_distortion__den',
        'loop': 'coupler_distortion__loop',
    },
    'cancellation_coupler_distortion': {
        'args': ('H11', 'H12', 'H21', 'R_d'),
        'label': '(4.13)',
        'summary': 'distortion Theta_c of a coupler with H22 = 0',
        'source': "record 'coupler.cancellation_distortion' (4.13): rhs of the derived form (IdentityClaim), given V_22 = -P*V_12*V_21/(-P*V_11 + 1)",
        'expr': 'H11/R_d + H12*H21 - 1',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'cancellation_coupler_distortion__den',
        'loop': 'cancellation_coupler_distortion__loop',
    },
    'coupler_distortion_bound': {
        'args': ('H11', 'H12', 'H21', 'epsilon'),
        'label': '(4.15)',
        'summary': 'bound on |Theta_c| of a cancellation coupler over |R_d| >= epsilon',
        'source': "record 'coupler.distortion_bound' (4.15): rhs of the derived form (Inequality), given V_22 = -P*V_12*V_21/(-P*V_11 + 1)",
        'expr': 'Abs(H12*H21 - 1) + Abs(H11)/epsilon',
        'real_args': ('epsilon',),
        'magnitude_args': ('H11',),
        'real_output': True,
        'den': None,
        'loop': 'coupler_distortion_bound__loop',
    },
    'free_free_11': {
        'args': ('P_m', 'P_s', 'C_m', 'C_4', 'C_1', 'C_s'),
        'label': '(6.3)',
        'summary': 'free-free dynamics T_ff[11] of the hardware loop',
        'source': "context 'teleop_hardware': T_ff11 (response x_m/f_h of free_free) resolved in the primitives",
        'expr': '(C_s*P_m*P_s - P_m)/(C_1*C_4*P_m*P_s - C_m*C_s*P_m*P_s + C_m*P_m + C_s*P_s - 1)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'free_free_11__den',
        'loop': 'free_free_11__loop',
    },
    'output_sensitivity_11': {
        'args': ('P_m', 'P_s', 'C_m', 'C_4', 'C_1', 'C_s'),
        'label': '(6.1)',
        'summary': 'output sensitivity S[11] of the hardware loop',
        'source': "context 'teleop_hardware': S_11 (response x_m/d_m of output_sensitivity) resolved in the primitives",
        'expr': '(C_s*P_s - 1)/(C_1*C_4*P_m*P_s - C_m*C_s*P_m*P_s + C_m*P_m + C_s*P_s - 1)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'output_sensitivity_11__den',
        'loop': 'output_sensitivity_11__loop',
    },
    'teleoperator_free_free_11': {
        'args': ('T_m', 'T_s', 'A', 'B'),
        'label': '(6.5)',
        'summary': 'free-free dynamics T_ff[11] in the design parameters',
        'source': "context 'teleoperator': T_ff11 (response x_m/f_h of free_free) resolved in the primitives",
        'expr': '(B*T_m*T_s + T_m)/(B*T_m + B*T_s + 1)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'teleoperator_free_free_11__den',
        'loop': 'teleoperator_free_free_11__loop',
    },
    'teleoperator_sensitivity_11': {
        'args': ('T_m', 'T_s', 'A', 'B', 'P_m', 'P_s'),
        'label': '(6.6)',
        'summary': 'output sensitivity S[11] in the design parameters',
        'source': "context 'teleoperator': S_11 (response x_m/d_m of output_sensitivity) resolved in the primitives",
        'expr': '(B*T_m*T_s + T_m)/(B*P_m*T_m + B*P_m*T_s + P_m)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'teleoperator_sensitivity_11__den',
        'loop': 'teleoperator_sensitivity_11__loop',
    },
    's_star_11': {
        'args': ('T_m', 'T_s', 'A', 'P_m', 'P_s'),
        'label': '(6.7)',
        'summary': 'S*[11], the sensitivity as B -> oo',
        'source': "context 'teleoperator': S^*_11 (limit of S_11 as B -> oo ((6.7): B -> oo)) resolved in the primitives",
        'expr': 'T_m*T_s/(P_m*T_m + P_m*T_s)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 's_star_11__den',
        'loop': 's_star_11__loop',
    },
    'free_free_12': {
        'args': ('P_m', 'P_s', 'C_m', 'C_4', 'C_1', 'C_s'),
        'label': '(6.3)',
        'summary': 'free-free dynamics T_ff[12] of the hardware loop',
        'source': "context 'teleop_hardware': T_ff12 (response x_m/f_e of free_free) resolved in the primitives",
        'expr': '-C_4*P_m*P_s/(C_1*C_4*P_m*P_s - C_m*C_s*P_m*P_s + C_m*P_m + C_s*P_s - 1)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'free_free_12__den',
        'loop': 'free_free_12__loop',
    },
    'output_sensitivity_12': {
        'args': ('P_m', 'P_s', 'C_m', 'C_4', 'C_1', 'C_s'),
        'label': '(6.1)',
        'summary': 'output sensitivity S[12] of the hardware loop',
        'source': "context 'teleop_hardware': S_12 (response x_m/d_s of output_sensitivity) resolved in the primitives",
        'expr': '-C_4*P_m/(C_1*C_4*P_m*P_s - C_m*C_s*P_m*P_s + C_m*P_m + C_s*P_s - 1)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'output_sensitivity_12__den',
        'loop': 'output_sensitivity_12__loop',
    },
    'teleoperator_free_free_12': {
        'args': ('T_m', 'T_s', 'A', 'B'),
        'label': '(6.5)',
        'summary': 'free-free dynamics T_ff[12] in the design parameters',
        'source': "context 'teleoperator': T_ff12 (response x_m/f_e of free_free) resolved in the primitives",
        'expr': 'A*B*T_m*T_s/(B*T_m + B*T_s + 1)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'teleoperator_free_free_12__den',
        'loop': 'teleoperator_free_free_12__loop',
    },
    'teleoperator_sensitivity_12': {
        'args': ('T_m', 'T_s', 'A', 'B', 'P_m', 'P_s'),
        'label': '(6.6)',
        'summary': 'output sensitivity S[12] in the design parameters',
        'source': "context 'teleoperator': S_12 (response x_m/d_s of output_sensitivity) resolved in the primitives",
        'expr': 'A*B*T_m*T_s/(B*P_s*T_m + B*P_s*T_s + P_s)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'teleoperator_sensitivity_12__den',
        'loop': 'teleoperator_sensitivity_12__loop',
    },
    's_star_12': {
        'args': ('T_m', 'T_s', 'A', 'P_m', 'P_s'),
        'label': '(6.7)',
        'summary': 'S*[12], the sensitivity as B -> oo',
        'source': "context 'teleoperator': S^*_12 (limit of S_12 as B -> oo ((6.7): B -> oo)) resolved in the primitives",
        'expr': 'A*T_m*T_s/(P_s*T_m + P_s*T_s)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 's_star_12__den',
        'loop': 's_star_12__loop',
    },
    'free_free_21': {
        'args': ('P_m', 'P_s', 'C_m', 'C_4', 'C_1', 'C_s'),
        'label': '(6.3)',
        'summary': 'free-free dynamics T_ff[21] of the hardware loop',
        'source': "context 'teleop_hardware': T_ff21 (response x_s/f_h of free_free) resolved in the primitives",
        'expr': '-C_1*P_m*P_s/(C_1*C_4*P_m*P_s - C_m*C_s*P_m*P_s + C_m*P_m + C_s*P_s - 1)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'free_free_21__den',
        'loop': 'free_free_21__loop',
    },
    'output_sensitivity_21': {
        'args': ('P_m', 'P_s', 'C_m', 'C_4', 'C_1', 'C_s'),
        'label': '(6.1)',
        'summary': 'output sensitivity S[21] of the hardware loop',
        'source': "context 'teleop_hardware': S_21 (response x_s/d_m of output_sensitivity) resolved in the primitives",
        'expr': '-C_1*P_s/(C_1*C_4*P_m*P_s - C_m*C_s*P_m*P_s + C_m*P_m + C_s*P_s - 1)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'output_sensitivity_21__den',
        'loop': 'output_sensitivity_21__loop',
    },
    'teleoperator_free_free_21': {
        'args': ('T_m', 'T_s', 'A', 'B'),
        'label': '(6.5)',
        'summary': 'free-free dynamics T_ff[21] in the design parameters',
        'source': "context 'teleoperator': T_ff21 (response x_s/f_h of free_free) resolved in the primitives",
        'expr': 'B*T_m*T_s/(A*B*T_m + A*B*T_s + A)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'teleoperator_free_free_21__den',
        'loop': 'teleoperator_free_free_21__loop',
    },
    'teleoperator_sensitivity_21': {
        'args': ('T_m', 'T_s', 'A', 'B', 'P_m', 'P_s'),
        'label': '(6.6)',
        'summary': 'output sensitivity S[21] in the design parameters',
        'source': "context 'teleoperator': S_21 (response x_s/d_m of output_sensitivity) resolved in the primitives",
        'expr': 'B*T_m*T_s/(A*B*P_m*T_m + A*B*P_m*T_s + A*P_m)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'teleoperator_sensitivity_21__den',
        'loop': 'teleoperator_sensitivity_21__loop',
    },
    's_star_21': {
        'args': ('T_m', 'T_s', 'A', 'P_m', 'P_s'),
        'label': '(6.7)',
        'summary': 'S*[21], the sensitivity as B -> oo',
        'source': "context 'teleoperator': S^*_21 (limit of S_21 as B -> oo ((6.7): B -> oo)) resolved in the primitives",
        'expr': 'T_m*T_s/(A*P_m*T_m + A*P_m*T_s)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 's_star_21__den',
        'loop': 's_star_21__loop',
    },
    'free_free_22': {
        'args': ('P_m', 'P_s', 'C_m', 'C_4', 'C_1', 'C_s'),
        'label': '(6.3)',
        'summary': 'free-free dynamics T_ff[22] of the hardware loop',
        'source': "context 'teleop_hardware': T_ff22 (response x_s/f_e of free_free) resolved in the primitives",
        'expr': '(C_m*P_m*P_s - P_s)/(C_1*C_4*P_m*P_s - C_m*C_s*P_m*P_s + C_m*P_m + C_s*P_s - 1)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'free_free_22__den',
        'loop': 'free_free_22__loop',
    },
    'output_sensitivity_22': {
        'args': ('P_m', 'P_s', 'C_m', 'C_4', 'C_1', 'C_s'),
        'label': '(6.1)',
        'summary': 'output sensitivity S[22] of the hardware loop',
        'source': "context 'teleop_hardware': S_22 (response x_s/d_s of output_sensitivity) resolved in the primitives",
        'expr': '(C_m*P_m - 1)/(C_1*C_4*P_m*P_s - C_m*C_s*P_m*P_s + C_m*P_m + C_s*P_s - 1)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'output_sensitivity_22__den',
        'loop': 'output_sensitivity_22__loop',
    },
    'teleoperator_free_free_22': {
        'args': ('T_m', 'T_s', 'A', 'B'),
        'label': '(6.5)',
        'summary': 'free-free dynamics T_ff[22] in the design parameters',
        'source': "context 'teleoperator': T_ff22 (response x_s/f_e of free_free) resolved in the primitives",
        'expr': '(B*T_m*T_s + T_s)/(B*T_m + B*T_s + 1)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'teleoperator_free_free_22__den',
        'loop': 'teleoperator_free_free_22__loop',
    },
    'teleoperator_sensitivity_22': {
        'args': ('T_m', 'T_s', 'A', 'B', 'P_m', 'P_s'),
        'label': '(6.6)',
        'summary': 'output sensitivity S[22] in the design parameters',
        'source': "context 'teleoperator': S_22 (response x_s/d_s of output_sensitivity) resolved in the primitives",
        'expr': '(B*T_m*T_s + T_s)/(B*P_s*T_m + B*P_s*T_s + P_s)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'teleoperator_sensitivity_22__den',
        'loop': 'teleoperator_sensitivity_22__loop',
    },
    's_star_22': {
        'args': ('T_m', 'T_s', 'A', 'P_m', 'P_s'),
        'label': '(6.7)',
        'summary': 'S*[22], the sensitivity as B -> oo',
        'source': "context 'teleoperator': S^*_22 (limit of S_22 as B -> oo ((6.7): B -> oo)) resolved in the primitives",
        'expr': 'T_m*T_s/(P_s*T_m + P_s*T_s)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 's_star_22__den',
        'loop': 's_star_22__loop',
    },
    'transparency_h': {
        'args': ('T_m', 'T_s', 'P_e', 'B', 'A'),
        'label': '(5.11), (5.16)',
        'summary': 'distortion Theta_h of the teleoperator (response to f_h)',
        'source': "context 'teleoperator': Theta_h (definition (5.11)) resolved in the primitives",
        'expr': '(-B*P_e**2*T_m - B*P_e**2*T_s - P_e**2 + P_e*T_m - P_e*T_s + T_m*T_s)/(B*P_e**2*T_m + B*P_e**2*T_s + B*P_e*T_m*T_s + P_e**2 + P_e*T_s)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'transparency_h__den',
        'loop': 'transparency_h__loop',
    },
    'transparency_e': {
        'args': ('T_m', 'T_s', 'P_e', 'B', 'A'),
        'label': '(5.12), (5.17)',
        'summary': 'distortion Theta_e of the teleoperator (response to f_e^*)',
        'source': "context 'teleoperator': Theta_e (definition (5.12)) resolved in the primitives",
        'expr': '(A*B*T_m*T_s - B*P_e*T_m - B*P_e*T_s - B*T_m*T_s - P_e - T_s)/(B*P_e*T_m + B*P_e*T_s + B*T_m*T_s + P_e + T_s)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'transparency_e__den',
        'loop': 'transparency_e__loop',
    },
    'tracking_h': {
        'args': ('T_m', 'T_s', 'P_h', 'P_e', 'B', 'A'),
        'label': '(5.15), (5.30)',
        'summary': 'tracking error Phi_h = (x_m - x_s)/f_h^*',
        'source': "context 'teleoperator': Phi_h (definition (5.15): z_Phi = x_m - x_s) resolved in the primitives",
        'expr': '(A*B*P_e*P_h*T_m*T_s + A*P_e*P_h*T_m + A*P_h*T_m*T_s - B*P_e*P_h*T_m*T_s)/(A*B*P_e*P_h*T_m + A*B*P_e*P_h*T_s + A*B*P_e*T_m*T_s + A*B*P_h*T_m*T_s + A*P_e*P_h + A*P_e*T_m + A*P_h*T_s + A*T_m*T_s)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'tracking_h__den',
        'loop': 'tracking_h__loop',
    },
    'tracking_e': {
        'args': ('T_m', 'T_s', 'P_h', 'P_e', 'B', 'A'),
        'label': '(5.15), (5.31)',
        'summary': 'tracking error Phi_e = (x_m - x_s)/f_e^*',
        'source': "context 'teleoperator': Phi_e (definition (5.15): z_Phi = x_m - x_s) resolved in the primitives",
        'expr': '(A*B*P_e*P_h*T_m*T_s - B*P_e*P_h*T_m*T_s - P_e*P_h*T_s - P_e*T_m*T_s)/(B*P_e*P_h*T_m + B*P_e*P_h*T_s + B*P_e*T_m*T_s + B*P_h*T_m*T_s + P_e*P_h + P_e*T_m + P_h*T_s + T_m*T_s)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'tracking_e__den',
        'loop': 'tracking_e__loop',
    },
    'theta_star': {
        'args': ('T_m', 'T_s', 'P_e'),
        'label': '(5.20)',
        'summary': 'Theta*, the limit of Theta_h and Theta_e as |B| -> oo (A = 1)',
        'source': "context 'teleoperator': Theta^* (definition (5.20)) resolved in the primitives",
        'expr': '(-P_e*T_m - P_e*T_s)/(P_e*T_m + P_e*T_s + T_m*T_s)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'theta_star__den',
        'loop': 'theta_star__loop',
    },
    'rigid_coupling': {
        'args': ('T_m', 'T_s'),
        'label': '(5.22)',
        'summary': 'rigidly coupled shaped master and slave T_ms = T_m T_s/(T_m + T_s)',
        'source': "context 'teleoperator': T_ms (definition (5.22)) resolved in the primitives",
        'expr': 'T_m*T_s/(T_m + T_s)',
        'real_args': (),
        'magnitude_args': (),
        'real_output': False,
        'den': 'rigid_coupling__den',
        'loop': 'rigid_coupling__loop',
    },
    'sensitivity_bound_11': {
        'args': ('P_m', 'm', 'epsilon'),
        'label': '(6.8)',
        'summary': 'Proposition 6.2.1: lower bound on |S*[11]| for |Theta*| <= epsilon over |P_e| <= m',
        'source': "record 'tradeoff.prop621_11' (6.8): rhs of the derived form (Inequality), given A = 1",
        'expr': '(epsilon*m + m)/(epsilon*Abs(P_m))',
        'real_args': ('m', 'epsilon'),
        'magnitude_args': ('P_m',),
        'real_output': True,
        'den': None,
        'loop': 'sensitivity_bound_11__loop',
    },
    'sensitivity_bound_12': {
        'args': ('P_s', 'm', 'epsilon'),
        'label': '(6.8)',
        'summary': 'Proposition 6.2.1: lower bound on |S*[12]| for |Theta*| <= epsilon over |P_e| <= m',
        'source': "record 'tradeoff.prop621_12' (6.8): rhs of the derived form (Inequality), given A = 1",
        'expr': '(epsilon*m + m)/(epsilon*Abs(P_s))',
        'real_args': ('m', 'epsilon'),
        'magnitude_args': ('P_s',),
        'real_output': True,
        'den': None,
        'loop': 'sensitivity_bound_12__loop',
    },
    'sensitivity_bound_21': {
        'args': ('P_m', 'm', 'epsilon'),
        'label': '(6.8)',
        'summary': 'Proposition 6.2.1: lower bound on |S*[21]| for |Theta*| <= epsilon over |P_e| <= m',
        'source': "record 'tradeoff.prop621_21' (6.8): rhs of the derived form (Inequality), given A = 1",
        'expr': '(epsilon*m + m)/(epsilon*Abs(P_m))',
        'real_args': ('m', 'epsilon'),
        'magnitude_args': ('P_m',),
        'real_output': True,
        'den': None,
        'loop': 'sensitivity_bound_21__loop',
    },
    'sensitivity_bound_22': {
        'args': ('P_s', 'm', 'epsilon'),
        'label': '(6.8)',
        'summary': 'Proposition 6.2.1: lower bound on |S*[22]| for |Theta*| <= epsilon over |P_e| <= m',
        'source': "record 'tradeoff.prop621_22' (6.8): rhs of the derived form (Inequality), given A = 1",
        'expr': '(epsilon*m + m)/(epsilon*Abs(P_s))',
        'real_args': ('m', 'epsilon'),
        'magnitude_args': ('P_s',),
        'real_output': True,
        'den': None,
        'loop': 'sensitivity_bound_22__loop',
    },
}

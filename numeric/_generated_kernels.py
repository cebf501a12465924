"""Numeric kernels generated from the verified derivations -- DO NOT EDIT.

Written by ``hapticsym kernels`` (:mod:`hapticsym.numeric.generate`); ``hapticsym kernels --check``
fails when this file differs from what the current derivations produce.  Each function is the
expression a check verifies, printed with arithmetic and ``abs`` only: it evaluates numpy arrays,
Python scalars, and compiles with numba.  ``KERNELS`` holds, per kernel, its arguments, the
dissertation's label, where the expression comes from, the expression itself (exact, as sympy
reads it back) and, for complex kernels, the name of the function computing its denominator.

Public, validated and documented wrappers: :mod:`hapticsym.numeric.kernels`.
"""

# ruff: noqa: E501

SYMPY_VERSION = '1.14.0'


def rendered_environment(P, C):
    """rendered environment R = y/f of the haptic loop (2.4)."""
    return P/(C*P + 1)


def rendered_environment__den(P, C):
    """Denominator of rendered_environment (2.4)."""
    return C*P + 1


def distortion(P, C, R_d):
    """distortion Theta = (R - R_d)/R_d (2.5)."""
    _x0 = C*P*R_d + R_d
    return (P - _x0)/_x0


def distortion__den(P, C, R_d):
    """Denominator of distortion (2.5)."""
    return C*P*R_d + R_d


def sensitivity(P, C):
    """Bode sensitivity S = 1/(1 + PC) (2.13)."""
    return 1/(C*P + 1)


def sensitivity__den(P, C):
    """Denominator of sensitivity (2.13)."""
    return C*P + 1


def complementary_sensitivity(P, C):
    """complementary sensitivity T = PC/(1 + PC) (2.16)."""
    _x0 = C*P
    return _x0/(_x0 + 1)


def complementary_sensitivity__den(P, C):
    """Denominator of complementary_sensitivity (2.16)."""
    return C*P + 1


def open_loop_distortion(P, R_d):
    """open-loop distortion Theta_o = (P - R_d)/R_d (3.14)."""
    return (P - R_d)/R_d


def open_loop_distortion__den(P, R_d):
    """Denominator of open_loop_distortion (3.14)."""
    return R_d


def tradeoff_severity(P, R_d):
    """tradeoff severity Gamma of the haptic model-matching plant (3.12)."""
    return P/(P - R_d)


def tradeoff_severity__den(P, R_d):
    """Denominator of tradeoff_severity (3.12)."""
    return P - R_d


def environment_upper_bound_s(P, M_theta, M_S):
    """upper bound on |R_d| from |Theta| <= M_Theta, |S| <= M_S (3.8)."""
    return M_S*abs(P)/(1 - M_theta)


def environment_upper_bound_t(P, M_theta, M_T):
    """upper bound on |R_d| from |Theta| <= M_Theta, |T| <= M_T (3.10)."""
    _x0 = abs(P)
    return (M_T*_x0 + _x0)/(1 - M_theta)


def environment_lower_bound_t(P, M_theta, M_T):
    """lower bound on |R_d| from |Theta| <= M_Theta, |T| <= M_T (3.11)."""
    _x0 = abs(P)
    return (-M_T*_x0 + _x0)/(M_theta + 1)


def coupler_distortion(H11, H12, H21, H22, R_d):
    """distortion Theta_c of the coupled loop from the hybrid matrix (4.12)."""
    _x0 = H22*(R_d*R_d) - R_d
    return (H11*H22*R_d - H11 - H12*H21*R_d - _x0)/_x0


def coupler_distortion__den(H11, H12, H21, H22, R_d):
    """Denominator of coupler_distortion (4.12)."""
    return H22*(R_d*R_d) - R_d


def cancellation_coupler_distortion(H11, H12, H21, R_d):
    """distortion Theta_c of a coupler with H22 = 0 (4.13)."""
    return H11/R_d + H12*H21 - 1


def cancellation_coupler_distortion__den(H11, H12, H21, R_d):
    """Denominator of cancellation_coupler_distortion (4.13)."""
    return R_d


def coupler_distortion_bound(H11, H12, H21, epsilon):
    """bound on |Theta_c| of a cancellation coupler over |R_d| >= epsilon (4.15)."""
    return abs(H12*H21 - 1) + abs(H11)/epsilon


KERNELS = {
    'rendered_environment': {
        'args': ('P', 'C'),
        'label': '(2.4)',
        'summary': 'rendered environment R = y/f of the haptic loop',
        'source': "context 'haptic': R (response y/f of haptic_loop) resolved in the primitives",
        'expr': 'P/(C*P + 1)',
        'real_args': (),
        'real_output': False,
        'den': 'rendered_environment__den',
    },
    'distortion': {
        'args': ('P', 'C', 'R_d'),
        'label': '(2.5)',
        'summary': 'distortion Theta = (R - R_d)/R_d',
        'source': "context 'haptic': Theta (definition (2.5)) resolved in the primitives",
        'expr': '(-C*P*R_d + P - R_d)/(C*P*R_d + R_d)',
        'real_args': (),
        'real_output': False,
        'den': 'distortion__den',
    },
    'sensitivity': {
        'args': ('P', 'C'),
        'label': '(2.13)',
        'summary': 'Bode sensitivity S = 1/(1 + PC)',
        'source': "context 'haptic': S (definition (2.13)) resolved in the primitives",
        'expr': '1/(C*P + 1)',
        'real_args': (),
        'real_output': False,
        'den': 'sensitivity__den',
    },
    'complementary_sensitivity': {
        'args': ('P', 'C'),
        'label': '(2.16)',
        'summary': 'complementary sensitivity T = PC/(1 + PC)',
        'source': "context 'haptic': T (definition (2.16)) resolved in the primitives",
        'expr': 'C*P/(C*P + 1)',
        'real_args': (),
        'real_output': False,
        'den': 'complementary_sensitivity__den',
    },
    'open_loop_distortion': {
        'args': ('P', 'R_d'),
        'label': '(3.14)',
        'summary': 'open-loop distortion Theta_o = (P - R_d)/R_d',
        'source': "context 'haptic': Theta_o (definition (3.14)) resolved in the primitives",
        'expr': '(P - R_d)/R_d',
        'real_args': (),
        'real_output': False,
        'den': 'open_loop_distortion__den',
    },
    'tradeoff_severity': {
        'args': ('P', 'R_d'),
        'label': '(3.12)',
        'summary': 'tradeoff severity Gamma of the haptic model-matching plant',
        'source': "context 'haptic': Gamma (definition (3.12)) resolved in the primitives",
        'expr': 'P/(P - R_d)',
        'real_args': (),
        'real_output': False,
        'den': 'tradeoff_severity__den',
    },
    'environment_upper_bound_s': {
        'args': ('P', 'M_theta', 'M_S'),
        'label': '(3.8)',
        'summary': 'upper bound on |R_d| from |Theta| <= M_Theta, |S| <= M_S',
        'source': "record 'haptic.environment_upper_bound_s' (3.8): rhs of the derived form (Inequality)",
        'expr': 'M_S*Abs(P)/(-M_theta + 1)',
        'real_args': ('M_theta', 'M_S'),
        'real_output': True,
        'den': None,
    },
    'environment_upper_bound_t': {
        'args': ('P', 'M_theta', 'M_T'),
        'label': '(3.10)',
        'summary': 'upper bound on |R_d| from |Theta| <= M_Theta, |T| <= M_T',
        'source': "record 'haptic.environment_upper_bound_t' (3.10): rhs of the derived form (Inequality)",
        'expr': '(M_T*Abs(P) + Abs(P))/(-M_theta + 1)',
        'real_args': ('M_theta', 'M_T'),
        'real_output': True,
        'den': None,
    },
    'environment_lower_bound_t': {
        'args': ('P', 'M_theta', 'M_T'),
        'label': '(3.11)',
        'summary': 'lower bound on |R_d| from |Theta| <= M_Theta, |T| <= M_T',
        'source': "record 'haptic.environment_lower_bound_t' (3.11): rhs of the derived form (Inequality)",
        'expr': '(-M_T*Abs(P) + Abs(P))/(M_theta + 1)',
        'real_args': ('M_theta', 'M_T'),
        'real_output': True,
        'den': None,
    },
    'coupler_distortion': {
        'args': ('H11', 'H12', 'H21', 'H22', 'R_d'),
        'label': '(4.12)',
        'summary': 'distortion Theta_c of the coupled loop from the hybrid matrix',
        'source': "record 'coupler.distortion' (4.12): rhs of the derived form (Identity)",
        'expr': '(H11*H22*R_d - H11 - H12*H21*R_d - H22*R_d**2 + R_d)/(H22*R_d**2 - R_d)',
        'real_args': (),
        'real_output': False,
        'den': 'coupler_distortion__den',
    },
    'cancellation_coupler_distortion': {
        'args': ('H11', 'H12', 'H21', 'R_d'),
        'label': '(4.13)',
        'summary': 'distortion Theta_c of a coupler with H22 = 0',
        'source': "record 'coupler.cancellation_distortion' (4.13): rhs of the derived form (Identity), given V_22 = -P*V_12*V_21/(-P*V_11 + 1)",
        'expr': 'H11/R_d + H12*H21 - 1',
        'real_args': (),
        'real_output': False,
        'den': 'cancellation_coupler_distortion__den',
    },
    'coupler_distortion_bound': {
        'args': ('H11', 'H12', 'H21', 'epsilon'),
        'label': '(4.15)',
        'summary': 'bound on |Theta_c| of a cancellation coupler over |R_d| >= epsilon',
        'source': "record 'coupler.distortion_bound' (4.15): rhs of the derived form (Inequality), given V_22 = -P*V_12*V_21/(-P*V_11 + 1)",
        'expr': 'Abs(H12*H21 - 1) + Abs(H11)/epsilon',
        'real_args': ('epsilon',),
        'real_output': True,
        'den': None,
    },
}

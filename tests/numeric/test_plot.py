"""Plots: labelled axes in Hz or rad/s, the curves are the kernels' values, bad units and frequencies."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from hapticsym.derivations.errors import InvalidValue
from hapticsym.numeric import feasible_environment_bounds, freqresp, sensitivity
from hapticsym.numeric.plot import bode_specifications, feasible_band

W = np.logspace(-1, 2, 60)
P, C, RD = (1, [1, 0, 0]), 10.0, (1, [1, 0.5, 10])


def test_bode_specifications_draws_the_kernels_in_hz(tmp_path):
    fig = bode_specifications(P, C, RD, W, M_Theta=0.5, M_S=2.0, M_T=1.5)
    mag, ph = fig.axes
    assert ph.get_xlabel() == "Frequency (Hz)" and mag.get_ylabel() == "Magnitude"
    assert ph.get_ylabel() == "Phase (deg)"
    lines = {ln.get_label(): ln for ln in mag.get_lines()}
    assert {"|Theta| (2.5)", "|S| (2.13)", "|T| (2.16)", "|Gamma| (3.12)", "M_Theta (specification)",
            "M_S (specification)"} <= set(lines)
    np.testing.assert_allclose(lines["M_Theta (specification)"].get_data()[1], 0.5)
    x, y = lines["|S| (2.13)"].get_data()
    np.testing.assert_allclose(x, W / (2 * np.pi))
    np.testing.assert_allclose(y, np.abs(sensitivity(freqresp(P, W), C)))
    fig.savefig(tmp_path / "bode.png")
    plt.close(fig)


def test_feasible_band_in_rad_s_matches_the_bounds():
    fig = feasible_band(P, W, 0.5, 3.0, 0.5, R_d=RD, units="rad/s")
    ax = fig.axes[0]
    assert ax.get_xlabel() == "Frequency (rad/s)" and ax.get_ylabel() == "|R_d(jw)|"
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    b = feasible_environment_bounds(freqresp(P, W), 0.5, 3.0, 0.5)
    x, y = lines["lower bound (3.11), from M_Theta and M_T"].get_data()
    np.testing.assert_allclose(x, W)
    np.testing.assert_allclose(y, b.lower_t)
    np.testing.assert_allclose(lines["upper bound (3.8), from M_Theta and M_S"].get_data()[1], b.upper_s)
    plt.close(fig)


@pytest.mark.parametrize(("kwargs", "match"), [
    pytest.param({"units": "kHz"}, "units 'kHz'", id="units-kHz"),
    pytest.param({"w": np.r_[0.0, W]}, r"w\[0\] = 0: a Bode plot needs positive frequencies", id="w-with-zero"),
    pytest.param({"w": W[::-1]}, "strictly increasing", id="w-decreasing"),
    pytest.param({"w": -W}, "negative frequencies", id="w-negative"),
    pytest.param({"M_S": -1.0}, "M_S must be a non-negative", id="M_S-negative"),
    pytest.param({"M_Theta": np.nan}, "M_Theta must be a non-negative", id="M_Theta-nan"),
])
def test_plot_bad_input(kwargs, match):
    args = {"w": W, **kwargs}
    with pytest.raises(InvalidValue, match=match):
        bode_specifications(P, C, RD, **args)
    plt.close("all")

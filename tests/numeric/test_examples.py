"""The example reproductions write their numbers and figures."""

from __future__ import annotations

import json

import pytest

from hapticsym.derivations.errors import InvalidValue
from hapticsym.numeric.examples import chapters, run_examples


def test_chapter_4_numbers_and_figures(tmp_path):
    data = run_examples(4, tmp_path)
    saved = json.loads((tmp_path / "chapter4.json").read_text())
    assert saved["numbers"].keys() == data["numbers"].keys()
    n = data["numbers"]
    assert abs(n["spring-damper loop -P V11 = P F"]["phase margin (deg)"]["computed"] - 60.007) < 1e-2
    assert abs(n["R_d2"]["|R_d2| > |P| above (Hz)"]["computed"] - 1.29) < 1e-2
    assert abs(n["R_d1"]["natural frequency (Hz)"]["computed"] - 2.0005) < 1e-3
    for name in ("fig4_2.png", "fig4_4.png", "fig4_5.png", "fig4_6.png", "fig4_7.png", "fig4_8.png", "fig4_9.png",
                 "fig4_10.png"):
        assert (tmp_path / name).stat().st_size > 10_000, name
    steps = n["step responses (3 s, simulated)"]
    assert steps["cancellation, R_d2"]["max |y_perturbed - y_nominal| / y_d(oo)"] > \
        steps["cancellation, R_d1"]["max |y_perturbed - y_nominal| / y_d(oo)"]


def test_unknown_chapter():
    assert {4, 5, 6, 7, 8} <= set(chapters())
    with pytest.raises(InvalidValue, match="chapter 99"):
        run_examples(99, "/tmp/unused")


def test_chapter_7_numbers_and_figures(tmp_path):
    data = run_examples(7, tmp_path)
    n = data["numbers"]
    assert n["peak bound on log|Theta| (7.14)"]["text"] == 2.64
    assert abs(n["peak bound on log|Theta| (7.14)"]["computed"] - 2.2652) < 1e-3
    for name in ("fig7_1.png", "fig7_2.png"):
        assert (tmp_path / name).stat().st_size > 10_000, name


def test_chapter_8_table_and_figures(tmp_path):
    data = run_examples(8, tmp_path)
    table = data["numbers"]["Table 8.1 and measured properties"]
    assert [table[k]["passive (sR positive real, exact)"] for k in "ABCD"] == [False, False, False, True]
    assert all(table[k]["closed-loop stable (Routh)"] for k in "ABCD")
    assert table["A"]["bandwidth |Theta| <= 0.5 (rad/s)"] > 10
    assert data["numbers"]["(8.12) decides infeasibility for line"] == {"A": True, "B": False, "C": False, "D": False}
    for name in ("fig8_1.png", "fig8_2.png", "fig8_3.png", "fig8_4.png"):
        assert (tmp_path / name).stat().st_size > 10_000, name


def test_chapter_5_steer_by_wire(tmp_path):
    data = run_examples(5, tmp_path)
    n = data["numbers"]
    assert "0.044" in n["chosen data"]["note"]
    for d, f0 in (("a", 0.3), ("b", 0.9)):
        got = n[f"design ({d})"]["unity worst-case distortion |P_e| = (1/2)|T_ms| (Hz)"]["computed"]
        assert abs(got - f0) < 0.05, (d, got)
        assert n[f"design ({d})"]["Phi_h at DC (rad/N-m)"]["computed"] == "1/150"
        assert n[f"design ({d})"]["Phi_e at DC"]["computed"] == "0"
    assert n["design (b)"]["C"] == "[[3*s/10 - 150, 150], [150, 6*s/5 - 150]]"
    for name in data["figures"]:
        assert (tmp_path / name).stat().st_size > 10_000, name
    assert len(data["figures"]) == 4


def test_chapter_6_sensitivity(tmp_path):
    data = run_examples(6, tmp_path)
    n = data["numbers"]
    assert abs(n["T_ms^(b)/T_ms^(a) at 1e-4 Hz"]["computed"] - 3.5) < 1e-3
    assert abs(n["S_11^(b)/S_11^(a) at 1e-4 Hz"]["computed"] - 3.5) < 1e-3
    assert 10.5 <= n["peak of |S_11^(b)| (Hz)"]["computed"] <= 11.5
    assert len(data["figures"]) == 2

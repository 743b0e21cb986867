"""EurOtop (2018): test vectors and continuity identities of shared/reference/empirical.md §4–5."""

from __future__ import annotations

import math

import numpy as np
import pytest
from overtop.empirical import (
    EUROTOP2018_DESIGN,
    EUROTOP2018_DESIGN_ERRATA2019,
    EUROTOP2018_MEAN,
    ValidityWarning,
    eurotop2018,
    eurotop2018_runup,
    eurotop2018_steep_slope,
    eurotop2018_vertical,
    steep_slope_coefficients,
)

SQRT_G = math.sqrt(9.81)


def period_for_xi(xi: float, hm0: float, cot: float) -> float:
    return xi * math.sqrt(2 * math.pi * hm0 / 9.81) * cot


@pytest.mark.parametrize(
    ("args", "qb", "qmax", "q_mean", "q_design"),
    [
        ((2.0, 5.0, 5.0, 3.0), (4.218e-5, 9.498e-5), (3.413e-4, 8.011e-4), 0.3737, 0.8414),
        ((2.0, 5.0, 3.0, 3.0), (1.414e-3, 2.279e-3), None, 12.52, 20.19),
        ((2.0, 8.0, 2.0, 2.0), None, (0.01654, 0.02363), 146.5, 209.3),
        ((1.0, 4.0, 1.0, 4.0), (3.776e-3, 5.532e-3), None, 11.83, 17.33),
    ],
)
def test_vectors(args: tuple, qb, qmax, q_mean: float, q_design: float) -> None:
    m = eurotop2018(*args, coefficients=EUROTOP2018_MEAN)
    d = eurotop2018(*args, coefficients=EUROTOP2018_DESIGN)
    if qb is not None:
        assert m.groups["Q_b"] == pytest.approx(qb[0], rel=1e-3)
        assert d.groups["Q_b"] == pytest.approx(qb[1], rel=1e-3)
    if qmax is not None:
        assert m.groups["Q_max"] == pytest.approx(qmax[0], rel=1e-3)
        assert d.groups["Q_max"] == pytest.approx(qmax[1], rel=1e-3)
    assert m.q_lps == pytest.approx(q_mean, rel=1e-3)
    assert d.q_lps == pytest.approx(q_design, rel=1e-3)  # 0.8414 = Deltares toolbox test


def test_xi_of_vector_cases() -> None:
    assert eurotop2018(2.0, 8.0, 2.0, 2.0).groups["xi"] == pytest.approx(3.534, rel=1e-3)
    assert eurotop2018(1.0, 4.0, 1.0, 4.0).groups["xi"] == pytest.approx(1.250, rel=1e-3)


def test_vector_with_roughness_and_obliquity() -> None:
    res = eurotop2018(2.0, 5.0, 3.0, 3.0, gamma_f=0.8, gamma_beta=0.901)
    assert res.groups["Q_b"] == pytest.approx(1.959e-4, rel=1e-3)
    assert res.groups["Q_max"] == pytest.approx(1.114e-3, rel=1e-3)
    assert res.q_lps == pytest.approx(1.735, rel=1e-3)


def test_zero_freeboard_vectors_and_continuity_at_xi_2() -> None:
    hm, cot = 1.0, 3.0
    for xi, q in ((1.5, 0.08055), (3.0, 0.1276)):
        res = eurotop2018(hm, period_for_xi(xi, hm, cot), 0.0, cot)
        assert res.groups["Q"] == pytest.approx(q, rel=1e-3)
        assert res.branch == "zero freeboard"
    lo = eurotop2018(hm, period_for_xi(2.0 - 1e-12, hm, cot), 0.0, cot).groups["Q"]
    hi = eurotop2018(hm, period_for_xi(2.0 + 1e-12, hm, cot), 0.0, cot).groups["Q"]
    assert lo == pytest.approx(0.1074, rel=1e-3)
    assert hi == pytest.approx(0.1078, rel=1e-3)
    assert hi == pytest.approx(lo, rel=5e-3)  # the branches meet at xi = 2 (to 0.4 %)


def test_negative_freeboard_vector() -> None:
    res = eurotop2018(1.0, period_for_xi(1.5, 1.0, 3.0), -0.5, 3.0)
    assert res.q == pytest.approx(0.8503, rel=1e-3)
    assert res.branch == "negative freeboard"


def test_steep_slope_vector() -> None:
    a, b = steep_slope_coefficients(1.0)
    assert (a, b) == (pytest.approx(0.08), pytest.approx(1.92))
    res = eurotop2018(2.0, 5.0, 3.0, 1.0)
    assert res.branch == "steep slope (5.18)"
    assert res.groups["Q"] == pytest.approx(1.532e-3, rel=1e-3)
    assert res.q_lps == pytest.approx(13.57, rel=1e-3)
    direct = eurotop2018_steep_slope(2.0, 3.0, 1.0)
    assert direct.q == pytest.approx(res.q, rel=1e-14)


def test_steep_slope_reduces_to_maximum_at_cot_2_and_wall_at_cot_0() -> None:
    a2, b2 = steep_slope_coefficients(2.0)
    assert (a2, b2) == (0.09, 1.5)
    a0, b0 = steep_slope_coefficients(0.0)
    assert b0 == 2.35
    assert a0 == pytest.approx(0.0471, rel=1e-3)
    rc = np.linspace(0.0, 6.0, 25)
    at2 = eurotop2018_steep_slope(2.0, rc, 2.0)
    smooth = eurotop2018(2.0, 8.0, rc[1:], 2.0)  # xi = 3.5: the maximum governs
    np.testing.assert_allclose(at2.groups["Q"][1:], smooth.groups["Q_max"], rtol=1e-14)
    at0 = eurotop2018_steep_slope(2.0, rc, 0.0)
    wall = eurotop2018_vertical(2.0, 6.0, rc)
    np.testing.assert_allclose(at0.groups["Q"], wall.groups["Q"], rtol=3e-3)  # 0.0471 vs 0.047


def test_runup_vectors() -> None:
    assert eurotop2018_runup(2.0, 5.0, 3.0).R == pytest.approx(4.860, rel=1e-3)
    assert eurotop2018_runup(2.0, 8.0, 3.0).R == pytest.approx(6.046, rel=1e-3)
    for cs in (EUROTOP2018_DESIGN, EUROTOP2018_DESIGN_ERRATA2019):
        assert eurotop2018_runup(2.0, 5.0, 3.0, coefficients=cs).R == pytest.approx(
            5.154, rel=1e-3)
    d8 = eurotop2018_runup(2.0, 8.0, 3.0, coefficients=EUROTOP2018_DESIGN)
    assert d8.R == pytest.approx(6.469, rel=1e-3) and d8.branch == "maximum"
    assert any("Flag 4" in n for n in d8.notes)
    e8 = eurotop2018_runup(2.0, 8.0, 3.0, coefficients=EUROTOP2018_DESIGN_ERRATA2019)
    assert e8.R == pytest.approx(7.111, rel=1e-3)  # = Deltares toolbox test value
    rough = eurotop2018_runup(2.0, 8.0, 3.0, gamma_f=0.55)
    assert rough.R == pytest.approx(3.510, rel=1e-3)
    assert rough.groups["gamma_f_surging"] == pytest.approx(0.5805, rel=1e-3)


def test_runup_maximum_never_negative_at_small_xi() -> None:
    with pytest.warns(ValidityWarning, match="gamma_b\\*xi"):
        res = eurotop2018_runup(1.0, np.array([0.3, 0.5, 1.0]), 7.0)
    assert np.all(res.R > 0) and np.all(res.branch == "breaking")


def test_vertical_wall_vectors() -> None:
    m = eurotop2018_vertical(2.0, 6.0, 3.0)
    assert m.groups["Q"] == pytest.approx(2.742e-4, rel=1e-3)
    assert m.q_lps == pytest.approx(2.429, rel=1e-3)
    assert m.branch == "no foreshore influence (7.1)"
    d = eurotop2018_vertical(2.0, 6.0, 3.0, coefficients="EurOtop2018-design")
    assert d.groups["Q"] == pytest.approx(6.002e-4, rel=1e-3)
    assert d.q_lps == pytest.approx(5.317, rel=1e-3)
    ni = eurotop2018_vertical(2.0, 6.0, 3.0, 20.0, regime="non-impulsive")
    assert ni.groups["Q"] == pytest.approx(7.726e-4, rel=1e-3)
    assert ni.q_lps == pytest.approx(6.844, rel=1e-3)


def test_impulsive_vectors() -> None:
    res = eurotop2018_vertical(2.0, 6.0, np.array([1.0, 3.0]), 3.0)
    assert res.groups["s"][0] == pytest.approx(0.03558, rel=1e-3)
    assert res.groups["h^2/(Hm0*L)"][0] == pytest.approx(0.08006, rel=1e-3)
    np.testing.assert_allclose(res.groups["Q"], [0.01585, 1.796e-3], rtol=1e-3)
    np.testing.assert_allclose(res.q_lps, [140.4, 15.91], rtol=1e-3)
    assert list(res.branch) == ["impulsive, Rc/Hm0 < 1.35", "impulsive, Rc/Hm0 >= 1.35"]


def test_impulsive_branches_meet_at_1_35() -> None:
    hm, h = 2.0, 3.0
    lo = eurotop2018_vertical(hm, 6.0, 1.35 * hm * (1 - 1e-12), h)
    hi = eurotop2018_vertical(hm, 6.0, 1.35 * hm, h)
    assert lo.branch != hi.branch
    assert hi.q == pytest.approx(lo.q, rel=1e-2)  # 5.64e-4 vs 5.69e-4 times the same factor


def test_vertical_regime_selection_and_errors() -> None:
    deep = eurotop2018_vertical(1.0, 6.0, 1.0, 5.0)
    assert deep.branch == "no foreshore influence (7.1)"
    ni = eurotop2018_vertical(1.0, 4.0, 1.0, 3.9)
    assert ni.groups["h^2/(Hm0*L)"] >= 0.23 and ni.branch == "foreshore, non-impulsive (7.5)"
    with pytest.raises(ValueError, match="h"):
        eurotop2018_vertical(1.0, 6.0, 1.0, regime="impulsive")
    with pytest.raises(ValueError, match="Rc"):
        eurotop2018_vertical(1.0, 6.0, -1.0)
    with pytest.warns(ValidityWarning, match="7.1 only"):
        eurotop2018_vertical(2.0, 6.0, 1.0, 3.0, gamma_beta=0.9)


def test_sloped_function_refuses_vertical_and_warns_high_xi() -> None:
    with pytest.raises(ValueError, match="cot_alpha"):
        eurotop2018(2.0, 5.0, 3.0, 0.0)
    with pytest.warns(ValidityWarning, match="xi_m-1,0"):
        eurotop2018(1.0, 14.0, 1.0, 3.0)

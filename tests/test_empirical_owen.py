"""Owen (1980) and the Besley (1999) refit: test vectors of shared/reference/empirical.md §1."""

from __future__ import annotations

import math

import numpy as np
import pytest
from overtop.empirical import BESLEY1999, OWEN1980, G, ValidityWarning, owen1980

HS, TM, RC = 2.0, 6.0, 3.0


@pytest.mark.parametrize(
    ("coef", "cot", "r", "q_star", "q"),
    [
        (BESLEY1999, 2.0, 1.0, 8.199e-4, 0.09652),
        (BESLEY1999, 4.0, 1.0, 1.134e-4, 0.01335),
        (OWEN1980, 2.0, 1.0, 1.036e-3, 0.1220),
        (OWEN1980, 4.0, 1.0, 9.532e-5, 0.01122),
        (BESLEY1999, 2.0, 0.55, 1.115e-4, 0.01313),
    ],
)
def test_reference_vectors(coef, cot: float, r: float, q_star: float, q: float) -> None:
    res = owen1980(HS, TM, RC, cot, r=r, coefficients=coef)
    assert res.groups["R*"] == pytest.approx(0.1129, rel=1e-3)
    assert res.groups["Q*"] == pytest.approx(q_star, rel=1e-3)
    assert res.q == pytest.approx(q, rel=1e-3)
    assert res.coefficients == coef.name
    assert res.branch == "table"


@pytest.mark.parametrize(
    ("cot", "r_star", "besley", "owen"),
    [(1.0, 0.1, 1.064e-3, 1.056e-3), (2.0, 0.1, 1.083e-3, 1.377e-3),
     (3.0, 0.1, 6.18e-4, 6.71e-4), (4.0, 0.1, 1.92e-4, 1.75e-4), (5.0, 0.2, 1.94e-7, 4.78e-8)],
)
def test_tables_are_two_refits(cot: float, r_star: float, besley: float, owen: float) -> None:
    # empirical.md §1 quotes these to 3-4 significant figures: rtol 5e-3
    rc = r_star * TM * math.sqrt(G * HS)
    b = owen1980(HS, TM, rc, cot, coefficients="Besley1999")
    o = owen1980(HS, TM, rc, cot, coefficients="Owen1980")
    assert b.groups["Q*"] == pytest.approx(besley, rel=5e-3)
    assert o.groups["Q*"] == pytest.approx(owen, rel=5e-3)


def test_r_star_identity() -> None:
    # R* = Rc/(Tm sqrt(g Hs)) = (Rc/Hs) sqrt(s_m/(2 pi))
    hs = np.array([1.0, 2.0, 3.0])
    tm = np.array([5.0, 6.0, 7.5])
    rc = np.array([1.5, 3.0, 4.0])
    with pytest.warns(ValidityWarning):
        res = owen1980(hs, tm, rc, 3.0)
    s_m = res.groups["s_m"]
    np.testing.assert_allclose(res.groups["R*"], rc / hs * np.sqrt(s_m / (2 * np.pi)), rtol=1e-13)


def test_interpolation_between_rows_and_outside_table() -> None:
    res = owen1980(HS, TM, RC, 2.5, coefficients=OWEN1980)
    assert res.branch == "interpolated"
    assert res.groups["A"] == pytest.approx((0.0125 + 0.0163) / 2)
    assert owen1980(HS, TM, RC, 2.5, coefficients=BESLEY1999).branch == "table"
    with pytest.raises(ValueError, match="outside the Owen1980 table"):
        owen1980(HS, TM, RC, 6.0)
    with pytest.raises(ValueError, match="cot_alpha"):
        owen1980(HS, TM, RC, 0.0)


def test_validity_warnings() -> None:
    with pytest.warns(ValidityWarning, match="R\\*"):
        res = owen1980(HS, TM, 8.0, 3.0)
    assert any("R*" in m for m in res.validity)
    with pytest.warns(ValidityWarning, match="steepness"):
        owen1980(HS, 4.0, 2.0, 3.0)
    with pytest.warns(ValidityWarning, match="r = "):
        owen1980(HS, TM, RC, 3.0, r=0.3)


def test_impossible_input() -> None:
    with pytest.raises(ValueError, match="Hs"):
        owen1980(-2.0, TM, RC, 3.0)
    with pytest.raises(ValueError, match="Tm"):
        owen1980(HS, 0.0, RC, 3.0)
    with pytest.raises(ValueError, match="r must"):
        owen1980(HS, TM, RC, 3.0, r=0.0)

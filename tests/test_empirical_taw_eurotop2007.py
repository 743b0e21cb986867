"""TAW (2002) / EurOtop (2007): test vectors of shared/reference/empirical.md §3 and §5."""

from __future__ import annotations

import math

import numpy as np
import pytest
from overtop.empirical import (
    EUROTOP2007_DET,
    EUROTOP2007_PROB,
    TAW2002_DESIGN,
    TAW2002_MEAN,
    ValidityWarning,
    eurotop2007_vertical,
    gamma_b_taw2002,
    gamma_f_surging,
    gamma_v_taw2002,
    taw2002,
    taw2002_runup,
)

SQRT_G = math.sqrt(9.81)


def test_vector_rc5_mean_and_design() -> None:
    m = taw2002(2.0, 5.0, 5.0, 3.0, coefficients=TAW2002_MEAN)
    assert m.groups["xi"] == pytest.approx(1.473, rel=1e-3)
    assert m.groups["Q_b"] == pytest.approx(5.377e-5, rel=1e-3)
    assert m.groups["Q_n"] == pytest.approx(3.007e-4, rel=1e-3)
    assert m.q_lps == pytest.approx(0.4763, rel=1e-3)
    assert m.branch == "breaking"
    d = taw2002(2.0, 5.0, 5.0, 3.0, coefficients=TAW2002_DESIGN)
    assert d.groups["Q_b"] == pytest.approx(1.154e-4, rel=1e-3)
    assert d.groups["Q_n"] == pytest.approx(6.366e-4, rel=1e-3)
    assert d.q_lps == pytest.approx(1.023, rel=1e-3)  # = Deltares toolbox unit test


@pytest.mark.parametrize(
    ("args", "mean", "design", "branch"),
    [((2.0, 5.0, 3.0, 3.0), 11.99, 18.96, "breaking"),
     ((2.0, 8.0, 2.0, 2.0), 131.6, 177.6, "maximum")],
)
def test_vectors_l_per_s(args: tuple, mean: float, design: float, branch: str) -> None:
    m = taw2002(*args)
    assert m.q_lps == pytest.approx(mean, rel=1e-3)
    assert m.branch == branch
    assert taw2002(*args, coefficients="TAW2002-design").q_lps == pytest.approx(design, rel=1e-3)
    # EurOtop 2007 adopted the TAW formulas: identical outside the shallow branch
    assert taw2002(*args, coefficients=EUROTOP2007_PROB).q == pytest.approx(m.q, rel=1e-14)
    assert taw2002(*args, coefficients=EUROTOP2007_DET).q_lps == pytest.approx(design, rel=1e-3)


def test_max_branch_vector() -> None:
    res = taw2002(2.0, 8.0, 2.0, 2.0)
    assert res.groups["xi"] == pytest.approx(3.534, rel=1e-3)
    assert res.groups["Q_n"] == pytest.approx(0.01485, rel=1e-3)


@pytest.mark.parametrize(("coef", "l_per_s"),
                         [(TAW2002_MEAN, 4.792), (EUROTOP2007_DET, 6.464), (TAW2002_DESIGN, 8.370)])
def test_shallow_formula_evaluated_directly(coef, l_per_s: float) -> None:
    # Flag 3: the shallow formula at xi = 5.831, three constants (10^-0.92, 10^-0.79, 0.21)
    res = taw2002(1.0, 14.0, 2.0, 3.0, coefficients=coef)
    assert res.groups["xi"] == pytest.approx(5.831, rel=1e-3)
    assert res.groups["Q_s"] * SQRT_G * 1000 == pytest.approx(l_per_s, rel=1e-3)
    assert res.branch == "shallow interpolated (5<xi<7)"


def test_shallow_interpolation_is_continuous_at_5_and_7() -> None:
    hm, rc, cot = 1.0, 1.0, 3.0

    def period(xi: float) -> float:
        return xi * math.sqrt(2 * math.pi * hm / 9.81) * cot

    for coef in (TAW2002_MEAN, TAW2002_DESIGN):
        below5 = taw2002(hm, period(5.0 - 1e-9), rc, cot, coefficients=coef)
        above5 = taw2002(hm, period(5.0 + 1e-9), rc, cot, coefficients=coef)
        assert above5.q == pytest.approx(below5.q, rel=1e-6)
        below7 = taw2002(hm, period(7.0 - 1e-9), rc, cot, coefficients=coef)
        at7 = taw2002(hm, period(7.0), rc, cot, coefficients=coef)
        assert at7.branch == "shallow (xi>=7)"
        assert below7.q == pytest.approx(max(at7.q, below7.groups["Q_n"] * SQRT_G), rel=1e-6)
    off = taw2002(hm, period(6.0), rc, cot, shallow_foreshore=False)
    assert off.branch in ("breaking", "maximum")


def test_zero_and_negative_freeboard() -> None:
    res = taw2002(1.0, 4.0, np.array([0.0, -0.5]), 3.0)
    xi = res.groups["xi"][0]
    q0 = 0.0537 * xi * SQRT_G
    assert res.q[0] == pytest.approx(q0, rel=1e-12)
    assert res.q[1] == pytest.approx(0.6 * math.sqrt(9.81 * 0.5**3) + q0, rel=1e-12)
    assert list(res.branch) == ["zero freeboard", "negative freeboard"]
    with pytest.warns(ValidityWarning, match="not applied"):
        taw2002(1.0, 4.0, 0.0, 3.0, gamma_f=0.8)
    # documented: the exponential formulas at Rc -> 0+ lie above the zero-freeboard value
    for cot in (1.0, 3.0, 7.0):
        assert taw2002(1.0, 4.0, 1e-9, cot).q > taw2002(1.0, 4.0, 0.0, cot).q


def test_runup_vectors() -> None:
    assert taw2002_runup(2.0, 5.0, 3.0, coefficients=TAW2002_DESIGN).R == pytest.approx(
        5.154, rel=1e-3)
    assert taw2002_runup(2.0, 5.0, 3.0, coefficients=TAW2002_MEAN).R == pytest.approx(
        4.860, rel=1e-3)
    d8 = taw2002_runup(2.0, 8.0, 3.0, coefficients=TAW2002_DESIGN)
    assert d8.R == pytest.approx(6.515, rel=1e-3)  # = Deltares toolbox test value
    assert d8.branch == "maximum"
    assert taw2002_runup(2.0, 8.0, 3.0).R == pytest.approx(6.046, rel=1e-3)


def test_influence_factors() -> None:
    assert gamma_f_surging(0.55, 2.356) == pytest.approx(0.5805, rel=1e-3)
    assert gamma_f_surging(0.55, 1.5) == 0.55
    assert gamma_f_surging(0.55, 12.0) == 1.0
    assert gamma_v_taw2002(90.0) == pytest.approx(0.648)
    assert gamma_v_taw2002(30.0) == 1.0
    assert gamma_v_taw2002(45.0) == pytest.approx(0.999)
    # berm at still water level: maximal reduction; berm out of reach: none
    assert gamma_b_taw2002(2.0, 10.0, 0.0, 1.0, 2.0) == pytest.approx(0.8)
    assert gamma_b_taw2002(2.0, 10.0, 2.5, 1.0, 2.0) == pytest.approx(1.0)
    assert gamma_b_taw2002(2.0, 10.0, 1.0, 1.0, 2.0) == pytest.approx(1 - 0.2 * 0.5)
    assert gamma_b_taw2002(2.0, 10.0, -1.0, 1.0, 2.0) == pytest.approx(1 - 0.2 * 0.5)
    assert gamma_b_taw2002(8.0, 10.0, 0.0, 1.0, 2.0) == pytest.approx(0.6)


def test_vertical_2007_vectors() -> None:
    ni = eurotop2007_vertical(2.0, 6.0, 3.0)
    assert ni.groups["Q"] == pytest.approx(8.097e-4, rel=1e-3)
    assert ni.q_lps == pytest.approx(7.173, rel=1e-3)
    imp = eurotop2007_vertical(2.0, 6.0, np.array([1.0, 3.0]), 3.0)
    assert imp.groups["h*"][0] == pytest.approx(0.1081, rel=1e-3)
    np.testing.assert_allclose(imp.q_lps, [241.9, 8.028], rtol=1e-3)
    assert list(imp.branch) == ["impulsive", "impulsive"]


def test_vertical_2007_transition_takes_larger() -> None:
    # h* between 0.2 and 0.3: the larger of the two predictions
    hm, t = 1.0, 6.0
    h = 2.9  # h* = 1.35 (h/Hm0)(h/L) ~ 0.2
    res = eurotop2007_vertical(hm, t, 1.5, h)
    assert 0.2 <= res.groups["h*"] <= 0.3
    ni = eurotop2007_vertical(hm, t, 1.5, h, transition="non-impulsive")
    im = eurotop2007_vertical(hm, t, 1.5, h, transition="impulsive")
    assert res.q == pytest.approx(max(ni.q, im.q))
    assert res.branch.startswith("transition")
    with pytest.raises(ValueError, match="Rc"):
        eurotop2007_vertical(hm, t, 0.0, h)

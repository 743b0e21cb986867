"""Van der Meer & Janssen (1995): test vectors of shared/reference/empirical.md §2."""

from __future__ import annotations

import math

import numpy as np
import pytest
from overtop.empirical import (
    VDMJ1995_DESIGN,
    VDMJ1995_MEAN,
    ValidityWarning,
    gamma_b_vdmj1995,
    gamma_beta,
    gamma_h_vdmj1995,
    vandermeer_janssen1995,
    vandermeer_janssen1995_runup,
)

HS, RC, COT = 2.0, 3.0, 3.0


def test_breaking_vector_tp5() -> None:
    res = vandermeer_janssen1995(HS, 5.0, RC, COT)
    assert res.branch == "breaking"
    assert res.groups["s_op"] == pytest.approx(0.05124, rel=1e-3)
    assert res.groups["xi_op"] == pytest.approx(1.473, rel=1e-3)
    assert res.groups["Q"] == pytest.approx(7.663e-4, rel=1e-3)
    assert res.groups["Q_b"] == pytest.approx(3.005e-4, rel=1e-3)
    assert res.q == pytest.approx(6.789e-3, rel=1e-3)
    design = vandermeer_janssen1995(HS, 5.0, RC, COT, coefficients=VDMJ1995_DESIGN)
    assert design.q == pytest.approx(1.130e-2, rel=1e-3)


def test_non_breaking_vectors_tp8() -> None:
    res = vandermeer_janssen1995(HS, 8.0, RC, COT)
    assert res.branch == "non-breaking"
    assert res.groups["s_op"] == pytest.approx(0.02002, rel=1e-3)
    assert res.groups["xi_op"] == pytest.approx(2.356, rel=1e-3)
    assert res.groups["Q_n"] == pytest.approx(4.048e-3, rel=1e-3)
    assert res.q == pytest.approx(3.586e-2, rel=1e-3)
    assert vandermeer_janssen1995(HS, 8.0, RC, COT, coefficients="VdMJ1995-design").q == (
        pytest.approx(5.625e-2, rel=1e-3))


def test_reduction_factor_vectors() -> None:
    gh = gamma_h_vdmj1995(2 * HS, HS)  # h/Hs = 2
    assert gh == pytest.approx(0.88)
    res = vandermeer_janssen1995(HS, 8.0, RC, COT, gamma_h=gh)
    assert res.groups["Q_n"] == pytest.approx(2.379e-3, rel=1e-3)
    assert res.q == pytest.approx(2.107e-2, rel=1e-3)
    gb = gamma_beta(30.0)
    assert gb == pytest.approx(0.901)
    res = vandermeer_janssen1995(HS, 8.0, RC, COT, gamma_beta=gb)
    assert res.groups["Q_n"] == pytest.approx(2.637e-3, rel=1e-3)
    assert res.q == pytest.approx(2.336e-2, rel=1e-3)


def test_gamma_h_and_gamma_b() -> None:
    assert gamma_h_vdmj1995(10.0, 2.0) == 1.0
    assert gamma_h_vdmj1995(0.0, 2.0) == pytest.approx(0.52)
    assert gamma_b_vdmj1995(0.0, 10.0, 0.0, 2.0) == 1.0
    assert gamma_b_vdmj1995(5.0, 10.0, 0.0, 2.0) == pytest.approx(0.6)  # 0.5, limited to 0.6
    assert gamma_b_vdmj1995(2.0, 10.0, 2.0, 2.0) == pytest.approx(1 - 0.2 * 0.5)
    with pytest.raises(ValueError, match="L_berm"):
        gamma_b_vdmj1995(11.0, 10.0, 0.0, 2.0)


@pytest.mark.parametrize(("cot", "ratio"), [(2.0, 0.8485), (4.0, 1.200)])
def test_branch_jump_at_xi_2(cot: float, ratio: float) -> None:
    # at xi_op = 2 the two branches differ by 0.6/sqrt(tan alpha) (Flag 2)
    tan = 1.0 / cot
    tp = 2.0 * math.sqrt(2 * math.pi * HS / 9.81) / tan  # xi_op = 2
    res = vandermeer_janssen1995(HS, tp, RC, cot)
    q_b = res.groups["Q_b"] / math.sqrt(res.groups["s_op"] / tan)
    assert res.groups["xi_op"] == pytest.approx(2.0, rel=1e-12)
    assert q_b / res.groups["Q_n"] == pytest.approx(ratio, rel=1e-3)


def test_branches_meet_at_xi_2_for_tan_036() -> None:
    tan = 0.36
    tp = 2.0 * math.sqrt(2 * math.pi * HS / 9.81) / tan
    res = vandermeer_janssen1995(HS, tp, RC, 1 / tan)
    q_b = res.groups["Q_b"] / math.sqrt(res.groups["s_op"] / tan)
    assert q_b == pytest.approx(res.groups["Q_n"], rel=1e-12)


def test_regime_switch_versus_min() -> None:
    # 1:4 just below xi = 2: the paper's switch takes breaking, min() takes the smaller
    tan = 0.25
    tp = 1.99 * math.sqrt(2 * math.pi * HS / 9.81) / tan
    sw = vandermeer_janssen1995(HS, tp, RC, 4.0, regime="switch")
    mn = vandermeer_janssen1995(HS, tp, RC, 4.0, regime="min")
    assert sw.branch == "breaking" and mn.branch == "non-breaking"
    assert mn.q < sw.q
    with pytest.raises(ValueError, match="regime"):
        vandermeer_janssen1995(HS, tp, RC, 4.0, regime="max")  # type: ignore[arg-type]


def test_two_written_forms_agree_on_vectors() -> None:
    tp = np.linspace(3.0, 8.0, 11)
    a = vandermeer_janssen1995(HS, tp, RC, COT, form="steepness", gamma_f=0.8)
    b = vandermeer_janssen1995(HS, tp, RC, COT, form="iribarren", gamma_f=0.8)
    np.testing.assert_allclose(a.q, b.q, rtol=1e-12)


def test_runup_vectors() -> None:
    assert vandermeer_janssen1995_runup(HS, 5.0, COT, coefficients=VDMJ1995_DESIGN).R == (
        pytest.approx(4.418, rel=1e-3))
    r8 = vandermeer_janssen1995_runup(HS, 8.0, COT, coefficients=VDMJ1995_DESIGN)
    assert r8.R == pytest.approx(6.000, rel=1e-3) and r8.branch == "maximum"
    assert vandermeer_janssen1995_runup(HS, 5.0, COT, coefficients=VDMJ1995_MEAN).R == (
        pytest.approx(4.712, rel=1e-3))
    assert vandermeer_janssen1995_runup(HS, 8.0, COT).R == pytest.approx(6.400, rel=1e-3)


def test_validity_and_errors() -> None:
    with pytest.warns(ValidityWarning, match="tested slopes"):
        vandermeer_janssen1995(HS, 5.0, RC, 10.0)
    with pytest.warns(ValidityWarning, match="negative freeboard"):
        vandermeer_janssen1995(HS, 5.0, -1.0, COT)
    with pytest.raises(ValueError, match="Tp"):
        vandermeer_janssen1995(HS, 0.0, RC, COT)
    with pytest.raises(ValueError, match="form"):
        vandermeer_janssen1995(HS, 5.0, RC, COT, form="other")  # type: ignore[arg-type]

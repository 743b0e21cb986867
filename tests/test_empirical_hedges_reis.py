"""Hedges & Reis (1998): the form-only test vectors of shared/reference/empirical.md §6 (A, B and
C(xi) are unverified, Flag 7: every test names the parameter set it uses)."""

from __future__ import annotations

import numpy as np
import pytest
from overtop.empirical import (
    HR_OWEC_SCRIPT,
    HedgesReisCoefficients,
    ValidityWarning,
    c_owec_script,
    hedges_reis1998,
)

SET = HedgesReisCoefficients(name="test-A0.00753-B4.17", A=0.00753, B=4.17, C_of_xi=None,
                             provenance="test vector parameters of empirical.md §6")


@pytest.mark.parametrize(("C", "r_star", "q_star", "q"),
                         [(3.0, 0.5, 4.183e-4, 0.01926), (2.0, 0.75, 2.324e-5, 5.823e-4)])
def test_form_vectors(C: float, r_star: float, q_star: float, q: float) -> None:
    res = hedges_reis1998(2.0, 3.0, coefficients=SET, C=C)
    assert res.groups["R*"] == pytest.approx(r_star)
    assert res.groups["Q*"] == pytest.approx(q_star, rel=1e-3)
    assert res.q == pytest.approx(q, rel=1e-3)
    assert res.branch == "overtopping"


def test_zero_at_and_above_maximum_runup() -> None:
    res = hedges_reis1998(2.0, 7.0, coefficients=SET, C=3.0)
    assert res.q == 0.0 and res.branch == "none: Rc >= R_max"
    rc = np.linspace(5.9, 12.0, 50)
    res = hedges_reis1998(2.0, rc, coefficients=SET, C=3.0)
    assert np.all(res.q[rc >= 6.0] == 0.0)
    assert np.all(res.q[rc < 6.0] > 0.0)
    assert hedges_reis1998(2.0, 6.0, coefficients=SET, C=3.0).q == 0.0  # Rc = C*Hs exactly


def test_owec_script_c_of_xi() -> None:
    assert c_owec_script(1.5) == pytest.approx(3.078, rel=1e-4)
    assert c_owec_script(3.0) == pytest.approx(3.876, rel=1e-4)
    assert c_owec_script(2.0 - 1e-12) == pytest.approx(c_owec_script(2.0), rel=1e-9)
    # through the function: C from xi_p (Tp, slope)
    res = hedges_reis1998(2.0, 3.0, coefficients=HR_OWEC_SCRIPT, Tp=5.0, cot_alpha=3.0)
    assert res.groups["C"] == pytest.approx(1.52 * 1.35 * res.groups["xi_p"])
    assert "unverified" in res.coefficients


def test_roughness_on_freeboard() -> None:
    # the 2004 paper's Rc/gamma_r: a rough slope acts like a higher freeboard
    a = hedges_reis1998(2.0, 1.5, coefficients=SET, C=3.0, gamma_r=0.5)
    b = hedges_reis1998(2.0, 3.0, coefficients=SET, C=3.0)
    assert a.q == pytest.approx(b.q, rel=1e-14)


def test_parameters_are_required() -> None:
    with pytest.raises(TypeError):
        hedges_reis1998(2.0, 3.0, C=3.0)  # type: ignore[call-arg]
    with pytest.raises(ValueError, match="C must be given"):
        hedges_reis1998(2.0, 3.0, coefficients=SET)
    with pytest.raises(ValueError, match="Tp and cot_alpha"):
        hedges_reis1998(2.0, 3.0, coefficients=HR_OWEC_SCRIPT)
    with pytest.raises(ValueError, match="A must"):
        HedgesReisCoefficients(name="bad", A=-1.0, B=4.0, C_of_xi=None, provenance="")
    with pytest.raises(ValueError, match="outside the range"):
        hedges_reis1998(2.0, 3.0, coefficients=HR_OWEC_SCRIPT, Tp=60.0, cot_alpha=1.0)
    with pytest.raises(ValueError, match="C must be finite"):
        hedges_reis1998(2.0, 3.0, coefficients=SET, C=0.0)


def test_negative_freeboard_warns() -> None:
    with pytest.warns(ValidityWarning, match="negative freeboard"):
        res = hedges_reis1998(2.0, -1.0, coefficients=SET, C=3.0)
    assert res.groups["Q*"] > SET.A

"""Yamamoto & Horikawa (1992) and Shiigai & Kono (1970) as stated in the reference study
(shared/reference/seed_study.md §5; empirical.md §7–8)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from overtop.empirical import (
    YH1992_STUDY,
    ShiigaiKonoCoefficients,
    ValidityWarning,
    equivalent_slope,
    shiigai_kono1970,
    weir_integral,
    yamamoto_horikawa1992,
    yamamoto_horikawa1992_runup,
    yamamoto_horikawa1992_runup_profile,
)

G = 9.81


def study_runup(H0: float, T: float, tan: float) -> float:
    """The study's combined run-up formula, written out independently."""
    alpha = math.atan(tan)
    L0 = G * T**2 / (2 * math.pi)
    kc2 = 3.125 * tan**-0.2
    return 0.4 * kc2 * math.cos(alpha) ** 2 * tan**0.8 * (H0 / L0) ** -0.25 * H0


def study_volume(H0: float, T: float, Rc: float, tan: float, tan_theta: float) -> float:
    alpha = math.atan(tan)
    theta = math.atan(tan_theta)
    L0 = G * T**2 / (2 * math.pi)
    R = study_runup(H0, T, tan)
    hm = H0 * 0.7 * (0.375 * math.pi ** (-2 / 3) * math.sqrt(tan / math.sqrt(0.8 * H0 / L0))
                     + 0.8 * tan**0.6)
    x_over_r = 1 / math.tan(alpha - math.atan(hm * math.sin(alpha) / R))
    area = (R - Rc) ** 2 * (x_over_r - 1 / tan) / 2
    cq = 0.1 * (L0 / H0) ** (1 / 3) * (math.cos(theta) + math.cos(alpha)) / 2
    return cq * area


def test_yh_runup_as_stated() -> None:
    res = yamamoto_horikawa1992_runup(2.0, 8.0, 3.0)
    assert res.R == pytest.approx(study_runup(2.0, 8.0, 1 / 3), rel=1e-12)
    assert res.R == pytest.approx(3.095, rel=1e-3)  # hand value
    assert res.groups["(1-K)C^2"] == pytest.approx(3.125 * 3**0.2)


def test_yh_runup_with_explicit_k_and_c() -> None:
    res = yamamoto_horikawa1992_runup(2.0, 8.0, 3.0, K=0.2, C=2.0)
    ref = study_runup(2.0, 8.0, 1 / 3) / (3.125 * 3**0.2) * (0.8 * 4.0)
    assert res.R == pytest.approx(ref, rel=1e-12)
    with pytest.raises(ValueError, match="both K and C"):
        yamamoto_horikawa1992_runup(2.0, 8.0, 3.0, K=0.2)
    with pytest.raises(ValueError, match="K"):
        yamamoto_horikawa1992_runup(2.0, 8.0, 3.0, K=1.2, C=2.0)


def test_yh_overtopping_as_stated_and_dimensions() -> None:
    res = yamamoto_horikawa1992(2.0, 8.0, 1.0, 3.0, cot_theta=30.0)
    V = study_volume(2.0, 8.0, 1.0, 1 / 3, 1 / 30)
    assert res.extras["V"] == pytest.approx(V, rel=1e-12)
    assert res.q == pytest.approx(V / 8.0, rel=1e-12)
    assert res.unit == "m3/s/m"
    # Froude similarity: lengths x lam, times x sqrt(lam): V x lam^2, q x lam^1.5
    lam = 0.05
    small = yamamoto_horikawa1992(2.0 * lam, 8.0 * math.sqrt(lam), lam, 3.0, cot_theta=30.0)
    assert small.extras["V"] == pytest.approx(V * lam**2, rel=1e-12)
    assert small.q == pytest.approx(res.q * lam**1.5, rel=1e-12)
    assert small.groups["X/R"] == pytest.approx(res.groups["X/R"], rel=1e-12)


def test_yh_zero_above_runup_and_flat_foreshore_note() -> None:
    res = yamamoto_horikawa1992(2.0, 8.0, np.array([1.0, 3.0, 4.0]), 3.0)
    assert res.q[0] > 0 and res.q[2] == 0 and res.branch[2] == "none: Rc >= R"
    assert any("Flat foreshore" in n for n in res.notes)
    given = yamamoto_horikawa1992(2.0, 8.0, 1.0, 3.0, R=2.0)
    assert given.extras["R"] == 2.0


def test_yh_validity_range_of_the_kc2_fit() -> None:
    with pytest.warns(ValidityWarning, match="tan_alpha"):
        yamamoto_horikawa1992_runup(2.0, 8.0, 10.0)
    with pytest.warns(ValidityWarning, match="tan_alpha"):
        yamamoto_horikawa1992(2.0, 8.0, 1.0, 1.5)


def test_equivalent_slope_of_a_plane_is_the_plane() -> None:
    x = np.array([-100.0, 100.0])
    z = x / 4.0
    assert equivalent_slope(x, z, R=2.0, h_b=3.0) == pytest.approx(0.25, rel=1e-12)
    with pytest.raises(ValueError, match="never reaches"):
        equivalent_slope(x, np.minimum(z, 1.0), R=2.0, h_b=3.0)


def test_equivalent_slope_iteration_on_plane_and_composite_profile() -> None:
    x = np.array([-100.0, 100.0])
    plane = yamamoto_horikawa1992_runup_profile(2.0, 8.0, x, x / 4.0, h_b=2.5)
    assert plane.R == pytest.approx(yamamoto_horikawa1992_runup(2.0, 8.0, 4.0).R, rel=1e-9)
    # a 1:5 toe below a 1:3 upper slope: the equivalent slope lies between the two
    xc = np.array([-50.0, -5.0, 40.0])
    zc = np.array([-10.0, -1.0, 14.0])
    comp = yamamoto_horikawa1992_runup_profile(2.0, 8.0, xc, zc, h_b=3.0)
    assert 0.2 < comp.groups["tan_alpha_eq"] < 1 / 3
    assert comp.R == pytest.approx(
        yamamoto_horikawa1992_runup(2.0, 8.0, 1 / comp.groups["tan_alpha_eq"]).R, rel=1e-8)


def test_sk_linear_and_cosine_vectors() -> None:
    coef = ShiigaiKonoCoefficients(m=0.6, k=1.0, name="test", provenance="empirical.md §8")
    lin = shiigai_kono1970(2.0, 8.0, 1.0, coefficients=coef, history="linear", tau=4.0)
    assert lin.extras["V"] == pytest.approx(1.417, rel=1e-3)
    closed = 4 / 15 * 0.6 * math.sqrt(2 * G) * 4.0 * 2.0**1.5 * 0.5**2.5
    assert lin.extras["V"] == pytest.approx(closed, rel=1e-13)
    cos = shiigai_kono1970(2.0, 8.0, 1.0, coefficients=coef)
    assert cos.extras["V"] == pytest.approx(2.717, rel=1e-3)
    assert cos.q == pytest.approx(cos.extras["V"] / 8.0)
    tri = shiigai_kono1970(2.0, 8.0, 1.0, coefficients=coef, history="triangle", tau=4.0)
    assert tri.extras["V"] == pytest.approx(2 * lin.extras["V"], rel=1e-13)


def test_sk_quadrature_matches_closed_form_and_user_history() -> None:
    r = np.linspace(0.0, 0.95, 12)
    # linear fall written as a function on [0, T] with T = tau: same as the closed form
    user = weir_integral(r, 4.0, lambda t: 1.0 - t / 4.0)
    np.testing.assert_allclose(user, weir_integral(r, 4.0, "linear", tau=4.0), rtol=1e-6)
    cos_user = weir_integral(r, 8.0, lambda t: np.cos(2 * np.pi * (t - 4.0) / 8.0))
    np.testing.assert_allclose(cos_user, weir_integral(r, 8.0, "cosine"), rtol=1e-5)


def test_sk_zero_above_peak_and_required_coefficients() -> None:
    coef = ShiigaiKonoCoefficients(m=0.6, k=1.2)
    res = shiigai_kono1970(2.0, 8.0, np.array([2.0, 2.4, 3.0]), coefficients=coef)
    assert res.q[0] > 0 and res.q[1] == 0 and res.q[2] == 0
    assert res.branch[2] == "none: Rc >= z_m"
    with pytest.raises(TypeError):
        shiigai_kono1970(2.0, 8.0, 1.0)  # type: ignore[call-arg]
    with pytest.raises(ValueError, match="m "):
        ShiigaiKonoCoefficients(m=0.0, k=1.0)
    with pytest.raises(ValueError, match="tau"):
        shiigai_kono1970(2.0, 8.0, 1.0, coefficients=coef, history="linear")
    with pytest.warns(ValidityWarning, match="longer than the wave period"):
        shiigai_kono1970(2.0, 8.0, 1.0, coefficients=coef, history="triangle", tau=5.0)


def test_coefficient_sets_are_frozen() -> None:
    with pytest.raises(AttributeError):
        YH1992_STUDY.runup_coef = 0.5  # type: ignore[misc]

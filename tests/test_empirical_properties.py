"""Property tests of overtop.empirical (hypothesis): discharge never increases with freeboard,
the two written forms of Van der Meer & Janssen agree, and every method is dimensionally
consistent (Froude similarity)."""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable

import numpy as np
import pytest
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st
from overtop import empirical as emp

G = 9.81
SK = emp.ShiigaiKonoCoefficients(m=0.6, k=1.3, name="test")

heights = st.floats(0.2, 5.0)
steepness = st.floats(0.002, 0.065)
lengths = st.floats(0.05, 2.0)  # relative freeboard scale


def period(H: float, s: float) -> float:
    return math.sqrt(2 * math.pi * H / (G * s))


# name -> (function(H, T, Rc, cot, h) -> q, cot range, allows Rc <= 0)
Method = Callable[[float, float, np.ndarray, float, float], np.ndarray]
METHODS: dict[str, tuple[Method, tuple[float, float]]] = {
    "Owen1980": (lambda H, T, rc, c, h: emp.owen1980(H, T, rc, c).q, (1.0, 5.0)),
    "Besley1999": (lambda H, T, rc, c, h: emp.owen1980(H, T, rc, c, coefficients="Besley1999").q,
                   (1.0, 5.0)),
    "VdMJ-mean-switch": (lambda H, T, rc, c, h: emp.vandermeer_janssen1995(H, T, rc, c).q,
                         (1.0, 8.0)),
    "VdMJ-design-min": (lambda H, T, rc, c, h: emp.vandermeer_janssen1995(
        H, T, rc, c, coefficients="VdMJ1995-design", regime="min").q, (1.0, 8.0)),
    "HedgesReis-C(xi)": (lambda H, T, rc, c, h: emp.hedges_reis1998(
        H, rc, coefficients=emp.HR_OWEC_SCRIPT, Tp=T, cot_alpha=c).q, (1.5, 8.0)),
    "TAW2002-mean": (lambda H, T, rc, c, h: emp.taw2002(H, T, rc, c).q, (1.0, 8.0)),
    "TAW2002-design": (lambda H, T, rc, c, h: emp.taw2002(H, T, rc, c,
                                                         coefficients="TAW2002-design").q,
                       (1.0, 8.0)),
    "EurOtop2007-det": (lambda H, T, rc, c, h: emp.taw2002(H, T, rc, c,
                                                          coefficients="EurOtop2007-det").q,
                        (1.0, 8.0)),
    "EurOtop2018-mean": (lambda H, T, rc, c, h: emp.eurotop2018(H, T, rc, c).q, (0.2, 8.0)),
    "EurOtop2018-design": (lambda H, T, rc, c, h: emp.eurotop2018(
        H, T, rc, c, coefficients="EurOtop2018-design").q, (0.2, 8.0)),
    "EurOtop2018-vertical": (lambda H, T, rc, c, h: emp.eurotop2018_vertical(H, T, rc, h).q,
                             (0.0, 0.0)),
    "EurOtop2007-vertical": (lambda H, T, rc, c, h: emp.eurotop2007_vertical(H, T, rc, h).q,
                             (0.0, 0.0)),
    "YamamotoHorikawa": (lambda H, T, rc, c, h: emp.yamamoto_horikawa1992(H, T, rc, c).q,
                         (2.0, 6.0)),
    "ShiigaiKono": (lambda H, T, rc, c, h: shiigai_kono(H, T, rc), (1.0, 1.0)),
    "PeregrineWilliams": (lambda H, T, rc, c, h: emp.peregrine_williams2001_volume(H, rc, c).V,
                          (5.0, 20.0)),
}


def shiigai_kono(H: float, T: float, rc: np.ndarray) -> np.ndarray:
    return emp.shiigai_kono1970(H, T, rc, coefficients=SK).q


def quiet(f: Callable[[], np.ndarray]) -> np.ndarray:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", emp.ValidityWarning)
        return np.asarray(f(), dtype=float)


@pytest.mark.parametrize("name", sorted(METHODS))
@settings(max_examples=60, deadline=None)
@given(H=heights, s=steepness, u=st.floats(0.0, 1.0), hr=st.floats(0.3, 6.0), top=lengths)
def test_discharge_decreases_with_freeboard(name: str, H: float, s: float, u: float, hr: float,
                                            top: float) -> None:
    f, (lo, hi) = METHODS[name]
    cot = lo + u * (hi - lo)
    T = period(H, s)
    rc = np.linspace(1e-3, 3.0 * top, 40) * H
    q = quiet(lambda: f(H, T, rc, cot, hr * H))
    assert np.all(np.isfinite(q)) and np.all(q >= 0)
    assert np.all(np.diff(q) <= 1e-12 * q[:-1] + 1e-300), (name, q)


@pytest.mark.parametrize(("name", "cot_max"), [("TAW2002-mean", 8.0), ("EurOtop2007-det", 8.0),
                                             ("EurOtop2018-mean", 5.4),
                                             ("EurOtop2018-design", 4.2)])
@settings(max_examples=60, deadline=None)
@given(H=heights, s=steepness, u=st.floats(0.0, 1.0))
def test_discharge_decreases_with_freeboard_at_and_below_zero(name: str, cot_max: float,
                                                              H: float, s: float,
                                                              u: float) -> None:
    # zero/negative-freeboard branches; for EurOtop 2018 also across Rc = 0, which holds for
    # slopes up to 1:5.45 (mean) and 1:4.27 (design): on gentler slopes the breaking formula at
    # Rc -> 0+ exceeds the zero-freeboard value (the two were fitted separately). TAW's
    # exponential at Rc -> 0+ lies above Q(0) on every slope, so only Rc <= 0 is tested there.
    f, _ = METHODS[name]
    cot = 0.5 + u * (cot_max - 0.5)
    if name.startswith("EurOtop2018"):
        rc = np.concatenate([np.linspace(-2.0, 0.0, 41), np.linspace(1e-6, 2.0, 40)]) * H
    else:
        rc = np.linspace(-2.0, 0.0, 41) * H
    q = quiet(lambda: f(H, period(H, s), rc, cot, 10 * H))
    assert np.all(np.diff(q) <= 1e-12 * q[:-1]), q


@settings(max_examples=200, deadline=None)
@given(H=heights, s=steepness, rc=st.floats(-3.0, 8.0), cot=st.floats(0.5, 10.0),
       gb=st.floats(0.6, 1.0), gh=st.floats(0.5, 1.0), gf=st.floats(0.4, 1.0),
       gbeta=st.floats(0.7, 1.0), design=st.booleans(), regime=st.sampled_from(["switch", "min"]))
@example(H=0.2, s=0.029296875, rc=3.5625, cot=9.0, gb=1.0, gh=0.5, gf=0.4921875, gbeta=0.71875,
         design=True, regime="switch")  # q underflows to a subnormal (found by hypothesis)
def test_vdmj_two_written_forms_agree(H, s, rc, cot, gb, gh, gf, gbeta, design, regime) -> None:
    kw = dict(gamma_b=gb, gamma_h=gh, gamma_f=gf, gamma_beta=gbeta, regime=regime,
              coefficients="VdMJ1995-design" if design else "VdMJ1995-mean")
    T = period(H, s)
    a = quiet(lambda: emp.vandermeer_janssen1995(H, T, rc, cot, form="steepness", **kw).q)
    b = quiet(lambda: emp.vandermeer_janssen1995(H, T, rc, cot, form="iribarren", **kw).q)
    # Relative agreement means something only for normal floats: a discharge that underflows
    # below the smallest normal (~2.2e-308 m3/s/m, e.g. H = 0.2 m, Rc = 3.6 m) keeps a few
    # significant digits, and the two forms' last one may differ there (7.30036e-319 against
    # 7.3003e-319, one subnormal step).
    assert a == pytest.approx(b, rel=1e-12, abs=np.finfo(float).tiny)


@pytest.mark.parametrize("name", sorted(METHODS))
@settings(max_examples=30, deadline=None)
@given(H=heights, s=steepness, u=st.floats(0.0, 1.0), hr=st.floats(0.3, 6.0),
       rc=st.floats(0.01, 1.5), lam=st.floats(0.01, 100.0))
def test_froude_similarity(name: str, H: float, s: float, u: float, hr: float, rc: float,
                           lam: float) -> None:
    # lengths x lam and times x sqrt(lam): q x lam^1.5 (a volume per wave x lam^2)
    f, (lo, hi) = METHODS[name]
    cot = lo + u * (hi - lo)
    T = period(H, s)
    base = quiet(lambda: f(H, T, np.array([rc * H]), cot, hr * H))
    scaled = quiet(lambda: f(lam * H, math.sqrt(lam) * T, np.array([lam * rc * H]), cot,
                             lam * hr * H))
    power = 2.0 if name == "PeregrineWilliams" else 1.5
    # Where the crest is at the run-up limit the overtopping is a difference of nearly equal
    # terms that rounds to a value 1e-50 of its scale or so, with no relative accuracy left
    # (e.g. Peregrine-Williams at rc = 0.9999999999999999 H): nothing to compare there.
    assume(base[0] > 1e-12 * H ** power)
    # Exact in exact arithmetic; near zero freeboard some methods subtract nearly equal terms,
    # which costs up to ~1e-6 relative in float64. A dimensional error would be off by lam^k.
    np.testing.assert_allclose(scaled, base * lam**power, rtol=1e-5, atol=1e-300)

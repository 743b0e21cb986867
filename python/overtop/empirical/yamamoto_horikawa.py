"""Yamamoto & Horikawa (1992): run-up of breaking waves and overtopping of a wall on a slope,
**as stated in the reference study** (``shared/reference/seed_study.md`` §5).

The original ICCE paper was not read (``empirical.md`` §7). The study's printed equations are an
OCR-garbled transcription; every coefficient is a named field of
:class:`YamamotoHorikawaCoefficients`, and the dimensional choices made here are stated:

* run-up, the study's combined form:
  R = 0.4·(1 − K)C²·cos²α·(tanα)^0.8·(H0/L0)^(−1/4)·H0, with (1 − K)C² = 3.125·(tanα)^(−0.2)
  for 1/5 <= tanα <= 1/3 (K energy-loss and C bottom-topography coefficients);
* overtopping of a crest Hc = Rc above still water, from the part of the run-up wedge above the
  crest: A = (R − Rc)²·[(X/R) − cotα]/2 with X/R = cot[α − arctan(h_m sinα/R)],
  h_m/H = 0.7·[0.375·π^(−2/3)·(tanα/√(0.8 H/L))^(1/2) + 0.8·(tanα)^0.6], and
  V = C_q·A with C_q = 0.1·(L/H)^(1/3)·(cosθ + cosα)/2 (θ the foreshore slope).

Dimensions: R and h_m are lengths (m); A is an area (m²), i.e. a volume per metre of crest; C_q is
dimensionless, so the study's "q = C_q·A" is the overtopped volume of one wave V (m³/m), and the
mean discharge is q = V/T (m³/s per m). H and L are the deep-water H0 and L0 = gT²/(2π)
throughout (the printed text mixes H, H0, H_s and L, L_s). The study's intermediate steps
(η̄_s, H_b) do not reproduce its combined run-up form; the combined form is used.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .common import (
    OvertoppingResult,
    RunupResult,
    ValidityReport,
    ValidityWarning,
    broadcast,
    check_finite,
    check_inputs,
    check_positive,
    deep_water_wavelength,
    finish,
    labels,
    make_result,
)

METHOD = "Yamamoto & Horikawa (1992)"
CITATION = (
    "Yamamoto, Y. & Horikawa, K. (1992). New methods to evaluate wave run-up height and wave "
    "overtopping rate. Proc. 23rd ICCE, Venice, ASCE, pp. 1734-1747 (as stated in the reference "
    "study, Shahrood University of Technology, 2014)."
)
PROVENANCE = "[R] as stated in the reference study (OCR-garbled transcription; paper not read)"


@dataclass(frozen=True)
class YamamotoHorikawaCoefficients:
    """Every coefficient of the reference study's Yamamoto & Horikawa statement.

    Run-up: R = ``runup_coef``·(1 − K)C²·cos²α·(tanα)^``tan_power``·(H0/L0)^``steepness_power``·H0
    with (1 − K)C² = ``kc2_coef``·(tanα)^``kc2_power`` on ``tan_range``.
    Wedge: h_m/H = ``hm_coef``·[``hm_a``·π^``hm_pi_power``·(tanα/√(``hm_steep``·H/L))^``hm_root``
    + ``hm_b``·(tanα)^``hm_tan_power``]. Discharge coefficient:
    C_q = ``cq_coef``·(L/H)^``cq_power``·(cosθ + cosα)/2.
    """

    name: str = "YH1992-reference-study"
    runup_coef: float = 0.4
    tan_power: float = 0.8
    steepness_power: float = -0.25
    kc2_coef: float = 3.125
    kc2_power: float = -0.2
    tan_range: tuple[float, float] = (1.0 / 5.0, 1.0 / 3.0)
    hm_coef: float = 0.7
    hm_a: float = 0.375
    hm_pi_power: float = -2.0 / 3.0
    hm_steep: float = 0.8
    hm_root: float = 0.5
    hm_b: float = 0.8
    hm_tan_power: float = 0.6
    cq_coef: float = 0.1
    cq_power: float = 1.0 / 3.0
    provenance: str = PROVENANCE


#: The coefficients exactly as the reference study prints them.
YH1992_STUDY = YamamotoHorikawaCoefficients()

_NOTES = (
    "As stated in the reference study; original paper not read (empirical.md section 7).",
    "H = H0 and L = L0 (deep water) used throughout; q = V/T with V = C_q*A the volume per wave.",
)


def _kc2(tan: np.ndarray, coef: YamamotoHorikawaCoefficients, K: Any, C: Any) -> np.ndarray:
    if (K is None) != (C is None):
        raise ValueError("give both K and C, or neither (then (1-K)C^2 = 3.125 tan^-0.2)")
    if K is None:
        return coef.kc2_coef * tan**coef.kc2_power
    k = np.asarray(K, dtype=float)
    c = np.asarray(C, dtype=float)
    check_finite("K", k)
    if np.any((k < 0) | (k >= 1)):
        raise ValueError("K (energy-loss coefficient) must lie in [0, 1)")
    check_positive("C", c)
    return (1.0 - k) * c**2


def _runup(H0: np.ndarray, L0: np.ndarray, tan: np.ndarray, kc2: np.ndarray,
           coef: YamamotoHorikawaCoefficients) -> np.ndarray:
    cos2 = 1.0 / (1.0 + tan**2)
    return (coef.runup_coef * kc2 * cos2 * tan**coef.tan_power
            * (H0 / L0) ** coef.steepness_power * H0)


def yamamoto_horikawa1992_runup(
    H0: ArrayLike,
    T: ArrayLike,
    cot_alpha: ArrayLike,
    *,
    K: ArrayLike | None = None,
    C: ArrayLike | None = None,
    coefficients: YamamotoHorikawaCoefficients = YH1992_STUDY,
) -> RunupResult:
    """Run-up of breaking waves after Yamamoto & Horikawa (1992), as stated in the reference study.

    R = 0.4·(1 − K)C²·cos²α·(tanα)^0.8·(H0/L0)^(−1/4)·H0,
    (1 − K)C² = 3.125·(tanα)^(−0.2) for 1/5 <= tanα <= 1/3 unless K and C are given.

    H0: deep-water wave height (m); T: wave period (s), L0 = gT²/(2π); cot α: the (equivalent)
    slope (see :func:`equivalent_slope` for a composite profile); K, C (-): optional
    energy-loss and bottom-topography coefficients. Returns ``R`` (m) above still water.
    Provenance [R], as stated in the reference study.
    """
    a = broadcast(H0=H0, T=T, cot_alpha=cot_alpha)
    check_inputs(a, heights=("H0",), periods=("T",), slopes=("cot_alpha",))
    report = ValidityReport(f"{METHOD} run-up")
    tan = 1.0 / a["cot_alpha"]
    L0 = deep_water_wavelength(a["T"])
    kc2 = _kc2(tan, coefficients, K, C)
    R = _runup(a["H0"], L0, tan, kc2, coefficients)
    if K is None:
        report.outside("tan_alpha", tan, *coefficients.tan_range,
                       what="the range of (1-K)C^2 = 3.125 tan^-0.2")
    return make_result(
        RunupResult, report, METHOD, coefficients.name, "R", "m", R,
        groups={"R/H0": R / a["H0"], "H0/L0": a["H0"] / L0,
                "(1-K)C^2": np.broadcast_to(kc2, R.shape)},
        branch=labels(R.shape, "breaking waves"), provenance=coefficients.provenance,
        citation=CITATION, notes=_NOTES[:1])


def equivalent_slope(x: ArrayLike, z: ArrayLike, R: float, h_b: float) -> float:
    """Equivalent slope tan α = (R + h_b)²/(2A) of a composite profile (reference study).

    ``x`` (m, increasing landward) and ``z`` (m, relative to still water) describe the profile as
    a polyline. A (m²) is taken as the area between the profile and the level z = R, from the
    breaking point (where the profile is at depth ``h_b``) to the run-up point (where it reaches
    R): the choice for which a plane slope returns its own tan α. The profile must reach z = R.
    """
    xs = np.asarray(x, dtype=float)
    zs = np.asarray(z, dtype=float)
    if xs.ndim != 1 or xs.shape != zs.shape or xs.size < 2:
        raise ValueError("x and z must be 1-D arrays of the same length >= 2")
    check_finite("x", xs, "m")
    check_finite("z", zs, "m")
    if np.any(np.diff(xs) <= 0):
        raise ValueError("x must increase strictly (landward)")
    if not (np.isfinite(R) and R > 0):
        raise ValueError(f"R must be finite and > 0 (m); got {R!r}")
    if not (np.isfinite(h_b) and h_b > 0):
        raise ValueError(f"h_b must be finite and > 0 (m); got {h_b!r}")
    xb = _first_crossing(xs, zs, -h_b, "-h_b (the breaking depth)")
    xr = _first_crossing(xs, zs, R, "R (extend the profile: the run-up is on the untruncated "
                                    "slope)")
    if xr <= xb:
        raise ValueError("the profile reaches z = R before the breaking depth -h_b")
    grid = np.unique(np.concatenate(([xb, xr], xs[(xs > xb) & (xs < xr)])))
    zg = np.interp(grid, xs, zs)
    depth = R - zg
    area = float(np.sum(0.5 * (depth[1:] + depth[:-1]) * np.diff(grid)))
    if area <= 0:
        raise ValueError("the profile lies above z = R between the breaking and run-up points")
    return (R + h_b) ** 2 / (2.0 * area)


def _first_crossing(xs: np.ndarray, zs: np.ndarray, level: float, what: str) -> float:
    above = zs >= level
    if not np.any(above):
        raise ValueError(f"the profile never reaches z = {what}")
    i = int(np.argmax(above))
    if i == 0:
        if level < 0:
            raise ValueError(f"the profile starts above z = {what}; start it deeper")
        return float(xs[0])
    x0, x1, z0, z1 = xs[i - 1], xs[i], zs[i - 1], zs[i]
    return float(x0 + (level - z0) * (x1 - x0) / (z1 - z0))


def yamamoto_horikawa1992_runup_profile(
    H0: float,
    T: float,
    x: ArrayLike,
    z: ArrayLike,
    h_b: float,
    *,
    coefficients: YamamotoHorikawaCoefficients = YH1992_STUDY,
    tol: float = 1e-10,
    max_iter: int = 200,
) -> RunupResult:
    """Run-up on a composite profile: iterate R and the equivalent slope (reference study).

    Starting from the mean slope between depth ``h_b`` and still water, alternate
    R = R(tan α) (:func:`yamamoto_horikawa1992_runup`) and tan α = (R + h_b)²/(2A(R))
    (:func:`equivalent_slope`) until R changes by less than ``tol``·R. Scalar inputs: H0 (m),
    T (s), profile ``x``, ``z`` (m), breaking depth ``h_b`` (m). The result's groups hold the
    converged ``tan_alpha_eq``.
    """
    for name, v in (("H0", H0), ("T", T)):
        if not (np.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be finite and > 0; got {v!r}")
    xs = np.asarray(x, dtype=float)
    zs = np.asarray(z, dtype=float)
    x_b = _first_crossing(xs, zs, -h_b, "-h_b")
    x_0 = _first_crossing(xs, zs, 0.0, "0 (still water)")
    tan = h_b / max(x_0 - x_b, 1e-300)
    L0 = float(deep_water_wavelength(T))
    R = float("nan")
    for _ in range(max_iter):
        kc2 = float(_kc2(np.asarray(tan), coefficients, None, None))
        R_new = float(_runup(np.asarray(H0), np.asarray(L0), np.asarray(tan), np.asarray(kc2),
                             coefficients))
        tan = equivalent_slope(xs, zs, R_new, h_b)
        if abs(R_new - R) <= tol * R_new:
            R = R_new
            break
        R = R_new
    else:
        warnings.warn(f"{METHOD}: equivalent-slope iteration did not converge in {max_iter} "
                      f"steps", ValidityWarning, stacklevel=2)
    result = yamamoto_horikawa1992_runup(H0, T, 1.0 / tan, coefficients=coefficients)
    return replace(result, groups={**result.groups, "tan_alpha_eq": tan},
                   branch="breaking waves, equivalent slope")


def yamamoto_horikawa1992(
    H0: ArrayLike,
    T: ArrayLike,
    Rc: ArrayLike,
    cot_alpha: ArrayLike,
    *,
    cot_theta: ArrayLike = np.inf,
    R: ArrayLike | None = None,
    K: ArrayLike | None = None,
    C: ArrayLike | None = None,
    coefficients: YamamotoHorikawaCoefficients = YH1992_STUDY,
) -> OvertoppingResult:
    """Overtopping of a crest on a slope after Yamamoto & Horikawa (1992), as stated in the
    reference study.

    V = C_q·(R − Rc)²·[(X/R) − cot α]/2 for Rc < R (else 0), q = V/T, with
    X/R = cot[α − arctan(h_m sinα/R)],
    h_m/H0 = 0.7·[0.375·π^(−2/3)·(tanα/√(0.8 H0/L0))^(1/2) + 0.8·(tanα)^0.6],
    C_q = 0.1·(L0/H0)^(1/3)·(cos θ + cos α)/2.

    Parameters
    ----------
    H0:
        Deep-water wave height (m) (regular waves).
    T:
        Wave period (s); L0 = gT²/(2π); q = V/T.
    Rc:
        Crest height above still water (m).
    cot_alpha:
        Structure slope cot α.
    cot_theta:
        Foreshore slope seaward of the structure, cot θ (default ``inf``: a flat foreshore,
        θ = 0, stated in the result's notes).
    R:
        Run-up (m); default :func:`yamamoto_horikawa1992_runup` (with K, C if given).

    Returns
    -------
    OvertoppingResult
        ``q`` (m³/s per m); ``extras["V"]`` the volume per wave (m³/m); groups ``X/R``,
        ``h_m/H0``, ``C_q``, ``R/H0``, ``Rc/R``; branch ``"overtopping"`` or
        ``"none: Rc >= R"``. Provenance [R], as stated in the reference study.
    """
    a = broadcast(H0=H0, T=T, Rc=Rc, cot_alpha=cot_alpha, cot_theta=cot_theta)
    check_inputs(a, heights=("H0",), periods=("T",), levels=("Rc",), slopes=("cot_alpha",))
    if np.any(np.isnan(a["cot_theta"]) | (a["cot_theta"] <= 0)):
        raise ValueError("cot_theta must be > 0 (use inf for a flat foreshore)")
    report = ValidityReport(METHOD)
    tan = 1.0 / a["cot_alpha"]
    alpha = np.arctan(tan)
    theta = np.arctan(1.0 / a["cot_theta"])
    H, L = a["H0"], deep_water_wavelength(a["T"])
    if R is None:
        kc2 = _kc2(tan, coefficients, K, C)
        run = _runup(H, L, tan, kc2, coefficients)
        if K is None:
            report.outside("tan_alpha", tan, *coefficients.tan_range,
                           what="the range of (1-K)C^2 = 3.125 tan^-0.2")
    else:
        run = np.broadcast_to(np.asarray(R, dtype=float), H.shape).copy()
        check_positive("R", run, "m")
    c = coefficients
    hm_over_h = c.hm_coef * (c.hm_a * np.pi**c.hm_pi_power
                             * (tan / np.sqrt(c.hm_steep * H / L)) ** c.hm_root
                             + c.hm_b * tan**c.hm_tan_power)
    delta = np.arctan(hm_over_h * H * np.sin(alpha) / run)
    if np.any(delta >= alpha):
        raise ValueError("the run-up wedge is degenerate (arctan(h_m sin(alpha)/R) >= alpha): "
                         "R is too small for this wave and slope")
    x_over_r = 1.0 / np.tan(alpha - delta)
    cq = c.cq_coef * (L / H) ** c.cq_power * (np.cos(theta) + np.cos(alpha)) / 2.0
    over = a["Rc"] < run
    area = np.where(over, (run - a["Rc"]) ** 2 * (x_over_r - a["cot_alpha"]) / 2.0, 0.0)
    V = cq * area
    q = V / a["T"]
    report.when(a["Rc"] < 0, "a crest below still water is outside the method")
    branch = labels(q.shape, "overtopping")
    branch[~over] = "none: Rc >= R"
    notes = _NOTES
    if np.any(np.isinf(a["cot_theta"])) and np.ndim(cot_theta) == 0:
        notes = notes + ("Flat foreshore (theta = 0) assumed in C_q.",)
    return make_result(
        OvertoppingResult, report, METHOD, c.name, "q", "m3/s/m", q,
        groups={"X/R": x_over_r, "h_m/H0": hm_over_h, "C_q": cq, "R/H0": run / H,
                "Rc/R": a["Rc"] / run},
        branch=branch, provenance=c.provenance, citation=CITATION, notes=notes,
        extras={"V": finish(V), "R": finish(run)})

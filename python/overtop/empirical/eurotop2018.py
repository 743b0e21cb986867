"""EurOtop (2018, 2nd edition): smooth slopes (eqs 5.10–5.13), zero and negative freeboard, steep
slopes (5.18), run-up (5.1–5.5) and plain vertical walls (7.1, 7.5 and the impulsive pair).

Mean value approach (5.10/5.11), with Q = q/√(g Hm0³) and ξ = ξ_m-1,0:

* Q = (0.023/√tanα)·γb·ξ·exp[−(2.7·Rc/(ξ Hm0 γb γf γβ γv))^1.3]
* with a maximum Q = 0.09·exp[−(1.5·Rc/(Hm0 γf γβ γ*))^1.3].

Design and assessment (5.12/5.13): 0.026, 2.5, 0.1035, 1.35 (mean ± 1σ). [V] (Deltares
toolbox, a USACE-derived script, the ``breakwater`` package and continuity checks).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from .common import (
    OvertoppingResult,
    RunupLaw,
    RunupResult,
    ValidityReport,
    ZeroFreeboard,
    broadcast,
    check_inputs,
    check_nonnegative,
    check_positive,
    deep_water_wavelength,
    dimensionless_discharge_scale,
    iribarren,
    labels,
    make_result,
    resolve_set,
    taw_type_runup,
    wave_steepness,
    with_low_freeboard,
)

METHOD = "EurOtop (2018)"
CITATION = (
    "EurOtop (2018). Van der Meer, J.W., Allsop, N.W.H., Bruce, T., De Rouck, J., Kortenhaus, A., "
    "Pullen, T., Schüttrumpf, H., Troch, P. & Zanuttigh, B. Manual on wave overtopping of sea "
    "defences and related structures, 2nd ed., www.overtopping-manual.com (errata Nov 2019)."
)


@dataclass(frozen=True)
class VerticalWall2018:
    """EurOtop (2018) plain vertical wall coefficients.

    ``a, b``: 7.1 (no foreshore influence); ``ni_a, ni_b``: 7.5 (non-impulsive with foreshore);
    ``imp_a`` (Rc/Hm0 < ``imp_switch``, exponent ``imp_b``) and ``imp_high`` (above, times
    (Rc/Hm0)^−3): impulsive; ``criterion``: h²/(Hm0 L_m-1,0) below which waves are impulsive;
    ``deep``: h/Hm0 above which the foreshore has no influence.
    """

    a: float
    b: float
    ni_a: float
    ni_b: float
    imp_a: float
    imp_high: float
    imp_b: float = 2.2
    imp_switch: float = 1.35
    criterion: float = 0.23
    deep: float = 4.0


@dataclass(frozen=True)
class EurOtop2018Coefficients:
    """One EurOtop (2018) coefficient set: slopes, zero freeboard, run-up, vertical walls."""

    name: str
    a_b: float
    c_b: float
    a_n: float
    c_n: float
    runup: RunupLaw
    vertical: VerticalWall2018
    provenance: str
    power: float = 1.3
    zero: ZeroFreeboard = field(default_factory=ZeroFreeboard)
    notes: tuple[str, ...] = ()


_VERTICAL_MEAN = VerticalWall2018(a=0.047, b=2.35, ni_a=0.05, ni_b=2.78, imp_a=0.011,
                                  imp_high=0.0014)
# design = mean ± 1σ: σ(0.047) = 0.007, σ(2.35) = 0.23 [V]; σ(0.05) = 0.012, σ(2.78) = 0.17,
# σ(0.011) = 0.0045, σ(0.0014) = 0.0006 applied the same way (derived, [M]).
_VERTICAL_DESIGN = VerticalWall2018(a=0.054, b=2.12, ni_a=0.062, ni_b=2.61, imp_a=0.0155,
                                    imp_high=0.0020)
_DESIGN_NOTES = (
    "Design sets for 7.5 and the impulsive formulas are mean + 1 sigma of the published sigmas "
    "(derived, not quoted).",
    "Steep-slope formula 5.18 and zero freeboard: no design version in the reference; the mean "
    "formula is used.",
)

#: Mean value approach: 5.10/5.11, run-up 5.1/5.2 (1.65; max 1.0·(4.0 − 1.5/√(γb ξ))),
#: vertical walls 7.1, 7.5 and the impulsive pair.
EUROTOP2018_MEAN = EurOtop2018Coefficients(
    name="EurOtop2018-mean", a_b=0.023, c_b=2.7, a_n=0.09, c_n=1.5,
    runup=RunupLaw(a=1.65, pref=1.0, c0=4.0, c1=1.5, sqrt_gamma_b=True),
    vertical=_VERTICAL_MEAN,
    provenance="[V] EurOtop (2018) mean value approach",
)
#: Design and assessment approach: 5.12/5.13, run-up 5.4/5.5 with the printed 4.0
#: (max 1.07·(4.0 − 1.5/√(γb ξ))). Flag 4: unresolved against the Nov-2019 errata.
EUROTOP2018_DESIGN = EurOtop2018Coefficients(
    name="EurOtop2018-design", a_b=0.026, c_b=2.5, a_n=0.1035, c_n=1.35,
    runup=RunupLaw(a=1.75, pref=1.07, c0=4.0, c1=1.5, sqrt_gamma_b=True),
    vertical=_VERTICAL_DESIGN,
    provenance="[V] EurOtop (2018) design and assessment approach; run-up maximum 4.0 form "
    "(Flag 4, unresolved)",
    notes=_DESIGN_NOTES + ("Flag 4: design run-up maximum 1.07*(4.0 - 1.5/sqrt(gamma_b*xi)); the "
                           "Deltares toolbox uses 4.3 citing the Nov-2019 errata.",),
)
#: As :data:`EUROTOP2018_DESIGN` but with the run-up maximum 1.07·(4.3 − 1.5/√ξ) used by the
#: Deltares toolbox, citing the Nov-2019 errata (not read; Flag 4).
EUROTOP2018_DESIGN_ERRATA2019 = replace(
    EUROTOP2018_DESIGN,
    name="EurOtop2018-design-errata2019",
    runup=RunupLaw(a=1.75, pref=1.07, c0=4.3, c1=1.5, sqrt_gamma_b=False),
    provenance="[V] EurOtop (2018) design; run-up maximum 4.3 form as in the Deltares toolbox "
    "(Flag 4, errata not read)",
    notes=_DESIGN_NOTES + ("Flag 4: run-up maximum 1.07*(4.3 - 1.5/sqrt(xi)) per the Deltares "
                           "toolbox reading of the Nov-2019 errata; unresolved.",),
)

EUROTOP2018_SETS: dict[str, EurOtop2018Coefficients] = {
    s.name: s for s in (EUROTOP2018_MEAN, EUROTOP2018_DESIGN, EUROTOP2018_DESIGN_ERRATA2019)
}


def steep_slope_coefficients(cot_alpha: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """(a, b) of EurOtop (2018) eq. 5.18 for steep slopes, 0 <= cot α <= 2.

    a = 0.09 − 0.01·(2 − cot α)^2.1, b = min(1.5 + 0.42·(2 − cot α)^1.5, 2.35).
    At cot α = 2 they are the 5.11 maximum (0.09, 1.5); at cot α = 0, 0.0471 and 2.35, the
    vertical wall 7.1 (0.047, 2.35).
    """
    cot = np.asarray(cot_alpha, dtype=float)
    d = np.clip(2.0 - cot, 0.0, None)
    return 0.09 - 0.01 * d**2.1, np.minimum(1.5 + 0.42 * d**1.5, 2.35)


def _power_exp(c: float, x: np.ndarray, power: float) -> np.ndarray:
    """exp[−(c·x)^power] for x >= 0."""
    return np.exp(-((c * np.maximum(x, 0.0)) ** power))


def eurotop2018(
    Hm0: ArrayLike,
    Tm10: ArrayLike,
    Rc: ArrayLike,
    cot_alpha: ArrayLike,
    *,
    gamma_b: ArrayLike = 1.0,
    gamma_f: ArrayLike = 1.0,
    gamma_beta: ArrayLike = 1.0,
    gamma_v: ArrayLike = 1.0,
    gamma_star: ArrayLike = 1.0,
    coefficients: EurOtop2018Coefficients | str = EUROTOP2018_MEAN,
) -> OvertoppingResult:
    """Mean overtopping discharge of a sloping structure after EurOtop (2018).

    * Rc > 0, cot α >= 2 (5.10/5.11 mean, 5.12/5.13 design): Q = min(Q_b, Q_max) with
      Q_b = (0.023/√tanα)·γb·ξ·exp[−(2.7 Rc/(ξ Hm0 γb γf γβ γv))^1.3],
      Q_max = 0.09·exp[−(1.5 Rc/(Hm0 γf γβ γ*))^1.3].
    * Rc > 0, cot α < 2 (5.18): Q = a·exp[−(b Rc/(Hm0 γf γβ))^1.3], see
      :func:`steep_slope_coefficients`.
    * Rc = 0: Q = 0.0537 ξ (ξ < 2), 0.136 − 0.226/ξ³ (ξ >= 2);
      Rc < 0: q = 0.54·√(g|Rc|³) + q(Rc = 0). Influence factors are not applied there.

    Q = q/√(g Hm0³), ξ = ξ_m-1,0 from Hm0 (m) and Tm10 = Tm-1,0 (s) at the toe (incident);
    Rc (m); cot α (1:3 is 3, > 0: vertical walls are :func:`eurotop2018_vertical`).
    γb, γf, γβ (smooth: 1 − 0.0033|β|), γv (wall on the slope) and γ* (storm wall/promenade, only
    in the maximum), all (-).

    Returns an :class:`OvertoppingResult`: ``q`` (m³/s per m); groups ``Q``, ``Q_b``, ``Q_max``,
    ``xi``, ``s``, ``Rc/Hm0``; branch ``"breaking"``, ``"maximum"``, ``"steep slope (5.18)"``,
    ``"zero freeboard"`` or ``"negative freeboard"``.

    Validity: ξ up to about 5 (very shallow foreshores not implemented), each γ in 0.4–1. Note
    that Q_b at Rc → 0⁺ exceeds the zero-freeboard value for cot α > 5.45 (mean) or > 4.27
    (design), so q is not monotonic across Rc = 0 on gentle slopes (the formula families were
    fitted separately; there is no design version of the zero-freeboard formula).
    Provenance [V].
    """
    coef: EurOtop2018Coefficients = resolve_set(coefficients, EUROTOP2018_SETS, "EurOtop 2018")
    a = broadcast(Hm0=Hm0, Tm10=Tm10, Rc=Rc, cot_alpha=cot_alpha, gamma_b=gamma_b,
                  gamma_f=gamma_f, gamma_beta=gamma_beta, gamma_v=gamma_v, gamma_star=gamma_star)
    factors = ("gamma_b", "gamma_f", "gamma_beta", "gamma_v", "gamma_star")
    report = ValidityReport(f"{METHOD} [{coef.name}]")
    check_inputs(a, report, heights=("Hm0",), periods=("Tm10",), levels=("Rc",),
                 slopes=("cot_alpha",), factors=factors)
    Hm, rc, cot = a["Hm0"], a["Rc"], a["cot_alpha"]
    gb, gf, gbeta, gv, gs = (a[k] for k in factors)
    s = wave_steepness(Hm, a["Tm10"])
    xi = iribarren(cot, Hm, a["Tm10"])
    x = rc / Hm

    q_b = coef.a_b / np.sqrt(1.0 / cot) * gb * xi * _power_exp(
        coef.c_b, x / (xi * gb * gf * gbeta * gv), coef.power)
    q_max = coef.a_n * _power_exp(coef.c_n, x / (gf * gbeta * gs), coef.power)
    a_st, b_st = steep_slope_coefficients(cot)
    q_steep = a_st * _power_exp(1.0, b_st * x / (gf * gbeta), coef.power)

    steep = cot < 2.0
    big_q = np.where(steep, q_steep, np.minimum(q_b, q_max))
    branch = labels(big_q.shape, "maximum")
    branch[q_b < q_max] = "breaking"
    branch[steep] = "steep slope (5.18)"

    q, big_q = with_low_freeboard(big_q, xi, Hm, rc, coef.zero, branch, report,
                                  (gb, gf, gbeta, gv, gs))
    report.outside("xi_m-1,0", xi[~steep], None, 5.0,
                   what="the range of 5.10/5.11 (very shallow foreshores not implemented)")
    report.when(steep & (gv != 1), "gamma_v is not part of the steep-slope formula 5.18")
    return make_result(
        OvertoppingResult, report, METHOD, coef.name, "q", "m3/s/m", q,
        groups={"Q": big_q, "Q_b": q_b, "Q_max": q_max, "xi": xi, "s": s,
                "Rc/Hm0": x},
        branch=branch, provenance=coef.provenance, citation=CITATION, notes=coef.notes)


def eurotop2018_steep_slope(
    Hm0: ArrayLike,
    Rc: ArrayLike,
    cot_alpha: ArrayLike,
    *,
    gamma_f: ArrayLike = 1.0,
    gamma_beta: ArrayLike = 1.0,
) -> OvertoppingResult:
    """EurOtop (2018) eq. 5.18 for steep slopes, 0 <= cot α <= 2 (cot α = 0 is a vertical wall).

    q/√(gHm0³) = a·exp[−(b·Rc/(Hm0 γf γβ))^1.3], a = 0.09 − 0.01(2 − cot α)^2.1,
    b = min(1.5 + 0.42(2 − cot α)^1.5, 2.35). Hm0 (m), Rc >= 0 (m). It meets 5.11 at cot α = 2
    and 7.1 at cot α = 0. Provenance [V] (consistency checks; labelled 5.18 in a USACE script).
    """
    a = broadcast(Hm0=Hm0, Rc=Rc, cot_alpha=cot_alpha, gamma_f=gamma_f, gamma_beta=gamma_beta)
    report = ValidityReport(f"{METHOD} steep slope (5.18)")
    check_inputs(a, report, heights=("Hm0",), slopes=("cot_alpha",), allow_vertical=True,
                 factors=("gamma_f", "gamma_beta"))
    check_nonnegative("Rc", a["Rc"], "m")
    report.outside("cot_alpha", a["cot_alpha"], 0.0, 2.0, what="the steep-slope range")
    a_st, b_st = steep_slope_coefficients(a["cot_alpha"])
    big_q = a_st * _power_exp(1.0, b_st * a["Rc"] / (a["Hm0"] * a["gamma_f"] * a["gamma_beta"]),
                              1.3)
    return make_result(
        OvertoppingResult, report, METHOD, "EurOtop2018-mean", "q", "m3/s/m",
        big_q * dimensionless_discharge_scale(a["Hm0"]),
        groups={"Q": big_q, "a": a_st, "b": b_st, "Rc/Hm0": a["Rc"] / a["Hm0"]},
        branch=labels(big_q.shape, "steep slope (5.18)"), provenance="[V] EurOtop (2018) eq. 5.18",
        citation=CITATION)


def eurotop2018_runup(
    Hm0: ArrayLike,
    Tm10: ArrayLike,
    cot_alpha: ArrayLike,
    *,
    gamma_b: ArrayLike = 1.0,
    gamma_f: ArrayLike = 1.0,
    gamma_beta: ArrayLike = 1.0,
    coefficients: EurOtop2018Coefficients | str = EUROTOP2018_MEAN,
) -> RunupResult:
    """2 % run-up Ru2% of a smooth slope after EurOtop (2018) eqs 5.1/5.2 and 5.4/5.5.

    Mean: Ru2%/Hm0 = 1.65·γb γf γβ·ξ, maximum 1.0·γf,surging·γβ·(4.0 − 1.5/√(γb ξ)).
    Design: 1.75 and 1.07·γf,surging·γβ·(4.0 − 1.5/√(γb ξ)) (:data:`EUROTOP2018_DESIGN`) or
    1.07·(4.3 − 1.5/√ξ) (:data:`EUROTOP2018_DESIGN_ERRATA2019`, Deltares; Flag 4, unresolved).
    ξ = ξ_m-1,0 from Hm0 (m), Tm10 = Tm-1,0 (s); γβ for run-up is 1 − 0.0022|β|. Returns
    ``R`` = Ru2% (m) above still water. Validity: 0.5 <= γb ξ <= 10, 1 <= cot α <= 7.
    Provenance [V] (Deltares test value 7.111 m for the errata form).
    """
    coef: EurOtop2018Coefficients = resolve_set(coefficients, EUROTOP2018_SETS, "EurOtop 2018")
    return taw_type_runup(
        METHOD, coef.name, coef.runup, Hm0=Hm0, Tm10=Tm10, cot_alpha=cot_alpha, gamma_b=gamma_b,
        gamma_f=gamma_f, gamma_beta=gamma_beta, provenance=coef.provenance, citation=CITATION,
        notes=tuple(n for n in coef.notes if n.startswith("Flag 4")))


VerticalRegime = Literal["auto", "deep", "non-impulsive", "impulsive"]


def eurotop2018_vertical(
    Hm0: ArrayLike,
    Tm10: ArrayLike,
    Rc: ArrayLike,
    h: ArrayLike | None = None,
    *,
    gamma_beta: ArrayLike = 1.0,
    coefficients: EurOtop2018Coefficients | str = EUROTOP2018_MEAN,
    regime: VerticalRegime = "auto",
) -> OvertoppingResult:
    """Mean overtopping of a plain vertical wall after EurOtop (2018) chapter 7.

    * No foreshore influence (h/Hm0 > 4, or ``h`` not given), 7.1:
      Q = 0.047·exp[−(2.35·Rc/(Hm0 γβ))^1.3] (design 0.054, 2.12).
    * Foreshore influence, non-impulsive (h²/(Hm0 L_m-1,0) >= 0.23), 7.5:
      Q = 0.05·exp(−2.78·Rc/Hm0).
    * Impulsive (h²/(Hm0 L_m-1,0) < 0.23): Q = 0.011·(Hm0/(h s_m-1,0))^0.5·exp(−2.2 Rc/Hm0) for
      Rc/Hm0 < 1.35, and Q = 0.0014·(Hm0/(h s_m-1,0))^0.5·(Rc/Hm0)^−3 above; the two meet at
      1.35.

    Q = q/√(g Hm0³); Hm0 (m), Tm10 = Tm-1,0 (s), Rc >= 0 (m), h the depth at the wall toe (m).
    γβ is applied in 7.1 only. ``regime`` forces a branch (``"deep"``, ``"non-impulsive"``,
    ``"impulsive"``; the last two need ``h``). Composite walls (a wall on a mound) are not
    implemented. Provenance [V] (7.1, criteria, continuity); design 7.5/impulsive sets derived
    from the published σ. Flag 6: EurOtop 2007 used h* instead.
    """
    coef: EurOtop2018Coefficients = resolve_set(coefficients, EUROTOP2018_SETS, "EurOtop 2018")
    if regime not in ("auto", "deep", "non-impulsive", "impulsive"):
        raise ValueError(f"regime must be 'auto', 'deep', 'non-impulsive' or 'impulsive'; got "
                         f"{regime!r}")
    if h is None and regime in ("non-impulsive", "impulsive"):
        raise ValueError(f"h (water depth at the wall, m) is needed for regime={regime!r}")
    vw = coef.vertical
    a = broadcast(Hm0=Hm0, Tm10=Tm10, Rc=Rc, gamma_beta=gamma_beta,
                  h=np.inf if h is None else h)
    report = ValidityReport(f"{METHOD} vertical wall [{coef.name}]")
    check_inputs(a, report, heights=("Hm0",), periods=("Tm10",), factors=("gamma_beta",))
    check_nonnegative("Rc", a["Rc"], "m")
    if h is not None:
        check_positive("h", a["h"], "m")
    Hm, rc, d = a["Hm0"], a["Rc"], a["h"]
    x = rc / Hm
    s = wave_steepness(Hm, a["Tm10"])
    crit = np.where(np.isfinite(d), d**2 / (Hm * deep_water_wavelength(a["Tm10"])), np.inf)
    with np.errstate(divide="ignore"):
        shallowness = np.sqrt(Hm / (d * s))
        high = vw.imp_high * shallowness * np.where(x > 0, x, np.inf) ** -3.0
    q_deep = vw.a * _power_exp(vw.b, x / a["gamma_beta"], 1.3)
    q_ni = vw.ni_a * np.exp(-vw.ni_b * x)
    q_imp = np.where(x < vw.imp_switch, vw.imp_a * shallowness * np.exp(-vw.imp_b * x), high)

    if regime == "auto":
        deep = ~(d / Hm <= vw.deep)
        impulsive = ~deep & (crit < vw.criterion)
    else:
        deep = np.full(x.shape, regime == "deep")
        impulsive = np.full(x.shape, regime == "impulsive")
    big_q = np.where(deep, q_deep, np.where(impulsive, q_imp, q_ni))
    branch = labels(x.shape, "foreshore, non-impulsive (7.5)")
    branch[impulsive & (x < vw.imp_switch)] = "impulsive, Rc/Hm0 < 1.35"
    branch[impulsive & (x >= vw.imp_switch)] = "impulsive, Rc/Hm0 >= 1.35"
    branch[deep] = "no foreshore influence (7.1)"

    report.when(~deep & (a["gamma_beta"] != 1), "gamma_beta is applied in 7.1 only")
    groups: dict[str, ArrayLike] = {"Q": big_q, "Rc/Hm0": x, "s": s}
    if h is not None:
        groups.update({"h/Hm0": d / Hm, "h^2/(Hm0*L)": crit})
    notes = ("h not given: no foreshore influence assumed (7.1).",) if h is None else ()
    return make_result(
        OvertoppingResult, report, f"{METHOD} vertical wall", coef.name, "q", "m3/s/m",
        big_q * dimensionless_discharge_scale(Hm), groups=groups, branch=branch,
        provenance="[V] EurOtop (2018) ch. 7 plain vertical walls", citation=CITATION,
        notes=notes + tuple(n for n in coef.notes if n.startswith("Design sets")))

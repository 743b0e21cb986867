"""TAW (2002) and EurOtop (2007): smooth dike slopes (overtopping and run-up), zero and negative
freeboard, and EurOtop (2007) plain vertical walls.

Overtopping of a sloping dike (Hm0, Tm-1,0 at the toe; ξ = ξ_m-1,0) [V]:

* breaking: q/√(gHm0³) = (0.067/√tanα)·γb·ξ·exp(−c1·Rc/(ξ Hm0 γb γf γβ γv))
* maximum: q/√(gHm0³) = 0.2·exp(−c2·Rc/(Hm0 γf γβ)); the smaller of the two governs;
* shallow foreshore (ξ >= 7): q/√(gHm0³) = 10^c·exp(−Rc/(γf γβ Hm0 (0.33 + 0.022 ξ))); for
  5 < ξ < 7 log q is interpolated between the maximum branch and the shallow branch at ξ = 7
  (as in the Dutch DikesOvertopping kernel, which keeps the larger of that and the maximum).

c1, c2 = 4.75, 2.6 (mean/probabilistic) or 4.3, 2.3 (design/deterministic). Flag 3: the design
shallow constant is 0.21 in TAW (2002) but 10^−0.79 in EurOtop (2007), hence four named sets.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from .common import (
    G,
    OvertoppingResult,
    RunupLaw,
    RunupResult,
    ValidityReport,
    ZeroFreeboard,
    broadcast,
    check_inputs,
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

CITATION_TAW = (
    "TAW (2002). Technical Report Wave Run-up and Wave Overtopping at Dikes. Technical Advisory "
    "Committee on Flood Defence, Delft (author J.W. van der Meer)."
)
CITATION_EUROTOP2007 = (
    "EurOtop (2007). Pullen, T., Allsop, N.W.H., Bruce, T., Kortenhaus, A., Schüttrumpf, H., "
    "Van der Meer, J.W. Wave Overtopping of Sea Defences and Related Structures: Assessment "
    "Manual. www.overtopping-manual.com (Die Küste 73)."
)


@dataclass(frozen=True)
class TAWCoefficients:
    """A TAW (2002) / EurOtop (2007) coefficient set for sloping dikes.

    Overtopping: ``a_b, c_b`` breaking branch, ``a_n, c_n`` maximum branch, ``shallow_prefactor``
    (10^c) and ``shallow_a + shallow_b·ξ`` of the shallow-foreshore branch. Run-up: ``runup``.
    Zero/negative freeboard: ``zero``.
    """

    name: str
    c_b: float
    c_n: float
    shallow_prefactor: float
    runup: RunupLaw
    provenance: str
    citation: str
    a_b: float = 0.067
    a_n: float = 0.2
    shallow_a: float = 0.33
    shallow_b: float = 0.022
    zero: ZeroFreeboard = field(default_factory=lambda: ZeroFreeboard(overflow=0.6))
    notes: tuple[str, ...] = ()


_RUNUP_MEAN = RunupLaw(a=1.65, pref=1.0, c0=4.0, c1=1.5, sqrt_gamma_b=False)
_RUNUP_DESIGN = RunupLaw(a=1.75, pref=1.0, c0=4.3, c1=1.6, sqrt_gamma_b=False)
_ZERO_NOTE = (
    "Zero/negative freeboard: Schuttrumpf-type formulas with overflow 0.6*sqrt(g|Rc|^3) as "
    "recalled from EurOtop (2007) [M, not in the project reference]."
)

#: TAW (2002) mean (probabilistic) values: 4.75 (σ 0.5), 2.6 (σ 0.35), shallow 10^−0.92
#: (σ 0.24); run-up 1.65, max 4.0 − 1.5/√ξ [V].
TAW2002_MEAN = TAWCoefficients(
    name="TAW2002-mean", c_b=4.75, c_n=2.6, shallow_prefactor=10**-0.92, runup=_RUNUP_MEAN,
    provenance="[V] TAW (2002) mean values (Deltares toolbox, DikesOvertopping)",
    citation=CITATION_TAW, notes=(_ZERO_NOTE,),
)
#: TAW (2002) design (deterministic) values: 4.3, 2.3, shallow 0.21 = 10^(−0.92+0.24) [M];
#: run-up 1.75, max 4.3 − 1.6/√ξ [V].
TAW2002_DESIGN = TAWCoefficients(
    name="TAW2002-design", c_b=4.3, c_n=2.3, shallow_prefactor=0.21, runup=_RUNUP_DESIGN,
    provenance="[V] TAW (2002) design values; shallow constant 0.21 [M] (Flag 3)",
    citation=CITATION_TAW, notes=(_ZERO_NOTE, "Flag 3: design shallow constant 0.21 (TAW 2002) "
                                  "vs 10^-0.79 (EurOtop 2007)."),
)
#: EurOtop (2007) probabilistic set: the TAW (2002) mean values.
EUROTOP2007_PROB = TAWCoefficients(
    name="EurOtop2007-prob", c_b=4.75, c_n=2.6, shallow_prefactor=10**-0.92, runup=_RUNUP_MEAN,
    provenance="[V] EurOtop (2007) probabilistic (= TAW 2002 mean)",
    citation=CITATION_EUROTOP2007, notes=(_ZERO_NOTE,),
)
#: EurOtop (2007) deterministic set: TAW (2002) design values, shallow constant 10^−0.79 [M].
EUROTOP2007_DET = TAWCoefficients(
    name="EurOtop2007-det", c_b=4.3, c_n=2.3, shallow_prefactor=10**-0.79, runup=_RUNUP_DESIGN,
    provenance="[V] EurOtop (2007) deterministic; shallow constant 10^-0.79 [M] (Flag 3)",
    citation=CITATION_EUROTOP2007, notes=(_ZERO_NOTE, "Flag 3: design shallow constant 10^-0.79 "
                                          "(EurOtop 2007) vs 0.21 (TAW 2002)."),
)

TAW_SETS: dict[str, TAWCoefficients] = {
    s.name: s for s in (TAW2002_MEAN, TAW2002_DESIGN, EUROTOP2007_PROB, EUROTOP2007_DET)
}

_FACTORS = ("gamma_b", "gamma_f", "gamma_beta", "gamma_v")


def taw2002(
    Hm0: ArrayLike,
    Tm10: ArrayLike,
    Rc: ArrayLike,
    cot_alpha: ArrayLike,
    *,
    gamma_b: ArrayLike = 1.0,
    gamma_f: ArrayLike = 1.0,
    gamma_beta: ArrayLike = 1.0,
    gamma_v: ArrayLike = 1.0,
    coefficients: TAWCoefficients | str = TAW2002_MEAN,
    shallow_foreshore: bool = True,
) -> OvertoppingResult:
    """Mean overtopping discharge of a smooth dike after TAW (2002) / EurOtop (2007).

    Rc > 0, ξ <= 5:  Q = min(Q_b, Q_n) with
    Q_b = (0.067/√tanα)·γb·ξ·exp(−c1·Rc/(ξ Hm0 γb γf γβ γv)), Q_n = 0.2·exp(−c2·Rc/(Hm0 γf γβ)).
    Rc > 0, ξ >= 7:  Q = Q_s = 10^c·exp(−Rc/(γf γβ Hm0 (0.33 + 0.022 ξ))).
    Rc > 0, 5 < ξ < 7:  ln Q = ln Q_n + (ln Q_s(ξ=7) − ln Q_n)(ξ − 5)/2, at least Q_n.
    Rc = 0:  Q = 0.0537 ξ (ξ < 2) or 0.136 − 0.226/ξ³ (ξ >= 2);  Rc < 0: q = 0.6√(g|Rc|³) + q(0)
    [M: EurOtop 2007 as recalled, not in the reference; influence factors not applied]. The
    exponential formulas at Rc → 0⁺ lie above this Q(0) on every slope (0.067/√tanα > 0.0537):
    q jumps down at Rc = 0, because the two families were fitted separately.

    Here Q = q/√(g Hm0³) and ξ = ξ_m-1,0 = tanα/√(2πHm0/(g Tm-1,0²)).

    Parameters
    ----------
    Hm0:
        Spectral significant wave height 4√m0 at the toe, incident (m).
    Tm10:
        Spectral period Tm-1,0 at the toe (s). Not Tp (Tp ≈ 1.1 Tm-1,0 only for a standard
        JONSWAP spectrum).
    Rc:
        Crest freeboard (m).
    cot_alpha:
        Slope cot α (1:3 is 3).
    gamma_b, gamma_f, gamma_beta, gamma_v:
        Berm, roughness, obliquity (overtopping: 1 − 0.0033|β|) and wall factors (-), see
        :mod:`overtop.empirical.influence`.
    coefficients:
        :data:`TAW2002_MEAN` (default), :data:`TAW2002_DESIGN`, :data:`EUROTOP2007_PROB` or
        :data:`EUROTOP2007_DET` (or their names).
    shallow_foreshore:
        Use the shallow-foreshore branches for ξ > 5 (default). ``False`` keeps min(Q_b, Q_n).

    Returns
    -------
    OvertoppingResult
        ``q`` (m³/s per m); groups ``Q``, ``Q_b``, ``Q_n``, ``Q_s``, ``xi``, ``s``, ``Rc/Hm0``;
        branch ``"breaking"``, ``"maximum"``, ``"shallow interpolated (5<xi<7)"``, ``"shallow
        (xi>=7)"``, ``"zero freeboard"`` or ``"negative freeboard"``.

    Validity (TAW 2002 as coded by Deltares): s_m-1,0 <= 0.07, 0.5 <= γb ξ <= 10, 1 <= cot α <= 7,
    each γ in 0.4–1. Provenance [V] (Deltares coastal-structures-toolbox tests, DikesOvertopping).
    """
    coef: TAWCoefficients = resolve_set(coefficients, TAW_SETS, "TAW 2002 / EurOtop 2007")
    a = broadcast(Hm0=Hm0, Tm10=Tm10, Rc=Rc, cot_alpha=cot_alpha, gamma_b=gamma_b,
                  gamma_f=gamma_f, gamma_beta=gamma_beta, gamma_v=gamma_v)
    method = "TAW (2002)" if coef.name.startswith("TAW") else "EurOtop (2007)"
    report = ValidityReport(f"{method} [{coef.name}]")
    check_inputs(a, report, heights=("Hm0",), periods=("Tm10",), levels=("Rc",),
                 slopes=("cot_alpha",), factors=_FACTORS)
    Hm, rc = a["Hm0"], a["Rc"]
    tan = 1.0 / a["cot_alpha"]
    s = wave_steepness(Hm, a["Tm10"])
    xi = iribarren(a["cot_alpha"], Hm, a["Tm10"])
    gb, gf, gbeta, gv = (a[k] for k in _FACTORS)
    rc_pos = np.maximum(rc, 0.0)

    q_b = coef.a_b / np.sqrt(tan) * gb * xi * np.exp(
        -coef.c_b * rc_pos / (xi * Hm * gb * gf * gbeta * gv))
    # logarithms computed analytically so that the interpolation survives underflow
    ln_q_n = np.log(coef.a_n) - coef.c_n * rc_pos / (Hm * gf * gbeta)
    q_n = np.exp(ln_q_n)

    def ln_shallow(x: np.ndarray) -> np.ndarray:
        return np.log(coef.shallow_prefactor) - rc_pos / (
            gf * gbeta * Hm * (coef.shallow_a + coef.shallow_b * x))

    q_s = np.exp(ln_shallow(xi))
    w = np.clip((xi - 5.0) / 2.0, 0.0, 1.0)
    ln_interp = ln_q_n + (ln_shallow(np.maximum(xi, 7.0)) - ln_q_n) * w
    q_interp = np.exp(np.maximum(ln_q_n, ln_interp))

    big_q = np.minimum(q_b, q_n)
    branch = labels(big_q.shape, "maximum")
    branch[q_b < q_n] = "breaking"
    if shallow_foreshore:
        mid = (xi > 5.0) & (xi < 7.0)
        big_q = np.where(mid, q_interp, big_q)
        branch[mid] = "shallow interpolated (5<xi<7)"
        big_q = np.where(xi >= 7.0, q_s, big_q)
        branch[xi >= 7.0] = "shallow (xi>=7)"

    q, big_q = with_low_freeboard(big_q, xi, Hm, rc, coef.zero, branch, report,
                                  (gb, gf, gbeta, gv))
    report.outside("s_m-1,0", s, None, 0.07)
    report.outside("gamma_b*xi_m-1,0", gb * xi, 0.5, 10.0)
    report.outside("cot_alpha", a["cot_alpha"], 1.0, 7.0)
    return make_result(
        OvertoppingResult, report, method, coef.name, "q", "m3/s/m", q,
        groups={"Q": big_q, "Q_b": q_b, "Q_n": q_n, "Q_s": q_s, "xi": xi, "s": s,
                "Rc/Hm0": rc / Hm},
        branch=branch, provenance=coef.provenance, citation=coef.citation, notes=coef.notes)


def taw2002_runup(
    Hm0: ArrayLike,
    Tm10: ArrayLike,
    cot_alpha: ArrayLike,
    *,
    gamma_b: ArrayLike = 1.0,
    gamma_f: ArrayLike = 1.0,
    gamma_beta: ArrayLike = 1.0,
    coefficients: TAWCoefficients | str = TAW2002_MEAN,
) -> RunupResult:
    """2 % run-up Ru2% of a smooth dike after TAW (2002) / EurOtop (2007).

    Mean (probabilistic): Ru2%/Hm0 = 1.65·γb γf γβ·ξ, maximum γf,surging·γβ·(4.0 − 1.5/√ξ).
    Design (deterministic): 1.75 and γf,surging·γβ·(4.3 − 1.6/√ξ).
    γf,surging = γf + (ξ − 1.8)(1 − γf)/8.2 for ξ > 1.8, capped at 1; γβ for run-up is
    1 − 0.0022|β|. Hm0 (m), Tm10 = Tm-1,0 (s) at the toe; ``R`` in m above still water.

    Validity: 0.5 <= γb ξ <= 10, 1 <= cot α <= 7. Provenance [V] (Deltares toolbox test
    value 6.515 m reproduced).
    """
    coef: TAWCoefficients = resolve_set(coefficients, TAW_SETS, "TAW 2002 / EurOtop 2007")
    return taw_type_runup(
        "TAW (2002)" if coef.name.startswith("TAW") else "EurOtop (2007)", coef.name, coef.runup,
        Hm0=Hm0, Tm10=Tm10, cot_alpha=cot_alpha, gamma_b=gamma_b, gamma_f=gamma_f,
        gamma_beta=gamma_beta, provenance=coef.provenance, citation=coef.citation)


@dataclass(frozen=True)
class EurOtop2007VerticalCoefficients:
    """EurOtop (2007) plain vertical wall: non-impulsive ``a·exp(−b Rc/Hm0)``, impulsive
    ``imp·(h* Rc/Hm0)^−imp_power`` (scaled by h*²√(g h³)); h* thresholds ``h_lo``, ``h_hi``."""

    name: str = "EurOtop2007-vertical"
    a: float = 0.04
    b: float = 2.6
    imp: float = 1.5e-4
    imp_power: float = 3.1
    h_lo: float = 0.2
    h_hi: float = 0.3
    provenance: str = "[M] EurOtop (2007) plain vertical walls (Franco et al. 1994; Allsop et al.)"


EUROTOP2007_VERTICAL = EurOtop2007VerticalCoefficients()

Transition = Literal["max", "non-impulsive", "impulsive"]


def eurotop2007_vertical(
    Hm0: ArrayLike,
    Tm10: ArrayLike,
    Rc: ArrayLike,
    h: ArrayLike | None = None,
    *,
    coefficients: EurOtop2007VerticalCoefficients = EUROTOP2007_VERTICAL,
    transition: Transition = "max",
) -> OvertoppingResult:
    """Mean overtopping of a plain vertical wall after EurOtop (2007) [M].

    h* = 1.35·(h/Hm0)·(2πh/(g Tm-1,0²)).

    * Non-impulsive (h* > 0.3, or ``h`` not given): q/√(gHm0³) = 0.04·exp(−2.6 Rc/Hm0),
      valid 0.1 < Rc/Hm0 < 3.5.
    * Impulsive (h* < 0.2): q/(h*²√(g h³)) = 1.5e-4·(h*·Rc/Hm0)^−3.1, valid
      0.03 < h*·Rc/Hm0 < 1.0.
    * 0.2 <= h* <= 0.3: ``transition="max"`` takes the larger of the two (as recalled from the
      manual, [M]); ``"non-impulsive"`` / ``"impulsive"`` force one.

    Hm0 (m), Tm10 = Tm-1,0 (s), Rc > 0 (m), h = water depth at the wall toe (m). Flag 6: 2007 uses
    h* with thresholds 0.2/0.3, 2018 uses h²/(Hm0 L_m-1,0) with 0.23 (h* = 1.35·h²/(Hm0 L)); the
    two editions differ by about a factor 2 in the impulsive example.
    """
    if transition not in ("max", "non-impulsive", "impulsive"):
        raise ValueError(f"transition must be 'max', 'non-impulsive' or 'impulsive'; got "
                         f"{transition!r}")
    coef = coefficients
    report = ValidityReport(f"EurOtop (2007) vertical wall [{coef.name}]")
    a = broadcast(Hm0=Hm0, Tm10=Tm10, Rc=Rc, h=np.nan if h is None else h)
    check_inputs(a, heights=("Hm0",), periods=("Tm10",))
    check_positive("Rc", a["Rc"], "m")
    Hm, rc = a["Hm0"], a["Rc"]
    q_ni = coef.a * np.exp(-coef.b * rc / Hm) * dimensionless_discharge_scale(Hm)
    groups: dict[str, ArrayLike] = {"Rc/Hm0": rc / Hm}
    branch = labels(q_ni.shape, "non-impulsive")
    if h is None:
        q = q_ni
        report.outside("Rc/Hm0", rc / Hm, 0.1, 3.5)
        notes: tuple[str, ...] = ("h not given: non-impulsive conditions assumed.",)
    else:
        check_positive("h", a["h"], "m")
        d = a["h"]
        h_star = 1.35 * (d / Hm) * (d / deep_water_wavelength(a["Tm10"]))
        x = h_star * rc / Hm
        q_imp = coef.imp * x ** (-coef.imp_power) * h_star**2 * np.sqrt(G * d**3)
        if transition == "max":
            mid = (h_star >= coef.h_lo) & (h_star <= coef.h_hi)
            imp = h_star < coef.h_lo
            q = np.where(imp, q_imp, np.where(mid, np.maximum(q_imp, q_ni), q_ni))
            branch[imp] = "impulsive"
            branch[mid & (q_imp > q_ni)] = "transition: impulsive larger"
            branch[mid & (q_imp <= q_ni)] = "transition: non-impulsive larger"
        else:
            imp = np.full(q_ni.shape, transition == "impulsive")
            q = q_imp if transition == "impulsive" else q_ni
            branch[imp] = "impulsive"
        report.outside("Rc/Hm0", (rc / Hm)[~imp], 0.1, 3.5)
        report.outside("h*·Rc/Hm0", x[imp], 0.03, 1.0)
        groups.update({"h*": h_star, "h*Rc/Hm0": x})
        notes = ()
    return make_result(
        OvertoppingResult, report, "EurOtop (2007) vertical wall", coef.name, "q", "m3/s/m", q,
        groups={"Q": q / dimensionless_discharge_scale(Hm), **groups}, branch=branch,
        provenance=coef.provenance, citation=CITATION_EUROTOP2007,
        notes=notes + ("Flag 6: impulsiveness by h* (2007) differs from h^2/(Hm0 L) (2018).",))

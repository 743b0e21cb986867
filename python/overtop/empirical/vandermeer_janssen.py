"""Van der Meer & Janssen (1995): wave overtopping and run-up of smooth dikes.

Breaking (ξ_op < 2):  q/√(gHs³)·√(s_op/tanα) = a_b·exp(−c_b·(Rc/Hs)·(√s_op/tanα)/(γb γh γf γβ))
Non-breaking (ξ_op > 2):  q/√(gHs³) = a_n·exp(−c_n·(Rc/Hs)/(γh γf γβ))

with s_op = 2πHs/(gTp²) and ξ_op = tanα/√s_op. Mean a_b, c_b, a_n, c_n = 0.06, 5.2, 0.2, 2.6
(σ of c: 0.55, 0.35); design c = 4.7 and 2.3. [M] constants (widely reproduced), [V] structure.
Flag 2: the paper switches regime at ξ_op = 2, TAW (2002) takes the minimum of the two; the
branches meet at ξ = 2 only for tanα = 0.36.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from .common import (
    OvertoppingResult,
    RunupResult,
    ValidityReport,
    broadcast,
    check_inputs,
    dimensionless_discharge_scale,
    iribarren,
    labels,
    make_result,
    resolve_set,
    wave_steepness,
)

METHOD = "Van der Meer & Janssen (1995)"
CITATION = (
    "Van der Meer, J.W. & Janssen, J.P.F.M. (1995). Wave run-up and wave overtopping at dikes. "
    "In Kobayashi, N. & Demirbilek, Z. (eds.), Wave Forces on Inclined and Vertical Wall "
    "Structures, ASCE, New York, pp. 1-27."
)


@dataclass(frozen=True)
class VdMJCoefficients:
    """Coefficients of Van der Meer & Janssen (1995), overtopping and run-up.

    ``a_b, c_b``: breaking branch prefactor and exponent; ``a_n, c_n``: non-breaking branch;
    ``ru_a``: Ru2%/Hs slope on γb·ξ_op; ``ru_max``: its maximum (times γh γf γβ).
    """

    name: str
    a_b: float
    c_b: float
    a_n: float
    c_n: float
    ru_a: float
    ru_max: float
    provenance: str


#: Mean values (5.2 ± 0.55, 2.6 ± 0.35; run-up 1.6, max 3.2) [M].
VDMJ1995_MEAN = VdMJCoefficients(
    name="VdMJ1995-mean",
    a_b=0.06, c_b=5.2, a_n=0.2, c_n=2.6, ru_a=1.6, ru_max=3.2,
    provenance="[M] Van der Meer & Janssen (1995) mean values (paper not read; widely reproduced)",
)
#: Design values, about mean minus one σ on the exponents (4.7, 2.3; run-up 1.5, max 3.0) [M].
VDMJ1995_DESIGN = VdMJCoefficients(
    name="VdMJ1995-design",
    a_b=0.06, c_b=4.7, a_n=0.2, c_n=2.3, ru_a=1.5, ru_max=3.0,
    provenance="[M] Van der Meer & Janssen (1995) design values (paper not read)",
)

VDMJ_SETS: dict[str, VdMJCoefficients] = {s.name: s for s in (VDMJ1995_MEAN, VDMJ1995_DESIGN)}

Regime = Literal["switch", "min"]
Form = Literal["steepness", "iribarren"]


_FACTORS = ("gamma_b", "gamma_h", "gamma_f", "gamma_beta")


def vandermeer_janssen1995(
    Hs: ArrayLike,
    Tp: ArrayLike,
    Rc: ArrayLike,
    cot_alpha: ArrayLike,
    *,
    gamma_b: ArrayLike = 1.0,
    gamma_h: ArrayLike = 1.0,
    gamma_f: ArrayLike = 1.0,
    gamma_beta: ArrayLike = 1.0,
    coefficients: VdMJCoefficients | str = VDMJ1995_MEAN,
    regime: Regime = "switch",
    form: Form = "steepness",
) -> OvertoppingResult:
    """Mean overtopping discharge of a smooth dike after Van der Meer & Janssen (1995).

    Breaking (ξ_op < 2), written in the paper's form (``form="steepness"``):

        Q_b = q/√(gHs³)·√(s_op/tanα) = 0.06·exp(−5.2·R_b),  R_b = (Rc/Hs)(√s_op/tanα)/(γb γh γf γβ)

    or, identically (``form="iribarren"``):

        q/√(gHs³) = (0.06/√tanα)·ξ_op·exp(−5.2·Rc/(Hs ξ_op γb γh γf γβ))

    Non-breaking (ξ_op >= 2): Q_n = q/√(gHs³) = 0.2·exp(−2.6·R_n), R_n = Rc/(Hs γh γf γβ).

    Parameters
    ----------
    Hs:
        Significant wave height at the toe (m).
    Tp:
        Peak period at the toe (s); s_op = 2πHs/(gTp²), ξ_op = tanα/√s_op.
    Rc:
        Crest freeboard (m).
    cot_alpha:
        Slope cot α (1:3 is 3).
    gamma_b, gamma_h, gamma_f, gamma_beta:
        Berm, shallow-foreshore, roughness and obliquity factors (-); see
        :mod:`overtop.empirical.influence` (γβ with 0.0033, γh from
        :func:`~overtop.empirical.influence.gamma_h_vdmj1995`). γb is not in the non-breaking
        branch.
    coefficients:
        :data:`VDMJ1995_MEAN` (default) or :data:`VDMJ1995_DESIGN` (or their names).
    regime:
        ``"switch"`` (default, the paper: breaking for ξ_op < 2) or ``"min"`` (TAW 2002 style,
        the smaller of the two branches). Flag 2.
    form:
        Which written form evaluates the breaking branch; both give the same q.

    Returns
    -------
    OvertoppingResult
        ``q`` (m³/s per m); groups ``Q`` = q/√(gHs³), ``Q_b``, ``R_b``, ``Q_n``, ``R_n``,
        ``xi_op``, ``s_op``; branch ``"breaking"`` or ``"non-breaking"``.

    Validity: smooth impermeable slopes about 1:1.5 to 1:8 [M]; the paper's R_b, R_n ranges are
    not verified and not checked. Provenance [M] constants, [V] structure.
    """
    coef: VdMJCoefficients = resolve_set(coefficients, VDMJ_SETS, "Van der Meer & Janssen")
    if regime not in ("switch", "min"):
        raise ValueError(f"regime must be 'switch' or 'min'; got {regime!r}")
    if form not in ("steepness", "iribarren"):
        raise ValueError(f"form must be 'steepness' or 'iribarren'; got {form!r}")
    a = broadcast(Hs=Hs, Tp=Tp, Rc=Rc, cot_alpha=cot_alpha, gamma_b=gamma_b, gamma_h=gamma_h,
                  gamma_f=gamma_f, gamma_beta=gamma_beta)
    report = ValidityReport(f"{METHOD} [{coef.name}]")
    check_inputs(a, report, heights=("Hs",), periods=("Tp",), levels=("Rc",),
                 slopes=("cot_alpha",), factors=_FACTORS)

    tan = 1.0 / a["cot_alpha"]
    s_op = wave_steepness(a["Hs"], a["Tp"])
    xi = iribarren(a["cot_alpha"], a["Hs"], a["Tp"])
    g_all = a["gamma_b"] * a["gamma_h"] * a["gamma_f"] * a["gamma_beta"]
    g_n = a["gamma_h"] * a["gamma_f"] * a["gamma_beta"]
    rc_h = a["Rc"] / a["Hs"]

    r_b = rc_h * np.sqrt(s_op) / tan / g_all
    q_b = coef.a_b * np.exp(-coef.c_b * r_b)
    if form == "steepness":
        big_q_b = q_b / np.sqrt(s_op / tan)
    else:
        big_q_b = coef.a_b / np.sqrt(tan) * xi * np.exp(-coef.c_b * rc_h / (xi * g_all))
    r_n = rc_h / g_n
    q_n = coef.a_n * np.exp(-coef.c_n * r_n)

    if regime == "switch":
        breaking = xi < 2.0
    else:
        breaking = big_q_b < q_n
    big_q = np.where(breaking, big_q_b, q_n)
    q = big_q * dimensionless_discharge_scale(a["Hs"])

    report.outside("cot_alpha", a["cot_alpha"], 1.5, 8.0, what="the tested slopes")
    report.when(a["Rc"] < 0, "negative freeboard is outside the method")
    branch = labels(q.shape, "non-breaking")
    branch[breaking] = "breaking"
    notes = ["Flag 2: regime rule " + ("switch at xi_op = 2 (paper)" if regime == "switch"
                                       else "min of the two branches (TAW 2002 style)")]
    return make_result(
        OvertoppingResult, report, METHOD, coef.name, "q", "m3/s/m", q,
        groups={"Q": big_q, "Q_b": q_b, "R_b": r_b, "Q_n": q_n, "R_n": r_n,
                "xi_op": xi, "s_op": s_op},
        branch=branch, provenance=coef.provenance, citation=CITATION, notes=tuple(notes))


def vandermeer_janssen1995_runup(
    Hs: ArrayLike,
    Tp: ArrayLike,
    cot_alpha: ArrayLike,
    *,
    gamma_b: ArrayLike = 1.0,
    gamma_h: ArrayLike = 1.0,
    gamma_f: ArrayLike = 1.0,
    gamma_beta: ArrayLike = 1.0,
    coefficients: VdMJCoefficients | str = VDMJ1995_MEAN,
) -> RunupResult:
    """2 % run-up of a smooth dike after Van der Meer & Janssen (1995).

    Ru2%/Hs = 1.6·γb γh γf γβ·ξ_op for γb·ξ_op < 2, with a maximum 3.2·γh γf γβ (mean); design
    1.5 and 3.0. Hs (m) and Tp (s) at the toe; γβ for run-up uses 0.0022
    (:data:`~overtop.empirical.influence.GAMMA_BETA_RUNUP`). Returns ``R`` = Ru2% (m) above still
    water; groups ``Ru2%/Hs``, ``xi_op``; branch ``"breaking"`` or ``"maximum"``. [M].
    """
    coef: VdMJCoefficients = resolve_set(coefficients, VDMJ_SETS, "Van der Meer & Janssen")
    a = broadcast(Hs=Hs, Tp=Tp, cot_alpha=cot_alpha, gamma_b=gamma_b, gamma_h=gamma_h,
                  gamma_f=gamma_f, gamma_beta=gamma_beta)
    report = ValidityReport(f"{METHOD} run-up [{coef.name}]")
    check_inputs(a, report, heights=("Hs",), periods=("Tp",), slopes=("cot_alpha",),
                 factors=_FACTORS)
    xi = iribarren(a["cot_alpha"], a["Hs"], a["Tp"])
    g_rest = a["gamma_h"] * a["gamma_f"] * a["gamma_beta"]
    rising = coef.ru_a * a["gamma_b"] * g_rest * xi
    cap = coef.ru_max * g_rest
    at_max = rising >= cap
    ratio = np.where(at_max, cap, rising)
    report.outside("cot_alpha", a["cot_alpha"], 1.5, 8.0, what="the tested slopes")
    branch = labels(ratio.shape, "breaking")
    branch[at_max] = "maximum"
    return make_result(
        RunupResult, report, METHOD, coef.name, "Ru2%", "m", ratio * a["Hs"],
        groups={"Ru2%/Hs": ratio, "xi_op": xi}, branch=branch, provenance=coef.provenance,
        citation=CITATION)

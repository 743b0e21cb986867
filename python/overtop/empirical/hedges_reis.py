"""Hedges & Reis (1998): regression model with a finite maximum run-up.

Q* = A·(1 − R*)^B for 0 <= R* < 1, Q* = 0 for R* >= 1, with Q* = q/√(g (C Hs)³),
R* = Rc/(γr·C·Hs) and C·Hs = R_max, the maximum run-up on the equivalent infinite slope.

Flag 7 of ``shared/reference/empirical.md``: A, B and C(ξ) could not be verified against the
paper. They are therefore explicit, required parameters. The only concrete public numbers, from an
overtopping-wave-energy script, are offered as the named set :data:`HR_OWEC_SCRIPT`, labelled
unverified; the zero-freeboard level they imply is 2 to 4 times below Owen and EurOtop.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from .common import (
    FloatArray,
    OvertoppingResult,
    ValidityReport,
    broadcast,
    check_cot,
    check_factor,
    check_finite,
    check_positive,
    dimensionless_discharge_scale,
    finish,
    iribarren,
    labels,
    make_result,
)

METHOD = "Hedges & Reis (1998)"
CITATION = (
    "Hedges, T.S. & Reis, M.T. (1998). Random wave overtopping of simple sea walls: a new "
    "regression model. Proc. ICE Water, Maritime and Energy 130(1), 1-10; Hedges & Reis (2004), "
    "Proc. ICE Maritime Engineering 157(MA3), 113-122."
)


@dataclass(frozen=True)
class HedgesReisCoefficients:
    """A named Hedges & Reis parameter set.

    ``A``: dimensionless discharge at zero freeboard; ``B``: curvature exponent; ``C_of_xi``:
    optional function ξ_p → C giving R_max = C·Hs (``None``: C must be passed to the function).
    """

    name: str
    A: float
    B: float
    C_of_xi: Callable[[FloatArray], FloatArray] | None
    provenance: str

    def __post_init__(self) -> None:
        if not (self.A > 0 and np.isfinite(self.A)):
            raise ValueError(f"{self.name}: A must be finite and > 0; got {self.A!r}")
        if not (self.B > 0 and np.isfinite(self.B)):
            raise ValueError(f"{self.name}: B must be finite and > 0; got {self.B!r}")


def c_owec_script(xi_p: ArrayLike) -> FloatArray:
    """C(ξ_p) of the public overtopping-wave-energy script (unverified, Flag 7).

    C = 1.52·1.35·ξ_p for ξ_p < 2, C = 1.52·(3.0 − 0.15·ξ_p) for ξ_p >= 2 (ξ_p from Tp). The
    two branches meet at ξ_p = 2 (C = 4.104); C reaches zero at ξ_p = 20.
    """
    xi = np.asarray(xi_p, dtype=float)
    return np.where(xi < 2.0, 1.52 * 1.35 * xi, 1.52 * (3.0 - 0.15 * xi))


#: A = 0.00753, B = 4.17 and :func:`c_owec_script`, from a public overtopping-wave-energy script;
#: not traceable to Hedges & Reis (1998) (Flag 7). Use only with that label.
HR_OWEC_SCRIPT = HedgesReisCoefficients(
    name="HedgesReis-OWECscript-unverified",
    A=0.00753,
    B=4.17,
    C_of_xi=c_owec_script,
    provenance="[M, unverified] A, B, C(xi) from a public OWEC script; not traced to the paper "
    "(Flag 7)",
)


def hedges_reis1998(
    Hs: ArrayLike,
    Rc: ArrayLike,
    *,
    coefficients: HedgesReisCoefficients,
    C: ArrayLike | None = None,
    Tp: ArrayLike | None = None,
    cot_alpha: ArrayLike | None = None,
    gamma_r: ArrayLike = 1.0,
) -> OvertoppingResult:
    """Mean overtopping discharge after the Hedges & Reis (1998) model.

    q = A·(1 − R*)^B·√(g (C Hs)³) for R* = Rc/(γr C Hs) < 1, and q = 0 for Rc >= γr·C·Hs.

    Parameters
    ----------
    Hs:
        Significant wave height at the toe (m).
    Rc:
        Crest freeboard (m).
    coefficients:
        Required (no default, Flag 7): a :class:`HedgesReisCoefficients` such as
        :data:`HR_OWEC_SCRIPT`, or your own set with A and B from the paper.
    C:
        R_max/Hs (-). If omitted, ``coefficients.C_of_xi(ξ_p)`` is used, which needs ``Tp`` (s)
        and ``cot_alpha``.
    gamma_r:
        Roughness factor on the freeboard (the 2004 paper's Rc/γr), 1 for smooth.

    Returns
    -------
    OvertoppingResult
        ``q`` (m³/s per m); groups ``Q*``, ``R*``, ``C`` (= R_max/Hs) and ``xi_p`` when computed;
        branch ``"overtopping"`` or ``"none: Rc >= R_max"``.

    Provenance: [M/V-in-code] form, coefficients UNVERIFIED.
    """
    a = broadcast(Hs=Hs, Rc=Rc, gamma_r=gamma_r)
    check_positive("Hs", a["Hs"], "m")
    check_finite("Rc", a["Rc"], "m")
    report = ValidityReport(f"{METHOD} [{coefficients.name}]")
    check_factor("gamma_r", a["gamma_r"], report)
    groups: dict[str, ArrayLike] = {}
    if C is None:
        if coefficients.C_of_xi is None:
            raise ValueError(f"C must be given: coefficient set {coefficients.name!r} has no C(xi)")
        if Tp is None or cot_alpha is None:
            raise ValueError("Tp and cot_alpha are needed to compute C(xi_p); or pass C")
        b = broadcast(Hs=a["Hs"], Tp=Tp, cot_alpha=cot_alpha)
        check_positive("Tp", b["Tp"], "s")
        check_cot("cot_alpha", b["cot_alpha"])
        xi = iribarren(b["cot_alpha"], b["Hs"], b["Tp"])
        c_arr = np.asarray(coefficients.C_of_xi(xi), dtype=float)
        bad = ~(c_arr > 0)
        if np.any(bad):
            raise ValueError(
                f"C(xi_p) of {coefficients.name!r} is <= 0 at xi_p = {xi[bad].flat[0]:.4g}: "
                f"outside the range of that parametrisation; pass C")
        groups["xi_p"] = xi
    else:
        c_arr = np.asarray(C, dtype=float)
    check_positive("C", c_arr)
    a = broadcast(Hs=a["Hs"], Rc=a["Rc"], gamma_r=a["gamma_r"], C=c_arr)

    r_max = a["C"] * a["Hs"]
    r_star = a["Rc"] / (a["gamma_r"] * r_max)
    over = r_star < 1.0
    q_star = np.where(over, coefficients.A * np.clip(1.0 - r_star, 0.0, None) ** coefficients.B,
                      0.0)
    q = q_star * dimensionless_discharge_scale(r_max)

    report.when(a["Rc"] < 0, "negative freeboard (R* < 0) is outside the model's 0 <= R* < 1")
    branch = labels(q.shape, "overtopping")
    branch[~over] = "none: Rc >= R_max"
    groups.update({"Q*": q_star, "R*": r_star, "C": a["C"]})
    return make_result(
        OvertoppingResult, report, METHOD, coefficients.name, "q", "m3/s/m", q, groups=groups,
        branch=branch, provenance=coefficients.provenance, citation=CITATION,
        notes=("Flag 7: A, B and C(xi) not verified against Hedges & Reis (1998).",),
        extras={"R_max": finish(r_max)})

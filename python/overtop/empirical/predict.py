"""Every applicable method for one design case, in one table: the engine of ``overtop formulas``.

:func:`predict_all` evaluates each overtopping and run-up method of this package for one sea state
and structure, records why a method does not apply, and never mixes periods silently: Owen needs
Tm (≈ Tm02), Van der Meer & Janssen and Hedges & Reis need Tp, TAW/EurOtop need Tm-1,0. When Tp or
Tm is not given it is derived from Tm-1,0 with the JONSWAP (γ = 3.3) ratios of
``empirical.md`` §0 and every affected row says so (``convert_periods=False`` skips those methods
instead).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial
from typing import Any

from .common import Result, ValidityWarning, format_slope, iribarren
from .eurotop2018 import (
    EUROTOP2018_DESIGN,
    EUROTOP2018_DESIGN_ERRATA2019,
    EUROTOP2018_MEAN,
    eurotop2018,
    eurotop2018_runup,
    eurotop2018_vertical,
)
from .hedges_reis import HR_OWEC_SCRIPT, hedges_reis1998
from .influence import GAMMA_BETA_OVERTOPPING, GAMMA_BETA_RUNUP, gamma_beta, gamma_h_vdmj1995
from .owen import BESLEY1999, OWEN1980, owen1980
from .shiigai_kono import ShiigaiKonoCoefficients, shiigai_kono1970
from .taw_eurotop2007 import (
    EUROTOP2007_DET,
    EUROTOP2007_PROB,
    TAW2002_DESIGN,
    TAW2002_MEAN,
    eurotop2007_vertical,
    taw2002,
    taw2002_runup,
)
from .vandermeer_janssen import (
    VDMJ1995_DESIGN,
    VDMJ1995_MEAN,
    VdMJCoefficients,
    vandermeer_janssen1995,
    vandermeer_janssen1995_runup,
)
from .yamamoto_horikawa import yamamoto_horikawa1992, yamamoto_horikawa1992_runup

#: Tp/Tm-1,0 of a JONSWAP spectrum with γ = 3.3 (numerical integration, ``empirical.md`` §0).
JONSWAP_TP_OVER_TM10: float = 1.107
#: Tm02/Tp of a JONSWAP spectrum with γ = 3.3.
JONSWAP_TM02_OVER_TP: float = 0.778


@dataclass(frozen=True)
class Row:
    """One method's prediction (or the reason it does not apply)."""

    kind: str
    method: str
    coefficients: str
    value: float | None
    unit: str
    branch: str = ""
    provenance: str = ""
    validity: tuple[str, ...] = ()
    notes: tuple[str, ...] = ()
    reason: str | None = None
    result: Result | None = field(default=None, repr=False, compare=False)

    @property
    def applicable(self) -> bool:
        """Whether the method produced a value."""
        return self.reason is None

    def to_dict(self) -> dict[str, Any]:
        """JSON-friendly form (without the full result object)."""
        out: dict[str, Any] = {
            "kind": self.kind,
            "method": self.method,
            "coefficients": self.coefficients,
            "value": self.value,
            "unit": self.unit,
            "branch": self.branch,
            "provenance": self.provenance,
            "validity": list(self.validity),
            "notes": list(self.notes),
            "applicable": self.applicable,
        }
        if self.reason is not None:
            out["reason"] = self.reason
        if self.result is not None:
            out["groups"] = self.result.summary()["groups"]
            out["extras"] = self.result.summary()["extras"]
        return out


@dataclass(frozen=True)
class Prediction:
    """All rows of :func:`predict_all` with the inputs and the derived periods."""

    inputs: dict[str, Any]
    derived: dict[str, float]
    period_notes: tuple[str, ...]
    rows: tuple[Row, ...]

    @property
    def overtopping(self) -> tuple[Row, ...]:
        """Rows giving a mean discharge q (m³/s per m)."""
        return tuple(r for r in self.rows if r.kind == "overtopping")

    @property
    def runup(self) -> tuple[Row, ...]:
        """Rows giving a run-up level (m)."""
        return tuple(r for r in self.rows if r.kind == "runup")

    def to_dict(self) -> dict[str, Any]:
        """JSON-friendly form."""
        return {
            "inputs": self.inputs,
            "derived": self.derived,
            "period_notes": list(self.period_notes),
            "overtopping": [r.to_dict() for r in self.overtopping],
            "runup": [r.to_dict() for r in self.runup],
        }


def _row(kind: str, method: str, coefficients: str, unit: str,
         call: Callable[[], Result], notes: tuple[str, ...] = ()) -> Row:
    try:
        res = call()
    except ValueError as exc:
        return Row(kind, method, coefficients, None, unit, reason=str(exc), notes=notes)
    return Row(kind, res.method, res.coefficients, float(res.value), unit, branch=str(res.branch),
               provenance=res.provenance, validity=res.validity, notes=notes + res.notes,
               result=res)


def _missing(kind: str, method: str, coefficients: str, unit: str, reason: str) -> Row:
    return Row(kind, method, coefficients, None, unit, reason=reason)


def _vdmj_rows(kind: str, unit: str, no_tp: bool, notes: tuple[str, ...],
               evaluate: Callable[[VdMJCoefficients], Result]) -> list[Row]:
    """Rows of both Van der Meer & Janssen (1995) sets; ``evaluate(set)`` runs the method."""
    method = "Van der Meer & Janssen (1995)"
    if no_tp:
        return [_missing(kind, method, vs.name, unit, "needs Tp (give --Tp)")
                for vs in (VDMJ1995_MEAN, VDMJ1995_DESIGN)]
    return [_row(kind, method, vs.name, unit, partial(evaluate, vs), notes=notes)
            for vs in (VDMJ1995_MEAN, VDMJ1995_DESIGN)]


def predict_all(
    Hm0: float,
    Tm10: float,
    Rc: float,
    cot_alpha: float,
    *,
    Tp: float | None = None,
    Tm: float | None = None,
    h: float | None = None,
    gamma_f: float = 1.0,
    gamma_b: float = 1.0,
    beta_deg: float = 0.0,
    convert_periods: bool = True,
    shiigai_kono: ShiigaiKonoCoefficients | None = None,
    cot_foreshore: float = math.inf,
) -> Prediction:
    """Evaluate every applicable method for one case (scalar inputs, SI units).

    Parameters
    ----------
    Hm0:
        Incident spectral significant wave height at the toe (m); used as Hs by the older methods
        and as H0 by the regular-wave methods.
    Tm10:
        Spectral period Tm-1,0 at the toe (s).
    Rc:
        Crest freeboard (m).
    cot_alpha:
        Slope cot α (0 = vertical wall).
    Tp, Tm:
        Peak and mean (≈ Tm02) periods (s); derived from Tm10 if omitted and
        ``convert_periods`` (JONSWAP γ = 3.3: Tp = 1.107 Tm-1,0, Tm02 = 0.778 Tp).
    h:
        Water depth at the toe (m): the vertical-wall impulsiveness and Van der Meer &
        Janssen's γh.
    gamma_f, gamma_b:
        Roughness and berm factors (-).
    beta_deg:
        Angle of wave attack (degrees); γβ = 1 − 0.0033|β| (overtopping), 1 − 0.0022|β|
        (run-up).
    shiigai_kono:
        Coefficients (m, k) for the Shiigai & Kono weir method; omitted, the method is listed as
        not applicable (no published values).
    cot_foreshore:
        Foreshore slope for Yamamoto & Horikawa's C_q (default flat).

    Validity warnings are not issued here; each row carries its messages.
    """
    for name, v in (("Hm0", Hm0), ("Tm10", Tm10)):
        if not (math.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be finite and > 0; got {v!r}")
    if not math.isfinite(Rc):
        raise ValueError(f"Rc must be finite; got {Rc!r}")
    if not (math.isfinite(cot_alpha) and cot_alpha >= 0):
        raise ValueError(f"cot_alpha must be finite and >= 0; got {cot_alpha!r}")
    for name, v in (("Tp", Tp), ("Tm", Tm), ("h", h)):
        if v is not None and not (math.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be finite and > 0; got {v!r}")

    period_notes: list[str] = []
    tp_note: tuple[str, ...] = ()
    tm_note: tuple[str, ...] = ()
    tp_used = Tp
    if tp_used is None and convert_periods:
        tp_used = JONSWAP_TP_OVER_TM10 * Tm10
        tp_note = (f"Tp = {JONSWAP_TP_OVER_TM10}*Tm-1,0 = {tp_used:.4g} s assumed "
                   f"(JONSWAP gamma=3.3); give --Tp",)
        period_notes.append(tp_note[0])
    tm_used = Tm
    if tm_used is None and convert_periods and tp_used is not None:
        tm_used = JONSWAP_TM02_OVER_TP * tp_used
        tm_note = (f"Tm = {JONSWAP_TM02_OVER_TP}*Tp = {tm_used:.4g} s assumed "
                   f"(JONSWAP gamma=3.3); give --Tm",)
        period_notes.append(tm_note[0])

    g_beta_q = float(gamma_beta(beta_deg, GAMMA_BETA_OVERTOPPING))
    g_beta_r = float(gamma_beta(beta_deg, GAMMA_BETA_RUNUP))
    hs_note = ("Hs taken equal to Hm0.",)
    rows: list[Row] = []
    q_unit = "m3/s/m"
    vertical = cot_alpha == 0.0

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ValidityWarning)
        if vertical:
            for cs in (EUROTOP2018_MEAN, EUROTOP2018_DESIGN):
                rows.append(_row("overtopping", "EurOtop (2018) vertical wall", cs.name, q_unit,
                                 lambda cs=cs: eurotop2018_vertical(
                                     Hm0, Tm10, Rc, h, gamma_beta=g_beta_q, coefficients=cs)))
            rows.append(_row("overtopping", "EurOtop (2007) vertical wall",
                             "EurOtop2007-vertical", q_unit,
                             lambda: eurotop2007_vertical(Hm0, Tm10, Rc, h)))
            for name in ("Owen (1980)", "Van der Meer & Janssen (1995)", "Hedges & Reis (1998)",
                         "TAW (2002)", "EurOtop (2018)", "Yamamoto & Horikawa (1992)"):
                rows.append(_missing("overtopping", name, "", q_unit,
                                     "sloping-structure method; the structure is vertical"))
        else:
            rows.extend(_sloping_overtopping(Hm0, Tm10, Rc, cot_alpha, tp_used, tm_used, h,
                                             gamma_f, gamma_b, g_beta_q, tp_note, tm_note,
                                             hs_note, cot_foreshore))
        rows.append(_shiigai_kono_row(Hm0, tp_used, Rc, shiigai_kono, tp_note))
        if not vertical:
            rows.extend(_sloping_runup(Hm0, Tm10, cot_alpha, tp_used, h, gamma_f, gamma_b,
                                       g_beta_r, tp_note, hs_note))

    derived: dict[str, float] = {}
    if tp_used is not None:
        derived["Tp"] = tp_used
    if tm_used is not None:
        derived["Tm"] = tm_used
    if not vertical:
        derived["xi_m-1,0"] = float(iribarren(cot_alpha, Hm0, Tm10))
    inputs = {"Hm0": Hm0, "Tm-1,0": Tm10, "Rc": Rc, "slope": format_slope(cot_alpha),
              "cot_alpha": cot_alpha, "Tp": Tp, "Tm": Tm, "h": h, "gamma_f": gamma_f,
              "gamma_b": gamma_b, "beta_deg": beta_deg}
    return Prediction(inputs, derived, tuple(period_notes), tuple(rows))


def _sloping_overtopping(Hm0: float, Tm10: float, Rc: float, cot: float, tp: float | None,
                         tm: float | None, h: float | None, gf: float, gb: float, gbeta: float,
                         tp_note: tuple[str, ...], tm_note: tuple[str, ...],
                         hs_note: tuple[str, ...], cot_foreshore: float) -> list[Row]:
    rows: list[Row] = []
    q = "m3/s/m"
    for cs in (OWEN1980, BESLEY1999):
        if tm is None:
            rows.append(_missing("overtopping", "Owen (1980)", cs.name, q, "needs Tm (give --Tm)"))
        else:
            rows.append(_row("overtopping", "Owen (1980)", cs.name, q,
                             lambda cs=cs: owen1980(Hm0, tm, Rc, cot, r=gf, coefficients=cs),
                             notes=tm_note + hs_note))
    gamma_h = 1.0 if h is None else float(gamma_h_vdmj1995(h, Hm0))
    rows += _vdmj_rows("overtopping", q, tp is None, tp_note + hs_note,
                       lambda vs: vandermeer_janssen1995(
                           Hm0, tp, Rc, cot, gamma_b=gb, gamma_h=gamma_h, gamma_f=gf,
                           gamma_beta=gbeta, coefficients=vs))
    if tp is None:
        rows.append(_missing("overtopping", "Hedges & Reis (1998)", HR_OWEC_SCRIPT.name, q,
                             "needs Tp (give --Tp)"))
    else:
        rows.append(_row("overtopping", "Hedges & Reis (1998)", HR_OWEC_SCRIPT.name, q,
                         lambda: hedges_reis1998(Hm0, Rc, coefficients=HR_OWEC_SCRIPT, Tp=tp,
                                                 cot_alpha=cot, gamma_r=gf),
                         notes=tp_note + hs_note))
    for ts in (TAW2002_MEAN, TAW2002_DESIGN, EUROTOP2007_PROB, EUROTOP2007_DET):
        rows.append(_row("overtopping", "TAW (2002)", ts.name, q,
                         lambda ts=ts: taw2002(Hm0, Tm10, Rc, cot, gamma_b=gb, gamma_f=gf,
                                               gamma_beta=gbeta, coefficients=ts)))
    for es in (EUROTOP2018_MEAN, EUROTOP2018_DESIGN):
        rows.append(_row("overtopping", "EurOtop (2018)", es.name, q,
                         lambda es=es: eurotop2018(Hm0, Tm10, Rc, cot, gamma_b=gb, gamma_f=gf,
                                                   gamma_beta=gbeta, coefficients=es)))
    if tp is None:
        rows.append(_missing("overtopping", "Yamamoto & Horikawa (1992)", "YH1992-reference-study",
                             q, "needs a period (give --Tp)"))
    else:
        rows.append(_row("overtopping", "Yamamoto & Horikawa (1992)", "YH1992-reference-study", q,
                         lambda: yamamoto_horikawa1992(Hm0, tp, Rc, cot, cot_theta=cot_foreshore),
                         notes=tp_note + ("Regular-wave method applied with H0 = Hm0, T = Tp.",)))
    return rows


def _shiigai_kono_row(Hm0: float, tp: float | None, Rc: float,
                      coef: ShiigaiKonoCoefficients | None, tp_note: tuple[str, ...]) -> Row:
    q = "m3/s/m"
    if coef is None:
        return _missing("overtopping", "Shiigai & Kono (1970)", "", q,
                        "needs the weir coefficient m and k = z_m/H0 (no published values; give "
                        "--sk-m and --sk-k)")
    if tp is None:
        return _missing("overtopping", "Shiigai & Kono (1970)", coef.name, q,
                        "needs a period (give --Tp)")
    return _row("overtopping", "Shiigai & Kono (1970)", coef.name, q,
                lambda: shiigai_kono1970(Hm0, tp, Rc, coefficients=coef),
                notes=tp_note + ("Regular-wave method applied with H0 = Hm0, T = Tp, cosine "
                                 "history.",))


def _sloping_runup(Hm0: float, Tm10: float, cot: float, tp: float | None, h: float | None,
                   gf: float, gb: float, gbeta: float, tp_note: tuple[str, ...],
                   hs_note: tuple[str, ...]) -> list[Row]:
    rows: list[Row] = []
    m = "m"
    gamma_h = 1.0 if h is None else float(gamma_h_vdmj1995(h, Hm0))
    rows += _vdmj_rows("runup", m, tp is None, tp_note + hs_note,
                       lambda vs: vandermeer_janssen1995_runup(
                           Hm0, tp, cot, gamma_b=gb, gamma_h=gamma_h, gamma_f=gf,
                           gamma_beta=gbeta, coefficients=vs))
    for ts in (TAW2002_MEAN, TAW2002_DESIGN):
        rows.append(_row("runup", "TAW (2002)", ts.name, m,
                         lambda ts=ts: taw2002_runup(Hm0, Tm10, cot, gamma_b=gb, gamma_f=gf,
                                                     gamma_beta=gbeta, coefficients=ts)))
    for es in (EUROTOP2018_MEAN, EUROTOP2018_DESIGN, EUROTOP2018_DESIGN_ERRATA2019):
        rows.append(_row("runup", "EurOtop (2018)", es.name, m,
                         lambda es=es: eurotop2018_runup(Hm0, Tm10, cot, gamma_b=gb, gamma_f=gf,
                                                         gamma_beta=gbeta, coefficients=es)))
    if tp is not None:
        rows.append(_row("runup", "Yamamoto & Horikawa (1992)", "YH1992-reference-study", m,
                         lambda: yamamoto_horikawa1992_runup(Hm0, tp, cot),
                         notes=tp_note + ("Regular-wave run-up R (not Ru2%) with H0 = Hm0, "
                                          "T = Tp.",)))
    return rows

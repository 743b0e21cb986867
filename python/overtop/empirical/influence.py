"""Influence (reduction) factors γ shared by Van der Meer & Janssen (1995), TAW (2002),
EurOtop (2007) and EurOtop (2018), and the roughness tables.

All functions are vectorised and return plain values (not :class:`Result` objects): a factor is an
input to a method, not a prediction. Provenance tags follow ``shared/reference/empirical.md``.
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

import numpy as np
from numpy.typing import ArrayLike

from .common import (
    FloatArray,
    FloatOrArray,
    broadcast,
    check_angle_deg,
    check_finite,
    check_nonnegative,
    check_positive,
    finish,
    surging_roughness,
)

#: γβ coefficient for run-up, 1 − 0.0022|β| (TAW 2002, EurOtop 2007/2018) [V].
GAMMA_BETA_RUNUP: float = 0.0022
#: γβ coefficient for overtopping of smooth slopes, 1 − 0.0033|β| (VdMJ 1995, TAW 2002,
#: EurOtop) [V].
GAMMA_BETA_OVERTOPPING: float = 0.0033
#: γβ coefficient for overtopping of rubble-mound slopes, 1 − 0.0063|β| (EurOtop 2018 ch. 6) [V].
#: Flag 5: packages disagree on when to use it (pyCoastal: always; breakwater: never).
GAMMA_BETA_RUBBLE: float = 0.0063


def gamma_beta(beta_deg: ArrayLike, coefficient: float = GAMMA_BETA_OVERTOPPING) -> FloatOrArray:
    """Obliquity factor γβ = 1 − c·min(|β|, 80°) (-).

    Parameters
    ----------
    beta_deg:
        Angle of wave attack to the structure normal (degrees, 0 = normal incidence,
        |β| <= 90°).
    coefficient:
        ``c``: :data:`GAMMA_BETA_OVERTOPPING` (0.0033, default), :data:`GAMMA_BETA_RUNUP`
        (0.0022) or :data:`GAMMA_BETA_RUBBLE` (0.0063).

    Source: Van der Meer & Janssen (1995); TAW (2002); EurOtop (2018) eqs 5.29/6.9 [V]. Beyond
    80° the 80° value is used.
    """
    b = np.asarray(beta_deg, dtype=float)
    check_angle_deg("beta_deg", b)
    if not (0.0 <= coefficient < 1.0 / 80.0):
        raise ValueError(f"coefficient must lie in [0, 0.0125); got {coefficient!r}")
    return finish(1.0 - coefficient * np.minimum(np.abs(b), 80.0))


def gamma_h_vdmj1995(h: ArrayLike, Hs: ArrayLike) -> FloatOrArray:
    """Shallow-foreshore factor of Van der Meer & Janssen (1995) (-).

    γh = 1 − 0.03·(4 − h/Hs)² for h/Hs < 4, else 1; ``h`` is the water depth at the toe (m),
    ``Hs`` the significant wave height at the toe (m). [M]. TAW (2002) and EurOtop dropped γh in
    favour of Hm0 and Tm-1,0 at the toe. The expression goes negative for h/Hs < 4 − √(1/0.03) ≈
    −1.8, i.e. never for a real depth; it reaches 0.52 at h/Hs = 0.
    """
    a = broadcast(h=h, Hs=Hs)
    check_nonnegative("h", a["h"], "m")
    check_positive("Hs", a["Hs"], "m")
    ratio = a["h"] / a["Hs"]
    return finish(np.where(ratio < 4.0, 1.0 - 0.03 * (4.0 - ratio) ** 2, 1.0))


def _check_berm(a: dict[str, FloatArray], *heights: str) -> None:
    """Berm input checks: B >= 0, L_berm > 0, dh finite, each of ``heights`` > 0 (all m), then
    B <= L_berm."""
    check_nonnegative("B", a["B"], "m")
    check_positive("L_berm", a["L_berm"], "m")
    check_finite("dh", a["dh"], "m")
    for name in heights:
        check_positive(name, a[name], "m")
    if np.any(a["B"] > a["L_berm"]):
        raise ValueError("B (berm width) cannot exceed L_berm (the length that contains it)")


def gamma_b_vdmj1995(
    B: ArrayLike, L_berm: ArrayLike, dh: ArrayLike, Hs: ArrayLike
) -> FloatOrArray:
    """Berm factor of Van der Meer & Janssen (1995) (-).

    γb = 1 − rB·(1 − rdh), rB = B/L_berm, rdh = 0.5·(dh/Hs)² (capped at 1), limited to
    0.6 <= γb <= 1. ``B`` berm width (m), ``L_berm`` the horizontal length of the slope section
    that contains the berm (m), ``dh`` berm depth below still water (m, sign ignored), ``Hs`` (m).
    [M]: TAW (2002) replaced rdh with a cosine form, see :func:`gamma_b_taw2002`.
    """
    a = broadcast(B=B, L_berm=L_berm, dh=dh, Hs=Hs)
    _check_berm(a, "Hs")
    rdh = np.minimum(0.5 * (a["dh"] / a["Hs"]) ** 2, 1.0)
    return finish(np.clip(1.0 - a["B"] / a["L_berm"] * (1.0 - rdh), 0.6, 1.0))


def gamma_b_taw2002(
    B: ArrayLike, L_berm: ArrayLike, dh: ArrayLike, Hm0: ArrayLike, z2: ArrayLike
) -> FloatOrArray:
    """Berm factor of TAW (2002) / EurOtop (2007) (-).

    γb = 1 − (B/L_berm)(1 − rdh), limited to 0.6–1, with
    rdh = 0.5 − 0.5 cos(π dh/x): x = 2 Hm0 for a berm below still water (``dh >= 0``) and
    x = z2% for a berm above it (``dh < 0``, using |dh|); rdh = 1 when dh > 2 Hm0 or dh < −z2%
    (the berm is out of reach). ``dh`` is the berm depth below still water (m, negative above),
    ``z2`` the 2 % run-up on the unbermed slope (m). [V structure, TAW 2002].
    """
    a = broadcast(B=B, L_berm=L_berm, dh=dh, Hm0=Hm0, z2=z2)
    _check_berm(a, "Hm0", "z2")
    x = np.where(a["dh"] >= 0, 2.0 * a["Hm0"], a["z2"])
    ratio = np.abs(a["dh"]) / x
    rdh = np.where(ratio >= 1.0, 1.0, 0.5 - 0.5 * np.cos(np.pi * np.minimum(ratio, 1.0)))
    return finish(np.clip(1.0 - a["B"] / a["L_berm"] * (1.0 - rdh), 0.6, 1.0))


def gamma_v_taw2002(alpha_wall_deg: ArrayLike) -> FloatOrArray:
    """Factor for a vertical or steep wall on top of a slope, TAW (2002) (-).

    γv = 1.35 − 0.0078·α_wall for 45° <= α_wall <= 90°, 1 below 45° (α_wall in degrees). [V].
    """
    a = np.asarray(alpha_wall_deg, dtype=float)
    check_finite("alpha_wall_deg", a, "°")
    if np.any((a < 0) | (a > 90)):
        raise ValueError("alpha_wall_deg must lie in [0, 90] degrees")
    return finish(np.where(a >= 45.0, 1.35 - 0.0078 * a, 1.0))


def gamma_f_surging(gamma_f: ArrayLike, xi: ArrayLike) -> FloatOrArray:
    """Roughness factor for the run-up maximum, γf,surging (-), TAW (2002) / EurOtop.

    γf,surging = γf + (ξ − 1.8)(1 − γf)/8.2 for ξ > 1.8 (else γf), capped at 1 (reached at
    ξ = 10). ``xi`` is ξ_m-1,0. [V].
    """
    a = broadcast(gamma_f=gamma_f, xi=xi)
    check_positive("gamma_f", a["gamma_f"])
    check_positive("xi", a["xi"])
    return finish(surging_roughness(a["gamma_f"], a["xi"]))


#: γf of smooth and block revetments, EurOtop (2007) Table 5.2 [M].
GAMMA_F_SMOOTH_EUROTOP2007: Mapping[str, float] = MappingProxyType(
    {
        "concrete": 1.0,
        "asphalt": 1.0,
        "closed concrete blocks": 1.0,
        "grass": 1.0,
        "basalt": 0.90,
        "small blocks over 1/25 of the surface": 0.85,
        "small blocks over 1/9 of the surface": 0.80,
        "1/4 of the setting raised 10 cm": 0.90,
        "ribs": 0.75,
    }
)

#: γf of rubble armour, EurOtop (2007) Table 6.2 [M] (the same numbers in two public packages).
GAMMA_F_RUBBLE_EUROTOP2007: Mapping[str, float] = MappingProxyType(
    {
        "rock, 1 layer, impermeable core": 0.60,
        "rock, 1 layer, permeable core": 0.45,
        "rock, 2 layers, impermeable core": 0.55,
        "rock, 2 layers, permeable core": 0.40,
        "cubes, 1 layer, flat": 0.49,
        "cubes, 2 layers, random": 0.47,
        "tetrapods": 0.38,
        "Xbloc / Core-Loc / Accropode II": 0.44,
    }
)

#: Owen's roughness coefficient r: typical ranges (low, high) [M]. Owen's own table may differ
#: slightly from the TAW-type γf lists.
OWEN_ROUGHNESS: Mapping[str, tuple[float, float]] = MappingProxyType(
    {
        "smooth concrete, asphalt, closed blocks": (1.0, 1.0),
        "grass": (0.9, 1.0),
        "rock, 1 layer on impermeable base": (0.55, 0.6),
        "rock, 2 or more layers": (0.5, 0.55),
    }
)

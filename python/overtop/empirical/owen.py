"""Owen (1980): mean overtopping of smooth, straight, impermeable slopes, with Owen's own
coefficient table ("Owen1980") and the Besley (1999) refit ("Besley1999") as separate sets.

Q* = A·exp(−B·R*/r), Q* = q/(g Hs Tm), R* = Rc/(Tm √(g Hs)).

Provenance: [V] formula (CoastalSEA muiAppLib ``otop_Q.m``), [V/M] coefficients. Flag 1 of
``shared/reference/empirical.md``: the table printed in the reference study is Besley's, not
Owen's; the two are never mixed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from .common import (
    G,
    OvertoppingResult,
    ValidityReport,
    broadcast,
    check_factor,
    check_inputs,
    labels,
    make_result,
    resolve_set,
    wave_steepness,
)

METHOD = "Owen (1980)"


@dataclass(frozen=True)
class OwenCoefficients:
    """One table of Owen-type coefficients A(cot α), B(cot α) for simple slopes.

    Between tabulated slopes A and B are interpolated linearly in cot α; outside the table the
    method has no coefficients (``ValueError``).
    """

    name: str
    cot_alpha: tuple[float, ...]
    A: tuple[float, ...]
    B: tuple[float, ...]
    provenance: str
    citation: str

    def __post_init__(self) -> None:
        n = len(self.cot_alpha)
        if n < 2 or len(self.A) != n or len(self.B) != n:
            raise ValueError(f"{self.name}: cot_alpha, A and B need the same length >= 2")
        if any(b <= a for a, b in zip(self.cot_alpha, self.cot_alpha[1:], strict=False)):
            raise ValueError(f"{self.name}: cot_alpha must increase")

    def at(self, cot_alpha: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Return (A, B) for each cot α, interpolating linearly between table rows."""
        cot = np.asarray(cot_alpha, dtype=float)
        lo, hi = self.cot_alpha[0], self.cot_alpha[-1]
        bad = (cot < lo - 1e-12) | (cot > hi + 1e-12)
        if np.any(bad):
            raise ValueError(
                f"cot_alpha = {cot[bad].flat[0]:.4g} lies outside the {self.name} table "
                f"(1:{lo:g} to 1:{hi:g}); the method has no coefficients there"
            )
        return (
            np.interp(cot, self.cot_alpha, self.A),
            np.interp(cot, self.cot_alpha, self.B),
        )

    def covers(self, cot_alpha: float) -> bool:
        """Whether the table covers this slope."""
        return self.cot_alpha[0] - 1e-12 <= cot_alpha <= self.cot_alpha[-1] + 1e-12


#: Owen (1980), HR Wallingford Report EX 924, simple slopes (berm width 0), as transcribed in the
#: public CoastalSEA muiAppLib code ``coeff_AB.m`` [V/M]. The CEM Table VI-5-8 rounds these.
OWEN1980 = OwenCoefficients(
    name="Owen1980",
    cot_alpha=(1.0, 2.0, 3.0, 4.0, 5.0),
    A=(0.0079, 0.0125, 0.0163, 0.0192, 0.0220),
    B=(20.12, 22.06, 31.9, 47.0, 65.2),
    provenance="[V/M] Owen (1980) EX 924 simple-slope table as transcribed in CoastalSEA "
    "muiAppLib coeff_AB.m",
    citation="Owen, M.W. (1980). Design of seawalls allowing for wave overtopping. Report EX 924, "
    "Hydraulics Research Station, Wallingford.",
)

#: Besley (1999), EA R&D Technical Report W178 refit of Owen's data; the table printed in the
#: reference study [M] (W178 itself not read).
BESLEY1999 = OwenCoefficients(
    name="Besley1999",
    cot_alpha=(1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0),
    A=(7.94e-3, 8.84e-3, 9.39e-3, 1.03e-2, 1.09e-2, 1.12e-2, 1.16e-2, 1.20e-2, 1.31e-2),
    B=(20.1, 19.9, 21.6, 24.5, 28.7, 34.1, 41.0, 47.7, 55.6),
    provenance="[M] Besley (1999) W178 table as printed in the reference study (W178 not read)",
    citation="Besley, P. (1999). Overtopping of seawalls - design and assessment manual. R&D "
    "Technical Report W178, Environment Agency, Bristol.",
)

OWEN_SETS: dict[str, OwenCoefficients] = {s.name: s for s in (OWEN1980, BESLEY1999)}


def owen1980(
    Hs: ArrayLike,
    Tm: ArrayLike,
    Rc: ArrayLike,
    cot_alpha: ArrayLike,
    *,
    r: ArrayLike = 1.0,
    coefficients: OwenCoefficients | str = OWEN1980,
) -> OvertoppingResult:
    """Mean overtopping discharge of a smooth straight slope after Owen (1980).

    q = A · g · Hs · Tm · exp(−B · R*/r),  R* = Rc/(Tm √(g Hs)) = (Rc/Hs)·√(s_m/(2π)).

    Parameters
    ----------
    Hs:
        Significant wave height at the toe (m).
    Tm:
        Mean zero-crossing period at the toe, ≈ Tm02 (s). Not Tp, not Tm-1,0.
    Rc:
        Crest freeboard above still water (m).
    cot_alpha:
        Seaward slope as cot α (a slope 1:3 is 3), within the coefficient table (1:1 to 1:5).
    r:
        Owen's roughness coefficient (1 for smooth; it divides the exponent), see
        :data:`overtop.empirical.influence.OWEN_ROUGHNESS`.
    coefficients:
        :data:`OWEN1980` (default) or :data:`BESLEY1999`, or their names. Never mixed.

    Returns
    -------
    OvertoppingResult
        ``q`` in m³/s per m; groups ``Q*``, ``R*``, ``s_m``, ``A``, ``B``; branch ``"table"`` at a
        tabulated slope, ``"interpolated"`` between rows.

    Validity [M]: 0.05 < R* < 0.30; Owen's tests had s_m ≈ 0.035 to 0.055; simple or bermed
    impermeable seawalls, not complex profiles or return walls. Outside: ``ValidityWarning``.

    Provenance: [V] formula, [V/M] coefficients. Owen, M.W. (1980), Report EX 924, HR Wallingford;
    Besley, P. (1999), EA R&D Technical Report W178.
    """
    coef: OwenCoefficients = resolve_set(coefficients, OWEN_SETS, "Owen")
    a = broadcast(Hs=Hs, Tm=Tm, Rc=Rc, cot_alpha=cot_alpha, r=r)
    check_inputs(a, heights=("Hs",), periods=("Tm",), levels=("Rc",), slopes=("cot_alpha",))
    report = ValidityReport(f"{METHOD} [{coef.name}]")
    check_factor("r", a["r"], report, lo=0.5)

    A, B = coef.at(a["cot_alpha"])
    r_star = a["Rc"] / (a["Tm"] * np.sqrt(G * a["Hs"]))
    q_star = A * np.exp(-B * r_star / a["r"])
    q = q_star * G * a["Hs"] * a["Tm"]
    s_m = wave_steepness(a["Hs"], a["Tm"])

    report.outside("R* = Rc/(Tm*sqrt(g*Hs))", r_star, 0.05, 0.30)
    report.outside("s_m = 2*pi*Hs/(g*Tm^2)", s_m, 0.035, 0.055, what="Owen's tested steepness")
    report.when(a["Rc"] < 0, "negative freeboard is outside the method")

    on_row = np.isin(a["cot_alpha"], coef.cot_alpha)
    branch = labels(q.shape, "interpolated")
    branch[on_row] = "table"
    return make_result(
        OvertoppingResult, report, METHOD, coef.name, "q", "m3/s/m", q,
        groups={"Q*": q_star, "R*": r_star, "s_m": s_m, "A": A, "B": B}, branch=branch,
        provenance=coef.provenance, citation=coef.citation,
        notes=(
            "Flag 1: Owen1980 and Besley1999 are different refits of the same data; "
            "never mix them.",
        ))

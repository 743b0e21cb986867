"""Shiigai & Kono (1970): weir analogy for wave overtopping, **as stated in the reference study**
(``shared/reference/seed_study.md`` §5; the original constants were not read, ``empirical.md`` §8).

While the water level at the wall z(t) exceeds the crest level z0 = Rc, the crest acts as a
sharp-crested weir:

    q(t) = (2/3)·m·√(2g)·(z(t) − Rc)^(3/2),  z(t) = z_m·F(t),  z_m = k·H0,

i.e. q(t) = (2/3)·m·√(2g (k H0)³)·[F(t) − Rc/(k H0)]^(3/2) for F(t) >= Rc/z_m, else 0, and the
volume of one wave is V = ∫ q dt. m (discharge coefficient) and k = z_m/H0 are constant over the
wave; the study gives no values, so both are required parameters. The time history F(t) is not
fixed by the study either: a cosine, a linear fall and a symmetric triangle are offered, or any
function.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from .common import (
    FloatArray,
    G,
    OvertoppingResult,
    ValidityReport,
    broadcast,
    check_inputs,
    check_positive,
    finish,
    labels,
    make_result,
)

METHOD = "Shiigai & Kono (1970)"
CITATION = (
    "Shi-igai, H. & Kono, T. (1970). Analytical approach on wave overtopping on levees. Proc. "
    "12th ICCE, Washington DC, ASCE, pp. 563-573; Kikkawa, Shi-igai & Kono (1968), Coastal "
    "Engineering in Japan 11, 107-115 (as stated in the reference study)."
)


@dataclass(frozen=True)
class ShiigaiKonoCoefficients:
    """Weir discharge coefficient ``m`` (-) and ``k`` = z_m/H0 (-), the peak water level at the
    wall over the wave height. No published values were available: name your source."""

    m: float
    k: float
    name: str = "user"
    provenance: str = "[R] user-supplied m and k (no published values in the reference)"

    def __post_init__(self) -> None:
        if not (np.isfinite(self.m) and self.m > 0):
            raise ValueError(f"m (discharge coefficient) must be finite and > 0; got {self.m!r}")
        if not (np.isfinite(self.k) and self.k > 0):
            raise ValueError(f"k (= z_m/H0) must be finite and > 0; got {self.k!r}")


History = Literal["cosine", "linear", "triangle"]

_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(96)


def _gauss(f: Callable[[FloatArray], FloatArray], lo: FloatArray, hi: FloatArray,
           panels: int = 4) -> FloatArray:
    """∫_lo^hi f dt, composite Gauss–Legendre, vectorised over the shapes of lo and hi."""
    lo = np.asarray(lo, dtype=float)[..., None]
    hi = np.asarray(hi, dtype=float)[..., None]
    total = np.zeros(np.broadcast(lo, hi).shape[:-1])
    for p in range(panels):
        a = lo + (hi - lo) * p / panels
        b = lo + (hi - lo) * (p + 1) / panels
        t = 0.5 * (b - a) * _NODES + 0.5 * (a + b)
        total = total + np.sum(f(t) * _WEIGHTS, axis=-1) * 0.5 * (b - a)[..., 0]
    return total


def weir_integral(
    r: ArrayLike,
    T: ArrayLike,
    history: History | Callable[[FloatArray], FloatArray] = "cosine",
    tau: ArrayLike | None = None,
) -> FloatArray:
    """I = ∫ max(F(t) − r, 0)^(3/2) dt (s) over one wave, for r = Rc/z_m.

    ``"cosine"``: F = cos(2πt/T); ``"linear"``: F = 1 − t/τ on 0 <= t <= τ (one fall),
    I = (2/5)·τ·[(1 − r)^(5/2) − max(−r, 0)^(5/2)]; ``"triangle"``: F = 1 − |t|/τ on |t| <= τ
    (base 2τ), twice the linear value; a callable F(t) is integrated over 0 <= t <= T.
    """
    rr = np.asarray(r, dtype=float)
    TT = np.asarray(T, dtype=float)
    if history in ("linear", "triangle"):
        if tau is None:
            raise ValueError(f"tau (s) is needed for history={history!r}")
        ta = np.asarray(tau, dtype=float)
        check_positive("tau", ta, "s")
        lin = 0.4 * ta * (np.clip(1.0 - rr, 0.0, None) ** 2.5 - np.clip(-rr, 0.0, None) ** 2.5)
        return lin if history == "linear" else 2.0 * lin
    if history == "cosine":
        phi1 = np.arccos(np.clip(rr, -1.0, 1.0))
        t1 = TT * phi1 / (2.0 * np.pi)
        rb = rr[..., None]
        Tb = TT[..., None]
        return 2.0 * _gauss(
            lambda t: np.clip(np.cos(2.0 * np.pi * t / Tb) - rb, 0.0, None) ** 1.5,
            np.zeros_like(t1), t1)
    if callable(history):
        rb = rr[..., None]
        return _gauss(lambda t: np.clip(np.asarray(history(t), dtype=float) - rb, 0.0, None)
                      ** 1.5, np.zeros_like(TT), TT, panels=64)
    raise ValueError(f"history must be 'cosine', 'linear', 'triangle' or a function; got "
                     f"{history!r}")


def shiigai_kono1970(
    H0: ArrayLike,
    T: ArrayLike,
    Rc: ArrayLike,
    *,
    coefficients: ShiigaiKonoCoefficients,
    history: History | Callable[[FloatArray], FloatArray] = "cosine",
    tau: ArrayLike | None = None,
) -> OvertoppingResult:
    """Overtopping volume per wave and mean discharge by the Shiigai & Kono (1970) weir analogy,
    as stated in the reference study.

    V = (2/3)·m·√(2g)·z_m^(3/2)·∫ max(F(t) − Rc/z_m, 0)^(3/2) dt,  z_m = k·H0,  q = V/T.

    Parameters
    ----------
    H0:
        Wave height (m) that sets z_m = k·H0.
    T:
        Wave period (s); q = V/T (one event per wave).
    Rc:
        Crest level above still water z0 (m).
    coefficients:
        Required :class:`ShiigaiKonoCoefficients` (m, k).
    history:
        F(t): ``"cosine"`` (default, F = cos(2πt/T)), ``"linear"`` (one linear fall over
        ``tau``: V = (4/15)·m·√(2g)·τ·z_m^(3/2)·(1 − Rc/z_m)^(5/2)), ``"triangle"``
        (symmetric, base 2τ: twice the linear volume) or a function of t on [0, T].
    tau:
        Duration of the linear fall (s), for ``"linear"`` and ``"triangle"``.

    Returns
    -------
    OvertoppingResult
        ``q`` (m³/s per m); ``extras["V"]`` (m³/m per wave); groups ``Rc/z_m``, ``V*`` =
        V/(m √(2g) z_m^(3/2) T); branch ``"overtopping"`` or ``"none: Rc >= z_m"``.
        Provenance [R].
    """
    coef = coefficients
    a = broadcast(H0=H0, T=T, Rc=Rc)
    check_inputs(a, heights=("H0",), periods=("T",), levels=("Rc",))
    report = ValidityReport(f"{METHOD} [{coef.name}]")
    z_m = coef.k * a["H0"]
    r = a["Rc"] / z_m
    integral = weir_integral(r, a["T"], history, tau)
    V = (2.0 / 3.0) * coef.m * np.sqrt(2.0 * G) * z_m**1.5 * integral
    q = V / a["T"]
    report.when(a["Rc"] < 0, "a crest below still water is outside the weir analogy")
    if tau is not None and history in ("linear", "triangle"):
        span = np.asarray(tau, dtype=float) * (2.0 if history == "triangle" else 1.0)
        report.when(span > a["T"], "the overtopping event (tau) is longer than the wave period")
    branch = labels(q.shape, "overtopping")
    branch[r >= 1.0] = "none: Rc >= z_m"
    hist = history if isinstance(history, str) else "user function"
    return make_result(
        OvertoppingResult, report, METHOD, coef.name, "q", "m3/s/m", q,
        groups={"Rc/z_m": r,
                "V*": V / (coef.m * np.sqrt(2 * G) * z_m**1.5 * a["T"])},
        branch=branch, provenance=coef.provenance, citation=CITATION,
        notes=(f"As stated in the reference study; water-level history: {hist}; m = {coef.m:g}, "
               f"k = {coef.k:g}.",),
        extras={"V": finish(V), "z_m": finish(z_m)})

"""Shared machinery of the empirical methods: result types, validity reports, input checks,
slope parsing and the wave-parameter helpers every method uses.

Conventions (``docs/empirical.md``):

* SI units throughout: heights and freeboards in m, periods in s, discharges in m³/s per metre of
  crest (``q``; multiply by 1000 for l/s per m), volumes in m³ per metre, angles in degrees where an
  argument says ``_deg``.
* Every input is converted with :func:`numpy.asarray` and broadcast, so every function is
  vectorised; scalar inputs give numpy scalars back.
* Impossible input (a negative wave height, a zero period, a slope written wrongly) raises
  :class:`ValueError` naming the argument. Input outside a method's fitted range gives a
  :class:`ValidityWarning` and a message in the result's ``validity`` list; the value is still
  computed.
"""

from __future__ import annotations

import math
import re
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

#: Gravitational acceleration used by every method (m/s²), as in the reference test vectors.
G: float = 9.81

FloatArray = NDArray[np.float64]
#: What functions return for one quantity: a numpy scalar for scalar input, else an array.
FloatOrArray = Any


class ValidityWarning(UserWarning):
    """Input lies outside the range in which a method was fitted or verified.

    The value is still computed and the reason is also stored in ``Result.validity``.
    """


# --------------------------------------------------------------------------------------------
# Result types
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Result:
    """Outcome of one empirical method.

    Attributes
    ----------
    method:
        Human-readable method name with its year, e.g. ``"Owen (1980)"``.
    coefficients:
        Name of the coefficient set used, e.g. ``"Besley1999"`` or ``"EurOtop2018-mean"``.
    quantity, unit:
        What ``value`` is (``"q"``, ``"Ru2%"``, ``"R"``, ``"V"``) and its SI unit.
    value:
        The dimensional result.
    groups:
        Dimensionless groups used by the method (``"Q"``, ``"R*"``, ``"xi"``, ...).
    branch:
        Which branch of the method produced each value (``str`` for scalar input, an array of
        ``str`` otherwise).
    validity:
        Messages for inputs outside the fitted range (each was also issued as a
        :class:`ValidityWarning`). Empty when every input is inside.
    provenance:
        ``"[V]"``, ``"[M]"`` or ``"[R]"`` tag of ``shared/reference/empirical.md``: verified,
        memory/secondary, reconstruction.
    citation:
        The paper or manual.
    notes:
        Standing caveats of the method or coefficient set (flags where sources disagree,
        unverified constants). Not warnings.
    extras:
        Further dimensional outputs (for instance the volume per wave of a weir method).
    """

    method: str
    coefficients: str
    quantity: str
    unit: str
    value: FloatOrArray
    groups: Mapping[str, FloatOrArray]
    branch: str | NDArray[np.str_]
    validity: tuple[str, ...]
    provenance: str
    citation: str
    notes: tuple[str, ...] = ()
    extras: Mapping[str, FloatOrArray] = field(default_factory=dict)

    def summary(self) -> dict[str, Any]:
        """A JSON-friendly dictionary of the result (arrays become lists)."""

        def plain(x: Any) -> Any:
            if isinstance(x, np.ndarray):
                return x.tolist()
            if isinstance(x, np.generic):
                return x.item()
            return x

        return {
            "method": self.method,
            "coefficients": self.coefficients,
            "quantity": self.quantity,
            "unit": self.unit,
            "value": plain(self.value),
            "groups": {k: plain(v) for k, v in self.groups.items()},
            "branch": plain(self.branch),
            "validity": list(self.validity),
            "provenance": self.provenance,
            "citation": self.citation,
            "notes": list(self.notes),
            "extras": {k: plain(v) for k, v in self.extras.items()},
        }


@dataclass(frozen=True)
class OvertoppingResult(Result):
    """Mean overtopping discharge ``q`` (m³/s per m of crest)."""

    @property
    def q(self) -> FloatOrArray:
        """Mean overtopping discharge (m³/s per m)."""
        return self.value

    @property
    def q_lps(self) -> FloatOrArray:
        """Mean overtopping discharge in l/s per m."""
        return self.value * 1000.0


@dataclass(frozen=True)
class RunupResult(Result):
    """Run-up level ``R`` above still water (m): Ru2% for irregular waves, the maximum for
    solitary waves."""

    @property
    def R(self) -> FloatOrArray:
        """Run-up height above still water level (m)."""
        return self.value


@dataclass(frozen=True)
class VolumeResult(Result):
    """Overtopped volume of one wave ``V`` (m³ per m of crest)."""

    @property
    def V(self) -> FloatOrArray:
        """Overtopped volume per metre of crest (m³/m)."""
        return self.value


# --------------------------------------------------------------------------------------------
# Arrays and outputs
# --------------------------------------------------------------------------------------------


def broadcast(**arrays: ArrayLike) -> dict[str, FloatArray]:
    """Convert every argument to a float array and broadcast them to one shape.

    Raises ``ValueError`` naming the arguments when the shapes are incompatible.
    """
    names = list(arrays)
    converted = []
    for name in names:
        try:
            converted.append(np.asarray(arrays[name], dtype=float))
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{name} must be a number or an array of numbers") from exc
    try:
        out = np.broadcast_arrays(*converted)
    except ValueError as exc:
        shapes = ", ".join(f"{n}{np.shape(a)}" for n, a in zip(names, converted, strict=True))
        raise ValueError(f"input shapes do not broadcast: {shapes}") from exc
    return {n: np.array(a, dtype=float) for n, a in zip(names, out, strict=True)}


def finish(x: ArrayLike) -> FloatOrArray:
    """Return a numpy scalar for a 0-d array, else the array itself."""
    a = np.asarray(x)
    return a[()] if a.ndim == 0 else a


def finish_branch(labels: NDArray[np.str_]) -> str | NDArray[np.str_]:
    """Return a plain ``str`` for a 0-d label array, else the array."""
    a = np.asarray(labels)
    return str(a[()]) if a.ndim == 0 else a


def finish_groups(groups: Mapping[str, ArrayLike]) -> dict[str, FloatOrArray]:
    """Apply :func:`finish` to every value of a groups dictionary."""
    return {k: finish(v) for k, v in groups.items()}


def labels(shape: tuple[int, ...], default: str) -> NDArray[np.str_]:
    """An array of branch labels, wide enough for every label used in this package."""
    return np.full(shape, default, dtype="<U48")


# --------------------------------------------------------------------------------------------
# Input checks (ValueError for impossible input)
# --------------------------------------------------------------------------------------------


def _first_bad(x: FloatArray, bad: NDArray[np.bool_]) -> str:
    n = int(np.count_nonzero(bad))
    first = x[bad].flat[0]
    return f"got {float(first)!r}" + (f" ({n} values)" if x.size > 1 else "")


def check_finite(name: str, x: FloatArray, unit: str = "") -> None:
    """Raise ``ValueError`` unless every value of ``x`` is finite."""
    bad = ~np.isfinite(x)
    if np.any(bad):
        raise ValueError(f"{name} must be finite{_unit(unit)}; {_first_bad(x, bad)}")


def check_positive(name: str, x: FloatArray, unit: str = "") -> None:
    """Raise ``ValueError`` unless every value of ``x`` is finite and > 0."""
    bad = ~(np.isfinite(x) & (x > 0))
    if np.any(bad):
        raise ValueError(f"{name} must be finite and > 0{_unit(unit)}; {_first_bad(x, bad)}")


def check_nonnegative(name: str, x: FloatArray, unit: str = "") -> None:
    """Raise ``ValueError`` unless every value of ``x`` is finite and >= 0."""
    bad = ~(np.isfinite(x) & (x >= 0))
    if np.any(bad):
        raise ValueError(f"{name} must be finite and >= 0{_unit(unit)}; {_first_bad(x, bad)}")


def check_cot(name: str, cot: FloatArray, *, allow_vertical: bool = False) -> None:
    """Check a slope given as cot α (horizontal/vertical, a slope 1:3 is ``cot = 3``).

    ``cot = 0`` is a vertical wall and is accepted only with ``allow_vertical``; sloping-structure
    formulas must be sent to the vertical-wall functions instead.
    """
    check_finite(name, cot)
    if allow_vertical:
        check_nonnegative(name, cot)
    else:
        bad = ~(cot > 0)
        if np.any(bad):
            raise ValueError(
                f"{name} must be > 0 (cot α of a sloping structure; a slope 1:3 is {name}=3, a "
                f"vertical wall has its own functions); {_first_bad(cot, bad)}"
            )


def check_factor(name: str, x: FloatArray, report: ValidityReport, lo: float = 0.4) -> None:
    """Check a reduction (influence) factor γ.

    ``γ <= 0`` or a non-finite value is impossible (``ValueError``); values outside
    ``[lo, 1]`` are outside the range the methods were fitted for (a validity message).
    """
    check_positive(name, x)
    report.outside(name, x, lo, 1.0)


def check_angle_deg(name: str, beta: FloatArray) -> None:
    """Check a wave obliquity in degrees: finite with |β| <= 90°."""
    check_finite(name, beta, "°")
    bad = np.abs(beta) > 90.0
    if np.any(bad):
        raise ValueError(
            f"{name} is the angle of wave attack to the structure normal and must satisfy "
            f"|{name}| <= 90°; {_first_bad(beta, bad)}"
        )


def _unit(unit: str) -> str:
    return f" ({unit})" if unit else ""


# --------------------------------------------------------------------------------------------
# Validity report (ValidityWarning outside the fitted range)
# --------------------------------------------------------------------------------------------


class ValidityReport:
    """Collects validity messages for one method call and issues them as warnings.

    Create one per call, record range checks with :meth:`outside` / :meth:`add`, and call
    :meth:`emit` once at the end; it warns and returns the messages for ``Result.validity``.
    """

    def __init__(self, method: str) -> None:
        self.method = method
        self._messages: list[str] = []

    def add(self, message: str) -> None:
        """Record one message (prefixed with the method name when emitted)."""
        if message not in self._messages:
            self._messages.append(message)

    def when(self, condition: ArrayLike, message: str) -> None:
        """Record ``message`` if any element of ``condition`` is true."""
        cond = np.asarray(condition, dtype=bool)
        if np.any(cond):
            count = int(np.count_nonzero(cond))
            suffix = f" ({count} of {cond.size} inputs)" if cond.size > 1 else ""
            self.add(message + suffix)

    def outside(
        self,
        name: str,
        x: ArrayLike,
        lo: float | None,
        hi: float | None,
        *,
        what: str = "the fitted range",
    ) -> None:
        """Record a message if any element of ``x`` lies outside ``[lo, hi]``."""
        a = np.asarray(x, dtype=float)
        bad = np.zeros(a.shape, dtype=bool)
        if lo is not None:
            bad |= a < lo
        if hi is not None:
            bad |= a > hi
        if np.any(bad):
            lo_s = _fmt(lo) if lo is not None else "-inf"
            hi_s = _fmt(hi) if hi is not None else "inf"
            rng = f"{lo_s} to {hi_s}"
            vals = a[bad]
            seen = _fmt(float(vals.min())) if vals.size == 1 else (
                f"{_fmt(float(vals.min()))} to {_fmt(float(vals.max()))}"
            )
            count = f" for {vals.size} of {a.size} inputs" if a.size > 1 else ""
            self.add(f"{name} = {seen} outside {what} {rng}{count}")

    def emit(self, stacklevel: int = 3) -> tuple[str, ...]:
        """Warn once per message and return all messages, each prefixed with the method."""
        out = tuple(f"{self.method}: {m}" for m in self._messages)
        for msg in out:
            warnings.warn(msg, ValidityWarning, stacklevel=stacklevel)
        return out


def _fmt(x: float) -> str:
    return f"{x:.4g}"


ResultT = TypeVar("ResultT", bound=Result)


def make_result(
    cls: type[ResultT],
    report: ValidityReport,
    method: str,
    coefficients: str,
    quantity: str,
    unit: str,
    value: ArrayLike,
    groups: Mapping[str, ArrayLike],
    branch: NDArray[np.str_],
    provenance: str,
    citation: str,
    notes: tuple[str, ...] = (),
    extras: Mapping[str, FloatOrArray] | None = None,
    *,
    stacklevel: int = 4,
) -> ResultT:
    """Build a :class:`Result` of type ``cls`` the way every method does.

    ``value``, ``groups`` and ``branch`` go through :func:`finish`, :func:`finish_groups` and
    :func:`finish_branch`; ``report`` is emitted (warnings at ``stacklevel`` counted from inside
    :meth:`ValidityReport.emit`; 4, the default, is the caller of the method calling this).
    """
    return cls(
        method=method,
        coefficients=coefficients,
        quantity=quantity,
        unit=unit,
        value=finish(value),
        groups=finish_groups(groups),
        branch=finish_branch(branch),
        validity=report.emit(stacklevel=stacklevel),
        provenance=provenance,
        citation=citation,
        notes=notes,
        extras={} if extras is None else extras,
    )


# --------------------------------------------------------------------------------------------
# Slopes
# --------------------------------------------------------------------------------------------

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_RATIO = re.compile(rf"^\s*({_NUMBER})\s*:\s*({_NUMBER})\s*$")
_KEYED = re.compile(rf"^\s*(cot|tan|deg)\s*[= ]\s*({_NUMBER})\s*$", re.IGNORECASE)
_DEG_SUFFIX = re.compile(rf"^\s*({_NUMBER})\s*(?:deg|°)\s*$", re.IGNORECASE)


def parse_slope(text: str) -> float:
    """Parse a written slope and return cot α (horizontal over vertical).

    Accepted forms:

    * ``"1:3"``: 1 vertical to 3 horizontal (the coastal-engineering convention), cot α = 3.
      The first number must be 1; a steep slope is written ``"1:0.5"``, a vertical wall ``"1:0"``.
    * ``"cot=3"``, ``"tan=0.25"``, ``"deg=30"`` (or ``"30deg"``, ``"30°"``): the angle by its
      cotangent, tangent or degrees.
    * ``"vertical"`` (cot α = 0).

    A bare number is ambiguous (cot, tan or degrees?) and raises ``ValueError``, as does
    ``"3:1"`` (write ``"1:0.333"`` or ``"tan=3"``), a horizontal or overhanging slope, or text that
    is none of the above.
    """
    if not isinstance(text, str):
        raise ValueError(
            f"slope must be a string such as '1:3', 'cot=3', 'tan=0.333' or 'vertical'; got "
            f"{text!r} (pass numbers as cot_alpha instead)"
        )
    s = text.strip()
    if s.lower() in {"vertical", "vert", "wall"}:
        return 0.0
    m = _RATIO.match(s)
    if m:
        v, h = float(m.group(1)), float(m.group(2))
        if v != 1.0:
            raise ValueError(
                f"slope {text!r}: write slopes as 1:n (1 vertical to n horizontal), e.g. '1:3'; "
                f"for {m.group(1)} vertical to {m.group(2)} horizontal write "
                f"'1:{_fmt(h / v) if v > 0 else '?'}' or 'tan={_fmt(v / h) if h > 0 else '?'}'"
            )
        if not (math.isfinite(h) and h >= 0):
            raise ValueError(f"slope {text!r}: the horizontal part n of 1:n must be >= 0")
        return h
    m = _KEYED.match(s)
    if m:
        kind, val = m.group(1).lower(), float(m.group(2))
        return _cot_from(kind, val, text)
    m = _DEG_SUFFIX.match(s)
    if m:
        return _cot_from("deg", float(m.group(1)), text)
    if re.match(rf"^\s*{_NUMBER}\s*$", s):
        raise ValueError(
            f"slope {text!r} is ambiguous: write '1:{s}', 'cot={s}', 'tan={s}' or 'deg={s}'"
        )
    raise ValueError(
        f"slope {text!r} not understood: use '1:3', 'cot=3', 'tan=0.333', 'deg=18.4' or "
        f"'vertical'"
    )


def _cot_from(kind: str, val: float, text: str) -> float:
    if kind == "cot":
        if not (math.isfinite(val) and val >= 0):
            raise ValueError(f"slope {text!r}: cot α must be finite and >= 0")
        return val
    if kind == "tan":
        if not (math.isfinite(val) and val > 0):
            raise ValueError(f"slope {text!r}: tan α must be finite and > 0 (horizontal is not a "
                             f"slope)")
        return 1.0 / val
    if not (math.isfinite(val) and 0 < val <= 90):
        raise ValueError(f"slope {text!r}: the angle must lie in (0, 90] degrees")
    return 0.0 if val == 90 else 1.0 / math.tan(math.radians(val))


def format_slope(cot: float) -> str:
    """Write cot α as ``"1:n"`` (``"vertical"`` for 0)."""
    return "vertical" if cot == 0 else f"1:{cot:.4g}"


# --------------------------------------------------------------------------------------------
# Wave parameters
# --------------------------------------------------------------------------------------------


def deep_water_wavelength(T: ArrayLike) -> FloatArray:
    """Deep-water wavelength L0 = g T²/(2π) (m) for a period T (s)."""
    t = np.asarray(T, dtype=float)
    return G * t**2 / (2.0 * np.pi)


def wave_steepness(H: ArrayLike, T: ArrayLike) -> FloatArray:
    """Deep-water wave steepness s = 2π H/(g T²) (-), for H in m and T in s."""
    return np.asarray(H, dtype=float) / deep_water_wavelength(T)


def iribarren(cot_alpha: ArrayLike, H: ArrayLike, T: ArrayLike) -> FloatArray:
    """Surf-similarity (Iribarren) number ξ = tan α/√s with s = 2πH/(gT²) (-).

    Use Tp for ξ_op (Van der Meer & Janssen), Tm-1,0 for ξ_m-1,0 (TAW 2002, EurOtop).
    """
    with np.errstate(divide="ignore"):
        tan = 1.0 / np.asarray(cot_alpha, dtype=float)
    return tan / np.sqrt(wave_steepness(H, T))


def dimensionless_discharge_scale(H: ArrayLike) -> FloatArray:
    """√(g H³) (m³/s per m): the scale of q in most formulas."""
    h = np.asarray(H, dtype=float)
    return np.sqrt(G * h**3)


# --------------------------------------------------------------------------------------------
# Coefficient sets
# --------------------------------------------------------------------------------------------


def resolve_set(value: Any, registry: Mapping[str, Any], kind: str) -> Any:
    """Return a coefficient set given either the set itself or its registered name."""
    if isinstance(value, str):
        try:
            return registry[value]
        except KeyError:
            raise ValueError(
                f"unknown {kind} coefficient set {value!r}; known: {', '.join(registry)}"
            ) from None
    return value


def check_inputs(
    a: Mapping[str, FloatArray],
    report: ValidityReport | None = None,
    *,
    heights: tuple[str, ...] = (),
    periods: tuple[str, ...] = (),
    levels: tuple[str, ...] = (),
    slopes: tuple[str, ...] = (),
    allow_vertical: bool = False,
    factors: tuple[str, ...] = (),
) -> None:
    """Check the broadcast inputs ``a`` by role.

    ``heights`` (m) and ``periods`` (s) must be > 0, ``levels`` (freeboards, m) finite,
    ``slopes`` valid cot α values, ``factors`` reduction factors (> 0; outside 0.4–1 recorded in
    ``report``).
    """
    for name in heights:
        check_positive(name, a[name], "m")
    for name in periods:
        check_positive(name, a[name], "s")
    for name in levels:
        check_finite(name, a[name], "m")
    for name in slopes:
        check_cot(name, a[name], allow_vertical=allow_vertical)
    if factors:
        if report is None:
            raise TypeError("check_inputs: factors need a report")
        for name in factors:
            check_factor(name, a[name], report)


# --------------------------------------------------------------------------------------------
# Formula pieces shared by TAW (2002) / EurOtop (2007) and EurOtop (2018)
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ZeroFreeboard:
    """Zero/negative-freeboard constants of a sloping dike (Schüttrumpf type).

    Rc = 0: Q0 = a·ξ for ξ < ``xi_switch``, Q0 = b − c/ξ³ above. Rc < 0:
    q = overflow·√(g|Rc|³) + Q0·√(g Hm0³).
    """

    a: float = 0.0537
    b: float = 0.136
    c: float = 0.226
    xi_switch: float = 2.0
    overflow: float = 0.54


def zero_freeboard_Q(xi: FloatArray, zf: ZeroFreeboard) -> FloatArray:
    """Dimensionless discharge q/√(gHm0³) at zero freeboard (see :class:`ZeroFreeboard`)."""
    with np.errstate(divide="ignore"):
        high = zf.b - zf.c / xi**3
    return np.where(xi < zf.xi_switch, zf.a * xi, high)


def overflow_q(Rc: FloatArray, zf: ZeroFreeboard) -> FloatArray:
    """Overflow part of the discharge at negative freeboard, overflow·√(g|Rc|³) (m³/s per m);
    zero for Rc >= 0."""
    return np.where(Rc < 0, zf.overflow * np.sqrt(G * np.abs(Rc) ** 3), 0.0)


def with_low_freeboard(
    big_q: FloatArray,
    xi: FloatArray,
    Hm0: FloatArray,
    Rc: FloatArray,
    zf: ZeroFreeboard,
    branch: NDArray[np.str_],
    report: ValidityReport,
    factors: tuple[FloatArray, ...],
) -> tuple[FloatArray, FloatArray]:
    """Replace the Rc <= 0 entries by the zero/negative-freeboard formulas.

    Returns (q, Q) with q in m³/s per m and Q = q/√(g Hm0³); labels ``branch`` in place and
    records in ``report`` where influence factors (``factors``) other than 1 are ignored.
    """
    scale = dimensionless_discharge_scale(Hm0)
    low = Rc <= 0
    q = np.where(low, zero_freeboard_Q(xi, zf) * scale + overflow_q(Rc, zf), big_q * scale)
    branch[Rc == 0] = "zero freeboard"
    branch[Rc < 0] = "negative freeboard"
    not_one = np.zeros(low.shape, dtype=bool)
    for f in factors:
        not_one |= f != 1
    report.when(low & not_one, "influence factors are not applied at zero/negative freeboard")
    return q, q / scale


@dataclass(frozen=True)
class RunupLaw:
    """TAW-type 2 % run-up law of a smooth slope.

    Ru2%/Hm0 = a·γb γf γβ·ξ, with a maximum pref·γf,surging·γβ·(c0 − c1/√(ξ')), where
    ξ' = γb·ξ if ``sqrt_gamma_b`` else ξ.
    """

    a: float
    pref: float
    c0: float
    c1: float
    sqrt_gamma_b: bool


def surging_roughness(gamma_f: FloatArray, xi: FloatArray) -> FloatArray:
    """γf,surging = γf + (ξ − 1.8)(1 − γf)/8.2 for ξ > 1.8 (else γf), capped at 1."""
    rising = gamma_f + (xi - 1.8) * (1.0 - gamma_f) / 8.2
    return np.where(xi > 1.8, np.minimum(rising, 1.0), gamma_f)


def taw_type_runup(
    method: str,
    coefficients: str,
    law: RunupLaw,
    *,
    Hm0: ArrayLike,
    Tm10: ArrayLike,
    cot_alpha: ArrayLike,
    gamma_b: ArrayLike,
    gamma_f: ArrayLike,
    gamma_beta: ArrayLike,
    provenance: str,
    citation: str,
    notes: tuple[str, ...] = (),
) -> RunupResult:
    """Evaluate a :class:`RunupLaw` (TAW 2002, EurOtop 2007/2018) with its checks and report.

    The maximum is applied only for ξ' >= 1: below, the expression c0 − c1/√ξ' falls below the
    rising line a second time (near ξ' ≈ 0.15, where it even turns negative), an artefact of the
    fit, not a physical limit. Validity: 0.5 <= γb ξ <= 10, 1 <= cot α <= 7.
    """
    a = broadcast(Hm0=Hm0, Tm10=Tm10, cot_alpha=cot_alpha, gamma_b=gamma_b, gamma_f=gamma_f,
                  gamma_beta=gamma_beta)
    report = ValidityReport(f"{method} run-up [{coefficients}]")
    check_inputs(a, report, heights=("Hm0",), periods=("Tm10",), slopes=("cot_alpha",),
                 factors=("gamma_b", "gamma_f", "gamma_beta"))
    gb, gf, gbeta = a["gamma_b"], a["gamma_f"], a["gamma_beta"]
    xi = iribarren(a["cot_alpha"], a["Hm0"], a["Tm10"])
    gfs = surging_roughness(gf, xi)
    rising = law.a * gb * gf * gbeta * xi
    xi_cap = gb * xi if law.sqrt_gamma_b else xi
    cap = law.pref * gfs * gbeta * (law.c0 - law.c1 / np.sqrt(xi_cap))
    at_max = (cap <= rising) & (xi_cap >= 1.0)
    ratio = np.where(at_max, cap, rising)
    report.outside("gamma_b*xi_m-1,0", gb * xi, 0.5, 10.0)
    report.outside("cot_alpha", a["cot_alpha"], 1.0, 7.0)
    branch = labels(ratio.shape, "breaking")
    branch[at_max] = "maximum"
    return make_result(
        RunupResult, report, method, coefficients, "Ru2%", "m", ratio * a["Hm0"],
        groups={"Ru2%/Hm0": ratio, "xi": xi, "gamma_f_surging": gfs}, branch=branch,
        provenance=provenance, citation=citation, notes=notes, stacklevel=5)

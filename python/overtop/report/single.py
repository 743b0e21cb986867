"""Comparison of one SPH run with the empirical formulas, and its report.

The chain, each step a function with a result dataclass:

1. :func:`structure_from_case` reads the structure from the run's case text (tomllib): the slope
   from ``[measure] runup.slope`` (two points → tan α, toe = the lower point), the crest from the
   wall polylines at ``[measure] overtopping.x`` (the highest wall point within dp/2 of it), the
   freeboard Rc = crest − still-water level, the wave type from ``[wave] type``.
2. :func:`incident_waves` analyses the record of the gauge nearest the toe (or the one asked
   for): the crest height H of a solitary wave (:func:`overtop.analysis.solitary_crest`), or
   Hm0, Tp, Tm-1,0, Tm01, Tm02 by spectral analysis (:func:`overtop.analysis.wave_spectrum`) and
   H1/3, Tz by zero-crossing for wave trains. Dry samples (NaN) are dropped and counted.
3. :func:`measured` takes the SPH run-up (film-tip criterion, with its half/double-thickness and
   highest-particle variants), the overtopped volume, the mean discharge V/duration, the peak
   discharge and, for wave trains, the 2 % run-up from the individual run-up peaks.
4. :func:`compare_run` evaluates the applicable formulas with those inputs: for solitary waves the
   run-up laws of :mod:`overtop.empirical.solitary` and the Peregrine & Williams volume fed by each
   law's run-up; otherwise every method of :func:`overtop.empirical.predict_all` (each with the
   period it needs: Owen Tm02, Van der Meer & Janssen / Hedges & Reis Tp, TAW / EurOtop Tm-1,0,
   never converted). Each comparison carries the formula's validity messages, the SPH value, the
   ratio and, where the source gives the coefficients' standard deviations, a ±1σ band.
5. :func:`write_report` writes ``<stem>.html`` (self-contained, figures embedded),
   ``<stem>.md`` and ``<stem>.csv``.

Units are SI throughout: m, s, m³/m for volumes, m³/s per m for discharges.
"""

from __future__ import annotations

import dataclasses
import math
import os
import textwrap
import tomllib
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from overtop.analysis import (
    Spectrum,
    resample_uniform,
    solitary_crest,
    wave_spectrum,
    zero_crossing,
)
from overtop.empirical import (
    EUROTOP2018_MEAN,
    TAW2002_MEAN,
    VDMJ1995_MEAN,
    Result,
    Row,
    ValidityWarning,
    eurotop2018,
    format_slope,
    gamma_h_vdmj1995,
    hall_watts1953_runup,
    li_raichlen2001_runup,
    peregrine_williams2001_volume,
    predict_all,
    seed_study_runup_power,
    seed_study_runup_quadratic,
    synolakis1987_breaking_limit,
    synolakis1987_breaking_runup,
    synolakis1987_runup,
    taw2002,
    vandermeer_janssen1995,
)
from overtop.results import Run

from .html import (
    BulletList,
    FigureBlock,
    Paragraph,
    ReportFiles,
    Section,
    Table,
    fmt,
    new_figure,
    write_report_files,
)

RunLike = Run | str | os.PathLike[str]

#: Fewer waves than this in a wave-train record: the 2 % run-up is flagged as noisy.
MIN_WAVES_FOR_R2 = 50

#: Standard deviations of the fitted coefficients where the source gives them; the ±1σ band of
#: a "mean" set is the formula with (prefactors + σ, exponent constants − σ) and the reverse.
#: EurOtop (2018) §5.3 (cross-checked with the ``breakwater`` package, ``empirical.md`` §4);
#: TAW (2002) (``empirical.md`` §3); Van der Meer & Janssen (1995) (``empirical.md`` §2, [M]).
SIGMA_BANDS: dict[str, tuple[dict[str, float], str]] = {
    "EurOtop2018-mean": (
        {"a_b": 0.003, "c_b": 0.20, "a_n": 0.0135, "c_n": 0.15},
        "±1σ: σ(0.023)=0.003, σ(2.7)=0.20, σ(0.09)=0.0135, σ(1.5)=0.15 (EurOtop 2018)",
    ),
    "TAW2002-mean": (
        {"c_b": 0.5, "c_n": 0.35},
        "±1σ: σ(4.75)=0.5, σ(2.6)=0.35 (TAW 2002)",
    ),
    "VdMJ1995-mean": (
        {"c_b": 0.55, "c_n": 0.35},
        "±1σ: σ(5.2)=0.55, σ(2.6)=0.35 (Van der Meer & Janssen 1995) [M]",
    ),
}
#: Branches of those formulas that the σ apply to.
_BAND_BRANCHES = ("breaking", "maximum", "non-breaking")


def _nan() -> float:
    return float("nan")


def load_run(run: RunLike) -> Run:
    """A :class:`~overtop.Run` from a run or the path of its HDF5 file.

    A missing file raises FileNotFoundError; a file that is not a readable run file raises
    ValueError naming it.
    """
    if isinstance(run, Run):
        return run
    try:
        return Run(run)
    except FileNotFoundError:
        raise
    except (OSError, KeyError) as exc:
        raise ValueError(f"{run}: not a readable overtop run file ({exc})") from exc


# --------------------------------------------------------------------------------------------
# structure
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Structure:
    """The scene as the formulas see it (m; x to the right, y up).

    ``slope`` is the run-up line of ``[measure]`` (toe first), ``cot_alpha`` its cot α (0 for a
    vertical line, None without a run-up slope), ``toe_depth`` the still-water depth above the
    toe, ``depth`` the offshore depth d (the run's ``wave_depth``), ``crest_x``/``crest_y`` the
    crest found on the walls at ``[measure] overtopping.x`` and ``freeboard`` Rc = crest_y − SWL.
    ``wave_type`` is ``[wave] type`` (``"none"`` without a ``[wave]`` table) and
    ``wave_height`` its nominal height.
    """

    wave_type: str
    wave_height: float | None
    still_water_level: float
    depth: float
    gauges: tuple[float, ...]
    slope: tuple[tuple[float, float], tuple[float, float]] | None
    cot_alpha: float | None
    toe_x: float | None
    toe_depth: float | None
    slope_top: float | None
    crest_x: float | None
    crest_y: float | None
    freeboard: float | None
    notes: tuple[str, ...] = ()

    @property
    def tan_alpha(self) -> float | None:
        """tan α of the slope (inf for a vertical one)."""
        if self.cot_alpha is None:
            return None
        return math.inf if self.cot_alpha == 0 else 1.0 / self.cot_alpha

    @property
    def solitary(self) -> bool:
        return self.wave_type == "solitary"

    def table(self) -> list[tuple[str, Any, str]]:
        """(quantity, value, unit) rows for reports."""
        slope = "–" if self.slope is None else (
            f"({fmt(self.slope[0][0])}, {fmt(self.slope[0][1])}) → "
            f"({fmt(self.slope[1][0])}, {fmt(self.slope[1][1])})")
        return [
            ("wave type ([wave] type)", self.wave_type, ""),
            ("nominal wave height ([wave] height)", self.wave_height, "m"),
            ("still-water level SWL", self.still_water_level, "m"),
            ("offshore depth d", self.depth, "m"),
            ("run-up slope ([measure] runup.slope)", slope, "m"),
            ("slope", "–" if self.cot_alpha is None else format_slope(self.cot_alpha), ""),
            ("tan α", self.tan_alpha, ""),
            ("toe x", self.toe_x, "m"),
            ("depth at the toe", self.toe_depth, "m"),
            ("top of the run-up slope above SWL", self.slope_top, "m"),
            ("crest x ([measure] overtopping.x)", self.crest_x, "m"),
            ("crest level (highest wall point there)", self.crest_y, "m"),
            ("crest freeboard Rc = crest − SWL", self.freeboard, "m"),
            ("gauges ([measure] gauges)", ", ".join(fmt(g) for g in self.gauges) or "–", "m"),
        ]


def _crest_height(walls: Sequence[dict[str, Any]], x: float, tol: float) -> float | None:
    """Highest point of the fixed wall polylines with |x' − x| <= tol; None if none is there."""
    best = -math.inf
    for wall in walls:
        if str(wall.get("motion", "none")) != "none":
            continue
        pts = np.asarray(wall.get("points", []), dtype=float).reshape(-1, 2)
        for (xa, ya), (xb, yb) in zip(pts[:-1], pts[1:], strict=True):
            lo, hi = min(xa, xb), max(xa, xb)
            if hi < x - tol or lo > x + tol:
                continue
            if hi - lo <= 1e-12:
                best = max(best, ya, yb)
                continue
            for xq in (max(lo, x - tol), min(hi, x + tol)):
                best = max(best, ya + (yb - ya) * (xq - xa) / (xb - xa))
    return None if best == -math.inf else float(best)


def structure_from_case(
    case_text: str,
    *,
    still_water_level: float | None = None,
    wave_depth: float | None = None,
    dp: float | None = None,
) -> Structure:
    """Reads the structure from a case's TOML text.

    ``still_water_level`` and ``wave_depth`` (m) are the engine's resolved values (the run's
    attributes); without them the highest fluid-region level and SWL − toe level are used.
    ``dp`` (m) sets the tolerance dp/2 for finding the crest at ``overtopping.x``.
    """
    try:
        case = tomllib.loads(case_text)
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"case_text: not valid TOML ({exc})") from exc
    notes: list[str] = []
    wave = case.get("wave", {})
    wave_type = str(wave.get("type", "none"))
    height = wave.get("height")
    measure = case.get("measure", {})

    swl = still_water_level
    if swl is None:
        levels = [r["level"] for r in case.get("fluid", {}).get("region", []) if "level" in r]
        if not levels:
            raise ValueError("still_water_level: not given and the case has no fluid level region")
        swl = float(max(levels))
        notes.append(f"still-water level {swl:g} m taken from the fluid regions")
    swl = float(swl)

    slope = cot = toe_x = toe_depth = slope_top = None
    runup = measure.get("runup")
    if runup is not None and "slope" in runup:
        (xa, ya), (xb, yb) = (tuple(map(float, p)) for p in runup["slope"])
        (x0, y0), (x1, y1) = sorted(((xa, ya), (xb, yb)), key=lambda p: p[1])
        slope = ((x0, y0), (x1, y1))
        dx, dy = abs(x1 - x0), y1 - y0
        if dy <= 0:
            notes.append("the run-up slope is horizontal: no slope angle")
        else:
            cot = dx / dy
        toe_x, toe_depth, slope_top = x0, swl - y0, y1 - swl
    else:
        notes.append("no [measure] runup.slope: the slope angle is unknown")

    crest_x = crest_y = rc = None
    over = measure.get("overtopping")
    if over is not None and "x" in over:
        crest_x = float(over["x"])
        tol = 0.5 * dp if dp is not None and dp > 0 else 1e-6
        crest_y = _crest_height(case.get("wall", []), crest_x, tol)
        if crest_y is None:
            notes.append(f"no wall at overtopping.x = {crest_x:g} m: the crest level is unknown")
        else:
            rc = crest_y - swl
    else:
        notes.append("no [measure] overtopping: no crest, no freeboard")

    depth = wave_depth if wave_depth is not None and wave_depth > 0 else None
    if depth is None and wave.get("depth"):
        depth = float(wave["depth"])
    if depth is None:
        depth = toe_depth if toe_depth is not None and toe_depth > 0 else swl
    gauges = tuple(float(g) for g in measure.get("gauges", []))
    return Structure(
        wave_type=wave_type,
        wave_height=None if height is None else float(height),
        still_water_level=swl,
        depth=float(depth),
        gauges=gauges,
        slope=slope,
        cot_alpha=cot,
        toe_x=toe_x,
        toe_depth=toe_depth,
        slope_top=slope_top,
        crest_x=crest_x,
        crest_y=crest_y,
        freeboard=rc,
        notes=tuple(notes),
    )


def run_structure(run: RunLike) -> Structure:
    """:func:`structure_from_case` with the run's case text, SWL, wave depth and dp."""
    r = load_run(run)
    if not r.case_text:
        raise ValueError(f"{r.path}: the run file holds no case_text")
    return structure_from_case(
        r.case_text,
        still_water_level=_attr_float(r, "still_water_level"),
        wave_depth=_attr_float(r, "wave_depth"),
        dp=_attr_float(r, "dp"),
    )


def _attr_float(run: Run, key: str) -> float | None:
    v = run.attrs.get(key)
    try:
        f = float(v)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return None
    return f if math.isfinite(f) else None


# --------------------------------------------------------------------------------------------
# incident waves
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class IncidentWaves:
    """Wave parameters from one gauge's record, in the window [t_start, t_end] (s).

    ``method`` is ``"solitary crest"`` (``H`` and ``crest_time`` set) or ``"spectral"`` (Hm0,
    Tp, Tm-1,0, Tm01, Tm02, and the zero-crossing H1/3, Tz, n_waves when the record has two
    down-crossings). ``n_dry`` samples of the gauge were NaN (dry) and were dropped.
    """

    gauge: int
    gauge_x: float
    method: str
    t_start: float
    t_end: float
    n_samples: int
    n_dry: int
    H: float = field(default_factory=_nan)
    crest_time: float = field(default_factory=_nan)
    hm0: float = field(default_factory=_nan)
    tp: float = field(default_factory=_nan)
    tm_minus1_0: float = field(default_factory=_nan)
    tm01: float = field(default_factory=_nan)
    tm02: float = field(default_factory=_nan)
    h_third: float = field(default_factory=_nan)
    t_mean: float = field(default_factory=_nan)
    n_waves: int = 0
    notes: tuple[str, ...] = ()
    spectrum: Spectrum | None = field(default=None, repr=False, compare=False)

    def table(self) -> list[tuple[str, Any, str]]:
        rows: list[tuple[str, Any, str]] = [
            ("gauge (index, x)", f"{self.gauge} at x = {fmt(self.gauge_x)} m", ""),
            ("method", self.method, ""),
            ("record window", f"{fmt(self.t_start)} – {fmt(self.t_end)}", "s"),
            ("samples used / dry (NaN) dropped", f"{self.n_samples} / {self.n_dry}", ""),
        ]
        if self.method == "solitary crest":
            rows += [("crest height H above SWL", self.H, "m"),
                     ("crest time", self.crest_time, "s")]
        else:
            rows += [("Hm0 = 4√m0", self.hm0, "m"), ("Tp", self.tp, "s"),
                     ("Tm-1,0 = m-1/m0", self.tm_minus1_0, "s"), ("Tm01 = m0/m1", self.tm01, "s"),
                     ("Tm02 = √(m0/m2)", self.tm02, "s"),
                     ("H1/3 (zero-down-crossing)", self.h_third, "m"),
                     ("Tz (mean zero-crossing period)", self.t_mean, "s"),
                     ("waves (zero-down-crossing)", self.n_waves, "")]
        return rows


def choose_gauge(gauge_x: Sequence[float], toe_x: float | None, gauge: int | None = None) -> int:
    """Index of the gauge to analyse: ``gauge`` if given (negative counts from the end), else
    the gauge nearest the toe, else the first."""
    n = len(gauge_x)
    if n == 0:
        raise ValueError("the run has no wave gauges ([measure] gauges)")
    if gauge is not None:
        if not -n <= gauge < n:
            raise ValueError(f"gauge: index {gauge} out of range, the run has {n} gauge(s)")
        return gauge % n
    if toe_x is None:
        return 0
    return int(np.argmin(np.abs(np.asarray(gauge_x, dtype=float) - toe_x)))


def _window_mask(t: np.ndarray, window: tuple[float, float] | None) -> np.ndarray:
    if window is None:
        return np.ones(t.shape, dtype=bool)
    t0, t1 = (float(w) for w in window)
    if not t1 > t0:
        raise ValueError(f"window: needs t_start < t_end, got {window!r}")
    m = (t >= t0) & (t <= t1)
    if m.sum() < 2:
        raise ValueError(f"window: {window!r} holds fewer than 2 samples of the record "
                         f"({t[0]:g} – {t[-1]:g} s)")
    return m


def incident_waves(
    run: RunLike,
    structure: Structure | None = None,
    *,
    gauge: int | None = None,
    window: tuple[float, float] | None = None,
) -> IncidentWaves:
    """Wave parameters at the gauge nearest the toe (or ``gauge``), over ``window`` (s)."""
    r = load_run(run)
    st = structure if structure is not None else run_structure(r)
    eta = r.series.get("gauge_eta")
    gx = list(r.gauge_x) if r.gauge_x is not None else list(st.gauges)
    if eta is None or not gx:
        raise ValueError(f"{r.path}: the run has no wave gauges ([measure] gauges)")
    eta = np.asarray(eta, dtype=float).reshape(len(eta), -1)
    idx = choose_gauge(gx, st.toe_x, gauge)
    t_all = np.asarray(r.series["time"], dtype=float)
    m = _window_mask(t_all, window)
    t, e = t_all[m], eta[m, idx]
    wet = np.isfinite(e)
    n_dry = int((~wet).sum())
    if wet.sum() < 4:
        raise ValueError(f"gauge {idx} at x = {gx[idx]:g} m: fewer than 4 wet samples in the "
                         f"window (the gauge is dry)")
    tw, ew = t[wet], e[wet]
    notes: list[str] = []
    if n_dry:
        notes.append(f"{n_dry} of {t.size} samples of gauge {idx} were dry (NaN) and dropped"
                     + (": the gauge record is unreliable" if n_dry > 0.1 * t.size else ""))
    if st.toe_x is not None and abs(gx[idx] - st.toe_x) > 1e-9:
        notes.append(f"the gauge is {abs(gx[idx] - st.toe_x):.3g} m from the toe "
                     f"(x = {st.toe_x:g} m)")
    common = dict(gauge=idx, gauge_x=float(gx[idx]), t_start=float(t[0]), t_end=float(t[-1]),
                  n_samples=int(wet.sum()), n_dry=n_dry)
    if st.solitary:
        c = solitary_crest(tw, ew)
        crest = c.height + c.still_level  # the gauge reads the elevation above still water
        if int(np.argmax(ew)) == 0:
            notes.append("the record's maximum is its first sample: the crest had passed the "
                         "gauge already; H is a lower bound")
        if st.wave_height is not None:
            notes.append(f"measured H = {crest:.4g} m vs nominal {st.wave_height:.4g} m "
                         f"({(crest / st.wave_height - 1) * 100:+.1f} %)")
        return IncidentWaves(method="solitary crest", H=float(crest),
                             crest_time=c.arrival_time, notes=tuple(notes), **common)

    dt = _attr_float(r, "series_interval")
    tu, eu = resample_uniform(tw, ew, dt)
    spectrum = wave_spectrum(tu, eu)
    p = spectrum.parameters()
    notes.append("spectrum of the whole window (periodogram); the gauge records the total wave "
                 "(incident + reflected): no reflection analysis is made")
    try:
        z = zero_crossing(tu, eu)
        zc = dict(h_third=z.h_third, t_mean=z.t_mean, n_waves=z.n_waves)
    except ValueError as exc:
        zc = {}
        notes.append(f"zero-crossing analysis: {exc}")
    return IncidentWaves(method="spectral", hm0=p.hm0, tp=p.tp, tm_minus1_0=p.tm_minus1_0,
                         tm01=p.tm01, tm02=p.tm02, notes=tuple(notes), spectrum=spectrum,
                         **common, **zc)


# --------------------------------------------------------------------------------------------
# SPH measures
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Measured:
    """What the SPH run measured in the window [t_start, t_end] (s).

    Run-up (m above SWL): ``runup`` the connected-water criterion (maximum), ``runup_strict``
    with twice the neighbours, ``runup_film_tip`` the continuous-film tip,
    ``runup_highest_particle``, and ``runup_linked`` the furthest particle linked to the
    shoreline's water through the kernel support (NaN for runs without that series);
    ``runup_truncated`` when the front reached the top of the run-up slope (``slope_top``), so
    the untruncated run-up is larger. For wave trains ``runup_2pct`` is the level exceeded by 2 %
    of the waves (from ``n_runup_peaks`` individual peaks) and ``runup_mean_peak`` their mean.
    Overtopping: ``volume`` (m³/m) that crossed the control section in the window,
    ``mean_discharge`` = volume / duration (m³/s per m), ``peak_discharge``.
    """

    t_start: float
    t_end: float
    runup: float
    runup_strict: float
    runup_film_tip: float
    runup_highest_particle: float
    runup_linked: float
    runup_truncated: bool
    runup_2pct: float
    runup_mean_peak: float
    n_runup_peaks: int
    volume: float
    mean_discharge: float
    peak_discharge: float
    n_retired: int
    notes: tuple[str, ...] = ()

    @property
    def duration(self) -> float:
        return self.t_end - self.t_start

    def table(self) -> list[tuple[str, Any, str]]:
        return [
            ("window", f"{fmt(self.t_start)} – {fmt(self.t_end)}", "s"),
            ("run-up R (3 neighbours within 2 dp, maximum)", self.runup, "m"),
            ("run-up, twice the neighbours", self.runup_strict, "m"),
            ("run-up, continuous-film tip", self.runup_film_tip, "m"),
            ("run-up, highest fluid particle", self.runup_highest_particle, "m"),
            ("run-up, linked through the kernel support", self.runup_linked, "m"),
            ("run-up reached the top of the slope", self.runup_truncated, ""),
            ("run-up R2% (wave trains)", self.runup_2pct, "m"),
            ("mean run-up peak (wave trains)", self.runup_mean_peak, "m"),
            ("run-up peaks counted", self.n_runup_peaks, ""),
            ("overtopped volume V", self.volume, "m3/m"),
            ("overtopped volume V", self.volume * 1000.0, "L/m"),
            ("mean discharge q = V / duration", self.mean_discharge, "m3/s/m"),
            ("peak discharge", self.peak_discharge, "m3/s/m"),
            ("fluid particles retired (left the domain)", self.n_retired, ""),
        ]


def _nanmax(a: np.ndarray | None) -> float:
    if a is None:
        return _nan()
    a = np.asarray(a, dtype=float)
    return float(np.nanmax(a)) if np.isfinite(a).any() else _nan()


def runup_peaks(t: np.ndarray, r: np.ndarray, separation: float) -> np.ndarray:
    """Individual run-up maxima (m) of a run-up trace r(t): local maxima above 0, the highest
    kept where two lie closer than ``separation`` (s) — one per wave for separation ≈ Tm02."""
    ok = np.isfinite(r)
    t, r = t[ok], r[ok]
    if r.size < 3:
        return np.zeros(0)
    i = np.flatnonzero((r[1:-1] >= r[:-2]) & (r[1:-1] > r[2:]) & (r[1:-1] > 0.0)) + 1
    order = i[np.argsort(r[i])[::-1]]
    kept: list[int] = []
    for k in order:
        if all(abs(t[k] - t[j]) >= separation for j in kept):
            kept.append(int(k))
    return np.sort(r[kept])[::-1]


def measured(
    run: RunLike,
    structure: Structure | None = None,
    waves: IncidentWaves | None = None,
    *,
    window: tuple[float, float] | None = None,
) -> Measured:
    """The SPH measures of a run over ``window`` (s; default the whole run)."""
    r = load_run(run)
    st = structure if structure is not None else run_structure(r)
    s = r.series
    t_all = np.asarray(s["time"], dtype=float)
    m = _window_mask(t_all, window)
    t = t_all[m]
    notes: list[str] = []

    def part(key: str) -> np.ndarray | None:
        a = s.get(key)
        return None if a is None else np.asarray(a, dtype=float)[m]

    run_up = part("runup")
    R = _nanmax(run_up)
    dp = _attr_float(r, "dp") or 0.0
    truncated = bool(st.slope_top is not None and math.isfinite(R)
                     and R >= st.slope_top - (1e-6 + 1e-3 * dp))
    if truncated:
        notes.append(f"the run-up front reached the top of the run-up slope ({st.slope_top:.4g} m "
                     "above SWL): the measured run-up is truncated there, a lower bound of the "
                     "run-up on an untruncated slope")
    if run_up is None:
        notes.append("the run has no run-up series ([measure] runup)")

    r2 = mean_peak = _nan()
    n_peaks = 0
    if not st.solitary and run_up is not None and waves is not None:
        period = waves.tm02 if math.isfinite(waves.tm02) else waves.t_mean
        if math.isfinite(period) and period > 0:
            peaks = runup_peaks(t, run_up, 0.5 * period)
            n_peaks = int(peaks.size)
            if n_peaks:
                n_waves = max(n_peaks, waves.n_waves, int(round((t[-1] - t[0]) / period)))
                padded = np.concatenate([peaks, np.zeros(n_waves - n_peaks)])
                r2 = float(np.quantile(padded, 0.98))
                mean_peak = float(peaks.mean())
                if n_waves < MIN_WAVES_FOR_R2:
                    notes.append(f"only {n_waves} waves: R2% is close to the maximum and noisy")

    vol = part("overtopping_volume")
    if vol is None or not np.isfinite(vol).any():
        V = _nan()
        notes.append("the run has no overtopping series ([measure] overtopping)")
    else:
        v = vol[np.isfinite(vol)]
        V = float(v[-1] - (v[0] if window is not None else 0.0))
        tail = t[np.isfinite(vol)] >= t[0] + 0.9 * (t[-1] - t[0])
        if V > 0 and np.ptp(v[tail]) > 0.02 * abs(V):
            notes.append("the overtopped volume was still growing at the end of the window "
                         f"({np.ptp(v[tail]) / V:.0%} of V in its last tenth): V is not final")
    duration = float(t[-1] - t[0]) if window is not None else float(t[-1])
    q_mean = V / duration if duration > 0 else _nan()
    nret = part("n_retired")
    n_retired = int(np.nanmax(nret)) if nret is not None and np.isfinite(nret).any() else 0
    if n_retired:
        notes.append(f"{n_retired} fluid particles left the domain (retired)")
    if not r.complete:
        notes.append(f"the run is not complete (status: {r.status})")
    return Measured(
        t_start=float(t[0]) if window is not None else 0.0,
        t_end=float(t[-1]),
        runup=R,
        runup_strict=_nanmax(part("runup_strict")),
        runup_film_tip=_nanmax(part("runup_film_tip")),
        runup_highest_particle=_nanmax(part("runup_highest_particle")),
        runup_linked=_nanmax(part("runup_linked")),
        runup_truncated=truncated,
        runup_2pct=r2,
        runup_mean_peak=mean_peak,
        n_runup_peaks=n_peaks,
        volume=V,
        mean_discharge=q_mean,
        peak_discharge=_nanmax(part("overtopping_discharge")),
        n_retired=n_retired,
        notes=tuple(notes),
    )


# --------------------------------------------------------------------------------------------
# formulas vs SPH
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Comparison:
    """One formula's prediction next to the SPH value it is compared with.

    ``row`` is the :class:`overtop.empirical.Row` (value, branch, validity messages, provenance,
    or the reason it does not apply); ``quantity`` one of ``"q"`` (m³/s per m), ``"V"`` (m³/m),
    ``"R"`` or ``"Ru2%"`` (m); ``band_low``/``band_high`` the ±1σ band where the source gives σ.
    """

    row: Row
    quantity: str
    measured: float
    measured_label: str
    band_low: float = field(default_factory=_nan)
    band_high: float = field(default_factory=_nan)
    band_source: str = ""
    comment: str = ""

    @property
    def label(self) -> str:
        """``"method [coefficients]"``."""
        c = self.row.coefficients
        return f"{self.row.method} [{c}]" if c else self.row.method

    @property
    def predicted(self) -> float:
        return _nan() if self.row.value is None else float(self.row.value)

    @property
    def status(self) -> str:
        """``"not applicable"``, ``"outside validity"`` or ``"inside validity"``."""
        if not self.row.applicable:
            return "not applicable"
        return "outside validity" if self.row.validity else "inside validity"

    @property
    def ratio(self) -> float:
        """SPH / formula (NaN when either is missing or the formula gives 0)."""
        p, m = self.predicted, self.measured
        if not (math.isfinite(p) and math.isfinite(m)) or p <= 0:
            return _nan()
        return m / p

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.row.kind,
            "method": self.row.method,
            "coefficients": self.row.coefficients,
            "quantity": self.quantity,
            "unit": self.row.unit,
            "predicted": self.predicted,
            "band_low": self.band_low,
            "band_high": self.band_high,
            "band_source": self.band_source,
            "measured": self.measured,
            "measured_label": self.measured_label,
            "ratio_sph_over_formula": self.ratio,
            "status": self.status,
            "branch": self.row.branch,
            "validity": list(self.row.validity),
            "reason": self.row.reason or "",
            "provenance": self.row.provenance,
            "comment": self.comment,
            "notes": list(self.row.notes),
        }


def _row(kind: str, method: str, coefficients: str, unit: str, call: Callable[[], Result],
         *, extra_validity: tuple[str, ...] = (), notes: tuple[str, ...] = ()) -> Row:
    """Evaluates one formula into a Row, validity warnings recorded (not raised)."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ValidityWarning)
            res = call()
    except ValueError as exc:
        return Row(kind, method, coefficients, None, unit, reason=str(exc), notes=notes)
    return Row(kind, res.method, res.coefficients, float(res.value), unit,
               branch=str(res.branch), provenance=res.provenance,
               validity=extra_validity + tuple(res.validity), notes=notes + tuple(res.notes),
               result=res)


def _missing(kind: str, method: str, unit: str, reason: str) -> Row:
    return Row(kind, method, "", None, unit, reason=reason)


_SOLITARY_LAWS: tuple[tuple[str, Callable[[float, float, float], Result]], ...] = (
    ("Synolakis (1987)", synolakis1987_runup),
    ("Synolakis (1987) breaking fit", synolakis1987_breaking_runup),
    ("Li & Raichlen (2001)", li_raichlen2001_runup),
    ("Hall & Watts (1953)", hall_watts1953_runup),
    ("Reference study (2014) power fit", seed_study_runup_power),
    ("Reference study (2014) quadratic fit", seed_study_runup_quadratic),
)


def solitary_rows(H: float, d: float, cot_beta: float | None, Rc: float | None) -> list[Row]:
    """Run-up laws for a solitary wave of height H on depth d (m) and, for each law that gives a
    run-up, the Peregrine & Williams (2001) volume over a crest Rc (m) fed with that run-up."""
    if cot_beta is None or not cot_beta > 0:
        reason = "needs a sloping run-up line ([measure] runup.slope)"
        return [_missing("runup", name, "m", reason) for name, _ in _SOLITARY_LAWS] + [
            _missing("volume", "Peregrine & Williams (2001)", "m3/m", reason)]
    rows = [_row("runup", name, "", "m", lambda f=f: f(H, d, cot_beta))
            for name, f in _SOLITARY_LAWS]
    for law in list(rows):
        if not law.applicable or law.value is None or not law.value > 0:
            continue
        src = law.method
        if Rc is None:
            rows.append(Row("volume", "Peregrine & Williams (2001)", f"R from {src}", None,
                            "m3/m", reason="needs the crest freeboard ([measure] overtopping)"))
            continue
        tagged = tuple(f"run-up input: {m}" for m in law.validity)
        pw = _row("volume", "Peregrine & Williams (2001)", "", "m3/m",
                  lambda R=law.value: peregrine_williams2001_volume(R, Rc, cot_beta),
                  extra_validity=tagged,
                  notes=(f"R = {law.value:.4g} m (untruncated run-up) from {src}",))
        rows.append(dataclasses.replace(pw, coefficients=f"R from {src}"))
    return rows


def _band(row: Row, structure: Structure, waves: IncidentWaves) -> tuple[float, float, str]:
    """±1σ band of a mean-set overtopping row; (nan, nan, "") where the source gives none."""
    spec = SIGMA_BANDS.get(row.coefficients)
    if (spec is None or row.kind != "overtopping" or not row.applicable
            or row.branch not in _BAND_BRANCHES):
        return _nan(), _nan(), ""
    sig, source = spec
    base = {"EurOtop2018-mean": EUROTOP2018_MEAN, "TAW2002-mean": TAW2002_MEAN,
            "VdMJ1995-mean": VDMJ1995_MEAN}[row.coefficients]
    Hm0, Tm10, Tp = waves.hm0, waves.tm_minus1_0, waves.tp
    Rc, cot = structure.freeboard, structure.cot_alpha
    gamma_h = (1.0 if structure.toe_depth is None or not structure.toe_depth > 0
               else float(gamma_h_vdmj1995(structure.toe_depth, Hm0)))
    edges = []
    for sign in (-1.0, 1.0):  # -1: low edge (prefactor − σ, exponent + σ)
        changes = {k: getattr(base, k) + (sign if k.startswith("a_") else -sign) * s
                   for k, s in sig.items()}
        cs = dataclasses.replace(base, name=f"{base.name}{'+' if sign > 0 else '-'}1sigma",
                                 **changes)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ValidityWarning)
            if row.coefficients == "EurOtop2018-mean":
                res = eurotop2018(Hm0, Tm10, Rc, cot, coefficients=cs)
            elif row.coefficients == "TAW2002-mean":
                res = taw2002(Hm0, Tm10, Rc, cot, coefficients=cs)
            else:
                res = vandermeer_janssen1995(Hm0, Tp, Rc, cot, gamma_h=gamma_h, coefficients=cs)
        edges.append(float(res.value))
    return min(edges), max(edges), source


@dataclass(frozen=True)
class RunComparison:
    """One run against the formulas: inputs, SPH measures and one :class:`Comparison` per
    formula (including those that do not apply, with the reason)."""

    path: Path
    case_name: str
    status: str
    complete: bool
    attrs: dict[str, Any]
    structure: Structure
    waves: IncidentWaves
    measured: Measured
    comparisons: tuple[Comparison, ...]
    notes: tuple[str, ...] = ()
    window: tuple[float, float] | None = None

    @property
    def evaluated(self) -> tuple[Comparison, ...]:
        return tuple(c for c in self.comparisons if c.row.applicable)

    @property
    def outside_validity(self) -> tuple[Comparison, ...]:
        return tuple(c for c in self.comparisons if c.status == "outside validity")

    @property
    def not_applicable(self) -> tuple[Comparison, ...]:
        return tuple(c for c in self.comparisons if not c.row.applicable)

    def inputs(self) -> dict[str, float | None]:
        """The formula inputs derived from the run (m, s)."""
        w, st = self.waves, self.structure
        return {"H": w.H, "d": st.depth, "Hm0": w.hm0, "Tp": w.tp, "Tm-1,0": w.tm_minus1_0,
                "Tm02": w.tm02, "Rc": st.freeboard, "cot_alpha": st.cot_alpha,
                "h_toe": st.toe_depth}

    def rows(self) -> list[dict[str, Any]]:
        """One flat dictionary per comparison, with the run's identity (the CSV rows)."""
        head = {"run": str(self.path), "case": self.case_name,
                "wave_type": self.structure.wave_type}
        return [{**head, **c.to_dict()} for c in self.comparisons]


#: Columns of the comparison CSV files.
CSV_COLUMNS = ("run", "case", "wave_type", "kind", "method", "coefficients", "quantity", "unit",
               "predicted", "band_low", "band_high", "band_source", "measured", "measured_label",
               "ratio_sph_over_formula", "status", "branch", "validity", "reason", "provenance",
               "comment", "notes")


def compare_run(
    run: RunLike,
    *,
    gauge: int | None = None,
    window: tuple[float, float] | None = None,
) -> RunComparison:
    """Derives the incident waves and SPH measures of a run and evaluates the applicable formulas.

    ``gauge`` picks the gauge (index into ``[measure] gauges``; default the one nearest the
    toe); ``window`` = (t_start, t_end) in s restricts the analysis (default the whole run).
    """
    r = load_run(run)
    st = run_structure(r)
    waves = incident_waves(r, st, gauge=gauge, window=window)
    meas = measured(r, st, waves, window=window)
    notes: list[str] = list(st.notes)
    comps: list[Comparison] = []
    Rc, cot = st.freeboard, st.cot_alpha

    if st.solitary:
        H, d = waves.H, st.depth
        if not (math.isfinite(H) and H > 0):
            raise ValueError(f"{r.path}: no positive crest at gauge {waves.gauge}: H = {H}")
        rows = solitary_rows(H, d, cot, Rc)
        if cot is not None and cot > 0:
            limit = float(synolakis1987_breaking_limit(cot))
            notes.append(f"H/d = {H / d:.4g}; Synolakis breaking limit 0.818 (cot β)^(-10/9) = "
                         f"{limit:.4g}: the wave {'breaks' if H / d > limit else 'does not break'}"
                         " by that criterion (Flag 8: conservative)")
        for row in rows:
            if row.kind == "runup":
                comment = ("SPH run-up truncated at the top of the slope: a lower bound"
                           if meas.runup_truncated else "")
                comps.append(Comparison(row, "R", meas.runup, "SPH R (film tip, max)",
                                        comment=comment))
            else:
                comps.append(Comparison(row, "V", meas.volume, "SPH V (net, end of window)"))
    else:
        if st.wave_type != "none":
            notes.append(f"wave type {st.wave_type!r}: wave-train formulas with the spectral "
                         "parameters of the toe gauge")
        else:
            notes.append("the case has no [wave] table: the waves are taken from the gauge record")
        missing = [k for k, v in (("Rc", Rc), ("cot alpha", cot)) if v is None]
        if missing or not (math.isfinite(waves.hm0) and waves.hm0 > 0):
            why = (f"needs {', '.join(missing)} from the case" if missing
                   else "no wave variance at the gauge")
            rows = [_missing("overtopping", "all wave-train overtopping formulas", "m3/s/m", why)]
        else:
            pred = predict_all(waves.hm0, waves.tm_minus1_0, Rc, cot, Tp=waves.tp,
                               Tm=waves.tm02, h=st.toe_depth if st.toe_depth else None,
                               convert_periods=False)
            rows = list(pred.rows)
            notes.append("Hs = Hm0 (toe gauge) for Owen, Van der Meer & Janssen and Hedges & "
                         "Reis; Owen uses Tm = Tm02; no period is converted from another")
        for row in rows:
            if row.kind == "overtopping":
                lo, hi, src = _band(row, st, waves)
                comps.append(Comparison(row, "q", meas.mean_discharge, "SPH q = V / duration",
                                        band_low=lo, band_high=hi, band_source=src))
            else:
                q = row.result.quantity if row.result is not None else "Ru2%"
                if q == "R":
                    comps.append(Comparison(row, "R", meas.runup_mean_peak,
                                            "SPH mean run-up peak"))
                else:
                    comps.append(Comparison(row, "Ru2%", meas.runup_2pct, "SPH R2%"))
    notes.extend(waves.notes)
    notes.extend(meas.notes)
    keep = ("dp", "n_particles", "steps", "wall_time", "c0", "h", "physics", "code_version",
            "overtop_version", "threads", "runup_film_thickness")
    return RunComparison(
        path=r.path,
        case_name=str(r.attrs.get("case_name", r.path.stem)),
        status=r.status,
        complete=r.complete,
        attrs={k: r.attrs[k] for k in keep if k in r.attrs},
        structure=st,
        waves=waves,
        measured=meas,
        comparisons=tuple(comps),
        notes=tuple(notes),
        window=None if window is None else (float(window[0]), float(window[1])),
    )


# --------------------------------------------------------------------------------------------
# figures
# --------------------------------------------------------------------------------------------


def plot_gauges(run: Run, comp: RunComparison) -> Figure:
    """Every gauge's record, the analysed one bold (and its spectrum for wave trains)."""
    w = comp.waves
    spectral = w.spectrum is not None
    fig = new_figure(7.5, 5.2 if spectral else 3.4)
    axes = fig.subplots(2, 1) if spectral else [fig.subplots()]
    ax = axes[0]
    t = np.asarray(run.series["time"], dtype=float)
    eta = np.asarray(run.series["gauge_eta"], dtype=float).reshape(len(t), -1)
    gx = run.gauge_x if run.gauge_x is not None else comp.structure.gauges
    for j in range(eta.shape[1]):
        bold = j == w.gauge
        ax.plot(t, eta[:, j] * 1000.0, lw=1.6 if bold else 0.7, alpha=1.0 if bold else 0.6,
                label=f"gauge {j}, x = {fmt(float(gx[j]))} m" + (" (analysed)" if bold else ""))
    if w.method == "solitary crest":
        ax.plot([w.crest_time], [w.H * 1000.0], "kv", label=f"crest H = {fmt(w.H)} m")
    if comp.window is not None:
        ax.axvspan(w.t_start, w.t_end, color="0.9", zorder=0)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("η above SWL (mm)")
    ax.legend(fontsize=7, loc="best")
    ax.grid(alpha=0.3)
    if spectral and w.spectrum is not None:
        sp = w.spectrum
        ax2 = axes[1]
        ax2.plot(sp.f[1:], sp.density[1:] * 1e6, lw=0.9)
        if math.isfinite(w.tp) and w.tp > 0:
            ax2.axvline(1.0 / w.tp, color="k", ls="--", lw=0.8, label=f"fp = 1/Tp = "
                        f"{fmt(1.0 / w.tp)} Hz")
            ax2.set_xlim(0.0, min(float(sp.f[-1]), 6.0 / w.tp))
        ax2.set_xlabel("f (Hz)")
        ax2.set_ylabel("S(f) (mm²/Hz)")
        ax2.legend(fontsize=7)
        ax2.grid(alpha=0.3)
    return fig


def plot_overtopping(run: Run, comp: RunComparison) -> Figure:
    """V(t) and q(t) at the control section."""
    fig = new_figure(7.5, 4.6)
    ax1, ax2 = fig.subplots(2, 1, sharex=True)
    t = np.asarray(run.series["time"], dtype=float)
    v = run.series.get("overtopping_volume")
    q = run.series.get("overtopping_discharge")
    if v is not None:
        ax1.plot(t, np.asarray(v) * 1000.0, color="C0")
    ax1.set_ylabel("V (L/m)")
    ax1.set_title(f"overtopping at x = {fmt(comp.structure.crest_x)} m "
                  f"(Rc = {fmt(comp.structure.freeboard)} m)", fontsize=9)
    if q is not None:
        ax2.plot(t, np.asarray(q) * 1000.0, color="C1", lw=0.8)
    m = comp.measured
    if math.isfinite(m.mean_discharge):
        ax2.axhline(m.mean_discharge * 1000.0, color="k", ls="--", lw=0.8,
                    label=f"mean q = {fmt(m.mean_discharge * 1000.0)} L/s/m")
        ax2.legend(fontsize=7)
    ax2.set_ylabel("q (L/s/m)")
    ax2.set_xlabel("t (s)")
    for ax in (ax1, ax2):
        if comp.window is not None:
            ax.axvspan(m.t_start, m.t_end, color="0.93", zorder=0)
        ax.grid(alpha=0.3)
    return fig


def plot_runup(run: Run, comp: RunComparison) -> Figure:
    """Run-up traces (each criterion of the engine's) with Rc and the slope top."""
    fig = new_figure(7.5, 3.6)
    ax = fig.subplots()
    t = np.asarray(run.series["time"], dtype=float)
    for key, label, style in (("runup", "3 neighbours within 2 dp (R)", "-"),
                              ("runup_strict", "twice the neighbours", ":"),
                              ("runup_film_tip", "continuous-film tip", "--"),
                              ("runup_highest_particle", "highest particle", "-."),
                              ("runup_linked", "linked through the support", (0, (5, 1, 1, 1)))):
        a = run.series.get(key)
        if a is not None and np.isfinite(a).any():
            ax.plot(t, np.asarray(a) * 1000.0, linestyle=style, lw=1.0, label=label)
    st = comp.structure
    if st.freeboard is not None:
        ax.axhline(st.freeboard * 1000.0, color="r", lw=0.8, label=f"Rc = {fmt(st.freeboard)} m")
    if st.slope_top is not None and (st.freeboard is None
                                     or abs(st.slope_top - st.freeboard) > 1e-9):
        ax.axhline(st.slope_top * 1000.0, color="m", lw=0.8, ls=":", label="top of the slope")
    if math.isfinite(comp.measured.runup_2pct):
        ax.axhline(comp.measured.runup_2pct * 1000.0, color="k", ls="--", lw=0.8,
                   label=f"R2% = {fmt(comp.measured.runup_2pct)} m")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("run-up above SWL (mm)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    return fig


_QUANTITY_AXES = {"q": ("mean discharge q (m³/s per m)", True),
                  "V": ("overtopped volume V (m³/m)", True),
                  "R": ("run-up R (m)", False),
                  "Ru2%": ("run-up Ru2% (m)", False)}


def plot_comparison(comparisons: Sequence[Comparison]) -> Figure:
    """SPH vs each formula, one panel per quantity: formula points (±1σ bars where known,
    open orange diamonds outside their validity range), the SPH value as a vertical line."""
    groups = [q for q in _QUANTITY_AXES if any(c.quantity == q and c.row.applicable
                                               for c in comparisons)]
    n_rows = [sum(1 for c in comparisons if c.quantity == q and c.row.applicable) for q in groups]
    fig = new_figure(9.0, max(2.2, 0.9 + 0.3 * sum(n_rows) + 0.6 * len(groups)))
    if not groups:
        ax = fig.subplots()
        ax.text(0.5, 0.5, "no formula could be evaluated", ha="center", va="center")
        ax.set_axis_off()
        return fig
    axes = fig.subplots(len(groups), 1, squeeze=False,
                        gridspec_kw={"height_ratios": [max(n, 1) + 1.5 for n in n_rows]})[:, 0]
    for ax, q in zip(axes, groups, strict=True):
        title, log = _QUANTITY_AXES[q]
        cs = [c for c in comparisons if c.quantity == q and c.row.applicable]
        labels, xs = [], []
        for i, c in enumerate(cs):
            p = c.predicted
            tag = " (outside validity)" if c.status == "outside validity" else ""
            if log and not p > 0:
                labels.append(f"{c.label}: predicts 0{tag}")
                continue
            labels.append(c.label + tag)
            xs.append(p)
            outside = c.status == "outside validity"
            if math.isfinite(c.band_low) and math.isfinite(c.band_high):
                ax.errorbar([p], [i], xerr=[[p - c.band_low], [c.band_high - p]], fmt="none",
                            ecolor="C0", capsize=3, lw=1.0)
                xs += [c.band_low, c.band_high]
            ax.plot([p], [i], "D" if outside else "o", ms=6,
                    mfc="none" if outside else "C0", mec="C1" if outside else "C0")
        sph = cs[0].measured if cs else _nan()
        if math.isfinite(sph) and (sph > 0 or not log):
            ax.axvline(sph, color="k", ls="--", lw=1.0, label=f"SPH: {fmt(sph)}")
            xs.append(sph)
            ax.legend(fontsize=7, loc="lower right")
        elif cs:
            ax.set_title(f"SPH value: {fmt(sph)}", fontsize=8)
        ax.set_yticks(range(len(cs)), [textwrap.fill(t, 60) for t in labels], fontsize=7)
        ax.set_ylim(len(cs) - 0.5, -0.5)
        pos = [x for x in xs if math.isfinite(x) and (x > 0 or not log)]
        if log:
            ax.set_xscale("log")
            if pos:
                ax.set_xlim(min(pos) / 3.0, max(pos) * 3.0)
        elif pos:
            lo, hi = min(min(pos), 0.0), max(pos)
            ax.set_xlim(lo - 0.05 * (hi - lo + 1e-12), hi + 0.1 * (hi - lo + 1e-12))
        ax.set_xlabel(title)
        ax.grid(alpha=0.3, axis="x")
    return fig


# --------------------------------------------------------------------------------------------
# report
# --------------------------------------------------------------------------------------------


def _kv_table(rows: Sequence[tuple[str, Any, str]]) -> Table:
    return Table(("quantity", "value", "unit"), [tuple(r) for r in rows])


def comparison_table(comparisons: Sequence[Comparison]) -> Table:
    """The formula table of a report, rows styled by validity status."""
    rows, classes = [], []
    for c in comparisons:
        band = ("–" if not math.isfinite(c.band_low)
                else f"{fmt(c.band_low)} – {fmt(c.band_high)}")
        rows.append((c.label, c.quantity, c.row.unit, c.predicted, band, c.measured, c.ratio,
                     c.status, c.row.branch or "–",
                     "; ".join(c.row.validity) or (c.row.reason or "–"), c.comment or "–"))
        classes.append({"outside validity": "outside", "not applicable": "na"}.get(c.status, ""))
    return Table(("formula [coefficients]", "quantity", "unit", "formula", "±1σ band", "SPH",
                  "SPH / formula", "status", "branch", "validity / reason", "comment"),
                 rows, classes)


def validity_blocks(comparisons: Sequence[Comparison]) -> list[Any]:
    """Validity section: which formulas lie outside their range for this scene, and why;
    which do not apply at all."""
    out = [c for c in comparisons if c.status == "outside validity"]
    na = [c for c in comparisons if c.status == "not applicable"]
    inside = [c for c in comparisons if c.status == "inside validity"]
    return [
        Paragraph(f"{len(inside)} formula(s) inside their validity range, {len(out)} outside "
                  f"(plotted as open orange diamonds, rows shaded), {len(na)} not applicable."),
        Paragraph("Outside their validity range for this scene:", "warn" if out else ""),
        BulletList([f"{c.label} ({c.quantity}): " + "; ".join(c.row.validity) for c in out]),
        Paragraph("Inside their validity range:"),
        BulletList([f"{c.label} ({c.quantity})" for c in inside]),
        Paragraph("Not applicable (not evaluated):"),
        BulletList([f"{c.label} ({c.quantity}): {c.row.reason}" for c in na]),
    ]


def provenance_table(comparisons: Sequence[Comparison]) -> Table:
    seen: dict[str, tuple[str, str, str, str]] = {}
    for c in comparisons:
        cit = c.row.result.citation if c.row.result is not None else ""
        seen.setdefault(c.label, (c.label, c.row.provenance or "–", cit or "–",
                                  "; ".join(c.row.notes) or "–"))
    return Table(("formula [coefficients]", "provenance", "citation", "notes"), list(seen.values()))


def report_sections(run: Run, comp: RunComparison) -> list[Section]:
    """The sections of a single-run report."""
    st, w, m = comp.structure, comp.waves, comp.measured
    inputs = ("solitary: H (toe gauge), d, cot β, Rc" if st.solitary
              else "wave train: Hm0, Tp, Tm-1,0, Tm02 (toe gauge), Rc, cot α, toe depth")
    summary = Section("summary", "Summary").add(
        _kv_table([
            ("case", comp.case_name, ""), ("run file", str(comp.path), ""),
            ("status", comp.status, ""), ("complete", comp.complete, ""),
            ("formula inputs", inputs, ""),
            ("H (solitary crest)" if st.solitary else "Hm0", w.H if st.solitary else w.hm0, "m"),
            ("crest freeboard Rc", st.freeboard, "m"),
            ("SPH run-up R (max)", m.runup, "m"),
            ("SPH overtopped volume V", m.volume, "m3/m"),
            ("SPH mean discharge q", m.mean_discharge, "m3/s/m"),
            ("formulas evaluated / outside validity / not applicable",
             f"{len(comp.evaluated)} / {len(comp.outside_validity)} / "
             f"{len(comp.not_applicable)}", ""),
        ]),
        Paragraph("Notes on this run and scene:"),
        BulletList(list(comp.notes)),
    )
    scene = Section("scene", "Scene and structure").add(
        _kv_table(st.table()),
        Paragraph("Read from the case text in the run file: slope from [measure] runup.slope, "
                  "crest = highest wall point within dp/2 of [measure] overtopping.x, Rc = crest "
                  "− still-water level.", "note"))
    waves = Section("waves", "Incident waves").add(
        _kv_table(w.table()),
        FigureBlock(plot_gauges(run, comp), "gauge records",
                    "Free-surface elevation at the gauges; the analysed gauge in bold"
                    + (", the analysis window shaded" if comp.window is not None else "")
                    + ("; below, its variance spectrum." if w.spectrum is not None else ".")))
    meas = Section("measured", "SPH measures").add(
        _kv_table(m.table()),
        FigureBlock(plot_overtopping(run, comp), "overtopping volume and discharge",
                    "Cumulative overtopped volume V(t) and discharge q(t) at the control "
                    "section."),
        FigureBlock(plot_runup(run, comp), "run-up trace",
                    "Run-up above still water: the film-tip criterion and its sensitivity "
                    "(half / double film thickness, highest particle)."))
    cmp_sec = Section("comparison", "SPH vs formulas").add(
        FigureBlock(plot_comparison(comp.comparisons), "SPH vs formulas",
                    "Each formula's prediction (filled: inside its validity range; open "
                    "orange diamond: outside; bars: ±1σ band where the source gives σ) against "
                    "the SPH value (dashed line)."),
        comparison_table(comp.comparisons))
    validity = Section("validity", "Validity of each formula for this scene").add(
        *validity_blocks(comp.comparisons))
    prov = Section("sources", "Methods, provenance and sources").add(
        provenance_table(comp.comparisons),
        Paragraph("Provenance tags: [V] verified against an independent source, [M] from "
                  "secondary literature, [R] reconstruction (shared/reference/empirical.md).",
                  "note"))
    details = Section("run", "Run details").add(
        _kv_table([(k, v, "") for k, v in comp.attrs.items()]))
    return [summary, scene, waves, meas, cmp_sec, validity, prov, details]


def write_report(
    run: RunLike,
    out_dir: str | os.PathLike[str] | None = None,
    *,
    stem: str | None = None,
    gauge: int | None = None,
    window: tuple[float, float] | None = None,
) -> ReportFiles:
    """Writes the comparison report of one run: ``<stem>.html`` (self-contained, figures as
    embedded PNG), ``<stem>.md`` and ``<stem>.csv`` (one row per formula).

    ``out_dir`` defaults to the run file's folder, ``stem`` to ``<run file stem>_report``;
    ``gauge`` and ``window`` as in :func:`compare_run`. Returns the paths written.
    """
    r = load_run(run)
    comp = compare_run(r, gauge=gauge, window=window)
    d = Path(out_dir) if out_dir is not None else r.path.parent
    name = stem or f"{r.path.name.removesuffix('.partial').removesuffix('.h5')}_report"
    sections = report_sections(r, comp)
    return write_report_files(
        d, name, f"overtop report: {comp.case_name}", sections, comp.rows(), CSV_COLUMNS,
        subtitle=f"SPH run {comp.path} compared with the empirical formulas "
                 f"(overtop {comp.attrs.get('overtop_version', '')}).")

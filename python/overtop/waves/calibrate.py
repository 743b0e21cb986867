"""Target height at a gauge: correct the input height of a wave until a gauge measures it.

A laboratory defines the wave height H at a gauge (often the toe of the slope), and the generated
wave does not arrive there with the input height. A solitary wave re-adjusts its shape, the
paddle's first-order trajectory makes a lower crest and a tail; a regular wave loses height along
the flume to the scheme's dissipation (about 6 % per wavelength at d/dp = 10, docs/waves.md).
:func:`calibrate_height` runs short simulations of the case, measures the height at the gauge and
rescales ``wave.height`` (for a piston, the stroke with it) until ``|H_gauge / target - 1| < tol``:

* ``type = "solitary"``: the crest height (:func:`gauge_crest`), each run lasting until the crest
  has passed the gauge;
* ``type = "regular"``: the mean zero-down-crossing height of ``periods`` steady waves
  (:func:`gauge_waves`), after the ramp and its first overshooting wave have passed the gauge
  (:func:`regular_window`); a ``[[damping]]`` zone beyond the gauge is required, so that no wave
  reflected by the end of the flume biases the record;
* ``type = "irregular"``: Hm0 = 4 sqrt(m0) over the paddle's band of a record of ``periods`` peak
  periods (:func:`gauge_sea`, :func:`irregular_window`), with the same requirements; ``seed=``
  runs the calibration on another realisation of the sea than the full run's.

All kinds share the iteration (:func:`_iterate`): the ratio ``H_in <- H_in target / H_gauge``
after one run, then the guarded secant. Before a full run::

    from overtop.waves import calibrate_height
    cal = calibrate_height("cases/examples/regular_flume.toml", gauge_x=1.05, target=0.04,
                           threads=1)
    print(cal.report())              # input H, measured H and correction factor per iteration
    run = overtop.simulate(cal.case)  # the corrected case (a dict), full end time
"""

from __future__ import annotations

import copy
import math
import tempfile
import tomllib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .. import _core
from ..analysis.spectral import resample_uniform, spectral_parameters, zero_crossing
from ..results import Run
from ..simulate import CaseLike, _case_source, simulate
from .regular import RAMP_PERIODS, group_velocity, miche_limit_height
from .solitary import LIMITING_HEIGHT_RATIO, ExactSolitaryWave, SolitaryWave, solitary_wave

#: Inputs are kept below this H/d, a little under the limiting height, during the iteration.
MAX_INPUT_HEIGHT_RATIO = 0.75
#: Gauge samples across the wave's passage (2 x the 5 % half-length / c) in a calibration run.
SAMPLES_PER_PASSAGE = 60
#: Gauge samples per period in a regular-wave calibration run.
SAMPLES_PER_PERIOD = 40
#: A regular-wave gauge must lie this many depths from the paddle: the first evanescent mode
#: of a piston decays as exp(-k1 x), k1 d in (pi/2, pi) (2.8 at kh = 1.2, from
#: omega^2 = -g k1 tan(k1 d)), to 0.4 % of its amplitude at the paddle 2 d out.
MIN_GAUGE_DEPTHS = 2.0
#: Steady periods averaged by default in a regular-wave calibration run.
STEADY_PERIODS = 4
#: Peak periods in an irregular-wave calibration run's record by default.
RECORD_PEAK_PERIODS = 100
#: An irregular record starts when the components up to this multiple of fp have reached the
#: gauge (at their group velocity): 2 fp leaves out about 1 % of a JONSWAP (gamma 3.3) m0.
ARRIVAL_PEAK_MULTIPLE = 2.0


@dataclass(frozen=True)
class GaugeCrest:
    """The highest crest a gauge saw: height above still water (m) and time (s)."""

    height: float
    time: float
    #: Whether the crest is inside the record (not at its last samples: the run was long enough).
    passed: bool


def _gauge_record(run: Run, gauge_x: float) -> tuple[np.ndarray, np.ndarray]:
    """(time (s), elevation above still water (m)) of the gauge at ``gauge_x`` (m) of a run."""
    if run.gauge_x is None or "gauge_eta" not in run.series:
        raise ValueError(f"gauge_x: the run {run.path} has no gauges (measure.gauges)")
    gx = np.asarray(run.gauge_x, dtype=float)
    i = int(np.argmin(np.abs(gx - gauge_x)))
    if abs(gx[i] - gauge_x) > 1e-9 * max(1.0, abs(gauge_x)):
        raise ValueError(f"gauge_x: no gauge at x = {gauge_x} m in {run.path} (gauges {gx})")
    t = np.asarray(run.series["time"], dtype=float)
    eta = np.asarray(run.series["gauge_eta"], dtype=float)
    return t, (eta[:, i] if eta.ndim == 2 else eta)


#: The crest is fitted over the contiguous samples within this fraction of the highest one.
CREST_FIT_FRACTION = 0.8
#: Fewer samples than this in the fitted top and the crest is the three-point parabola.
CREST_FIT_MIN_SAMPLES = 5


def gauge_crest(run: Run, gauge_x: float) -> GaugeCrest:
    """Crest height and time at the gauge at ``gauge_x`` (m) of a run.

    The crest is the vertex of a least-squares parabola ``eta(t)`` through the contiguous samples
    around the highest one that lie within :data:`CREST_FIT_FRACTION` of it (the top 20 % of the
    wave), or through the highest sample and its two neighbours when that top has fewer than
    :data:`CREST_FIT_MIN_SAMPLES` samples. A solitary crest is broad (eta = H (1 - (k x)^2) near
    it), so the time of the single highest sample moves by 0.01-0.02 s with 1 % of particle noise
    on the record; the fit over the top averages that noise (docs/waves.md, "Measuring the crest").
    Dry samples (NaN) are skipped.
    """
    t, eta = _gauge_record(run, gauge_x)
    ok = np.isfinite(eta)
    if not ok.any():
        raise ValueError(f"gauge_x: the gauge at x = {gauge_x} m stayed dry")
    t, eta = t[ok], eta[ok]
    j = int(np.argmax(eta))
    height, time = float(eta[j]), float(t[j])
    passed = j < eta.size - max(3, eta.size // 50)
    below = eta < CREST_FIT_FRACTION * height
    lo = j - int(np.argmax(below[j::-1])) + 1 if below[: j + 1].any() else 0
    hi = j + int(np.argmax(below[j:])) if below[j:].any() else eta.size
    if hi - lo < CREST_FIT_MIN_SAMPLES:
        lo, hi = max(j - 1, 0), min(j + 2, eta.size)
    if hi - lo >= 3:
        a, b, c = np.polyfit(t[lo:hi] - t[j], eta[lo:hi], 2)
        if a < 0.0:
            s = min(max(-b / (2.0 * a), t[lo] - t[j]), t[hi - 1] - t[j])
            height, time = float(c + b * s + a * s * s), float(t[j] + s)
    return GaugeCrest(height=height, time=time, passed=passed)


@dataclass(frozen=True)
class GaugeWaves:
    """The steady regular waves a gauge saw in a window: mean zero-down-crossing height (m) and
    period (s) of ``n_waves`` complete waves between ``t_start`` and ``t_end`` (s)."""

    height: float
    period: float
    n_waves: int
    t_start: float
    t_end: float


def gauge_waves(run: Run, gauge_x: float, t_start: float, t_end: float) -> GaugeWaves:
    """Mean zero-down-crossing height and period at the gauge at ``gauge_x`` (m) over the window
    ``[t_start, t_end]`` (s) of a run (:func:`overtop.analysis.zero_crossing`, IAHR 1989: crossings
    interpolated linearly, crests and troughs refined by a parabola; the still level is the
    window's mean, which removes the set-down and the gauge's offset)."""
    t, eta = _gauge_record(run, gauge_x)
    window = (t >= t_start) & (t <= t_end)
    if not np.all(np.isfinite(eta[window])):
        raise ValueError(
            f"gauge_x: the gauge at x = {gauge_x} m read dry (NaN) in [{t_start:.4g}, "
            f"{t_end:.4g}] s"
        )
    z = zero_crossing(t[window], eta[window])
    return GaugeWaves(
        height=z.h_mean,
        period=z.t_mean,
        n_waves=z.n_waves,
        t_start=float(t_start),
        t_end=float(t_end),
    )


def regular_window(
    gauge_x: float,
    paddle_x: float,
    period: float,
    depth: float,
    *,
    ramp_time: float = 0.0,
    periods: int = STEADY_PERIODS,
    gravity: float = 9.81,
) -> tuple[float, float]:
    """The window ``(t_start, t_end)`` (s) of ``periods`` steady regular waves at a gauge.

    The wave train's envelope travels at the group velocity cg (:func:`group_velocity`), so the
    end of the paddle's ramp (``ramp_time``, s; 0 = 2 periods, as in the engine) reaches the gauge
    ``(gauge_x - paddle_x) / cg`` after it ends. The first wave after the ramp overshoots (about
    +6 % in the example flume), so the window starts one period later, and it lasts
    ``periods + 1`` periods: at least ``periods`` complete zero-down-crossing waves.
    """
    tr = ramp_time if ramp_time > 0.0 else RAMP_PERIODS * period
    cg = float(group_velocity(period, depth, gravity))
    t_start = tr + (gauge_x - paddle_x) / cg + period
    return t_start, t_start + (periods + 1) * period


@dataclass(frozen=True)
class GaugeSea:
    """An irregular sea at a gauge over ``[t_start, t_end]`` (s): the spectral significant height
    Hm0 = 4 sqrt(m0) (m) and the peak period Tp (s) over the band ``[f_min, f_max]`` (Hz), and the
    number of zero-down-crossing waves in the record."""

    hm0: float
    tp: float
    n_waves: int
    t_start: float
    t_end: float
    f_min: float
    f_max: float


def gauge_sea(
    run: Run, gauge_x: float, t_start: float, t_end: float, f_min: float, f_max: float
) -> GaugeSea:
    """Hm0 and Tp at the gauge at ``gauge_x`` (m) of a run over ``[t_start, t_end]`` (s).

    The record is resampled to its median time step (:func:`overtop.analysis.resample_uniform`)
    and its periodogram taken (:func:`overtop.analysis.spectral_parameters`: Parseval's m0, the
    peak of the spectrum smoothed over 10 % of the mean frequency). The moments are summed over
    ``[f_min, f_max]`` (Hz): pass the band the paddle generates, which keeps the gauge's particle
    noise above it (about 0.1 dp) and the bound long waves below it out of Hm0.
    """
    t, eta = _gauge_record(run, gauge_x)
    window = (t >= t_start) & (t <= t_end)
    if not np.all(np.isfinite(eta[window])):
        raise ValueError(
            f"gauge_x: the gauge at x = {gauge_x} m read dry (NaN) in [{t_start:.4g}, "
            f"{t_end:.4g}] s"
        )
    tu, eu = resample_uniform(t[window], eta[window])
    par = spectral_parameters(tu, eu, f_min=f_min, f_max=f_max)
    return GaugeSea(
        hm0=par.hm0,
        tp=par.tp,
        n_waves=zero_crossing(tu, eu).n_waves,
        t_start=float(t_start),
        t_end=float(t_end),
        f_min=par.f_min,
        f_max=par.f_max,
    )


def irregular_window(
    gauge_x: float,
    paddle_x: float,
    peak_period: float,
    depth: float,
    *,
    ramp_time: float = 0.0,
    periods: int = RECORD_PEAK_PERIODS,
    gravity: float = 9.81,
) -> tuple[float, float]:
    """The record ``(t_start, t_end)`` (s) of ``periods`` peak periods of an irregular sea at a
    gauge: it starts when the end of the paddle's ramp (``ramp_time``, s; 0 = 2 Tp) has reached
    the gauge at the group velocity of the components at 2 fp (the slower, shorter ones hold
    about 1 % of m0)."""
    tr = ramp_time if ramp_time > 0.0 else RAMP_PERIODS * peak_period
    cg = float(group_velocity(peak_period / ARRIVAL_PEAK_MULTIPLE, depth, gravity))
    t_start = tr + (gauge_x - paddle_x) / cg
    return t_start, t_start + periods * peak_period


@dataclass(frozen=True)
class CalibrationStep:
    """One calibration run: the input height, what the gauge measured, and the factor applied."""

    input_height: float  # m, wave.height of this run
    #: m: the crest height at the gauge (solitary) or the mean zero-down-crossing height of the
    #: steady waves (regular).
    measured_height: float
    crest_time: float  # s, when the crest passed the gauge (solitary; NaN for regular waves)
    end_time: float  # s, length of the run
    #: input_height / target: the correction of the input (1 = none).
    factor: float
    #: s, mean zero-down-crossing period of the steady waves (regular; NaN for solitary waves).
    measured_period: float = math.nan
    #: Waves averaged in measured_height (1 for a solitary wave).
    n_waves: int = 1


@dataclass
class Calibration:
    """The result of :func:`calibrate_height`.

    ``case`` is the corrected case (a dict, with the case's own ``run`` settings): pass it to
    :func:`overtop.simulate`. ``correction`` is the applied factor ``wave.height / target``; for a
    piston paddle the stroke scales with it (linearly for a regular wave's Biesel stroke).
    ``kind`` is the wave type; for regular and irregular waves ``period`` is the requested
    (peak) period (s) and ``window`` the measuring window (s) of the runs. For irregular waves the
    heights are Hm0 (m) and ``measured_period`` is Tp; ``band`` is the analysis band (Hz) and
    ``seed`` the seed of the calibration runs.
    """

    case: dict[str, Any]
    target: float
    gauge_x: float
    tol: float
    steps: list[CalibrationStep] = field(default_factory=list)
    converged: bool = False
    kind: str = "solitary"
    period: float = math.nan
    window: tuple[float, float] | None = None
    band: tuple[float, float] | None = None
    seed: int | None = None

    @property
    def height(self) -> float:
        """The corrected input height (m): ``case["wave"]["height"]``."""
        return float(self.case["wave"]["height"])

    @property
    def correction(self) -> float:
        """The applied correction, input height / target height."""
        return self.height / self.target

    def _chosen(self) -> CalibrationStep | None:
        for s in self.steps:
            if s.input_height == self.height:
                return s
        return None

    @property
    def error(self) -> float:
        """Relative error ``H_gauge / target - 1`` of the chosen input's run."""
        s = self._chosen()
        return s.measured_height / self.target - 1.0 if s else float("nan")

    @property
    def period_error(self) -> float:
        """Relative error ``T_gauge / period - 1`` of the chosen input's run (regular waves)."""
        s = self._chosen()
        return s.measured_period / self.period - 1.0 if s else float("nan")

    def report(self) -> str:
        """A plain-text table of the iterations and the applied correction."""
        regular = self.kind in ("regular", "irregular")
        name = "Hm0" if self.kind == "irregular" else "H"
        if self.kind == "regular" and self.window is not None:
            what = (
                f"mean zero-down-crossing height of the steady waves in "
                f"[{self.window[0]:.4g}, {self.window[1]:.4g}] s, T = {self.period:.6g} s"
            )
        elif self.kind == "irregular" and self.window is not None and self.band is not None:
            what = (
                f"4 sqrt(m0) over [{self.band[0]:.4g}, {self.band[1]:.4g}] Hz of the record "
                f"[{self.window[0]:.4g}, {self.window[1]:.4g}] s, Tp = {self.period:.6g} s, "
                f"calibration seed {self.seed}"
            )
        else:
            what = "crest height"
        lines = [
            f"target {name} = {self.target:.6g} m at the gauge x = {self.gauge_x:.6g} m "
            f"({what}; tolerance {self.tol:.2%})",
            "  run  input H (m)  measured H (m)  measured/target  factor  "
            + ("waves  measured T (s)" if regular else "crest t (s)")
            + ("" if self.kind != "irregular" else "  (heights Hm0, T = Tp)"),
        ]
        for n, s in enumerate(self.steps):
            last = (
                f"{s.n_waves:5d}  {s.measured_period:14.5f}" if regular else f"{s.crest_time:11.4f}"
            )
            lines.append(
                f"  {n:3d}  {s.input_height:11.6f}  {s.measured_height:14.6f}  "
                f"{s.measured_height / self.target:15.4f}  {s.factor:6.4f}  {last}"
            )
        state = "converged" if self.converged else "NOT converged (best run kept)"
        period = f", period {self.period_error:+.2%}" if regular else ""
        lines.append(
            f"{state}: wave.height = {self.height:.6g} m, correction factor {self.correction:.4f} "
            f"(error at the gauge {self.error:+.2%}{period})"
        )
        return "\n".join(lines)

    def as_dict(self) -> dict[str, Any]:
        """The record as plain data (for JSON or HDF5 attributes)."""
        out: dict[str, Any] = {
            "kind": self.kind,
            "target": self.target,
            "gauge_x": self.gauge_x,
            "tol": self.tol,
            "converged": self.converged,
            "height": self.height,
            "correction": self.correction,
            "steps": [vars(s).copy() for s in self.steps],
        }
        if self.kind in ("regular", "irregular"):
            out["period"] = self.period
            out["window"] = list(self.window) if self.window else None
        if self.kind == "irregular":
            out["band"] = list(self.band) if self.band else None
            out["seed"] = self.seed
        return out


def _as_dict(case: CaseLike) -> dict[str, Any]:
    src = _case_source(case)
    return copy.deepcopy(src) if isinstance(src, dict) else tomllib.loads(src)


def _wave_geometry(case: dict[str, Any]) -> tuple[str, str, float, float, float]:
    """(type, method, depth d (m), gravity g, source x (m): the crest or the paddle's face)."""
    wave = case.get("wave")
    kind = wave.get("type") if isinstance(wave, Mapping) else None
    if kind not in ("solitary", "regular", "irregular"):
        raise _core.CaseError(
            'wave.type: calibrate_height needs a [wave] with type = "solitary", "regular" or '
            f'"irregular", got {kind!r}'
        )
    info = _core.describe(_case_source(case))
    d = float(info["wave_depth"])
    g = float(case.get("fluid", {}).get("gravity", 9.81))
    method = str(wave.get("method", "initial-condition" if kind == "solitary" else "piston"))
    if method == "initial-condition":
        return kind, method, d, g, float(wave["crest_x"])
    # piston: the paddle's front (its wall's largest x) when it starts from rest
    paddles = [w for w in case.get("wall", []) if w.get("motion") in ("piston", "piston-solitary")]
    x_front = max(p[0] for p in paddles[0]["points"])
    return kind, method, d, g, x_front


def _run_length(
    method: str, wave: SolitaryWave | ExactSolitaryWave, x_source: float, gauge_x: float
) -> float:
    """Simulated time (s) until the crest has passed the gauge, with a margin."""
    if method == "initial-condition":
        travel = (gauge_x - x_source) / wave.c
    else:  # the crest leaves the paddle at mid-stroke, T/2 after the start
        travel = 0.5 * wave.duration + (gauge_x - x_source - 0.5 * wave.stroke) / wave.c
    # margin: the crest 5 % half-length past the gauge, plus 10 % of the travel (slower SPH
    # crests, the initial adjustment)
    return travel + wave.half_length(0.05) / wave.c + 0.1 * travel


def _check_periodic(
    base: dict[str, Any], gauge_x: float, target: float, d: float, g: float, x_paddle: float
) -> None:
    """The regular- and irregular-wave preconditions: below Miche's limit at the (peak) period,
    past the near field, a damping zone beyond the gauge and the gauge outside every zone."""
    period = float(base["wave"]["period"])
    h_max = float(miche_limit_height(period, d, g))
    if not target < h_max:
        raise ValueError(
            f"target: {target} m is at or above Miche's breaking limit 0.142 L tanh kh = "
            f"{h_max:.4g} m (T = {period} s, d = {d:.6g} m)"
        )
    if not gauge_x >= x_paddle + MIN_GAUGE_DEPTHS * d:
        raise ValueError(
            f"gauge_x: {gauge_x} m must lie at least {MIN_GAUGE_DEPTHS:g} depths "
            f"({MIN_GAUGE_DEPTHS * d:.4g} m) ahead of the paddle at {x_paddle} m, past its "
            "evanescent near field"
        )
    zones = [sorted(float(v) for v in z["x"]) for z in base.get("damping", [])]
    for i, (lo, hi) in enumerate(zones):
        if lo <= gauge_x <= hi:
            raise ValueError(
                f"gauge_x: {gauge_x} m lies in damping[{i}] ([{lo:.6g}, {hi:.6g}] m), where the "
                "wave is being damped"
            )
    if not any(lo > gauge_x for lo, _ in zones):
        raise _core.CaseError(
            f"damping: calibrate_height for {base['wave']['type']} waves needs a [[damping]] "
            f"zone beyond the "
            f"gauge (x > {gauge_x} m): without one the wave reflected by the end of the flume "
            "comes back past the gauge and biases the measured height"
        )


def calibrate_height(
    case: CaseLike,
    *,
    gauge_x: float,
    target: float,
    tol: float = 0.01,
    max_iter: int = 4,
    end_time: float | None = None,
    periods: int | None = None,
    seed: int | None = None,
    **simulate_kw: Any,
) -> Calibration:
    """Corrects ``wave.height`` so that the height measured at ``gauge_x`` equals ``target``.

    Parameters
    ----------
    case
        A case with a solitary ``[wave]`` (paddle or initial condition), a regular or an
        irregular one (piston): path, TOML text or dict. The first run uses its ``wave.height``
        (set it to the target, or to an earlier result).
    gauge_x
        x (m) of the gauge where the laboratory defines H; added to ``measure.gauges`` if absent.
        A regular or irregular wave's gauge must lie at least 2 depths from the paddle and before
        a ``[[damping]]`` zone, which the case must have.
    target
        The requested height there (m): a solitary wave's crest height, a regular wave's
        trough-to-crest height, an irregular sea's Hm0.
    tol
        Stop when ``|H_gauge / target - 1| < tol``.
    max_iter
        At most this many simulations.
    end_time
        Length of each calibration run (s), solitary waves only. Default: until the crest has
        passed the gauge, from ``c = sqrt(g (d + H))``: the travel time (for a paddle, T/2 of the
        stroke plus the distance from mid-stroke) plus the 5 % half-length / c plus 10 % of the
        travel. Regular and irregular runs end with their window (:func:`regular_window`,
        :func:`irregular_window`).
    periods
        Regular waves: steady waves averaged at the gauge (>= 2, default 4). Each run lasts the
        ramp, the travel of the train's envelope to the gauge at the group velocity, one period
        (the first wave after the ramp overshoots) and ``periods + 1`` periods. Irregular waves:
        the record's length in peak periods (>= 2, default 100), after the ramp and the travel
        at the group velocity at 2 fp; Hm0 = 4 sqrt(m0) over the paddle's band
        ``[band_min, band_max] fp`` (:func:`gauge_sea`). In both the paddle runs throughout
        (``wave.duration`` is ignored in the runs and kept in the corrected case).
    seed
        Irregular waves: ``wave.seed`` of the calibration runs (default: the case's). Another
        seed than the full run's calibrates the flume's loss for the spectrum, not for one
        realisation of its phases; the corrected case keeps its own seed.
    simulate_kw
        Passed to :func:`overtop.simulate` (``threads``, ``progress``). Runs are written to a
        temporary folder and deleted.

    The iteration is a fixed point on the ratio for the second run,
    ``H_in <- H_in * target / H_gauge``, then the secant on ``H_gauge(H_in) = target`` (the ratio
    again where the secant is not usable). For a piston, the stroke (every component's, for an
    irregular sea) scales with ``wave.height``. Returns a :class:`Calibration`: the corrected
    case (the converged input, else the best run's), and the record of every run.
    """
    for bad in ("output", "overwrite"):
        if bad in simulate_kw:
            raise TypeError(f"{bad}: calibrate_height writes its runs to a temporary folder")
    base = _as_dict(case)
    if not (isinstance(target, int | float) and math.isfinite(target) and target > 0.0):
        raise ValueError(f"target: must be a height > 0 m, got {target!r}")
    if not (isinstance(tol, int | float) and 0.0 < tol < 0.5):
        raise ValueError(f"tol: must be in (0, 0.5), got {tol!r}")
    if not (isinstance(max_iter, int) and max_iter >= 1):
        raise ValueError(f"max_iter: must be an integer >= 1, got {max_iter!r}")
    if end_time is not None and not (math.isfinite(end_time) and end_time > 0.0):
        raise ValueError(f"end_time: must be > 0 s, got {end_time!r}")
    if periods is not None and not (isinstance(periods, int) and periods >= 2):
        raise ValueError(f"periods: must be an integer >= 2, got {periods!r}")
    if seed is not None and not (isinstance(seed, int) and seed >= 0):
        raise ValueError(f"seed: must be an integer >= 0, got {seed!r}")
    x_lo, x_hi = (float(v) for v in base.get("domain", {}).get("x", (math.nan, math.nan)))
    if not (isinstance(gauge_x, int | float) and x_lo <= gauge_x <= x_hi):
        raise _core.CaseError(
            f"gauge_x: {gauge_x!r} is outside the domain x-range [{x_lo:.6g}, {x_hi:.6g}]"
        )
    _core.validate_case_dict(base)
    kind, method, d, g, x_source = _wave_geometry(base)
    if not gauge_x > x_source:
        where = "wave.crest_x" if method == "initial-condition" else "the paddle"
        raise ValueError(
            f"gauge_x: {gauge_x} m must lie ahead of the wave's source ({where} at {x_source} m)"
        )
    if kind == "solitary":
        if periods is not None:
            raise TypeError("periods: applies to regular and irregular waves only")
        if not target / d < LIMITING_HEIGHT_RATIO:
            raise ValueError(
                f"target: H/d = {target / d:.4g} is at or above the limiting solitary-wave height "
                f"{LIMITING_HEIGHT_RATIO} (d = {d:.6g} m)"
            )
    else:
        if end_time is not None:
            raise TypeError(f"end_time: a {kind} wave's runs end with their window (periods=)")
        _check_periodic(base, gauge_x, target, d, g, x_source)
    if seed is not None and kind != "irregular":
        raise TypeError("seed: applies to irregular waves only")

    gauges = [float(v) for v in base.get("measure", {}).get("gauges", [])]
    if not any(abs(v - gauge_x) <= 1e-12 for v in gauges):
        gauges.append(float(gauge_x))
    run_cfg = base.get("run", {})
    out_iv = float(run_cfg.get("output_interval", 0.1))
    user_series = float(run_cfg.get("series_interval", 0.0)) or out_iv / 20.0
    cal = Calibration(
        case=base, target=float(target), gauge_x=float(gauge_x), tol=float(tol), kind=kind
    )

    def run_trial(height: float, t_end: float, series_interval: float, folder: Path, n: int) -> Run:
        trial = copy.deepcopy(base)
        trial["wave"]["height"] = height
        if kind != "solitary":
            trial["wave"]["duration"] = 0.0  # the paddle runs to the end of the run
        if seed is not None:
            trial["wave"]["seed"] = seed
        trial.setdefault("measure", {})["gauges"] = gauges
        trial["run"] = {
            **run_cfg,
            "end_time": t_end,
            "output_interval": t_end,
            "series_interval": min(user_series, series_interval),
        }
        out = folder / f"calibration_{n}.h5"
        if kind == "solitary":
            return simulate(trial, output=out, overwrite=True, **simulate_kw)
        try:
            return simulate(trial, output=out, overwrite=True, **simulate_kw)
        except _core.CaseError as err:  # a stroke that does not fit, a wave beyond Miche's limit
            raise RuntimeError(
                f"calibrate_height: the input wave.height = {height:.6g} m for the target "
                f"{target} m at x = {gauge_x} m is refused: {err}"
            ) from err

    def no_check(height: float, step: CalibrationStep) -> None:
        return None  # the engine refuses a stroke that does not fit or breaks (Miche)

    measure: Callable[[float, Path, int], CalibrationStep]
    check_input: Callable[[float, CalibrationStep], None] = no_check
    if kind in ("regular", "irregular"):
        wave_cfg = base["wave"]
        cal.period = float(wave_cfg["period"])
        regular = kind == "regular"
        if not regular:
            cal.seed = int(wave_cfg.get("seed", 0)) if seed is None else seed
            fp = 1.0 / cal.period
            cal.band = (
                float(wave_cfg.get("band_min", 0.5)) * fp,
                float(wave_cfg.get("band_max", 3.0)) * fp,
            )
        window = (regular_window if regular else irregular_window)(
            gauge_x,
            x_source,
            cal.period,
            d,
            ramp_time=float(wave_cfg.get("ramp_time", 0.0)),
            periods=periods or (STEADY_PERIODS if regular else RECORD_PEAK_PERIODS),
            gravity=g,
        )
        cal.window = window

        def measure_periodic(height: float, folder: Path, n: int) -> CalibrationStep:
            """One run; the mean zero-down-crossing height (regular) or Hm0 (irregular)."""
            run = run_trial(height, window[1], cal.period / SAMPLES_PER_PERIOD, folder, n)
            if regular:
                waves = gauge_waves(run, gauge_x, *window)
                measured, period, n_waves = waves.height, waves.period, waves.n_waves
            else:
                sea = gauge_sea(run, gauge_x, *window, *cal.band)
                measured, period, n_waves = sea.hm0, sea.tp, sea.n_waves
            return CalibrationStep(
                input_height=height,
                measured_height=measured,
                crest_time=math.nan,
                end_time=window[1],
                factor=height / target,
                measured_period=period,
                n_waves=n_waves,
            )

        measure = measure_periodic
    else:
        theory = str(base["wave"].get("theory", "rayleigh"))

        def measure_solitary(height: float, folder: Path, n: int) -> CalibrationStep:
            wave = solitary_wave(height, d, g, theory)
            t_end = end_time or _run_length(method, wave, x_source, gauge_x)
            passage = 2.0 * wave.half_length(0.05) / wave.c
            for _attempt in range(3):
                run = run_trial(height, t_end, passage / SAMPLES_PER_PASSAGE, folder, n)
                crest = gauge_crest(run, gauge_x)
                if crest.passed or end_time is not None:
                    break
                t_end *= 1.5  # the crest had not yet passed: run longer
            return CalibrationStep(
                input_height=height,
                measured_height=crest.height,
                crest_time=crest.time,
                end_time=t_end,
                factor=height / target,
            )

        def check_solitary(height: float, step: CalibrationStep) -> None:
            if not height / d < MAX_INPUT_HEIGHT_RATIO:
                raise RuntimeError(
                    f"calibrate_height: the target {target} m at x = {gauge_x} m needs an input "
                    f"H/d = {height / d:.3g}, beyond {MAX_INPUT_HEIGHT_RATIO} (the gauge measured "
                    f"{step.measured_height:.6g} m for wave.height = {step.input_height:.6g} m)"
                )

        measure, check_input = measure_solitary, check_solitary

    _iterate(cal, measure, check_input, max_iter)
    return cal


def _iterate(
    cal: Calibration,
    measure: Callable[[float, Path, int], CalibrationStep],
    check_input: Callable[[float, CalibrationStep], None],
    max_iter: int,
) -> None:
    """The loop both wave kinds share: run ``measure`` from ``cal.case``'s height, then the
    heights of :func:`_next_height` until the gauge is within ``cal.tol`` of ``cal.target`` or
    ``max_iter`` runs are done; ``check_input`` refuses a next input out of range. Leaves in
    ``cal.case`` the converged input, else the best run's."""
    base, target = cal.case, cal.target
    height = float(base["wave"]["height"])
    with tempfile.TemporaryDirectory(prefix="overtop_calibration_") as tmp:
        for n in range(max_iter):
            step = measure(height, Path(tmp), n)
            cal.steps.append(step)
            if abs(step.measured_height / target - 1.0) < cal.tol:
                cal.converged = True
                break
            if not step.measured_height > 0.0:
                raise RuntimeError(
                    f"calibrate_height: no wave at the gauge x = {cal.gauge_x} m "
                    f"(measured {step.measured_height:.3g} m with wave.height = {height:.6g} m)"
                )
            if n + 1 == max_iter:
                break
            height = _next_height(cal.steps, target)
            check_input(height, step)
    best = (
        cal.steps[-1]
        if cal.converged
        else min(cal.steps, key=lambda s: abs(s.measured_height / target - 1.0))
    )
    cal.case = copy.deepcopy(base)
    cal.case["wave"]["height"] = best.input_height


def _next_height(steps: list[CalibrationStep], target: float) -> float:
    """Next input: the ratio rule after one run, the secant after two (guarded)."""
    last = steps[-1]
    ratio = last.input_height * target / last.measured_height
    if len(steps) < 2:
        return ratio
    prev = steps[-2]
    dh = last.input_height - prev.input_height
    dm = last.measured_height - prev.measured_height
    if dh == 0.0 or dm == 0.0 or dm / dh <= 0.0:
        return ratio
    secant = last.input_height + (target - last.measured_height) * dh / dm
    # trust the secant only near the ratio rule's estimate
    if not 0.5 * ratio < secant < 2.0 * ratio:
        return ratio
    return secant

"""Target height at a gauge: correct the input height of a solitary wave until a gauge measures it.

A laboratory defines the wave height H at a gauge (often the toe of the slope), and first-order
generation, by a Goring paddle or by a directly initialised sech^2 wave, undershoots it: the
shape re-adjusts, the paddle's first-order trajectory makes a lower crest and a tail, and WCSPH
damps the crest on its way. :func:`calibrate_height` runs short simulations of the case (only
until the crest has passed the gauge), measures the crest height there and rescales
``wave.height`` until ``|H_gauge / target - 1| < tol``.

Before a full run::

    from overtop.waves import calibrate_height
    cal = calibrate_height("cases/validation/piston_solitary.toml", gauge_x=0.84, target=0.036,
                           threads=1)
    print(cal.report())              # input H, measured H and correction factor per iteration
    run = overtop.simulate(cal.case)  # the corrected case (a dict), full end time
"""

from __future__ import annotations

import copy
import math
import tempfile
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .. import _core
from ..results import Run
from ..simulate import CaseLike, _case_source, simulate
from .solitary import LIMITING_HEIGHT_RATIO, SolitaryWave

#: Inputs are kept below this H/d, a little under the limiting height, during the iteration.
MAX_INPUT_HEIGHT_RATIO = 0.75
#: Gauge samples across the wave's passage (2 x the 5 % half-length / c) in a calibration run.
SAMPLES_PER_PASSAGE = 60


@dataclass(frozen=True)
class GaugeCrest:
    """The highest crest a gauge saw: height above still water (m) and time (s)."""

    height: float
    time: float
    #: Whether the crest is inside the record (not at its last samples: the run was long enough).
    passed: bool


def gauge_crest(run: Run, gauge_x: float) -> GaugeCrest:
    """Crest height and time at the gauge at ``gauge_x`` (m) of a run.

    The height is the maximum of ``gauge_eta`` (already above the still-water level) refined by a
    parabola through the highest sample and its neighbours; dry samples (NaN) are skipped.
    """
    if run.gauge_x is None or "gauge_eta" not in run.series:
        raise ValueError(f"gauge_x: the run {run.path} has no gauges (measure.gauges)")
    gx = np.asarray(run.gauge_x, dtype=float)
    i = int(np.argmin(np.abs(gx - gauge_x)))
    if abs(gx[i] - gauge_x) > 1e-9 * max(1.0, abs(gauge_x)):
        raise ValueError(f"gauge_x: no gauge at x = {gauge_x} m in {run.path} (gauges {gx})")
    t = np.asarray(run.series["time"], dtype=float)
    eta = np.asarray(run.series["gauge_eta"], dtype=float)
    eta = eta[:, i] if eta.ndim == 2 else eta
    ok = np.isfinite(eta)
    if not ok.any():
        raise ValueError(f"gauge_x: the gauge at x = {gauge_x} m stayed dry")
    t, eta = t[ok], eta[ok]
    j = int(np.argmax(eta))
    height, time = float(eta[j]), float(t[j])
    if 0 < j < eta.size - 1:
        y0, y1, y2 = eta[j - 1 : j + 2]
        h0, h2 = t[j - 1] - t[j], t[j + 1] - t[j]
        d0, d2 = (y0 - y1) / h0, (y2 - y1) / h2
        curv = (d2 - d0) / (h2 - h0)
        if curv < 0.0:
            slope = d0 - curv * h0
            s = min(max(-slope / (2.0 * curv), h0), h2)
            height, time = float(y1 + slope * s + curv * s * s), float(t[j] + s)
    passed = j < eta.size - max(3, eta.size // 50)
    return GaugeCrest(height=height, time=time, passed=passed)


@dataclass(frozen=True)
class CalibrationStep:
    """One calibration run: the input height, what the gauge measured, and the factor applied."""

    input_height: float  # m, wave.height of this run
    measured_height: float  # m, crest height at the gauge
    crest_time: float  # s, when the crest passed the gauge
    end_time: float  # s, length of the run
    #: input_height / target: the correction of the input (1 = none).
    factor: float


@dataclass
class Calibration:
    """The result of :func:`calibrate_height`.

    ``case`` is the corrected case (a dict, with the case's own ``run`` settings): pass it to
    :func:`overtop.simulate`. ``correction`` is the applied factor ``wave.height / target``.
    """

    case: dict[str, Any]
    target: float
    gauge_x: float
    tol: float
    steps: list[CalibrationStep] = field(default_factory=list)
    converged: bool = False

    @property
    def height(self) -> float:
        """The corrected input height (m): ``case["wave"]["height"]``."""
        return float(self.case["wave"]["height"])

    @property
    def correction(self) -> float:
        """The applied correction, input height / target height."""
        return self.height / self.target

    @property
    def error(self) -> float:
        """Relative error ``H_gauge / target - 1`` of the chosen input's run."""
        for s in self.steps:
            if s.input_height == self.height:
                return s.measured_height / self.target - 1.0
        return float("nan")

    def report(self) -> str:
        """A plain-text table of the iterations and the applied correction."""
        lines = [
            f"target H = {self.target:.6g} m at the gauge x = {self.gauge_x:.6g} m "
            f"(tolerance {self.tol:.2%})",
            "  run  input H (m)  measured H (m)  measured/target  factor  crest t (s)",
        ]
        for n, s in enumerate(self.steps):
            lines.append(
                f"  {n:3d}  {s.input_height:11.6f}  {s.measured_height:14.6f}  "
                f"{s.measured_height / self.target:15.4f}  {s.factor:6.4f}  {s.crest_time:11.4f}"
            )
        state = "converged" if self.converged else "NOT converged (best run kept)"
        lines.append(
            f"{state}: wave.height = {self.height:.6g} m, correction factor {self.correction:.4f} "
            f"(error at the gauge {self.error:+.2%})"
        )
        return "\n".join(lines)

    def as_dict(self) -> dict[str, Any]:
        """The record as plain data (for JSON or HDF5 attributes)."""
        return {
            "target": self.target,
            "gauge_x": self.gauge_x,
            "tol": self.tol,
            "converged": self.converged,
            "height": self.height,
            "correction": self.correction,
            "steps": [vars(s).copy() for s in self.steps],
        }


def _as_dict(case: CaseLike) -> dict[str, Any]:
    src = _case_source(case)
    return copy.deepcopy(src) if isinstance(src, dict) else tomllib.loads(src)


def _wave_geometry(case: dict[str, Any]) -> tuple[str, float, float, float]:
    """(method, depth d (m), gravity g, source x (m): the crest or the paddle's face)."""
    wave = case.get("wave")
    if not isinstance(wave, Mapping) or wave.get("type") != "solitary":
        raise _core.CaseError('wave: calibrate_height needs a [wave] with type = "solitary"')
    info = _core.describe(_case_source(case))
    d = float(info["wave_depth"])
    g = float(case.get("fluid", {}).get("gravity", 9.81))
    method = str(wave.get("method", "initial-condition"))
    if method == "initial-condition":
        return method, d, g, float(wave["crest_x"])
    # piston: the paddle's front (its wall's largest x) when it starts from rest
    paddles = [w for w in case.get("wall", []) if w.get("motion") in ("piston", "piston-solitary")]
    x_front = max(p[0] for p in paddles[0]["points"])
    return method, d, g, x_front


def _run_length(method: str, wave: SolitaryWave, x_source: float, gauge_x: float) -> float:
    """Simulated time (s) until the crest has passed the gauge, with a margin."""
    if method == "initial-condition":
        travel = (gauge_x - x_source) / wave.c
    else:  # the crest leaves the paddle at mid-stroke, T/2 after the start
        travel = 0.5 * wave.duration + (gauge_x - x_source - 0.5 * wave.stroke) / wave.c
    # margin: the crest 5 % half-length past the gauge, plus 10 % of the travel (slower SPH
    # crests, the initial adjustment)
    return travel + wave.half_length(0.05) / wave.c + 0.1 * travel


def calibrate_height(
    case: CaseLike,
    *,
    gauge_x: float,
    target: float,
    tol: float = 0.01,
    max_iter: int = 4,
    end_time: float | None = None,
    **simulate_kw: Any,
) -> Calibration:
    """Corrects ``wave.height`` so that the crest height measured at ``gauge_x`` equals ``target``.

    Parameters
    ----------
    case
        A case with a solitary ``[wave]`` (paddle or initial condition): path, TOML text or dict.
        The first run uses its ``wave.height`` (set it to the target, or to an earlier result).
    gauge_x
        x (m) of the gauge where the laboratory defines H; added to ``measure.gauges`` if absent.
    target
        The requested crest height there (m).
    tol
        Stop when ``|H_gauge / target - 1| < tol``.
    max_iter
        At most this many simulations.
    end_time
        Length of each calibration run (s). Default: until the crest has passed the gauge, from
        ``c = sqrt(g (d + H))``: the travel time (for a paddle, T/2 of the stroke plus the
        distance from mid-stroke) plus the 5 % half-length / c plus 10 % of the travel.
    simulate_kw
        Passed to :func:`overtop.simulate` (``threads``, ``progress``). Runs are written to a
        temporary folder and deleted.

    The iteration is a fixed point on the ratio for the second run,
    ``H_in <- H_in * target / H_gauge``, then the secant on ``H_gauge(H_in) = target`` (the ratio
    again where the secant is not usable). Returns a :class:`Calibration`: the corrected case
    (the converged input, else the best run's), and the record of every run.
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
    x_lo, x_hi = (float(v) for v in base.get("domain", {}).get("x", (math.nan, math.nan)))
    if not (isinstance(gauge_x, int | float) and x_lo <= gauge_x <= x_hi):
        raise _core.CaseError(
            f"gauge_x: {gauge_x!r} is outside the domain x-range [{x_lo:.6g}, {x_hi:.6g}]"
        )
    _core.validate_case_dict(base)
    method, d, g, x_source = _wave_geometry(base)
    if not target / d < LIMITING_HEIGHT_RATIO:
        raise ValueError(
            f"target: H/d = {target / d:.4g} is at or above the limiting solitary-wave height "
            f"{LIMITING_HEIGHT_RATIO} (d = {d:.6g} m)"
        )
    if not gauge_x > x_source:
        where = "wave.crest_x" if method == "initial-condition" else "the paddle"
        raise ValueError(
            f"gauge_x: {gauge_x} m must lie ahead of the wave's source ({where} at {x_source} m)"
        )

    gauges = [float(v) for v in base.get("measure", {}).get("gauges", [])]
    if not any(abs(v - gauge_x) <= 1e-12 for v in gauges):
        gauges.append(float(gauge_x))
    run_cfg = base.get("run", {})
    out_iv = float(run_cfg.get("output_interval", 0.1))
    user_series = float(run_cfg.get("series_interval", 0.0)) or out_iv / 20.0
    theory = str(base["wave"].get("theory", "rayleigh"))

    def measure(height: float, folder: Path, n: int) -> CalibrationStep:
        wave = SolitaryWave(height, d, g, theory)
        t_end = end_time or _run_length(method, wave, x_source, gauge_x)
        for _attempt in range(3):
            trial = copy.deepcopy(base)
            trial["wave"]["height"] = height
            trial.setdefault("measure", {})["gauges"] = gauges
            passage = 2.0 * wave.half_length(0.05) / wave.c
            trial["run"] = {
                **run_cfg,
                "end_time": t_end,
                "output_interval": t_end,
                "series_interval": min(user_series, passage / SAMPLES_PER_PASSAGE),
            }
            run = simulate(
                trial, output=folder / f"calibration_{n}.h5", overwrite=True, **simulate_kw
            )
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

    cal = Calibration(case=base, target=float(target), gauge_x=float(gauge_x), tol=float(tol))
    height = float(base["wave"]["height"])
    with tempfile.TemporaryDirectory(prefix="overtop_calibration_") as tmp:
        for n in range(max_iter):
            step = measure(height, Path(tmp), n)
            cal.steps.append(step)
            if abs(step.measured_height / target - 1.0) < tol:
                cal.converged = True
                break
            if not step.measured_height > 0.0:
                raise RuntimeError(
                    f"calibrate_height: no crest at the gauge x = {gauge_x} m "
                    f"(measured {step.measured_height:.3g} m with wave.height = {height:.6g} m)"
                )
            height = _next_height(cal.steps, target)
            if not height / d < MAX_INPUT_HEIGHT_RATIO:
                raise RuntimeError(
                    f"calibrate_height: the target {target} m at x = {gauge_x} m needs an input "
                    f"H/d = {height / d:.3g}, beyond {MAX_INPUT_HEIGHT_RATIO} (the gauge measured "
                    f"{step.measured_height:.6g} m for wave.height = {step.input_height:.6g} m)"
                )
    best = (
        cal.steps[-1]
        if cal.converged
        else min(cal.steps, key=lambda s: abs(s.measured_height / target - 1.0))
    )
    cal.case = copy.deepcopy(base)
    cal.case["wave"]["height"] = best.input_height
    return cal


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

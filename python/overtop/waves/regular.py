"""Linear waves and the piston wavemaker, the same formulas as the engine (``cpp/overtop/waves/
linear`` and ``paddle``), numpy-vectorised, for tests and for planning a flume.

* Dispersion ``omega^2 = g k tanh(k h)``: :func:`linear_wave_number` (Fenton & McKee 1990 start,
  then Newton), :func:`wavelength`, :func:`group_velocity`.
* Biesel (1951) piston transfer function ``H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh)``:
  :func:`piston_height_to_stroke` (``-> kh`` in shallow water, ``-> 2`` in deep water),
  :func:`piston_stroke`.
* Madsen (1971), J. Geophys. Res. 76(36), 8672-8683: the second-harmonic paddle amplitude
  ``X2 = H^2 / (32 h) (3 cosh kh / sinh^3 kh - 2 / (H/S))``: :func:`madsen_second_order_amplitude`.
* Miche (1944) breaking limit ``H_max = 0.142 L tanh kh``: :func:`miche_limit_height`.
* The paddle signal with its half-cosine ramp: :func:`ramp`, :func:`regular_paddle_x`.
* Incident and reflected waves from gauge records: :func:`incident_reflected`.

Units: m, s, rad/s, 1/m. Sources and the engine side: docs/waves.md.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]

#: Default ramp length in (peak) periods, as the engine's ``wave.ramp_time = 0``.
RAMP_PERIODS = 2.0


def _positive(name: str, value: ArrayLike) -> FloatArray:
    arr = np.asarray(value, dtype=np.float64)
    if not np.all(np.isfinite(arr) & (arr > 0.0)):
        raise ValueError(f"{name}: must be finite and > 0, got {value!r}")
    return arr


def linear_wave_number(period: ArrayLike, depth: ArrayLike, gravity: float = 9.81) -> FloatArray:
    """k (1/m) solving ``omega^2 = g k tanh(k h)`` with omega = 2 pi / period (s), depth h (m)."""
    t = _positive("period", period)
    h = _positive("depth", depth)
    g = float(_positive("gravity", gravity))
    x = (2.0 * np.pi / t) ** 2 * h / g  # x = y tanh y, y = kh
    y = x / np.tanh(x**0.75) ** (2.0 / 3.0)  # Fenton & McKee (1990)
    for _ in range(50):
        th = np.tanh(y)
        dy = (y * th - x) / (th + y * (1.0 - th * th))
        y = y - dy
        if np.all(np.abs(dy) <= 1e-15 * y):
            break
    return y / h


def wavelength(period: ArrayLike, depth: ArrayLike, gravity: float = 9.81) -> FloatArray:
    """L = 2 pi / k (m)."""
    return 2.0 * np.pi / linear_wave_number(period, depth, gravity)


def group_velocity(period: ArrayLike, depth: ArrayLike, gravity: float = 9.81) -> FloatArray:
    """cg = (L / T) (1 + 2kh / sinh 2kh) / 2 (m/s): the speed of a wave train's front."""
    k = linear_wave_number(period, depth, gravity)
    kh = k * np.asarray(depth, dtype=np.float64)
    return 2.0 * np.pi / (k * np.asarray(period, dtype=np.float64)) * 0.5 * (
        1.0 + 2.0 * kh / np.sinh(2.0 * kh)
    )


def piston_height_to_stroke(kh: ArrayLike) -> FloatArray:
    """Biesel's H/S at relative depth kh, as ``2 tanh kh / (1 + 2kh / sinh 2kh)`` (no overflow)."""
    y = _positive("kh", kh)
    two_y_over_sinh = 4.0 * y * np.exp(-2.0 * y) / -np.expm1(-4.0 * y)  # 2y / sinh 2y
    return 2.0 * np.tanh(y) / (1.0 + two_y_over_sinh)


def piston_stroke(
    height: ArrayLike, period: ArrayLike, depth: ArrayLike, gravity: float = 9.81
) -> FloatArray:
    """Full piston stroke S = H / (H/S) (m) for a regular wave of height H (m)."""
    kh = linear_wave_number(period, depth, gravity) * np.asarray(depth, dtype=np.float64)
    return _positive("height", height) / piston_height_to_stroke(kh)


def madsen_second_order_amplitude(
    height: ArrayLike, period: ArrayLike, depth: ArrayLike, gravity: float = 9.81
) -> FloatArray:
    """Madsen's (1971) second-harmonic paddle displacement amplitude X2 (m)."""
    h = np.asarray(depth, dtype=np.float64)
    kh = linear_wave_number(period, depth, gravity) * h
    inv_sinh2 = 4.0 * np.exp(-2.0 * kh) / np.expm1(-2.0 * kh) ** 2  # 1 / sinh^2 kh
    H = _positive("height", height)
    return H * H / (32.0 * h) * (3.0 * inv_sinh2 / np.tanh(kh) - 2.0 / piston_height_to_stroke(kh))


def miche_limit_height(period: ArrayLike, depth: ArrayLike, gravity: float = 9.81) -> FloatArray:
    """The steepest regular wave, ``0.142 L tanh kh`` (m) (Miche 1944)."""
    k = linear_wave_number(period, depth, gravity)
    return 0.142 * 2.0 * np.pi / k * np.tanh(k * np.asarray(depth, dtype=np.float64))


def ramp(t: ArrayLike, ramp_time: float, duration: float = 0.0) -> FloatArray:
    """The paddle's ramp r(t): ``(1 - cos(pi t / T_r)) / 2`` up over ramp_time (s), 1, then down
    over the last ramp_time of ``duration`` (s; 0 = never stops); 0 outside [0, duration]."""
    t = np.asarray(t, dtype=np.float64)
    stop = duration if duration > 0.0 else np.inf
    edge = np.minimum(t, stop - t)
    if ramp_time > 0.0:
        r = np.where(edge >= ramp_time, 1.0, 0.5 * (1.0 - np.cos(np.pi * edge / ramp_time)))
    else:
        r = np.ones_like(t)
    return np.where((t <= 0.0) | (t >= stop), 0.0, r)


def regular_paddle_x(
    t: ArrayLike,
    height: float,
    period: float,
    depth: float,
    *,
    order: int = 1,
    ramp_time: float = 0.0,
    duration: float = 0.0,
    gravity: float = 9.81,
) -> FloatArray:
    """Piston displacement (m) at t (s): ``r(t) [(S/2) sin(omega t) + X2 sin(2 omega t)]``, X2
    only for ``order = 2``; ``ramp_time = 0`` means 2 periods, as in the engine."""
    if order not in (1, 2):
        raise ValueError(f"order: must be 1 or 2, got {order}")
    omega = 2.0 * np.pi / period
    t = np.asarray(t, dtype=np.float64)
    x = 0.5 * piston_stroke(height, period, depth, gravity) * np.sin(omega * t)
    if order == 2:
        x = x + madsen_second_order_amplitude(height, period, depth, gravity) * np.sin(
            2.0 * omega * t
        )
    tr = ramp_time if ramp_time > 0.0 else RAMP_PERIODS * period
    return ramp(t, tr, duration) * x


def incident_reflected(
    t: ArrayLike,
    eta: ArrayLike,
    x: ArrayLike,
    period: float,
    depth: float,
    *,
    gravity: float = 9.81,
) -> tuple[float, float, float]:
    """Incident and reflected amplitudes (m) and the reflection coefficient Kr of a regular wave.

    Gauge records ``eta[:, j]`` (m) at positions ``x[j]`` (m), sampled at times t (s), are fitted
    by least squares at omega = 2 pi / period: each record to ``Re[Z_j e^{i omega t}]`` (plus a
    mean), then the Z_j to ``A e^{-i k x_j} + B e^{i k x_j}``, a wave travelling in +x and one in
    -x (Goda & Suzuki 1976 for two gauges; Mansard & Funke 1980 for more). Returns
    ``(|A|, |B|, |B| / |A|)``. Use a window of whole periods; the gauges must not all lie a whole
    number of half wavelengths apart (the split is then singular: a ValueError says so).
    """
    t = np.asarray(t, dtype=np.float64)
    e = np.asarray(eta, dtype=np.float64)
    xg = np.atleast_1d(np.asarray(x, dtype=np.float64))
    if e.ndim == 1:
        e = e[:, None]
    if e.shape != (t.size, xg.size):
        raise ValueError(f"eta: shape {e.shape} is not (len(t), len(x)) = {(t.size, xg.size)}")
    if xg.size < 2:
        raise ValueError("x: at least two gauges are needed")
    if not np.all(np.isfinite(e)):
        raise ValueError("eta: NaN or infinite values (a dry gauge?)")
    omega = 2.0 * np.pi / period
    basis = np.column_stack([np.cos(omega * t), np.sin(omega * t), np.ones_like(t)])
    (a, b, _), *_ = np.linalg.lstsq(basis, e, rcond=None)
    z = a - 1j * b
    k = float(linear_wave_number(period, depth, gravity))
    m = np.column_stack([np.exp(-1j * k * xg), np.exp(1j * k * xg)])
    if np.linalg.cond(m) > 1e3:
        raise ValueError(
            f"x: gauges {xg} are (nearly) whole half wavelengths apart at L = "
            f"{2.0 * np.pi / k:.4g} m: the incident and reflected waves cannot be split"
        )
    (amp_in, amp_re), *_ = np.linalg.lstsq(m, z, rcond=None)
    return float(abs(amp_in)), float(abs(amp_re)), float(abs(amp_re) / abs(amp_in))

"""Spectral and zero-crossing analysis of a free-surface elevation record eta(t).

Units: time in s, elevation in m, frequency in Hz, spectral density in m²/Hz (one-sided), the
n-th spectral moment ``m_n = ∫ f^n S(f) df`` in m²·Hz^n.

Spectral estimate
    The mean is removed and, by default, the plain periodogram of the whole record is taken
    (rectangular window, Δf = 1/duration): its m0 is exactly the record's variance (Parseval), so
    Hm0 = 4·std(eta). With ``segments > 1`` the estimate is Welch's (1967), "The use of fast
    Fourier transform for the estimation of power spectra", IEEE Trans. Audio Electroacoust. 15(2):
    overlapping segments (50 % by default), each with its mean removed and a periodic Hann window,
    their squared FFT magnitudes averaged; this leaks less into the high-frequency tail (m2) but
    weights the record unevenly. Both are scaled to a one-sided density, the window's power divided
    out: ``Σ S Δf = Σ (x w)² / Σ w²`` per segment.

Wave parameters (EurOtop 2018 §1.4 and TAW 2002; definitions in shared/reference/empirical.md §0)
    ``Hm0 = 4 sqrt(m0)``, ``Tm-1,0 = m-1/m0``, ``Tm01 = m0/m1``, ``Tm02 = sqrt(m0/m2)``; moments
    are sums over the bins inside ``[f_min, f_max]`` (the bin at f = 0 is never used).
    ``Tp = 1/fp``, with fp the peak of the spectrum smoothed by a Hann-shaped moving average 10 %
    of the mean frequency m1/m0 wide (``smoothing``), refined by the vertex of a parabola through
    the log density of the peak bin and its two neighbours. A pure sine comes out within a small
    fraction of a bin; a 100-wave sea record's Tp still scatters by a few per cent (the peak of a
    short record is a noisy statistic).

Zero-down-crossing analysis (IAHR 1989, "List of sea-state parameters", J. Waterw. Port Coastal
Ocean Eng. 115(6)): a wave runs from one down-crossing of the still level to the next; crossing
times are interpolated linearly, crest and trough by a parabola through the extreme sample and its
neighbours.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]

#: Largest relative deviation of a time step from the mean step for a record to count as uniform.
UNIFORM_RTOL = 1e-3

# --------------------------------------------------------------------------------------------
# input validation and small numerical helpers
# --------------------------------------------------------------------------------------------


def _as_record(t: ArrayLike, eta: ArrayLike, *, uniform: bool) -> tuple[FloatArray, FloatArray]:
    """The record as float64 arrays, checked; a ValueError names the offending argument."""
    t_arr = np.asarray(t, dtype=np.float64)
    eta_arr = np.asarray(eta, dtype=np.float64)
    if t_arr.ndim != 1:
        raise ValueError(f"t: must be one-dimensional, got shape {t_arr.shape}")
    if eta_arr.shape != t_arr.shape:
        raise ValueError(f"eta: shape {eta_arr.shape} does not match t's shape {t_arr.shape}")
    if t_arr.size < 2:
        raise ValueError(f"t: at least 2 samples are needed, got {t_arr.size}")
    for name, arr in (("t", t_arr), ("eta", eta_arr)):
        bad = ~np.isfinite(arr)
        if bad.any():
            raise ValueError(
                f"{name}: {int(bad.sum())} NaN or infinite value(s), first at index "
                f"{int(np.argmax(bad))}"
            )
    dt = np.diff(t_arr)
    if np.any(dt <= 0.0):
        raise ValueError(f"t: must be strictly increasing (index {int(np.argmax(dt <= 0.0)) + 1})")
    if uniform:
        mean_dt = (t_arr[-1] - t_arr[0]) / (t_arr.size - 1)
        deviation = float(np.max(np.abs(dt - mean_dt)) / mean_dt)
        if deviation > UNIFORM_RTOL:
            raise ValueError(
                f"t: not uniformly sampled (time steps deviate by up to {deviation:.2%} from the "
                f"mean step {mean_dt:.6g} s); resample with resample_uniform(t, eta) first"
            )
    return t_arr, eta_arr


def _band(f_min: float | None, f_max: float | None, f_nyquist: float) -> tuple[float, float]:
    """Resolves and checks the frequency band [f_min, f_max] (Hz); None means 0 / Nyquist."""
    lo = 0.0 if f_min is None else float(f_min)
    hi = f_nyquist if f_max is None else float(f_max)
    if not np.isfinite(lo) or lo < 0.0:
        raise ValueError(f"f_min: must be a finite frequency >= 0 Hz, got {f_min}")
    if not np.isfinite(hi) or hi <= lo:
        raise ValueError(f"f_max: must be a finite frequency > f_min = {lo} Hz, got {f_max}")
    return lo, hi


def _parabola_vertex(
    x: FloatArray, y: FloatArray, i: NDArray[np.intp]
) -> tuple[FloatArray, FloatArray]:
    """Vertex (x*, y*) of the parabola through samples i-1, i, i+1 of y(x), for each index in i.

    Where a neighbour is missing (record ends) or the three points are collinear, the sample itself
    is returned. x* is clamped to [x[i-1], x[i+1]]. Works for non-uniform x.
    """
    i = np.asarray(i, dtype=np.intp)
    x_v = x[i].copy()
    y_v = y[i].copy()
    inner = (i > 0) & (i < x.size - 1)
    if not inner.any():
        return x_v, y_v
    j = i[inner]
    h0, h2 = x[j - 1] - x[j], x[j + 1] - x[j]
    d0, d2 = (y[j - 1] - y[j]) / h0, (y[j + 1] - y[j]) / h2
    curvature = (d2 - d0) / (h2 - h0)
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = d0 - curvature * h0
        u = np.clip(-slope / (2.0 * curvature), h0, h2)
        y_peak = y[j] + slope * u + curvature * u * u
    ok = curvature != 0.0
    x_v[inner] = np.where(ok, x[j] + u, x[j])
    y_v[inner] = np.where(ok, y_peak, y[j])
    return x_v, y_v


def _hann_smooth(values: FloatArray, width: int) -> FloatArray:
    """Weighted moving average with a Hann-shaped kernel of ``width`` points (odd; 1 = none).

    Near the ends the weights that fall outside the array are dropped and the rest renormalised.
    """
    if width <= 1:
        return values.copy()
    kernel = np.sin(np.pi * (np.arange(width) + 1.0) / (width + 1.0)) ** 2
    return np.convolve(values, kernel, mode="same") / np.convolve(
        np.ones_like(values), kernel, mode="same"
    )


# --------------------------------------------------------------------------------------------
# spectrum
# --------------------------------------------------------------------------------------------

_WINDOWS: dict[str, Callable[[int], FloatArray]] = {
    # periodic Hann window, the usual choice for spectral estimation (Harris 1978)
    "hann": lambda n: 0.5 - 0.5 * np.cos(2.0 * np.pi * np.arange(n) / n),
    "boxcar": lambda n: np.ones(n),
}


@dataclass(frozen=True)
class SpectralParameters:
    """Spectral wave parameters of a record over the band [f_min, f_max].

    Attributes: hm0 (m), tp (s), fp (Hz), tm_minus1_0 = m-1/m0 (s), tm01 = m0/m1 (s),
    tm02 = sqrt(m0/m2) (s), the moments m_minus1 (m²·s), m0 (m²), m1 (m²/s), m2 (m²/s²), and the
    band limits f_min, f_max (Hz) actually used.
    """

    hm0: float
    tp: float
    fp: float
    tm_minus1_0: float
    tm01: float
    tm02: float
    m_minus1: float
    m0: float
    m1: float
    m2: float
    f_min: float
    f_max: float


@dataclass(frozen=True)
class Spectrum:
    """One-sided variance density spectrum S(f) (m²/Hz) on the frequencies f (Hz), f[0] = 0.

    ``n_segments`` segments of ``segment_samples`` samples each were averaged with ``window``.
    """

    f: FloatArray = field(repr=False, compare=False)
    density: FloatArray = field(repr=False, compare=False)
    n_segments: int
    segment_samples: int
    window: str

    @property
    def df(self) -> float:
        """Frequency resolution (Hz)."""
        return float(self.f[1] - self.f[0])

    def _in_band(self, f_min: float | None, f_max: float | None) -> NDArray[np.bool_]:
        lo, hi = _band(f_min, f_max, float(self.f[-1]))
        return (self.f > 0.0) & (self.f >= lo) & (self.f <= hi)

    def moment(self, n: int, f_min: float | None = None, f_max: float | None = None) -> float:
        """Spectral moment m_n = Σ f^n S(f) Δf over the bins in [f_min, f_max] with f > 0."""
        band = self._in_band(f_min, f_max)
        return float(np.sum(self.f[band] ** n * self.density[band]) * self.df)

    def peak_frequency(
        self, f_min: float | None = None, f_max: float | None = None, *, smoothing: float = 0.1
    ) -> float:
        """Peak frequency fp (Hz) in [f_min, f_max] of the smoothed spectrum.

        The spectrum is smoothed by a Hann-shaped moving average ``smoothing · fm`` wide, with fm =
        m1/m0 the band's mean frequency (0 = no smoothing), and the peak bin is refined by the
        vertex of the parabola through the log density of that bin and its two neighbours.
        """
        if not np.isfinite(smoothing) or smoothing < 0.0:
            raise ValueError(f"smoothing: must be a relative bandwidth >= 0, got {smoothing}")
        band = self._in_band(f_min, f_max)
        f, density = self.f[band], self.density[band]
        if f.size == 0 or not np.any(density > 0.0):
            raise ValueError(
                f"eta: no variance in the band [{f_min}, {f_max}] Hz (a constant record?)"
            )
        f_mean = float(np.sum(f * density) / np.sum(density))
        width = int(round(smoothing * f_mean / self.df))
        smooth = _hann_smooth(density, width + 1 - width % 2)
        k = int(np.argmax(smooth))
        if k in (0, f.size - 1) or np.any(smooth[k - 1 : k + 2] <= 0.0):
            return float(f[k])
        f_peak, _ = _parabola_vertex(f, np.log(np.maximum(smooth, np.finfo(float).tiny)), [k])
        return float(f_peak[0])

    def parameters(
        self, f_min: float | None = None, f_max: float | None = None, *, smoothing: float = 0.1
    ) -> SpectralParameters:
        """Hm0, Tp and the mean periods of this spectrum over [f_min, f_max] (Hz); ``smoothing`` as
        in :meth:`peak_frequency`."""
        lo, hi = _band(f_min, f_max, float(self.f[-1]))
        m_minus1, m0, m1, m2 = (self.moment(n, lo, hi) for n in (-1, 0, 1, 2))
        if m0 <= 0.0:
            raise ValueError(f"eta: no variance in the band [{lo}, {hi}] Hz (a constant record?)")
        fp = self.peak_frequency(lo, hi, smoothing=smoothing)
        return SpectralParameters(
            hm0=4.0 * float(np.sqrt(m0)),
            tp=1.0 / fp,
            fp=fp,
            tm_minus1_0=m_minus1 / m0,
            tm01=m0 / m1,
            tm02=float(np.sqrt(m0 / m2)),
            m_minus1=m_minus1,
            m0=m0,
            m1=m1,
            m2=m2,
            f_min=lo,
            f_max=hi,
        )


def wave_spectrum(
    t: ArrayLike,
    eta: ArrayLike,
    *,
    segments: int = 1,
    overlap: float = 0.5,
    window: str | None = None,
) -> Spectrum:
    """One-sided variance density spectrum (m²/Hz) of a uniformly sampled record.

    Parameters
    ----------
    t, eta
        Time (s, uniform, strictly increasing) and elevation (m).
    segments
        1 (default): the plain periodogram of the whole record, Δf = 1/duration, whose m0 is the
        record's variance. More: Welch's average of that many overlapping segments, whose length
        is chosen so that they span the record (smoother, coarser Δf, less leakage).
    overlap
        Fraction of a segment shared with the next one, in [0, 1) (Welch only).
    window
        ``"boxcar"`` (no taper) or ``"hann"`` (periodic Hann); default boxcar for one segment,
        Hann for several.
    """
    t_arr, x = _as_record(t, eta, uniform=True)
    if int(segments) != segments or segments < 1:
        raise ValueError(f"segments: must be an integer >= 1, got {segments}")
    if not 0.0 <= overlap < 1.0:
        raise ValueError(f"overlap: must be in [0, 1), got {overlap}")
    window = ("boxcar" if segments == 1 else "hann") if window is None else window
    if window not in _WINDOWS:
        raise ValueError(f"window: must be one of {sorted(_WINDOWS)}, got {window!r}")
    n = x.size
    fs = (n - 1) / (t_arr[-1] - t_arr[0])
    length = int(n / (1.0 + (segments - 1) * (1.0 - overlap)))
    if length < 4:
        raise ValueError(f"segments: {segments} segment(s) of a {n}-sample record are too short")
    step = max(1, round(length * (1.0 - overlap)))
    starts = np.arange(0, n - length + 1, step)
    pieces = x[starts[:, None] + np.arange(length)]
    pieces = pieces - pieces.mean(axis=1, keepdims=True)
    w = _WINDOWS[window](length)
    power = np.abs(np.fft.rfft(pieces * w, axis=1)) ** 2 / (fs * np.sum(w * w))
    density = power.mean(axis=0)
    # one-sided: every bin except DC (and Nyquist for an even length) carries both signs of f
    density[1 : (length + 1) // 2] *= 2.0
    return Spectrum(
        f=np.fft.rfftfreq(length, d=1.0 / fs),
        density=density,
        n_segments=int(starts.size),
        segment_samples=length,
        window=window,
    )


def spectral_parameters(
    t: ArrayLike,
    eta: ArrayLike,
    *,
    f_min: float | None = None,
    f_max: float | None = None,
    segments: int = 1,
    overlap: float = 0.5,
    window: str | None = None,
    smoothing: float = 0.1,
) -> SpectralParameters:
    """Hm0, Tp, Tm-1,0, Tm01, Tm02 of a uniformly sampled record over the band [f_min, f_max] (Hz).

    The spectrum is :func:`wave_spectrum` (``segments``, ``overlap``, ``window``; by default the
    plain periodogram); ``smoothing`` is the relative width of the smoothing used for the peak
    search only (see :meth:`Spectrum.peak_frequency`). ``f_min``/``f_max`` default to 0 and the
    Nyquist frequency; the bin at f = 0 is never included.
    """
    spectrum = wave_spectrum(t, eta, segments=segments, overlap=overlap, window=window)
    return spectrum.parameters(f_min, f_max, smoothing=smoothing)


def resample_uniform(
    t: ArrayLike, eta: ArrayLike, dt: float | None = None
) -> tuple[FloatArray, FloatArray]:
    """Linearly interpolates a record onto t[0] + k·dt (s); dt defaults to the median time step."""
    t_arr, x = _as_record(t, eta, uniform=False)
    step = float(np.median(np.diff(t_arr))) if dt is None else float(dt)
    if not np.isfinite(step) or step <= 0.0:
        raise ValueError(f"dt: must be a finite time step > 0 s, got {dt}")
    n = int(np.floor((t_arr[-1] - t_arr[0]) / step * (1.0 + 1e-12))) + 1
    t_new = t_arr[0] + step * np.arange(n)
    return t_new, np.interp(t_new, t_arr, x)


# --------------------------------------------------------------------------------------------
# synthetic seas
# --------------------------------------------------------------------------------------------


def _jonswap_shape(x: FloatArray, gamma: float, sigma_a: float, sigma_b: float) -> FloatArray:
    """Unnormalised JONSWAP shape at x = f/fp (Hasselmann et al. 1973)."""
    out = np.zeros_like(x)
    pos = x > 0.0
    xp = x[pos]
    sigma = np.where(xp <= 1.0, sigma_a, sigma_b)
    peak = gamma ** np.exp(-((xp - 1.0) ** 2) / (2.0 * sigma**2))
    out[pos] = xp**-5 * np.exp(-1.25 * xp**-4) * peak
    return out


@functools.lru_cache(maxsize=64)
def _jonswap_area(gamma: float, sigma_a: float, sigma_b: float) -> float:
    """∫_0^∞ of the unnormalised shape in x = f/fp (trapezoid to x = 60, plus the x^-5 tail)."""
    x = np.linspace(0.0, 60.0, 600_001)
    y = _jonswap_shape(x, gamma, sigma_a, sigma_b)
    return float(0.5 * np.sum((y[1:] + y[:-1]) * np.diff(x)) + 0.25 * 60.0**-4)


def jonswap_spectrum(
    f: ArrayLike,
    hm0: float,
    tp: float,
    *,
    gamma: float = 3.3,
    sigma_a: float = 0.07,
    sigma_b: float = 0.09,
) -> FloatArray:
    """JONSWAP variance density S(f) (m²/Hz) with significant height hm0 (m) and peak period tp (s).

    Shape of Hasselmann et al. (1973), "Measurements of wind-wave growth and swell decay during the
    Joint North Sea Wave Project (JONSWAP)", Dtsch. Hydrogr. Z. A8(12):
    ``S ∝ f^-5 exp(-5/4 (fp/f)^4) · gamma^exp(-(f - fp)² / (2 sigma² fp²))``, with sigma = sigma_a
    for f <= fp and sigma_b above. Instead of Phillips' constant alpha the shape is scaled so that
    ``4 sqrt(∫_0^∞ S df) = hm0`` (the integral is taken numerically, independent of ``f``).
    gamma = 1 is the Pierson–Moskowitz spectrum.
    """
    if not hm0 > 0.0:
        raise ValueError(f"hm0: must be > 0 m, got {hm0}")
    if not tp > 0.0:
        raise ValueError(f"tp: must be > 0 s, got {tp}")
    if not gamma >= 1.0:
        raise ValueError(f"gamma: must be >= 1, got {gamma}")
    if not (sigma_a > 0.0 and sigma_b > 0.0):
        raise ValueError(f"sigma_a, sigma_b: must be > 0, got {sigma_a}, {sigma_b}")
    x = np.asarray(f, dtype=np.float64) * tp
    area = _jonswap_area(float(gamma), float(sigma_a), float(sigma_b))
    # ∫ S df = (hm0/4)² with df = dx/tp
    return (hm0 / 4.0) ** 2 * tp / area * _jonswap_shape(x, gamma, sigma_a, sigma_b)


def random_phase_record(
    density: Callable[[FloatArray], ArrayLike],
    duration: float,
    dt: float,
    *,
    seed: int = 0,
) -> tuple[FloatArray, FloatArray]:
    """Synthetic elevation record (t in s, eta in m) of a sea with variance density ``density(f)``.

    Random-phase method: ``eta(t) = Σ a_k cos(2π f_k t + φ_k)`` over the FFT frequencies
    ``f_k = k / (N dt)``, 0 < f_k < 1/(2 dt), with ``a_k = sqrt(2 S(f_k) Δf)`` and φ_k uniform in
    [0, 2π) from ``numpy.random.default_rng(seed)``. The record is periodic in ``N dt`` and its
    variance is exactly ``Σ S(f_k) Δf``. Example: ``random_phase_record(lambda f:
    jonswap_spectrum(f, 1.0, 8.0), 1000 * 8.0, 0.2, seed=1)``.
    """
    if not dt > 0.0:
        raise ValueError(f"dt: must be > 0 s, got {dt}")
    n = round(duration / dt)
    if n < 4:
        raise ValueError(f"duration: must span at least 4 time steps, got {duration} s")
    f = np.fft.rfftfreq(n, d=dt)
    df = f[1]
    inner = slice(1, (n + 1) // 2)  # no DC, no Nyquist bin
    amplitude = np.zeros_like(f)
    amplitude[inner] = np.sqrt(2.0 * np.asarray(density(f[inner]), dtype=np.float64) * df)
    phase = np.random.default_rng(seed).uniform(0.0, 2.0 * np.pi, f.size)
    eta = np.fft.irfft(0.5 * n * amplitude * np.exp(1j * phase), n=n)
    return dt * np.arange(n), eta


# --------------------------------------------------------------------------------------------
# zero-crossing analysis and solitary crests
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ZeroCrossingStats:
    """Zero-down-crossing statistics of a record.

    Attributes: n_waves; h_third = H1/3, the mean of the highest third of the wave heights (m);
    h_max, h_mean, h_rms (m); t_mean, the mean zero-crossing period Tz (s); t_h_third, the mean
    period of the highest third (s); still_level (m), the level whose down-crossings delimit the
    waves; heights (m) and periods (s) of the individual waves, in time order.
    """

    n_waves: int
    h_third: float
    h_max: float
    h_mean: float
    h_rms: float
    t_mean: float
    t_h_third: float
    still_level: float
    heights: FloatArray = field(repr=False, compare=False)
    periods: FloatArray = field(repr=False, compare=False)


def _segment_extreme(
    t: FloatArray, e: FloatArray, starts: NDArray[np.intp], sign: float
) -> FloatArray:
    """Parabola-refined maximum of sign·e over each segment e[starts[k]:starts[k+1]], times sign."""
    y = sign * e
    seg_max = np.maximum.reduceat(y, starts)[:-1]
    seg_id = np.repeat(np.arange(starts.size - 1), np.diff(starts))
    idx = np.arange(starts[0], starts[-1])
    at_max = y[idx] == seg_max[seg_id]
    _, first = np.unique(seg_id[at_max], return_index=True)
    _, value = _parabola_vertex(t, y, idx[at_max][first])
    return sign * value


def zero_crossing(
    t: ArrayLike, eta: ArrayLike, *, still_level: float | None = None
) -> ZeroCrossingStats:
    """Zero-down-crossing analysis of a record (t in s, strictly increasing; eta in m).

    ``still_level`` (m) defaults to the record mean. Only complete waves, between the first and the
    last down-crossing, are counted; a record without two down-crossings raises ValueError.
    """
    t_arr, x = _as_record(t, eta, uniform=False)
    level = float(np.mean(x)) if still_level is None else float(still_level)
    if not np.isfinite(level):
        raise ValueError(f"still_level: must be finite, got {still_level}")
    e = x - level
    above = e >= 0.0
    down = np.flatnonzero(above[:-1] & ~above[1:])
    if down.size < 2:
        raise ValueError("eta: fewer than two zero-down-crossings, no complete wave in the record")
    t_cross = t_arr[down] + (t_arr[down + 1] - t_arr[down]) * e[down] / (e[down] - e[down + 1])
    starts = down + 1
    heights = _segment_extreme(t_arr, e, starts, 1.0) - _segment_extreme(t_arr, e, starts, -1.0)
    periods = np.diff(t_cross)
    order = np.argsort(heights)[::-1]
    third = order[: max(1, heights.size // 3)]
    return ZeroCrossingStats(
        n_waves=int(heights.size),
        h_third=float(heights[third].mean()),
        h_max=float(heights.max()),
        h_mean=float(heights.mean()),
        h_rms=float(np.sqrt(np.mean(heights**2))),
        t_mean=float(periods.mean()),
        t_h_third=float(periods[third].mean()),
        still_level=level,
        heights=heights,
        periods=periods,
    )


@dataclass(frozen=True)
class SolitaryCrest:
    """Crest of a single (solitary) wave at a gauge: height above the still level (m), the time the
    crest passes (s), and the still level (m) taken from the start of the record."""

    height: float
    arrival_time: float
    still_level: float


def solitary_crest(t: ArrayLike, eta: ArrayLike, *, still_window: float = 0.0) -> SolitaryCrest:
    """Crest height H = max(eta) − still level (m) and its arrival time (s) of a solitary wave.

    The still level is the mean of eta over the first ``still_window`` seconds of the record (the
    first sample alone for 0), so the gauge must see undisturbed water at the start. The crest is
    refined by a parabola through the highest sample and its neighbours.
    """
    t_arr, x = _as_record(t, eta, uniform=False)
    if not np.isfinite(still_window) or still_window < 0.0:
        raise ValueError(f"still_window: must be a duration >= 0 s, got {still_window}")
    level = float(np.mean(x[t_arr <= t_arr[0] + still_window]))
    t_peak, crest = _parabola_vertex(t_arr, x, np.array([int(np.argmax(x))]))
    return SolitaryCrest(
        height=float(crest[0]) - level, arrival_time=float(t_peak[0]), still_level=level
    )

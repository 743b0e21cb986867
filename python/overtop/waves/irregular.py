"""Irregular piston waves, the same numbers as the engine (``cpp/overtop/waves/irregular``).

The variance spectrum is cut into ``components`` equal bins over ``fp [band_min, band_max]``; each
bin's centre frequency f_i carries a linear component of amplitude ``a_i = sqrt(2 S(f_i) df)``
and phase ``2 pi u_i``, u_i uniform in [0, 1) from SplitMix64 (Steele, Lea & Flood 2014,
"Fast splittable pseudorandom number generators", OOPSLA) seeded with ``seed``, drawn in order of
frequency. The piston moves each component through Biesel's transfer function:
``X(t) = r(t) sum_i a_i / (H/S)(k_i h) sin(2 pi f_i t + phase_i)``.

Spectra (m^2/Hz, one-sided): JONSWAP (Hasselmann et al. 1973) scaled so that ``m0 = Hm0^2 / 16``
(:func:`overtop.analysis.jonswap_spectrum`), and Pierson & Moskowitz (1964) in closed form
``S = (5/16) Hm0^2 fp^4 f^-5 exp(-5/4 (fp/f)^4)`` (:func:`pierson_moskowitz_spectrum`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..analysis.spectral import jonswap_spectrum
from .regular import RAMP_PERIODS, linear_wave_number, piston_height_to_stroke, ramp

FloatArray = NDArray[np.float64]
SPECTRA = ("jonswap", "pierson-moskowitz")
_MASK = (1 << 64) - 1


def pierson_moskowitz_spectrum(f: ArrayLike, hm0: float, tp: float) -> FloatArray:
    """Pierson-Moskowitz variance density (m^2/Hz) of significant height hm0 (m), peak tp (s)."""
    if not hm0 > 0.0:
        raise ValueError(f"hm0: must be > 0 m, got {hm0}")
    if not tp > 0.0:
        raise ValueError(f"tp: must be > 0 s, got {tp}")
    f = np.asarray(f, dtype=np.float64)
    fp = 1.0 / tp
    out = np.zeros_like(f)
    pos = f > 0.0
    out[pos] = 5.0 / 16.0 * hm0**2 * fp**4 / f[pos] ** 5 * np.exp(-1.25 * (fp / f[pos]) ** 4)
    return out


def splitmix64_uniform(seed: int, n: int) -> FloatArray:
    """The first n uniforms in [0, 1) of SplitMix64 from ``seed``: (next() >> 11) * 2^-53."""
    if not (isinstance(seed, int) and seed >= 0):
        raise ValueError(f"seed: must be an integer >= 0, got {seed!r}")
    state = seed & _MASK
    out = np.empty(n)
    for i in range(n):
        state = (state + 0x9E3779B97F4A7C15) & _MASK
        z = state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & _MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & _MASK
        z ^= z >> 31
        out[i] = (z >> 11) * 2.0**-53
    return out


@dataclass(frozen=True)
class IrregularComponents:
    """Linear components of a sea at the paddle: eta = sum a cos(2 pi f t + phase).

    f (Hz), amplitude a (m), phase (rad), the bin width df (Hz) and the peak period tp (s)."""

    f: FloatArray
    amplitude: FloatArray
    phase: FloatArray
    df: float
    tp: float

    @property
    def hm0(self) -> float:
        """4 sqrt(sum a^2 / 2) (m): the Hm0 the band holds."""
        return float(4.0 * np.sqrt(0.5 * np.sum(self.amplitude**2)))

    def eta(self, t: ArrayLike) -> FloatArray:
        """Linear surface elevation (m) the components make at the paddle, at times t (s)."""
        t = np.asarray(t, dtype=np.float64)
        arg = 2.0 * np.pi * self.f[:, None] * t.ravel()[None, :] + self.phase[:, None]
        return (self.amplitude[:, None] * np.cos(arg)).sum(axis=0).reshape(t.shape)


def irregular_components(
    hm0: float,
    tp: float,
    *,
    spectrum: str = "jonswap",
    gamma: float = 3.3,
    components: int = 200,
    band: tuple[float, float] = (0.5, 3.0),
    seed: int = 0,
) -> IrregularComponents:
    """The components the engine's paddle makes for the [wave] keys of the same names
    (``band = (band_min, band_max)`` in multiples of fp = 1/tp)."""
    if spectrum not in SPECTRA:
        raise ValueError(f"spectrum: must be one of {SPECTRA}, got {spectrum!r}")
    if not (isinstance(components, int) and components >= 1):
        raise ValueError(f"components: must be an integer >= 1, got {components!r}")
    lo, hi = band
    if not 0.0 < lo < hi:
        raise ValueError(f"band: must be (band_min, band_max), 0 < band_min < band_max, got {band}")
    fp = 1.0 / tp
    df = (hi - lo) * fp / components
    f = lo * fp + (np.arange(components) + 0.5) * df
    if spectrum == "pierson-moskowitz":
        s = pierson_moskowitz_spectrum(f, hm0, tp)
    else:
        s = jonswap_spectrum(f, hm0, tp, gamma=gamma)
    phase = 2.0 * np.pi * splitmix64_uniform(seed, components)
    return IrregularComponents(f, np.sqrt(2.0 * s * df), phase, df, tp)


def irregular_paddle_x(
    t: ArrayLike,
    waves: IrregularComponents,
    depth: float,
    *,
    ramp_time: float = 0.0,
    duration: float = 0.0,
    gravity: float = 9.81,
) -> FloatArray:
    """Piston displacement (m) at t (s) for these components; ``ramp_time = 0`` means 2 Tp."""
    t = np.asarray(t, dtype=np.float64)
    kh = linear_wave_number(1.0 / waves.f, depth, gravity) * depth
    x_amp = waves.amplitude / piston_height_to_stroke(kh)
    arg = 2.0 * np.pi * waves.f[:, None] * t.ravel()[None, :] + waves.phase[:, None]
    x = (x_amp[:, None] * np.sin(arg)).sum(axis=0).reshape(t.shape)
    tr = ramp_time if ramp_time > 0.0 else RAMP_PERIODS * waves.tp
    return ramp(t, tr, duration) * x

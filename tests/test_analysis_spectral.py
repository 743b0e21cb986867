"""Wave analysis helpers: spectral parameters, zero-crossing statistics, solitary crests.

Reference ratios for JONSWAP (Tp/Tm-1,0 = 1.107 for gamma = 3.3, ...) are those of
shared/reference/empirical.md §0 (a numerical integration to 20 fp).
"""

from __future__ import annotations

import numpy as np
import pytest
from overtop.analysis import (
    jonswap_spectrum,
    random_phase_record,
    resample_uniform,
    solitary_crest,
    spectral_parameters,
    wave_spectrum,
    zero_crossing,
)

HM0, TP = 1.0, 8.0  # m, s: a design sea state


def jonswap_sea(seed: int, n_peaks: float = 120.0, gamma: float = 3.3):
    """A random-phase JONSWAP record of n_peaks peak periods, sampled at Tp/40 (Nyquist 20 fp)."""
    return random_phase_record(
        lambda f: jonswap_spectrum(f, HM0, TP, gamma=gamma), n_peaks * TP, TP / 40.0, seed=seed
    )


def sine(amplitude: float, period: float, n_periods: float, level: float = 0.0, per: int = 20):
    t = np.arange(0.0, n_periods * period, period / per)
    return t, level + amplitude * np.sin(2.0 * np.pi * t / period + 0.3)


# ---------------------------------------------------------------- the JONSWAP spectrum itself


@pytest.mark.parametrize(
    ("gamma", "tp_over_tm10", "tm02_over_tp"), [(3.3, 1.107, 0.778), (1.0, 1.167, 0.712)]
)
def test_jonswap_spectrum_normalisation_and_period_ratios(gamma, tp_over_tm10, tm02_over_tp):
    f = np.linspace(0.0, 20.0 / TP, 400_001)[1:]
    s = jonswap_spectrum(f, HM0, TP, gamma=gamma)
    df = f[1] - f[0]
    m = {n: np.sum(f**n * s) * df for n in (-1, 0, 1, 2)}
    assert 4.0 * np.sqrt(m[0]) == pytest.approx(HM0, rel=1e-3)
    assert f[np.argmax(s)] == pytest.approx(1.0 / TP, rel=1e-3)
    assert TP / (m[-1] / m[0]) == pytest.approx(tp_over_tm10, rel=2e-3)
    assert np.sqrt(m[0] / m[2]) / TP == pytest.approx(tm02_over_tp, rel=2e-3)
    if gamma == 3.3:
        assert (m[0] / m[1]) / TP == pytest.approx(0.834, rel=2e-3)


def test_jonswap_spectrum_rejects_bad_arguments():
    with pytest.raises(ValueError, match="hm0"):
        jonswap_spectrum([0.1], -1.0, TP)
    with pytest.raises(ValueError, match="tp"):
        jonswap_spectrum([0.1], HM0, 0.0)
    with pytest.raises(ValueError, match="gamma"):
        jonswap_spectrum([0.1], HM0, TP, gamma=0.5)


# ---------------------------------------------------------------- spectral parameters


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_jonswap_sea_reproduces_hm0_and_tp(seed):
    t, eta = jonswap_sea(seed)
    p = spectral_parameters(t, eta)
    assert p.hm0 == pytest.approx(HM0, rel=0.05)
    assert p.tp == pytest.approx(TP, rel=0.05)
    assert p.fp == pytest.approx(1.0 / p.tp)


@pytest.mark.parametrize("seed", [0, 5])
def test_jonswap_mean_periods_over_tp(seed):
    """Tm-1,0/Tp = 1/1.107 for gamma = 3.3 (empirical.md §0), and Tm01, Tm02 likewise, to 3 %."""
    t, eta = jonswap_sea(seed)
    p = spectral_parameters(t, eta)
    assert p.tm_minus1_0 / p.tp == pytest.approx(1.0 / 1.107, rel=0.03)
    assert p.tm01 / p.tp == pytest.approx(0.834, rel=0.03)
    assert p.tm02 / p.tp == pytest.approx(0.778, rel=0.03)
    assert p.tm_minus1_0 == pytest.approx(p.m_minus1 / p.m0)
    assert p.hm0 == pytest.approx(4.0 * np.sqrt(p.m0))


@pytest.mark.parametrize("n_periods", [20.0, 37.3, 60.0])
@pytest.mark.parametrize("period", [1.0, 2.3])
def test_sine_hm0_and_tp(period, n_periods):
    a = 0.05
    t, eta = sine(a, period, n_periods, level=0.3)
    p = spectral_parameters(t, eta)
    assert p.hm0 == pytest.approx(4.0 * a / np.sqrt(2.0), rel=0.01)  # = 2 sqrt(2) a
    assert p.tp == pytest.approx(period, rel=0.01)
    welch = spectral_parameters(t, eta, segments=4)
    assert welch.hm0 == pytest.approx(2.0 * np.sqrt(2.0) * a, rel=0.01)
    assert welch.tp == pytest.approx(period, rel=0.01)


def test_periodogram_m0_is_the_variance():
    t, eta = sine(0.1, 1.3, 41.7, level=2.0)
    eta = eta + 0.02 * np.random.default_rng(3).standard_normal(eta.size)
    spectrum = wave_spectrum(t, eta)
    assert spectrum.window == "boxcar" and spectrum.n_segments == 1
    assert spectrum.moment(0) == pytest.approx(np.var(eta), rel=1e-12)
    welch = wave_spectrum(t, eta, segments=8)
    assert welch.window == "hann" and welch.n_segments == 8
    assert welch.df > spectrum.df


def test_frequency_band_limits_select_one_component():
    t = np.arange(0.0, 400.0, 0.05)
    eta = 0.2 * np.sin(2 * np.pi * t / 10.0) + 0.05 * np.sin(2 * np.pi * t / 2.0)
    swell = spectral_parameters(t, eta, f_max=0.25)
    chop = spectral_parameters(t, eta, f_min=0.25, f_max=1.0)
    assert swell.hm0 == pytest.approx(2.0 * np.sqrt(2.0) * 0.2, rel=0.01)
    assert swell.tp == pytest.approx(10.0, rel=0.01)
    assert chop.hm0 == pytest.approx(2.0 * np.sqrt(2.0) * 0.05, rel=0.01)
    assert chop.tp == pytest.approx(2.0, rel=0.01)
    assert chop.tm_minus1_0 == pytest.approx(2.0, rel=0.01)
    assert (chop.f_min, chop.f_max) == (0.25, 1.0)


# ---------------------------------------------------------------- zero-crossing analysis


@pytest.mark.parametrize("per", [12, 20, 50])
def test_zero_crossing_of_a_sine(per):
    a, period = 0.07, 1.9
    t, eta = sine(a, period, 30.4, level=-0.1, per=per)
    z = zero_crossing(t, eta)
    assert z.h_third == pytest.approx(2.0 * a, rel=2e-3)
    assert z.h_max == pytest.approx(2.0 * a, rel=2e-3)
    assert z.t_mean == pytest.approx(period, rel=1e-6)
    assert z.n_waves == 29 and z.heights.size == z.periods.size == 29


def test_zero_crossing_of_a_jonswap_sea():
    t, eta = jonswap_sea(2)
    z = zero_crossing(t, eta)
    p = spectral_parameters(t, eta)
    # deep-water Rayleigh sea: H1/3 ≈ Hm0 (a few % below), Tz ≈ Tm02
    assert z.h_third == pytest.approx(p.hm0, rel=0.08)
    assert z.t_mean == pytest.approx(p.tm02, rel=0.06)
    assert z.n_waves == pytest.approx(t[-1] / z.t_mean, abs=2.0)
    assert z.h_max >= z.h_third >= z.h_mean >= 0.0


def test_zero_crossing_accepts_non_uniform_time():
    rng = np.random.default_rng(0)
    t = np.cumsum(rng.uniform(0.02, 0.08, 4000))
    eta = 0.1 * np.sin(2 * np.pi * t / 3.0)
    assert zero_crossing(t, eta, still_level=0.0).h_third == pytest.approx(0.2, rel=0.01)
    with pytest.raises(ValueError, match=r"^t: not uniformly sampled"):
        spectral_parameters(t, eta)
    tu, etau = resample_uniform(t, eta, dt=0.05)
    assert np.allclose(np.diff(tu), 0.05)
    assert spectral_parameters(tu, etau).tp == pytest.approx(3.0, rel=0.01)


def test_zero_crossing_needs_a_complete_wave():
    t = np.linspace(0.0, 1.0, 50)
    with pytest.raises(ValueError, match="eta: fewer than two zero-down-crossings"):
        zero_crossing(t, np.sin(2 * np.pi * t))


# ---------------------------------------------------------------- solitary crest


def test_solitary_crest_height_and_arrival():
    d, h, t_crest, still = 0.26, 0.061, 4.123, 0.0012
    k = np.sqrt(3.0 * h / (4.0 * d**3))  # Boussinesq solitary wave, 1/m
    c = np.sqrt(9.81 * (d + h))  # m/s
    t = np.linspace(0.0, 10.0, 1001)
    eta = still + h / np.cosh(k * c * (t - t_crest)) ** 2
    crest = solitary_crest(t, eta, still_window=0.5)
    assert crest.height == pytest.approx(h, rel=1e-3)
    assert crest.arrival_time == pytest.approx(t_crest, abs=1e-3)
    assert crest.still_level == pytest.approx(still, abs=1e-6)
    # the default still level is the first sample
    assert solitary_crest(t, eta + 0.01).height == pytest.approx(h, rel=1e-3)


# ---------------------------------------------------------------- input validation


@pytest.mark.parametrize(
    "function", [spectral_parameters, wave_spectrum, zero_crossing, solitary_crest]
)
def test_inputs_are_validated(function):
    t = np.linspace(0.0, 10.0, 101)
    eta = np.sin(t)
    with pytest.raises(ValueError, match=r"^t: at least 2 samples"):
        function(t[:1], eta[:1])
    with pytest.raises(ValueError, match=r"^eta: 1 NaN"):
        function(t, np.where(t == 5.0, np.nan, eta))
    with pytest.raises(ValueError, match=r"^t: 1 NaN"):
        function(np.where(t == 5.0, np.nan, t), eta)
    with pytest.raises(ValueError, match=r"^eta: shape"):
        function(t, eta[:-1])
    with pytest.raises(ValueError, match=r"^t: must be strictly increasing"):
        function(t[::-1], eta)


def test_spectral_options_are_validated():
    t, eta = sine(0.1, 1.0, 30.0)
    with pytest.raises(ValueError, match=r"^f_max:"):
        spectral_parameters(t, eta, f_min=0.5, f_max=0.2)
    with pytest.raises(ValueError, match=r"^f_min:"):
        spectral_parameters(t, eta, f_min=-1.0)
    with pytest.raises(ValueError, match=r"^segments:"):
        wave_spectrum(t, eta, segments=0)
    with pytest.raises(ValueError, match=r"^overlap:"):
        wave_spectrum(t, eta, segments=4, overlap=1.0)
    with pytest.raises(ValueError, match=r"^window:"):
        wave_spectrum(t, eta, window="kaiser")
    with pytest.raises(ValueError, match=r"^smoothing:"):
        spectral_parameters(t, eta, smoothing=-0.1)
    with pytest.raises(ValueError, match=r"^eta: no variance"):
        spectral_parameters(t, np.zeros_like(t))

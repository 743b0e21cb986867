"""Analysis of a run's records.

Run-up (:mod:`overtop.analysis.runup`): the run-up under several criteria for the front (the
k-th furthest particle, a neighbour count, a film depth), from a run's snapshots, to show how R
depends on what counts as water.

Waves (:mod:`overtop.analysis.spectral`): spectral parameters, zero-crossing statistics,
solitary crests. These work on a free-surface elevation record ``eta(t)`` in metres against
time in seconds, as written by the engine's wave gauges (``Run.series``), by a laboratory
gauge, or by :func:`random_phase_record` for a synthetic sea. Definitions follow EurOtop (2018)
/ TAW (2002): ``Hm0 = 4 sqrt(m0)``, ``Tm-1,0 = m-1/m0``, ``Tm01 = m0/m1``,
``Tm02 = sqrt(m0/m2)``.
"""

from overtop.analysis.runup import Slope, runup_criteria, runup_sensitivity, slope_of
from overtop.analysis.spectral import (
    SolitaryCrest,
    SpectralParameters,
    Spectrum,
    ZeroCrossingStats,
    jonswap_spectrum,
    random_phase_record,
    resample_uniform,
    solitary_crest,
    spectral_parameters,
    wave_spectrum,
    zero_crossing,
)

__all__ = [
    "Slope",
    "SolitaryCrest",
    "SpectralParameters",
    "Spectrum",
    "ZeroCrossingStats",
    "jonswap_spectrum",
    "random_phase_record",
    "resample_uniform",
    "runup_criteria",
    "runup_sensitivity",
    "slope_of",
    "solitary_crest",
    "spectral_parameters",
    "wave_spectrum",
    "zero_crossing",
]

"""Wave analysis of gauge records: spectral parameters, zero-crossing statistics, solitary crests.

Everything here works on a free-surface elevation record ``eta(t)`` in metres against time in
seconds, as written by the engine's wave gauges (``Run.series``), by a laboratory gauge, or by
:func:`random_phase_record` for a synthetic sea. Definitions follow EurOtop (2018) / TAW (2002):
``Hm0 = 4 sqrt(m0)``, ``Tm-1,0 = m-1/m0``, ``Tm01 = m0/m1``, ``Tm02 = sqrt(m0/m2)``.
"""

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
    "SolitaryCrest",
    "SpectralParameters",
    "Spectrum",
    "ZeroCrossingStats",
    "jonswap_spectrum",
    "random_phase_record",
    "resample_uniform",
    "solitary_crest",
    "spectral_parameters",
    "wave_spectrum",
    "zero_crossing",
]

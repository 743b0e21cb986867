"""Waves: solitary, regular and irregular wave theory, and the target-height calibration.

* :class:`SolitaryWave` (and :func:`wave_number`, :func:`celerity`): the Boussinesq and Rayleigh
  solitary waves and Goring's piston trajectory, the same formulas as the engine's
  ``waves/solitary``, for tests and for planning a flume; :class:`ExactSolitaryWave` the
  engine's exact wave (``wave.theory = "exact"``), and :func:`solitary_wave` either by name.
* :mod:`.regular`: linear dispersion, the Biesel (1951) piston transfer function, Madsen's (1971)
  second-order stroke, Miche's limit and the regular paddle signal with its ramp.
* :mod:`.irregular`: JONSWAP / Pierson-Moskowitz components with SplitMix64 phases, exactly as
  the engine's irregular paddle draws them, and that paddle's signal.
* :func:`calibrate_height`: short runs that correct ``wave.height`` until the height at a gauge
  matches the requested one, for solitary waves (the crest, :func:`gauge_crest`) and regular
  waves (the mean zero-down-crossing height of the steady waves, :func:`gauge_waves`, in the
  window of :func:`regular_window`) and irregular seas (Hm0 over a record, :func:`gauge_sea`, in
  the window of :func:`irregular_window`).

See docs/waves.md.
"""

from __future__ import annotations

from .calibrate import (
    Calibration,
    CalibrationStep,
    GaugeCrest,
    GaugeSea,
    GaugeWaves,
    calibrate_height,
    gauge_crest,
    gauge_sea,
    gauge_waves,
    irregular_window,
    regular_window,
)
from .irregular import (
    IrregularComponents,
    irregular_components,
    irregular_paddle_x,
    pierson_moskowitz_spectrum,
    splitmix64_uniform,
)
from .regular import (
    group_velocity,
    incident_reflected,
    linear_wave_number,
    madsen_second_order_amplitude,
    miche_limit_height,
    piston_height_to_stroke,
    piston_stroke,
    ramp,
    regular_paddle_x,
    wavelength,
)
from .solitary import (
    ALL_THEORIES,
    LIMITING_HEIGHT_RATIO,
    THEORIES,
    ExactSolitaryWave,
    SolitaryWave,
    celerity,
    solitary_wave,
    wave_number,
)

__all__ = [
    "ALL_THEORIES",
    "LIMITING_HEIGHT_RATIO",
    "THEORIES",
    "Calibration",
    "CalibrationStep",
    "ExactSolitaryWave",
    "GaugeCrest",
    "GaugeSea",
    "GaugeWaves",
    "IrregularComponents",
    "SolitaryWave",
    "calibrate_height",
    "celerity",
    "gauge_crest",
    "gauge_sea",
    "gauge_waves",
    "group_velocity",
    "incident_reflected",
    "irregular_components",
    "irregular_paddle_x",
    "irregular_window",
    "linear_wave_number",
    "madsen_second_order_amplitude",
    "miche_limit_height",
    "pierson_moskowitz_spectrum",
    "piston_height_to_stroke",
    "piston_stroke",
    "ramp",
    "regular_paddle_x",
    "regular_window",
    "solitary_wave",
    "splitmix64_uniform",
    "wave_number",
    "wavelength",
]

"""Waves: solitary, regular and irregular wave theory, and the target-height calibration.

* :class:`SolitaryWave` (and :func:`wave_number`, :func:`celerity`): the Boussinesq and Rayleigh
  solitary waves and Goring's piston trajectory, the same formulas as the engine's
  ``waves/solitary``, for tests and for planning a flume.
* :mod:`.regular`: linear dispersion, the Biesel (1951) piston transfer function, Madsen's (1971)
  second-order stroke, Miche's limit and the regular paddle signal with its ramp.
* :mod:`.irregular`: JONSWAP / Pierson-Moskowitz components with SplitMix64 phases, exactly as
  the engine's irregular paddle draws them, and that paddle's signal.
* :func:`calibrate_height`: short runs that correct ``wave.height`` until the crest height at a
  gauge matches the requested one; :func:`gauge_crest` measures a run's crest at a gauge.

See docs/waves.md.
"""

from __future__ import annotations

from .calibrate import Calibration, CalibrationStep, GaugeCrest, calibrate_height, gauge_crest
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
from .solitary import LIMITING_HEIGHT_RATIO, THEORIES, SolitaryWave, celerity, wave_number

__all__ = [
    "LIMITING_HEIGHT_RATIO",
    "THEORIES",
    "Calibration",
    "CalibrationStep",
    "GaugeCrest",
    "IrregularComponents",
    "SolitaryWave",
    "calibrate_height",
    "celerity",
    "gauge_crest",
    "group_velocity",
    "incident_reflected",
    "irregular_components",
    "irregular_paddle_x",
    "linear_wave_number",
    "madsen_second_order_amplitude",
    "miche_limit_height",
    "pierson_moskowitz_spectrum",
    "piston_height_to_stroke",
    "piston_stroke",
    "ramp",
    "regular_paddle_x",
    "splitmix64_uniform",
    "wave_number",
    "wavelength",
]

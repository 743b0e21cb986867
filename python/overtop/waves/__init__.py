"""Waves: solitary-wave theory, and the target-height calibration of a generated wave.

* :class:`SolitaryWave` (and :func:`wave_number`, :func:`celerity`): the Boussinesq and Rayleigh
  solitary waves and Goring's piston trajectory, the same formulas as the engine's
  ``waves/solitary``, for tests and for planning a flume.
* :func:`calibrate_height`: short runs that correct ``wave.height`` until the crest height at a
  gauge matches the requested one; :func:`gauge_crest` measures a run's crest at a gauge.

See docs/waves.md.
"""

from __future__ import annotations

from .calibrate import Calibration, CalibrationStep, GaugeCrest, calibrate_height, gauge_crest
from .solitary import LIMITING_HEIGHT_RATIO, THEORIES, SolitaryWave, celerity, wave_number

__all__ = [
    "LIMITING_HEIGHT_RATIO",
    "THEORIES",
    "Calibration",
    "CalibrationStep",
    "GaugeCrest",
    "SolitaryWave",
    "calibrate_height",
    "celerity",
    "gauge_crest",
    "wave_number",
]

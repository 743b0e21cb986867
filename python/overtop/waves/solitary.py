"""Solitary-wave theory in Python: the same formulas as the engine (``cpp/overtop/waves/solitary``).

``eta(x, t) = H sech^2[k (x - x0 - c t)]`` with ``c = sqrt(g (d + H))`` and

* first-order Boussinesq (Goring 1978): ``k = sqrt(3 H / (4 d^3))``;
* Rayleigh (1876) / Serre-Green-Naghdi: ``k = sqrt(3 H / (4 d^2 (d + H)))``, longer by
  sqrt(1 + H/d).

Depth-averaged velocity ``u = c eta / (d + eta)`` (mass conservation in the wave frame), vertical
velocity from continuity with a depth-uniform u: ``w = -z du/dx`` (z above the bed).
Goring's piston moves with u at its own position: ``X = (H / (k d)) tanh[k (c t - X)]``, stroke
``S = 2 H / (k d)`` (``sqrt(16 H d / 3)`` for Boussinesq), run from theta = -3.8 to +3.8
(eta = 0.2 % of H), duration ``T = 2 (3.8 + H/d) / (k c)``. Sources: shared/reference/waves.md §1.

:class:`ExactSolitaryWave` is the engine's ``wave.theory = "exact"`` (the Euler equations' own
solitary wave, Clamond & Dutykh 2013), computed by the engine itself through the binding.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

#: H/d at and above which no solitary wave exists (the engine's and the parser's limit).
LIMITING_HEIGHT_RATIO = 0.78
THEORIES = ("rayleigh", "boussinesq")
#: Every wave.theory of a solitary wave: the sech^2 shapes and the exact wave (initial condition).
ALL_THEORIES = (*THEORIES, "exact")


def wave_number(height: float, depth: float, theory: str = "rayleigh") -> float:
    """k (1/m) of the sech^2 shape: Boussinesq sqrt(3H/4d^3), Rayleigh sqrt(3H/(4d^2(d+H)))."""
    _check(height, depth, theory)
    if theory == "boussinesq":
        return math.sqrt(3.0 * height / (4.0 * depth**3))
    return math.sqrt(3.0 * height / (4.0 * depth**2 * (depth + height)))


def celerity(height: float, depth: float, gravity: float = 9.81) -> float:
    """c = sqrt(g (d + H)) (m/s) of both sech^2 shapes (the exact wave's: ExactSolitaryWave.c)."""
    _check(height, depth)
    return math.sqrt(gravity * (depth + height))


def _check(height: float, depth: float, theory: str | None = None) -> None:
    """Raises ValueError naming the key: d and H > 0, H/d below the limit, a sech^2 theory."""
    if not (math.isfinite(depth) and depth > 0.0):
        raise ValueError(f"wave.depth: must be > 0 m, got {depth}")
    if not (math.isfinite(height) and height > 0.0):
        raise ValueError(f"wave.height: must be > 0 m, got {height}")
    if not height / depth < LIMITING_HEIGHT_RATIO:
        raise ValueError(
            f"wave.height: H/d = {height / depth:.4g} must be below the limiting solitary-wave "
            f"height {LIMITING_HEIGHT_RATIO}"
        )
    if theory is not None and theory not in THEORIES:
        raise ValueError(f"wave.theory: must be one of {THEORIES}, got {theory!r}")


@dataclass(frozen=True)
class SolitaryWave:
    """A solitary wave of crest height ``height`` (m) in still water of depth ``depth`` (m)."""

    height: float
    depth: float
    gravity: float = 9.81
    theory: str = "rayleigh"

    def __post_init__(self) -> None:
        _check(self.height, self.depth, self.theory)
        if not (math.isfinite(self.gravity) and self.gravity > 0.0):
            raise ValueError(f"fluid.gravity: must be > 0 m/s2, got {self.gravity}")

    @property
    def k(self) -> float:
        """Wave number of the sech^2 shape (1/m)."""
        return wave_number(self.height, self.depth, self.theory)

    @property
    def c(self) -> float:
        """Celerity sqrt(g (d + H)) (m/s)."""
        return celerity(self.height, self.depth, self.gravity)

    def eta(self, xi: ArrayLike) -> np.ndarray:
        """Surface elevation above still water (m) at xi = x - x_crest (m)."""
        return self.height / np.cosh(self.k * np.asarray(xi, dtype=float)) ** 2

    def u(self, xi: ArrayLike) -> np.ndarray:
        """Depth-averaged horizontal velocity c eta / (d + eta) (m/s)."""
        e = self.eta(xi)
        return self.c * e / (self.depth + e)

    def dudx(self, xi: ArrayLike) -> np.ndarray:
        """x-derivative of u (1/s); the vertical velocity is w = -z du/dx (z above the bed)."""
        xi = np.asarray(xi, dtype=float)
        e = self.eta(xi)
        deta = -2.0 * self.k * e * np.tanh(self.k * xi)
        return self.c * self.depth * deta / (self.depth + e) ** 2

    def kinematics(self, xi: ArrayLike, z: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(u, w, p_excess) at xi = x - x_crest (m) and z above the bed (m), as
        :meth:`ExactSolitaryWave.kinematics`: u = c eta/(d+eta), w = -z du/dx, and no pressure
        beyond the hydrostatic (m/s, m/s, m2/s2)."""
        xi_b, z_b = np.broadcast_arrays(np.asarray(xi, dtype=float), np.asarray(z, dtype=float))
        return self.u(xi_b), -z_b * self.dudx(xi_b), np.zeros_like(xi_b)

    def half_length(self, fraction: float = 0.05) -> float:
        """Distance from the crest where eta falls to ``fraction`` of H (m): 2.178/k for 5 %."""
        if not 0.0 < fraction < 1.0:
            raise ValueError(f"fraction: must be in (0, 1), got {fraction}")
        return math.acosh(1.0 / math.sqrt(fraction)) / self.k

    @property
    def volume(self) -> float:
        """Volume above still water per unit width, 2H/k (m3/m)."""
        return 2.0 * self.height / self.k

    @property
    def stroke(self) -> float:
        """Goring piston stroke 2H/(k d) (m); sqrt(16 H d / 3) for Boussinesq."""
        return 2.0 * self.height / (self.k * self.depth)

    @property
    def duration(self) -> float:
        """Duration of the piston motion, 2 (3.8 + H/d) / (k c) (s)."""
        return 2.0 / (self.k * self.c) * (3.8 + self.height / self.depth)

    def _mid_stroke_x(self, tc: np.ndarray) -> np.ndarray:
        a, k, c = self.height / (self.k * self.depth), self.k, self.c
        x = a * np.tanh(k * c * tc)
        for _ in range(30):
            th = np.tanh(k * (c * tc - x))
            dx = (x - a * th) / (1.0 + a * k * (1.0 - th * th))
            x = x - dx
            if np.all(np.abs(dx) < 1e-14 * (1.0 + np.abs(x))):
                break
        return x

    def piston_x(self, t: ArrayLike) -> np.ndarray:
        """Piston displacement from rest (m) at time t (s) after the start of the motion."""
        T = self.duration
        tc = np.clip(np.asarray(t, dtype=float), 0.0, T) - 0.5 * T
        return self._mid_stroke_x(tc) - self._mid_stroke_x(np.asarray(-0.5 * T))

    def piston_u(self, t: ArrayLike) -> np.ndarray:
        """Piston velocity (m/s) at time t (s): c H / (d cosh^2 theta + H), 0 outside [0, T]."""
        T = self.duration
        t = np.asarray(t, dtype=float)
        tc = np.clip(t, 0.0, T) - 0.5 * T
        ch = np.cosh(self.k * (self.c * tc - self._mid_stroke_x(tc)))
        u = self.c * self.height / (self.depth * ch * ch + self.height)
        return np.where((t > 0.0) & (t < T), u, 0.0)

    def crest_leaves_paddle(self) -> float:
        """Time (s) after the start when the crest passes the paddle (mid-stroke): T/2."""
        return 0.5 * self.duration


class ExactSolitaryWave:
    """The exact solitary wave of the Euler equations (irrotational, flat bed): the engine's
    ``wave.theory = "exact"`` for ``method = "initial-condition"``.

    Computed as Clamond & Dutykh (2013, Computers & Fluids 84, 35-38) do: Babenko's equation
    for the surface in conformally mapped coordinates, solved by Petviashvili's iteration, to
    about 1e-12 of d, for H/d below 0.78. The engine's own solution (``overtop._core``), so what
    this class gives is what the run starts from.
    """

    def __init__(self, height: float, depth: float, gravity: float = 9.81) -> None:
        _check(height, depth)
        if not (math.isfinite(gravity) and gravity > 0.0):
            raise ValueError(f"fluid.gravity: must be > 0 m/s2, got {gravity}")
        from .._core import ExactSolitaryWave as _Exact

        self.height, self.depth, self.gravity = float(height), float(depth), float(gravity)
        self._w = _Exact(self.height, self.depth, self.gravity)

    @property
    def c(self) -> float:
        """Celerity (m/s)."""
        return float(self._w.c)

    @property
    def froude(self) -> float:
        """c / sqrt(g d)."""
        return float(self._w.froude)

    @property
    def volume(self) -> float:
        """Volume above still water per unit width (m3/m)."""
        return float(self._w.volume)

    def eta(self, xi: ArrayLike) -> np.ndarray:
        """Surface elevation above still water (m) at xi = x - x_crest (m)."""
        return self._w.eta(np.asarray(xi, dtype=float))

    def kinematics(self, xi: ArrayLike, z: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(u, w, p_excess) at xi = x - x_crest (m) and z above the bed (m), broadcast: the
        velocities (m/s) and the pressure beyond rho g (d + eta - z) per unit density (m2/s2)."""
        xi_b, z_b = np.broadcast_arrays(np.asarray(xi, dtype=float), np.asarray(z, dtype=float))
        return self._w.kinematics(np.ascontiguousarray(xi_b), np.ascontiguousarray(z_b))

    def half_length(self, fraction: float = 0.05) -> float:
        """Distance from the crest where eta falls to ``fraction`` of H (m)."""
        if not 0.0 < fraction < 1.0:
            raise ValueError(f"fraction: must be in (0, 1), got {fraction}")
        return float(self._w.half_length(fraction))


def solitary_wave(
    height: float, depth: float, gravity: float = 9.81, theory: str = "rayleigh"
) -> SolitaryWave | ExactSolitaryWave:
    """The solitary wave of ``wave.theory`` (one of :data:`ALL_THEORIES`)."""
    if theory == "exact":
        return ExactSolitaryWave(height, depth, gravity)
    if theory not in THEORIES:
        raise ValueError(f"wave.theory: must be one of {ALL_THEORIES}, got {theory!r}")
    return SolitaryWave(height, depth, gravity, theory)

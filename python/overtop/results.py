"""Reading a run's HDF5 file: time series, snapshots, attributes, and summary measures."""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

import h5py
import numpy as np

FLUID, BOUNDARY, MOVING = 0, 1, 2


@dataclass(frozen=True)
class Snapshot:
    """Particle state at one output time (SI units: m, m/s, kg/m3, Pa)."""

    time: float
    x: np.ndarray
    y: np.ndarray
    u: np.ndarray
    v: np.ndarray
    rho: np.ndarray
    p: np.ndarray
    type: np.ndarray
    id: np.ndarray
    free_surface: np.ndarray | None = None
    """Boolean mask of the fluid particles on the free surface (Marrone et al. 2010, J. Comput.
    Phys. 229, 3652-3663); None for snapshots of files written before overtop recorded it."""

    @property
    def fluid(self) -> np.ndarray:
        """Boolean mask of fluid particles."""
        return self.type == FLUID


def _attr(value: Any) -> Any:
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.generic):
        return value.item()
    return value


class Run:
    """The results of one run, read from its HDF5 file.

    ``series`` maps each time-series name to a numpy array (``units`` gives the unit), e.g.
    ``time`` (s), ``kinetic_energy`` (J/m), ``gauge_eta`` (m, one column per gauge),
    ``runup`` (m), ``overtopping_volume`` (m3/m).
    """

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)
        if not self.path.is_file():
            partial = self.path.with_name(self.path.name + ".partial")
            if partial.is_file():
                self.path = partial
            else:
                raise FileNotFoundError(f"no result file {self.path}")
        with h5py.File(self.path, "r") as f:
            self.attrs: dict[str, Any] = {k: _attr(v) for k, v in f.attrs.items()}
            self.series: dict[str, np.ndarray] = {k: f["series"][k][()] for k in f["series"]}
            self.units: dict[str, str] = {
                k: _attr(f["series"][k].attrs.get("unit", "")) for k in f["series"]
            }
            names = sorted(f["snapshots"]) if "snapshots" in f else []
            self._snapshots = names
            self.snapshot_times = np.array([f["snapshots"][n].attrs["time"] for n in names])
            self.gauge_x = f["series_info/gauge_x"][()] if "series_info/gauge_x" in f else None

    def __repr__(self) -> str:
        return (
            f"Run({str(self.path)!r}, case={self.attrs.get('case_name')!r}, "
            f"status={self.status!r}, snapshots={len(self._snapshots)})"
        )

    @property
    def complete(self) -> bool:
        """True only if the run reached its end time and the file was closed normally."""
        return bool(self.attrs.get("complete", 0))

    @property
    def status(self) -> str:
        return str(self.attrs.get("status", "unknown"))

    @property
    def case_text(self) -> str:
        return str(self.attrs.get("case_text", ""))

    @property
    def n_snapshots(self) -> int:
        return len(self._snapshots)

    def snapshot(self, i: int) -> Snapshot:
        """Snapshot i (negative counts from the end)."""
        name = self._snapshots[i]
        with h5py.File(self.path, "r") as f:
            g = f["snapshots"][name]
            return Snapshot(
                time=float(g.attrs["time"]),
                **{k: g[k][()] for k in ("x", "y", "u", "v", "rho", "p", "type", "id")},
                free_surface=g["free_surface"][()] != 0 if "free_surface" in g else None,
            )

    @cached_property
    def retired(self) -> dict[str, np.ndarray]:
        """Particles that left the domain: id, time (s), x, y (m), u, v (m/s) at retirement."""
        with h5py.File(self.path, "r") as f:
            if "retired" not in f:
                return {}
            return {k: f["retired"][k][()] for k in f["retired"]}

    @property
    def runup_max(self) -> float:
        """Maximum of the ``runup`` series (m above still water); NaN if none.

        The default criterion: the wetted line under the furthest fluid particle with at least 3
        fluid neighbours within 2 dp (docs/case_reference.md, measure.runup; other criteria:
        :func:`overtop.analysis.runup_sensitivity`).
        """
        r = self.series.get("runup")
        return float(np.nanmax(r)) if r is not None and np.isfinite(r).any() else float("nan")

    @property
    def overtopping_volume(self) -> float:
        """Net overtopped volume at the end of the run (L per metre of crest); NaN if unmeasured."""
        v = self.series.get("overtopping_volume")
        return float(v[-1] * 1000.0) if v is not None and len(v) else float("nan")

    def summary(self) -> dict[str, Any]:
        """Scalars for tables: run-up, overtopping, wall time, particles, status."""
        return {
            "case": self.attrs.get("case_name"),
            "status": self.status,
            "complete": self.complete,
            "runup_max_m": self.runup_max,
            "overtopping_volume_L_per_m": self.overtopping_volume,
            "wall_time_s": float(self.attrs.get("wall_time", float("nan"))),
            "n_particles": int(self.attrs.get("n_particles", 0)),
            "steps": int(self.attrs.get("steps", 0)),
            "dp_m": float(self.attrs.get("dp", float("nan"))),
        }

"""Dam break against Martin & Moyce (1952), Phil. Trans. R. Soc. A 244, 312-324, n^2 = 2
(surge-front position, Table 2; tests/data/martin_moyce_1952_n2.csv)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import overtop

A = 0.05715  # column width (m)
G = 9.81


def front_error(run: overtop.Run, data: np.ndarray) -> float:
    """RMS relative error of the front Z = x_front / a over 0.8 <= T <= 3.3."""
    T = run.snapshot_times * np.sqrt(2 * G / A)
    Z = np.array([run.snapshot(i).x[run.snapshot(i).fluid].max() / A
                  for i in range(run.n_snapshots)])
    sel = (data[:, 0] >= 0.8) & (data[:, 0] <= 3.3)
    Zs = np.interp(data[sel, 0], T, Z)
    return float(np.sqrt(np.mean(((Zs - data[sel, 1]) / data[sel, 1]) ** 2)))


def test_surge_front_follows_martin_moyce(tmp_path: Path, cases_dir: Path, data_dir: Path) -> None:
    data = np.loadtxt(data_dir / "martin_moyce_1952_n2.csv", delimiter=",", skiprows=5)
    run = overtop.simulate(cases_dir / "validation/dam_break_martin_moyce.toml",
                           output=tmp_path / "mm.h5")
    assert run.complete
    assert front_error(run, data) < 0.10

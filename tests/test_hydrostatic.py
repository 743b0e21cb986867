"""Hydrostatic tank: the exact solution p = rho0 g (H - y) (reference/waves.md §2.1)."""

from __future__ import annotations

import tomllib
from pathlib import Path

import numpy as np
import overtop
import pytest

RHO0, G = 1000.0, 9.81


_RUNS: dict[tuple[str, float], overtop.Run] = {}


def _tank(tmp_path_factory: pytest.TempPathFactory, boundary: str, end_time: float
          ) -> overtop.Run:
    """The tank with the given wall model, run once per module for each end time (s)."""
    if (boundary, end_time) not in _RUNS:
        path = Path(__file__).resolve().parent.parent / "cases/validation/hydrostatic_tank.toml"
        case = tomllib.loads(path.read_text())
        case.setdefault("numerics", {})["boundary"] = boundary
        out = tmp_path_factory.mktemp("tank") / f"tank_{boundary}_{end_time:g}s.h5"
        _RUNS[boundary, end_time] = overtop.simulate(case, output=out, end_time=end_time)
    return _RUNS[boundary, end_time]


@pytest.fixture(scope="module", params=["dbc", "mdbc"])
def tank_run(tmp_path_factory: pytest.TempPathFactory, request: pytest.FixtureRequest
             ) -> overtop.Run:
    """The tank with dynamic boundary particles and with the modified DBC (ghost nodes), 2 s."""
    return _tank(tmp_path_factory, request.param, 2.0)


@pytest.fixture(scope="module", params=[("dbc", 2.0), ("mdbc", 3.0)], ids=["dbc", "mdbc"])
def settling_run(tmp_path_factory: pytest.TempPathFactory, request: pytest.FixtureRequest
                 ) -> overtop.Run:
    """The tank long enough to see its start-up ringing decay: 2 s with DBC, 3 s with the
    modified DBC. The latter's ringing peaks at about 1 s and takes about as long again to
    halve: at 2 s it sat at 0.49-0.50 of its peak, on either side of the decay test's bound by
    rounding alone (0.494 before the pair loop's rows went to whole vectors, 0.503 after), and
    at 3 s at 0.16-0.18 on both engines."""
    return _tank(tmp_path_factory, *request.param)


def test_pressure_is_hydrostatic(tank_run: overtop.Run) -> None:
    """Away from the free surface and the bottom layer, |p - rho0 g (H - y)| < 2 % of rho0 g H."""
    H, dp = 0.3, tank_run.attrs["dp"]
    s = tank_run.snapshot(-1)
    f = s.fluid
    y, p = s.y[f], s.p[f]
    inside = (y > 2 * dp) & (y < H - 3 * dp)
    err = np.abs(p[inside] - RHO0 * G * (H - y[inside])) / (RHO0 * G * H)
    assert err.max() < 0.02


def test_no_particle_crosses_a_wall(tank_run: overtop.Run) -> None:
    for i in range(tank_run.n_snapshots):
        s = tank_run.snapshot(i)
        f = s.fluid
        assert s.x[f].min() > 0.0 and s.x[f].max() < 0.5 and s.y[f].min() > 0.0
    assert tank_run.series["n_retired"][-1] == 0


def test_mass_is_conserved_exactly(tank_run: overtop.Run) -> None:
    m = tank_run.series["fluid_mass"]
    assert np.all(m == m[0])


def test_kinetic_energy_decays(settling_run: overtop.Run) -> None:
    """The start-up ringing dies down: the last tenth's mean kinetic energy is below half the
    peak and tiny against the potential energy scale rho0 g H^2 L / 2."""
    ek = settling_run.series["kinetic_energy"]
    n = len(ek) // 10
    assert ek[-n:].mean() < 0.5 * ek.max()
    assert ek[-n:].mean() < 1e-4 * 0.5 * RHO0 * G * 0.3**2 * 0.5


def test_free_surface_is_the_top_row(tank_run: overtop.Run) -> None:
    """After settling, the free-surface flags (Marrone et al. 2010) mark the top row of the
    water and nothing else: not the rows below it, not the water along the side walls or the
    bottom, not the walls; the XDMF file offers the flags to ParaView."""
    dp = tank_run.attrs["dp"]
    s = tank_run.snapshot(-1)
    assert s.free_surface is not None and s.free_surface.shape == s.x.shape
    f = s.fluid
    assert not s.free_surface[~f].any()
    top = s.y[f].max()
    flagged, y = s.free_surface[f], s.y[f]
    # Every particle of the top row (within half a spacing of the highest), and none below it.
    assert np.all(flagged[y > top - 0.5 * dp])
    assert not flagged[y < top - 0.5 * dp].any()
    assert 'Attribute Name="free_surface"' in tank_run.path.with_suffix(".xmf").read_text()

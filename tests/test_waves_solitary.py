"""Solitary waves: direct initialisation, flat-bed propagation, the Goring paddle, the target-height
calibration and bad input (shared/reference/waves.md §1; docs/waves.md).

The Goring trajectory's stroke sqrt(16Hd/3) and displaced volume 2H/k are checked in the engine's
own tests (cpp/tests/test_waves.cpp); here the Python theory is checked against the waves.md
table and against the paddle the engine actually moved.
"""

from __future__ import annotations

import copy
import math
import re
import tomllib
from pathlib import Path

import numpy as np
import overtop
import pytest
from overtop.results import MOVING
from overtop.waves import (
    ExactSolitaryWave,
    SolitaryWave,
    calibrate_height,
    celerity,
    gauge_crest,
    solitary_wave,
    wave_number,
)

RHO0, G = 1000.0, 9.81
CASES = Path(__file__).resolve().parent.parent / "cases" / "validation"


def load(name: str) -> dict:
    with open(CASES / name, "rb") as f:
        return tomllib.load(f)


# ---------------------------------------------------------------------------------------------
# theory (Python side)
# ---------------------------------------------------------------------------------------------

# waves.md §1.3 table: H/d, k_B d, k_R d, c/sqrt(gd), V/d^2, S/d (Boussinesq)
TABLE = [
    (0.05, 0.1936, 0.1890, 1.0247, 0.5164, 0.5164),
    (0.10, 0.2739, 0.2611, 1.0488, 0.7303, 0.7303),
    (0.30, 0.4743, 0.4160, 1.1402, 1.2649, 1.2649),
    (0.60, 0.6708, 0.5303, 1.2649, 1.7889, 1.7889),
]


@pytest.mark.parametrize("row", TABLE, ids=lambda r: f"eps={r[0]}")
def test_python_theory_matches_the_waves_md_table(row: tuple[float, ...]) -> None:
    eps, kb, kr, c, vol, stroke = row
    d = 0.7
    b = SolitaryWave(eps * d, d, theory="boussinesq")
    assert wave_number(eps * d, d, "boussinesq") * d == pytest.approx(kb, abs=5e-5)
    assert wave_number(eps * d, d, "rayleigh") * d == pytest.approx(kr, abs=5e-5)
    assert celerity(eps * d, d) / math.sqrt(G * d) == pytest.approx(c, abs=5e-5)
    assert b.volume / d**2 == pytest.approx(vol, abs=5e-5)
    assert b.stroke / d == pytest.approx(stroke, abs=5e-5)
    assert b.eta(b.half_length(0.05)) == pytest.approx(0.05 * eps * d, rel=1e-12)


def test_python_piston_solves_gorings_ode() -> None:
    """dX/dt = c eta(X, t) / (d + eta): the Newton solution against its own derivative."""
    w = SolitaryWave(0.036, 0.12)
    t = np.linspace(0.05, w.duration - 0.05, 200)
    dt = 1e-6
    fd = (w.piston_x(t + dt) - w.piston_x(t - dt)) / (2 * dt)
    assert np.allclose(fd, w.piston_u(t), rtol=1e-6, atol=1e-9)
    assert w.piston_x(w.duration) == pytest.approx(w.stroke * math.tanh(3.8), rel=1e-3)


# ---------------------------------------------------------------------------------------------
# direct initialisation: the fields at t = 0
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("theory", ["rayleigh", "exact"])
def test_initial_condition_fields(tmp_path: Path, theory: str) -> None:
    """The particles start with the wave's velocities at their positions (Rayleigh:
    u = c eta/(d+eta), w = -z du/dx; exact: the Euler solution), its pressure (hydrostatic under
    the local surface, plus the exact wave's excess) through the Tait law, the fill below the
    wave's surface and within one spacing of it."""
    case = load("solitary_flat_eps03.toml")
    case["wave"]["theory"] = theory
    case["run"].update(end_time=1e-4, output_interval=1e-4)
    run = overtop.simulate(case, output=tmp_path / "ic.h5", threads=1)
    s = run.snapshot(0)
    f = s.fluid
    w = case["wave"]
    d, dp = case["fluid"]["region"][0]["level"], case["resolution"]["dp"]
    wave = solitary_wave(w["height"], d, theory=theory)
    x, y = s.x[f], s.y[f]
    xi = x - w["crest_x"]
    u, v, p_excess = wave.kinematics(xi, y)
    scale = wave.c * w["height"] / d
    assert np.abs(s.u[f] - u).max() < 1e-5 * scale
    assert np.abs(s.v[f] - v).max() < 1e-5 * scale
    p_exact = RHO0 * (G * (d + wave.eta(xi) - y) + p_excess)
    assert np.abs(s.p[f] - p_exact).max() < 1e-3 * RHO0 * G * d
    if theory == "exact":
        assert p_excess.min() < -0.01 * G * d  # under the crest: below hydrostatic
    columns = np.unique(np.round(x / dp, 6))
    top = np.array([y[np.round(x / dp, 6) == c].max() for c in columns])
    surface = d + wave.eta(columns * dp - w["crest_x"])
    assert np.all(top < surface) and np.all(top > surface - dp)
    # The free-surface flags (Marrone et al. 2010) mark exactly the top particle of each column
    # under the wave's surface, none deeper, and none of the water along the end walls.
    flagged = s.free_surface[f]
    tops = np.zeros_like(flagged)
    for c in columns:
        in_column = np.flatnonzero(np.round(x / dp, 6) == c)
        tops[in_column[np.argmax(y[in_column])]] = True
    assert np.array_equal(flagged, tops)


@pytest.mark.parametrize("name", ["solitary_flat_eps01.toml", "solitary_flat_eps03.toml"])
def test_initial_wave_volume(name: str) -> None:
    """The particles added to the still water hold the wave's volume over the flume,
    (H/k) [tanh k(x1 - x_c) + tanh k(x_c - x0)], within 1 %."""
    case = load(name)
    region, dp = case["fluid"]["region"][0], case["resolution"]["dp"]
    still = copy.deepcopy(case)
    still.pop("wave")
    n_wave, n_still = (overtop.describe(c)["n_particles"] for c in (case, still))
    wave = SolitaryWave(case["wave"]["height"], region["level"])
    (x0, x1), xc, k = region["x"], case["wave"]["crest_x"], wave.k
    volume = wave.height / k * (math.tanh(k * (x1 - xc)) + math.tanh(k * (xc - x0)))
    assert (n_wave - n_still) * dp**2 == pytest.approx(volume, rel=0.01)


def test_exact_wave_against_grimshaw_and_its_own_mass_flux() -> None:
    """The exact wave (Clamond & Dutykh 2013): its celerity within 2 eps^4 of Grimshaw's (1971)
    third order c^2/(g d) = 1 + eps - eps^2/20 - 3 eps^3/70 (shared/reference/waves.md 1.3),
    the mass flux c eta of a permanent form over the depth, and vectorised calls."""
    d = 0.26
    for eps in (0.05, 0.1, 0.2):
        w = ExactSolitaryWave(eps * d, d)
        grimshaw = math.sqrt(1 + eps - eps**2 / 20 - 3 * eps**3 / 70)
        assert w.froude == pytest.approx(grimshaw, rel=2 * eps**4)
    w = ExactSolitaryWave(0.6 * d, d)
    assert w.eta(0.0) == pytest.approx(0.6 * d, rel=1e-12)
    assert w.eta(w.half_length(0.02)) == pytest.approx(0.02 * 0.6 * d, rel=1e-9)
    for x in (0.0, 0.5 * d, 2.0 * d):
        z = np.linspace(0.0, d + float(w.eta(x)), 801)
        u, _, _ = w.kinematics(x, z)
        assert float(np.trapezoid(u, z)) == pytest.approx(w.c * float(w.eta(x)), rel=1e-5)
    u, v, p = w.kinematics(np.zeros((2, 3)), 0.5 * d)
    assert u.shape == v.shape == p.shape == (2, 3)
    # narrower, and with less water, than the Rayleigh shape of the same height
    assert w.volume < 0.9 * SolitaryWave(0.6 * d, d).volume
    assert isinstance(solitary_wave(0.1, d, theory="exact"), ExactSolitaryWave)
    with pytest.raises(ValueError, match="wave.height"):
        ExactSolitaryWave(0.8 * d, d)
    with pytest.raises(ValueError, match="wave.theory"):
        solitary_wave(0.1, d, theory="kdv")


def test_exact_wave_is_for_the_initial_condition_only() -> None:
    case = load("piston_solitary.toml")
    case["wave"]["theory"] = "exact"
    with pytest.raises(overtop.CaseError, match=r'^wave.theory: "exact" is for method'):
        overtop.validate(case)


# ---------------------------------------------------------------------------------------------
# flat-bed propagation of a directly initialised wave
# ---------------------------------------------------------------------------------------------


def crest_speed_and_decay(run: overtop.Run, case: dict) -> dict[str, float]:
    """Celerity from the crest times at the gauges 2 d and 10 d ahead of the initial crest, and
    the crest heights there (:func:`overtop.waves.gauge_crest`: the vertex of a parabola fitted
    over the crest's top 20 %)."""
    w = case["wave"]
    d = case["fluid"]["region"][0]["level"]
    g0, g2, g10 = case["measure"]["gauges"]
    c2, c10 = gauge_crest(run, g2), gauge_crest(run, g10)
    assert c2.passed and c10.passed
    c_theory = solitary_wave(w["height"], d, theory=w.get("theory", "rayleigh")).c
    return {
        "celerity_error": (g10 - g2) / (c10.time - c2.time) / c_theory - 1.0,
        "height_2d": c2.height / w["height"],
        "height_10d": c10.height / w["height"],
        "start_gauge": float(run.series["gauge_eta"][0, 0]) / w["height"],
    }


@pytest.mark.slow
@pytest.mark.parametrize(("name", "theory"), [("solitary_flat_eps01.toml", "rayleigh"),
                                              ("solitary_flat_eps03.toml", "rayleigh"),
                                              ("solitary_flat_eps03.toml", "exact")])
def test_flat_bed_celerity_and_height(tmp_path: Path, name: str, theory: str) -> None:
    """Celerity within 2 % of the theory's (sqrt(g (d + H)) for the sech^2 shapes); crest height
    after 10 d of travel within 5 % of the requested H, and no particle lost."""
    case = load(name)
    case["wave"]["theory"] = theory
    run = overtop.simulate(case, output=tmp_path / "flat.h5", threads=1)
    assert run.complete
    m = crest_speed_and_decay(run, case)
    print(name, {k: round(v, 4) for k, v in m.items()})
    assert abs(m["celerity_error"]) < 0.02
    assert abs(m["height_10d"] - 1.0) < 0.05
    assert run.series["n_retired"][-1] == 0


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="the tangential shift leaves the level behind the wave "
                   "+0.052 dp (without shifting +0.032 dp, the scaled shift +0.12 dp): "
                   "docs/validation.md §4.13")
def test_shifting_leaves_the_still_water_level(tmp_path: Path) -> None:
    """With particle shifting, tangential at the free surface, the exact wave (H/d = 0.1,
    d/dp = 16) leaves the water behind it at the still-water level, as the exact solution does,
    within 0.05 dp, and keeps its height within 2 % over 10 d (the same walls without shifting:
    +0.03 dp and +1.4 %; the scaled shift: +0.12 dp and +11 %, session 17; the tangential one:
    +0.052 dp and +1.4 %, session 18)."""
    case = load("solitary_flat_eps01.toml")
    case["wave"]["theory"] = "exact"
    case["numerics"].update(boundary="mdbc", wall_friction="log-law")
    case["numerics"]["shifting"] = {"scheme": "fickian", "surface": "tangential"}
    run = overtop.simulate(case, output=tmp_path / "shift.h5", threads=1)
    assert run.complete
    dp = case["resolution"]["dp"]
    level_behind = float(run.series["gauge_eta"][-1, 0])  # the start gauge, the wave long gone
    assert abs(level_behind) < 0.05 * dp
    assert abs(crest_speed_and_decay(run, case)["height_10d"] - 1.0) < 0.02


# ---------------------------------------------------------------------------------------------
# the Goring paddle
# ---------------------------------------------------------------------------------------------


def paddle_leaks(run: overtop.Run) -> list[tuple[float, int]]:
    """(time, fluid particles at or behind the paddle's front particle row) for every snapshot."""
    out = []
    for i in range(run.n_snapshots):
        s = run.snapshot(i)
        x_paddle = s.x[s.type == MOVING].max()  # the front row, dp/2 behind the paddle's face
        out.append((s.time, int(np.count_nonzero(s.x[s.fluid] <= x_paddle))))
    return out


def test_paddle_is_leak_free_coarse(tmp_path: Path) -> None:
    """The whole stroke at d/dp = 6: no fluid particle gets behind the paddle, none leaves the
    domain, the mass is exact, and the engine moved the paddle along Goring's trajectory."""
    case = load("piston_solitary.toml")
    case["resolution"]["dp"] = 0.02
    case["run"].update(end_time=2.0, output_interval=0.1)
    run = overtop.simulate(case, output=tmp_path / "coarse.h5", threads=1)
    assert run.complete
    assert all(n == 0 for _, n in paddle_leaks(run))
    assert run.series["n_retired"][-1] == 0
    m = run.series["fluid_mass"]
    assert np.all(m == m[0])
    wave = SolitaryWave(case["wave"]["height"], case["fluid"]["region"][0]["level"])
    t, x = run.series["time"], run.series["paddle_x"]
    assert np.abs(x - wave.piston_x(t)).max() < 1e-9
    assert x[-1] == pytest.approx(wave.stroke, rel=2e-3)


@pytest.fixture(scope="module")
def calibrated(tmp_path_factory: pytest.TempPathFactory) -> tuple:
    """calibrate_height on the paddle case, then the full case run with the corrected height."""
    case = load("piston_solitary.toml")
    gauge = case["measure"]["gauges"][-1]
    cal = calibrate_height(case, gauge_x=gauge, target=case["wave"]["height"], threads=1)
    out = tmp_path_factory.mktemp("piston") / "piston.h5"
    run = overtop.simulate(cal.case, output=out, threads=1)
    return case, cal, run


@pytest.mark.slow
def test_paddle_wave_height_before_and_after_calibration(calibrated: tuple) -> None:
    """6 d from the paddle: the uncorrected height, and within 5 % (the calibration's own 1 %)
    once calibrate_height corrected the input; the full run with the corrected case agrees."""
    case, cal, run = calibrated
    print(cal.report())
    target = case["wave"]["height"]
    before = cal.steps[0].measured_height / target - 1.0
    after = gauge_crest(run, cal.gauge_x).height / target - 1.0
    print(f"before {before:+.2%}, after {after:+.2%}, correction {cal.correction:.4f}")
    assert cal.converged and abs(cal.error) < cal.tol
    assert abs(after) < 0.05
    assert cal.steps[0].factor == 1.0 and len(cal.steps) <= 4


@pytest.mark.slow
def test_paddle_is_leak_free(calibrated: tuple) -> None:
    """d/dp = 12, the calibrated wave: nothing behind the paddle in any snapshot, mass exact."""
    _, _, run = calibrated
    leaks = paddle_leaks(run)
    assert len(leaks) >= 8 and all(n == 0 for _, n in leaks)
    assert run.series["n_retired"][-1] == 0
    m = run.series["fluid_mass"]
    assert np.all(m == m[0])


@pytest.mark.slow
def test_calibration_iterates_to_another_target(tmp_path: Path) -> None:
    """The paddle case asked for 0.030 m at the 6 d gauge, starting from its 0.036 m: the
    correction converges within 1 % in at most 4 runs."""
    case = load("piston_solitary.toml")
    cal = calibrate_height(case, gauge_x=0.72, target=0.030, threads=1)
    print(cal.report())
    assert cal.converged and abs(cal.error) < 0.01
    assert 2 <= len(cal.steps) <= 4
    assert cal.case["wave"]["height"] == cal.steps[-1].input_height


class FakeRun:
    def __init__(self, case: dict) -> None:
        self.case = case


def test_calibration_algorithm(monkeypatch: pytest.MonkeyPatch) -> None:
    """A synthetic gauge response H_gauge = 0.8 H (1 + 2 H) (undershoot, non-linear): the ratio
    step then the secant converge in a few runs; each run is as long as the crest needs."""
    import overtop.waves.calibrate as calibrate

    runs: list[dict] = []

    def fake_simulate(case: dict, **kwargs) -> FakeRun:
        assert kwargs["threads"] == 1 and kwargs["overwrite"]
        runs.append(case)
        return FakeRun(case)

    def fake_crest(run: FakeRun, gauge_x: float) -> calibrate.GaugeCrest:
        assert gauge_x in run.case["measure"]["gauges"]
        h = run.case["wave"]["height"]
        return calibrate.GaugeCrest(height=0.8 * h * (1 + 2 * h), time=1.0, passed=True)

    monkeypatch.setattr(calibrate, "simulate", fake_simulate)
    monkeypatch.setattr(calibrate, "gauge_crest", fake_crest)
    case = flat_case()
    cal = calibrate_height(case, gauge_x=1.5, target=0.036, tol=1e-4, threads=1)
    assert cal.converged and abs(cal.error) < 1e-4
    assert len(cal.steps) <= 4
    h = cal.height
    assert 0.8 * h * (1 + 2 * h) == pytest.approx(0.036, rel=1e-4)
    assert cal.correction == pytest.approx(h / 0.036)
    assert cal.steps[0].input_height == case["wave"]["height"]
    assert cal.steps[1].input_height == pytest.approx(0.036**2 / cal.steps[0].measured_height)
    assert case["wave"]["height"] == 0.036  # the input is not modified
    assert "correction factor" in cal.report()
    # run length: the crest's travel from crest_x at c = sqrt(g (d + H)), + 10 %, + half-length/c
    wave = SolitaryWave(0.036, 0.12)
    travel = (1.5 - case["wave"]["crest_x"]) / wave.c
    expected = 1.1 * travel + wave.half_length(0.05) / wave.c
    assert runs[0]["run"]["end_time"] == pytest.approx(expected)
    assert runs[0]["run"]["output_interval"] == runs[0]["run"]["end_time"]
    assert runs[0]["run"]["series_interval"] <= case["run"]["series_interval"]


# ---------------------------------------------------------------------------------------------
# bad input: the error names the key
# ---------------------------------------------------------------------------------------------


def flat_case() -> dict:
    return load("solitary_flat_eps03.toml")


@pytest.mark.parametrize(
    ("edit", "key"),
    [
        (lambda c: c["wave"].update(height=0.78 * 0.12, depth=0.12), "wave.height"),
        (lambda c: c["wave"].update(height=0.1, depth=0.12), "wave.height"),
        (lambda c: c["wave"].update(height=-0.01), "wave.height"),
        (lambda c: c["wave"].update(height=0.0), "wave.height"),
        (lambda c: c["wave"].update(theory="kdv"), "wave.theory"),
        (lambda c: c["wave"].pop("crest_x"), "wave.crest_x"),
        (lambda c: c["wave"].update(crest_x=99.0), "wave.crest_x"),
        (lambda c: c["measure"].update(gauges=[0.5, 9.0]), "measure.gauges[1]"),
        (lambda c: c["measure"].update(gauges=[-1.0]), "measure.gauges[0]"),
    ],
    ids=["H/d=0.78", "H/d=0.83", "negative", "zero", "theory", "no crest_x", "crest_x outside",
         "gauge outside", "gauge behind"],
)
def test_bad_wave_input_is_rejected_by_the_parser(edit, key: str) -> None:
    case = flat_case()
    edit(case)
    with pytest.raises(overtop.CaseError, match=rf"^{re.escape(key)}:"):
        overtop.validate(case)


def test_limiting_height_with_the_depth_from_the_fluid() -> None:
    """Without wave.depth the engine takes d from the fluid when it builds the scene."""
    case = flat_case()
    case["wave"]["height"] = 0.8 * case["fluid"]["region"][0]["level"]
    case["wave"].pop("depth", None)
    with pytest.raises(overtop.CaseError, match=r"^wave.height: H/d = 0.8 is at or above"):
        overtop.describe(case)


def test_wave_too_long_for_the_fluid_in_front_of_the_wall() -> None:
    case = flat_case()
    case["wave"]["crest_x"] = 0.3
    with pytest.raises(overtop.CaseError, match=r"^wave.crest_x: the wave .* does not fit"):
        overtop.describe(case)


def short_flume(x_end: float, x_max: float) -> dict:
    """The paddle case with the end wall at x_end and the domain up to x_max, H = 0.05 m."""
    case = load("piston_solitary.toml")
    case["domain"]["x"] = [-0.05, x_max]
    case["fluid"]["region"][0]["x"] = [0.0, x_end]
    case["wall"][1]["points"] = [[-0.04, 0.0], [x_end, 0.0], [x_end, 0.3]]
    case["measure"]["gauges"] = [0.05]
    case["wave"]["height"] = 0.05  # Rayleigh stroke 2H/(kd) = 0.213 m
    return case


def test_paddle_stroke_larger_than_the_domain_in_front() -> None:
    case = short_flume(0.1, 0.15)
    with pytest.raises(overtop.CaseError, match=r"^wave.height: the paddle stroke .* does not fit"):
        overtop.describe(case)


def test_paddle_stroke_larger_than_the_flume_in_front() -> None:
    """The end wall 0.1 m in front of the paddle, the stroke 0.213 m: the paddle would run into
    it."""
    case = short_flume(0.1, 0.3)
    with pytest.raises(overtop.CaseError, match=r"^wave.height: the paddle stroke"):
        overtop.describe(case)


def test_paddle_needs_a_piston_wave_and_the_reverse() -> None:
    case = load("piston_solitary.toml")
    no_paddle = copy.deepcopy(case)
    no_paddle["wall"][0].pop("motion")
    with pytest.raises(overtop.CaseError, match=r"^wave.method:"):
        overtop.validate(no_paddle)
    no_wave = copy.deepcopy(case)
    no_wave.pop("wave")
    with pytest.raises(overtop.CaseError, match=r"^wall\[0\].motion:"):
        overtop.validate(no_wave)


@pytest.mark.parametrize(
    ("kwargs", "error", "key"),
    [
        ({"gauge_x": 5.0, "target": 0.036}, overtop.CaseError, "gauge_x"),
        ({"gauge_x": 0.3, "target": 0.036}, ValueError, "gauge_x"),  # behind the crest
        ({"gauge_x": 1.0, "target": -0.01}, ValueError, "target"),
        ({"gauge_x": 1.0, "target": 0.1}, ValueError, "target"),  # H/d = 0.83
        ({"gauge_x": 1.0, "target": 0.036, "tol": 0.0}, ValueError, "tol"),
        ({"gauge_x": 1.0, "target": 0.036, "max_iter": 0}, ValueError, "max_iter"),
        ({"gauge_x": 1.0, "target": 0.036, "output": "x.h5"}, TypeError, "output"),
    ],
)
def test_calibrate_height_rejects_bad_arguments(kwargs: dict, error: type, key: str) -> None:
    with pytest.raises(error, match=rf"^{key}:"):
        calibrate_height(flat_case(), **kwargs)


@pytest.mark.parametrize(
    ("args", "key"),
    [((-0.01, 0.1), "wave.height"), ((0.08, 0.1), "wave.height"), ((0.01, 0.0), "wave.depth")],
)
def test_python_theory_rejects_bad_input(args: tuple[float, float], key: str) -> None:
    with pytest.raises(ValueError, match=rf"^{re.escape(key)}:"):
        SolitaryWave(*args)

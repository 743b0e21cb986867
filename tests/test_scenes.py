"""The plane-beach template and the Baldock et al. (2012) campaign built from it."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import overtop
import pytest
from overtop.scenes import resolution_dp, solitary_beach, solitary_geometry
from overtop.validation import build_cases, load_rows, summarise, write_outputs
from overtop.validation.baldock2012 import TAN_BETA, Row, combine_members
from overtop.waves import ExactSolitaryWave


def test_every_laboratory_row_gives_a_valid_scene() -> None:
    """Every row of both tables (Baldock et al. 2012, shipped in overtop/data) builds a case the
    engine accepts, at every preset, with the crest (when truncated) at freeboard Z."""
    for kind in ("runup", "overtopping"):
        rows = load_rows(kind)
        assert len(rows) == (11 if kind == "runup" else 10)
        for res in ("coarse", "medium", "fine"):
            for row, case in zip(rows, build_cases(rows, res), strict=True):
                assert overtop.validate(case) == case["case"]["name"]
                if kind == "overtopping":
                    x_c = case["measure"]["overtopping"]["x"]
                    assert x_c * TAN_BETA == pytest.approx(row.d + row.Z, rel=1e-5)


def test_scene_sizes_follow_the_wave() -> None:
    d, H = 0.26, 0.083
    geo = solitary_geometry(d, H, TAN_BETA, theory="rayleigh")
    k = math.sqrt(3 * H / (4 * d**2 * (d + H)))
    # the front is at 2 % of H at the toe, the back at 2 % at the end wall
    assert H / math.cosh(k * geo.crest_x) ** 2 == pytest.approx(0.02 * H, rel=1e-9)
    assert geo.x_start == pytest.approx(2 * geo.crest_x)
    info = overtop.describe(solitary_beach(depth=d, height=H, tan_beta=TAN_BETA,
                                           resolution="coarse"))
    assert info["wave_depth"] == pytest.approx(d)


def test_scene_with_the_exact_wave() -> None:
    """theory="exact": the crest where the exact wave's front is at 2 % of H at the toe (closer
    than the Rayleigh shape's for a large wave, which is longer), and no piston with it."""
    d, H = 0.26, 0.155
    exact = ExactSolitaryWave(H, d)
    geo = solitary_geometry(d, H, TAN_BETA, theory="exact")
    assert float(exact.eta(geo.crest_x)) == pytest.approx(0.02 * H, rel=1e-9)
    assert geo.crest_x > solitary_geometry(d, H, TAN_BETA, theory="rayleigh").crest_x
    case = solitary_beach(depth=d, height=H, tan_beta=TAN_BETA, resolution=0.026, theory="exact")
    assert case["wave"]["theory"] == "exact"
    assert overtop.describe(case)["n_particles"] > 0
    with pytest.raises(ValueError, match="theory"):
        solitary_beach(depth=d, height=H, tan_beta=TAN_BETA, generation="piston", theory="exact")
    # the template's default: exact in the domain, Rayleigh (Goring) for the piston
    assert solitary_beach(depth=d, height=H, tan_beta=TAN_BETA)["wave"]["theory"] == "exact"
    piston = solitary_beach(depth=d, height=H, tan_beta=TAN_BETA, generation="piston")
    assert piston["wave"]["theory"] == "rayleigh"


def test_piston_generation_puts_the_paddle_at_the_end_of_the_flat_flume() -> None:
    """generation="piston": the laboratory's set-up (Baldock et al. 2012: 10.5 m of flat flume),
    the paddle's face where the fluid starts, the same beach and measures as the template."""
    d, H = 0.26, 0.083
    ic = solitary_beach(depth=d, height=H, tan_beta=TAN_BETA, resolution=0.026)
    piston = solitary_beach(depth=d, height=H, tan_beta=TAN_BETA, resolution=0.026,
                            generation="piston")
    paddle = [w for w in piston["wall"] if w.get("motion") == "piston"]
    assert len(paddle) == 1 and {p[0] for p in paddle[0]["points"]} == {-10.5}
    assert piston["fluid"]["region"][0]["x"] == [-10.5, ic["fluid"]["region"][0]["x"][1]]
    assert piston["wave"]["method"] == "piston" and "crest_x" not in piston["wave"]
    assert piston["measure"]["runup"] == ic["measure"]["runup"]
    # the cap covers the extra travel from the paddle to where the template sets the crest
    extra = (10.5 + ic["wave"]["crest_x"]) / math.sqrt(9.81 * (d + H))
    assert piston["run"]["end_time"] > ic["run"]["end_time"] + extra
    n_ic = overtop.describe(ic)["n_particles"]
    assert overtop.describe(piston)["n_particles"] > 1.5 * n_ic
    with pytest.raises(ValueError, match="generation"):
        solitary_beach(depth=d, height=H, tan_beta=TAN_BETA, generation="flap")
    with pytest.raises(ValueError, match="flat_length"):
        solitary_beach(depth=d, height=H, tan_beta=TAN_BETA, generation="piston", flat_length=0)


def test_resolution_presets_give_whole_rows() -> None:
    for d, H in [(0.21, 0.029), (0.26, 0.155)]:
        for preset in ("coarse", "medium", "fine"):
            dp = resolution_dp(preset, d, H)
            assert d / dp == pytest.approx(round(d / dp), abs=1e-6)
    with pytest.raises(ValueError, match="resolution"):
        resolution_dp("ultra", 0.2, 0.05)
    with pytest.raises(ValueError, match="height"):
        solitary_beach(depth=0.1, height=0.08, tan_beta=0.1)


def test_resolution_in_rows_over_the_depth_scales_with_each_depth() -> None:
    """d/N: N rows over each row's still-water depth, whatever its wave (the validated 14 mm is
    d/15 at Baldock et al.'s shallower beach, docs/validation.md §4.20); N must be whole."""
    assert resolution_dp("d/15", 0.21, 0.029) == pytest.approx(0.014)
    assert resolution_dp("d/15", 0.105, 0.05) == pytest.approx(0.007)
    assert resolution_dp(" d / 20 ", 0.26, 0.155) == pytest.approx(0.013)
    for bad in ("d/0", "d/", "d/1.5", "d/x", "h/15"):
        with pytest.raises(ValueError, match="resolution"):
            resolution_dp(bad, 0.2, 0.05)
    case = solitary_beach(depth=0.105, height=0.032, tan_beta=0.1074, resolution="d/15")
    assert case["resolution"]["dp"] == pytest.approx(0.007)
    assert build_cases(load_rows("runup")[:1], "d/15")[0]["case"]["name"].endswith("_d15")


def test_outputs_from_records(tmp_path: Path) -> None:
    rows = load_rows("runup")[:2]
    records = [
        {"kind": r.kind, "d": r.d, "H": r.H, "Z": None, "lab": r.lab, "earlier_sph": r.earlier_sph,
         "sph": r.lab * f, "error_pct": 100 * (f - 1), "dp": 0.01, "n_particles": 100,
         "earlier_error_pct": 100 * (r.earlier_sph - r.lab) / r.lab, "wall_time_s": 1.0}
        for r, f in zip(rows, (1.02, 0.96), strict=True)
    ]
    s = summarise(records, "runup")
    assert s["mean_abs_error_pct"] == pytest.approx(3.0)
    assert s["max_abs_error_pct"] == pytest.approx(4.0)
    assert s["bias_pct"] == pytest.approx(-1.0)
    paths = write_outputs(records, tmp_path)
    assert {p.name for p in paths} == {"baldock2012_table.csv", "baldock2012_summary.md",
                                       "baldock2012_runup.png"}
    summary = (tmp_path / "baldock2012_summary.md").read_text()
    assert "| overtop | 3.0 % | 4.0 % | -1.0 % |" in summary


def test_ensemble_members_shift_the_wave_by_a_fraction_of_a_spacing() -> None:
    """Member m of M sets the initial crest m/M of a spacing shoreward and changes nothing
    else; member 0 is the template's case, name included (so earlier results resume)."""
    rows = load_rows("overtopping")[:2]
    base = build_cases(rows, 0.014)
    assert build_cases(rows, 0.014, member=0, members=3) == base
    for m in (1, 2):
        shifted = build_cases(rows, 0.014, member=m, members=3)
        for a, b in zip(base, shifted, strict=True):
            assert b["wave"]["crest_x"] - a["wave"]["crest_x"] == pytest.approx(m * 0.014 / 3,
                                                                                abs=2e-6)
            assert b["case"]["name"] == a["case"]["name"] + f"_m{m}"
            assert {k: v for k, v in b.items() if k not in ("wave", "case")} == \
                {k: v for k, v in a.items() if k not in ("wave", "case")}
            assert overtop.validate(b) == b["case"]["name"]
    with pytest.raises(ValueError, match="member"):
        build_cases(rows, 0.014, member=3, members=3)
    with pytest.raises(ValueError, match="members"):
        build_cases(rows, 0.014, members=0)
    with pytest.raises(ValueError, match="crest_shift"):
        solitary_beach(depth=0.26, height=0.083, tan_beta=TAN_BETA, resolution=0.01,
                       crest_shift=0.02)
    with pytest.raises(ValueError, match="crest_shift"):
        solitary_beach(depth=0.26, height=0.083, tan_beta=TAN_BETA, resolution=0.01,
                       crest_shift=0.005, generation="piston")


def _member(row: Row, v: float, wall: float) -> dict:
    lab = row.lab
    return {"kind": row.kind, "d": row.d, "H": row.H, "Z": row.Z,
            "lab": lab, "earlier_sph": row.earlier_sph, "sph": v,
            "V_L_per_m": v, "error_pct": 100 * (v - lab) / lab, "dp": 0.014,
            "n_particles": 100, "earlier_error_pct": 0.0, "wall_time_s": wall,
            "case": f"c{v}", "status": "complete"}


def test_an_ensemble_reports_its_median_and_range(tmp_path: Path) -> None:
    """combine_members: the row's value is the members' median, the error that of the median,
    the range spans the members' errors; summarise and write_outputs report the spread."""
    row = load_rows("overtopping")[0]
    lab = row.lab
    group = [_member(row, lab * f, w) for f, w in ((0.9, 100.0), (1.2, 120.0), (0.8, 110.0))]
    r = combine_members(group)
    assert r["members"] == 3 and r["member_sph"] == [g["sph"] for g in group]
    assert r["sph"] == pytest.approx(0.9 * lab) and r["V_L_per_m"] == pytest.approx(0.9 * lab)
    assert r["error_pct"] == pytest.approx(-10.0)
    assert (r["error_min_pct"], r["error_max_pct"]) == pytest.approx((-20.0, 20.0))
    assert r["wall_time_s"] == pytest.approx(110.0)
    assert r["ensemble_wall_time_s"] == pytest.approx(330.0)
    single = combine_members(group[:1])
    assert single["members"] == 1 and single["error_pct"] == pytest.approx(-10.0)
    broken = dict(group[1])
    del broken["error_pct"]
    broken["status"] = "failed: diverged"
    failed = combine_members([group[0], broken])
    assert failed["status"] == "failed: diverged" and "error_pct" not in failed
    assert failed["failed_cases"] == [broken["case"]]
    s = summarise([r], "overtopping")
    assert s["median_member_range_pct"] == pytest.approx(40.0) and s["members"] == 3
    write_outputs([r], tmp_path)
    summary = (tmp_path / "baldock2012_summary.md").read_text()
    assert "median of 3 runs" in summary and "-20.0 to +20.0 %" in summary


@pytest.mark.slow
def test_validation_command_end_to_end(tmp_path: Path) -> None:
    """One overtopping row at a very coarse spacing, through the CLI's code path."""
    from overtop.validation import run_validation

    records = run_validation(["overtopping"], 0.03, tmp_path, rows=[4], threads=1)
    assert len(records) == 1 and "error_pct" in records[0]
    assert np.isfinite(records[0]["V_L_per_m"]) and records[0]["V_L_per_m"] > 0
    again = run_validation(["overtopping"], 0.03, tmp_path, rows=[4], threads=1)
    assert again == records  # resumed from disk, not recomputed


@pytest.mark.slow
def test_validation_calibrates_the_height_at_the_toe(tmp_path: Path) -> None:
    """--calibrate-toe: the case runs with the input height the short runs found, and the last
    calibration run's toe crest is within the tolerance of the laboratory's H (Baldock et al.
    2012 define H at the toe), where the uncorrected wave arrives lower."""
    from overtop.validation import run_validation
    from overtop.validation.baldock2012 import TOE_TOLERANCE

    row = load_rows("overtopping")[4]
    (r,) = run_validation(["overtopping"], 0.03, tmp_path, rows=[4], threads=1,
                          calibrate_toe=True)
    assert "error_pct" in r and 1 <= r["calibration_runs"] <= 3
    first, last = r["calibration_H_toe"][0], r["calibration_H_toe"][-1]
    assert first < row.H * (1 - TOE_TOLERANCE)  # the scheme's loss on the way to the toe
    assert r["calibration_converged"] and abs(last / row.H - 1) < TOE_TOLERANCE
    assert r["H_input"] > row.H
    # a separate result from the uncalibrated run of the same case
    (plain,) = run_validation(["overtopping"], 0.03, tmp_path / "plain", rows=[4], threads=1)
    assert plain["case_hash"] != r["case_hash"] and "H_input" not in plain


def test_single_wave_run_stops_once_the_front_has_receded(tmp_path: Path) -> None:
    """measure.runup.stop_when_receded (set by the template): the run ends after the run-up
    peak, once the front is back below 0.8 of it, well before the end-time cap."""
    case = solitary_beach(depth=0.26, height=0.083, tan_beta=0.1074, resolution=0.03,
                          numerics={"coefsound": 10.0}, threads=1)
    run = overtop.simulate(case, output=tmp_path / "beach.h5")
    r = run.series["runup"]
    peak = int(np.nanargmax(r))
    assert run.complete and "receded below 0.8 of its peak" in run.status
    assert run.series["time"][-1] < 0.9 * case["run"]["end_time"]
    assert 0 < peak < len(r) - 1 and r[-1] < 0.8 * r[peak] and r[peak] > 3 * 0.03


def assert_wave_over_when_stopped(run: overtop.Run, case: dict) -> None:
    """At the stop, the front (series `runup`) has been below 0.8 of its peak, and no water has
    crossed the overtopping section, for the ballistic recession time
    sqrt(2 (1 - f) R / g) / sin(beta) (docs/case_reference.md, measure.runup.stop_when_receded)."""
    f = case["measure"]["runup"]["stop_when_receded"]
    t, r = run.series["time"], run.series["runup"]
    peak = float(np.nanmax(r))
    (x0, y0), (x1, y1) = case["measure"]["runup"]["slope"]
    sin_beta = abs(y1 - y0) / math.hypot(x1 - x0, y1 - y0)
    window = t >= t[-1] - math.sqrt(2 * (1 - f) * peak / 9.81) / sin_beta
    assert "receded below 0.8 of its peak" in run.status
    assert np.all(r[window] < f * peak)
    if "overtopping_volume" in run.series:
        v = run.series["overtopping_volume"][window]
        assert np.all(v == v[-1])


def test_overtopping_run_stops_once_the_wave_is_over(tmp_path: Path) -> None:
    """On a truncated beach the front sits at the crest while the wave overtops: the run goes on
    until the front has stayed below 0.8 of its peak, with no water crossing the crest, for the
    ballistic recession time. (At 25 mm the peak, the crest's 0.091 m, is over the rule's 3 dp;
    at 30 mm the exact wave's front peaks at 0.087 m, under 0.09 m, and the rule never applies.)"""
    case = solitary_beach(depth=0.26, height=0.083, tan_beta=0.1074, freeboard=0.091,
                          resolution=0.025, numerics={"coefsound": 10.0}, threads=1)
    run = overtop.simulate(case, output=tmp_path / "crest.h5")
    assert run.complete and run.series["overtopping_volume"][-1] > 0
    assert_wave_over_when_stopped(run, case)


@pytest.mark.slow
def test_overtopping_run_outlasts_a_flickering_front(tmp_path: Path) -> None:
    """d = 0.21 m, H = 0.029 m, Z = 0.062 m at 14 mm with free-slip mDBC: the thin sheet over the
    crest drops out of the connected front (0.062 -> 0.038 -> 0.062 m within 0.3 s) while it still
    overtops. The rule that timed the recession from the first arrival at the crest stopped this
    run at t = 3.80 s with 1.96 L/m of its 3.72 L/m crossed in the last 0.47 s (the Rayleigh
    wave of that session, kept)."""
    (row,) = [r for r in load_rows("overtopping") if (r.d, r.H) == (0.21, 0.029)]
    (case,) = build_cases([row], 0.014, numerics={"wall_friction": "none"}, threads=1,
                          theory="rayleigh")
    run = overtop.simulate(case, output=tmp_path / "flicker.h5")
    assert run.complete
    assert_wave_over_when_stopped(run, case)


def test_stop_when_receded_is_checked() -> None:
    case = solitary_beach(depth=0.26, height=0.083, tan_beta=0.1074, resolution=0.03)
    case["measure"]["runup"]["stop_when_receded"] = 1.0
    with pytest.raises(overtop.CaseError, match=r"measure\.runup\.stop_when_receded"):
        overtop.validate(case)


def test_validation_command_rejects_bad_flags(tmp_path: Path) -> None:
    """The CLI names the flag and the reason before running anything."""
    from overtop.cli import main

    with pytest.raises(SystemExit, match="--members 0"):
        main(["validation", "baldock2012", "--members", "0", "-o", str(tmp_path)])
    with pytest.raises(SystemExit, match="--numerics 'viscosity'"):
        main(["validation", "baldock2012", "--numerics", "viscosity", "-o", str(tmp_path)])
    with pytest.raises(SystemExit, match="--rows 'a,b'"):
        main(["validation", "baldock2012", "--rows", "a,b", "-o", str(tmp_path)])
    with pytest.raises(SystemExit):  # argparse: invalid choice
        main(["validation", "baldock2012", "--wave-theory", "kdv", "-o", str(tmp_path)])
    assert not any(tmp_path.iterdir())


def test_build_cases_with_another_wave_theory() -> None:
    """theory= reaches every case (and its geometry); the template's is the exact wave."""
    rows = load_rows("overtopping")[:2]
    base = build_cases(rows, 0.014, theory="rayleigh")
    exact = build_cases(rows, 0.014)
    assert exact == build_cases(rows, 0.014, theory="exact")
    assert {c["wave"]["theory"] for c in base} == {"rayleigh"}
    assert {c["wave"]["theory"] for c in exact} == {"exact"}
    for b, e in zip(base, exact, strict=True):
        assert e["wave"]["crest_x"] != b["wave"]["crest_x"]
        assert e["wall"] != b["wall"]  # the flat bed is as long as the (shorter) exact wave


def test_find_row_looks_a_laboratory_row_up_by_depth_and_height() -> None:
    from overtop.validation.baldock2012 import find_row

    row = find_row("runup", 0.26, 0.083)
    assert row is not None and row.kind == "runup" and (row.d, row.H) == (0.26, 0.083)
    assert find_row("runup", 0.26, 0.084) is None
    assert find_row("overtopping", 0.21, 0.029).Z == 0.062  # type: ignore[union-attr]


def test_case_files_are_the_template(tmp_path: Path) -> None:
    """cases/baldock2012/ holds every row's case as the template writes it at 14 mm (regenerate
    with `overtop validation baldock2012 --write-cases cases/baldock2012 --resolution 0.014`),
    and each file is a valid case that runs through the same parser."""
    from overtop.cli import main
    from overtop.validation.baldock2012 import write_case_files

    shipped = Path(__file__).resolve().parent.parent / "cases" / "baldock2012"
    written = write_case_files(tmp_path, 0.014)
    assert sorted(p.name for p in written) == sorted(p.name for p in shipped.glob("*.toml"))
    assert len(written) == len(load_rows("runup")) + len(load_rows("overtopping"))
    for path in written:
        assert path.read_text() == (shipped / path.name).read_text(), path.name
    overtop.validate(str(shipped / "overtopping_d0.26_H0.155_Z0.091.toml"))
    main(["validation", "baldock2012", "--kind", "runup", "--write-cases", str(tmp_path / "cli"),
          "--resolution", "0.014"])
    assert (tmp_path / "cli" / "runup_d0.26_H0.155.toml").read_text() == (
        shipped / "runup_d0.26_H0.155.toml").read_text()

"""Other laboratory cases through the same template: other slopes, a crest of some width, rows
read from a CSV file (`overtop validation ROWS.csv`)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import overtop
import pytest
from overtop.scenes import solitary_beach
from overtop.validation import build_cases, load_rows, summarise, write_outputs
from overtop.validation.baldock2012 import TAN_BETA, write_case_files

ROWS = """\
# Test rows (values made up for the tests): a 1:15 beach with a 0.1 m crest, a 1:5 beach,
# and a run-up row, which the overtopping kind leaves out.
d_m,H_m,tan_beta,Z_m,crest_width_m,V_L_per_m,reference_V_L_per_m
0.30,0.09,0.0667,0.05,0.10,20.0,18.0
0.20,0.06,0.2,0.04,,10.0,
"""


def test_a_crest_of_some_width_ends_at_its_landward_edge() -> None:
    """The crest is a horizontal wall from the top of the slope for crest_width metres; the
    control section (and the sink behind it) is at its landward edge; the run-up is still
    measured on the slope."""
    d, H, Z, B, tb = 0.26, 0.106, 0.091, 0.2, 0.1074
    edge = solitary_beach(depth=d, height=H, tan_beta=tb, freeboard=Z, resolution=0.03)
    wide = solitary_beach(depth=d, height=H, tan_beta=tb, freeboard=Z, crest_width=B,
                          resolution=0.03)
    x_top = (d + Z) / tb
    assert wide["wall"][0]["points"][-2:] == [[pytest.approx(x_top), pytest.approx(d + Z)],
                                              [pytest.approx(x_top + B), pytest.approx(d + Z)]]
    assert edge["wall"][0]["points"][-1] == [pytest.approx(x_top), pytest.approx(d + Z)]
    assert wide["measure"]["overtopping"] == {"x": pytest.approx(x_top + B),
                                              "sink_below": pytest.approx(d + Z)}
    assert wide["measure"]["runup"]["slope"] == edge["measure"]["runup"]["slope"]
    assert wide["domain"]["x"][1] == pytest.approx(edge["domain"]["x"][1] + B)
    assert wide["run"]["end_time"] > edge["run"]["end_time"]  # the crossing of the crest
    assert "_B0.2_" in wide["case"]["name"]
    overtop.validate(wide)
    with pytest.raises(ValueError, match="crest_width: must be >= 0"):
        solitary_beach(depth=d, height=H, tan_beta=tb, freeboard=Z, crest_width=-0.1)
    with pytest.raises(ValueError, match="crest_width: a crest needs a freeboard"):
        solitary_beach(depth=d, height=H, tan_beta=tb, crest_width=0.1)
    for z in (0.0, -0.02, math.nan):  # a crest at or under still water would spill it
        with pytest.raises(ValueError, match=r"freeboard: the crest must lie above still water"):
            solitary_beach(depth=d, height=H, tan_beta=tb, freeboard=z)


@pytest.mark.parametrize("tan_beta", [0.05, 0.1074, 0.2, 0.5])
def test_other_slopes_and_depths_give_valid_scenes(tan_beta: float) -> None:
    """The template sizes its scene from d, H, tan beta and Z alone: slopes from 1:20 to 1:2,
    depths 0.1-1 m, with and without a crest, are valid cases with the crest at Z."""
    for d, H in ((0.1, 0.03), (0.5, 0.2), (1.0, 0.3)):
        for Z in (None, 0.3 * d):
            case = solitary_beach(depth=d, height=H, tan_beta=tan_beta, freeboard=Z,
                                  resolution=d / 8)
            assert overtop.validate(case) == case["case"]["name"]
            top = case["wall"][0]["points"][-1]
            if Z is not None:
                assert top[1] == pytest.approx(d + Z) and top[0] * tan_beta == pytest.approx(
                    d + Z, rel=1e-5)
            else:  # the slope rises above the run-up estimate
                assert top[1] > d


def test_rows_come_from_a_csv_file(tmp_path: Path) -> None:
    """A row file gives rows of each kind it has: its slope, crest width and a reference
    model's value (NaN where the cell is empty), built into cases by the same template."""
    path = tmp_path / "mylab.csv"
    path.write_text(ROWS)
    rows = load_rows("overtopping", path)
    assert [(r.d, r.H, r.Z, r.tan_beta, r.crest_width, r.lab) for r in rows] == [
        (0.30, 0.09, 0.05, 0.0667, 0.10, 20.0), (0.20, 0.06, 0.04, 0.2, 0.0, 10.0)]
    assert rows[0].earlier_sph == 18.0 and math.isnan(rows[1].earlier_sph)
    assert load_rows("runup", path) == []  # no R_over_d column
    assert rows[0].label == "overtopping_d0.3_H0.09_Z0.05_B0.1_tanb0.0667"
    # Baldock et al.'s labels stay as they were (their slope is the default)
    assert load_rows("overtopping")[0].label == "overtopping_d0.21_H0.029_Z0.062"
    assert load_rows("overtopping")[0].tan_beta == TAN_BETA
    cases = build_cases(rows, 0.03)
    x_top = (0.30 + 0.05) / 0.0667
    assert cases[0]["measure"]["overtopping"]["x"] == pytest.approx(x_top + 0.10, rel=1e-6)
    for case in cases:
        overtop.validate(case)


@pytest.mark.parametrize(("text", "message"), [
    ("d_m,H_m,Z_m,V_L_per_m\n0.2,0.05,0.04,3.0\n", "no column 'tan_beta'"),
    ("d_m,H_m,tan_beta,V_L_per_m\n0.2,0.05,0.1,3.0\n", "no column 'Z_m'"),
    ("d_m,H_m,tan_beta,Z_m,V_L_per_m\n0.2,x,0.1,0.04,3.0\n", "row 1: H_m = 'x' is not a number"),
    ("# only a comment\n", "has no data rows"),
])
def test_a_bad_row_file_is_named(tmp_path: Path, text: str, message: str) -> None:
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(ValueError, match=message):
        load_rows("overtopping", path)


def test_the_validation_command_takes_a_row_file(tmp_path: Path) -> None:
    """`overtop validation ROWS.csv --write-cases DIR` writes the template's cases of the
    file's rows; a file that cannot be read, or has no rows of the kind asked for, stops the
    command with the reason before anything runs."""
    from overtop.cli import main

    path = tmp_path / "mylab.csv"
    path.write_text(ROWS)
    assert main(["validation", str(path), "--kind", "overtopping", "--resolution", "0.03",
                 "--write-cases", str(tmp_path / "cases")]) == 0
    written = sorted(p.name for p in (tmp_path / "cases").glob("*.toml"))
    assert written == ["overtopping_d0.2_H0.06_Z0.04_tanb0.2.toml",
                       "overtopping_d0.3_H0.09_Z0.05_B0.1_tanb0.0667.toml"]
    text = (tmp_path / "cases" / written[1]).read_text()
    assert "tan beta = 0.0667, Z = 0.05 m, crest width 0.1 m; laboratory 20" in text
    overtop.validate(str(tmp_path / "cases" / written[1]))
    with pytest.raises(SystemExit, match="cannot read"):
        main(["validation", str(tmp_path / "none.csv"), "-o", str(tmp_path / "out")])
    with pytest.raises(SystemExit, match="no runup rows"):
        main(["validation", str(path), "--kind", "runup", "-o", str(tmp_path / "out")])


def test_outputs_of_a_row_file_are_named_after_it(tmp_path: Path) -> None:
    """The table, summary and plots carry the study's name; the rows' slopes and crest widths
    are columns of the summary; a reference model's error is summarised over the rows that
    have one."""
    path = tmp_path / "mylab.csv"
    path.write_text(ROWS)
    rows = load_rows("overtopping", path)
    records = []
    for r, sph in zip(rows, (22.0, 9.0), strict=True):
        records.append({"kind": r.kind, "d": r.d, "H": r.H, "Z": r.Z, "lab": r.lab,
                        "earlier_sph": r.earlier_sph, "tan_beta": r.tan_beta,
                        "crest_width": r.crest_width, "sph": sph,
                        "error_pct": 100 * (sph - r.lab) / r.lab,
                        "earlier_error_pct": 100 * (r.earlier_sph - r.lab) / r.lab,
                        "dp": 0.03, "n_particles": 1000, "wall_time_s": 10.0})
    s = summarise(records, "overtopping")
    assert s["mean_abs_error_pct"] == pytest.approx(10.0)
    assert s["earlier_mean_abs_error_pct"] == pytest.approx(10.0)  # the one row with a value
    names = sorted(p.name for p in write_outputs(records, tmp_path, "mylab"))
    assert names == ["mylab_overtopping.png", "mylab_summary.md", "mylab_table.csv"]
    summary = (tmp_path / "mylab_summary.md").read_text()
    assert "| 0.3 | 0.09 | 0.05 | 0.0667 | 0.1 | 20.000 | 22.000 | +10.0 % |" in summary


def test_a_wider_crest_lets_less_water_over(tmp_path: Path) -> None:
    """A solitary wave (d = 0.2 m, H = 0.08 m) on a 1:5 beach truncated 0.04 m above still
    water: a 0.3 m wide crest lets less over than the bare crest edge, since the sheet has to
    cross it before it falls into the tank and some runs back (the crest-width reduction of the
    overtopping manuals, EurOtop 2018 §5.4), but not most of it, for a wave whose run-up is
    several times the freeboard. Measured at 30 mm: 21.6 and 18.0 L/m."""
    volumes = []
    for width in (0.0, 0.3):
        case = solitary_beach(depth=0.2, height=0.08, tan_beta=0.2, freeboard=0.04,
                              crest_width=width, resolution=0.03, threads=1)
        run = overtop.simulate(case, output=tmp_path / f"crest_{width}.h5")
        assert run.complete
        volumes.append(run.overtopping_volume)
    edge, wide = volumes
    assert 0.5 * edge < wide < edge


class _FakeRun:
    """What `overtop.simulate` returns, for a run-up that climbs to `runup` (m): the campaign's
    bookkeeping tested without running the engine."""

    status = "complete"
    attrs = {"n_particles": 100}
    overtopping_volume = 0.0
    retired: dict = {}

    def __init__(self, runup: float) -> None:
        n = 5
        self.series = {"gauge_eta": np.full((n, 3), 0.06), "runup": np.linspace(0, runup, n),
                       "runup_highest_particle": np.full(n, runup),
                       "runup_strict": np.full(n, runup), "runup_film_tip": np.full(n, runup),
                       "runup_linked": np.full(n, runup)}


def test_a_row_with_no_laboratory_value_is_predicted(tmp_path: Path,
                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    """An empty laboratory cell makes a row to predict (a depth or freeboard not measured
    yet): it is run through the same template and reported with its value and no error, and
    the summary's errors are over the rows that have a laboratory value."""
    from overtop.cli import main

    path = tmp_path / "design.csv"
    path.write_text("d_m,H_m,tan_beta,R_over_d\n0.2,0.06,0.2,0.5\n0.2,0.04,0.2,\n")
    measured, predicted = load_rows("runup", path)
    assert measured.lab == 0.5 and math.isnan(predicted.lab)
    monkeypatch.setattr(overtop, "simulate", lambda *a, **k: _FakeRun(0.12))  # R/d = 0.6
    out = tmp_path / "out"
    assert main(["validation", str(path), "--kind", "runup", "--resolution", "0.03",
                 "--members", "2", "-o", str(out)]) == 0
    summary = (out / "design_summary.md").read_text()
    assert "## runup (1 cases with a laboratory value, 1 predicted, R/d)" in summary
    assert "| overtop | 20.0 % | 20.0 % | +20.0 % |" in summary
    assert "| 0.2 | 0.04 | - | 0.2 | 0 | - | 0.600 | - | - | - |" in summary
    assert "| 0.2 | 0.06 | - | 0.2 | 0 | 0.500 | 0.600 | +20.0 % | +20.0 to +20.0 % |" in summary
    cases = write_case_files(tmp_path / "cases", 0.03, ("runup",), source=path)
    assert [("no laboratory value." in c.read_text()) for c in cases] == [False, True]


def test_a_front_at_the_end_of_the_slope_fails_the_row(tmp_path: Path,
                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    """A run-up row whose front reached the end of the template's slope has no value (its R is
    only a lower bound): the record says why, and keeps what was measured."""
    from overtop.validation.baldock2012 import Row, _run_one

    row = Row("runup", 0.2, 0.06, None, 0.5, math.nan, 0.2)
    (case,) = build_cases([row], 0.03)
    top = case["measure"]["runup"]["slope"][-1][1] - row.d
    for runup, ok in ((0.5 * top, True), (top, False)):
        monkeypatch.setattr(overtop, "simulate", lambda *a, r=runup, **k: _FakeRun(r))
        (tmp_path / str(ok)).mkdir()
        record = _run_one((row, case, str(tmp_path / str(ok)), False))
        assert ("error_pct" in record) is ok
        assert record["R_over_d"] == pytest.approx(runup / row.d)
        if not ok:
            assert record["status"].startswith("failed: the run-up front reached the end of "
                                               "the slope")

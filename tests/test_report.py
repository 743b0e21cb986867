"""Comparison reports (overtop.report): a tiny real SPH run end to end, the wave-train path on a
synthetic run file, the campaign report and the CLI."""

from __future__ import annotations

import csv
import re
from pathlib import Path

import h5py
import numpy as np
import overtop
import pytest
from overtop.analysis import jonswap_spectrum, random_phase_record
from overtop.cli import main
from overtop.empirical import EUROTOP2018_DESIGN, eurotop2018
from overtop.report import (
    compare_run,
    structure_from_case,
    write_campaign_report,
    write_report,
)

# A solitary wave (H = 0.03 m on d = 0.08 m) initialised in a 0.8 m flume runs up a 1:5 slope
# to a crest 0.02 m above still water and overtops it. dp = 0.0125 m, about 1000 particles, one
# thread (small scenes run slower on several threads when the cores are shared): a few seconds.
TINY_CASE = """
[case]
name = "tiny_overtop"
[fluid]
[[fluid.region]]
level = 0.08
x = [-0.8, 0.45]
[resolution]
dp = 0.0125
[domain]
x = [-0.85, 0.75]
y = [-0.05, 0.25]
[[wall]]
name = "flume"
points = [[-0.8, 0.2], [-0.8, 0.0], [0.0, 0.0], [0.5, 0.1], [0.7, 0.1]]
[wave]
type = "solitary"
height = 0.03
crest_x = -0.4
[measure]
gauges = [-0.2, 0.0]
runup = { slope = [[0.0, 0.0], [0.5, 0.1]] }
overtopping = { x = 0.5 }
[run]
end_time = 1.2
output_interval = 0.4
"""

SINGLE_SECTIONS = ("summary", "scene", "waves", "measured", "comparison", "validity", "sources",
                   "run")
CAMPAIGN_SECTIONS = ("summary", "runs", "scatter", "design", "runup", "statistics", "validity")


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("sph") / "tiny.h5"
    run = overtop.simulate(TINY_CASE, output=out, threads=1)
    assert run.complete
    return run.path


# Wave-train scene for the synthetic run: 1:3 slope from the toe at x = 0, crest at y = 0.3 m,
# still water 0.25 m, so Rc = 0.05 m. The engine makes only solitary waves so far: the file is
# written here in the engine's output layout (docs/output_format.md).
TRAIN_CASE = """
[case]
name = "synthetic_irregular"
[fluid]
[[fluid.region]]
level = 0.25
x = [-3.0, 0.75]
[resolution]
dp = 0.01
[domain]
x = [-3.05, 1.25]
y = [-0.05, 0.5]
[[wall]]
points = [[-3.0, 0.45], [-3.0, 0.0], [0.0, 0.0], [0.9, 0.3], [1.2, 0.3]]
[wave]
type = "irregular"
[measure]
gauges = [-2.0, 0.0]
runup = { slope = [[0.0, 0.0], [0.9, 0.3]] }
overtopping = { x = 0.9 }
[run]
end_time = 240.0
"""
TRAIN_HM0, TRAIN_TP, TRAIN_Q = 0.05, 1.2, 2.0e-4


def _write_run(path: Path, case_text: str, series: dict[str, np.ndarray], gauge_x: list[float],
               *, swl: float, depth: float, dt: float) -> Path:
    units = {"time": "s", "gauge_eta": "m", "runup": "m", "runup_strict": "m",
             "runup_film_tip": "m", "runup_highest_particle": "m",
             "overtopping_volume": "m3/m", "overtopping_discharge": "m3/s/m", "n_retired": "1"}
    with h5py.File(path, "w") as f:
        f.attrs.update({"format": "overtop-output", "format_version": 1, "complete": 1,
                        "status": "complete", "case_text": case_text,
                        "case_name": "synthetic_irregular", "still_water_level": swl,
                        "wave_depth": depth, "dp": 0.01, "series_interval": dt,
                        "overtop_version": overtop.__version__})
        g = f.create_group("series")
        for k, v in series.items():
            g.create_dataset(k, data=v).attrs["unit"] = units[k]
        f.create_group("series_info").create_dataset("gauge_x", data=np.asarray(gauge_x))
    return path


@pytest.fixture(scope="module")
def train_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    dt = 0.02
    t, eta = random_phase_record(lambda f: jonswap_spectrum(f, TRAIN_HM0, TRAIN_TP), 240.0, dt,
                                 seed=3)
    far = np.roll(eta, 25)
    runup = np.maximum(0.0, 1.6 * eta)
    volume = TRAIN_Q * t
    series = {
        "time": t, "gauge_eta": np.column_stack([far, eta]), "runup": runup,
        "runup_strict": 0.95 * runup, "runup_film_tip": 0.9 * runup,
        "runup_highest_particle": 1.2 * runup, "overtopping_volume": volume,
        "overtopping_discharge": np.gradient(volume, t), "n_retired": np.zeros_like(t),
    }
    path = tmp_path_factory.mktemp("synthetic") / "train.h5"
    return _write_run(path, TRAIN_CASE, series, [-2.0, 0.0], swl=0.25, depth=0.25, dt=dt)


def _sections(html_text: str) -> list[str]:
    return re.findall(r'<section id="([^"]+)">', html_text)


# --------------------------------------------------------------------------------------------
# geometry from the case
# --------------------------------------------------------------------------------------------


def test_structure_from_case_reads_slope_crest_and_freeboard() -> None:
    st = structure_from_case(TINY_CASE, still_water_level=0.08, wave_depth=0.08, dp=0.01)
    assert st.wave_type == "solitary"
    assert st.cot_alpha == pytest.approx(5.0)
    assert st.toe_x == 0.0
    assert st.crest_y == pytest.approx(0.1)
    assert st.freeboard == pytest.approx(0.02)
    assert st.slope_top == pytest.approx(0.02)


def test_crest_is_the_highest_wall_point_at_the_control_section() -> None:
    text = TRAIN_CASE.replace("[0.9, 0.3], [1.2, 0.3]", "[0.9, 0.3], [0.9, 0.4], [1.2, 0.4]")
    st = structure_from_case(text, still_water_level=0.25, dp=0.01)
    assert st.crest_y == pytest.approx(0.4)  # the crest wall, not the top of the slope
    assert st.freeboard == pytest.approx(0.15)
    assert st.slope_top == pytest.approx(0.05)


def test_missing_overtopping_section_gives_no_freeboard_and_says_so() -> None:
    text = TRAIN_CASE.replace("overtopping = { x = 0.9 }\n", "")
    st = structure_from_case(text, still_water_level=0.25)
    assert st.freeboard is None
    assert any("no [measure] overtopping" in n for n in st.notes)


# --------------------------------------------------------------------------------------------
# a real SPH run end to end
# --------------------------------------------------------------------------------------------


def test_single_report_end_to_end_on_a_tiny_sph_run(tiny_run: Path, tmp_path: Path) -> None:
    files = write_report(tiny_run, tmp_path)
    html_text = files.html.read_text(encoding="utf-8")
    assert _sections(html_text) == list(SINGLE_SECTIONS)
    # self-contained: figures embedded, nothing fetched
    assert len(re.findall(r'<img [^>]*src="data:image/png;base64,', html_text)) >= 4
    assert not re.search(r'(src|href)="(https?:|//)', html_text)
    assert "<script" not in html_text and "<link" not in html_text
    md = files.markdown.read_text(encoding="utf-8")
    for title in ("## Summary", "## Incident waves", "## SPH measures", "## SPH vs formulas",
                  "## Validity of each formula for this scene"):
        assert title in md
    with files.csv.open(encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    methods = {r["method"] for r in rows}
    assert {"Synolakis (1987)", "Li & Raichlen (2001)", "Peregrine & Williams (2001)"} <= methods
    assert {r["quantity"] for r in rows} == {"R", "V"}


def test_tiny_run_inputs_and_measures(tiny_run: Path) -> None:
    comp = compare_run(tiny_run)
    assert comp.structure.freeboard == pytest.approx(0.02)
    assert comp.waves.gauge == 1  # the gauge at the toe
    assert comp.waves.method == "solitary crest"
    assert comp.waves.H == pytest.approx(0.03, rel=0.15)
    m = comp.measured
    assert m.volume > 0.0  # the wave overtops the 0.02 m crest
    assert m.mean_discharge == pytest.approx(m.volume / m.t_end)
    assert 0.0 < m.runup <= comp.structure.slope_top + 1e-9
    runup_rows = [c for c in comp.comparisons if c.quantity == "R"]
    assert all(c.measured == m.runup for c in runup_rows)


def test_report_states_formulas_outside_their_validity(tiny_run: Path, tmp_path: Path) -> None:
    comp = compare_run(tiny_run)
    # H/d = 0.37 on 1:5 is far above the Synolakis breaking limit (0.137)
    syn = next(c for c in comp.comparisons if c.row.method == "Synolakis (1987)")
    assert syn.status == "outside validity"
    assert any("breaking limit" in v for v in syn.row.validity)
    html_text = write_report(tiny_run, tmp_path).html.read_text(encoding="utf-8")
    validity = html_text.split('<section id="validity">')[1].split("</section>")[0]
    assert "Synolakis (1987) [Synolakis1987] (R): Synolakis (1987): H/d above the breaking" in (
        validity)
    comparison = html_text.split('<section id="comparison">')[1].split("</section>")[0]
    assert '<tr class="outside">' in comparison


def test_gauge_out_of_range_is_an_error(tiny_run: Path) -> None:
    with pytest.raises(ValueError, match="gauge: index 5 out of range"):
        compare_run(tiny_run, gauge=5)


def test_cli_report_single_and_campaign(tiny_run: Path, train_run: Path, tmp_path: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["report", str(tiny_run), "-o", str(tmp_path / "one")]) == 0
    assert (tmp_path / "one" / "tiny_report.html").is_file()
    assert (tmp_path / "one" / "tiny_report.csv").is_file()
    assert main(["report", str(tiny_run), str(train_run), "-o", str(tmp_path / "many"),
                 "--name", "both"]) == 0
    printed = capsys.readouterr().out.split()
    assert str(tmp_path / "many" / "both.html") in printed
    assert main(["report", str(tmp_path / "nope.h5")]) == 1


# --------------------------------------------------------------------------------------------
# wave trains (synthetic run file)
# --------------------------------------------------------------------------------------------


def test_wave_train_parameters_from_the_toe_gauge(train_run: Path) -> None:
    comp = compare_run(train_run)
    w = comp.waves
    assert w.method == "spectral" and w.gauge == 1
    assert w.hm0 == pytest.approx(TRAIN_HM0, rel=0.02)
    assert w.tp == pytest.approx(TRAIN_TP, rel=0.1)
    assert w.tm02 < w.tm_minus1_0 < w.tp
    assert w.n_waves > 150
    assert comp.measured.mean_discharge == pytest.approx(TRAIN_Q, rel=1e-9)
    assert comp.measured.runup_2pct > 0.0
    assert comp.measured.n_runup_peaks > 100


def test_wave_train_formulas_use_their_own_periods_and_bands(train_run: Path) -> None:
    comp = compare_run(train_run)
    by = {(c.row.method, c.row.coefficients): c for c in comp.comparisons
          if c.row.kind == "overtopping"}
    owen = by[("Owen (1980)", "Owen1980")]
    assert owen.row.result is not None
    # Owen with Tm = Tm02 of the toe gauge, no conversion
    r_star = comp.structure.freeboard / (comp.waves.tm02 * np.sqrt(9.81 * comp.waves.hm0))
    assert float(owen.row.result.groups["R*"]) == pytest.approx(r_star)
    mean = by[("EurOtop (2018)", "EurOtop2018-mean")]
    design = by[("EurOtop (2018)", "EurOtop2018-design")]
    assert mean.band_low < mean.predicted < mean.band_high
    # EurOtop's design set is the mean set + 1 sigma: the band's upper edge
    assert mean.band_high == pytest.approx(design.predicted, rel=1e-12)
    direct = eurotop2018(comp.waves.hm0, comp.waves.tm_minus1_0, comp.structure.freeboard, 3.0,
                         coefficients=EUROTOP2018_DESIGN)
    assert design.predicted == pytest.approx(float(direct.value), rel=1e-9)
    assert all(c.measured == comp.measured.mean_discharge
               for c in comp.comparisons if c.quantity == "q")
    assert by[("Shiigai & Kono (1970)", "")].status == "not applicable"


def test_campaign_report_has_every_section(tiny_run: Path, train_run: Path,
                                           tmp_path: Path) -> None:
    bad = tmp_path / "broken.h5"
    bad.write_bytes(b"not hdf5")
    files = write_campaign_report([tiny_run, train_run, bad], tmp_path, name="camp")
    html_text = files.html.read_text(encoding="utf-8")
    assert _sections(html_text) == list(CAMPAIGN_SECTIONS)
    assert len(re.findall(r'src="data:image/png;base64,', html_text)) == 3
    assert "broken.h5" in html_text  # a run that cannot be read is listed, not dropped
    with files.csv.open(encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    assert {r["case"] for r in rows} == {"tiny_overtop", "synthetic_irregular"}
    assert "## Statistics per formula" in files.markdown.read_text(encoding="utf-8")


def test_analysis_window_applies_to_waves_and_discharge(train_run: Path) -> None:
    comp = compare_run(train_run, window=(60.0, 180.0))
    assert comp.waves.t_start >= 60.0 and comp.waves.t_end <= 180.0
    assert comp.measured.duration == pytest.approx(120.0, abs=0.05)
    assert comp.measured.mean_discharge == pytest.approx(TRAIN_Q, rel=1e-9)
    assert comp.waves.hm0 == pytest.approx(TRAIN_HM0, rel=0.1)
    with pytest.raises(ValueError, match="window"):
        compare_run(train_run, window=(10.0, 5.0))

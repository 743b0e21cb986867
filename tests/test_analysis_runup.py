"""Run-up criteria from snapshots (overtop.analysis.runup).

Two kinds of check. Synthetic states with a known front: particles laid out in slope
coordinates, where each criterion's answer follows from the layout by hand. And a real run, in
which the criteria that the engine also measures must give the engine's series exactly at the
snapshot times (the same particles, the same arithmetic).
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import overtop
import pytest
from overtop.analysis import Slope, runup_criteria, runup_sensitivity, slope_of
from overtop.analysis.runup import DEFAULT_SUPPORT_DP

DP = 0.01  # m
SLOPE = Slope(start=(0.0, 0.0), end=(3.0, 0.3), swl=0.1)  # tan(beta) = 0.1


def to_xy(s: np.ndarray, n: np.ndarray, slope: Slope = SLOPE) -> tuple[np.ndarray, np.ndarray]:
    """Positions (m) from slope coordinates: s along the line from its start, n normal to it."""
    L = slope.length
    tx, ty = (slope.end[0] - slope.start[0]) / L, (slope.end[1] - slope.start[1]) / L
    return slope.start[0] + s * tx - n * ty, slope.start[1] + s * ty + n * tx


def lattice(s0: float, s1: float, ds: float, layers: int,
            dn: float = DP) -> tuple[np.ndarray, np.ndarray]:
    """Layers at n = dp/2 + j dn of particles ds apart from s0 (first at s0 + ds/2) to s1."""
    s = np.arange(s0 + 0.5 * ds, s1, ds)
    n = 0.5 * DP + np.arange(layers) * dn
    S, N = np.meshgrid(s, n)
    return S.ravel(), N.ravel()


def test_coordinates_round_trip_and_shoreline() -> None:
    s = np.array([0.0, 1.0, 2.5])
    n = np.array([0.0, 0.02, -0.01])
    x, y = to_xy(s, n)
    s2, n2 = SLOPE.coordinates(x, y)
    np.testing.assert_allclose(s2, s, atol=1e-12)
    np.testing.assert_allclose(n2, n, atol=1e-12)
    # the still water (0.1 m) meets the line at s0 = 0.1 / sin(beta)
    assert SLOPE.shoreline == pytest.approx(0.1 / (0.1 / math.sqrt(1.01)), rel=1e-12)
    assert SLOPE.elevation(SLOPE.shoreline) == pytest.approx(0.0, abs=1e-15)


def test_ranks_and_neighbour_counts_find_the_front_each_defines() -> None:
    """A body of water three layers deep, a one-particle film ahead of it and a droplet ahead
    of that. Spacings keep every distance away from the 2 dp radius: the body's columns are
    1.05 dp apart along the slope (two apart: 2.1 dp), its layers 0.95 dp (the bottom and top
    of a column: 1.9 dp; the next column's: 2.17 dp), the film's particles 1.9 dp."""
    s0 = SLOPE.shoreline
    body_s, body_n = lattice(s0, s0 + 0.5, 1.05 * DP, 3, dn=0.95 * DP)
    last_column = body_s.max()
    film_s = last_column + 1.9 * DP * np.arange(1, 21)
    drop_s = film_s[-1] + 0.3
    s = np.concatenate([body_s, film_s, [drop_s]])
    n = np.concatenate([body_n, np.full(film_s.size, 0.5 * DP), [1.0 * DP]])
    x, y = to_xy(s, n)
    r = runup_criteria(x, y, SLOPE, DP, ranks=(1, 2, 3), neighbours=(1, 2, 3, 6), depths=())
    el = SLOPE.elevation
    assert r["rank_1"] == pytest.approx(el(drop_s), abs=1e-12)
    assert r["rank_2"] == pytest.approx(el(film_s[-1]), abs=1e-12)
    assert r["rank_3"] == pytest.approx(el(film_s[-2]), abs=1e-12)
    # the film's tip has one neighbour, the rest of the film two
    assert r["neighbours_1"] == pytest.approx(el(film_s[-1]), abs=1e-12)
    assert r["neighbours_2"] == pytest.approx(el(film_s[-2]), abs=1e-12)
    # the body's last column has 3 or more (its middle particle: 2 in the column, 3 behind;
    # the film's first particle only 2: the body's bottom one and the next in the film)
    assert r["neighbours_3"] == pytest.approx(el(last_column), abs=1e-12)
    # 6 or more only inside the body (the last column's: 5 at most); the middle of the column
    # before the last has 2 + 3 + 3
    assert r["neighbours_6"] == pytest.approx(el(last_column - 1.05 * DP), abs=1e-12)


def film_layout(base: float) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """From s = base: two layers (2 dp deep) for 0.4 m, then one layer (1 dp) for 0.2 m, with
    particles dp apart at the middle of dp cells; then one empty 2 dp bin, one more 2 dp bin of
    film, two empty bins and a deep patch."""
    s_a, s_b = base + 0.4, base + 0.6
    return {"deep": lattice(base, s_a - 1e-9, DP, 2), "film": lattice(s_a, s_b - 1e-9, DP, 1),
            "bridged": lattice(s_b + 2 * DP, s_b + 4 * DP - 1e-9, DP, 1),
            "cut": lattice(s_b + 8 * DP, s_b + 10 * DP - 1e-9, DP, 2)}


def test_depth_criteria_follow_the_film_and_bridge_one_dry_bin() -> None:
    """Bins of 2 dp hold exactly 4 particles in the deep part and 2 in the film. The front
    bridges the one empty bin after the film and stops at the two before the patch."""
    s0 = SLOPE.shoreline
    # the first bin edge at or beyond the shoreline: at most one empty bin before the water
    parts = film_layout(math.ceil(s0 / (2 * DP)) * 2 * DP)
    x, y = to_xy(*(np.concatenate(a) for a in zip(*parts.values(), strict=True)))
    r = runup_criteria(x, y, SLOPE, DP, ranks=(), neighbours=(), depths=(0.5, 1.0, 1.5, 2.0))
    el = SLOPE.elevation
    deep_end, bridged_end = parts["deep"][0].max(), parts["bridged"][0].max()
    assert r["depth_0.5"] == pytest.approx(el(bridged_end), abs=1e-12)
    assert r["depth_1"] == pytest.approx(el(bridged_end), abs=1e-12)
    assert r["depth_1.5"] == pytest.approx(el(deep_end), abs=1e-12)
    assert r["depth_2"] == pytest.approx(el(deep_end), abs=1e-12)


def test_depth_criteria_in_bins_of_one_spacing() -> None:
    """Bins of dp hold 2 particles in the deep part and 1 in the film: a 1 dp film needs 1 (the
    engine's runup_film_tip), 1.5 dp needs 2, so that front ends with the deep part."""
    parts = film_layout(math.ceil(SLOPE.shoreline / DP) * DP)
    x, y = to_xy(*(np.concatenate(a) for a in zip(*parts.values(), strict=True)))
    r = runup_criteria(x, y, SLOPE, DP, ranks=(), neighbours=(), depths=(1.0, 1.5), bin_width=DP)
    el = SLOPE.elevation
    # the film's end: the empty 2 dp after it are two empty dp bins
    assert r["depth_1"] == pytest.approx(el(parts["film"][0].max()), abs=1e-12)
    assert r["depth_1.5"] == pytest.approx(el(parts["deep"][0].max()), abs=1e-12)


def test_dry_slope_and_spray_give_zero() -> None:
    s0 = SLOPE.shoreline
    # water below the shoreline only, and one particle 5 dp above the slope (spray)
    s = np.array([s0 - 0.1, s0 - 0.05, s0 + 0.3])
    n = np.array([0.5, 0.5, 5.0]) * DP
    x, y = to_xy(s, n)
    r = runup_criteria(x, y, SLOPE, DP)
    assert set(r) == {"rank_1", "rank_3", "rank_5", "rank_10", "neighbours_1", "neighbours_3",
                      "neighbours_6", "depth_0.5", "depth_1", "linked_2",
                      f"linked_{DEFAULT_SUPPORT_DP:g}"}
    assert all(v == 0.0 for v in r.values())


def test_linked_front_follows_a_row_spread_thin_and_leaves_out_spray() -> None:
    """The tongue that shifting along the bed leaves (docs/validation.md §4.18): a body three
    layers deep, then a single row 2.5 dp apart (no particle of it has 3 neighbours within
    2 dp, and it leaves pairs of empty dp bins), then a clump 5 dp beyond the row (spray)."""
    s0 = SLOPE.shoreline
    body_s, body_n = lattice(s0, s0 + 0.2, DP, 3)
    row_s = body_s.max() + 2.5 * DP * np.arange(1, 31)
    spray_s = row_s[-1] + 5.0 * DP + np.arange(3) * DP
    s = np.concatenate([body_s, row_s, spray_s])
    n = np.concatenate([body_n, np.full(row_s.size + spray_s.size, 0.5 * DP)])
    r = runup_criteria(*to_xy(s, n), SLOPE, DP, ranks=(1,), neighbours=(3,), depths=(1.0,),
                       bin_width=DP, links=(2.0, 3.4))
    el = SLOPE.elevation
    assert r["linked_3.4"] == pytest.approx(el(row_s[-1]), abs=1e-12)
    assert r["linked_2"] == pytest.approx(el(body_s.max()), abs=1e-12)  # the row's gaps: 2.5 dp
    assert r["rank_1"] == pytest.approx(el(spray_s[-1]), abs=1e-12)
    assert r["neighbours_3"] <= el(body_s.max()) + 1e-12
    assert r["depth_1"] < el(body_s.max() + 3 * DP)


def test_linked_front_follows_a_chain_that_doubles_back() -> None:
    """C is within 3.4 dp of the body's end, B only of C (behind C along the slope, higher
    above it) and D only of B: a sweep up the slope meets B before C and stops at C."""
    s0 = SLOPE.shoreline
    body = s0 + 0.5 * DP + DP * np.arange(10)
    b = body[-1]
    s = np.concatenate([body, [b + 3.0 * DP, b + 2.0 * DP, b + 5.3 * DP]])
    n = np.concatenate([np.full(body.size, 0.5 * DP), [0.5 * DP, 3.4 * DP, 3.4 * DP]])
    r = runup_criteria(*to_xy(s, n), SLOPE, DP, ranks=(), neighbours=(), depths=(),
                       links=(3.4,))
    assert r["linked_3.4"] == pytest.approx(SLOPE.elevation(b + 5.3 * DP), abs=1e-12)


def test_linked_front_needs_water_at_the_shoreline() -> None:
    """Water stranded up the slope, none within a link of the shoreline: no linked front."""
    s = SLOPE.shoreline + 0.3 + DP * np.arange(10)
    r = runup_criteria(*to_xy(s, np.full(s.size, 0.5 * DP)), SLOPE, DP, ranks=(1,),
                       neighbours=(), depths=(), links=(3.4,))
    assert r["linked_3.4"] == 0.0
    assert r["rank_1"] > 0.0


def test_front_past_the_slope_end_counts_as_the_end() -> None:
    """On a truncated slope the wetted line cannot rise above the crest: a particle just past
    the end of the line (within the 2 dp the measure looks beyond it) gives the crest's height."""
    x, y = to_xy(np.array([SLOPE.length + 1.5 * DP]), np.array([0.5 * DP]))
    r = runup_criteria(x, y, SLOPE, DP, ranks=(1,), neighbours=(), depths=())
    assert r["rank_1"] == pytest.approx(SLOPE.end[1] - SLOPE.swl, abs=1e-12)


@pytest.mark.parametrize(("kwargs", "key"), [
    ({"dp": 0.0}, "dp"), ({"ranks": (0,)}, "ranks"), ({"neighbours": (0,)}, "neighbours"),
    ({"depths": (-1.0,)}, "depths"), ({"bin_width": 0.0}, "bin_width"),
    ({"links": (0.0,)}, "links"),
])
def test_bad_arguments_name_the_argument(kwargs: dict[str, Any], key: str) -> None:
    args: dict[str, Any] = {"dp": DP, **kwargs}
    with pytest.raises(ValueError, match=key):
        runup_criteria([0.5], [0.1], SLOPE, **args)


def test_bad_slope_is_refused() -> None:
    with pytest.raises(ValueError, match="slope"):
        Slope(start=(0.0, 0.0), end=(0.0, 0.0), swl=0.1)
    with pytest.raises(ValueError, match="slope"):
        Slope(start=(0.0, 0.3), end=(3.0, 0.0), swl=0.1)


def surge_case() -> dict[str, Any]:
    """A column of water collapsing into still water 8 cm deep, which then runs up a 1:3.33
    slope (a small case: about 1,000 fluid particles at 1 cm, 0.6 s)."""
    return {
        "case": {"name": "surge"},
        "fluid": {"region": [
            {"level": 0.08, "x": [-0.4, 0.5]},
            {"polygon": [[-0.4, 0.08], [-0.25, 0.08], [-0.25, 0.3], [-0.4, 0.3]]},
        ]},
        "resolution": {"dp": DP},
        "domain": {"x": [-0.45, 1.05], "y": [-0.05, 0.5]},
        "wall": [{"name": "beach", "points": [[-0.4, 0.45], [-0.4, 0.0], [0.0, 0.0],
                                              [1.0, 0.3]]}],
        "measure": {"runup": {"slope": [[0.0, 0.0], [1.0, 0.3]]}},
        "run": {"end_time": 0.6, "output_interval": 0.02, "threads": 1},
    }


@pytest.fixture(scope="module")
def surge(tmp_path_factory: pytest.TempPathFactory) -> overtop.Run:
    path: Path = tmp_path_factory.mktemp("surge") / "surge.h5"
    run = overtop.simulate(surge_case(), output=path)
    assert run.complete
    return run


def test_engine_criteria_are_reproduced_at_every_snapshot(surge: overtop.Run) -> None:
    slope = slope_of(surge)
    dp = float(surge.attrs["dp"])
    film = float(surge.attrs["runup_film_thickness"])
    link = float(surge.attrs["kernel_support"]) / dp
    t = surge.series["time"]
    climbed = 0
    for i in range(surge.n_snapshots):
        snap = surge.snapshot(i)
        row = np.flatnonzero(t == snap.time)
        assert row.size == 1, f"no series sample at the snapshot time {snap.time}"
        j = int(row[0])
        fluid = snap.type == 0
        r = runup_criteria(snap.x[fluid], snap.y[fluid], slope, dp, ranks=(1,),
                           neighbours=(3, 6), depths=(film / dp,), bin_width=dp,
                           links=(link,))
        assert r["rank_1"] == surge.series["runup_highest_particle"][j]
        assert r["neighbours_3"] == surge.series["runup"][j]
        assert r["neighbours_6"] == surge.series["runup_strict"][j]
        assert r[f"depth_{film / dp:g}"] == surge.series["runup_film_tip"][j]
        assert r[f"linked_{link:g}"] == surge.series["runup_linked"][j]
        climbed += r["neighbours_3"] > 2 * dp
    assert climbed >= 5  # the surge did run up the slope in several snapshots


def test_sensitivity_orders_the_criteria(surge: overtop.Run) -> None:
    r = runup_sensitivity(surge)
    assert r["snapshots"] == surge.n_snapshots
    # further-ahead ranks and fewer neighbours can only reach as far or further
    assert r["rank_1"] >= r["rank_3"] >= r["rank_5"] >= r["rank_10"] > 0.0
    assert r["rank_1"] >= r["neighbours_1"] >= r["neighbours_3"] >= r["neighbours_6"] > 0.0
    assert r["depth_0.5"] >= r["depth_1"] > 0.0
    # a longer link can only join as much as a shorter one, or more
    support = float(surge.attrs["kernel_support"]) / float(surge.attrs["dp"])
    assert r[f"linked_{support:g}"] >= r["linked_2"] > 0.0
    # the engine samples its series more often than the snapshots: it sees at least as high
    assert r["runup_series"] >= r["neighbours_3"]


def test_run_without_a_runup_slope_is_refused(tmp_path: Path) -> None:
    case = surge_case()
    del case["measure"]
    case["run"].update(end_time=0.01, output_interval=0.01)
    run = overtop.simulate(case, output=tmp_path / "no_slope.h5")
    with pytest.raises(ValueError, match=r"measure\.runup\.slope"):
        slope_of(run)


def test_command_prints_every_criterion(surge: overtop.Run,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    from overtop.cli import main

    assert main(["runup", str(surge.path), "--json", "--ranks", "2", "--depths", "1.5",
                 "--links", "3"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out["runup_m"]) == {"rank_2", "neighbours_1", "neighbours_3", "neighbours_6",
                                   "depth_1.5", "linked_3", "snapshots", "runup_series"}
    assert out["runup_m"] == runup_sensitivity(surge, ranks=(2,), depths=(1.5,), links=(3.0,))
    assert main(["runup", str(surge.path), "--neighbours", "3,a"]) == 1
    assert "--neighbours: comma-separated integers expected" in capsys.readouterr().err

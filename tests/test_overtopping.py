"""The overtopping measure's sink (measure.overtopping.sink_below, docs/case_reference.md).

A water column on a ledge collapses and pours over the ledge's edge down a vertical face. Water
that has passed the control section and fallen below the crest is retired into the sink, so
the overtopped volume is exactly the water in the sink plus the water beyond the section, and
no water creeps round the foot of the face into the dry space under the ledge (without the sink
it does: a film on the face slips round its foot).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import overtop
import pytest

DP = 0.01  # m
X_C = 0.3  # m, the ledge's edge and the control section
CREST = 0.2  # m, the ledge's elevation


def ledge(sink: bool) -> dict[str, Any]:
    """A 0.15 m x 0.15 m column on a ledge 0.3 m long, its edge a face down to 2 dp below the
    domain's floor level plus 2 dp (the template's truncated beach in miniature)."""
    over: dict[str, Any] = {"x": X_C}
    if sink:
        over["sink_below"] = CREST
    return {
        "case": {"name": "ledge"},
        "fluid": {"region": [{"level": CREST + 0.15, "x": [0.0, 0.15]}]},
        "resolution": {"dp": DP},
        "domain": {"x": [-0.05, X_C + 4 * DP], "y": [-4 * DP, 0.6]},
        "wall": [{"name": "ledge",
                  "points": [[0.0, 0.5], [0.0, CREST], [X_C, CREST], [X_C, -2 * DP]]}],
        "measure": {"overtopping": over},
        "numerics": {"boundary": "mdbc"},
        "run": {"end_time": 1.5, "output_interval": 0.05, "threads": 1},
    }


def under_the_ledge(run: overtop.Run) -> int:
    """Most fluid particles seen at once in the dry space under the ledge: more than half a
    spacing behind the face and below the ledge's three rows of wall particles."""
    most = 0
    for k in range(run.n_snapshots):
        s = run.snapshot(k)
        inside = (s.type == 0) & (s.x < X_C - 0.5 * DP) & (s.y < CREST - 3 * DP)
        most = max(most, int(np.count_nonzero(inside)))
    return most


@pytest.mark.parametrize("sink", [True, False])
def test_sink_keeps_the_overtopped_water_and_the_space_under_the_ledge_dry(
        tmp_path: Path, sink: bool) -> None:
    run = overtop.simulate(ledge(sink), output=tmp_path / "ledge.h5")
    assert run.complete
    gone = run.retired
    last = run.snapshot(run.n_snapshots - 1)
    beyond = int(np.count_nonzero((last.type == 0) & (last.x >= X_C)))
    volume = run.series["overtopping_volume"][-1] / DP**2  # particles
    if sink:
        # Everything retired fell into the sink or flew out beyond it (none left through the
        # floor under the ledge).
        x_max = ledge(sink)["domain"]["x"][1]
        assert np.all(gone["x"] >= X_C - 0.5 * DP)
        assert np.all((gone["y"] < CREST) | (gone["x"] > x_max))
        # /retired/reason: 1 the sink, 0 out of the domain; none excluded (2)
        in_domain = gone["x"] <= x_max
        assert np.all(gone["reason"][in_domain] == 1) and np.all(gone["reason"][~in_domain] == 0)
        assert run.attrs["n_excluded"] == 0
        assert volume == pytest.approx(len(gone["x"]) + beyond, abs=1e-6)
        assert len(gone["x"]) > 100  # most of the 225-particle column went over
        assert under_the_ledge(run) == 0
    else:
        # The failure the sink removes: a film creeps round the face's foot under the ledge.
        assert under_the_ledge(run) > 0


def test_sink_level_outside_the_domain_is_refused() -> None:
    case = ledge(True)
    case["measure"]["overtopping"]["sink_below"] = -1.0
    with pytest.raises(overtop.CaseError, match=r"measure\.overtopping\.sink_below"):
        overtop.simulate(case)

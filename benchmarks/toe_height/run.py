#!/usr/bin/env python3
"""Where the wave's height at the toe comes from: a Baldock et al. (2012) template case with its
slope replaced by a flat bed, so that the crest height along the flume shows what the wave does
by itself (propagation, re-adjustment of the initial shape) and what the slope adds.

The case is overtop.validation.baldock2012's template for the run-up row (d, H) at spacing dp,
unchanged but for the bed: flat to x = 3 m (the toe would be at x = 0), with gauges at the initial
crest, half-way to the toe, at x = 0 and at x = 0.9 m. The largest elevation at each gauge is
appended to results.md beside this script, with the commit, the machine and its load average.
Compare the x = 0 column with the `H_toe` of the same row on the beach (the campaign's table).

    python3 benchmarks/toe_height/run.py --depth 0.21 --height 0.029 --dp 0.014
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
import provenance  # noqa: E402  (benchmarks/provenance.py)

FLAT_END = 3.0  # m: where the flat bed ends (the toe is at x = 0)
GAUGE_BEYOND = 0.9  # m: a gauge past the toe's x


def flat_bed_case(depth: float, height: float, dp: float, threads: int,
                  theory: str | None = None) -> dict[str, Any]:
    """The template case of run-up row (depth, height) with a flat bed instead of the slope;
    ``theory`` replaces the template's wave.theory when given."""
    from overtop.validation.baldock2012 import build_cases, find_row
    from overtop.waves import celerity

    row = find_row("runup", depth, height)
    if row is None:
        raise SystemExit(f"--depth {depth} --height {height}: not a row of baldock2012_runup.csv")
    (c,) = build_cases([row], dp, threads=threads)
    end_wall, bed_start = c["wall"][0]["points"][:2]
    c["wall"][0]["points"] = [end_wall, bed_start, [FLAT_END, 0.0], [FLAT_END, end_wall[1]]]
    c["fluid"]["region"][0]["x"] = [bed_start[0], FLAT_END]
    c["domain"]["x"] = [c["domain"]["x"][0], FLAT_END + 4 * dp]
    c["domain"]["y"] = [c["domain"]["y"][0], depth + 3 * height + 4 * dp]
    c["measure"].pop("runup")  # no slope to measure on
    if theory is not None:
        c["wave"]["theory"] = theory
    c["measure"]["gauges"] = [*c["measure"]["gauges"], GAUGE_BEYOND]
    # until the crest has passed the last gauge
    c["run"]["end_time"] = round((abs(c["wave"]["crest_x"]) + GAUGE_BEYOND + 0.3)
                                 / celerity(height, depth), 3)
    c["run"]["output_interval"] = c["run"]["end_time"]
    c["case"]["name"] = f"flat_bed_d{depth:g}_H{height:g}"
    return c


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--depth", type=float, required=True, help="still-water depth d, m")
    ap.add_argument("--height", type=float, required=True, help="wave height H, m")
    ap.add_argument("--dp", type=float, default=0.014, help="particle spacing, m")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--theory", choices=("rayleigh", "boussinesq", "exact"),
                    help="wave.theory instead of the template's")
    a = ap.parse_args()
    import overtop

    case = flat_bed_case(a.depth, a.height, a.dp, a.threads, a.theory)
    load = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as tmp:
        run = overtop.simulate(case, output=Path(tmp) / "flat.h5")
        crest = np.nanmax(run.series["gauge_eta"], axis=0)
    gauges = case["measure"]["gauges"]
    lines = [
        f"\n## d = {a.depth:g} m, H = {a.height:g} m, dp = {a.dp:g} m, wave.theory "
        f"{case['wave']['theory']} — {provenance.commit()}\n",
        f"- machine: {provenance.machine()}; load average {load:.2f}; status: {run.status}",
        "",
        "| gauge x (m) | " + " | ".join(f"{x:.3f}" for x in gauges) + " |",
        "|---|" + "---|" * len(gauges),
        "| largest elevation (m) | " + " | ".join(f"{e:.4f}" for e in crest) + " |",
        "| against H | " + " | ".join(f"{100 * (e / a.height - 1):+.1f} %" for e in crest) + " |",
    ]
    provenance.append(HERE / "results.md", "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()

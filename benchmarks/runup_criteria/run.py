#!/usr/bin/env python3
"""How the Baldock et al. (2012) run-up depends on the criterion for the front.

Runs the template's run-up rows at spacing --dp with snapshots every --interval s, then takes
every criterion of overtop.analysis.runup (the k-th furthest particle, the furthest with n fluid
neighbours, the end of a film f dp deep) on each run's snapshots. Appends to results.md beside
this script: R/d per row and criterion, and per criterion the mean and largest |error| against
the laboratory and the bias, with the commit and the machine. Runs that finished are kept in
--out and read back when the script is run again.

    python3 benchmarks/runup_criteria/run.py --dp 0.014 --jobs 2 --out runs/runup_criteria

The template, its physics and the engine's own run-up series are as in the validation
campaign (docs/validation.md §4); only the snapshots are more frequent. Writing a snapshot
re-bins the particles, which changes the rounding, so these runs are another draw of the same
rows (single runs of a run-up tip spread by about 10 points: docs/validation.md §4.2, §4.8).
"""

from __future__ import annotations

import argparse
import os
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
import provenance  # noqa: E402  (benchmarks/provenance.py)

RANKS = (1, 3, 5, 10)
NEIGHBOURS = (1, 3, 6)
DEPTHS = (0.5, 1.0)


def _run(case: dict[str, Any], path: str) -> str:
    import overtop

    if Path(path).is_file() and overtop.Run(path).complete:
        return path
    overtop.simulate(case, output=path, overwrite=True, threads=1)
    return path


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dp", type=float, default=0.014, help="particle spacing, m")
    ap.add_argument("--interval", type=float, default=0.025, help="time between snapshots, s")
    ap.add_argument("--jobs", type=int, default=2, help="cases run at once (1 thread each)")
    ap.add_argument("--out", default="runs/runup_criteria", help="folder for the runs")
    ap.add_argument("--note", default="", help="what this block is, for results.md")
    a = ap.parse_args()
    import overtop
    from overtop.analysis import runup_sensitivity
    from overtop.validation.baldock2012 import build_cases, load_rows

    rows = load_rows("runup")
    cases = build_cases(rows, a.dp, threads=1)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for c in cases:
        c["run"]["output_interval"] = a.interval
        paths.append(str(out / f"{c['case']['name']}.h5"))
    load = os.getloadavg()[0]
    with ProcessPoolExecutor(max_workers=a.jobs) as pool:
        list(pool.map(_run, cases, paths))

    names: list[str] = []
    table: list[tuple[Any, dict[str, float], float]] = []
    for row, path in zip(rows, paths, strict=True):
        run = overtop.Run(path)
        r = runup_sensitivity(run, ranks=RANKS, neighbours=NEIGHBOURS, depths=DEPTHS)
        r.pop("snapshots")
        names = list(r)
        table.append((row, {k: v / row.d for k, v in r.items()}, float(run.attrs["wall_time"])))
    err = {k: np.array([100.0 * (rd[k] / row.lab - 1.0) for row, rd, _ in table]) for k in names}
    lines = [
        f"\n## dp = {a.dp:g} m, snapshots every {a.interval:g} s — {provenance.commit()}"
        f" (engine {overtop.__engine_hash__})\n",
        f"- machine: {provenance.machine()}; load average {load:.2f} at the start"
        + (f"; {a.note}" if a.note else ""),
        "- R/d per row (error against the laboratory); `runup_series` is the engine's default"
        " criterion (neighbours_3) at every series sample",
        "",
        "| d (m) | H (m) | lab R/d | " + " | ".join(names) + " | wall (s) |",
        "|---|---|---|" + "---|" * len(names) + "---|",
    ]
    for i, (row, rd, wall) in enumerate(table):
        cells = " | ".join(f"{rd[k]:.3f} ({err[k][i]:+.1f} %)" for k in names)
        lines.append(f"| {row.d:g} | {row.H:g} | {row.lab:.3f} | {cells} | {wall:.0f} |")
    for label, f in (("mean \\|error\\|", lambda e: np.mean(np.abs(e))),
                     ("max \\|error\\|", lambda e: np.max(np.abs(e))),
                     ("bias", np.mean)):
        lines.append(f"| {label} | | | " + " | ".join(f"{f(err[k]):.1f} %" for k in names)
                     + " | |")
    provenance.append(HERE / "results.md", "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()

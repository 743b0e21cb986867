#!/usr/bin/env python3
"""What modelling only what the scene requires buys: the template's solitary wave set in the
domain a wave length ahead of the toe, against a piston paddle at the end of the laboratory's
10.5 m flat flume (Baldock et al. 2012) with its input height calibrated so that the crest at
the toe gauge is the requested H, as the laboratory defines it.

Both scenes are overtop.scenes.solitary_beach with the same beach, spacing and physics; only the
generation differs. For each, the wall time (the paddle's includes its calibration runs), the
particle count, the crest height at the toe and the run-up R/d (against the laboratory row when
the wave is one of baldock2012_runup.csv's) are appended to results.md beside this script, with
the commit, the machine and its load average.

    python3 benchmarks/flume_length/run.py --depth 0.26 --height 0.083 --dp 0.026
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
import provenance  # noqa: E402  (benchmarks/provenance.py)

TAN_BETA = 0.1074  # Baldock et al. (2012): 1:9.31


def lab_runup(depth: float, height: float) -> float | None:
    """R/d of the laboratory row with this d and H, if there is one."""
    from overtop.validation.baldock2012 import find_row

    row = find_row("runup", depth, height)
    return None if row is None else row.lab


def timed_run(case: dict[str, Any], path: Path) -> tuple[Any, float]:
    import overtop

    t0 = time.perf_counter()
    run = overtop.simulate(case, output=path, overwrite=True)
    return run, time.perf_counter() - t0


def measure(depth: float, height: float, dp: float, flat_length: float, threads: int,
            work: Path) -> list[dict[str, Any]]:
    import overtop
    from overtop.scenes import solitary_beach
    from overtop.waves import calibrate_height, gauge_crest

    rows = []
    common = dict(depth=depth, height=height, tan_beta=TAN_BETA, resolution=dp, threads=threads)
    ic = solitary_beach(**common)
    run, wall = timed_run(ic, work / "initial_condition.h5")
    rows.append(dict(method="initial condition", flat_m=abs(ic["fluid"]["region"][0]["x"][0]),
                     n=overtop.describe(ic)["n_particles"], wall=wall, calibration_runs=0,
                     H_toe=gauge_crest(run, 0.0).height, R_over_d=run.runup_max / depth,
                     status=run.status))

    piston = solitary_beach(**common, generation="piston", flat_length=flat_length)
    t0 = time.perf_counter()
    cal = calibrate_height(piston, gauge_x=0.0, target=height, tol=0.02, threads=threads)
    cal_wall = time.perf_counter() - t0
    run, wall = timed_run(cal.case, work / "piston.h5")
    rows.append(dict(method=f"piston, calibrated at the toe (input H {cal.height:.4f} m)",
                     flat_m=flat_length, n=overtop.describe(piston)["n_particles"],
                     wall=wall + cal_wall, calibration_runs=len(cal.steps),
                     H_toe=gauge_crest(run, 0.0).height, R_over_d=run.runup_max / depth,
                     status=run.status))
    return rows


def record(rows: list[dict[str, Any]], depth: float, height: float, dp: float, threads: int,
           load: float) -> str:
    lab = lab_runup(depth, height)
    lines = [
        f"\n## d = {depth:g} m, H = {height:g} m, dp = {dp:g} m, {threads} thread(s) — "
        f"{provenance.commit()}",
        "",
        f"- machine: {provenance.machine()}; load average {load:.2f} before, "
        f"{os.getloadavg()[0]:.2f} after",
        f"- laboratory R/d: {lab:.3f}" if lab is not None else "- no laboratory row",
        "",
        "| generation | flat flume (m) | particles | runs | wall (s) | H at toe (m) | R/d | "
        "error |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        err = f"{100 * (r['R_over_d'] - lab) / lab:+.1f} %" if lab else "-"
        lines.append(f"| {r['method']} | {r['flat_m']:.2f} | {r['n']} | "
                     f"{1 + r['calibration_runs']} | {r['wall']:.0f} | {r['H_toe']:.4f} | "
                     f"{r['R_over_d']:.3f} | {err} |")
    lines.append("")
    ratio = rows[1]["wall"] / rows[0]["wall"]
    lines.append(f"- time ratio paddle / initial condition: {ratio:.1f}")
    return "\n".join(lines) + "\n"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--depth", type=float, default=0.26)
    p.add_argument("--height", type=float, default=0.083)
    p.add_argument("--dp", type=float, default=0.026)
    p.add_argument("--flat-length", type=float, default=10.5)
    p.add_argument("-t", "--threads", type=int, default=1)
    args = p.parse_args()
    load = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="flume_length_") as tmp:
        rows = measure(args.depth, args.height, args.dp, args.flat_length, args.threads, Path(tmp))
    text = record(rows, args.depth, args.height, args.dp, args.threads, load)
    results = HERE / "results.md"
    if not results.exists():
        results.write_text("# Directly initialised wave vs a paddle in the laboratory flume\n\n"
                           "Appended by `python3 benchmarks/flume_length/run.py` (see its "
                           "docstring).\n")
    with results.open("a") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()

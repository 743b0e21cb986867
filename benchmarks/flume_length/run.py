#!/usr/bin/env python3
"""What modelling only what the scene requires buys: the template's solitary wave set in the
domain a wave length ahead of the toe, against a piston paddle at the end of the laboratory's
10.5 m flat flume (Baldock et al. 2012) with its input height calibrated so that the crest at
the toe gauge is the requested H, as the laboratory defines it.

With ``--freeboard Z`` the beach is truncated at a crest Z above still water and the overtopped
volume V (L/m) is measured, against the laboratory row of baldock2012_overtopping.csv; without it,
the run-up R/d against baldock2012_runup.csv. Both scenes also report the wave's volume per metre
above still water at the toe gauge, c * integral of eta dt over the crest's passage (eta > 0),
against that of the exact solitary wave of the gauge's crest height: the paddle's wave has
crossed the laboratory's 10.5 m of flat bed, so this says which wave the laboratory's toe saw.

Both scenes are overtop.scenes.solitary_beach with the same beach, spacing and physics; only the
generation differs. For each, the wall time (the paddle's includes its calibration runs), the
particle count, the crest height at the toe and the run-up R/d (against the laboratory row when
the wave is one of baldock2012_runup.csv's) are appended to results.md beside this script, with
the commit, the machine and its load average.

    python3 benchmarks/flume_length/run.py --depth 0.26 --height 0.083 --dp 0.026
    python3 benchmarks/flume_length/run.py --depth 0.26 --height 0.155 --freeboard 0.091 \
        --dp 0.014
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


def lab_value(depth: float, height: float, freeboard: float | None) -> float | None:
    """The laboratory's R/d (no freeboard) or V in L/m (that freeboard) for this d and H."""
    from overtop.validation.baldock2012 import find_row

    row = find_row("runup" if freeboard is None else "overtopping", depth, height, freeboard)
    return None if row is None else row.lab


def toe_wave_volume(run: Any, depth: float, gauge_x: float = 0.0) -> tuple[float, float]:
    """The wave's volume per metre above still water at the gauge (m2): c times the integral
    of eta over the contiguous positive record around the crest, with c = sqrt(g (d + H)) of
    the gauge's crest H; and the exact solitary wave's volume for that H (Clamond & Dutykh 2013,
    overtop.waves.ExactSolitaryWave)."""
    import numpy as np
    from overtop.waves import ExactSolitaryWave, gauge_crest
    from overtop.waves.calibrate import _gauge_record

    t, eta = _gauge_record(run, gauge_x)
    eta = np.where(np.isfinite(eta), eta, 0.0)
    j = int(np.argmax(eta))
    lo = j - int(np.argmax(eta[j::-1] <= 0.0)) if (eta[: j + 1] <= 0).any() else 0
    hi = j + int(np.argmax(eta[j:] <= 0.0)) if (eta[j:] <= 0).any() else eta.size - 1
    height = gauge_crest(run, gauge_x).height
    c = (9.81 * (depth + height)) ** 0.5
    volume = c * float(np.trapezoid(eta[lo:hi + 1], t[lo:hi + 1]))
    return volume, ExactSolitaryWave(height, depth).volume


def timed_run(case: dict[str, Any], path: Path) -> tuple[Any, float]:
    import overtop

    t0 = time.perf_counter()
    run = overtop.simulate(case, output=path, overwrite=True)
    return run, time.perf_counter() - t0


def result(run: Any, depth: float, freeboard: float | None) -> float:
    """R/d, or V in L/m over the crest."""
    return run.runup_max / depth if freeboard is None else run.overtopping_volume


def measure(depth: float, height: float, dp: float, flat_length: float, threads: int,
            work: Path, freeboard: float | None = None,
            theory: str | None = None, tol: float = 0.02) -> list[dict[str, Any]]:
    import overtop
    from overtop.scenes import solitary_beach
    from overtop.waves import calibrate_height, gauge_crest

    rows = []
    common = dict(depth=depth, height=height, tan_beta=TAN_BETA, resolution=dp, threads=threads,
                  freeboard=freeboard)
    ic = solitary_beach(**common, theory=theory)
    run, wall = timed_run(ic, work / "initial_condition.h5")
    rows.append(dict(method=f"initial condition ({ic['wave']['theory']})",
                     flat_m=abs(ic["fluid"]["region"][0]["x"][0]),
                     n=overtop.describe(ic)["n_particles"], wall=wall, calibration_runs=0,
                     H_toe=gauge_crest(run, 0.0).height, value=result(run, depth, freeboard),
                     volumes=toe_wave_volume(run, depth), status=run.status))

    piston = solitary_beach(**common, generation="piston", flat_length=flat_length)
    t0 = time.perf_counter()
    cal = calibrate_height(piston, gauge_x=0.0, target=height, tol=tol, threads=threads)
    cal_wall = time.perf_counter() - t0
    run, wall = timed_run(cal.case, work / "piston.h5")
    rows.append(dict(method=f"piston, calibrated at the toe (input H {cal.height:.4f} m)",
                     flat_m=flat_length, n=overtop.describe(piston)["n_particles"],
                     wall=wall + cal_wall, calibration_runs=len(cal.steps),
                     H_toe=gauge_crest(run, 0.0).height, value=result(run, depth, freeboard),
                     volumes=toe_wave_volume(run, depth), status=run.status))
    return rows


def record(rows: list[dict[str, Any]], depth: float, height: float, dp: float, threads: int,
           load: float, freeboard: float | None = None) -> str:
    lab = lab_value(depth, height, freeboard)
    what = "R/d" if freeboard is None else "V (L/m)"
    zt = "" if freeboard is None else f", Z = {freeboard:g} m"
    lines = [
        f"\n## d = {depth:g} m, H = {height:g} m{zt}, dp = {dp:g} m, {threads} thread(s) — "
        f"{provenance.commit()}",
        "",
        f"- machine: {provenance.machine()}; load average {load:.2f} before, "
        f"{os.getloadavg()[0]:.2f} after",
        f"- laboratory {what}: {lab:.3f}" if lab is not None else "- no laboratory row",
        "- wave volume at the toe: c * integral of eta dt at the toe gauge, and the exact "
        "solitary wave's of the gauge's crest height (L/m)",
        "",
        f"| generation | flat flume (m) | particles | runs | wall (s) | H at toe (m) | "
        f"wave volume at toe | exact wave's | {what} | error |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        err = f"{100 * (r['value'] - lab) / lab:+.1f} %" if lab else "-"
        vol, exact = (1e3 * v for v in r["volumes"])
        lines.append(f"| {r['method']} | {r['flat_m']:.2f} | {r['n']} | "
                     f"{1 + r['calibration_runs']} | {r['wall']:.0f} | {r['H_toe']:.4f} | "
                     f"{vol:.1f} | {exact:.1f} | {r['value']:.3f} | {err} |")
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
    p.add_argument("--freeboard", type=float, default=None,
                   help="crest Z above still water (m): measure overtopping instead of run-up")
    p.add_argument("--theory", default=None,
                   help="wave.theory of the wave set in the domain (default: the template's)")
    p.add_argument("--tol", type=float, default=0.02,
                   help="calibrate the paddle until |H_toe / H - 1| < TOL (default 0.02)")
    p.add_argument("-t", "--threads", type=int, default=1)
    p.add_argument("--keep", type=Path, default=None,
                   help="keep the runs' HDF5 files in this folder (default: a temporary one)")
    args = p.parse_args()
    load = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="flume_length_") as tmp:
        work = Path(tmp) if args.keep is None else args.keep
        work.mkdir(parents=True, exist_ok=True)
        rows = measure(args.depth, args.height, args.dp, args.flat_length, args.threads, work,
                       args.freeboard, args.theory, args.tol)
    text = record(rows, args.depth, args.height, args.dp, args.threads, load, args.freeboard)
    results = HERE / "results.md"
    if not results.exists():
        results.write_text("# Directly initialised wave vs a paddle in the laboratory flume\n\n"
                           "Appended by `python3 benchmarks/flume_length/run.py` (see its "
                           "docstring).\n")
    provenance.append(results, text)


if __name__ == "__main__":
    main()

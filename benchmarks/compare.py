#!/usr/bin/env python3
"""Runs one case with two overtop-run programs and compares the results, to check that an
optimisation leaves the physics unchanged: every /series column and the last snapshot (matched
by particle id), bitwise or within a stated tolerance.

    python3 benchmarks/compare.py BEFORE_EXE AFTER_EXE [CASE.toml] [--threads 1] [--end-time T]

Prints, per quantity, whether the two are bitwise equal and otherwise the largest difference
relative to the quantity's scale (max |a - b| / max |a|). Exit status 0 if every relative
difference is at most --rtol (default 0: bitwise), 1 otherwise.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np

ROOT = Path(__file__).resolve().parent.parent


def run(exe: str, case: Path, out: Path, threads: int, end_time: float | None) -> None:
    cmd = [exe, str(case), "-o", str(out), "--overwrite", "-q", "--threads", str(threads)]
    if end_time:
        cmd += ["--end-time", repr(end_time)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def load(path: Path) -> dict[str, np.ndarray]:
    d: dict[str, np.ndarray] = {}
    with h5py.File(path, "r") as f:
        for k in f["series"]:
            d[f"series/{k}"] = f["series"][k][:]
        last = sorted(f["snapshots"])[-1]
        g = f["snapshots"][last]
        order = np.argsort(g["id"][:])
        for k in ("x", "y", "u", "v", "rho", "p"):
            d[f"snapshot/{k}"] = g[k][:][order]
        d["steps"] = np.array([f.attrs["steps"]])
    return d


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("before")
    ap.add_argument("after")
    default_case = ROOT / "cases/validation/dam_break_martin_moyce.toml"
    ap.add_argument("case", nargs="?", default=str(default_case))
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--threads-after", type=int, help="threads for AFTER (default --threads)")
    ap.add_argument("--end-time", type=float)
    ap.add_argument("--rtol", type=float, default=0.0)
    a = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        ra, rb = Path(tmp) / "a.h5", Path(tmp) / "b.h5"
        run(a.before, Path(a.case), ra, a.threads, a.end_time)
        run(a.after, Path(a.case), rb, a.threads_after or a.threads, a.end_time)
        A, B = load(ra), load(rb)
    worst = 0.0
    for k in A:
        if k not in B or A[k].shape != B[k].shape:
            print(f"{k:32s} shapes differ: {A[k].shape} vs {B.get(k, np.array([])).shape}")
            worst = np.inf
            continue
        a_, b_ = A[k].astype(float), B[k].astype(float)
        both_nan = np.isnan(a_) & np.isnan(b_)
        if np.array_equal(A[k], B[k], equal_nan=True):
            print(f"{k:32s} bitwise equal")
            continue
        diff = np.where(both_nan, 0.0, np.abs(a_ - b_))
        scale = np.nanmax(np.abs(a_)) or 1.0
        rel = float(np.nanmax(diff) / scale) if np.isfinite(diff).all() else np.inf
        worst = max(worst, rel)
        print(f"{k:32s} max |diff| {np.nanmax(diff):.3e}  relative {rel:.3e}")
    print(f"largest relative difference: {worst:.3e} (tolerance {a.rtol:g})")
    return 0 if worst <= a.rtol else 1


if __name__ == "__main__":
    sys.exit(main())

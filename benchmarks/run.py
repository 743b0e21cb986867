#!/usr/bin/env python3
"""Engine benchmark: µs per particle-step, neighbours per particle, phase split, peak memory.

One command runs the suite and prints a table; --record appends it to benchmarks/RESULTS.md with
the commit, CPU model, compiler, build flags and the load average (the numbers are wall-clock
medians of --repeats runs, so a loaded machine shows up as spread; say so when recording).

    python3 benchmarks/run.py                      # default suite (a few minutes on 2 cores)
    python3 benchmarks/run.py --quick              # dam break and beach at ~25k, 1 and 2 threads
    python3 benchmarks/run.py --scaling            # beach at 10k ... 2M particles, 2 threads
    python3 benchmarks/run.py --phases             # time split by phase (perf, or callgrind)
    python3 benchmarks/run.py --exe /tmp/build-perf/cpp/overtop-run --record --note "..."

Each case is generated (benchmarks/scenes.py) and run with the compiled program overtop-run for
about --steps time steps from t = 0 (end_time = steps * dt_initial; variable dt may take a few
more). The time is the run's own wall_time attribute (the time loop, its measures and the two
snapshots; not the scene set-up), divided by steps * particles. Peak memory is the child's
maximum resident set (getrusage), which includes the program and its libraries (~10 MB).
"""

from __future__ import annotations

import argparse
import datetime as _dt
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import h5py
import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))
import scenes  # noqa: E402

# ---------------------------------------------------------------------------------- one run


@dataclass
class Result:
    scene: str
    n: int
    threads: int
    steps: int
    us: float  # median µs per particle-step
    us_min: float
    us_max: float
    neighbours: float  # j != i within the support, per particle (final state)
    peak_mb: float
    bytes_per_particle: float


def dt_initial(case: dict) -> float:
    import overtop

    return float(overtop.describe(case)["dt_initial"])


def run_once(exe: str, toml: Path, out: Path, threads: int, end_time: float) -> tuple[dict, int]:
    """Runs overtop-run; returns the output file's attributes and the peak RSS (bytes)."""
    cmd = [exe, str(toml), "-o", str(out), "--overwrite", "-q", "--threads", str(threads),
           "--end-time", repr(end_time)]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    err = proc.stderr.read().decode() if proc.stderr else ""
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({proc.returncode}):\n{err}")
    with h5py.File(out, "r") as f:
        attrs = {k: f.attrs[k] for k in ("wall_time", "steps", "n_particles", "kernel_support")}
    return attrs, int(usage.ru_maxrss) * 1024


def neighbours_per_particle(h5: Path) -> float:
    """Mean number of j != i within the kernel support, from the last snapshot."""
    from scipy.spatial import cKDTree

    with h5py.File(h5, "r") as f:
        last = sorted(f["snapshots"])[-1]
        x, y = f["snapshots"][last]["x"][:], f["snapshots"][last]["y"][:]
        support = float(f.attrs["kernel_support"])
    tree = cKDTree(np.column_stack([x, y]))
    pairs = tree.query_pairs(support, output_type="ndarray")
    return 2.0 * len(pairs) / len(x)


def bench(exe: str, scene: str, n: int, threads: int, steps: int, repeats: int,
          work: Path) -> Result:
    case = scenes.SCENES[scene](n)
    toml = work / f"{scene}_{n}.toml"
    toml.write_text(scenes.to_toml(case))
    end = steps * dt_initial(case)
    out = work / f"{scene}_{n}_{threads}.h5"
    us, peak = [], 0
    for _ in range(repeats):
        attrs, rss = run_once(exe, toml, out, threads, end)
        particle_steps = int(attrs["steps"]) * int(attrs["n_particles"])
        us.append(1e6 * float(attrs["wall_time"]) / particle_steps)
        peak = max(peak, rss)
    nb = neighbours_per_particle(out)
    npart = int(attrs["n_particles"])
    return Result(scene, npart, threads, int(attrs["steps"]), statistics.median(us), min(us),
                  max(us), nb, peak / 2**20, peak / npart)


# ---------------------------------------------------------------------------------- phases

# perf symbol (or DSO) patterns -> phase, first match wins.
PHASES = [
    ("neighbour search", r"CellList|Particles::permute|sort_and_bin|NeighbourList|build_list|"
                         r"bin_and_sort"),
    ("interactions", r"pair_loop|Interaction::|interact"),
    ("equation of state", r"equation_of_state|powf|__ieee754_pow|TaitEOS"),
    ("integration", r"Symplectic|Verlet|update_density|save_start|time_step|Integrator"),
    ("measures and checks", r"measures::|record_series|retire_and_check|crossing_volume|"
                            r"surface_at|runup"),
    ("output", r"Hdf5Writer|H5|xdmf|write_snapshot|libhdf5|libz|libsz|deflate"),
    ("OpenMP runtime (waits)", r"libgomp|GOMP|gomp_"),
]


def classify(symbol: str) -> str:
    for phase, pattern in PHASES:
        if re.search(pattern, symbol):
            return phase
    return "other (driver, libc, kernel)"


def phases_perf(exe: str, toml: Path, out: Path, threads: int, end: float) -> dict[str, float]:
    data = out.with_suffix(".perf")
    subprocess.run(["perf", "record", "-q", "-e", "cpu-clock", "-F", "2000", "-o", str(data), exe,
                    str(toml), "-o", str(out), "--overwrite", "-q", "--threads", str(threads),
                    "--end-time", repr(end)], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    rep = subprocess.run(["perf", "report", "-i", str(data), "--no-children", "--sort",
                          "dso,symbol", "--stdio", "--percent-limit", "0"],
                         check=True, capture_output=True, text=True).stdout
    split: dict[str, float] = {}
    for line in rep.splitlines():
        m = re.match(r"\s*([\d.]+)%\s+(\S+)\s+\[.\]\s+(.*)", line)
        if not m:
            m = re.match(r"\s*([\d.]+)%\s+(\S+)\s+\[k\]\s+(.*)", line)
        if m:
            phase = classify(m.group(2) + " " + m.group(3))
            split[phase] = split.get(phase, 0.0) + float(m.group(1))
    return split


def phases(exe: str, scene: str, n: int, threads: int, steps: int, work: Path) -> dict[str, float]:
    case = scenes.SCENES[scene](n)
    toml = work / f"{scene}_{n}.toml"
    toml.write_text(scenes.to_toml(case))
    out = work / f"{scene}_{n}_phases.h5"
    return phases_perf(exe, toml, out, threads, steps * dt_initial(case))


# ---------------------------------------------------------------------------------- report


def build_info(exe: str) -> dict[str, str]:
    info: dict[str, str] = {}
    info["commit"] = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short=12", "HEAD"],
                                    capture_output=True, text=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--", "cpp"],
                           capture_output=True, text=True).stdout.strip()
    if dirty:
        info["commit"] += " (+ uncommitted changes under cpp/)"
    lscpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    m = re.search(r"Model name:\s*(.*)", lscpu)
    info["cpu"] = f"{m.group(1).strip() if m else platform.processor()}, {os.cpu_count()} cores"
    exe_path = Path(shutil.which(exe) or exe).resolve()
    cache = None
    for p in [exe_path.parent.parent / "CMakeCache.txt", exe_path.parent / "CMakeCache.txt",
              *sorted((ROOT / "build").glob("cp*/CMakeCache.txt"))]:
        if p.is_file():
            cache = p
            break
    compiler, flags = "c++", ""
    if cache:
        text = cache.read_text()
        get = lambda k: (re.search(rf"^{k}:\w+=(.*)$", text, re.M) or [None, ""])[1]  # noqa: E731
        compiler = get("CMAKE_CXX_COMPILER") or compiler
        native = get("OVERTOP_NATIVE").upper() in ("ON", "TRUE", "1")
        flags = f"{get('CMAKE_CXX_FLAGS')} {get('CMAKE_CXX_FLAGS_RELEASE')} " + (
            "-march=native" if native else "-march=x86-64-v2") + " -fopenmp"
        info["build"] = str(cache.parent)
    ver = subprocess.run([compiler, "--version"], capture_output=True, text=True).stdout
    info["compiler"] = ver.splitlines()[0] if ver else compiler
    info["flags"] = " ".join(flags.split())
    info["exe"] = str(exe_path)
    return info


def table(results: list[Result]) -> str:
    head = ("| scene | particles | threads | steps | µs/particle-step (median) | min–max "
            "| neighbours/particle | peak MB | bytes/particle |\n"
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n")
    rows = "".join(
        f"| {r.scene} | {r.n} | {r.threads} | {r.steps} | {r.us:.3f} "
        f"| {r.us_min:.3f}–{r.us_max:.3f} "
        f"| {r.neighbours:.1f} | {r.peak_mb:.0f} | {r.bytes_per_particle:.0f} |\n"
        for r in results)
    return head + rows


def speedups(results: list[Result]) -> str:
    lines = []
    for r1 in results:
        if r1.threads != 1:
            continue
        for r2 in results:
            if r2.scene == r1.scene and r2.n == r1.n and r2.threads == 2:
                lines.append(f"- {r1.scene} {r1.n}: 2 threads {r1.us / r2.us:.2f}x faster than 1")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--exe", default="overtop-run", help="the overtop-run to time (default: PATH)")
    ap.add_argument("--quick", action="store_true", help="only the ~25k cases")
    ap.add_argument("--scaling", action="store_true", help="beach at 10k to 2M particles")
    ap.add_argument("--phases", action="store_true", help="only the phase split (perf)")
    ap.add_argument("--sizes", type=int, nargs="*", help="particle counts (override)")
    ap.add_argument("--scenes", nargs="*", default=["dam_break", "beach"])
    ap.add_argument("--threads", type=int, nargs="*", default=[1, 2])
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--record", action="store_true", help="append to benchmarks/RESULTS.md")
    ap.add_argument("--note", default="", help="a line for RESULTS.md (what changed)")
    a = ap.parse_args(argv)

    info = build_info(a.exe)
    load0 = os.getloadavg()
    results: list[Result] = []
    split: dict[str, dict[str, float]] = {}
    with tempfile.TemporaryDirectory(prefix="overtop-bench-") as tmp:
        work = Path(tmp)
        if a.phases:
            for scene in a.scenes:
                for t in a.threads:
                    split[f"{scene} {a.sizes[0] if a.sizes else 25000} ({t} thr)"] = phases(
                        a.exe, scene, a.sizes[0] if a.sizes else 25000, t, a.steps, work)
        else:
            if a.scaling:
                plan = [("beach", n, 2) for n in (a.sizes or [10_000, 100_000, 1_000_000,
                                                             2_000_000])]
            else:
                sizes = a.sizes or ([25_000] if a.quick else [25_000, 100_000])
                plan = [(s, n, t) for s in a.scenes for n in sizes for t in a.threads]
            for scene, n, t in plan:
                big = n >= 500_000
                steps = max(10, a.steps // 15) if big else a.steps
                reps = 1 if big else a.repeats
                r = bench(a.exe, scene, n, t, steps, reps, work)
                results.append(r)
                print(f"{r.scene:10s} n={r.n:8d} threads={r.threads} steps={r.steps:4d} "
                      f"{r.us:.3f} µs/particle-step ({r.us_min:.3f}-{r.us_max:.3f}) "
                      f"neighbours {r.neighbours:.1f} peak {r.peak_mb:.0f} MB "
                      f"({r.bytes_per_particle:.0f} B/particle)", flush=True)
    load1 = os.getloadavg()

    stamp = _dt.datetime.now().strftime("%Y-%m-%d %H:%M")
    lines = [f"## {stamp} — {info['commit']}", ""]
    if a.note:
        lines += [a.note, ""]
    lines += [f"- machine: {info['cpu']}; load average {load0[0]:.2f} before, {load1[0]:.2f} after",
              f"- compiler: {info['compiler']}; flags: {info['flags']}",
              f"- program: {info['exe']}",
              f"- {a.repeats} repeats (1 above 500k particles), median; "
              f"~{a.steps} steps from t = 0",
              ""]
    if results:
        lines += [table(results), speedups(results), ""]
    for name, sp in split.items():
        lines += [f"Phase split (perf cpu-clock samples), {name}:", ""]
        lines += [f"- {k}: {v:.1f} %" for k, v in sorted(sp.items(), key=lambda kv: -kv[1])]
        lines.append("")
    text = "\n".join(lines)
    print()
    print(text)
    if a.record:
        res = HERE / "RESULTS.md"
        if not res.exists():
            res.write_text("# Benchmark results\n\nAppended by `python3 benchmarks/run.py --record`"
                           " (newest last). See docs/performance.md for what each change did.\n\n")
        with res.open("a") as f:
            f.write(text + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

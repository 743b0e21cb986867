#!/usr/bin/env python3
"""Engine benchmark: µs per particle-step, neighbours per particle, phase split, peak memory.

One command runs the suite and prints a table; --record appends it to benchmarks/RESULTS.md with
the commit, CPU model, compiler, build flags and the load average. Times are wall-clock medians of
--repeats runs; on a shared machine say how loaded it was (the load average is recorded).

    python3 benchmarks/run.py                   # dam break and beach at ~25k and ~100k, 1 and 2
                                                # threads, then the beach from 10k to 2M particles
    python3 benchmarks/run.py --quick           # only ~25k, 1 and 2 threads
    python3 benchmarks/run.py --scaling         # only the beach from 10k to 2M, 2 threads
    python3 benchmarks/run.py --phases          # time split by phase (perf cpu-clock samples)
    python3 benchmarks/run.py --quick --scenes beach beach_sps   # what the SPS model costs
    python3 benchmarks/run.py --callgrind       # instructions per particle-step, 1 thread, by
                                                # phase (deterministic: for before/after)
    python3 benchmarks/run.py --exe old=/tmp/a/overtop-run --exe new=/tmp/b/overtop-run --quick
                                                # several programs, runs interleaved
    python3 benchmarks/run.py --record --note "what changed"

Each case is generated (benchmarks/scenes.py) and run with the compiled program overtop-run for
about --steps time steps from t = 0 (end_time = steps * dt_initial; the variable dt may take a
few more). The time is the run's own wall_time attribute (the time loop with its measures and
the first and last snapshots, not the scene set-up) over steps * particles. Peak memory is the
program's own high-water mark (the run's peak_memory attribute, Linux VmHWM), the program and its
libraries (~15 MB) included; getrusage's ru_maxrss of the child is not used, as on Linux it also
holds the parent's memory at the fork (before session 4, bytes/particle above 500k particles
could be inflated by it).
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

SMALL, MEDIUM = 25_000, 100_000
SCALING = [10_000, 100_000, 1_000_000, 2_000_000]

# ---------------------------------------------------------------------------------- one run


@dataclass
class Result:
    program: str
    scene: str
    n: int
    threads: int
    steps: int
    us: float  # median µs per particle-step
    us_min: float
    us_max: float
    neighbours: float  # j != i within the support, per particle (last snapshot)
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
        # The engine's own high-water mark: the child's ru_maxrss also holds this (Python)
        # process's memory at the fork, which after a large case's analysis is the larger.
        peak = f.attrs.get("peak_memory", float("nan"))
    return attrs, int(peak) if np.isfinite(peak) else int(usage.ru_maxrss) * 1024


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


def make_case(scene: str, n: int, work: Path) -> tuple[Path, float]:
    """Writes the scene's TOML; returns its path and dt_initial."""
    case = scenes.SCENES[scene](n)
    toml = work / f"{scene}_{n}.toml"
    if not toml.exists():
        toml.write_text(scenes.to_toml(case))
    return toml, dt_initial(case)


def bench(programs: dict[str, str], scene: str, n: int, threads: int, steps: int, repeats: int,
          work: Path) -> list[Result]:
    """Times every program on one case, the repeats interleaved (program A, B, A, B, ...)."""
    toml, dt0 = make_case(scene, n, work)
    us: dict[str, list[float]] = {p: [] for p in programs}
    peak = dict.fromkeys(programs, 0)
    attrs: dict[str, dict] = {}
    for _ in range(repeats):
        for name, exe in programs.items():
            out = work / f"{scene}_{n}_{threads}_{name}.h5"
            attrs[name], rss = run_once(exe, toml, out, threads, steps * dt0)
            particle_steps = int(attrs[name]["steps"]) * int(attrs[name]["n_particles"])
            us[name].append(1e6 * float(attrs[name]["wall_time"]) / particle_steps)
            peak[name] = max(peak[name], rss)
    results = []
    for name in programs:
        npart = int(attrs[name]["n_particles"])
        nb = neighbours_per_particle(work / f"{scene}_{n}_{threads}_{name}.h5")
        results.append(Result(name, scene, npart, threads, int(attrs[name]["steps"]),
                              statistics.median(us[name]), min(us[name]), max(us[name]), nb,
                              peak[name] / 2**20, peak[name] / npart))
    return results


# ---------------------------------------------------------------------------------- phases

# Function-name (or library) patterns -> phase, first match wins. A pattern is matched against
# the function's own qualified name (function_name), not its template arguments or parameter
# types: the wall models' candidate loop is for_each_candidate<WallShear::apply_with<...>(...,
# CellList const&, ...)>, which a pattern for CellList would otherwise count as neighbour search.
PHASES = [
    ("neighbour search (bin, sort, list)", r"CellList|Particles::permute|sort_and_bin|"
                                           r"NeighbourList|gather_into|build_list|wants_binning"),
    ("interactions", r"pair_loop|sps_pass|Interaction::"),
    ("wall models (mDBC ghost nodes, log-law shear)", r"GhostNodes|WallShear|NodeList|"
                                                      r"NodeSupport|Eigen::"),
    ("equation of state", r"equation_of_state|powf|__ieee754_pow|TaitEOS"),
    ("integration", r"Symplectic|Verlet|update_density|save_start|time_step|Integrator"),
    ("measures and checks", r"measures::|record_series|retire_and_check|crossing_volume|"
                            r"surface_at|runup|move_walls"),
    ("output", r"Hdf5Writer|H5|xdmf|write_snapshot|libhdf5|libz|libsz|deflate"),
    ("OpenMP runtime (waits, barriers)", r"libgomp|GOMP|gomp_"),
]


def function_name(symbol: str) -> str:
    """A demangled symbol's qualified name up to its first template argument or parameter list:
    'overtop::(anonymous namespace)::pair_loop<...>' -> 'overtop::pair_loop'."""
    name = symbol.replace("(anonymous namespace)::", "")
    return re.split(r"[<(]", name, maxsplit=1)[0]


def classify(symbol: str, library: str = "") -> str:
    """The phase of a function (its demangled symbol) in a library (perf's dso, '' if none)."""
    text = f"{library} {function_name(symbol)}"
    for phase, pattern in PHASES:
        if re.search(pattern, text):
            return phase
    return "other (driver, libc, kernel)"


def phases_perf(exe: str, toml: Path, out: Path, threads: int, end: float) -> dict[str, float]:
    """Per-phase share of cpu-clock samples (self time by symbol)."""
    symbols = subprocess.run(["nm", "--defined-only", shutil.which(exe) or exe],
                             capture_output=True, text=True)
    if symbols.returncode != 0 or "pair_loop" not in symbols.stdout:
        sys.exit(f"{exe} has no symbol table (a stripped install?): the phase split needs one; "
                 "reinstall (pyproject keeps the symbols) or pass a build-tree overtop-run "
                 "with --exe")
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
        m = re.match(r"\s*([\d.]+)%\s+(\S+)\s+\[[.k]\]\s+(.*)", line)
        if m:
            phase = classify(m.group(3), m.group(2))
            split[phase] = split.get(phase, 0.0) + float(m.group(1))
    return split


def phases_callgrind(exe: str, toml: Path, out: Path, end: float) -> tuple[float, dict]:
    """Instructions of Simulation::step at 1 thread (total, and self cost per phase)."""
    data = out.with_suffix(".cg")
    subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={data}",
                    "--toggle-collect=overtop::Simulation::step()", exe, str(toml), "-o",
                    str(out), "--overwrite", "-q", "--threads", "1", "--end-time", repr(end)],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    rep = subprocess.run(["callgrind_annotate", str(data)], check=True, capture_output=True,
                         text=True).stdout
    total, split = 0.0, {}
    for line in rep.splitlines():
        m = re.match(r"\s*([\d,]+)\s+(?:\([^)]*\)\s+)?(.*)", line)
        if not m or ":" not in m.group(2):
            continue
        ir = float(m.group(1).replace(",", ""))
        if "PROGRAM TOTALS" in m.group(2):
            total = ir
            continue
        phase = classify(m.group(2))
        split[phase] = split.get(phase, 0.0) + ir
    if total == 0.0:
        total = sum(split.values())
    return total, split


# ---------------------------------------------------------------------------------- report


def build_info(exe: str) -> dict[str, str]:
    info: dict[str, str] = {}
    exe_path = Path(shutil.which(exe) or exe).resolve()
    cache = None
    for p in [exe_path.parent.parent / "CMakeCache.txt", exe_path.parent / "CMakeCache.txt",
              *sorted((ROOT / "build").glob("cp*/CMakeCache.txt"))]:
        if p.is_file():
            cache = p
            break
    text = cache.read_text() if cache else ""

    def get(key: str) -> str:
        m = re.search(rf"^{key}:\w+=(.*)$", text, re.M)
        return m.group(1) if m else ""

    source = Path(get("CMAKE_HOME_DIRECTORY") or ROOT)  # the tree the program was built from
    info["commit"] = subprocess.run(["git", "-C", str(source), "rev-parse", "--short=12", "HEAD"],
                                    capture_output=True, text=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", str(source), "status", "--porcelain", "--", "cpp"],
                           capture_output=True, text=True).stdout.strip()
    if dirty:
        info["commit"] += " + uncommitted changes under cpp/"
    compiler = get("CMAKE_CXX_COMPILER") or "c++"
    # the engine's -march flag as CMake resolved OVERTOP_ARCH (before session 16: always
    # x86-64-v2 unless OVERTOP_NATIVE was on)
    arch = get("OVERTOP_ARCH_RESOLVED") or (
        "-march=native" if get("OVERTOP_NATIVE").upper() in ("ON", "TRUE", "1")
        else "-march=x86-64-v2")
    flags = f"{get('CMAKE_CXX_FLAGS')} {get('CMAKE_CXX_FLAGS_RELEASE')} {arch} -fopenmp"
    ver = subprocess.run([compiler, "--version"], capture_output=True, text=True).stdout
    info["compiler"] = ver.splitlines()[0] if ver else compiler
    info["flags"] = " ".join(flags.split())
    info["exe"] = str(exe_path)
    return info


def cpu() -> str:
    lscpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    m = re.search(r"Model name:\s*(.*)", lscpu)
    return f"{m.group(1).strip() if m else platform.processor()}, {os.cpu_count()} cores"


def table(results: list[Result]) -> str:
    head = ("| program | scene | particles | threads | steps | µs/particle-step (median) "
            "| min–max | neighbours/particle | peak MB | bytes/particle |\n"
            "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n")
    rows = "".join(
        f"| {r.program} | {r.scene} | {r.n} | {r.threads} | {r.steps} | {r.us:.3f} "
        f"| {r.us_min:.3f}–{r.us_max:.3f} | {r.neighbours:.1f} | {r.peak_mb:.0f} "
        f"| {r.bytes_per_particle:.0f} |\n"
        for r in results)
    return head + rows


def speedups(results: list[Result]) -> str:
    lines = []
    for r1 in results:
        for r2 in results:
            if (r1.threads == 1 and r2.threads == 2 and r1.program == r2.program
                    and r1.scene == r2.scene and r1.n == r2.n):
                lines.append(f"- {r1.program}, {r1.scene} {r1.n}: 2 threads "
                             f"{r1.us / r2.us:.2f}x faster than 1")
    return "\n".join(lines)


def parse_programs(specs: list[str]) -> dict[str, str]:
    programs = {}
    for k, spec in enumerate(specs or ["overtop-run"]):
        name, _, path = spec.rpartition("=")
        programs[name or (Path(path).parent.parent.name if len(specs or []) > 1 else "engine")
                 or f"program{k}"] = path
    return programs


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--exe", action="append", help="[NAME=]PATH of an overtop-run to time; "
                    "repeat to compare (default: overtop-run on PATH)")
    ap.add_argument("--quick", action="store_true", help="only the ~25k cases")
    ap.add_argument("--scaling", action="store_true", help="only the beach at 10k to 2M")
    ap.add_argument("--phases", action="store_true", help="only the phase split (perf)")
    ap.add_argument("--callgrind", action="store_true", help="only instruction counts (1 thread)")
    ap.add_argument("--sizes", type=int, nargs="*", help="particle counts (override)")
    ap.add_argument("--scenes", nargs="*", default=["dam_break", "beach"],
                    choices=sorted(scenes.SCENES),
                    help="benchmarks/scenes.py; beach_sps: the beach with laminar+SPS viscosity")
    ap.add_argument("--threads", type=int, nargs="*", default=[1, 2])
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--record", action="store_true", help="append to benchmarks/RESULTS.md")
    ap.add_argument("--note", default="", help="a line for RESULTS.md (what changed)")
    a = ap.parse_args(argv)

    programs = parse_programs(a.exe or [])
    infos = {name: build_info(exe) for name, exe in programs.items()}
    load0 = os.getloadavg()
    results: list[Result] = []
    split: dict[str, dict[str, float]] = {}
    counts: dict[str, float] = {}
    with tempfile.TemporaryDirectory(prefix="overtop-bench-") as tmp:
        work = Path(tmp)
        if a.phases or a.callgrind:
            n = (a.sizes or [SMALL])[0]
            for name, exe in programs.items():
                for scene in a.scenes:
                    toml, dt0 = make_case(scene, n, work)
                    out = work / f"{scene}_{n}_{name}_phases.h5"
                    if a.callgrind:
                        steps = min(a.steps, 60)
                        total, sp = phases_callgrind(exe, toml, out, steps * dt0)
                        with h5py.File(out, "r") as f:
                            nsteps, npart = int(f.attrs["steps"]), int(f.attrs["n_particles"])
                        key = f"{name}: {scene} {npart}, 1 thread, {nsteps}"
                        counts[key] = total / (nsteps * npart)
                        split[key + " steps (instructions)"] = {k: 100 * v / total
                                                                for k, v in sp.items()}
                    else:
                        for t in a.threads:
                            split[f"{name}: {scene} {n}, {t} thread(s) (cpu-clock samples)"] = (
                                phases_perf(exe, toml, out, t, a.steps * dt0))
        else:
            if a.scaling:
                plan = [("beach", n, 2) for n in (a.sizes or SCALING)]
            else:
                sizes = a.sizes or ([SMALL] if a.quick else [SMALL, MEDIUM])
                plan = [(s, n, t) for s in a.scenes for n in sizes for t in a.threads]
                if not (a.quick or a.sizes):
                    plan += [("beach", n, 2) for n in SCALING if n not in sizes]
            for scene, n, t in plan:
                big = n >= 500_000
                steps = max(10, a.steps // 15) if big else a.steps
                for r in bench(programs, scene, n, t, steps, 1 if big else a.repeats, work):
                    results.append(r)
                    print(f"{r.program:10s} {r.scene:10s} n={r.n:8d} threads={r.threads} "
                          f"steps={r.steps:4d} {r.us:.3f} µs/particle-step "
                          f"({r.us_min:.3f}-{r.us_max:.3f}) neighbours {r.neighbours:.1f} "
                          f"peak {r.peak_mb:.0f} MB ({r.bytes_per_particle:.0f} B/particle)",
                          flush=True)
    load1 = os.getloadavg()

    stamp = _dt.datetime.now().strftime("%Y-%m-%d %H:%M")
    first = next(iter(infos.values()))
    lines = [f"## {stamp} — {first['commit']}", ""]
    if a.note:
        lines += [a.note, ""]
    lines += [f"- machine: {cpu()}; load average {load0[0]:.2f} before, {load1[0]:.2f} after "
              "(other work shares the machine: read min-max as the noise)"]
    for name, info in infos.items():
        lines.append(f"- {name}: {info['exe']} ({info['commit']}); {info['compiler']}; "
                     f"{info['flags']}")
    if results:
        lines += [f"- {a.repeats} repeats interleaved (1 above 500k particles), median; "
                  f"~{a.steps} steps from t = 0 (~{max(10, a.steps // 15)} above 500k)", ""]
        lines += [table(results), speedups(results), ""]
    else:
        lines.append("")
    for key, ir in counts.items():
        lines.append(f"- {key} steps: {ir:.0f} instructions per particle-step")
    if counts:
        lines.append("")
    for name, sp in split.items():
        lines += [f"Phase split, {name}:", ""]
        lines += [f"- {k}: {v:.1f} %" for k, v in sorted(sp.items(), key=lambda kv: -kv[1])]
        lines.append("")
    text = "\n".join(lines)
    print()
    print(text)
    if a.record:
        res = HERE / "RESULTS.md"
        if not res.exists():
            res.write_text("# Benchmark results\n\nAppended by `python3 benchmarks/run.py --record`"
                           " (newest last); docs/performance.md says what each change did.\n\n")
        with res.open("a") as f:
            f.write(text + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

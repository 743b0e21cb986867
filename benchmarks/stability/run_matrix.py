"""Stability matrix: where the solver stays stable, and what fails where it does not.

Runs tiny cases with ``overtop-run`` (one thread each, a few in parallel), one group at a time,
and records every point in ``results/<group>.json``; then writes ``RESULTS.md`` from every group
recorded so far. The cases are built here, as dicts, and written as TOML next to their outputs.

Groups (see RESULTS.md for the table of each):

- ``height``, ``resolution``, ``coefsound``, ``cfl``, ``viscosity``, ``diffusion``, ``extremes``:
  a solitary wave set in the domain (Rayleigh profile, front 5 % point at the toe) running up a
  short 1:9.31 plane beach (the slope of Baldock, Peiris & Hogg 2012), varying one parameter
  around a base point (H/d = 0.3, d/dp = 8, coefsound 20, CFL 0.2, alpha 0.01, Fourtakas
  density diffusion);
- ``overtopping``: the same beach ending in a horizontal crest: a crest above the maximum run-up
  must give exactly zero overtopping, a crest at still-water level a finite volume that
  converges with resolution;
- ``tank``: a still tank for 60 s of simulated time (particles stay inside the walls, the free
  surface does not drift, the energy stays bounded).

A point is *stable* when the run reaches its end time without a SimulationError, no fluid
particle ends up behind a wall (more than dp/2 beyond a wall line, or leaving the domain through
its floor or its left side), the fluid mass is conserved, and the total energy never rises above
its initial value by more than 5 % of the initial kinetic energy. Otherwise the first failed check
is recorded.

Usage (from the repository root, after ``pip install .``)::

    python benchmarks/stability/run_matrix.py                      # every group (~15 min)
    python benchmarks/stability/run_matrix.py --group tank          # one group
    python benchmarks/stability/run_matrix.py --render              # only rewrite RESULTS.md
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import platform
import re
import shutil
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"
SLOPE = 9.31  # cot(beta) of the beach
G = 9.81

# ---- TOML text from a case dict -------------------------------------------------------------


def _toml_key(k: str) -> str:
    return k if re.fullmatch(r"[A-Za-z0-9_-]+", k) else json.dumps(k)


def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_toml_key(k)} = {_toml_value(x)}" for k, x in v.items()) + " }"
    if isinstance(v, list | tuple):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"no TOML for {type(v).__name__}")


def toml_text(case: dict[str, Any]) -> str:
    """The case as TOML: one line per top-level key (inline tables and arrays)."""
    return "".join(f"{_toml_key(k)} = {_toml_value(v)}\n" for k, v in case.items())


# ---- scenes ---------------------------------------------------------------------------------


def solitary_half_length(H: float, d: float, fraction: float = 0.05) -> float:
    """Distance from the crest to where eta = fraction * H (Rayleigh profile, as the engine)."""
    k = math.sqrt(3.0 * H / (4.0 * d * d * (d + H)))
    return math.acosh(1.0 / math.sqrt(fraction)) / k


def beach_case(
    name: str,
    *,
    h_over_d: float = 0.3,
    d_over_dp: float = 6.0,
    coefsound: float = 20.0,
    cfl: float = 0.2,
    alpha: float = 0.01,
    diffusion: str = "fourtakas",
    crest: float | None = None,
    depth: float = 0.1,
) -> dict[str, Any]:
    """A solitary wave on a 1:9.31 beach of still-water depth `depth`.

    The wave's crest starts one 5 % half-length seaward of the toe (x = 0), the fluid one more
    half-length behind it. Without `crest` the beach rises to 2.5 H above still water and the
    domain ends just beyond (fluid running off the top is retired); with `crest` (m above still
    water) it rises to that level and continues as a horizontal crest of length 2 d, with
    ``measure.overtopping`` at the crest's seaward edge.
    """
    d = depth
    H = h_over_d * d
    dp = d / d_over_dp
    half = solitary_half_length(H, d)
    crest_x = -half
    x_left = crest_x - half - 0.5 * dp
    if crest is None:
        top = d + 2.5 * H
        x_top = top * SLOPE
        points = [[x_left, 2.0 * d], [x_left, 0.0], [0.0, 0.0], [x_top, top]]
        x_end = x_top + 2.0 * dp
    else:
        top = d + crest
        x_top = top * SLOPE
        x_end = x_top + 2.0 * d
        points = [[x_left, 2.0 * d], [x_left, 0.0], [0.0, 0.0], [x_top, top], [x_end, top]]
        x_end += 2.0 * dp
    c = math.sqrt(G * (d + H))
    # the crest to the shoreline and up ~1.5 H of run-up at the wave speed, plus a quarter for
    # the uprush to reach its highest point
    end_time = 1.25 * (half + SLOPE * (d + 1.5 * H)) / c
    case: dict[str, Any] = {
        "case": {"name": name},
        "fluid": {"region": [{"level": d, "x": [x_left, d * SLOPE]}]},
        "resolution": {"dp": dp},
        "domain": {"x": [x_left - 4.0 * dp, x_end], "y": [-4.0 * dp, max(2.0 * d, top) + 2 * H]},
        "wall": [{"name": "flume", "points": points}],
        "wave": {"type": "solitary", "height": H, "crest_x": crest_x},
        "measure": {
            "gauges": [crest_x],
            "runup": {"slope": [[0.0, 0.0], [x_top, top]]},
        },
        "numerics": {
            "coefsound": coefsound,
            "cfl": cfl,
            "viscosity": {"scheme": "artificial", "alpha": alpha},
            "density_diffusion": {"scheme": diffusion},
        },
        "run": {
            "end_time": round(end_time, 3),
            "output_interval": round(end_time / 10.0, 4),
            "threads": 1,
        },
    }
    if crest is not None:
        case["measure"]["overtopping"] = {"x": x_top}
    return case


def tank_case(name: str, *, dp: float = 0.0125, end_time: float = 60.0) -> dict[str, Any]:
    """A still tank, 0.4 m wide with 0.2 m of water, for `end_time` seconds."""
    return {
        "case": {"name": name},
        "fluid": {"region": [{"level": 0.2, "x": [0.0, 0.4]}]},
        "resolution": {"dp": dp},
        "domain": {"x": [-0.05, 0.45], "y": [-0.05, 0.35]},
        "wall": [{"name": "tank", "points": [[0.0, 0.3], [0.0, 0.0], [0.4, 0.0], [0.4, 0.3]]}],
        "measure": {"gauges": [0.1, 0.2, 0.3]},
        "run": {"end_time": end_time, "output_interval": 1.0, "threads": 1},
    }


# ---- the matrix -----------------------------------------------------------------------------

BASE = {
    "h_over_d": 0.3,
    "d_over_dp": 6.0,
    "coefsound": 20.0,
    "cfl": 0.2,
    "alpha": 0.01,
    "diffusion": "fourtakas",
}


def _beach_points(varied: Iterable[dict[str, Any]]) -> list[dict[str, Any]]:
    return [{"scene": "beach", "params": {**BASE, **v}} for v in varied]


def matrix() -> dict[str, list[dict[str, Any]]]:
    """Every group and its points (scene + parameters)."""
    return {
        "height": _beach_points({"h_over_d": a} for a in (0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7)),
        # d/dp = 4 ... 12 at H/d = 0.3 (H/dp = 1.2 ... 3.6), and H/dp = 2, 4, 6 at H/d = 0.6
        "resolution": _beach_points(
            [{"d_over_dp": r} for r in (4.0, 6.0, 8.0, 12.0)]
            + [{"h_over_d": 0.6, "d_over_dp": r / 0.6} for r in (2.0, 4.0, 6.0)]
        ),
        "coefsound": _beach_points(
            [{"coefsound": c} for c in (5.0, 10.0, 20.0, 40.0)]
            + [{"h_over_d": 0.6, "coefsound": c} for c in (5.0, 10.0)]
        ),
        "cfl": _beach_points(
            [{"cfl": c} for c in (0.05, 0.1, 0.2, 0.3, 0.4)]
            + [{"h_over_d": 0.6, "cfl": c} for c in (0.3, 0.4)]
        ),
        "viscosity": _beach_points(
            [{"alpha": a} for a in (0.0, 0.003, 0.01, 0.03, 0.1)]
            + [{"h_over_d": 0.6, "alpha": a} for a in (0.0, 0.1)]
        ),
        "diffusion": _beach_points(
            {"diffusion": s, "alpha": a, "h_over_d": h}
            for h in (0.3, 0.6)
            for s in ("none", "fourtakas", "molteni-colagrossi")
            for a in ((0.0, 0.01) if s == "none" else (0.01,))
        ),
        "extremes": _beach_points(
            [
                {"h_over_d": 0.7, "d_over_dp": 2.0 / 0.7, "coefsound": 10.0, "cfl": 0.4},
                {"h_over_d": 0.7, "coefsound": 5.0, "alpha": 0.0, "diffusion": "none"},
                {"h_over_d": 0.05, "d_over_dp": 4.0, "cfl": 0.4, "alpha": 0.0},
                {"coefsound": 40.0, "cfl": 0.05, "alpha": 0.1},
                {"coefsound": 5.0, "cfl": 0.4, "alpha": 0.1, "diffusion": "molteni-colagrossi"},
            ]
        ),
        "overtopping": [
            {"scene": "beach", "params": {**BASE, "crest": c, "d_over_dp": r}}
            for c, rs in ((0.1, (6.0,)), (0.05, (6.0,)), (0.0, (4.0, 6.0, 8.0, 12.0, 16.0, 20.0)))
            for r in rs
        ],
        "tank": [{"scene": "tank", "params": {"dp": 0.0125, "end_time": 60.0}}],
    }


def point_name(point: dict[str, Any]) -> str:
    p = point["params"]
    if point["scene"] == "tank":
        return f"tank_dp{p['dp']:g}_T{p['end_time']:g}"
    parts = [
        f"Hd{p['h_over_d']:g}",
        f"ddp{p['d_over_dp']:.3g}",
        f"cs{p['coefsound']:g}",
        f"cfl{p['cfl']:g}",
        f"a{p['alpha']:g}",
        p["diffusion"][:4],
    ]
    if "crest" in p:
        parts.append(f"Rc{p['crest']:g}")
    return "beach_" + "_".join(parts)


def build_case(point: dict[str, Any]) -> dict[str, Any]:
    name = point_name(point)
    if point["scene"] == "tank":
        return tank_case(name, **point["params"])
    return beach_case(name, **point["params"])


# ---- checks on a finished run ---------------------------------------------------------------


def _below_polyline(x: np.ndarray, y: np.ndarray, pts: np.ndarray, tol: float) -> np.ndarray:
    """Fluid particles more than `tol` beyond the wall line: below the bed/beach, or left of the
    left end wall (the walls of these scenes are graphs y(x) plus one vertical end wall)."""
    bad = x < pts[0][0] - tol
    xs, ys = pts[1:, 0], pts[1:, 1]  # the bed as a function of x, from the foot of the end wall
    inside = (x >= xs[0]) & (x <= xs[-1])
    bed = np.interp(x, xs, ys)
    bad |= inside & (y < bed - tol)
    return bad


def assess(
    case: dict[str, Any], h5: Path, proc: subprocess.CompletedProcess[str] | None, wall_s: float
) -> dict[str, Any]:
    """The verdict of one run, and the numbers behind it."""
    import overtop

    dp = case["resolution"]["dp"]
    out: dict[str, Any] = {"wall_s": round(wall_s, 1)}
    stderr = proc.stderr if proc is not None else ""
    rc = proc.returncode if proc is not None else None
    out["exit"] = rc
    if rc is not None and rc < 0:
        out["verdict"] = "crashed"
        out["failure"] = f"killed by signal {-rc}"
        return out
    if not h5.exists():
        out["verdict"] = "error"
        out["failure"] = stderr.strip().splitlines()[-1] if stderr.strip() else f"exit {rc}"
        return out
    run = overtop.Run(h5)
    s = run.series
    out["particles"] = int(run.attrs.get("n_particles", 0))
    out["steps"] = int(run.attrs.get("steps", 0))
    out["t_end"] = float(s["time"][-1])
    if not run.complete:
        out["verdict"] = "unstable"
        status = run.status.removeprefix("failed: ")
        m = re.search(r"\): (.*?)(;|$)", status)
        out["failure"] = (m.group(1) if m else status) + f" (t = {s['time'][-1]:.3g} s)"
        return out
    pts = np.asarray(case["wall"][0]["points"], dtype=float)
    leaked = 0
    for i in range(run.n_snapshots):
        snap = run.snapshot(i)
        f = snap.fluid
        leaked = max(leaked, int(_below_polyline(snap.x[f], snap.y[f], pts, 0.5 * dp).sum()))
    ret = run.retired
    x0, y0 = case["domain"]["x"][0], case["domain"]["y"][0]
    through = int(((ret.get("y", np.array([])) <= y0) | (ret.get("x", np.array([])) <= x0)).sum())
    mass = s["fluid_mass"] + s["n_retired"] * float(run.attrs["particle_mass"])
    mass_err = float(np.max(np.abs(mass - mass[0])) / mass[0])
    e = s["kinetic_energy"] + s["potential_energy"]
    ke0 = float(s["kinetic_energy"][0])
    growth = float(np.max(e - e[0]))
    out.update(
        leaked_max=leaked,
        retired_through_walls=through,
        n_retired=int(s["n_retired"][-1]),
        mass_error=mass_err,
        energy_growth_J=growth,
        ke0_J=ke0,
        ke_max_J=float(np.max(s["kinetic_energy"])),
    )
    if "runup" in s:
        r = s["runup"]
        out["runup_max_m"] = float(np.nanmax(r)) if np.isfinite(r).any() else float("nan")
    if "overtopping_volume" in s:
        v = s["overtopping_volume"]
        out["overtopping_final_m3"] = float(v[-1])
        out["overtopping_max_abs_m3"] = float(np.max(np.abs(v)))
        out["overtopping_all_zero"] = bool(np.all(v == 0.0))
    if "gauge_eta" in s and case["scene_kind"] == "tank":
        eta = np.asarray(s["gauge_eta"], dtype=float)
        t = s["time"]
        settled = eta[t >= 1.0]
        ref = np.nanmean(eta[(t >= 1.0) & (t < 2.0)], axis=0)
        out["surface_drift_dp"] = float(np.nanmax(np.abs(settled - ref)) / dp)
        out["surface_mean_end_dp"] = float(np.nanmean(eta[t >= t[-1] - 1.0]) / dp)
        ke = s["kinetic_energy"]
        out["ke_first5s_max_J"] = float(np.max(ke[t <= 5.0]))
        out["ke_last30s_max_J"] = float(np.max(ke[t >= t[-1] - 30.0]))
        out["ke_end_J"] = float(ke[-1])
    verdict, failure = "stable", ""
    if leaked or through:
        verdict, failure = "leaked", f"{max(leaked, through)} fluid particles behind a wall"
    elif mass_err > 1e-12:
        verdict, failure = "mass", f"fluid mass changed by {mass_err:.2e}"
    elif case["scene_kind"] == "tank":
        # no kinetic energy to compare with: the energy rise as a rise of the centre of mass
        rise = growth / (float(s["fluid_mass"][0]) * case["fluid"].get("gravity", G) * dp)
        out["centre_of_mass_rise_dp"] = rise
        if out["ke_last30s_max_J"] > out["ke_first5s_max_J"] or rise > 0.1:
            verdict = "energy"
            failure = f"kinetic energy grew, or the centre of mass rose {rise:.3f} dp"
        elif out["surface_drift_dp"] > 0.25:
            verdict, failure = "drift", f"free surface drifted {out['surface_drift_dp']:.2f} dp"
    elif growth > 0.05 * ke0:
        verdict, failure = "energy", f"total energy rose by {growth:.3g} J/m (KE0 {ke0:.3g})"
    out["verdict"] = verdict
    if failure:
        out["failure"] = failure
    return out


_DONE: dict[str, dict[str, Any]] = {}  # by point name: a point shared by groups runs once
_LOCK = threading.Lock()


def run_point(point: dict[str, Any], workdir: Path, exe: str) -> dict[str, Any]:
    case = build_case(point)
    name = case["case"]["name"]
    with _LOCK:
        if name in _DONE:
            return {**_DONE[name], "shared": True}
    toml = workdir / f"{name}.toml"
    toml.write_text(toml_text(case), encoding="utf-8")
    h5 = workdir / f"{name}.h5"
    binary = _sha256(exe)
    t0 = time.perf_counter()
    proc = subprocess.run(
        [exe, str(toml), "-o", str(h5), "--overwrite", "-q", "--threads", "1"],
        capture_output=True,
        text=True,
        check=False,
    )
    wall = time.perf_counter() - t0
    case["scene_kind"] = point["scene"]
    result = {
        "name": name,
        "scene": point["scene"],
        "params": point["params"],
        **assess(case, h5, proc, wall),
        "binary": binary if binary == _sha256(exe) else "changed during the run",
    }
    with _LOCK:
        _DONE[name] = result
    return result


def reassess(recorded: dict[str, Any], workdir: Path) -> dict[str, Any]:
    """The checks again on a recorded point's output (after a change of the checks)."""
    point = {"scene": recorded["scene"], "params": recorded["params"]}
    case = build_case(point)
    case["scene_kind"] = point["scene"]
    h5 = workdir / f"{recorded['name']}.h5"
    if not h5.exists() or recorded.get("exit") not in (0, 1):
        return recorded
    result = assess(case, h5, None, recorded["wall_s"])
    kept = {k: v for k, v in recorded.items() if k not in ("verdict", "failure")}
    return {**kept, **result, "exit": recorded.get("exit")}


def run_group(
    group: str,
    points: list[dict[str, Any]],
    workdir: Path,
    workers: int,
    exe: str,
    log: Callable[[str], None],
    recorded: dict[str, dict[str, Any]] | None = None,
) -> list[dict[str, Any]]:
    def one(p: dict[str, Any]) -> dict[str, Any]:
        name = point_name(p)
        if recorded and name in recorded:
            return recorded[name]
        r = run_point(p, workdir, exe)
        log(f"  {group}: {r['name']}: {r['verdict']} {r.get('failure', '')} ({r['wall_s']} s)")
        return r

    with ThreadPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(one, points))


# ---- the report -----------------------------------------------------------------------------

VARIED = {
    "height": ["h_over_d"],
    "resolution": ["h_over_d", "d_over_dp"],
    "coefsound": ["h_over_d", "coefsound"],
    "cfl": ["h_over_d", "cfl"],
    "viscosity": ["h_over_d", "alpha"],
    "diffusion": ["h_over_d", "diffusion", "alpha"],
    "extremes": ["h_over_d", "d_over_dp", "coefsound", "cfl", "alpha", "diffusion"],
    "overtopping": ["crest", "d_over_dp"],
}


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        if math.isnan(v):
            return "-"
        return f"{v:.3g}"
    return str(v)


def render(results_dir: Path, target: Path) -> None:
    groups = {p.stem: json.loads(p.read_text()) for p in sorted(results_dir.glob("*.json"))}
    order = [g for g in matrix() if g in groups]
    lines = [
        "# Stability matrix: results",
        "",
        "Written by `python benchmarks/stability/run_matrix.py` (see its docstring for the scenes",
        "and the checks); the raw numbers are in `results/<group>.json`. Do not edit by hand.",
        "",
        "Base point of the beach groups: H/d = 0.3, d = 0.1 m, d/dp = 6, coefsound 20, CFL 0.2,",
        "artificial viscosity alpha = 0.01, Fourtakas density diffusion (delta 0.1), DBC walls,",
        "symplectic integrator, Wendland C2 kernel; each row changes the columns shown.",
        "Verdicts: **stable**; *unstable* (the engine stopped the run: the cause is the engine's);",
        "*leaked* (fluid behind a wall); *energy* (energy rose); *drift* (tank surface drifted).",
        "",
    ]
    distinct = {r["name"]: r["verdict"] for g in order for r in groups[g]["points"]}
    total: dict[str, int] = {}
    for verdict in distinct.values():
        total[verdict] = total.get(verdict, 0) + 1
    rows = sum(len(groups[g]["points"]) for g in order)
    lines.append(
        "Summary: " + ", ".join(f"{n} {v}" for v, n in sorted(total.items())) + f" of "
        f"{len(distinct)} distinct points ({rows} rows: the base point recurs in several groups)."
    )
    lines.append("")
    for g in order:
        meta = groups[g]
        lines += [
            f"## {g}",
            "",
            f"Recorded {meta['date']} on {meta['machine']}, overtop {meta['version']} "
            f"({meta.get('commit', 'commit not recorded')}), {meta['workers']} runs at a time, "
            "1 thread each (wall times: a machine shared with other work).",
            "",
        ]
        builds = sorted({r.get("binary", "not recorded") for r in meta["points"]})
        lines += [f"overtop-run build(s) (SHA-256, 12 digits): {', '.join(builds)}.", ""]
        if g == "tank":
            for r in meta["points"]:
                lines += [
                    f"Still tank 0.4 m x 0.2 m of water, dp = {r['params']['dp']} m, "
                    f"{r['params']['end_time']:g} s simulated: **{r['verdict']}** "
                    f"{r.get('failure', '')}",
                    "",
                    "| check | value |",
                    "|---|---|",
                    f"| particles / steps / wall time | {r.get('particles')} / {r.get('steps')} /"
                    f" {r['wall_s']} s |",
                    f"| fluid particles behind a wall (max over snapshots) | "
                    f"{r.get('leaked_max')} |",
                    f"| particles retired | {r.get('n_retired')} |",
                    f"| fluid mass error (relative) | {_fmt(r.get('mass_error', float('nan')))} |",
                    f"| free-surface drift at the 3 gauges after t = 1 s (max, in dp) | "
                    f"{_fmt(r.get('surface_drift_dp', float('nan')))} |",
                    f"| mean surface elevation over the last second (dp) | "
                    f"{_fmt(r.get('surface_mean_end_dp', float('nan')))} |",
                    f"| kinetic energy: max first 5 s / max last 30 s / end (J/m) | "
                    f"{_fmt(r.get('ke_first5s_max_J', float('nan')))} / "
                    f"{_fmt(r.get('ke_last30s_max_J', float('nan')))} / "
                    f"{_fmt(r.get('ke_end_J', float('nan')))} |",
                    f"| total energy rise above its initial value (J/m) | "
                    f"{_fmt(r.get('energy_growth_J', float('nan')))} |",
                    f"| the same as a rise of the centre of mass (dp) | "
                    f"{_fmt(r.get('centre_of_mass_rise_dp', float('nan')))} |",
                    "",
                ]
            continue
        cols = VARIED.get(g, [])
        head = cols + ["H/dp", "verdict", "failure", "particles", "steps", "R/d"]
        if g == "overtopping":
            head += ["overtopping (m3/m)", "all zero"]
        head += ["wall s"]
        lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for r in meta["points"]:
            p = r["params"]
            row = [_fmt(p.get(c, "")) for c in cols]
            row.append(_fmt(p["h_over_d"] * p["d_over_dp"]))
            v = r["verdict"]
            row += ["**stable**" if v == "stable" else f"*{v}*", r.get("failure", "")]
            row += [_fmt(r.get("particles", "")), _fmt(r.get("steps", ""))]
            rd = r.get("runup_max_m", float("nan")) / 0.1
            row.append(_fmt(rd))
            if g == "overtopping":
                row += [
                    _fmt(r.get("overtopping_final_m3", float("nan"))),
                    _fmt(r.get("overtopping_all_zero", "")),
                ]
            row.append(_fmt(r["wall_s"]))
            lines.append("| " + " | ".join(row) + " |")
        lines.append("")
    target.write_text("\n".join(lines), encoding="utf-8")


# ---- main -----------------------------------------------------------------------------------


def _sha256(path: str) -> str:
    """The first 12 hex digits of the program's SHA-256: which build made a point."""
    h = hashlib.sha256()
    with open(os.path.realpath(path), "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()[:12]


def _git_describe() -> str:
    try:
        return subprocess.run(
            ["git", "describe", "--always", "--dirty"],
            cwd=HERE,
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument(
        "--group",
        action="append",
        choices=list(matrix()),
        help="run only this group (repeatable); default: every group",
    )
    ap.add_argument("--workers", type=int, default=2, help="runs at a time (default 2)")
    ap.add_argument(
        "--workdir",
        type=Path,
        default=Path("runs/stability"),
        help="where the cases and their outputs go (default runs/stability)",
    )
    ap.add_argument("--render", action="store_true", help="only rewrite RESULTS.md")
    ap.add_argument(
        "--rerun",
        action="store_true",
        help="run every point again (default: keep the points already in results/<group>.json)",
    )
    ap.add_argument(
        "--reassess",
        action="store_true",
        help="re-check the recorded runs (outputs kept in --workdir) without running them again",
    )
    args = ap.parse_args(argv)
    if args.reassess:
        for g in args.group or list(matrix()):
            path = RESULTS / f"{g}.json"
            if path.exists():
                meta = json.loads(path.read_text())
                meta["points"] = [reassess(r, args.workdir) for r in meta["points"]]
                path.write_text(json.dumps(meta, indent=1), encoding="utf-8")
    elif not args.render:
        import overtop

        exe = shutil.which("overtop-run")
        if exe is None:
            print("overtop-run is not on PATH (pip install . puts it there)", file=sys.stderr)
            return 1
        args.workdir.mkdir(parents=True, exist_ok=True)
        RESULTS.mkdir(exist_ok=True)
        for g in args.group or list(matrix()):
            t0 = time.perf_counter()
            print(f"{g}: {len(matrix()[g])} points", file=sys.stderr, flush=True)
            old = RESULTS / f"{g}.json"
            recorded = {}
            if old.exists() and not args.rerun:
                recorded = {r["name"]: r for r in json.loads(old.read_text())["points"]}
            points = run_group(
                g,
                matrix()[g],
                args.workdir,
                args.workers,
                exe,
                lambda m: print(m, file=sys.stderr, flush=True),
                recorded,
            )
            meta = {
                "group": g,
                "date": time.strftime("%Y-%m-%d"),
                "machine": f"{platform.machine()}, {os.cpu_count()} cores",
                "version": overtop.__version__,
                "commit": _git_describe(),
                "workers": args.workers,
                "wall_s": round(time.perf_counter() - t0, 1),
                "points": points,
            }
            (RESULTS / f"{g}.json").write_text(json.dumps(meta, indent=1), encoding="utf-8")
    render(RESULTS, HERE / "RESULTS.md")
    print(HERE / "RESULTS.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())

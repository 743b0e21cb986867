"""The Baldock, Peiris & Hogg (2012) campaign: solitary-wave run-up on a 1:9.31 plane beach and
single-wave overtopping of the same beach truncated at a crest of freeboard Z.

Baldock, T.E., Peiris, D. & Hogg, A.J. (2012). Overtopping of solitary waves and solitary bores
on a plane beach. Proc. R. Soc. A 468, 3494-3516. Laboratory values (digitised) and the earlier
SPH study's results are in overtop/data/baldock2012_{runup,overtopping}.csv.

Every case is built from one template (overtop.scenes.solitary_beach) with the same physics;
only d, H (at the toe) and Z change from row to row.
"""

from __future__ import annotations

import csv
import hashlib
import json
import math
import os
import time
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from .._core import __engine_hash__, __version__, validate_case_dict
from ..scenes import resolution_dp, solitary_beach
from ..sweep.tomlw import dumps

TAN_BETA = 0.1074  # 1:9.31 (Baldock et al. 2012)
KINDS = ("runup", "overtopping")

#: Calibration at the toe (``calibrate_toe``): stop when the toe gauge's crest is within this
#: fraction of the laboratory's H, after at most TOE_CALIBRATION_RUNS short runs (each until the
#: crest has passed the toe: at 14 mm 25-55 % of the case's own wall time; two runs on most rows,
#: docs/validation.md §4.5).
TOE_TOLERANCE = 0.01
TOE_CALIBRATION_RUNS = 3


@dataclass(frozen=True)
class Row:
    """One laboratory case. R in R/d; V in L per metre of crest."""

    kind: str
    d: float  # still-water depth, m
    H: float  # wave height at the toe, m
    Z: float | None  # crest freeboard above still water, m (overtopping)
    lab: float  # R/d or V (L/m); NaN: not measured (a row to predict)
    earlier_sph: float  # a reference model's value, same unit (NaN: none)
    tan_beta: float = TAN_BETA  # the beach slope
    crest_width: float = 0.0  # m, the crest behind the slope (overtopping)

    @property
    def label(self) -> str:
        z = f"_Z{self.Z:g}" if self.Z is not None else ""
        b = f"_B{self.crest_width:g}" if self.crest_width > 0.0 else ""
        s = f"_tanb{self.tan_beta:g}" if self.tan_beta != TAN_BETA else ""
        return f"{self.kind}_d{self.d:g}_H{self.H:g}{z}{b}{s}"


#: The built-in study; any other source is a CSV file of laboratory rows (:func:`load_rows`).
STUDY = "baldock2012"

#: A row file's columns: the lab value by kind, and the optional reference model's value
#: (Baldock et al.'s file names the earlier SPH study's "thesis_sph_...").
LAB_COLUMNS = {"runup": "R_over_d", "overtopping": "V_L_per_m"}
REFERENCE_COLUMNS = {"runup": ("reference_R_over_d", "thesis_sph_R_over_d"),
                     "overtopping": ("reference_V_L_per_m", "thesis_sph_V_L_per_m")}


def _read_csv(name: str) -> list[dict[str, str]]:
    text = resources.files("overtop").joinpath("data", name).read_text(encoding="utf-8")
    return _csv_records(text)


def _csv_records(text: str) -> list[dict[str, str]]:
    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.startswith("#")]
    return list(csv.DictReader(lines))


def study_name(source: str | os.PathLike[str]) -> str:
    """The name a study's outputs carry: ``baldock2012``, or a row file's stem."""
    return STUDY if str(source) == STUDY else Path(source).stem


def load_rows(kind: str, source: str | os.PathLike[str] = STUDY) -> list[Row]:
    """The laboratory rows of one kind ("runup" or "overtopping"): Baldock et al.'s (2012), or
    those of a CSV file (``#`` lines are comments, for the source and its units).

    A row file has the columns ``d_m`` and ``H_m`` (the depth and the wave height at the toe,
    m), ``tan_beta`` (the beach slope), and the laboratory value: ``R_over_d`` (run-up rows) or
    ``V_L_per_m`` with ``Z_m`` (overtopping rows: the volume in L per metre of crest, the crest's
    freeboard in m). Optional: ``crest_width_m`` (m, default 0: the slope ends at the crest
    edge) and ``reference_R_over_d`` / ``reference_V_L_per_m``, another model's value to show
    beside ours. A file without the kind's lab column has no rows of that kind.
    """
    if kind not in KINDS:
        raise ValueError(f"kind: expected one of {KINDS}, got {kind!r}")
    if str(source) == STUDY:
        name = "baldock2012_runup.csv" if kind == "runup" else "baldock2012_overtopping.csv"
        return _rows(kind, _read_csv(name), name, TAN_BETA)
    path = Path(source)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as e:
        raise ValueError(f"rows: cannot read {path}: {e.strerror}") from None
    return _rows(kind, _csv_records(text), path.name, None)


def _rows(kind: str, records: list[dict[str, str]], name: str,
          tan_beta: float | None) -> list[Row]:
    """Rows of one kind from a row file's records; tan_beta: the study's slope, else the
    file's ``tan_beta`` column."""
    if not records:
        raise ValueError(f"rows: {name} has no data rows")
    header = list(records[0])
    lab = LAB_COLUMNS[kind]
    if lab not in header:
        return []
    needed = ["d_m", "H_m", lab] + (["Z_m"] if kind == "overtopping" else [])
    needed += ["tan_beta"] if tan_beta is None else []
    missing = [c for c in needed if c not in header]
    if missing:
        raise ValueError(f"rows: {name} has no column {missing[0]!r} (columns: "
                         f"{', '.join(header)}; {kind} rows need {', '.join(needed)})")
    reference = next((c for c in REFERENCE_COLUMNS[kind] if c in header), None)

    def value(r: dict[str, str], number: int, column: str | None,
              default: float | None = None) -> float:
        """The cell as a number; an empty (or absent) optional cell is its default."""
        cell = (r.get(column) or "").strip() if column else ""
        if not cell and default is not None:
            return default
        try:
            return float(cell)
        except ValueError:
            raise ValueError(f"rows: {name} row {number}: {column} = {cell!r} is not a "
                             "number") from None

    overtopping = kind == "overtopping"
    # an empty lab cell: a row to predict, run and reported without an error
    return [Row(kind, value(r, n, "d_m"), value(r, n, "H_m"),
                value(r, n, "Z_m") if overtopping else None, value(r, n, lab, math.nan),
                value(r, n, reference, math.nan),
                tan_beta if tan_beta is not None else value(r, n, "tan_beta"),
                value(r, n, "crest_width_m", 0.0) if overtopping else 0.0)
            for n, r in enumerate(records, start=1)]


def find_row(kind: str, depth: float, height: float,
             freeboard: float | None = None) -> Row | None:
    """The laboratory row of one kind with this d and H (m), if there is one; for overtopping
    rows also with this freeboard Z (m) when given, else the first with d and H."""
    for r in load_rows(kind):
        if (abs(r.d - depth) < 1e-9 and abs(r.H - height) < 1e-9
                and (freeboard is None or (r.Z is not None and abs(r.Z - freeboard) < 1e-9))):
            return r
    return None


def build_cases(
    rows: Sequence[Row], resolution: str | float, numerics: dict[str, Any] | None = None,
    threads: int = 0, member: int = 0, members: int = 1, theory: str | None = None,
) -> list[dict[str, Any]]:
    """One case dict per row, all from the same template and physics (``theory``: the
    wave.theory instead of the template's).

    Member m of an ensemble of `members` sets the wave m / members of a spacing further
    shoreward (``crest_shift``), so the members sample one wave differently on the particle
    lattice; member 0 is the template itself (its cases keep their names).
    """
    if not (isinstance(members, int) and members >= 1):
        raise ValueError(f"members: expected an integer >= 1, got {members!r}")
    if not (isinstance(member, int) and 0 <= member < members):
        raise ValueError(f"member: expected an integer in [0, {members}), got {member!r}")
    # the name's resolution tag: the preset, "d15" for d/15, "dp" for a spacing in m
    tag = resolution.replace("/", "").replace(" ", "") if isinstance(resolution, str) else "dp"
    cases = []
    for r in rows:
        dp = resolution_dp(resolution, r.d, r.H)
        cases.append(solitary_beach(
            depth=r.d, height=r.H, tan_beta=r.tan_beta, freeboard=r.Z,
            crest_width=r.crest_width, resolution=resolution,
            numerics=numerics, threads=threads,
            name=f"{r.label}_{tag}" + (f"_m{member}" if member else ""), output_interval=0.25,
            crest_shift=round(member / members * dp, 6),
            **({"theory": theory} if theory is not None else {})))
    return cases


def write_case_files(
    out_dir: str | os.PathLike[str], resolution: str | float = 0.014,
    kinds: Sequence[str] = KINDS, numerics: dict[str, Any] | None = None,
    theory: str | None = None, source: str | os.PathLike[str] = STUDY,
) -> list[Path]:
    """Writes every row's case as a TOML file into out_dir (``<label>.toml``), generated by
    :func:`build_cases` from the template (with ``numerics`` and ``theory`` as there), for
    ``overtop run`` or to read: the files that ``cases/baldock2012/`` holds
    (``overtop validation baldock2012 --write-cases DIR``); ``source``: the rows
    (:func:`load_rows`)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    builtin = str(source) == STUDY
    study = "Baldock, Peiris & Hogg (2012)" if builtin else Path(source).name
    for kind in kinds:
        rows = load_rows(kind, source)
        cases = build_cases(rows, resolution, numerics, theory=theory)
        for r, case in zip(rows, cases, strict=True):
            z = f", Z = {r.Z:g} m" if r.Z is not None else ""
            b = f", crest width {r.crest_width:g} m" if r.crest_width > 0.0 else ""
            unit = "R/d" if kind == "runup" else "V, L/m"
            slope = "" if builtin else f", tan beta = {r.tan_beta:g}"
            lab = (f"laboratory {r.lab:g} ({unit})" if math.isfinite(r.lab)
                   else "no laboratory value")
            lines = [
                f"{study}, {kind} row: d = {r.d:g} m, H = {r.H:g} m at the toe{slope}{z}{b}; "
                f"{lab}.",
                "Generated from the template (overtop.scenes.solitary_beach) by",
                f"  overtop validation {source} --write-cases DIR --resolution {resolution}",
            ]
            if numerics:
                lines.append(f"  with numerics {json.dumps(numerics)}")
            if theory:
                lines.append(f"  with --wave-theory {theory}")
            if builtin:
                lines.append("Edit the template, not this file: tests/test_scenes.py checks "
                             "that they agree.")
            header = "".join(f"# {line}\n" for line in lines)
            path = out / f"{r.label}.toml"
            validate_case_dict(case)  # only a valid case is written
            path.write_text(header + dumps(case), encoding="utf-8")
            paths.append(path)
    return paths


def _error_pct(value: float, lab: float) -> float:
    """Signed error (%) of a value against the laboratory's (NaN for a row with no lab
    value)."""
    return 100.0 * (value - lab) / lab if math.isfinite(lab) else math.nan


def _leaked(run: Any, case: dict[str, Any]) -> float:
    """Water (L per m) that left the domain through its floor in front of the crest section:
    through the beach, not over it (none should; a wall model that leaks shows it here)."""
    gone = run.retired
    if not gone or len(gone.get("x", [])) == 0:
        return 0.0
    x_c = case["measure"].get("overtopping", {}).get("x", float("inf"))
    floor = case["domain"]["y"][0]
    n = int(np.count_nonzero((gone["x"] < x_c) & (gone["y"] <= floor)))
    return 1000.0 * n * case["resolution"]["dp"] ** 2


def _calibrate_at_toe(row: Row, case: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """The case with its input wave.height corrected so that the crest at the toe gauge
    (x = 0) is the laboratory's H, as Baldock et al. (2012) define it; and what the
    calibration did, for the record (:func:`overtop.waves.calibrate_height`)."""
    from ..waves import calibrate_height

    # (the calibration runs keep the case's run settings, its threads among them)
    cal = calibrate_height(case, gauge_x=0.0, target=row.H, tol=TOE_TOLERANCE,
                           max_iter=TOE_CALIBRATION_RUNS)
    return cal.case, {
        "H_input": cal.height,
        "calibration_runs": len(cal.steps),
        "calibration_converged": cal.converged,
        "calibration_H_toe": [s.measured_height for s in cal.steps],
    }


#: The record's run-up fields (R/d, the largest over the run) and the engine series each reads:
#: the default criterion first, then its variants (docs/method.md, Measures).
RUNUP_FIELDS = {"R_over_d": "runup", "R_highest_over_d": "runup_highest_particle",
                "R_strict_over_d": "runup_strict", "R_film_over_d": "runup_film_tip",
                "R_linked_over_d": "runup_linked"}


def _run_one(args: tuple[Row, dict[str, Any], str, bool]) -> dict[str, Any]:
    from .. import SimulationError, simulate

    row, case, out_dir, calibrate = args
    out = Path(out_dir)
    record_path = out / f"{case['case']['name']}.json"
    # The resolved case, the release and the engine's source hash identify a result: a finished
    # one is read back (resume), one from other settings or another engine is recomputed.
    calibration = (f"toe {TOE_TOLERANCE} {TOE_CALIBRATION_RUNS}" if calibrate else "")
    key = hashlib.sha256(
        (json.dumps(case, sort_keys=True) + __version__ + __engine_hash__ + calibration).encode()
    ).hexdigest()[:16]
    if record_path.is_file():
        done = json.loads(record_path.read_text())
        if done.get("case_hash") == key:
            return done
    record: dict[str, Any] = {**asdict(row), "case": case["case"]["name"],
                              "dp": case["resolution"]["dp"], "case_hash": key,
                              "engine": __engine_hash__,
                              "numerics": case.get("numerics", {})}
    t0 = time.perf_counter()
    try:
        if calibrate:
            try:
                case, done_calibration = _calibrate_at_toe(row, case)
            except (ValueError, RuntimeError) as e:  # a toe gauge that stayed dry, a failed run
                raise SimulationError(f"calibration at the toe: {e}") from e
            record.update(done_calibration, calibration_wall_time_s=time.perf_counter() - t0)
        run = simulate(case, output=out / f"{case['case']['name']}.h5", overwrite=True)
        s = run.series
        toe = s["gauge_eta"][:, -1]
        record.update(
            status=run.status,
            wall_time_s=time.perf_counter() - t0,
            n_particles=int(run.attrs["n_particles"]),
            H_toe=float(np.nanmax(toe)),
            **{field: float(np.nanmax(s[series]) / row.d)
               for field, series in RUNUP_FIELDS.items()},
            V_L_per_m=run.overtopping_volume,
            leaked_L_per_m=_leaked(run, case),
        )
        if row.kind == "runup":
            # a front at the slope's end has run off it: its R is only a lower bound
            top = case["measure"]["runup"]["slope"][-1][1] - row.d  # m above still water
            if record["R_over_d"] * row.d >= top - case["resolution"]["dp"]:
                raise SimulationError(
                    f"the run-up front reached the end of the slope ({top:.3f} m above still "
                    f"water), so R/d = {record['R_over_d']:.3f} is only a lower bound: the "
                    "template sized the slope for a lower run-up (1.3 times its estimate)")
        sph = record["R_over_d"] if row.kind == "runup" else record["V_L_per_m"]
        record["sph"] = sph
        record["error_pct"] = _error_pct(sph, row.lab)
        record["earlier_error_pct"] = _error_pct(row.earlier_sph, row.lab)
    except SimulationError as e:
        record.update(status=f"failed: {e}", wall_time_s=time.perf_counter() - t0)
    tmp = record_path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(record, indent=1))
    os.replace(tmp, record_path)
    return record


def run_validation(
    kinds: Sequence[str] = KINDS,
    resolution: str | float = "medium",
    out_dir: str | os.PathLike[str] = "runs/baldock2012",
    jobs: int = 1,
    threads: int = 0,
    numerics: dict[str, Any] | None = None,
    rows: Sequence[int] | None = None,
    members: int = 1,
    theory: str | None = None,
    calibrate_toe: bool = False,
    source: str | os.PathLike[str] = STUDY,
) -> list[dict[str, Any]]:
    """Runs the campaign (resumable: finished cases are read back), returns one record per row.
    ``source``: the laboratory rows, Baldock et al.'s (2012) or a CSV file's (:func:`load_rows`).

    With ``calibrate_toe`` each case's input wave.height is first corrected by short runs
    (:func:`_calibrate_at_toe`) so that the crest at the toe gauge is the laboratory's H,
    where Baldock et al. define it; the wave otherwise loses a few per cent to the scheme's
    dissipation between its initial crest and the toe. Its wall time includes those runs.

    jobs cases run at once in separate processes with `threads` OpenMP threads each. With
    members > 1 every row is run that many times, the wave shifted by a fraction of a spacing
    each time (:func:`build_cases`), and its record is the ensemble's (:func:`combine_members`):
    a thin swash tongue a few particles thick is chaotic, so one run is one draw of its spread.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    work: list[tuple[Row, dict[str, Any], str, bool]] = []
    for kind in kinds:
        selected = load_rows(kind, source)
        if rows is not None:
            selected = [selected[i] for i in rows if i < len(selected)]
        for m in range(members):
            cases = build_cases(selected, resolution, numerics, threads, m, members, theory)
            work += [(r, c, str(out), calibrate_toe)
                     for r, c in zip(selected, cases, strict=True)]
    if jobs <= 1:
        done = [_run_one(w) for w in work]
    else:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            done = list(pool.map(_run_one, work))
    by_row: dict[Row, list[dict[str, Any]]] = {}
    for w, record in zip(work, done, strict=True):
        by_row.setdefault(w[0], []).append(record)
    return [combine_members(group) for group in by_row.values()]


#: The record fields an ensemble reports as its members' median.
MEDIAN_FIELDS = ("sph", *RUNUP_FIELDS, "V_L_per_m", "H_toe", "leaked_L_per_m", "wall_time_s")


def combine_members(group: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """One row's record from its ensemble members' records (member 0 first).

    The measured values are the members' medians (`MEDIAN_FIELDS`; the error is the median's),
    `member_sph` lists the members' values and `error_min_pct`/`error_max_pct` their range;
    `ensemble_wall_time_s` is the members' total. With one member the record is that run's,
    with the same added fields. A row with a failed member has no value (no `sph`, no
    `error_pct`) and that member's status.
    """
    first = dict(group[0])
    failed = [g for g in group if "error_pct" not in g]
    if failed:
        # the row has no ensemble value: it is reported (and the command exits) as failed
        for key in ("sph", "error_pct"):
            first.pop(key, None)
        return {**first, "status": failed[0]["status"], "members": len(group),
                "failed_cases": [g["case"] for g in failed]}
    lab = first["lab"]
    values = [g["sph"] for g in group]
    first.update({k: float(np.median([g[k] for g in group])) for k in MEDIAN_FIELDS
                  if all(isinstance(g.get(k), (int, float)) for g in group)})
    errors = [_error_pct(v, lab) for v in values]
    first.update(
        members=len(group), member_sph=values, error_pct=_error_pct(first["sph"], lab),
        error_min_pct=min(errors), error_max_pct=max(errors),
        ensemble_wall_time_s=float(sum(g["wall_time_s"] for g in group)),
        member_cases=[g["case"] for g in group],
    )
    return first


def predicted_rows(records: Sequence[dict[str, Any]], kind: str) -> list[dict[str, Any]]:
    """The finished rows of a kind with no laboratory value: rows to predict, reported with
    their value and no error (:func:`summarise` leaves them out)."""
    return [r for r in records
            if r["kind"] == kind and "error_pct" in r and not math.isfinite(r["lab"])]


def summarise(records: Sequence[dict[str, Any]], kind: str) -> dict[str, float]:
    """Mean and max |error| (%), bias (mean signed error, %), for SPH and the reference model
    (the earlier study's, over the rows that have one; NaN where none has); with ensembles also
    the median and largest range of the members' errors (% points)."""
    ok = [r for r in records  # the finished rows with a laboratory value
          if r["kind"] == kind and "error_pct" in r and math.isfinite(r["lab"])]
    if not ok:
        return {}
    e = np.array([r["error_pct"] for r in ok])
    p = np.array([r["earlier_error_pct"] for r in ok], dtype=float)
    p = p[np.isfinite(p)]
    w = np.array([r["wall_time_s"] for r in ok])
    spread = [r["error_max_pct"] - r["error_min_pct"] for r in ok if r.get("members", 1) > 1]
    extra = {"members": max(r.get("members", 1) for r in ok)}
    if spread:
        extra["median_member_range_pct"] = float(np.median(spread))
        extra["max_member_range_pct"] = float(np.max(spread))
    nan = float("nan")
    return {**extra,
        "cases": len(ok), "mean_abs_error_pct": float(np.mean(np.abs(e))),
        "max_abs_error_pct": float(np.max(np.abs(e))), "bias_pct": float(np.mean(e)),
        "earlier_mean_abs_error_pct": float(np.mean(np.abs(p))) if p.size else nan,
        "earlier_max_abs_error_pct": float(np.max(np.abs(p))) if p.size else nan,
        "earlier_bias_pct": float(np.mean(p)) if p.size else nan,
        "median_wall_time_s": float(np.median(w)), "max_wall_time_s": float(np.max(w)),
    }


_COLOURS = ("tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange", "tab:brown")


def write_outputs(records: Sequence[dict[str, Any]], out_dir: str | os.PathLike[str],
                  study: str = STUDY) -> list[Path]:
    """Table (CSV), summary (Markdown) and plots (PNG) of a campaign: ``<study>_table.csv``,
    ``<study>_summary.md``, ``<study>_runup.png``, ``<study>_overtopping.png``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out_dir)
    paths = []
    keys = sorted({k for r in records for k in r if k != "Z"} | {"Z"})
    table = out / f"{study}_table.csv"
    with table.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(records)
    paths.append(table)
    baldock = study == STUDY
    title = "Baldock et al. (2012)" if baldock else study
    reference = "earlier SPH study" if baldock else "reference"
    lines = [f"# {title}: SPH vs laboratory vs the {reference}", ""]

    def number(value: float, form: str, unit: str = "") -> str:
        """A cell; '-' for a row with no laboratory value."""
        return f"{value:{form}}{unit}" if math.isfinite(value) else "-"

    for kind in KINDS:
        done = [r for r in records if r["kind"] == kind and "error_pct" in r]
        if not done:
            continue
        s = summarise(records, kind)
        unit = "R/d" if kind == "runup" else "V (L/m)"
        predicted = len(predicted_rows(records, kind))
        lines += [f"## {kind} ({s.get('cases', 0)} cases with a laboratory value"
                  + (f", {predicted} predicted" if predicted else "") + f", {unit})", ""]
        if s:
            lines += ["| | mean abs error | max abs error | bias |", "|---|---|---|---|",
                      f"| overtop | {s['mean_abs_error_pct']:.1f} % | "
                      f"{s['max_abs_error_pct']:.1f} % | {s['bias_pct']:+.1f} % |"]
        if s and math.isfinite(s["earlier_mean_abs_error_pct"]):
            lines += [f"| {reference} | {s['earlier_mean_abs_error_pct']:.1f} % | "
                      f"{s['earlier_max_abs_error_pct']:.1f} % | {s['earlier_bias_pct']:+.1f} % |"]
        w = [r["wall_time_s"] for r in done]
        lines += [""] if s else []
        lines += [f"Wall time per case: median {np.median(w):.0f} s, max {max(w):.0f} s.", ""]
        if "median_member_range_pct" in s:
            lines += [f"Each row is the median of {s['members']} runs with the wave shifted by a "
                      f"fraction of a spacing; the members' errors span "
                      f"{s['median_member_range_pct']:.1f} points (median over rows, largest "
                      f"{s['max_member_range_pct']:.1f}).", ""]
        # a row file's beaches differ: their slope and crest width are columns
        beach_columns = "" if baldock else "tan beta | crest (m) | "
        lines += ["| d (m) | H (m) | Z (m) | " + beach_columns + "lab | overtop | error | "
                  f"members' errors | {'earlier' if baldock else 'reference'} | dp (m) | N | "
                  "wall (s) | leaked (L/m) |",
                  "|---|---|---|" + ("" if baldock else "---|---|")
                  + "---|---|---|---|---|---|---|---|---|"]
        for r in records:
            if r["kind"] != kind or "error_pct" not in r:
                continue
            z = f"{r['Z']:g}" if r.get("Z") is not None else "-"
            span = (f"{r['error_min_pct']:+.1f} to {r['error_max_pct']:+.1f} %"
                    if r.get("members", 1) > 1 and math.isfinite(r["lab"]) else "-")
            where = ("" if baldock else
                     f"{r.get('tan_beta', TAN_BETA):g} | {r.get('crest_width', 0.0):g} | ")
            lines.append(
                f"| {r['d']:g} | {r['H']:g} | {z} | {where}{number(r['lab'], '.3f')} | "
                f"{r['sph']:.3f} | {number(r['error_pct'], '+.1f', ' %')} | {span} | "
                f"{number(r['earlier_sph'], '.3f')} | {r['dp']:.4f} | "
                f"{r['n_particles']} | {r['wall_time_s']:.0f} | "
                f"{r.get('leaked_L_per_m', float('nan')):.2f} |")
        lines.append("")
    summary = out / f"{study}_summary.md"
    summary.write_text("\n".join(lines))
    paths.append(summary)

    for kind in KINDS:
        rs = [r for r in records if r["kind"] == kind and "sph" in r]
        if not rs:
            continue
        fig, ax = plt.subplots(figsize=(6, 4.2))
        if kind == "runup":
            x = np.array([r["H"] / r["d"] for r in rs])
            ax.set_xlabel("H/d")
            ax.set_ylabel("R/d")
        else:
            x = np.array([r["H"] for r in rs])
            ax.set_xlabel("H at the toe (m)")
            ax.set_ylabel("V (L/m)")
        members = max(r.get("members", 1) for r in rs)
        ours = "overtop" + (f" (median, range of {members} members)" if members > 1 else "")
        # one colour per beach (depth, slope, freeboard, crest): V against H per freeboard, R/d
        # per depth
        def beach(r: dict[str, Any]) -> tuple[float, float, float, float]:
            z = r.get("Z")
            return (r["d"], r.get("tan_beta", TAN_BETA), -1.0 if z is None else z,
                    r.get("crest_width", 0.0))

        slopes = sorted({beach(r)[1] for r in rs})
        for colour, key in zip(_COLOURS, sorted({beach(r) for r in rs}), strict=False):
            sel = np.array([beach(r) == key for r in rs])
            g = [r for r, keep in zip(rs, sel, strict=True) if keep]
            d, tan_beta, z, width = key
            tag = (f"d = {d:g} m" + (f", 1:{1 / tan_beta:.3g}" if len(slopes) > 1 else "")
                   + (f", Z = {z:g} m" if z >= 0.0 else "")
                   + (f", crest {width:g} m" if width > 0.0 else ""))
            if any(math.isfinite(r["lab"]) for r in g):  # not for rows to predict only
                ax.plot(x[sel], [r["lab"] for r in g], "o", color=colour,
                        label=f"laboratory ({title}), {tag}")
            if any(math.isfinite(r["earlier_sph"]) for r in g):
                ax.plot(x[sel], [r["earlier_sph"] for r in g], "s", mfc="none", color=colour,
                        alpha=0.7, label=f"{reference}, {tag}")
            sph = np.array([r["sph"] for r in g])
            lo = np.array([min(r.get("member_sph", [r["sph"]])) for r in g])
            hi = np.array([max(r.get("member_sph", [r["sph"]])) for r in g])
            ax.errorbar(x[sel], sph, yerr=[sph - lo, hi - sph], fmt="^", color=colour,
                        mfc="white", capsize=3, label=f"{ours}, {tag}")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        beaches = f"1:{1 / slopes[0]:.3g} beach" if len(slopes) == 1 else "several slopes"
        ax.set_title(f"{title} {kind}, {beaches}")
        fig.tight_layout()
        png = out / f"{study}_{kind}.png"
        fig.savefig(png, dpi=120)
        plt.close(fig)
        paths.append(png)
    return paths

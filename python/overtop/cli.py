"""The ``overtop`` command: run, validate, params, runup, validation, formulas, sweep, report."""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from typing import Any

from .scenes import BEACH_WAVE_THEORY
from .waves.solitary import ALL_THEORIES


def _cmd_run(args: argparse.Namespace) -> int:
    from . import simulate

    run = simulate(
        args.case,
        output=args.output,
        overwrite=args.overwrite,
        threads=args.threads,
        end_time=args.end_time,
        progress=not args.quiet,
    )
    print(run.path)
    summary = run.summary()
    if not args.quiet:
        for key, value in summary.items():
            print(f"  {key}: {value}", file=sys.stderr)
    return 0 if run.complete else 130


def _cmd_validate(args: argparse.Namespace) -> int:
    from . import describe

    info = describe(args.case)
    print(json.dumps(info, indent=2) if args.json else
          "\n".join(f"{k}: {v}" for k, v in info.items()))
    return 0


def _cmd_params(args: argparse.Namespace) -> int:
    from . import parameters

    table = parameters()
    if args.json:
        print(json.dumps(table, indent=2))
    else:
        for p in table:
            print(f"{p['key']:40s} {p['default']:>14s} {p['unit']:8s} {p['allowed']}")
    return 0


def _number_list(text: str, key: str, kind: type[int] | type[float]) -> list[Any]:
    """A comma-separated option's values as ``kind``; the error names the option."""
    try:
        return [kind(v) for v in text.split(",") if v.strip()]
    except ValueError as e:
        what = "integers" if kind is int else "numbers"
        raise ValueError(f"{key}: comma-separated {what} expected, got {text!r}") from e


def _cmd_runup(args: argparse.Namespace) -> int:
    import numpy as np

    from .analysis.runup import runup_sensitivity
    from .results import Run

    run = Run(args.result)
    r = runup_sensitivity(
        run, ranks=_number_list(args.ranks, "--ranks", int),
        neighbours=_number_list(args.neighbours, "--neighbours", int),
        depths=_number_list(args.depths, "--depths", float),
        bin_width=None if args.bin_width is None else args.bin_width * float(run.attrs["dp"]),
        links=None if args.links is None else _number_list(args.links, "--links", float))
    depth = float(run.attrs.get("wave_depth", 0.0))
    if args.json:
        print(json.dumps({"result": str(run.path), "wave_depth_m": depth, "runup_m": r},
                         indent=2))
        return 0
    interval = float(np.diff(run.snapshot_times).max()) if run.n_snapshots > 1 else float("nan")
    print(f"{run.path}: {int(r.pop('snapshots'))} snapshots, largest interval {interval:.3g} s"
          + (" (the peak may fall between snapshots: run with a shorter run.output_interval)"
             if interval > 0.05 else ""))
    for key, value in r.items():
        rel = f"  R/d {value / depth:.4f}" if depth > 0 else ""
        print(f"  {key:16s} R {value:.5f} m{rel}")
    return 0


def _numerics_overrides(items: list[str]) -> dict[str, Any]:
    """`--numerics KEY=VALUE` items as a [numerics] table; VALUE is read as TOML (10, "mdbc",
    mdbc unquoted as a string), a dotted KEY as nested tables (density_diffusion.delta=0.1)."""
    import tomllib

    table: dict[str, Any] = {}
    for item in items:
        key, sep, text = item.partition("=")
        if not sep or not key.strip():
            raise SystemExit(f"overtop validation: --numerics {item!r}: expected KEY=VALUE")
        try:
            value = tomllib.loads(f"v = {text}")["v"]
        except tomllib.TOMLDecodeError:
            value = text
        *parents, leaf = key.strip().split(".")
        node = table
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = value
    return table


def _cmd_validation(args: argparse.Namespace) -> int:
    from .validation import run_validation, summarise, write_outputs

    kinds = ("runup", "overtopping") if args.kind == "all" else (args.kind,)
    resolution: str | float = args.resolution
    try:
        resolution = float(args.resolution)
    except ValueError:
        pass
    from .validation.baldock2012 import STUDY, load_rows, predicted_rows, study_name

    source = args.study
    if source != STUDY:
        # a row file: check it (every kind asked for) before anything runs
        try:
            found = [load_rows(kind, source) for kind in kinds]  # every kind is checked
        except ValueError as e:
            raise SystemExit(f"overtop validation: {e}") from None
        if not any(found):
            raise SystemExit(f"overtop validation: {source}: no {' or '.join(kinds)} rows (a "
                             "run-up row file has the column R_over_d, an overtopping one "
                             "V_L_per_m and Z_m)")
    study = study_name(source)
    output = args.output or f"runs/{study}"
    if args.write_cases:
        from .validation.baldock2012 import write_case_files

        for path in write_case_files(args.write_cases, resolution, kinds,
                                     _numerics_overrides(args.numerics or []) or None,
                                     args.wave_theory, source):
            print(path)
        return 0
    try:
        rows = [int(i) for i in args.rows.split(",")] if args.rows else None
    except ValueError:
        raise SystemExit(f"overtop validation: --rows {args.rows!r}: expected comma-separated "
                         "row indices, e.g. 0,1,5") from None
    numerics = _numerics_overrides(args.numerics or [])
    if args.members < 1:
        raise SystemExit(f"overtop validation: --members {args.members}: expected at least 1 "
                         "(runs per row)")
    records = run_validation(kinds, resolution, output, jobs=args.jobs,
                             threads=args.threads, rows=rows, numerics=numerics or None,
                             members=args.members, theory=args.wave_theory,
                             calibrate_toe=args.calibrate_toe, source=source)
    for path in write_outputs(records, output, study):
        print(path)
    for kind in kinds:
        s = summarise(records, kind)
        if s:
            reference = (f" ({'earlier SPH' if source == STUDY else 'reference'}: "
                         f"{s['earlier_mean_abs_error_pct']:.1f} %, "
                         f"{s['earlier_max_abs_error_pct']:.1f} %)"
                         if math.isfinite(s["earlier_mean_abs_error_pct"]) else "")
            print(f"{kind}: mean |error| {s['mean_abs_error_pct']:.1f} %, max "
                  f"{s['max_abs_error_pct']:.1f} %, bias {s['bias_pct']:+.1f} %{reference}; "
                  f"median {s['median_wall_time_s']:.0f} s per case"
                  + (f"; members' errors span {s['median_member_range_pct']:.1f} points "
                     "(median over rows)" if "median_member_range_pct" in s else ""),
                  file=sys.stderr)
        if predicted := len(predicted_rows(records, kind)):
            print(f"{kind}: {predicted} rows with no laboratory value, predicted only",
                  file=sys.stderr)
    return 0 if all("error_pct" in r for r in records) else 1


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="overtop", description="SPH wave run-up and overtopping, and the design formulas."
    )
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("run", help="run a case file (same engine as overtop-run)")
    p.add_argument("case", help="TOML case file")
    p.add_argument("-o", "--output", help="output .h5 (default runs/<case name>.h5)")
    p.add_argument("--overwrite", action="store_true", help="replace an existing output file")
    p.add_argument("-t", "--threads", type=int, help="OpenMP threads")
    p.add_argument("--end-time", type=float, help="override run.end_time (s)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress output")
    p.set_defaults(func=_cmd_run)

    p = sub.add_parser("validate", help="check a case and print the resolved parameters")
    p.add_argument("case")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=_cmd_validate)

    p = sub.add_parser("params", help="list every case parameter with default and bounds")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=_cmd_params)

    p = sub.add_parser("runup", help="run-up of a finished run under several front criteria",
                       description="The largest run-up over the run's snapshots under each "
                       "criterion of overtop.analysis.runup: rank_k (the k-th furthest particle "
                       "over the slope), neighbours_n (the furthest with n fluid neighbours "
                       "within 2 dp), depth_f (the end of a film f dp deep), linked_l (the "
                       "furthest particle joined to the shoreline's water by links shorter than "
                       "l dp; by default 2 and the kernel support, the engine's runup_linked); "
                       "runup_series is the "
                       "engine's default criterion, sampled at every series interval.")
    p.add_argument("result", help="the run's .h5 file (its case needs measure.runup.slope)")
    p.add_argument("--ranks", default="1,3,5,10", help="k of rank_k (default 1,3,5,10)")
    p.add_argument("--neighbours", default="1,3,6", help="n of neighbours_n (default 1,3,6)")
    p.add_argument("--depths", default="0.5,1", help="f of depth_f, in dp (default 0.5,1)")
    p.add_argument("--bin-width", type=float,
                   help="the depth criteria's bin width along the slope, in dp (default 2)")
    p.add_argument("--links", help="l of linked_l, in dp (default 2 and the run's kernel "
                   "support)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=_cmd_runup)

    p = sub.add_parser(
        "validation", help="run the Baldock et al. (2012) validation campaign, or any "
        "laboratory rows through the same template",
        description="Runs every laboratory row through the solitary-beach template "
        "(overtop.scenes.solitary_beach) with the same physics, and writes a table, a summary "
        "and plots against the laboratory. STUDY is baldock2012 (the built-in rows) or a CSV "
        "file of rows: columns d_m, H_m (at the toe), tan_beta, and R_over_d (run-up rows) or "
        "Z_m and V_L_per_m (overtopping rows, L per m of crest); optional crest_width_m and "
        "reference_R_over_d / reference_V_L_per_m (another model's values); an empty lab cell "
        "is a row to predict (run, no error); '#' lines are comments.")
    p.add_argument("study", metavar="STUDY", help="baldock2012, or a CSV file of rows")
    p.add_argument("--kind", choices=["runup", "overtopping", "all"], default="all")
    p.add_argument("--resolution", default="medium",
                   help="coarse | medium | fine, d/N (N particle rows over each row's "
                   "depth, e.g. d/15) or a particle spacing dp in m")
    p.add_argument("-o", "--output", help="output folder (default runs/STUDY, a row file's "
                   "name without .csv)")
    p.add_argument("-j", "--jobs", type=int, default=1, help="cases run at once")
    p.add_argument("-t", "--threads", type=int, default=0, help="threads per case")
    p.add_argument("--rows", help="comma-separated row indices (default: all rows)")
    p.add_argument("--members", type=int, default=1,
                   help="runs per row, the wave shifted by 1/members of a spacing each time; "
                        "the row reports their median and range (default 1)")
    p.add_argument("--numerics", action="append", metavar="KEY=VALUE",
                   help="a [numerics] setting for every case, e.g. coefsound=10 or boundary=mdbc "
                        "(repeatable; the case files' checks apply)")
    p.add_argument("--write-cases", metavar="DIR",
                   help="write every row's case file (TOML, from the template at --resolution) "
                        "into DIR and stop, without running")
    p.add_argument("--wave-theory", choices=ALL_THEORIES,
                   help="the wave.theory of every case instead of the template's "
                        f"({BEACH_WAVE_THEORY!r})")
    p.add_argument("--calibrate-toe", action="store_true",
                   help="correct each case's input wave height by short runs until the crest "
                        "at the toe gauge is the laboratory's H (within 1 %%, at most 3 runs), "
                        "as the laboratory defines it")
    p.set_defaults(func=_cmd_validation)

    for module in ("formulas_cli", "sweep.cli", "report.cli"):
        try:
            mod = __import__(f"overtop.{module}", fromlist=["add_parser"])
        except ImportError:
            continue
        mod.add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    from . import CaseError, OutputError, SimulationError

    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args))
    except CaseError as e:
        print(f"overtop: error: invalid case: {e}", file=sys.stderr)
    except SimulationError as e:
        print(f"overtop: error: {e}", file=sys.stderr)
    except (OutputError, FileNotFoundError, ValueError) as e:
        print(f"overtop: error: {e}", file=sys.stderr)
    except KeyboardInterrupt:
        print("overtop: interrupted", file=sys.stderr)
        return 130
    return 1


if __name__ == "__main__":
    sys.exit(main())
